// The quality guard: the least-work blend is the paper's answer, but when its frames cross or
// collapse while both ends are clean, a few principled alternatives are tried.

import { analyzeBlend, analyzeBlendReusing, analyzeOverStill } from '../analyze/analyze-blend.js';
import { DEFAULT_DOCUMENT_LIMITS, documentNumbers } from '../format/check-size.js';
import type { BlendAnalysis } from '../analyze/types.js';
import { resolveTimes } from '../analyze/analyze-options.js';
import type { BlendDocumentV1, ContourPairV1, InkV1, QualityV1, SplineV1 } from '../format/types.js';
import { isIdentity, pointsToCanonical } from './canonical-frame.js';
import { MIN_SOFT_KNOTS, type ResolvedBlendOptions } from './blend-options.js';
import { encodeBlend } from './encode-blend.js';
import { candidatePairs, type ContourPairing } from '../pair/pair-contours.js';
import { nextBestPairings, pairAllPairing, pairingWithout, withPairs, type BlendPlan } from './plan-blend.js';
import { maxWeightDriftOf, paintSharedInk } from '../analyze/ink.js';
import { frameContours } from '../frame/frame-contours.js';
import { flattenContour } from '../shape/flatten-contour.js';
import type { CubicContour, Shape } from '../shape/types.js';
import { withSharedInk } from './shared-ink.js';

/** A document together with the plan it was encoded from. */
export interface PlannedBlend {
  readonly plan: BlendPlan;
  readonly doc: BlendDocumentV1;
}

/** Least area ratio a frame may fall to before the blend counts as collapsing. */
export const MIN_AREA_RATIO = 0.25;

/**
 * The option presets, in the order tried: the work coefficients first, then the finer search,
 * which costs about four plans (twice the spans, four times the lattice):
 * 1. Stronger travel (c_t = 2): correspondences that move points less.
 * 2. Gentler kinks (c_k = 1): corners may move more freely (the paper's c_k range, end of §4).
 * 3. Stiffer stretching (c_s = 4): closer to proportional arc length (within 0.01 ≤ c_s ≤ 16, end of §4).
 * 4. Soft knots at half the spacing: same model, a finer search (paper §5).
 * (Soft knots came first until 2026-12-24. On the glyphs and the tune halves of the icon sets
 * and the toggle corpus, 194 pairs, putting them last made the guard's CPU time 0.71× and
 * changed five blends, each for one that keeps as much common ink or more and is no less
 * orderly: fa/check → xmark's weight drift 0.93 → 0.48, ms volume_off → volume_up's common ink
 * 0.81 → 1.00; docs/design.md §9.3.)
 * The intrinsic vertex path (SG93: the same correspondence, other in-betweens, the paper's
 * remedy for linear paths that fold, §1, §6) comes after all of them, because a document that
 * uses it needs `shapeblend/player/intrinsic` in the player (see guardBlend).
 */
const SOFT_KNOTS: Preset = { change: 'soft knots at half the spacing', apply: (o) => ({ ...o, softKnots: o.softKnots / 2 }) };
const ALTERNATIVES: Preset[] = [
  { change: 'travel c_t = 2', apply: (o) => ({ ...o, work: { ...o.work, travel: 2 } }) },
  { change: 'kink c_k = 1', apply: (o) => ({ ...o, work: { ...o.work, kink: 1 } }) },
  { change: 'stretch c_s = 4', apply: (o) => ({ ...o, work: { ...o.work, stretch: 4 } }) },
  SOFT_KNOTS,
];

interface Preset {
  readonly change: string;
  readonly apply: (o: ResolvedBlendOptions) => ResolvedBlendOptions;
}

/** The change of the intrinsic vertex path for every contour (an encoding of the least-work plan). */
const INTRINSIC_CHANGE = 'intrinsic vertex path';

/** The change of the least-work blend with its self-crossing contours on the intrinsic path. */
const SELF_INTRINSIC_FIRST = 'intrinsic path where a contour crosses itself';
/** What the intrinsic step appends to another candidate's change. */
const SELF_INTRINSIC = `, ${SELF_INTRINSIC_FIRST}`;

/** The change the crossing-parts step records (an option-free change, like a pairing's). */
const FADE_CHANGE = 'crossing parts vanish and appear';

/** The change of the blend of the ends cut into pieces of ink (inkPieces). */
const PIECES_CHANGE = 'parts that differ vanish and appear in place';

/**
 * Largest drift of the line weight an ink-keeping candidate may add, for band-like ends (line
 * icons): how far w(t) lies outside the ends' weights, relative to the nearer one, in every
 * judged frame (src/analyze/ink.ts weightDriftOf).
 */
export const MAX_WEIGHT_DRIFT = 0.15;

/** The change of the plan whose contours' shared runs of outline are pinned to each other. */
const PINNED_CHANGE = 'shared outline pinned';

/** What the ink-keeping step appends to the change it was laid under (or names alone). */
const SHARED_INK_FIRST = 'shared ink kept still';
const SHARED_INK = `, ${SHARED_INK_FIRST}`;

/** Whether a guard's `chosen` change lays the common ink still under a blend (alone or after another change). */
export function laysCommonInkStill(chosen: string | null): boolean {
  return chosen !== null && (chosen === SHARED_INK_FIRST || chosen.endsWith(SHARED_INK));
}

/**
 * Least share of the ink both ends paint that every frame must keep (docs/design.md §9.1): a
 * toggle a person draws keeps all of it; a blend that melts the common body keeps half.
 */
export const MIN_SHARED_KEPT = 0.9;

/**
 * The ink-keeping steps are tried where the guard's frames keep less than this share: its 9
 * frames on a 128-line lattice miss the dips between them (the toggle bench's 19 frames on 512
 * lines found Font Awesome bell → bell-slash at 0.87 where the guard saw above 0.9). A candidate
 * is still kept only at MIN_SHARED_KEPT.
 */
const TRY_BELOW = 0.95;

