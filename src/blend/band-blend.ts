// Line icons blended by their centre lines (docs/design.md §6.9): where two filled shapes are
// drawn in bands of one width (outlined strokes) and the filled blend lets the line weight
// drift or crosses, the bands are read back as centre lines and blended as one stroke document
// at the bands' width, which the player strokes: the weight then stays the ends' by
// construction, however the lines bend, turn over or part.

import { stagedCentreLines, type CentreLines } from '../analyze/centre-lines.js';
import { resolveTimes } from '../analyze/analyze-options.js';
import { maxWeightDriftOf, paintInk } from '../analyze/ink.js';
import type { BlendDocumentV1 } from '../format/types.js';
import { crossingAnchors } from '../pair/line-crossings.js';
import { boundsExtent, contoursBounds } from '../shape/control-bounds.js';
import { BlendInputError } from '../shape/blend-input-error.js';
import { frameContours } from '../frame/frame-contours.js';
import type { CubicContour, FillRule, Shape } from '../shape/types.js';
import { DEFAULT_LIMITS, type BlendOptions } from './blend-options.js';
import { BAND_CHANGE, laysCommonInkStill, MAX_WEIGHT_DRIFT, MIN_AREA_RATIO, MIN_SHARED_KEPT, type PlannedBlend } from './quality-guard.js';

/**
 * Least share of an input's ink the stroked centre lines must repaint, |S ∩ F| / |S ∪ F| on a
 * 256-line lattice: the ends of the stroke document are the inputs to within this. Outlined
 * strokes of Carbon, Fluent regular, Material Symbols outlined, CoreUI and Bootstrap repaint at
 * 0.95–1.00 (median 0.98 on the tune half of the toggle corpus); a filled dot, a filled
 * speaker cone or bands of two widths bring an icon below it.
 */
export const MIN_FIDELITY = 0.95;

/** What the guard's record calls the band blend with the lines' crossings pinned. */
const CROSSINGS_CHANGE = `${BAND_CHANGE}, crossings kept still`;

/**
 * Least gain in the kept share of the common ink for which the band blend with its crossings
 * pinned replaces the band blend (tune half of the toggle corpus: CoreUI's hollow chevron
 * 0.27 → 0.79; the gains elsewhere were 0.01–0.10, with frames no better to look at).
 */
const PIN_GAIN = 0.2;

/** Largest loss of the common ink's kept share a band blend may bring against the filled blend it replaces. */
const SHARED_SLACK = 0.02;

/**
 * Whether the guard's filled blend is one that centre lines may do better: its ends are band-like
 * (the guard measured their weight), and it lets the weight drift past MAX_WEIGHT_DRIFT, is not
 * clean, or (where the ends only overlap here and there, not `nearlyAlike()`) keeps their common
 * ink as still fragments under the morph: the lines a designer would turn through those patches
 * are tried first (docs/design.md §6.9).
 */
export function wantsBands(doc: BlendDocumentV1, nearlyAlike: () => boolean = () => true): boolean {
  const q = doc.quality;
  const drift = q?.ink?.weightDrift;
  if (!q || drift === null || drift === undefined || doc.stroke) return false;
  return drift > MAX_WEIGHT_DRIFT || !q.clean || (laysCommonInkStill(q.chosen) && !nearlyAlike());
}

/**
 * The inputs' centre lines in the one stroke style both repaint best (the larger of the two
 * fidelities' minimum), or null where either end is not bands of one width (MIN_FIDELITY).
 */
export function bandInputs(
  a: readonly CubicContour[], ruleA: FillRule, b: readonly CubicContour[], ruleB: FillRule,
): { a: CentreLines; b: CentreLines } | null {
  // Each stage of both ends' readings before the next of either (stagedCentreLines): their
  // first widths and spreads, then their screens, then their fits. Most shapes that are no
  // bands of one width (a glyph of a serif face) are refused by the first, the costliest stage
  // is the last. The end whose thickness spreads more is screened first: where one screen
  // fails it is mostly that one's, and the other's is then not made (either order gives the
  // same answer).
  const ra = stagedCentreLines(a, ruleA, MIN_FIDELITY);
  if (!ra) return null;
  const rb = stagedCentreLines(b, ruleB, MIN_FIDELITY);
  if (!rb) return null;
  const [first, second] = rb.spread > ra.spread ? [rb, ra] : [ra, rb];
  if (!first.passes() || !second.passes()) return null;
  const sa = ra.styles();
  if (!sa || sa[0].fidelity < MIN_FIDELITY) return null;
  const sb = rb.styles();
  if (!sb || sb[0].fidelity < MIN_FIDELITY) return null;
  let best: { a: CentreLines; b: CentreLines } | null = null;
  for (const x of sa) {
    const y = sb.find((s) => s.cap === x.cap && s.join === x.join);
    if (!y || Math.min(x.fidelity, y.fidelity) < MIN_FIDELITY) continue;
    if (!best || Math.min(x.fidelity, y.fidelity) > Math.min(best.a.fidelity, best.b.fidelity)) best = { a: x, b: y };
  }
  return best;
}

