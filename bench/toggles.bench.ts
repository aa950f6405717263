// The toggle benchmark (issue 21): the pairs of bench/toggles.ts judged by the ink rules
// (src/analyze/ink.ts) for shapeblend, GSAP MorphSVG (under jsdom, bench/gsap-peer.ts) and
// flubber 0.4.2 in the same run, one table per half (tune, held-out):
//  - shared ink kept: the share of the ink both ends paint that a frame still paints, least
//    over t = 0.05 … 0.95 (a pair passes when it keeps ≥ 90 % in every frame);
//  - line-weight drift of line icons (pairs whose ends the judge finds line-like): the largest
//    relative difference over the frames between a frame's line weight (the mean local
//    thickness, src/analyze/line-weight.ts) and the weight interpolated between the ends (a pair
//    passes within 15 %); the same by the earlier measure, 2·area/perimeter, on its own line;
//  - counters kept: the share of the unpainted space both ends enclose (an "o"'s inside, a
//    ring's) that a frame leaves unpainted, least over the frames (a pair passes at ≥ 90 %):
//    a line icon that melts into a blob closes them while keeping all its ink;
//  - clean: no crossing in any frame under the fill rule (under nonzero, outlines of the same
//    orientation overlapping are overlaps, not crossings), for pairs whose ends are clean;
//  - blend() median ms against GSAP's preparation (tween creation and first render).
// Every method's frames are judged by the same judgeInk against the same input ends. Stroke
// pairs (fill="none" line icons, read as centre lines) are judged as the strokes they draw:
// the centre lines stroked at the frame's width, (1 − t)·w₀ + t·w₁, with the files' caps and
// joins; crossing centre lines are no fault, so stroke pairs do not count in "clean".
// Run: npm run bench toggles (node scripts/run-bench.mjs toggles). TOGGLE_HALF=tune runs one
// half and writes nothing but bench/.out. Every pair is caught: one that throws is recorded as
// failed with its message and the run goes on.
import { readFileSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { Resvg } from '@resvg/resvg-js';
import { analyzeBlend } from '../src/analyze/analyze-blend.js';
import { analyzeFrame } from '../src/analyze/analyze-frame.js';
import { judgeInk, type InkJudgement, type InkJudgeOptions } from '../src/analyze/ink.js';
import type { FrameAnalysis } from '../src/analyze/types.js';
import { blend } from '../src/blend/blend.js';
import { readSvg } from '../src/cli/input/read-svg.js';
import { contactSheet } from '../src/cli/render/contact-sheet.js';
import type { BlendDocumentV1 } from '../src/format/types.js';
import { pathAt } from '../src/player/index.js';
import { intrinsic } from '../src/player/intrinsic.js';
import { buildShape } from '../src/shape/build-shape.js';
import type { CubicContour } from '../src/shape/types.js';
import { parsePath } from '../src/svg/parse-path.js';
import { contoursToPathData } from '../src/svg/serialize.js';
import { shapeFromPathData } from '../src/svg/shape-from-path-data.js';
import { GSAP_VERSION, timedGsapMorph } from './gsap-peer.js';
import { median, table, timeMs, writeResults } from './harness.js';
import { BOX, isLoaded, loadIcon, type IconLoad } from './icon-sets.js';
import { flubberInterpolators, TIMES } from './judge.js';
import {
  KINDS, missingToggleFiles, TOGGLE_PAIRS, toggleProvenance,
  type Style, type ToggleHalf, type ToggleKind, type TogglePair, type ToggleSet,
} from './toggles.js';

const missing = missingToggleFiles();
if (missing.length > 0) throw new Error(`toggles: ${missing.length} corpus files are not in node_modules (npm ci?): ${missing.join(', ')}`);

const METHODS = ['shapeblend', 'gsap', 'flubber'] as const;
type Method = (typeof METHODS)[number];
const HALVES: ToggleHalf[] = ['tune', 'held-out'];
/** A pair keeps its shared ink when every frame keeps at least this share of it. */
const INK_KEPT = 0.9;
/** A pair keeps its counters open when every frame leaves at least this share of the counters both ends enclose unpainted. */
const COUNTERS_KEPT = 0.9;
/** A line icon keeps its weight when no frame's weight is off the interpolated one by more than this. */
const WEIGHT_DRIFT = 0.15;
/** One timed call per measurement, after one untimed: 2 cores shared by several jobs. */
const RUNS = 1, WARMUP = 0;
const FILL_RULE = 'nonzero' as const;

const ONLY_HALF = process.env.TOGGLE_HALF as ToggleHalf | undefined;
if (ONLY_HALF && !HALVES.includes(ONLY_HALF)) throw new Error(`TOGGLE_HALF must be tune or held-out, got ${ONLY_HALF}`);
const RUN_PAIRS = ONLY_HALF ? TOGGLE_PAIRS.filter((p) => p.half === ONLY_HALF) : TOGGLE_PAIRS;

const message = (e: unknown) => (e instanceof Error ? `${e.name}: ${e.message}` : String(e));

// analyzeFrame with the fill rule (ink rules: same-orientation overlaps under nonzero are `overlaps`).
type FrameJudge = (c: readonly CubicContour[], d: readonly number[], o: { fillRule: 'nonzero' | 'evenodd' }) => FrameAnalysis & { overlaps?: number };
const frameJudge = analyzeFrame as unknown as FrameJudge;

// ---------------------------------------------------------------------------------------------
// Loading (icons mapped onto the 0 … 1000 box by bench/icon-sets.ts's loader)

interface Stroke { width: number; cap: 'butt' | 'round' | 'square'; join: 'miter' | 'round' | 'bevel' }
const loads = new Map<string, IconLoad>();
const strokes = new Map<string, Stroke | null>();
function load(f: string): IconLoad {
  let r = loads.get(f);
  if (!r) {
    loads.set(f, (r = loadIcon(f)));
    // The stroke of a line icon, in box units (loadIcon keeps only the path data).
    let s: Stroke | null = null;
    try {
      const read = readSvg(readFileSync(resolve(process.cwd(), 'node_modules', f), 'utf8'), f);
      if (read.paint === 'stroke' && read.stroke && read.viewBox) s = { ...read.stroke, width: (read.stroke.width * BOX) / Math.max(read.viewBox[2], read.viewBox[3]) };
    } catch { /* loadIcon has the error */ }
    strokes.set(f, s);
  }
  return r;
}

// ---------------------------------------------------------------------------------------------
// The methods

/** A method's outcome on one pair. */
interface Outcome {
  ok: boolean;
  /** Why it declined (flubber: contour counts differ, both > 1), or null. */
  declined: string | null;
  failed: string | null;
  minSharedKept: number;
  minSharedKeptAt: number;
  sharedApplies: boolean;
  /** The share of the counters both ends enclose left open, least over the frames (judgeInk's minCountersKept). */
  minCountersKept: number;
  countersApply: boolean;
  lineLike: boolean;
  maxWeightDrift: number;
  maxWeightDriftAt: number;
  /** The drift by 2·area/perimeter (the measure of earlier runs). */
  maxPerimeterWeightDrift: number;
  /** The drift against the weight interpolated between the ends (the thickness measure of earlier runs). */
  maxInterpolatedWeightDrift: number;
  /** No crossing in any frame under the fill rule (null for stroke pairs: not judged). */
  clean: boolean | null;
  /** Frames with a crossing (null for stroke pairs). */
  crossingFrames: number | null;
  /** Same-orientation overlaps summed over the frames (counted, not faults), when the analysis reports them. */
  overlaps: number | null;
  /** Preparation time, ms: blend() for shapeblend, the tween's creation and first render for GSAP, interpolate*() for flubber. */
  prepMs: number;
  /** shapeblend on filled pairs: the guard blended the bands by their centre lines (a stroke document); absent elsewhere. */
  centreLines?: boolean;
}

const failedOutcome = (failed: string | null, declined: string | null = null): Outcome => ({
  ok: false, declined, failed, minSharedKept: NaN, minSharedKeptAt: NaN, sharedApplies: false, minCountersKept: NaN, countersApply: false, lineLike: false,
  maxWeightDrift: NaN, maxWeightDriftAt: NaN, maxPerimeterWeightDrift: NaN, maxInterpolatedWeightDrift: NaN, clean: null, crossingFrames: null, overlaps: null, prepMs: NaN,
});

function fromInk(j: InkJudgement): Pick<Outcome, 'minSharedKept' | 'minSharedKeptAt' | 'sharedApplies' | 'minCountersKept' | 'countersApply' | 'lineLike' | 'maxWeightDrift' | 'maxWeightDriftAt' | 'maxPerimeterWeightDrift' | 'maxInterpolatedWeightDrift'> {
  return { minSharedKept: j.minSharedKept, minSharedKeptAt: j.minSharedKeptAt, sharedApplies: j.sharedApplies, minCountersKept: j.minCountersKept, countersApply: j.countersApply, lineLike: j.lineLike, maxWeightDrift: j.maxWeightDrift, maxWeightDriftAt: j.maxWeightDriftAt, maxPerimeterWeightDrift: j.maxPerimeterWeightDrift, maxInterpolatedWeightDrift: j.maxInterpolatedWeightDrift };
}

/** Crossings over frames given as contours (the peers), each frame's depths by containment. */
function judgeClean(frameAt: (t: number) => CubicContour[]): Pick<Outcome, 'clean' | 'crossingFrames' | 'overlaps'> {
  let crossingFrames = 0, overlaps: number | null = null;
  for (const t of TIMES) {
    const cs = frameAt(t);
    const r = frameJudge(cs, buildShape(cs, FILL_RULE).contours.map((c) => c.depth), { fillRule: FILL_RULE });
    if (!r.clean) crossingFrames++;
    if (typeof r.overlaps === 'number') overlaps = (overlaps ?? 0) + r.overlaps;
  }
  return { clean: crossingFrames === 0, crossingFrames, overlaps };
}

interface Ends { from: string; to: string; stroke: [Stroke, Stroke] | null }

/** judgeInk's options for a pair: its fill rule, or the stroke (widths at the ends, cap, join) its centre lines are drawn with. */
const inkOptions = (e: Ends): InkJudgeOptions => (e.stroke
  ? { fillRule: FILL_RULE, times: TIMES, stroke: { width: [e.stroke[0].width, e.stroke[1].width], cap: e.stroke[0].cap, join: e.stroke[0].join } }
  : { fillRule: FILL_RULE, times: TIMES });

/** The ink of frames given as path data per t, judged against the input ends (the same judge for every method). */
function inkOf(e: Ends, frameAt: (t: number) => string): InkJudgement {
  return judgeInk(parsePath(e.from), parsePath(e.to), (t) => parsePath(frameAt(t)), inkOptions(e));
}

/** shapeblend: blend(), its frames through the player (intrinsic paths included), crossings by the document's analysis. */
function shapeblendRun(e: Ends, keep: (doc: BlendDocumentV1, analysisInk: InkJudgement | null) => void): Outcome {
  const options = e.stroke
    ? { paint: 'stroke' as const, stroke: { width: [e.stroke[0].width, e.stroke[1].width] as [number, number], cap: e.stroke[0].cap, join: e.stroke[0].join } }
    : {};
  let doc = blend(e.from, e.to, options);
  const prepMs = timeMs(() => (doc = blend(e.from, e.to, options)), RUNS, WARMUP);
  // A filled pair blended by its centre lines (docs/design.md §6.9) draws strokes: its frames
  // are judged as the strokes they paint, against the ink the filled inputs paint.
  const s = !e.stroke ? doc.stroke : undefined;
  const j = s
    ? judgeInk(parsePath(e.from), parsePath(e.to), (t) => parsePath(pathAt(doc, t, { intrinsic })), { fillRule: FILL_RULE, times: TIMES, stroke: { width: s.width, cap: s.cap, join: s.join }, filledEnds: true })
    : inkOf(e, (t) => pathAt(doc, t, { intrinsic }));
  if (e.stroke) {
    keep(doc, null);
    return { ok: true, declined: null, failed: null, ...fromInk(j), clean: null, crossingFrames: null, overlaps: null, prepMs };
  }
  const q = analyzeBlend(doc) as ReturnType<typeof analyzeBlend> & { ink?: InkJudgement };
  keep(doc, q.ink ?? null);
  const overlapsOf = (f: object) => (f as { overlaps?: unknown }).overlaps;
  return {
    ok: true, declined: null, failed: null, ...fromInk(j),
    clean: q.clean, crossingFrames: q.frames.filter((f) => !f.clean).length,
    overlaps: q.frames.reduce<number | null>((n, f) => { const o = overlapsOf(f); return typeof o === 'number' ? (n ?? 0) + o : n; }, null),
    prepMs,
    ...(s ? { centreLines: true } : {}),
  };
}

/** Judges a peer's frames (path data per t) by the same rules. */
function judgePeer(e: Ends, frameAt: (t: number) => string, prepMs: number): Outcome {
  const j = inkOf(e, frameAt);
  if (e.stroke) return { ok: true, declined: null, failed: null, ...fromInk(j), clean: null, crossingFrames: null, overlaps: null, prepMs };
  return { ok: true, declined: null, failed: null, ...fromInk(j), ...judgeClean((t) => parsePath(frameAt(t))), prepMs };
}

/** GSAP MorphSVG, as bench/judge.ts runs it: one tween of the whole path, `shapeIndex: 'auto'`. */
function gsapRun(e: Ends): Outcome {
  const { prepMs, morph: m } = timedGsapMorph(e.from, e.to, RUNS, WARMUP);
  const frames = new Map(TIMES.map((t) => [t, m.at(t)]));
  m.kill();
  return judgePeer(e, (t) => frames.get(t)!, prepMs);
}

/** flubber as its README recommends (as bench/judge.ts runs it): interpolate, interpolateAll, separate / combine. */
function flubberRun(e: Ends): Outcome {
  const ringsOf = (d: string) => shapeFromPathData(d).contours.map((c) => contoursToPathData([c]));
  const ra = e.stroke ? parsePath(e.from).map((c) => contoursToPathData([c])) : ringsOf(e.from);
  const rb = e.stroke ? parsePath(e.to).map((c) => contoursToPathData([c])) : ringsOf(e.to);
  const make = () => flubberInterpolators(ra, rb);
  let f = make();
  if (!f) return failedOutcome(null, `declined (contour counts ${ra.length} and ${rb.length}, both > 1)`);
  const prepMs = timeMs(() => (f = make()), RUNS, WARMUP);
  const fs = f as Array<(t: number) => string>;
  return judgePeer(e, (t) => fs.map((g) => g(t)).join(' '), prepMs);
}

function run(f: () => Outcome): Outcome {
  try {
    return f();
  } catch (e) {
    return failedOutcome(message(e));
  }
}

// ---------------------------------------------------------------------------------------------
// The pairs

interface ToggleRecord {
  name: string; kind: ToggleKind; set: ToggleSet; style: Style; lineIcon: boolean; half: ToggleHalf; from: string; to: string;
  paint: 'fill' | 'stroke' | null;
  loadError: string | null;
  /** Contours of each end (null if it did not load). */
  contours: { from: number; to: number } | null;
  /** Neither end crosses under the fill rule (null for stroke pairs: not judged). */
  endsClean: boolean | null;
  results: Record<Method, Outcome>;
}

const docs = new Map<string, BlendDocumentV1>();
/** analyzeBlend(doc).ink's least shared ink kept (the document's own ends), when the analysis reports ink: a cross-check of the bench's judgeInk. */
const analysisInk = new Map<string, number>();

function judgePair(p: TogglePair): ToggleRecord {
  const a = load(p.from), b = load(p.to);
  const base = { name: p.name, kind: p.kind, set: p.set, style: p.style, lineIcon: p.lineIcon, half: p.half, from: p.from, to: p.to };
  if (!isLoaded(a) || !isLoaded(b)) {
    const why = [a, b].flatMap((x) => (isLoaded(x) ? [] : [x.error])).join(' / ');
    const f = failedOutcome(`load: ${why}`);
    return { ...base, paint: null, loadError: why, contours: null, endsClean: null, results: { shapeblend: f, gsap: f, flubber: f } };
  }
  if (a.paint !== b.paint) {
    const why = `paint differs: ${a.paint} → ${b.paint}`;
    const f = failedOutcome(why);
    return { ...base, paint: null, loadError: why, contours: null, endsClean: null, results: { shapeblend: f, gsap: f, flubber: f } };
  }
  const sa = strokes.get(p.from), sb = strokes.get(p.to);
  const e: Ends = { from: a.d, to: b.d, stroke: a.paint === 'stroke' && sa && sb ? [sa, sb] : null };
  let endsClean: boolean | null = null;
  if (!e.stroke) {
    endsClean = [a.d, b.d].every((d) => {
      const s = buildShape(parsePath(d), FILL_RULE);
      return frameJudge(s.contours, s.contours.map((c) => c.depth), { fillRule: FILL_RULE }).clean;
    });
  }
  return {
    ...base, paint: a.paint, loadError: null, contours: { from: a.contours, to: b.contours }, endsClean,
    results: {
      shapeblend: run(() => shapeblendRun(e, (doc, ink) => { docs.set(p.name, doc); if (ink) analysisInk.set(p.name, ink.minSharedKept); })),
      gsap: run(() => gsapRun(e)),
      flubber: run(() => flubberRun(e)),
    },
  };
}

const t0 = performance.now();
const records: ToggleRecord[] = [];
for (const [i, p] of RUN_PAIRS.entries()) {
  records.push(judgePair(p));
  if ((i + 1) % 20 === 0 || i + 1 === RUN_PAIRS.length) console.error(`  toggles ${i + 1}/${RUN_PAIRS.length} (${((performance.now() - t0) / 1000).toFixed(0)} s)`);
}

// ---------------------------------------------------------------------------------------------
// Figures

const frac = (n: number, d: number) => `${n}/${d}`;
const pct = (n: number, d: number) => (d ? `${((100 * n) / d).toFixed(0)}%` : '–');

/** Whether the pair's shared ink is judged: the ends share ink (the same for every method; any method that ran says). */
const inkApplies = (r: ToggleRecord) => METHODS.some((m) => r.results[m].ok && r.results[m].sharedApplies);
/** Whether the pair's line weight is judged: a line icon (by its set; outlined or stroked) whose ends the judge finds line-like. */
const weightApplies = (r: ToggleRecord) => r.lineIcon && METHODS.some((m) => r.results[m].ok && r.results[m].lineLike);
const cleanApplies = (r: ToggleRecord) => r.paint === 'fill' && r.endsClean === true;
/** Whether the pair's counters are judged: the ends enclose counters that overlap (the same for every method). */
const countersApply = (r: ToggleRecord) => METHODS.some((m) => r.results[m].ok && r.results[m].countersApply);

const inkOk = (o: Outcome) => o.ok && o.minSharedKept >= INK_KEPT;
const weightOk = (o: Outcome) => o.ok && o.maxWeightDrift <= WEIGHT_DRIFT;
const cleanOk = (o: Outcome) => o.ok && o.clean === true;
const countersOk = (o: Outcome) => o.ok && o.minCountersKept >= COUNTERS_KEPT;

function summary(rs: ToggleRecord[], m: Method) {
  const ink = rs.filter(inkApplies), weight = rs.filter(weightApplies), clean = rs.filter(cleanApplies), counters = rs.filter(countersApply);
  const ran = rs.filter((r) => r.results[m].ok);
  return {
    pairs: rs.length,
    inkPairs: ink.length,
    inkKept: ink.filter((r) => inkOk(r.results[m])).length,
    medianMinSharedKept: median(ink.filter((r) => r.results[m].ok).map((r) => r.results[m].minSharedKept)),
    weightPairs: weight.length,
    weightKept: weight.filter((r) => weightOk(r.results[m])).length,
    weightKeptByPerimeter: weight.filter((r) => r.results[m].ok && r.results[m].maxPerimeterWeightDrift <= WEIGHT_DRIFT).length,
    weightKeptInterpolated: weight.filter((r) => r.results[m].ok && r.results[m].maxInterpolatedWeightDrift <= WEIGHT_DRIFT).length,
    medianMaxWeightDrift: median(weight.filter((r) => r.results[m].ok).map((r) => r.results[m].maxWeightDrift)),
    countersPairs: counters.length,
    countersKept: counters.filter((r) => countersOk(r.results[m])).length,
    cleanPairs: clean.length,
    clean: clean.filter((r) => cleanOk(r.results[m])).length,
    declined: rs.filter((r) => r.results[m].declined !== null).length,
    failed: rs.filter((r) => r.results[m].failed !== null).length,
    prepMs: median(ran.map((r) => r.results[m].prepMs)),
    prepMsFilled: median(ran.filter((r) => r.paint === 'fill').map((r) => r.results[m].prepMs)),
    prepMsSlowest: Math.max(...ran.map((r) => r.results[m].prepMs)),
  };
}
type Summary = ReturnType<typeof summary>;

/**
 * The kinds by how the ends relate: drawn one from the other (a toggle's body both share), or
 * overlapping here and there (two drawings whose lines cross: the guard keeps the common ink
 * only of the first, docs/design.md §6.8–6.9).
 */
const GROUPS: Record<'drawn one from the other' | 'overlapping here and there', readonly ToggleKind[]> = {
  'drawn one from the other': ['off', 'badge', 'lock', 'fill'],
  'overlapping here and there': ['menu-close', 'media', 'symbols', 'chevron', 'theme'],
};
const halves = ONLY_HALF ? [ONLY_HALF] : HALVES;
const groupSummaries = Object.fromEntries(halves.map((h) => [h, Object.fromEntries(Object.entries(GROUPS).map(([g, kinds]) => [g,
  Object.fromEntries(METHODS.map((m) => [m, summary(records.filter((r) => r.half === h && kinds.includes(r.kind)), m)]))]))]));
const centreLineDocs = Object.fromEntries(halves.map((h) => [h, records.filter((r) => r.half === h && r.results.shapeblend.centreLines).length]));
const summaries = Object.fromEntries(halves.map((h) => [h, Object.fromEntries(METHODS.map((m) => [m, summary(records.filter((r) => r.half === h), m)]))])) as Record<ToggleHalf, Record<Method, Summary>>;

console.log(`Toggle corpus (bench/toggles.ts): ${TOGGLE_PAIRS.length} pairs, by kind and half.\n`);
table(['kind', 'tune', 'held-out', 'total', 'sets'], KINDS.map((k) => {
  const ps = TOGGLE_PAIRS.filter((p) => p.kind === k);
  return [k, ...HALVES.map((h) => ps.filter((p) => p.half === h).length), ps.length, new Set(ps.map((p) => p.set)).size];
}));
const SETS = [...new Set(TOGGLE_PAIRS.map((p) => p.set))];
table(['set', 'style', 'tune', 'held-out', 'total'], SETS.map((s) => {
  const ps = TOGGLE_PAIRS.filter((p) => p.set === s);
  return [s, ps[0].style, ...HALVES.map((h) => ps.filter((p) => p.half === h).length), ps.length];
}));

// Only the tune half is printed: the held-out half's figures and its sheet go to
// bench/results/ (toggles.json, toggles-worst-held-out.png), so that whoever tunes on this
// output does not see them. TOGGLE_HALF=held-out prints it.
const printed: ToggleHalf[] = ONLY_HALF ? [ONLY_HALF] : ['tune'];
const gsapName = `GSAP MorphSVG ${GSAP_VERSION}`;
for (const h of printed) {
  const s = summaries[h];
  const n = records.filter((r) => r.half === h).length;
  console.log(`${h} half: ${n} pairs, ${TIMES.length} frames t = 0.05 … 0.95, icons in a 0 … ${BOX} box, fill rule ${FILL_RULE}.\n`);
  table(['', 'shapeblend', gsapName, 'flubber 0.4.2'], [
    [`shared ink ≥ ${100 * INK_KEPT}% in every frame (pairs whose ends share ink; target ≥ 90%)`, ...METHODS.map((m) => `${frac(s[m].inkKept, s[m].inkPairs)} (${pct(s[m].inkKept, s[m].inkPairs)})`)],
    ['least shared ink kept, median over pairs', ...METHODS.map((m) => s[m].medianMinSharedKept.toFixed(3))],
    [`line weight within ${100 * WEIGHT_DRIFT}% of the ends' weights in every frame (line-icon pairs)`, ...METHODS.map((m) => `${frac(s[m].weightKept, s[m].weightPairs)} (${pct(s[m].weightKept, s[m].weightPairs)})`)],
    ['largest weight drift, median over line-icon pairs', ...METHODS.map((m) => s[m].medianMaxWeightDrift.toFixed(3))],
    [`line weight within ${100 * WEIGHT_DRIFT}% of the weight interpolated between the ends (the earlier rule: a badge's dot read as drift)`, ...METHODS.map((m) => `${frac(s[m].weightKeptInterpolated, s[m].weightPairs)} (${pct(s[m].weightKeptInterpolated, s[m].weightPairs)})`)],
    [`line weight within ${100 * WEIGHT_DRIFT}% by 2·area/perimeter (the earlier measure: cuts and short pieces read as thin)`, ...METHODS.map((m) => `${frac(s[m].weightKeptByPerimeter, s[m].weightPairs)} (${pct(s[m].weightKeptByPerimeter, s[m].weightPairs)})`)],
    [`counters both ends enclose ≥ ${100 * COUNTERS_KEPT}% open in every frame (pairs whose ends' counters overlap)`, ...METHODS.map((m) => `${frac(s[m].countersKept, s[m].countersPairs)} (${pct(s[m].countersKept, s[m].countersPairs)})`)],
    ['clean under the ink rules (filled pairs with clean ends; target ≥ 95%)', ...METHODS.map((m) => `${frac(s[m].clean, s[m].cleanPairs)} (${pct(s[m].clean, s[m].cleanPairs)})`)],
    ['declined / failed', ...METHODS.map((m) => `${s[m].declined} / ${s[m].failed}`)],
    ['preparation, median ms (all / filled pairs)', ...METHODS.map((m) => `${s[m].prepMs.toFixed(1)} / ${s[m].prepMsFilled.toFixed(1)}`)],
    ['blend() median ÷ GSAP preparation median', `${(s.shapeblend.prepMs / s.gsap.prepMs).toFixed(1)}×`, '1×', `${(s.flubber.prepMs / s.gsap.prepMs).toFixed(1)}×`],
    ['slowest preparation, ms', ...METHODS.map((m) => s[m].prepMsSlowest.toFixed(0))],
  ]);
  console.log(`${h} half, by how the ends relate (shared ink ≥ ${100 * INK_KEPT}% / weight within ${100 * WEIGHT_DRIFT}%); shapeblend blended ${centreLineDocs[h]} filled pairs by their centre lines:\n`);
  table(['ends', 'pairs', 'shapeblend ink', 'weight', `${gsapName} ink`, 'weight', 'flubber ink', 'weight'], Object.keys(GROUPS).map((g) => {
    const gs = groupSummaries[h][g];
    return [g, gs.shapeblend.pairs, ...METHODS.flatMap((m) => [frac(gs[m].inkKept, gs[m].inkPairs), frac(gs[m].weightKept, gs[m].weightPairs)])];
  }));
  console.log(`${h} half, shapeblend by kind (shared ink ≥ ${100 * INK_KEPT}% / weight within ${100 * WEIGHT_DRIFT}% / clean):\n`);
  table(['kind', 'pairs', 'ink', 'weight', 'clean', 'GSAP ink', 'flubber ink'], KINDS.map((k) => {
    const rs = records.filter((r) => r.half === h && r.kind === k);
    const ink = rs.filter(inkApplies), w = rs.filter(weightApplies), c = rs.filter(cleanApplies);
    return [k, rs.length, frac(ink.filter((r) => inkOk(r.results.shapeblend)).length, ink.length), frac(w.filter((r) => weightOk(r.results.shapeblend)).length, w.length),
      frac(c.filter((r) => cleanOk(r.results.shapeblend)).length, c.length), frac(ink.filter((r) => inkOk(r.results.gsap)).length, ink.length), frac(ink.filter((r) => inkOk(r.results.flubber)).length, ink.length)];
  }));
}

/** Worst first: least shared ink kept, then the largest weight drift, then the most crossing frames. */
function worstFirst(m: Method) {
  const key = (r: ToggleRecord) => {
    const o = r.results[m];
    return [o.ok ? (inkApplies(r) ? o.minSharedKept : 1) : -1, o.ok && weightApplies(r) ? -o.maxWeightDrift : 0, -(o.crossingFrames ?? 0)];
  };
  return (x: ToggleRecord, y: ToggleRecord) => {
    const a = key(x), b = key(y);
    for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return a[i] - b[i];
    return x.name < y.name ? -1 : 1;
  };
}

const describe = (r: ToggleRecord, m: Method = 'shapeblend') => {
  const o = r.results[m];
  if (!o.ok) return o.failed ? `failed: ${o.failed}` : (o.declined ?? 'did not run');
  const parts = [`ink ${o.minSharedKept.toFixed(2)} at t=${o.minSharedKeptAt.toFixed(2)}`];
  if (weightApplies(r)) parts.push(`weight drift ${(100 * o.maxWeightDrift).toFixed(0)}% at t=${o.maxWeightDriftAt.toFixed(2)}`);
  if (o.crossingFrames !== null) parts.push(`${o.crossingFrames}/${TIMES.length} frames cross`);
  return parts.join(', ');
};

const worst: Partial<Record<ToggleHalf, ToggleRecord[]>> = {};
for (const h of halves) {
  worst[h] = records.filter((r) => r.half === h).sort(worstFirst('shapeblend')).slice(0, 10);
  if (!printed.includes(h)) continue;
  console.log(`The ten worst ${h} pairs for shapeblend (least shared ink kept, then weight drift, then crossing frames):\n`);
  table(['pair', 'kind', 'shapeblend', 'GSAP', 'flubber'], worst[h]!.map((r) => [r.name, r.kind, describe(r), describe(r, 'gsap'), describe(r, 'flubber')]));
}

for (const h of halves) if (!printed.includes(h)) console.log(`${h} half (${records.filter((r) => r.half === h).length} pairs): figures in bench/results/toggles.json, not printed (kept unseen while tuning).\n`);

const failures = records.filter((r) => printed.includes(r.half)).flatMap((r) => METHODS.flatMap((m) => (r.results[m].failed ? [`- ${r.name} (${r.half}), ${m}: ${r.results[m].failed}`] : [])));
if (failures.length) console.log(`Pairs that threw or did not load:\n\n${failures.join('\n')}\n`);
const dirty = records.filter((r) => printed.includes(r.half) && r.endsClean === false);
console.log(`Filled pairs whose ends already cross (not counted in "clean"): ${dirty.length ? dirty.map((r) => `${r.name} (${r.half})`).join(', ') : 'none'}\n`);

// ---------------------------------------------------------------------------------------------
// Contact sheets of the worst ten per half (shapeblend), bench/results/toggles-worst-<half>.png

const FRAMES = 7;
function worstSheet(rs: readonly ToggleRecord[], file: string): void {
  const size = 110, label = 22, title = 22, rowH = size + label + title;
  const rows = rs.map((r, k) => {
    const doc = docs.get(r.name);
    if (!doc) return '';
    const inner = contactSheet(doc, { frames: FRAMES, lines: false, size, fill: '#1f2937', background: '#ffffff', title: r.name })
      .replace(/^<svg[^>]*>/, '').replace(/<\/svg>\s*$/, '');
    const caption = `${r.name} (${r.kind}): ${describe(r)}`.replace(/&/g, '&amp;').replace(/</g, '&lt;');
    return `<g transform="translate(0 ${k * rowH})"><text x="6" y="16" font-family="DejaVu Sans, sans-serif" font-size="13" fill="#111">${caption}</text><g transform="translate(0 ${title})">${inner}</g></g>`;
  });
  const w = FRAMES * size, h = rs.length * rowH;
  const svg = `<svg xmlns="http://www.w3.org/2000/svg" width="${w}" height="${h}" viewBox="0 0 ${w} ${h}"><rect width="${w}" height="${h}" fill="#ffffff"/>${rows.join('')}</svg>\n`;
  writeFileSync(file.replace(/\.png$/, '.svg'), svg);
  writeFileSync(file, new Resvg(svg, { font: { loadSystemFonts: true, defaultFontFamily: 'DejaVu Sans' } }).render().asPng());
  console.log(`Contact sheet of the ${rs.length} worst pairs: ${file}`);
}
const sheetDir = ONLY_HALF ? 'bench/.out' : 'bench/results';
for (const h of halves) worstSheet(worst[h]!, `${sheetDir}/toggles-worst-${h}.png`);
console.log('');

console.log('Provenance (versions and licence fields read from node_modules).\n');
const provenance = toggleProvenance();
table(['package', 'version', 'license', 'icon licence', 'folders', 'corpus files'], provenance.map((p) => [
  p.package, p.version, p.license, p.iconLicence, p.folders.join(', '),
  new Set(TOGGLE_PAIRS.flatMap((q) => [q.from, q.to]).filter((f) => f.startsWith(`${p.package}/`))).size,
]));

// Whether analyzeFrame judged crossings under the fill rule (overlaps of same-winding outlines
// allowed) or strictly (every crossing a defect, before it took a fill rule).
const probe = frameJudge([], [], { fillRule: FILL_RULE }) as { fillRule?: string };
const cleanRule = probe.fillRule === FILL_RULE ? `${FILL_RULE}: overlaps of outlines winding alike are not crossings` : 'strict: every crossing is a defect (analyzeFrame took no fill rule)';
console.log(`"clean" judged ${cleanRule}.\n`);

// One half alone (tuning): every pair's outcome, for reading which pairs fail and why.
if (ONLY_HALF) writeFileSync(`bench/.out/toggles-${ONLY_HALF}.json`, `${JSON.stringify(records.map((r) => ({ ...r, analysisMinSharedKept: analysisInk.get(r.name) ?? null })), null, 1)}\n`);
if (!ONLY_HALF) writeResults('toggles', {
  cleanRule,
  times: TIMES,
  timing: { runs: RUNS, warmup: WARMUP },
  thresholds: { inkKept: INK_KEPT, weightDrift: WEIGHT_DRIFT, countersKept: COUNTERS_KEPT },
  fillRule: FILL_RULE,
  gsap: GSAP_VERSION,
  provenance,
  summary: summaries,
  groups: groupSummaries,
  centreLineDocs,
  worst: Object.fromEntries(halves.map((h) => [h, worst[h]!.map((r) => r.name)])),
  pairs: records.map((r) => ({ ...r, analysisMinSharedKept: analysisInk.get(r.name) ?? null })),
});