/**
 * Ends are nearly alike (one is the other plus or minus a part) when the ink both paint is at
 * least this share of the larger end's (so that a small shape lying inside a large one, a paw
 * inside a ghost, is not "nearly" it): then every ink step is tried (pieces, common ink, pinned
 * outline). Elsewhere (two letters of different faces, a cat and a dog, menu → close) the common
 * ink is incidental overlap: the least-work morph stays, and only that ink is laid still under
 * it (docs/design.md §6.8). Chosen on toggles of the tune half of the toggle corpus
 * (bench/toggles.ts) and mdi's: the "-off" variants share 0.67–0.86 of the larger end's ink,
 * badges and locks 0.9 and more; menu → close 0.27, play → pause 0.36, Courier → Tinos letters
 * about 0.5 of the smaller end's and less of the larger's.
 */
export const NEAR_SHARE = 0.6;

/**
 * …and one end draws at least this share of its outline on the other's (sharedOutlineShares):
 * toggles drawn from one base share 0.5–1 of their outlines (wifi-off → wifi 0.6–0.9, badges and
 * locks 0.8–1, plus → minus 0.9), while silhouettes that only cover the same box share little
 * (cat → dog 0.15–0.29, Python → Rust 0.16, sun → moon 0.05). Chosen on the tune half of the
 * toggle corpus and the held-out and fresh icon-set pairs' timings (the ink steps are not tried
 * where they cannot be wanted).
 */
export const OUTLINE_SHARE = 0.5;

/**
 * The change of a blend of filled bands by their centre lines (band-blend.ts); the stroke
 * blend's own guard's change, if any, follows it after a comma.
 */
export const BAND_CHANGE = 'bands blended by their centre lines';

/** The `quality.tried[].change` of another vanish span s. */
const spanChange = (s: number) => `vanish span ${s}`;

/**
 * The options a document records when the guard kept the alternative named `change` (its
 * `quality.chosen`) for a blend asked with `o`: `o` itself for a pairing or the crossing-parts
 * step (they change partners, not options), another vanish span, or a preset applied; undefined
 * for a change this version does not make. For tools that must tell whether a document on disk
 * answers a request (the CLI's batch).
 */
export function optionsAfterChange(o: ResolvedBlendOptions, change: string): ResolvedBlendOptions | undefined {
  // A candidate whose crossing contours were given the intrinsic path records the same options
  // (the path is per contour in the document).
  if (change === SELF_INTRINSIC_FIRST || change === SHARED_INK_FIRST || change === PINNED_CHANGE || change === PIECES_CHANGE) return o;
  // Centre lines: the options the request asked for (the stroke is the bands', not an option),
  // with the stroke blend's own change applied.
  if (change === BAND_CHANGE) return o;
  if (change.startsWith(`${BAND_CHANGE}, `)) return optionsAfterChange(o, change.slice(BAND_CHANGE.length + 2));
  if (change.endsWith(SHARED_INK)) return optionsAfterChange(o, change.slice(0, -SHARED_INK.length));
  if (change.endsWith(SELF_INTRINSIC)) return optionsAfterChange(o, change.slice(0, -SELF_INTRINSIC.length));
  if (change === INTRINSIC_CHANGE) return { ...o, path: 'intrinsic' };
  if (change.startsWith('pairing: ') || change === FADE_CHANGE) return o;
  const span = /^vanish span ([\d.]+)$/.exec(change);
  if (span) return { ...o, vanishSpan: Number(span[1]) };
  return ALTERNATIVES.find((a) => a.change === change)?.apply(o);
}

/** The 19 frames the guard judges (analyzeBlend's default times), split for screening. */
const ALL_TIMES = resolveTimes({});
/** Every other frame (t = 0.1, 0.2, …, 0.9): a candidate that crosses usually crosses in one of them. */
const SCREEN_TIMES = ALL_TIMES.filter((_, i) => i % 2 === 1);
const REST_TIMES = ALL_TIMES.filter((_, i) => i % 2 === 0);

/**
 * The guard's verdict on one document (19 sampled frames): good when both ends and every frame
 * are clean, holes keep their winding and the area stays above 1/4. Screened: the 9 frames
 * t = 0.1 … 0.9 first; only a document that passes them is analysed at the other 10, so a
 * failing candidate costs about half an analysis. A failed candidate's figures (crossing frames,
 * area, flips) are those of the frames analysed.
 */
function check(b: PlannedBlend) {
  const doc = canonicalDocument(b);
  const frameAt = framesOf(doc);
  const first = withStrokeArea(doc, analyzeBlendReusing(doc, { times: SCREEN_TIMES, ink: false }, { frameAt }), frameAt);
  const q = verdict(first).good
    ? mergeAnalyses(first, withStrokeArea(doc, analyzeBlendReusing(doc, { times: REST_TIMES, ink: false }, { frameAt, ends: first.ends }), frameAt))
    : first;
  return verdict(q);
}

/**
 * The contours of a document at t (frameContours), each time made once: the check, the ink
 * judgement and the stroke area of one candidate read the same frames. Not to be modified.
 */
function framesOf(doc: BlendDocumentV1): (t: number) => CubicContour[] {
  let byTime = frameCache.get(doc);
  if (!byTime) frameCache.set(doc, (byTime = new Map()));
  const cache = byTime;
  return (t) => {
    let f = cache.get(t);
    if (!f) cache.set(t, (f = frameContours(doc, t)));
    return f;
  };
}

const frameCache = new WeakMap<BlendDocumentV1, Map<number, CubicContour[]>>();

/**
 * A stroke document's analysis with its area ratio taken from its strokes: centre lines enclose
 * no area, so the analysis has none (NaN), and a stroked blend that shrinks to a dot or vanishes
 * whole in between (a chevron turned through a point, play → pause as two lines that shrink
 * away) went unjudged. A stroke paints about its length times its width, so the ratio is
 * L(t)·w(t) over the smaller end's L·w (lengths of the frames flattened to the analysis's
 * resolution; caps and overlaps aside, which a collapse does not need), and such a blend falls
 * below MIN_AREA_RATIO and gets the alternatives. (The stroked ink itself, judgeInk, agrees but
 * costs a raster per frame: a third more on the toggle corpus's median blend().)
 */
