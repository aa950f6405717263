// Blend quality on the icon-set corpus (bench/icon-sets.ts): icons from sets shapeblend does not
// bundle, judged as quality.bench.ts judges them (bench/judge.ts), shapeblend against GSAP
// MorphSVG (under jsdom), flubber 0.4.2 and the resample+rotate baseline, one table per half
// (tune, held-out). Stroke icons are loaded from whole files and blended as centre lines.
// Run: node scripts/run-bench.mjs icon-sets. Every pair is caught: one that throws is recorded
// as failed with its message and the run goes on.
import { readFileSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { resolve } from 'node:path';
import { analyzeFrame } from '../src/analyze/analyze-frame.js';
import type { BlendAnalysis } from '../src/analyze/types.js';
import { blend } from '../src/blend/blend.js';
import { readSvg } from '../src/cli/input/read-svg.js';
import { pointSegmentDistanceSquared } from '../src/analyze/point-segment-distance-squared.js';
import { splineToCubics } from '../src/bspline/spline-to-cubics.js';
import { cubicPoint } from '../src/geom/cubic.js';
import { flattenContour } from '../src/shape/flatten-contour.js';
import type { CubicContour } from '../src/shape/types.js';
import { parsePath } from '../src/svg/parse-path.js';
import { contactSheet } from '../src/cli/render/contact-sheet.js';
import type { BlendDocumentV1 } from '../src/format/types.js';
import { paintedDepths } from '../src/shape/painted-depths.js';
import type { Shape } from '../src/shape/types.js';
import { shapeFromPathData } from '../src/svg/shape-from-path-data.js';
import { median, table, writeResults } from './harness.js';
import {
  BOX, FILLED_PAIRS, ICON_SET_PROVENANCE, isLoaded, loadIcon, missingFiles, STROKE_PAIRS,
  type Half, type IconLoad, type IconPair, type IconSet, type LoadedIcon,
} from './icon-sets.js';
import { flubberBlend, gsapBlend, naiveBlend, shapeblendJudged, TIMES, type Ends, type Timing, type Verdict } from './judge.js';

const missing = missingFiles();
if (missing.length > 0) throw new Error(`icon-sets: ${missing.length} corpus files are not in node_modules (npm ci?): ${missing.join(', ')}`);

/** One timed call per measurement (after the untimed first one): the many-contour logos take seconds per blend here. */
const TIMING: Timing = { runs: 1, warmup: 0 };
const HALVES: Half[] = ['tune', 'held-out', 'fresh'];
/** The stroke pairs have no fresh set. */
const STROKE_HALVES: Half[] = ['tune', 'held-out'];
const METHODS = ['shapeblend', 'gsap', 'flubber', 'resample+rotate'] as const;
type Method = (typeof METHODS)[number];

const loads = new Map<string, IconLoad>();
const load = (f: string): IconLoad => {
  let r = loads.get(f);
  if (!r) loads.set(f, (r = loadIcon(f)));
  return r;
};

const message = (e: unknown) => (e instanceof Error ? `${e.name}: ${e.message}` : String(e));

/** A method's outcome on one pair. */
interface Outcome extends Verdict {
  /** Why it declined (counts differ …), or null. */
  declined: string | null;
  /** The error it threw, or null. */
  failed: string | null;
  /** What went wrong in the frames (shapeblend only), or null. */
  detail: string | null;
}

function outcome(f: () => Verdict): Outcome {
  try {
    const v = f();
    return { ...v, declined: v.ok ? null : (v.note ?? 'declined'), failed: null, detail: null };
  } catch (e) {
    return { ok: false, clean: false, minArea: NaN, holesKept: false, prepMs: NaN, frameUs: NaN, declined: null, failed: message(e), detail: null };
  }
}

/** What the analysis of a shapeblend document found wrong, in words. */
function faults(q: BlendAnalysis): string | null {
  const out: string[] = [];
  if (!q.clean) {
    const c = q.firstCrossing;
    const first = c ? `; first at t=${c.t.toFixed(2)}, ${c.kind === 'self' ? `contour ${c.contours[0]} crosses itself` : `contours ${c.contours[0]} and ${c.contours[1]} cross`}` : '';
    out.push(`crossings in ${Math.max(q.selfCrossingFrames, q.mutualCrossingFrames)}/${TIMES.length} frames (self in ${q.selfCrossingFrames}, mutual in ${q.mutualCrossingFrames})${first}`);
  }
  if (!q.holesKeepWinding) out.push(`${q.flips} flipped (frame, contour)${q.firstFlip ? `, first at t=${q.firstFlip.t.toFixed(2)} contour ${q.firstFlip.contour}` : ''}`);
  if (q.minAreaRatio < 0.5) out.push(`area down to ${q.minAreaRatio.toFixed(2)} of the ends' at t=${q.minAreaRatioAt.toFixed(2)}`);
  return out.length ? out.join('; ') : null;
}

/** "to: 2 self-crossings", for the ends of a blend that cross. */
function endCrossings(q: BlendAnalysis): string {
  return (['from', 'to'] as const).filter((k) => !q.ends[k].clean)
    .map((k) => `${k}: ${q.ends[k].selfCrossings} self-, ${q.ends[k].mutualCrossings} mutual crossings`).join('; ');
}

/** Whether both outlines are free of crossings, judged on the input shapes (no blend document). */
function inputsClean(a: Shape, b: Shape): boolean {
  return [a, b].every((s) => analyzeFrame(s.contours, s.contours.map((c) => c.depth)).clean);
}

interface FilledRecord {
  name: string; set: IconSet; category: string; half: Half; from: string; to: string;
  /** Contours and holes of each end, as blend() reads them; null if the file did not load. */
  ends: { from: { contours: number; holes: number } | null; to: { contours: number; holes: number } | null };
  loadError: string | null;
  endsClean: boolean;
  /** Which end crosses, when an end does (from shapeblend's analysis), or null. */
  endsCrossing: string | null;
  /** The loaded outlines themselves have no crossing (analyzeFrame on the input shapes). */
  inputsClean: boolean;
  singleContour: boolean;
  hasHoles: boolean;
  results: Record<Method, Outcome>;
}

const failedAll = (why: string): Record<Method, Outcome> =>
  Object.fromEntries(METHODS.map((m) => [m, outcome(() => { throw new Error(why); })])) as Record<Method, Outcome>;

function judgePair(p: IconPair): FilledRecord {
  const a = load(p.from);
  const b = load(p.to);
  const base = { name: p.name, set: p.set, category: p.category, half: p.half, from: p.from, to: p.to };
  if (!isLoaded(a) || !isLoaded(b)) {
    const why = [a, b].flatMap((x) => (isLoaded(x) ? [] : [x.error])).join(' / ');
    return { ...base, ends: { from: null, to: null }, loadError: why, endsClean: false, endsCrossing: null, inputsClean: false, singleContour: false, hasHoles: false, results: failedAll(`load: ${why}`) };
  }
  const ends: Ends = { from: a.d, to: b.d };
  const A = paintedDepths(shapeFromPathData(a.d));
  const B = paintedDepths(shapeFromPathData(b.d));
  const holes = (s: Shape) => s.contours.filter((c) => c.depth % 2 === 1).length;
  let analysis: BlendAnalysis | null = null;
  const sb = outcome(() => {
    const j = shapeblendJudged(ends, TIMING);
    analysis = j.analysis;
    if (p.half === (process.env.ICON_HALF ?? 'held-out')) heldOutDocs.set(p.name, j.doc);
    return j.verdict;
  });
  const q = analysis as BlendAnalysis | null;
  if (q) sb.detail = faults(q);
  return {
    ...base,
    ends: { from: { contours: A.contours.length, holes: holes(A) }, to: { contours: B.contours.length, holes: holes(B) } },
    loadError: null,
    endsClean: q ? q.endsClean : inputsClean(A, B),
    endsCrossing: q && !q.endsClean ? endCrossings(q) : null,
    inputsClean: inputsClean(A, B),
    singleContour: A.contours.length === 1 && B.contours.length === 1,
    hasHoles: holes(A) + holes(B) > 0,
    results: { shapeblend: sb, gsap: outcome(() => gsapBlend(ends, TIMING)), flubber: outcome(() => flubberBlend(ends, TIMING)), 'resample+rotate': outcome(() => naiveBlend(ends, TIMING)) },
  };
}

// ---------------------------------------------------------------------------------------------
// Filled pairs

/** shapeblend's documents of the listed half (held-out, or ICON_HALF's), for the contact sheet of the worst. */
const heldOutDocs = new Map<string, BlendDocumentV1>();

// ICON_HALF=tune runs only the tune half (for tuning: the held-out half stays unseen).
const ONLY_HALF = process.env.ICON_HALF as Half | undefined;
const RUN_PAIRS = ONLY_HALF ? FILLED_PAIRS.filter((p) => p.half === ONLY_HALF) : FILLED_PAIRS;
const t0 = performance.now();
const filled: FilledRecord[] = [];
for (const [i, p] of RUN_PAIRS.entries()) {
  filled.push(judgePair(p));
  if ((i + 1) % 10 === 0 || i + 1 === RUN_PAIRS.length) console.error(`  filled ${i + 1}/${RUN_PAIRS.length} (${((performance.now() - t0) / 1000).toFixed(0)} s)`);
}

const frac = (n: number, d: number) => `${n}/${d}`;
/** A pair keeps its counters when every frame leaves at least this share of the counters both ends enclose open. */
const COUNTERS_KEPT = 0.9;
const share = (n: number, d: number) => (d ? `${((100 * n) / d).toFixed(0)}%` : '–');

/** One row of figures for a method over some pairs. */
function summary(rs: FilledRecord[], m: Method) {
  const o = rs.map((r) => ({ r, v: r.results[m] }));
  const endsClean = o.filter(({ r }) => r.endsClean);
  const clean = endsClean.filter(({ v }) => v.ok && v.clean).length;
  const withHoles = o.filter(({ r }) => r.hasHoles);
  const single = o.filter(({ r }) => r.singleContour);
  // Pairs whose ends' counters overlap: the ends decide (shapeblend judges every pair it blends).
  const withCounters = o.filter(({ r }) => r.results.shapeblend.countersKept != null);
  return {
    countersPairs: withCounters.length,
    countersKept: withCounters.filter(({ v }) => v.ok && v.countersKept != null && v.countersKept >= COUNTERS_KEPT).length,
    pairs: rs.length,
    endsClean: endsClean.length,
    clean,
    holesPairs: withHoles.length,
    holesKept: withHoles.filter(({ v }) => v.ok && v.holesKept).length,
    singlePairs: single.length,
    areaKept: single.filter(({ v }) => v.ok && v.minArea >= 0.5).length,
    declined: o.filter(({ v }) => v.declined !== null).length,
    failed: o.filter(({ v }) => v.failed !== null).length,
    prepMs: median(o.filter(({ v }) => v.ok).map(({ v }) => v.prepMs)),
  };
}

const summaries = Object.fromEntries(HALVES.map((h) => [h, Object.fromEntries(METHODS.map((m) => [m, summary(filled.filter((r) => r.half === h), m)]))]));

console.log('Icon-set corpus: pairs per set and half.\n');
const sets = [...new Set([...FILLED_PAIRS, ...STROKE_PAIRS].map((p) => p.set))];
table(['set', 'kind', 'tune', 'held-out', 'fresh', 'total'], sets.map((s) => {
  const ps = [...FILLED_PAIRS, ...STROKE_PAIRS].filter((p) => p.set === s);
  return [s, FILLED_PAIRS.some((p) => p.set === s) ? 'filled' : 'stroke', ...HALVES.map((h) => ps.filter((p) => p.half === h).length), ps.length];
}));

for (const h of HALVES) {
  const rs = filled.filter((r) => r.half === h);
  console.log(`FILLED pairs, ${h === 'fresh' ? 'fresh set' : `${h} half`}: ${rs.length} pairs (${rs.filter((r) => r.endsClean).length} with clean ends), 19 frames t = 0.05 … 0.95, icons in a 0 … 1000 box.\n`);
  table(['method', 'pairs', 'clean (ends-clean pairs)', 'share', 'holes keep winding (pairs with holes)', 'area ≥ 0.5 (single-contour pairs)', 'counters ≥ 90 % open (pairs whose ends share counters)', 'declined', 'failed', 'prepare ms (median)'],
    METHODS.map((m) => {
      const s = summaries[h][m];
      return [m, s.pairs, frac(s.clean, s.endsClean), share(s.clean, s.endsClean), frac(s.holesKept, s.holesPairs), frac(s.areaKept, s.singlePairs), frac(s.countersKept, s.countersPairs), s.declined, s.failed, s.prepMs];
    }));
}

console.log('shapeblend clean blends by set (ends-clean pairs).\n');
table(['set', ...HALVES], [...new Set(filled.map((r) => r.set))].map((s) => [s, ...HALVES.map((h) => {
  const rs = filled.filter((r) => r.set === s && r.half === h && r.endsClean);
  return frac(rs.filter((r) => r.results.shapeblend.ok && r.results.shapeblend.clean).length, rs.length);
})]));

const listed = ONLY_HALF ?? 'held-out';
const heldOut = filled.filter((r) => r.half === listed);
const notClean = heldOut.filter((r) => r.endsClean && !(r.results.shapeblend.ok && r.results.shapeblend.clean));
console.log(`${listed} pairs shapeblend does not blend cleanly (${notClean.length} of ${heldOut.filter((r) => r.endsClean).length} with clean ends):\n`);
for (const r of notClean) {
  const v = r.results.shapeblend;
  const shape = r.ends.from && r.ends.to ? ` [${r.ends.from.contours}→${r.ends.to.contours} contours, ${r.ends.from.holes}→${r.ends.to.holes} holes]` : '';
  console.log(`- ${r.name}${shape}: ${v.failed ? `failed: ${v.failed}` : (v.detail ?? 'not clean')}`);
}
if (!ONLY_HALF) {
  const fresh = filled.filter((r) => r.half === 'fresh' && r.endsClean);
  const bad = fresh.filter((r) => !(r.results.shapeblend.ok && r.results.shapeblend.clean));
  console.log(`\nfresh pairs shapeblend does not blend cleanly (${bad.length} of ${fresh.length} with clean ends):\n`);
  for (const r of bad) console.log(`- ${r.name}: ${r.results.shapeblend.failed ? `failed: ${r.results.shapeblend.failed}` : (r.results.shapeblend.detail ?? 'not clean')}`);
  console.log('');
}
if (!ONLY_HALF) await worstSheet(notClean, 6, 'docs/figures/icon-sets-worst.svg');
// A tuning run draws every unclean pair of its half, outside docs/ (bench/.out is not committed).
else await worstSheet(notClean, notClean.length, `bench/.out/icon-sets-${ONLY_HALF}-unclean.svg`);
const dirtyEnds = filled.filter((r) => !r.endsClean);
console.log(`\nPairs (both halves) whose ends already cross, not counted in "clean": ${dirtyEnds.length ? '' : 'none'}`);
for (const r of dirtyEnds) console.log(`- ${r.name} (${r.half}): ${r.endsCrossing ?? 'ends cross'}${r.inputsClean ? ' (the input files do not cross: the document\'s end does)' : ''}`);
console.log('');

const failures = filled.flatMap((r) => METHODS.flatMap((m) => (r.results[m].failed ? [`- ${r.name} (${r.half}), ${m}: ${r.results[m].failed}`] : [])));
if (failures.length) console.log(`Filled pairs that threw:\n\n${failures.join('\n')}\n`);

// ---------------------------------------------------------------------------------------------
// Stroke pairs

/** Numbers that JSON would write as null: NaN and ±Infinity, counted while JSON.stringify walks the document. */
function nonFiniteInJson(doc: unknown): number {
  let n = 0;
  const text = JSON.stringify(doc, (_k, v: unknown) => {
    if (typeof v === 'number' && !Number.isFinite(v)) n++;
    return v;
  });
  return n + (text.match(/NaN/g)?.length ?? 0);
}

/**
 * Largest distance allowed between a document's end and its input, in the 0 … 1000 box (3
 * decimals are kept), for a document with every knot (lean 0); a lean document may also move an
 * end by its knot-removal tolerance, lean × the shapes' extent (docs/design.md §5.6).
 */
const END_TOLERANCE = 0.01;

/** The larger side of the control-point box of both inputs (the extent lean is relative to). */
function extentOf(...ds: string[]): number {
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (const d of ds) for (const c of parsePath(d)) for (let i = 0; i < c.points.length; i += 2) {
    x0 = Math.min(x0, c.points[i]); x1 = Math.max(x1, c.points[i]);
    y0 = Math.min(y0, c.points[i + 1]); y1 = Math.max(y1, c.points[i + 1]);
  }
  return Math.max(x1 - x0, y1 - y0);
}

/**
 * How far the `end` of every contour of `doc` lies from the input contour it came from (the
 * largest distance from a point of one, 64 per segment, to the other's flattening, both ways):
 * t = 0 and t = 1 must reproduce the inputs. A contour that grows from a point is skipped at
 * its collapsed end, and a piece of the guard's ink everywhere; every input contour must be some
 * contour's source, and the parts of a parted line are measured together against it.
 */
function endError(doc: BlendDocumentV1, end: 'from' | 'to', d: string): number {
  const input = parsePath(d);
  let worst = 0;
  // The contours drawn from each input contour: one, or the parts of a line parted at corners
  // (docs/design.md §6.5), which together must be the line.
  const drawn = new Map<number, CubicContour[]>();
  for (const c of doc.contours) {
    const k = c.source[end];
    // A piece of the guard's ink (a still run of the centre line both ends draw) is no input's
    // contour: its source numbers the pieces (docs/design.md §6.8).
    if (k === null || c.ink !== undefined) continue;
    const list = drawn.get(k) ?? drawn.set(k, []).get(k)!;
    list.push(splineToCubics(c[end], c.closed));
  }
  for (const [k, got] of drawn) {
    for (const g of got) worst = Math.max(worst, oneWay(g, [input[k]]));
    worst = Math.max(worst, oneWay(input[k], got));
  }
  return drawn.size === input.length ? worst : Infinity;
}

/** The largest distance from a sampled point of `a` to the flattenings of `bs`. */
function oneWay(a: CubicContour, bs: readonly CubicContour[]): number {
  const polys = bs.map((b) => flattenContour(b, 1e-3).vertices);
  let worst = 0;
  const p = a.points;
  for (let o = 0; o + 7 < p.length; o += 6) {
    const cubic = p.slice(o, o + 8);
    for (let k = 0; k <= 64; k++) {
      const [x, y] = cubicPoint(cubic, k / 64);
      let best = Infinity;
      for (const poly of polys) for (let i = 0; i + 3 < poly.length; i += 2) best = Math.min(best, pointSegmentDistanceSquared(x, y, poly[i], poly[i + 1], poly[i + 2], poly[i + 3]));
      worst = Math.max(worst, Math.sqrt(best));
    }
  }
  return worst;
}

interface StrokeRecord {
  name: string; set: IconSet; category: string; half: Half; from: string; to: string;
  paint: { from: string; to: string };
  loaded: boolean;
  loadErrors: string[];
  /** blend() (paint "stroke") returned a document without NaN / Infinity whose ends reproduce the inputs within its tolerance (null when the pair did not load). */
  blendOk: boolean | null;
  /** The same with lean 0 (every knot kept): ends within END_TOLERANCE. */
  exactOk: boolean | null;
  blendError: string | null;
}

const stroke: StrokeRecord[] = STROKE_PAIRS.map((p) => {
  const a = load(p.from);
  const b = load(p.to);
  const base = { name: p.name, set: p.set, category: p.category, half: p.half, from: p.from, to: p.to, paint: { from: a.paint, to: b.paint } };
  if (!isLoaded(a) || !isLoaded(b)) {
    return { ...base, loaded: false, loadErrors: [a, b].flatMap((x) => (isLoaded(x) ? [] : [x.error])), blendOk: null, exactOk: null, blendError: null };
  }
  try {
    const doc = blend(a.d, b.d, { paint: 'stroke' });
    const bad = nonFiniteInJson(doc);
    const off = Math.max(endError(doc, 'from', a.d), endError(doc, 'to', b.d));
    const allowed = END_TOLERANCE + (doc.options.lean ?? 0) * extentOf(a.d, b.d);
    const ok = bad === 0 && off <= allowed;
    const full = blend(a.d, b.d, { paint: 'stroke', lean: 0 });
    const exactOk = nonFiniteInJson(full) === 0 && Math.max(endError(full, 'from', a.d), endError(full, 'to', b.d)) <= END_TOLERANCE;
    return { ...base, loaded: true, loadErrors: [], blendOk: ok, exactOk, blendError: bad ? `${bad} non-finite numbers in the document` : off > allowed ? `an end is ${off.toPrecision(3)} units from its input` : null };
  } catch (e) {
    return { ...base, loaded: true, loadErrors: [], blendOk: false, exactOk: false, blendError: message(e) };
  }
});

console.log(`STROKE pairs (fill="none" line icons, blended as centre lines): how many load through readSvg, and whether blend() then returns a document without NaN whose ends are within ${END_TOLERANCE} of the inputs plus its knot-removal tolerance (lean × extent); "exact": the same with lean 0, within ${END_TOLERANCE}.\n`);
const strokeSets = [...new Set(stroke.map((r) => r.set))];
table(['set', 'half', 'pairs', 'both ends load', 'blend ok', 'exact (lean 0)'], strokeSets.flatMap((s) => STROKE_HALVES.map((h) => {
  const rs = stroke.filter((r) => r.set === s && r.half === h);
  return [s, h, rs.length, rs.filter((r) => r.loaded).length, rs.filter((r) => r.blendOk === true).length, rs.filter((r) => r.exactOk === true).length];
})));
const strokeFiles = [...new Set(STROKE_PAIRS.flatMap((p) => [p.from, p.to]))];
const byCode = new Map<string, number>();
for (const f of strokeFiles) {
  const r = load(f);
  const key = isLoaded(r) ? `load as ${r.paint}` : `refused: ${r.code ?? 'error'}`;
  byCode.set(key, (byCode.get(key) ?? 0) + 1);
}
console.log(`Stroke files (${strokeFiles.length} distinct): ${[...byCode].map(([k, n]) => `${n} ${k}`).join('; ')}`);
const sample = strokeFiles.map(load).find((r) => !isLoaded(r));
if (sample && !isLoaded(sample)) console.log(`e.g. ${sample.error}`);
for (const r of stroke.filter((x) => x.blendError)) console.log(`- ${r.name}: ${r.blendError}`);
console.log('');

// ---------------------------------------------------------------------------------------------
// Loader notes and provenance

const warned = [...loads].flatMap(([f, r]) => (isLoaded(r) && r.warnings.length ? [[f, r] as [string, LoadedIcon]] : []));
if (warned.length) {
  console.log(`Files the loader warned about (${warned.length}):\n`);
  for (const [, r] of warned) for (const w of r.warnings) console.log(`- ${w}`);
  console.log('');
} else console.log('Loader warnings (from readSvg, or holes across elements): none.\n');

// Does one path under nonzero paint what the file paints? Both rendered with resvg (the optional
// dependency) at 96 px wide; a pixel differs when its alpha differs by more than half (edge
// antialiasing of the re-written curves moves alpha by less); skipped without resvg.
interface Rendered { pixels: Uint8Array; width: number; height: number }
type Renderer = new (svg: string, o: object) => { render(): Rendered };
let Resvg: Renderer | null = null;
try {
  ({ Resvg } = createRequire(import.meta.url)('@resvg/resvg-js') as { Resvg: Renderer });
} catch {
  console.log('Loader check skipped: @resvg/resvg-js is not installed.\n');
}
const fidelity: Array<{ file: string; differing: number; ink: number }> = [];
const HALF_ALPHA = 128;
if (Resvg) {
  const R = Resvg;
  const alpha = (svg: string) => {
    const img = new R(svg, { fitTo: { mode: 'width', value: 96 } }).render();
    const px = img.pixels; // a getter that copies the whole buffer: read it once
    return Array.from({ length: img.width * img.height }, (_, i) => px[4 * i + 3]);
  };
  for (const f of [...new Set(FILLED_PAIRS.flatMap((p) => [p.from, p.to]))]) {
    const r = load(f);
    if (!isLoaded(r)) continue;
    const file = readFileSync(resolve(process.cwd(), 'node_modules', f), 'utf8').replace(/currentColor/g, 'black')
      .replace(/<svg\b([^>]*?)\swidth="[^"]*"/, '<svg$1').replace(/<svg\b([^>]*?)\sheight="[^"]*"/, '<svg$1');
    const s = BOX / Math.max(r.viewBox[2], r.viewBox[3]);
    const a = alpha(file);
    const b = alpha(`<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 ${r.viewBox[2] * s} ${r.viewBox[3] * s}"><path d="${r.d}"/></svg>`);
    const differing = a.length === b.length ? a.filter((x, i) => Math.abs(x - b[i]) > HALF_ALPHA).length : Infinity;
    fidelity.push({ file: f, differing, ink: a.filter((x) => x > HALF_ALPHA).length });
  }
  const off = fidelity.filter((x) => x.differing > 0);
  console.log(`Loader check: ${fidelity.length - off.length}/${fidelity.length} filled corpus files render the same as the file and as the loader's one path (resvg, 96 px, no pixel's alpha off by more than half).`);
  for (const x of off) console.log(`- ${x.file}: ${x.differing} of ${x.ink} pixels differ`);
  console.log('');
}

console.log('Provenance (versions and licence fields read from node_modules).\n');
table(['package', 'version', 'package.json license', 'icon licence', 'folders', 'corpus files'], ICON_SET_PROVENANCE.map((p) => {
  const files = [...loads.keys()].filter((f) => f.startsWith(`${p.package}/`)).length;
  return [p.package, p.version, p.license, p.iconLicence, p.folders.join(', '), files];
}));

// ---------------------------------------------------------------------------------------------
// The two SVG readers on every corpus file: the package's own (exact) and resvg's normaliser
// followed by it (what the CLI falls back to for CSS, <use>, <text>).

{
  const { Resvg } = await import('@resvg/resvg-js');
  const files = [...new Set([...FILLED_PAIRS, ...STROKE_PAIRS].flatMap((p) => [p.from, p.to]))];
  let same = 0, worst = 0, plainMs = 0, normMs = 0, both = 0;
  for (const f of files) {
    const text = readFileSync(resolve(process.cwd(), 'node_modules', f), 'utf8');
    let a, b;
    const t0 = performance.now();
    try { a = readSvg(text, f); } catch { a = null; }
    const t1 = performance.now();
    try { b = readSvg(new Resvg(text).toString(), f); } catch { b = null; }
    const t2 = performance.now();
    plainMs += t1 - t0;
    normMs += t2 - t1;
    if (!a || !b) continue;
    both++;
    if (a.contours.length !== b.contours.length || a.paint !== b.paint) continue;
    same++;
    // Largest distance between corresponding contours' control boxes, relative to the viewBox.
    const size = a.viewBox ? Math.max(a.viewBox[2], a.viewBox[3]) : 1;
    a.contours.forEach((c, i) => {
      const p = c.contour.points, q = b!.contours[i].contour.points;
      const box = (v: readonly number[]) => [Math.min(...v.filter((_, k) => k % 2 === 0)), Math.min(...v.filter((_, k) => k % 2 === 1)), Math.max(...v.filter((_, k) => k % 2 === 0)), Math.max(...v.filter((_, k) => k % 2 === 1))];
      const [x, y] = [box(p), box(q)];
      worst = Math.max(worst, ...x.map((v, k) => Math.abs(v - y[k]) / size));
    });
  }
  console.log('SVG readers on every corpus file (filled and stroke): the package\'s reader, and resvg 2.6.2\'s normaliser (usvg) before it.\n');
  table(['files', 'both read', 'same contours and paint', 'largest box difference (of the viewBox)', 'plain ms (total)', 'resvg + plain ms (total)'],
    [[files.length, both, same, worst.toExponential(2), plainMs.toFixed(0), normMs.toFixed(0)]]);
}

// A one-half run (ICON_HALF) is for tuning: it does not replace the recorded results.
if (!ONLY_HALF) writeResults('icon-sets', {
  times: TIMES,
  timing: TIMING,
  provenance: ICON_SET_PROVENANCE,
  summary: summaries,
  filled,
  stroke,
  fidelity,
  loads: Object.fromEntries([...loads].map(([f, r]) => [f, isLoaded(r) ? { paint: r.paint, viewBox: r.viewBox, contours: r.contours, warnings: r.warnings } : r])),
});

/**
 * docs/figures/icon-sets-worst.svg (and .png through @resvg/resvg-js): the six held-out pairs
 * with the most crossing frames, five frames each, drawn by the package's own contact sheet.
 */
async function worstSheet(unclean: readonly FilledRecord[], count: number, file: string): Promise<void> {
  const crossingFrames = (r: FilledRecord) => Number(/crossings in (\d+)\/19/.exec(r.results.shapeblend.detail ?? '')?.[1] ?? 0);
  const worst = [...unclean].sort((x, y) => crossingFrames(y) - crossingFrames(x) || (x.name < y.name ? -1 : 1)).slice(0, count);
  const size = 120, label = 22, title = 24, rowH = size + label + title;
  const rows = worst.map((r, k) => {
    const doc = heldOutDocs.get(r.name);
    if (!doc) return '';
    const sheet = contactSheet(doc, { frames: 5, lines: false, size, fill: '#1f2937', background: '#ffffff', title: r.name });
    const inner = sheet.replace(/^<svg[^>]*>/, '').replace(/<\/svg>\s*$/, '');
    return `<g transform="translate(0 ${k * rowH})"><text x="6" y="17" font-family="DejaVu Sans, sans-serif" font-size="14" fill="#111">${r.name.replace(/&/g, '&amp;')} (${crossingFrames(r)}/19 frames cross)</text><g transform="translate(0 ${title})">${inner}</g></g>`;
  });
  const w = 5 * size, h = worst.length * rowH;
  const svg = `<svg xmlns="http://www.w3.org/2000/svg" width="${w}" height="${h}" viewBox="0 0 ${w} ${h}"><rect width="${w}" height="${h}" fill="#ffffff"/>${rows.join('')}</svg>\n`;
  writeFileSync(file, svg);
  try {
    const { Resvg } = await import('@resvg/resvg-js');
    writeFileSync(file.replace(/\.svg$/, '.png'), new Resvg(svg, { font: { loadSystemFonts: true, defaultFontFamily: 'DejaVu Sans' } }).render().asPng());
  } catch (e) {
    console.log(`(no PNG of the worst pairs: ${(e as Error).message})`);
  }
  console.log(`Contact sheet of the ${worst.length} worst ${ONLY_HALF ?? 'held-out'} pairs: ${file}\n`);
}
