// How the quality benchmarks judge a blend, shared by quality.bench.ts and icon-sets.bench.ts:
// shapeblend against GSAP MorphSVG (bench/gsap-peer.ts), flubber 0.4.2 and a naive
// arc-length-resample-and-rotate baseline, as
// docs/design.md §9.1 judges it: across t = 0.05 … 0.95 no contour crosses itself or another
// (for pairs whose ends are clean), the smallest area relative to the ends, holes keeping their
// winding, and the counters both ends enclose left open (the ink rule of §9.1, on a 256-line
// lattice, against the input ends).
import type { BlendDocumentV1 } from '../src/format/types.js';
import flubber from 'flubber';
import { analyzeBlend } from '../src/analyze/analyze-blend.js';
import { analyzeFrame } from '../src/analyze/analyze-frame.js';
import { judgeInk } from '../src/analyze/ink.js';
import { frameContours } from '../src/frame/frame-contours.js';
import type { BlendAnalysis } from '../src/analyze/types.js';
import { blend } from '../src/blend/blend.js';
import { pathAt } from '../src/player/index.js';
import { intrinsic } from '../src/player/intrinsic.js';
import type { CubicContour, Shape } from '../src/shape/types.js';
import { parsePath } from '../src/svg/parse-path.js';
import { contoursToPathData } from '../src/svg/serialize.js';
import { shapeFromPathData } from '../src/svg/shape-from-path-data.js';
import { timedGsapMorph } from './gsap-peer.js';
import { timeMs } from './harness.js';
import { buildShape } from '../src/shape/build-shape.js';

/** The sampled frames: t = 0.05, 0.10, …, 0.95. */
export const TIMES = Array.from({ length: 19 }, (_, i) => (i + 1) / 20);

/** The two outlines of a pair, as SVG path data. */
export interface Ends { from: string; to: string }

export interface Verdict {
  ok: boolean; clean: boolean; minArea: number; holesKept: boolean; prepMs: number; frameUs: number; note?: string;
  /**
   * The counters both input ends enclose (judgeInk, docs/design.md §9.1): the least share of
   * them a frame leaves open, or null where the ends' counters do not overlap enough to judge.
   */
  countersKept?: number | null;
}

/** Counters are judged on a lattice of this many lines (the toggle bench's 512 costs 4× as much). */
const COUNTERS_RESOLUTION = 256;

/**
 * The least share of the counters both inputs enclose that the frames leave open, every method
 * judged against the same input ends under nonzero (a shapeblend document blended by its centre
 * lines as the strokes it paints), or null where the measure does not apply.
 */
export function countersOf(p: Ends, frameAt: (t: number) => CubicContour[], doc?: BlendDocumentV1): number | null {
  const s = doc?.stroke;
  const j = judgeInk(parsePath(p.from, { closeSubpaths: true }), parsePath(p.to, { closeSubpaths: true }), frameAt, {
    fillRule: 'nonzero', times: TIMES, resolution: COUNTERS_RESOLUTION,
    ...(s ? { stroke: { width: s.width, cap: s.cap, join: s.join }, filledEnds: true } : {}),
  });
  return j.countersApply ? j.minCountersKept : null;
}

/** How often the prepare and frame times are measured: `runs` timed calls after `warmup` untimed ones. */
export interface Timing { runs: number; warmup: number }

const TIMING: Timing = { runs: 3, warmup: 1 };

/** Quality of a blend given only as frames of contours (for the peers). */
export function judgeFrames(
  frameAt: (t: number) => CubicContour[], depths: number[] | null | ((cs: CubicContour[]) => number[]), a0: number, a1: number,
): Pick<Verdict, 'clean' | 'minArea' | 'holesKept'> {
  let clean = true;
  let minArea = Infinity;
  let holesKept = true;
  for (const t of TIMES) {
    const cs = frameAt(t);
    const r = analyzeFrame(cs, typeof depths === 'function' ? depths(cs) : depths ?? cs.map(() => 0));
    clean &&= r.clean;
    minArea = Math.min(minArea, Math.abs(r.area) / Math.min(Math.abs(a0), Math.abs(a1)));
    if (depths === null) holesKept = false; // holes were filled
    else holesKept &&= r.flipped.length === 0;
  }
  return { clean, minArea, holesKept };
}

export const shapeArea = (s: Shape) => s.contours.reduce((acc, c) => acc + (c.depth % 2 ? -1 : 1) * Math.abs(c.area), 0);
const ringsOf = (s: Shape) => s.contours.map((c) => contoursToPathData([c]));