function withStrokeArea(doc: BlendDocumentV1, q: BlendAnalysis, frameAt: (t: number) => CubicContour[] = (t) => frameContours(doc, t)): BlendAnalysis {
  const s = doc.stroke;
  if (!s || q.frames.length === 0) return q;
  const tau = q.tolerance;
  const painted = (t: number) => {
    let length = 0;
    for (const c of frameAt(t)) {
      const v = flattenContour(c, tau).vertices;
      for (let i = 2; i + 1 < v.length; i += 2) length += Math.hypot(v[i] - v[i - 2], v[i + 1] - v[i - 1]);
    }
    return length * ((1 - t) * s.width[0] + t * s.width[1]);
  };
  const reference = Math.min(painted(0), painted(1));
  if (!(reference > 0)) return q;
  let minAreaRatio = Infinity, minAreaRatioAt = NaN;
  for (const f of q.frames) {
    const r = painted(f.t) / reference;
    if (r < minAreaRatio) {
      minAreaRatio = r;
      minAreaRatioAt = f.t;
    }
  }
  return { ...q, minAreaRatio, minAreaRatioAt };
}

/**
 * The document in its plan's canonical frame, for the analysis: far from the origin, or at an
 * extreme scale, the caller's coordinates would leave the analysis too little precision. Its
 * verdicts (crossings, winding, area ratios) do not depend on the frame.
 */
function canonicalDocument(b: PlannedBlend): BlendDocumentV1 {
  const f = b.plan.frame;
  if (isIdentity(f)) return b.doc;
  const hit = canonicalDocs.get(b);
  if (hit) return hit;
  const doc = canonicalOf(b, f);
  canonicalDocs.set(b, doc);
  return doc;
}

/** canonicalDocument's documents, per candidate (its check, ink and record read the same one). */
const canonicalDocs = new WeakMap<PlannedBlend, BlendDocumentV1>();

function canonicalOf(b: PlannedBlend, f: PlannedBlend['plan']['frame']): BlendDocumentV1 {
  const map = (s: SplineV1): SplineV1 => ({ knots: s.knots, points: pointsToCanonical(s.points, f) });
  // Each contour mapped once (candidates that share contours share their mapped ones:
  // analyzeOverStill recognises the blend under the common ink by them).
  return {
    ...b.doc,
    contours: b.doc.contours.map((c) => {
      let m = canonicalContours.get(c);
      if (!m || m.frame !== f) canonicalContours.set(c, (m = { frame: f, contour: { ...c, from: map(c.from), to: map(c.to) } }));
      return m.contour;
    }),
  };
}

/** canonicalDocument's contours, per document contour and frame. */
const canonicalContours = new WeakMap<ContourPairV1, { frame: PlannedBlend['plan']['frame']; contour: ContourPairV1 }>();

function verdict(q: BlendAnalysis) {
  const minAreaRatio = Number.isFinite(q.minAreaRatio) ? Number(q.minAreaRatio.toPrecision(4)) : null;
  const good = q.endsClean && q.clean && q.holesKeepWinding && !(minAreaRatio !== null && minAreaRatio < MIN_AREA_RATIO);
  return { q, good, minAreaRatio };
}

/** One analysis of the frames of two analyses of the same document (frames in time order). */
function mergeAnalyses(a: BlendAnalysis, b: BlendAnalysis): BlendAnalysis {
  const frames = [...a.frames, ...b.frames].sort((x, y) => x.t - y.t);
  const firstOf = <T extends { t: number }>(x: T | null, y: T | null) => (x === null ? y : y === null ? x : y.t < x.t ? y : x);
  const minAt = b.minAreaRatio < a.minAreaRatio ? b : a;
  return {
    ...a,
    clean: a.clean && b.clean,
    frames,
    selfCrossingFrames: a.selfCrossingFrames + b.selfCrossingFrames,
    mutualCrossingFrames: a.mutualCrossingFrames + b.mutualCrossingFrames,
    selfCrossings: a.selfCrossings + b.selfCrossings,
    mutualCrossings: a.mutualCrossings + b.mutualCrossings,
    firstCrossing: firstOf(a.firstCrossing, b.firstCrossing),
    minAreaRatio: Number.isNaN(a.minAreaRatio) ? b.minAreaRatio : Number.isNaN(b.minAreaRatio) ? a.minAreaRatio : minAt.minAreaRatio,
    minAreaRatioAt: Number.isNaN(a.minAreaRatio) ? b.minAreaRatioAt : Number.isNaN(b.minAreaRatio) ? a.minAreaRatioAt : minAt.minAreaRatioAt,
    holesKeepWinding: a.holesKeepWinding && b.holesKeepWinding,
    flips: a.flips + b.flips,
    firstFlip: firstOf(a.firstFlip, b.firstFlip),
  };
}

/** How many next-best pairings the guard tries (each costs an encoding and an analysis). */
const PAIRING_ALTERNATIVES = 6;

/**
 * The guard's work budget for its alternatives, in work units: one unit is one segment of a
 * document analysed in one frame (about 4 µs on the bench machine, so the budget is about 100 ms
 * there). Every alternative's cost is estimated from the least-work blend before it is tried,
 * and one that would take the total past the budget is skipped (recorded in quality.skipped);
 * later, cheaper ones are still tried. The estimates depend on the input only, so the guard
 * makes the same choices on any machine (docs/design.md §9.3).
 */
export const GUARD_BUDGET = 25_000;

/** Work units of encoding a document, per segment (knot removal, rounding). */
const ENCODE_UNITS = 15;
/** Work units of the search per prepared span, and per lattice node of every pair it searched. */
const PLAN_UNITS_PER_SPAN = 8.5;
const PLAN_UNITS_PER_NODE = 0.36;

/** Segments the document draws (each contour's ends have the same count). */
function segmentsOf(doc: BlendDocumentV1): number {
  return doc.contours.reduce((n, c) => n + Math.max(1, (c.from.points.length / 2 - 1) / 3), 0);
}

/** Estimated work units of planning again like `plan`: preparing its contours and searching every pair its pairing may match. */
function planUnits(plan: BlendPlan): number {
  const spans = (cs: BlendPlan['from']) => cs.reduce((n, c) => n + c.table.spanLength.length, 0);
  let lattice = 0;
  for (const [a, b] of candidatePairs(plan.from, plan.to, plan.pairing)) lattice += (a.table.spanLength.length + 1) * (b.table.spanLength.length + 1);
  return PLAN_UNITS_PER_SPAN * (spans(plan.from) + spans(plan.to)) + PLAN_UNITS_PER_NODE * lattice;
}