/**
 * The blend of two filled band shapes by their centre lines: `reblend` makes the stroke
 * document (the whole pipeline and its guard, paint 'stroke' at the bands' widths), kept when
 * it is orderly (no ring turned inside out, the painted area stays above a quarter of the
 * ends') and holds the weight (MAX_WEIGHT_DRIFT, or at most half the filled blend's drift);
 * one whose lines cross on the way only where it holds the weight and the filled blend does
 * not, or crosses (docs/design.md §6.9). Where the ends are drawn one from the other (`nearlyAlike`: a toggle's body),
 * it must also keep their common ink as the filled blend does (MIN_SHARED_KEPT, or within
 * SHARED_SLACK of it). Elsewhere the common ink is incidental overlap (two chevrons crossing,
 * the bars of a menu where the X crosses them), which the filled blend kept only as still
 * fragments under a band that swells: the morph a designer draws wins there. Its record lists
 * what the filled blend tried, then this change, and how well its ends repaint the inputs.
 *
 * Both blends are judged as a viewer compares them, by `viewedInk`: their frames against the
 * ink the filled inputs paint (a stroke document's own ends repaint the inputs only to within
 * their fidelity, so its guard's record, judged against those ends, is not the figure to
 * compare), over the 19 frames of the analysis; `quality.ink` of a kept band blend is that.
 *
 * @param filled - the guard's filled blend
 * @param lines - the inputs' centre lines (bandInputs)
 * @param reblend - blends two stroke shapes with extra options
 * @param nearlyAlike - the ends are drawn one from the other (quality-guard.ts endsNearlyAlike)
 * @param inputs - the filled inputs, in the documents' coordinates, and the rule they fill with
 * @returns the band blend, or the filled one with the attempt recorded
 */