/** shapeblend's blend of the pair, its verdict and the full analysis (first crossing, flips, ends). */
export function shapeblendJudged(p: Ends, timing: Timing = TIMING): { verdict: Verdict; analysis: BlendAnalysis; doc: BlendDocumentV1 } {
  let doc = blend(p.from, p.to);
  const prepMs = timeMs(() => (doc = blend(p.from, p.to)), timing.runs, timing.warmup);
  const q = analyzeBlend(doc);
  // The intrinsic module is passed because the quality guard may switch a contour to the
  // intrinsic vertex path, which the player then cannot draw without it.
  const frameUs = timeMs(() => { for (let i = 0; i < 100; i++) pathAt(doc, i / 99, { intrinsic }); }, timing.runs, timing.warmup) * 10;
  // A filled pair the guard blended by its centre lines (docs/design.md §6.9) paints strokes:
  // only a line crossing itself is a crossing, and the area is what the strokes paint (the
  // guard's record: length × width), centre lines enclosing none.
  const minArea = doc.stroke ? (doc.quality?.minAreaRatio ?? NaN) : q.minAreaRatio;
  const countersKept = countersOf(p, (t) => frameContours(doc, t), doc);
  return { verdict: { ok: true, clean: q.clean, minArea, holesKept: q.holesKeepWinding, prepMs, frameUs, countersKept }, analysis: q, doc };
}

export function shapeblend(p: Ends, timing: Timing = TIMING): Verdict {
  return shapeblendJudged(p, timing).verdict;
}

/**
 * flubber's interpolators for two lists of rings, as its README recommends: interpolate one ring,
 * interpolateAll for equal counts, separate/combine for 1 ↔ n; null for n ↔ m (flubber declines).
 */
export function flubberInterpolators(ra: string[], rb: string[]): Array<(t: number) => string> | null {
  const opts = { maxSegmentLength: 10 };
  return ra.length === rb.length ? (ra.length === 1 ? [flubber.interpolate(ra[0], rb[0], opts)] : flubber.interpolateAll(ra, rb, opts))
    : ra.length === 1 ? flubber.separate(ra[0], rb, opts)
    : rb.length === 1 ? flubber.combine(ra, rb[0], opts)
    : null;
}

/** flubber as its README recommends: interpolate one ring, interpolateAll for equal counts, separate/combine for 1 ↔ n. */
export function flubberBlend(p: Ends, timing: Timing = TIMING): Verdict {
  const A = shapeFromPathData(p.from);
  const B = shapeFromPathData(p.to);
  const ra = ringsOf(A);
  const rb = ringsOf(B);
  const make = () => flubberInterpolators(ra, rb);
  let f = make();
  if (!f) return { ok: false, clean: false, minArea: NaN, holesKept: false, prepMs: NaN, frameUs: NaN, note: 'declined (contour counts differ, both > 1)' };
  const prepMs = timeMs(() => (f = make()), timing.runs, timing.warmup);
  const fs = f as Array<(t: number) => string>;
  const frameAt = (t: number) => fs.flatMap((g) => parsePath(g(t)));
  const frameUs = timeMs(() => { for (let i = 0; i < 20; i++) fs.forEach((g) => g(i / 19)); }, timing.runs, timing.warmup) * 50;
  const hasHoles = A.contours.some((c) => c.depth % 2) || B.contours.some((c) => c.depth % 2);
  return { ok: true, ...judgeFrames(frameAt, hasHoles ? null : fs.map(() => 0), shapeArea(A), shapeArea(B)), prepMs, frameUs, countersKept: countersOf(p, frameAt) };
}

/**
 * GSAP MorphSVGPlugin (bench/gsap-peer.ts, `shapeIndex: 'auto'`), one tween of the whole path.
 * Preparation: making the tween and rendering its first frame (GSAP converts and matches the
 * shapes then). Each frame's holes are the contours nested in it (GSAP keeps every subpath's
 * own winding), so a hole that keeps its winding and stays inside its outline counts as kept.
 */
export function gsapBlend(p: Ends, timing: Timing = TIMING): Verdict {
  const A = shapeFromPathData(p.from);
  const B = shapeFromPathData(p.to);
  const { prepMs, morph: m } = timedGsapMorph(p.from, p.to, timing.runs, timing.warmup);
  const frames = new Map<number, CubicContour[]>();
  for (const t of TIMES) frames.set(t, parsePath(m.at(t)));
  const frameUs = timeMs(() => { for (let i = 0; i < 20; i++) m.at(i / 19); }, timing.runs, timing.warmup) * 50;
  m.kill();
  // Each frame's depths by containment.
  const depths = (cs: CubicContour[]) => buildShape(cs).contours.map((c) => c.depth);
  return { ok: true, ...judgeFrames((t) => frames.get(t)!, depths, shapeArea(A), shapeArea(B)), prepMs, frameUs, countersKept: countersOf(p, (t) => frames.get(t)!) };
}