type Check = ReturnType<typeof verdict>;
interface Candidate {
  readonly blend: PlannedBlend;
  readonly check: Check;
  readonly change: string | null;
  /** Made by an ink-keeping step (§6.8): the common ink is not laid under it again. */
  readonly inkStep?: true;
}

/**
 * Checks the document of `first`. Where it lets a contour vanish while another of the same kind
 * appears, the pairing that pairs them is tried first and kept if it passes (equal counts should
 * not become vanish + appear where a pairing is clean). Then, if its ends are clean but a frame
 * crosses, a hole flips or the area falls below 1/4 of the ends', alternatives are tried in turn
 * and the first that passes is returned:
 * 1. the next-best pairings of the contours, cheapest first (the same correspondences, other
 *    partners: a pairing whose parts travel through each other is the commonest cause of
 *    crossing frames in icons), at most six;
 * 2. where two contours cross each other, the smaller one's pair split so that its parts
 *    vanish and appear in their time windows instead of passing through (fadeCrossing; an
 *    assignment, an encoding and an analysis per round);
 * 3. where parts vanish or appear, other vanish spans: half the span, then the whole blend
 *    (the same pairing, other timing; an encoding each);
 * 4. the option presets above, each a whole new blend;
 * 5. the intrinsic pass, last because its documents need `shapeblend/player/intrinsic`: every
 *    candidate so far (the least-work blend first) whose only fault is a contour crossing
 *    itself, with those contours on the intrinsic vertex path (an edit of its document), then
 *    every contour of the least-work plan intrinsic (an encoding).
 * If none passes, the candidate with the fewest crossing frames is kept (holes keeping their
 * winding first, then an area above 1/4 of the ends'; the least-work blend on a tie), so the
 * result is as orderly as found. The returned document carries `quality`: the final check and
 * the alternatives tried. Documents whose ends already cross are returned unchanged, without
 * `quality` (nothing can be promised about their frames). Ends that cross only because knot
 * removal (options.lean) moved them are first made again with every knot kept.
 *
 * Cost: one analysis (about 7 ms for a glyph) per blend; the alternatives only when needed.
 *
 * Bounded work: each alternative's cost is estimated before it is tried, and one that would take
 * the guard past `budget` work units is skipped (GUARD_BUDGET; recorded in quality.skipped).
 *
 * @param reblend plans and encodes the same shapes with other options
 * @param budget work units the alternatives may take (default GUARD_BUDGET)
 */