export function bandBlend(
  filled: PlannedBlend, lines: { a: CentreLines; b: CentreLines }, reblend: (a: Shape, b: Shape, o: BlendOptions, budget?: number) => PlannedBlend,
  nearlyAlike: boolean, inputs: { readonly a: readonly CubicContour[]; readonly b: readonly CubicContour[]; readonly fillRule: FillRule },
): PlannedBlend {
  const shape = (c: CentreLines): Shape => ({ fillRule: 'nonzero', contours: c.lines.map((l) => ({ ...l, area: 0, depth: 0, parent: -1 })) });
  const stroke = { width: [lines.a.width, lines.b.width] as [number, number], cap: lines.a.cap, join: lines.a.join };
  let banded = reblend(shape(lines.a), shape(lines.b), { paint: 'stroke', stroke });
  let q = banded.doc.quality;
  const fq = filled.doc.quality!;
  const tried = [
    ...fq.tried,
    { change: BAND_CHANGE, clean: banded.doc.quality?.clean ?? false, minAreaRatio: banded.doc.quality?.minAreaRatio ?? null },
    ...(q?.tried ?? []).map((t) => ({ ...t, change: `${BAND_CHANGE}, ${t.change}` })),
  ];
  let pinnedChange = false;
  const record = (doc: BlendDocumentV1, chosen: string | null): BlendDocumentV1 => ({ ...doc, quality: { ...doc.quality!, tried, chosen } });
  /** The filled blend, its record listing every attempt made so far. */
  const kept = (): PlannedBlend => ({ ...filled, doc: record(filled.doc, fq.chosen) });
  // The ink is judged (two judgements, 19 frames each) only for an orderly stroke blend: no
  // ring turned inside out, no collapse. Its lines may cross themselves or each other on the
  // way: a stroke paints wherever its line passes, so a crossing adds a little overlap of ink
  // and unpaints nothing (no fill rule is involved). Such a blend is kept only where it holds
  // the weight and the filled blend does not (below).
  const orderlyQ = (x: typeof q) => x !== undefined && x.holesKeepWinding && (x.minAreaRatio === null || x.minAreaRatio >= MIN_AREA_RATIO);
  if (!q || !orderlyQ(q)) return kept();
  let seen = viewedInk(banded.doc, inputs);
  const filledSeen = viewedInk(filled.doc, inputs);
  // Ends that only cross here and there (a hollow chevron and the same chevron turned over, a
  // check and an X) lose the ink both paint where their lines cross when the lines spin past
  // each other. The crossings pinned to themselves (crossingAnchors) keep those spots still and
  // turn the lines about them: kept where that keeps at least PIN_GAIN more of the common ink,
  // holds the weight and crosses nothing (one more stroke blend and judgement, only here).
  if (!nearlyAlike && seen.sharedKept !== null && seen.sharedKept < MIN_SHARED_KEPT) {
    const anchors = crossingAnchors(lines.a.lines, lines.b.lines, boundsExtent(contoursBounds([...lines.a.lines, ...lines.b.lines])), DEFAULT_LIMITS.anchors);
    let pinned: PlannedBlend | null = null;
    if (anchors.length > 0) {
      try {
        pinned = reblend(shape(lines.a), shape(lines.b), { paint: 'stroke', stroke, anchors }, 0);
      } catch (e) {
        // Crossings in another order along the two lines cannot all be pinned: no such blend.
        if (!(e instanceof BlendInputError)) throw e;
      }
    }
    const pq = pinned?.doc.quality;
    tried.push({ change: CROSSINGS_CHANGE, clean: pq?.clean ?? false, minAreaRatio: pq?.minAreaRatio ?? null });
    // Judged first at the frame where the band blend keeps least (the pinned blend's least is
    // no more than its share there), then at every frame.
    const worst = seen.sharedKeptAt, least = seen.sharedKept;
    const gains = (x: { sharedKept: number | null }) => x.sharedKept !== null && x.sharedKept >= least + PIN_GAIN;
    if (pinned && pq && pq.clean && orderlyQ(pq) && (worst === null || gains(viewedInk(pinned.doc, inputs, [worst])))) {
      const pseen = viewedInk(pinned.doc, inputs);
      if (gains(pseen) && pseen.weightDrift !== null && pseen.weightDrift <= MAX_WEIGHT_DRIFT) {
        [banded, q, seen] = [pinned, pq, pseen];
        pinnedChange = true;
      }
    }
  }
  const drift = seen.weightDrift;
  const filledDrift = filledSeen.weightDrift ?? Infinity;
  const shared = seen.sharedKept, filledShared = filledSeen.sharedKept;
  const keepsInk = !nearlyAlike || filledShared === null || (shared !== null && (shared >= MIN_SHARED_KEPT || shared >= filledShared - SHARED_SLACK));
  // The weight holds, or drifts at most half as far as the filled blend's (a blend whose bands
  // swell into a blob or melt into a wedge is the worse picture, however clean its outlines).
  // Lines that cross on the way must hold it, and replace only a filled blend that fails.
  const held = drift !== null && drift <= MAX_WEIGHT_DRIFT, halved = drift !== null && drift <= filledDrift / 2;
  const filledFails = !fq.clean || filledDrift > MAX_WEIGHT_DRIFT;
  const holds = q.clean ? held || halved : held && filledFails;
  if (!keepsInk || !holds) return kept();
  const band = pinnedChange ? CROSSINGS_CHANGE : BAND_CHANGE;
  const chosen = q.chosen === null ? band : `${band}, ${q.chosen}`;
  const doc = record(banded.doc, chosen);
  return {
    ...banded,
    doc: {
      ...doc,
      quality: {
        ...doc.quality!,
        ink: { sharedKept: shared === null ? null : round4(shared), weightDrift: round4(drift!) },
        centreLines: { fidelity: [round4(lines.a.fidelity), round4(lines.b.fidelity)] },
      },
    },
  };
}

/** Frames of the viewer's judgement: the analysis's 19 (t = 0.05 … 0.95). */
const VIEW_TIMES = resolveTimes({});
/** Lattice lines of the viewer's judgement: the guard's (a 2-unit line of a 24-unit icon about 10 lines wide). */
const VIEW_RESOLUTION = 128;

/**
 * A document's ink as a viewer compares it with the filled inputs (judgeInk; stroked frames
 * with `filledEnds`): the least share of the inputs' common ink kept and the largest weight
 * drift, null where a measure does not apply. The weight (a distance transform per frame) is
 * measured when first read; `times` are the frames painted (VIEW_TIMES unless told).
 */
function viewedInk(
  doc: BlendDocumentV1, inputs: { readonly a: readonly CubicContour[]; readonly b: readonly CubicContour[]; readonly fillRule: FillRule },
  times: readonly number[] = VIEW_TIMES,
): { readonly sharedKept: number | null; readonly sharedKeptAt: number | null; readonly weightDrift: number | null } {
  const s = doc.stroke;
  const p = paintInk(inputs.a, inputs.b, (t) => frameContours(doc, t), {
    fillRule: inputs.fillRule, times, resolution: VIEW_RESOLUTION,
    ...(s ? { stroke: { width: s.width, cap: s.cap, join: s.join }, filledEnds: true } : {}),
  });
  let drift: number | null | undefined;
  return {
    sharedKept: p.sharedApplies ? p.minSharedKept : null,
    sharedKeptAt: p.sharedApplies ? p.minSharedKeptAt : null,
    get weightDrift() {
      return drift === undefined ? (drift = p.lineLike ? maxWeightDriftOf(p) : null) : drift;
    },
  };
}

const round4 = (x: number) => Number(x.toPrecision(4));