/** Points at equal arc-length steps of a contour (dense polyline sampling). */
function resample(c: CubicContour, n: number): number[] {
  const p = c.points;
  const poly: number[] = [];
  for (let s = 0; 6 * s + 7 < p.length; s++) {
    const o = 6 * s;
    for (let k = 0; k < 16; k++) {
      const t = k / 16, m = 1 - t;
      poly.push(m * m * m * p[o] + 3 * m * m * t * p[o + 2] + 3 * m * t * t * p[o + 4] + t * t * t * p[o + 6],
        m * m * m * p[o + 1] + 3 * m * m * t * p[o + 3] + 3 * m * t * t * p[o + 5] + t * t * t * p[o + 7]);
    }
  }
  poly.push(poly[0], poly[1]);
  const cum = [0];
  for (let i = 2; i < poly.length; i += 2) cum.push(cum[cum.length - 1] + Math.hypot(poly[i] - poly[i - 2], poly[i + 1] - poly[i - 1]));
  const total = cum[cum.length - 1];
  const out: number[] = [];
  let j = 0;
  for (let k = 0; k < n; k++) {
    const s = (total * k) / n;
    while (j + 1 < cum.length - 1 && cum[j + 1] < s) j++;
    const f = cum[j + 1] > cum[j] ? (s - cum[j]) / (cum[j + 1] - cum[j]) : 0;
    out.push(poly[2 * j] + f * (poly[2 * j + 2] - poly[2 * j]), poly[2 * j + 1] + f * (poly[2 * j + 3] - poly[2 * j + 1]));
  }
  return out;
}

/** The naive baseline: contours in file order, 128 arc-length samples each, best rotation by squared distance. */
export function naiveBlend(p: Ends, timing: Timing = TIMING): Verdict {
  const A = shapeFromPathData(p.from);
  const B = shapeFromPathData(p.to);
  if (A.contours.length !== B.contours.length) return { ok: false, clean: false, minArea: NaN, holesKept: false, prepMs: NaN, frameUs: NaN, note: 'declined (contour counts differ)' };
  const N = 128;
  let pairs: Array<[number[], number[], boolean]> = [];
  const make = () => {
    pairs = A.contours.map((ca, i) => {
      const cb = B.contours[i];
      const a = resample(ca, N);
      const b0 = resample((Math.sign(ca.area) !== Math.sign(cb.area) ? { closed: true, points: reverse(cb.points) } : cb), N);
      let best = 0, bestD = Infinity;
      for (let r = 0; r < N; r++) {
        let d = 0;
        for (let k = 0; k < N; k++) d += (a[2 * k] - b0[2 * ((k + r) % N)]) ** 2 + (a[2 * k + 1] - b0[2 * ((k + r) % N) + 1]) ** 2;
        if (d < bestD) { bestD = d; best = r; }
      }
      const b = Array.from({ length: 2 * N }, (_, k) => b0[(2 * best + k) % (2 * N)]);
      return [a, b, ca.closed];
    });
  };
  make();
  const prepMs = timeMs(make, timing.runs, timing.warmup);
  const frameAt = (t: number) => pairs.map(([a, b]) => polygon(a.map((x, k) => (1 - t) * x + t * b[k])));
  return { ok: true, ...judgeFrames(frameAt, A.contours.map((c) => c.depth), shapeArea(A), shapeArea(B)), prepMs, frameUs: NaN, countersKept: countersOf(p, frameAt) };
}

function reverse(p: readonly number[]): number[] {
  const out: number[] = [];
  for (let i = p.length - 2; i >= 0; i -= 2) out.push(p[i], p[i + 1]);
  return out;
}

/** A closed polygon as a cubic contour of straight segments. */
function polygon(v: number[]): CubicContour {
  const pts = [v[0], v[1]];
  const n = v.length / 2;
  for (let i = 1; i <= n; i++) {
    const x0 = v[2 * (i - 1)], y0 = v[2 * (i - 1) + 1], x1 = v[2 * (i % n)], y1 = v[2 * (i % n) + 1];
    pts.push(x0 + (x1 - x0) / 3, y0 + (y1 - y0) / 3, x0 + (2 * (x1 - x0)) / 3, y0 + (2 * (y1 - y0)) / 3, x1, y1);
  }
  return { closed: true, points: pts };
}