export function guardBlend(
  first: PlannedBlend, reblend: (o: ResolvedBlendOptions) => PlannedBlend, budget = GUARD_BUDGET, extras: GuardExtras = {},
): PlannedBlend {
  let firstCheck = check(first);
  if (!firstCheck.q.endsClean && first.plan.options.lean > 0) {
    // Knot removal may pinch a sharp corner of an end past itself (Work Sans "W": a 1-unit
    // segment at its inner apex crosses the next one once the curve moves by 0.7 units). Ends
    // that are clean with every knot kept are the inputs' own: that document is the one judged.
    const full = reblend({ ...first.plan.options, lean: 0 });
    const fullCheck = check(full);
    if (fullCheck.q.endsClean) [first, firstCheck] = [full, fullCheck];
  }
  if (!firstCheck.q.endsClean) return first;
  const tried: QualityV1['tried'] = [];
  const skipped: string[] = [];
  let kept: Candidate = { blend: first, check: firstCheck, change: null };
  // The estimated cost of each kind of alternative (see GUARD_BUDGET).
  const S = segmentsOf(first.doc);
  const screen = SCREEN_TIMES.length * S;
  const encodeAndScreen = ENCODE_UNITS * S + screen;
  const replan = planUnits(first.plan);
  let spent = 0;
  /** Whether an alternative of estimated cost `units` fits in the budget (then it is charged), else it is skipped. */
  const affordable = (change: string, units: number): boolean => {
    if (spent + units > budget) {
      skipped.push(change);
      return false;
    }
    spent += units;
    return true;
  };
  // Contours that could pair but vanish and appear instead: pair them if that is clean too.
  const all = pairAllPairing(first.plan);
  if (all && affordable(all.change, encodeAndScreen)) {
    const b = repaired(first, all.pairs);
    const c = check(b);
    tried.push({ change: all.change, clean: c.q.clean, minAreaRatio: c.minAreaRatio });
    if (c.good) return keepingInk({ blend: b, check: c, change: all.change }, tried, skipped, extras, affordable, encodeAndScreen);
  }
  // Where one end is drawn from the other (needsInk), the ink-keeping candidates come first: the
  // alternatives below judge crossings, not ink, and some (crossing parts fading) keep the body
  // even less. In turn: the common ink laid still under the least-work blend; the runs of
  // outline both ends draw pinned to each other (a new plan), alone and with the common ink
  // under it; the ends cut into pieces of ink (docs/design.md §6.8).
  const firstInk = inkOf(first);
  // The pieces are planned and checked at most once (the ink steps and the weight step may both want them).
  let pieced: Candidate | null | undefined;
  const pieces = () => (pieced === undefined ? (pieced = piecesCandidate(extras, tried, affordable, replan + encodeAndScreen)) : pieced);
  // A clean candidate of line icons that keeps the common ink but lets the line weight drift (a
  // plus whose bar swells into a diamond on the way to a minus, menu bars that melt into an X):
  // the ends cut into pieces of ink instead, where what differs is drawn in or out at its own
  // width, if that keeps the ink and holds the weight.
  const holdingWeight = (b: Candidate): Candidate => {
    const ink = b.check.good ? inkOf(b.blend) : null;
    if (!ink || !ink.lineLike || ink.minSharedKept < MIN_SHARED_KEPT || b.change === PIECES_CHANGE || weightDriftOf(b.blend) <= MAX_WEIGHT_DRIFT) return b;
    const p = pieces();
    const pink = p?.check.good ? inkOf(p.blend) : null;
    if (pink && pink.lineLike && pink.minSharedKept >= MIN_SHARED_KEPT && weightDriftOf(p!.blend) <= MAX_WEIGHT_DRIFT) return p!;
    return b;
  };
  const finish = (b: Candidate) => withQuality(b, tried, skipped, inkOf(b.blend));
  if (firstInk && needsInk(firstInk, extras)) {
    // The first candidate that keeps the common ink and the line weight (MAX_WEIGHT_DRIFT) is
    // kept; failing that, of those that keep the ink, the one whose weight drifts least. In turn: the ends cut into pieces of ink (the body still,
    // what differs drawn in and out in place: the designer's toggle); the common ink laid still
    // under the least-work blend; the runs of outline both ends draw pinned to each other (a new
    // plan), alone and with the common ink under it.
    let fallback: Candidate | null = null;
    const drift = (b: Candidate) => {
      const ink = inkOf(b.blend);
      return ink && ink.lineLike ? weightDriftOf(b.blend) : 0;
    };
    const consider = (b: Candidate | null): boolean => {
      if (!b) return false;
      const ink = b.check.good ? inkOf(b.blend) : null;
      if (!ink || ink.minSharedKept < MIN_SHARED_KEPT) {
        if (!firstCheck.good && b.check.q.endsClean && moreOrderly(b.check, kept.check)) kept = b;
        return false;
      }
      if (drift(b) <= MAX_WEIGHT_DRIFT) return true;
      if (!fallback || drift(b) < drift(fallback)) fallback = b;
      return false;
    };
    const done = (b: Candidate) => finish(holdingWeight(b));
    const under = sharedInkCandidate(first, firstCheck, extras, tried, affordable, encodeAndScreen);
    if (consider(under)) return done(under!);
    if (consider(pieces())) return done(pieces()!);
    if (extras.pinned && affordable(PINNED_CHANGE, replan + encodeAndScreen)) {
      const p = extras.pinned();
      const c = check(p);
      tried.push({ change: PINNED_CHANGE, clean: c.q.clean, minAreaRatio: c.minAreaRatio });
      const pinned: Candidate = { blend: p, check: c, change: PINNED_CHANGE, inkStep: true };
      if (consider(pinned)) return done(pinned);
      const u = sharedInkCandidate(p, c, extras, tried, affordable, encodeAndScreen, PINNED_CHANGE);
      if (consider(u)) return done(u!);
    }
    if (fallback) return done(fallback);
  } else if (firstInk && firstCheck.good && needsIncidentalInk(firstInk, extras)) {
    // Ends that only overlap here and there (menu → close, play → pause, two letters): the
    // least-work blend is the morph, and only the ink both ends paint is laid still under it,
    // kept if it passes and keeps more of that ink (one encoding and check): the ink first, the
    // line weight (which fragments of still ink can lower) second.
    const under = sharedInkCandidate(first, firstCheck, extras, tried, affordable, encodeAndScreen);
    const ink = under?.check.good ? inkOf(under.blend) : null;
    if (under && ink && ink.minSharedKept >= MIN_SHARED_KEPT && ink.minSharedKept > firstInk.minSharedKept) {
      return finish(under);
    }
  }
  // The least-work blend itself, where it keeps the ink (inkOf judges only ends that share ink:
  // the pieces need some).
  if (firstInk && firstCheck.good) {
    const held = holdingWeight({ blend: first, check: firstCheck, change: null });
    if (held.change === PIECES_CHANGE) return finish(held);
  }
  if (!firstCheck.good) {
    // The contour pairs at fault. An alternative that keeps every one of them as it is (the
    // same contours, correspondence and collapse point: the same splines, so the same frames of
    // them) keeps their faults and cannot pass, nor be more orderly than the least-work blend:
    // such pairings, and other vanish spans where no part at fault vanishes, are not made
    // (`futile`). Their units are still charged, so that the budget leaves to what follows what
    // it left before: the guard keeps the same blends, sooner.
    const faulty = faultyPairs(first, firstCheck);
    const attempts: Attempt[] = [
      // The pair-all pairing was tried above.
      ...nextBestPairings(first.plan, PAIRING_ALTERNATIVES).filter((alt) => !alt.constraint.pairAll).map((alt) => ({
        change: alt.change,
        units: encodeAndScreen,
        make: () => repaired(first, alt.pairs),
        ...(faulty && keepsAll(alt.pairs, faulty) ? { futile: true as const } : {}),
      })),
      // Parts that pass through each other fade out and in instead (assignments and encodings,
      // two rounds of them on average).
      ...(mutualCrossings(firstCheck) ? [{ change: FADE_CHANGE, units: 2 * encodeAndScreen, make: () => fadeCrossing(first, firstCheck) }] : []),
      // Other timings of the parts that vanish and appear (if any): only an encoding each.
      ...spanAlternatives(first.plan).map((s) => ({
        change: spanChange(s),
        units: encodeAndScreen,
        make: () => encodedWith(first, { vanishSpan: s }),
        ...(faulty && faulty.every((p) => p.a && p.b) ? { futile: true as const } : {}),
      })),
      // A whole new blend each; soft knots at half the spacing double the spans (four times the lattice).
      ...ALTERNATIVES.filter((alt) => {
        // Soft knots no closer than MIN_SOFT_KNOTS (and none stays none: nothing would change).
        const k = alt.apply(first.plan.options).softKnots;
        return k === first.plan.options.softKnots ? alt !== SOFT_KNOTS : k >= MIN_SOFT_KNOTS;
      }).map((alt) => ({
        change: alt.change,
        units: alt === SOFT_KNOTS ? 4 * replan + 2 * encodeAndScreen : replan + encodeAndScreen,
        make: () => reblend(alt.apply(first.plan.options)),
      })),
    ];
    // Candidates whose only faults are contours crossing themselves: the intrinsic pass below
    // gives those contours the intrinsic path.
    const selfOnly: Candidate[] = selfCrossingOnly(firstCheck) ? [{ blend: first, check: firstCheck, change: null }] : [];
    /** Tries the attempts in order; keeps the first that passes (true) or the most orderly so far. */
    const tryInTurn = (list: Attempt[]): boolean => {
      for (const attempt of list) {
        if (!affordable(attempt.change, attempt.units) || attempt.futile) continue;
        const b = attempt.make();
        const c = check(b);
        tried.push({ change: attempt.change, clean: c.q.clean, minAreaRatio: c.minAreaRatio });
        const cand = { blend: b, check: c, change: attempt.change };
        if (c.good) {
          kept = cand;
          return true;
        }
        if (c.q.endsClean && moreOrderly(c, kept.check)) kept = cand;
        if (selfCrossingOnly(c)) selfOnly.push(cand);
      }
      return false;
    };
    // The intrinsic pass, last because its documents need `shapeblend/player/intrinsic`: each
    // candidate above that only crossed itself, its crossing contours on the intrinsic path (an
    // edit of the document each, no new encoding); then every contour of the least-work plan.
    if (!tryInTurn(attempts)) {
      tryInTurn([
        ...selfOnly.map((cand) => ({
          change: cand.change === null ? SELF_INTRINSIC_FIRST : cand.change + SELF_INTRINSIC,
          units: screen,
          make: () => withIntrinsic(cand.blend, selfCrossing(cand.check)),
        })),
        { change: INTRINSIC_CHANGE, units: encodeAndScreen, make: () => encodedWith(first, { path: 'intrinsic' }) },
      ]);
    }
  }
  return keepingInk(kept, tried, skipped, extras, affordable, encodeAndScreen);
}

/** What the guard may use besides the plan: the shapes' common ink, for the ink-keeping step. */
export interface GuardExtras {
  /** The ink both shapes paint as a shape of its own (canonical frame), or null; called at most once. */
  readonly sharedInk?: () => Shape | null;
  /** The blend planned again with the runs of outline both shapes draw pinned to each other (PlanPins.sharedRuns). */
  readonly pinned?: () => PlannedBlend;
  /** The blend of the ends cut into pieces of ink (shared ink still, each end's own ink vanishing or appearing in place), or null. */
  readonly pieces?: () => PlannedBlend | null;
  /** The shares of each shape's outline that lie on the other's (sharedOutlineShares); called at most once. */
  readonly outlineShares?: () => readonly [number, number];
}

/**
 * The ink-keeping step after the alternatives: where the kept alternative (not the least-work
 * blend, not an ink step's candidate: those had their turn) still loses the common ink
 * (needsInk), the common ink is laid under it as still contours (withSharedInk). That candidate
 * is kept if it passes the check, or if the kept one failed and it is no less orderly. One
 * encoding, a search per contour of the common ink and one analysis, charged like an encoding.
 * The document records the rule judged and the ink of the blend it keeps.
 */
function keepingInk(
  kept: Candidate, tried: QualityV1['tried'], skipped: string[], extras: GuardExtras,
  affordable: (change: string, units: number) => boolean, units: number,
): PlannedBlend {
  let ink = inkOf(kept.blend);
  // The least-work blend had its turn before the alternatives, and an ink step's candidate is one.
  if (ink && kept.change !== null && !kept.inkStep && (needsInk(ink, extras) || needsIncidentalInk(ink, extras))) {
    const b = sharedInkCandidate(kept.blend, kept.check, extras, tried, affordable, units, kept.change);
    if (b && (b.check.good || (!kept.check.good && b.check.q.endsClean && !moreOrderly(kept.check, b.check)))) {
      kept = b;
      ink = inkOf(b.blend);
    }
  }
  return withQuality(kept, tried, skipped, ink);
}

/** The blend of the ends cut into pieces of ink (a plan of the pieces and a check), or null when not affordable or there are none. */
function piecesCandidate(
  extras: GuardExtras, tried: QualityV1['tried'], affordable: (change: string, units: number) => boolean, units: number,
): Candidate | null {
  if (!extras.pieces || !affordable(PIECES_CHANGE, units)) return null;
  const p = extras.pieces();
  if (!p) return null;
  const c = check(p);
  tried.push({ change: PIECES_CHANGE, clean: c.q.clean, minAreaRatio: c.minAreaRatio });
  return { blend: p, check: c, change: PIECES_CHANGE, inkStep: true };
}

/**
 * The blend with the common ink laid still under it (one encoding and check), or null when not
 * affordable or nothing is shared. Its check comes from the check of the blend under it
 * (analyzeOverStill: the moving contours' frames are the same) where it can.
 */
function sharedInkCandidate(
  under: PlannedBlend, underCheck: Check, extras: GuardExtras, tried: QualityV1['tried'],
  affordable: (change: string, units: number) => boolean, units: number, base: string | null = null,
): Candidate | null {
  const change = base === null ? SHARED_INK_FIRST : base + SHARED_INK;
  // Nothing shared, nothing to try (or to charge).
  const common = extras.sharedInk?.() ?? null;
  if (!common || !affordable(change, units)) return null;
  const b = withSharedInk(under, common);
  // Not at the price of a document the decoder would refuse (blend() refuses to write one).
  if (documentNumbers(b.doc) > DEFAULT_DOCUMENT_LIMITS.numbers || b.doc.contours.length > DEFAULT_DOCUMENT_LIMITS.contours) return null;
  const over = analyzeOverStill(canonicalDocument(b), canonicalDocument(under), underCheck.q);
  const c = over ? verdict(over) : check(b);
  tried.push({ change, clean: c.q.clean, minAreaRatio: c.minAreaRatio });
  return { blend: b, check: c, change, inkStep: true };
}

/**
 * Whether a blend's ends are drawn one from the other (the ink both paint is at least NEAR_SHARE
 * of the larger end's, and one end draws at least OUTLINE_SHARE of its outline on the other's):
 * then their common ink is the body a toggle keeps still. Elsewhere it is incidental overlap.
 */
export function endsNearlyAlike(b: PlannedBlend, extras: GuardExtras): boolean {
  const ink = inkOf(b);
  return ink !== null && drawnOneFromOther(ink, extras);
}

/** endsNearlyAlike on a judged ink: NEAR_SHARE of the ink, then OUTLINE_SHARE of the outline (read only if the first holds). */
function drawnOneFromOther(ink: GuardInk, extras: GuardExtras): boolean {
  if (!nearlyAlike(ink)) return false;
  const shares = extras.outlineShares?.();
  return shares === undefined || Math.max(shares[0], shares[1]) >= OUTLINE_SHARE;
}

/** Whether the ends are nearly alike (NEAR_SHARE) but a frame keeps too little of their common ink, and the guard can lay it still. */
function needsInk(ink: GuardInk, extras: GuardExtras): boolean {
  return extras.sharedInk !== undefined && ink.minSharedKept < TRY_BELOW && drawnOneFromOther(ink, extras);
}

/**
 * Whether the ends share ink (the measure applies: judgeInk's SHARED_INK_MIN_FRACTION of the
 * smaller end) but are not nearly alike, and a frame keeps too little of it: only the common
 * ink laid still under the blend is tried for those (needsInk's other steps re-plan, for ends
 * drawn from one another).
 */
function needsIncidentalInk(ink: GuardInk, extras: GuardExtras): boolean {
  return extras.sharedInk !== undefined && ink.sharedApplies && ink.minSharedKept < TRY_BELOW && !needsInk(ink, extras);
}

/**
 * The ink of a blend (judgeInk) at the guard's 9 screening frames t = 0.1 … 0.9, on a lattice of
 * GUARD_INK_RESOLUTION lines, where the shared-ink rule applies: the ends share ink
 * (SHARED_INK_MIN_FRACTION of the smaller end's). The ends are judged first, alone (two scans),
 * so that ends sharing next to nothing cost no frame scan. Stroked centre lines are judged as
 * the strokes they paint. Null where the rule does not apply. The line weight measured with it
 * decides between ink-keeping candidates (MAX_WEIGHT_DRIFT) and is recorded.
 */
function inkOf(b: PlannedBlend): GuardInk | null {
  const hit = inks.get(b);
  if (hit !== undefined) return hit;
  const ink = inkJudgement(b);
  inks.set(b, ink);
  return ink;
}

/**
 * A candidate's ink as the guard reads it (judgeInk's fields of the same names): painted when
 * first asked for, weighed (the line weight of every frame, a distance transform each) only when
 * its weight drift is first read: most candidates are decided by their shared ink alone.
 */
interface GuardInk {
  readonly sharedApplies: boolean;
  readonly sharedArea: number;
  readonly areaFrom: number;
  readonly areaTo: number;
  readonly minSharedKept: number;
  readonly lineLike: boolean;
  readonly maxWeightDrift: number;
}

/** The guard's ink judgements, per candidate (a candidate is judged once, whichever step asks). */
const inks = new WeakMap<PlannedBlend, GuardInk | null>();

/**
 * Lattice lines of the guard's ink judgements: half the default, so a 2-unit line of a 24-unit
 * icon is still about 10 lines wide, at about half the cost per frame.
 */
const GUARD_INK_RESOLUTION = 128;

/**
 * A candidate's ink judged on the guard's lattice and frames, or null where the ends share too
 * little ink or an open contour of a fill leaves nothing to paint. The line weight is the mean
 * local thickness (docs/design.md §9.1), measured only where the ends are band-like.
 */
function inkJudgement(b: PlannedBlend): GuardInk | null {
  const doc = canonicalDocument(b);
  // A stroke document's ink is its stroked centre lines, at its width in the canonical frame.
  const s = doc.stroke;
  const stroke = s ? { width: [s.width[0] * b.plan.frame.scale, s.width[1] * b.plan.frame.scale] as const, cap: s.cap, join: s.join } : undefined;
  if (!stroke && doc.contours.some((c) => !c.closed)) return null;
  const frameAt = framesOf(doc);
  const from = frameAt(0), to = frameAt(1);
  const options = { fillRule: doc.fillRule, resolution: GUARD_INK_RESOLUTION, ...(stroke ? { stroke } : {}) };
  // Null as soon as the ends are found to share too little (before any weight or frame).
  const p = paintSharedInk(from, to, frameAt, { ...options, times: SCREEN_TIMES });
  if (!p) return null;
  let drift: number | undefined;
  return {
    sharedApplies: p.sharedApplies, sharedArea: p.sharedArea, areaFrom: p.from.area, areaTo: p.to.area,
    minSharedKept: p.minSharedKept, lineLike: p.lineLike,
    get maxWeightDrift() {
      return (drift ??= maxWeightDriftOf(p));
    },
  };
}

/** The largest drift of a candidate's line weight over the guard's frames (0 where the ends are not band-like or share no ink). */
function weightDriftOf(b: PlannedBlend): number {
  const ink = inkOf(b);
  return ink && ink.lineLike ? ink.maxWeightDrift : 0;
}

/** Whether the ends share at least NEAR_SHARE of the larger end's ink. */
function nearlyAlike(ink: GuardInk): boolean {
  return ink.sharedApplies && ink.sharedArea >= NEAR_SHARE * Math.max(ink.areaFrom, ink.areaTo);
}

/** An alternative the guard may try: what it changes, its estimated cost in work units, and how to make it. */
interface Attempt {
  readonly change: string;
  readonly units: number;
  readonly make: () => PlannedBlend;
  /** It keeps every pair at fault as it is, so it would fail: charged, not made (see guardBlend). */
  readonly futile?: true;
}

/**
 * Other vanish spans to try: half the span (parts out of the way sooner) and the whole blend
 * (the slowest growth, for parts whose neighbours keep clear of them anyway).
 */
function spanAlternatives(plan: BlendPlan): number[] {
  if (plan.pairs.every((p) => p.a && p.b)) return [];
  const s = plan.options.vanishSpan;
  return [...new Set([Math.round((s / 2) * 1000) / 1000, 1])].filter((x) => x !== s);
}

/**
 * The contour pairs of a blend's faults in a check (every contour of a crossing or a flip, in
 * the frames analysed), or null where the area collapses (then any part may be the cause).
 */
function faultyPairs(b: PlannedBlend, c: Check): ContourPairing[] | null {
  if (!keepsArea(c)) return null;
  const ks = new Set<number>();
  for (const f of c.q.frames) {
    for (const x of f.crossings) for (const k of x.contours) ks.add(k);
    for (const k of f.flipped) ks.add(k);
  }
  if (ks.size === 0) return null;
  return [...ks].map((k) => b.plan.pairs[k]);
}

/** Whether a pairing keeps every one of these pairs as it is: the same contours, correspondence and collapse point. */
function keepsAll(pairs: readonly ContourPairing[], kept: readonly ContourPairing[]): boolean {
  const same = (x: ContourPairing, y: ContourPairing) => x.a === y.a && x.b === y.b && x.corr === y.corr && x.keep?.[0] === y.keep?.[0] && x.keep?.[1] === y.keep?.[1]
    && x.point?.[0] === y.point?.[0] && x.point?.[1] === y.point?.[1];
  return kept.every((k) => pairs.some((p) => same(p, k)));
}

/** Whether a check's only faults are contours crossing themselves (ends clean, holes kept, area kept). */
function selfCrossingOnly(c: Check): boolean {
  return c.q.endsClean && c.q.holesKeepWinding && keepsArea(c) && !c.q.clean && !mutualCrossings(c);
}

/** The contours that cross themselves in some frame of a check. */
function selfCrossing(c: Check): Set<number> {
  return new Set(c.q.frames.flatMap((f) => f.crossings.filter((x) => x.contours[0] === x.contours[1]).map((x) => x.contours[0])));
}

/** The same blend with the listed contours on the intrinsic vertex path (the plan unchanged). */
function withIntrinsic(b: PlannedBlend, contours: Set<number>): PlannedBlend {
  return { plan: b.plan, doc: { ...b.doc, contours: b.doc.contours.map((c, k) => (contours.has(k) ? { ...c, path: 'intrinsic' } : c)) } };
}

/** Rounds of fadeCrossing: unpairing some parts can make others cross. */
const FADE_ROUNDS = 3;

/** Whether some frame has two contours crossing each other. */
function mutualCrossings(c: Check): boolean {
  return c.q.frames.some((f) => f.crossings.some((x) => x.contours[0] !== x.contours[1]));
}

/**
 * The blend in which, for every two contours crossing each other in some frame, the smaller
 * one's matched pair (if it is one) is split, both its parts left without partner, so they
 * vanish and appear in their time windows instead of passing through each other; repeated while
 * new mutual crossings appear (at most FADE_ROUNDS times).
 */
function fadeCrossing(first: PlannedBlend, c: Check): PlannedBlend {
  const { from, to } = first.plan;
  const unpairA = new Set<number>(), unpairB = new Set<number>();
  let blend = first;
  let last = c;
  for (let round = 0; round < FADE_ROUNDS; round++) {
    let grew = false;
    // A document contour's pair, and its size: both ends' arc length.
    const pairOf = (k: number) => blend.plan.pairs[k];
    const size = (k: number) => (pairOf(k).a?.length ?? 0) + (pairOf(k).b?.length ?? 0);
    for (const f of last.q.frames) {
      for (const x of f.crossings) {
        if (x.contours[0] === x.contours[1]) continue;
        // The smaller of the two parts gives way.
        const [k0, k1] = x.contours;
        const p = pairOf(size(k0) <= size(k1) ? k0 : k1);
        if (!p?.a || !p.b || blend.plan.pairing.forced.has(p.a.index) || unpairA.has(p.a.index)) continue;
        unpairA.add(p.a.index);
        unpairB.add(p.b.index);
        grew = true;
      }
    }
    if (!grew) break;
    const forbid: Array<[number, number]> = [];
    for (const a of from) for (const b of to) if (unpairA.has(a.index) || unpairB.has(b.index)) forbid.push([a.index, b.index]);
    blend = repaired(first, pairingWithout(first.plan, forbid));
    last = check(blend);
  }
  return blend;
}

/** The blend of the same plan with some options changed that need no new search (timing, vertex path): an encoding. */
function encodedWith(first: PlannedBlend, change: Partial<ResolvedBlendOptions>): PlannedBlend {
  const plan = { ...first.plan, options: { ...first.plan.options, ...change } };
  return { plan, doc: encodeBlend(plan) };
}

/** The blend of the same plan with other pairs: no new search, only an encoding. */
function repaired(first: PlannedBlend, pairs: ContourPairing[]): PlannedBlend {
  const plan = withPairs(first.plan, pairs);
  return { plan, doc: encodeBlend(plan) };
}

/** The kept candidate's document with the guard's record. */
function withQuality(kept: Candidate, tried: QualityV1['tried'], skipped: string[], ink: GuardInk | null): PlannedBlend {
  // A candidate that failed the screening was judged on 9 frames: the record is of all 19.
  if (kept.check.q.frames.length < ALL_TIMES.length) {
    const doc = canonicalDocument(kept.blend);
    kept = { ...kept, check: verdict(withStrokeArea(doc, analyzeBlend(doc, { ink: false }))) };
  }
  return {
    plan: kept.blend.plan,
    doc: {
      ...kept.blend.doc,
      quality: {
        clean: kept.check.q.clean,
        minAreaRatio: kept.check.minAreaRatio,
        holesKeepWinding: kept.check.q.holesKeepWinding,
        tried,
        ...(skipped.length > 0 ? { skipped } : {}),
        chosen: kept.change,
        fillRule: kept.blend.doc.fillRule,
        ...(ink ? { ink: inkRecord(ink, kept.blend) } : {}),
      },
    },
  };
}

/** The document's record of a judgement: four significant digits, null where a measure does not apply. */
function inkRecord(ink: GuardInk, b: PlannedBlend): InkV1 {
  return {
    sharedKept: ink.sharedApplies ? Number(ink.minSharedKept.toPrecision(4)) : null,
    weightDrift: ink.lineLike ? Number(weightDriftOf(b).toPrecision(4)) : null,
  };
}

/**
 * Whether check `a` is strictly more orderly than `b`: holes kept first, then an area that does
 * not collapse (a shape that shrinks to nothing while its partner grows from nothing crosses
 * little, but is no blend), then fewer crossing frames.
 */
function moreOrderly(a: Check, b: Check): boolean {
  if (a.q.holesKeepWinding !== b.q.holesKeepWinding) return a.q.holesKeepWinding;
  if (keepsArea(a) !== keepsArea(b)) return keepsArea(a);
  return crossingFrames(a) < crossingFrames(b);
}

/** Whether no sampled frame's area falls below MIN_AREA_RATIO of the ends'. */
function keepsArea(c: Check): boolean {
  return !(c.minAreaRatio !== null && c.minAreaRatio < MIN_AREA_RATIO);
}

/** Sampled frames with any crossing (self or between contours). */
function crossingFrames(c: Check): number {
  return c.q.frames.filter((f) => !f.clean).length;
}
