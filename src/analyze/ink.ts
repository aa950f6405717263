// Judging a blend by its ink, the painted area a viewer sees (docs/design.md §9.1–9.2): how much
// of the ink both ends paint stays painted in every frame, and, for line icons, how far the
// stroke-like thickness of the frames drifts from the ends'.

import { resolveTimes } from './analyze-options.js';
import {
  counterSpans, fillEdges, inkPolylines, intersectSpans, overlapArea, scanEdges, strokeEdges,
  type InkEdges, type InkLattice, type InkSpans, type InkStroke,
} from './ink-raster.js';
import { lineWeight } from './line-weight.js';
import type { Polyline } from '../shape/polyline.js';
import { contoursBounds } from '../shape/control-bounds.js';
import type { CubicContour } from '../shape/types.js';

/**
 * Default lattice: 512 lines across the larger side of the ends' box, so a 2-unit line of a
 * 24-unit icon is about 43 lines wide (its intervals along each line are exact; across lines a
 * horizontal edge is off by at most h/2, 2.3 % of such a line's width). About 0.1 ms per frame
 * of an icon (bench/ink.bench.ts); 256 halves that and doubles the error.
 */
export const DEFAULT_INK_RESOLUTION = 512;

/**
 * The shared-ink measure applies when the ends share at least this fraction of the smaller
 * end's ink. Below it, the ink both ends paint is a sliver (two parts that barely touch, an
 * icon and its mirror image that meet in a corner): a sliver may move aside by its own width and
 * lose everything without anyone seeing a change, so its share kept means nothing.
 */
export const SHARED_INK_MIN_FRACTION = 0.02;

/**
 * An end is band-like (drawn as bands of about one thickness, like a line icon's 2-unit
 * outlines) when its thickness w = 2·area/perimeter is at most this fraction of √area. For a
 * band of width w and length L, w/√area = √(w/L): 0.3 means bands at least 11 times as long
 * as they are wide. A filled disc or square gives 0.5–0.56. Of about 200 icons of each set
 * (every k-th file), these were band-like: Carbon 97.6 %, Fluent regular 99.5 %, Material
 * Symbols outlined 98.6 %, CoreUI 100 % (medians 0.13–0.14); mdi, filled, 80 % (median 0.23:
 * many of its filled icons are drawn in bands too).
 */
export const BAND_MAX_SLENDERNESS = 0.3;

/**
 * Cells of the thickness measure across the larger side of the ends' box (never finer than
 * the lattice): a 2-unit line of a 24-unit icon is about 21 cells wide, so half a cell is under
 * 3 %, at about 2 ms a frame (bench/ink.bench.ts); finer cells cost four times as much each
 * halving.
 */
const THICKNESS_CELLS = 256;

/** Options of {@link judgeInk}. */
export interface InkJudgeOptions {
  /** The fill rule the contours are painted with. Ignored (non-zero union) when `stroke` is given. */
  readonly fillRule: 'nonzero' | 'evenodd';
  /** Frame times in [0, 1] [t = 0.05, 0.10, …, 0.95, as analyzeBlend]. */
  readonly times?: readonly number[];
  /** Lines of the lattice across the larger side of the ends' box [DEFAULT_INK_RESOLUTION = 512]; an integer 8 … 4096. */
  readonly resolution?: number;
  /**
   * How line weight is measured: 'thickness', the mean local thickness (line-weight.ts, on cells
   * of two lattice spacings); 'perimeter', 2·area/perimeter, cheaper and biased (a w × L bar
   * reads w·L/(L + w), so cuts and short pieces read as thin) [thickness].
   */
  readonly lineWeight?: 'thickness' | 'perimeter';
  /**
   * The contours are centre lines stroked at width (1 − t)·w₀ + t·w₁ (the ends at w₀ and w₁):
   * the ink is the stroked area (a union of a rectangle per flattened edge and the caps and
   * joins; miter joins as bevels) [absent: the contours are filled].
   */
  readonly stroke?: {
    readonly width: readonly [number, number];
    readonly cap?: 'butt' | 'round' | 'square';
    readonly join?: 'miter' | 'round' | 'bevel';
  };
  /**
   * With `stroke`: the ends given are filled outlines under `fillRule` (the inputs of a blend of
   * their centre lines, docs/design.md §6.9), and only the frames are stroked: the ink judged
   * against what the inputs paint [false].
   */
  readonly filledEnds?: boolean;
}

/** The ink of one frame. */
export interface InkFrameJudgement {
  readonly t: number;
  /** |F(t) ∩ A ∩ B| / |A ∩ B|: the share of the ends' common ink still painted (1 when the measure does not apply). */
  readonly sharedKept: number;
  /** Line weight of the frame's ink (mean local thickness, line-weight.ts), user units; null unless `lineLike` (not measured). */
  readonly weight: number | null;
  /**
   * How far the weight lies outside the ends' weights, relative to the nearer one:
   * 1 − weight / min(w₀, w₁) below them, weight / max(w₀, w₁) − 1 above them, 0 between them
   * (weightDriftOf); null unless `lineLike`.
   */
  readonly weightDrift: number | null;
  /** The frame's painted area, user units². */
  readonly area: number;
  /** 1 − |F(t) ∩ C| / |C|, C the counters both ends enclose: the share of them still unpainted (1 when the measure does not apply). */
  readonly countersKept: number;
}

/** What {@link judgeInk} finds. */
export interface InkJudgement {
  /** The rule the ink was judged under ('nonzero' for strokes: a stroke paints the union of its pieces). */
  readonly fillRule: 'nonzero' | 'evenodd';
  /** Lines of the lattice across the larger side of the ends' box. */
  readonly resolution: number;
  /** The lattice spacing, user units. */
  readonly cell: number;
  /** Painted area of the ends, user units². */
  readonly areaFrom: number;
  readonly areaTo: number;
  /** |A ∩ B|, user units². */
  readonly sharedArea: number;
  /** |A ∩ B| ≥ SHARED_INK_MIN_FRACTION · min(|A|, |B|), and > 0. */
  readonly sharedApplies: boolean;
  /** min over the frames of sharedKept (1 when !sharedApplies or no frame). */
  readonly minSharedKept: number;
  /** Time of that frame (NaN when !sharedApplies or no frame). */
  readonly minSharedKeptAt: number;
  /**
   * |C|, C = the counters both ends enclose (counterSpans: unpainted space the ink surrounds, the
   * inside of an "o" or of a ring), user units².
   */
  readonly countersArea: number;
  /** |C| ≥ SHARED_INK_MIN_FRACTION · min(|A|, |B|), and > 0. */
  readonly countersApply: boolean;
  /** min over the frames of countersKept (1 when !countersApply or no frame): a counter both ends keep open that a frame fills closes. */
  readonly minCountersKept: number;
  /** Time of that frame (NaN when !countersApply or no frame). */
  readonly minCountersKeptAt: number;
  /** Both ends band-like (see BAND_MAX_SLENDERNESS). */
  readonly lineLike: boolean;
  /** Line weight of each end's ink (mean local thickness), user units (NaN when an end paints nothing). */
  readonly weightFrom: number;
  readonly weightTo: number;
  /** max over the frames of weightDrift (0 when !lineLike or no frame). */
  readonly maxWeightDrift: number;
  /** Time of that frame (NaN when !lineLike or no frame). */
  readonly maxWeightDriftAt: number;
  /**
   * The drift of the measure before it, against the weight interpolated between the ends,
   * max |w(t) / ((1 − t)·w₀ + t·w₁) − 1| over the same frames (0 when !lineLike): ends of
   * different weights (a badge's dot, a filled pupil read as thick ink) made lines that keep
   * their width read as drifting. Kept so that figures measured with it can be compared.
   */
  readonly maxInterpolatedWeightDrift: number;
  /**
   * The drift of the earlier measure, thickness 2·area/perimeter, in the same frames (0 when
   * !lineLike): it reads a w × L bar as w·L/(L + w), so short pieces and cuts count as thinning.
   * Kept so that figures measured with it can be compared.
   */
  readonly maxPerimeterWeightDrift: number;
  readonly frames: InkFrameJudgement[];
}

/** One painted set and its measures, on the judgement's lattice. */
export interface Ink {
  readonly spans: InkSpans;
  readonly area: number;
  /** Boundary length, or NaN when not measured. */
  readonly perimeter: number;
}

/** The prepared lattice of one judgement: where the ends are, how to flatten and paint. */
export interface InkContext {
  readonly lattice: InkLattice;
  readonly rule: 'nonzero' | 'evenodd';
  readonly tolerance: number;
  readonly eps: number;
  readonly stroke: InkStroke | null;
  readonly lineWeight: 'thickness' | 'perimeter';
  /** The rule the ends are filled with when they are filled while the frames are stroked (options.filledEnds), else null. */
  readonly endsFilled?: 'nonzero' | 'evenodd' | null;
}

/**
 * Judges any blend given by its ends and a frame function (used for peers too: GSAP or flubber
 * frames given as contours), by the ink painted under the fill rule:
 *
 * - shared ink: S = A ∩ B, the ink both ends paint; for each frame F(t), sharedKept =
 *   |F(t) ∩ S| / |S|, and minSharedKept its minimum. A blend that moves what both ends agree on
 *   loses it; a blend of a shape with itself keeps 1 everywhere. Only judged when |S| is at
 *   least SHARED_INK_MIN_FRACTION of the smaller end's ink (`sharedApplies`);
 * - counters: C = the unpainted space both ends enclose (the inside of an "o", of a ring,
 *   of a lock's shackle; counterSpans); for each frame countersKept = 1 − |F(t) ∩ C| / |C|, and
 *   minCountersKept its minimum: a blend that melts a line icon into a blob, or lets the bowl
 *   of a letter fill, closes them. Judged when |C| is at least SHARED_INK_MIN_FRACTION of the
 *   smaller end's ink (`countersApply`);
 * - line weight: where both ends are band-like (`lineLike`: 2·area/perimeter small against
 *   √area), w = the mean local thickness of the painted set (line-weight.ts: w for a band of
 *   width w, whatever its length, ends and cuts; D over a blob of diameter D), weightDrift per
 *   frame = how far w(t) lies outside [min(w₀, w₁), max(w₀, w₁)], relative to the nearer end
 *   (weightDriftOf), and maxWeightDrift its maximum: a line icon whose lines fatten or thin in
 *   between beyond either end's weight.
 *
 * The painted sets are scanned on one lattice for the whole judgement: horizontal lines through
 * cell centres, spacing h = (larger side of the ends' control box) / resolution, each line
 * painted exactly (its intervals between the sorted crossings of the flattened edges, by
 * winding number under the fill rule), areas by the midpoint rule across lines; the perimeter
 * by a second scan along columns (see `scanEdges`). Curves are flattened to h/8. A frame is
 * scanned over its own box on the same lattice, so parts that travel outside the ends' box
 * are counted.
 *
 * Cost: one fill of each end, one per frame (two scans per frame when lineLike); about
 * 0.1 ms per frame for an icon at the default resolution (bench/ink.bench.ts).
 *
 * @param from - the contours at t = 0; not modified
 * @param to - the contours at t = 1; not modified
 * @param frameAt - the contours at time t
 * @param options - fill rule, times, resolution, stroke
 * @returns a new judgement
 * @throws RangeError for bad options (naming the option)
 * @throws TypeError when `frameAt` does not return an array
 */
export function judgeInk(
  from: readonly CubicContour[], to: readonly CubicContour[],
  frameAt: (t: number) => readonly CubicContour[], options: InkJudgeOptions,
): InkJudgement {
  return weighJudgement(paintWhere(from, to, frameAt, options, false)!);
}

/**
 * {@link judgeInk} painted but not weighed (see {@link PaintedInk}; {@link weighJudgement}
 * completes it with judgeInk's very numbers), or null as soon as the ends are found to share
 * too little ink for the shared-ink measure to apply (no frame painted then): the quality guard
 * judges only blends whose ends share ink, and reads the line weight of few of them.
 */
export function paintSharedInk(
  from: readonly CubicContour[], to: readonly CubicContour[],
  frameAt: (t: number) => readonly CubicContour[], options: InkJudgeOptions,
): PaintedInk | null {
  return paintWhere(from, to, frameAt, options, true);
}

/**
 * {@link judgeInk} painted but not weighed, never null (see {@link paintSharedInk}):
 * weighJudgement and maxWeightDriftOf complete it with judgeInk's very numbers.
 */
export function paintInk(
  from: readonly CubicContour[], to: readonly CubicContour[],
  frameAt: (t: number) => readonly CubicContour[], options: InkJudgeOptions,
): PaintedInk {
  return paintWhere(from, to, frameAt, options, false)!;
}

function paintWhere(
  from: readonly CubicContour[], to: readonly CubicContour[],
  frameAt: (t: number) => readonly CubicContour[], options: InkJudgeOptions, sharedOnly: boolean,
): PaintedInk | null {
  const ctx = inkContext(from, to, options);
  const times = options.times === undefined ? resolveTimes({}) : resolveTimes({ times: options.times });
  if (typeof frameAt !== 'function') throw new TypeError('judgeInk: frameAt must be a function');
  const widths = options.stroke?.width;
  const polylinesAt = (t: number): readonly CubicContour[] => {
    const f = frameAt(t);
    if (!Array.isArray(f)) throw new TypeError(`judgeInk: frameAt(${t}) must return an array of contours`);
    return f;
  };
  return paintJudgement(
    ctx,
    inkPolylines(from, ctx.tolerance), inkPolylines(to, ctx.tolerance),
    (t) => inkPolylines(polylinesAt(t), ctx.tolerance),
    times,
    widths ? (t) => (1 - t) * widths[0] + t * widths[1] : null,
    resolutionOf(options),
    sharedOnly,
  );
}

function resolutionOf(options: InkJudgeOptions): number {
  const r = options.resolution ?? DEFAULT_INK_RESOLUTION;
  if (!Number.isInteger(r) || r < 8 || r > 4096) {
    throw new RangeError(`option "resolution" must be an integer from 8 to 4096, got ${String(options.resolution)}`);
  }
  return r;
}

/**
 * Checks the options and lays the lattice over the ends.
 *
 * @throws RangeError for bad options
 */
export function inkContext(from: readonly CubicContour[], to: readonly CubicContour[], options: InkJudgeOptions): InkContext {
  if (options === null || typeof options !== 'object') throw new TypeError('judgeInk options must be an object');
  const rule = options.fillRule;
  if (rule !== 'nonzero' && rule !== 'evenodd') {
    throw new RangeError(`option "fillRule" must be "nonzero" or "evenodd", got ${String(rule)}`);
  }
  const resolution = resolutionOf(options);
  const lineWeight = options.lineWeight ?? 'thickness';
  if (lineWeight !== 'thickness' && lineWeight !== 'perimeter') {
    throw new RangeError(`option "lineWeight" must be "thickness" or "perimeter", got ${String(options.lineWeight)}`);
  }
  let stroke: InkStroke | null = null;
  if (options.stroke !== undefined) {
    const s = options.stroke;
    const w = s?.width;
    if (!Array.isArray(w) || w.length !== 2 || !w.every((x) => typeof x === 'number' && x >= 0 && Number.isFinite(x))) {
      throw new RangeError(`option "stroke.width" must be two finite numbers ≥ 0, got ${String(w)}`);
    }
    const cap = s.cap ?? 'butt', join = s.join ?? 'miter';
    if (cap !== 'butt' && cap !== 'round' && cap !== 'square') throw new RangeError(`option "stroke.cap" must be "butt", "round" or "square", got ${String(cap)}`);
    if (join !== 'miter' && join !== 'round' && join !== 'bevel') throw new RangeError(`option "stroke.join" must be "miter", "round" or "bevel", got ${String(join)}`);
    stroke = { cap, join };
  }
  let { minX, minY, maxX, maxY } = contoursBounds([...from, ...to]);
  if (stroke && options.stroke) {
    const reach = Math.max(...options.stroke.width) / 2;
    minX -= reach; minY -= reach; maxX += reach; maxY += reach;
  }
  if (!(minX <= maxX) || !Number.isFinite(minX + maxX + minY + maxY)) { minX = 0; minY = 0; maxX = 0; maxY = 0; }
  const size = Math.max(maxX - minX, maxY - minY) || Math.max(1, Math.abs(minX), Math.abs(minY));
  const h = size / resolution;
  const endsFilled = stroke && options.filledEnds === true ? rule : null;
  return { lattice: { ox: minX, oy: minY, h }, rule: stroke ? 'nonzero' : rule, tolerance: h / 8, eps: size * 1e-12, stroke, lineWeight, endsFilled };
}

/**
 * The ink judgement on already flattened polylines (analyzeBlend shares them with its crossing
 * tests when their tolerance is finer than the context's).
 *
 * @param ctx - from {@link inkContext}
 * @param from - the ends, flattened
 * @param to - the ends, flattened
 * @param frameAt - the flattened frame at t
 * @param times - frame times
 * @param width - the stroke width at t, or null for fills
 * @param resolution - recorded in the judgement
 */
export function judgeInkPrepared(
  ctx: InkContext, from: readonly Polyline[], to: readonly Polyline[],
  frameAt: (t: number) => readonly Polyline[], times: readonly number[],
  width: ((t: number) => number) | null, resolution: number,
): InkJudgement {
  return weighJudgement(paintJudgement(ctx, from, to, frameAt, times, width, resolution)!);
}

/**
 * A judgement painted but not yet weighed: the ends, their common ink and every frame painted,
 * the shares of common ink kept known; the line weights (the costly part: a distance transform
 * per painted set) not measured yet. {@link weighJudgement} completes it, with the very numbers
 * judgeInkPrepared gives; the quality guard weighs only the judgements whose weight it reads.
 */
export interface PaintedInk {
  readonly ctx: InkContext;
  readonly resolution: number;
  readonly from: Ink;
  readonly to: Ink;
  readonly sharedArea: number;
  readonly sharedApplies: boolean;
  /** Each end's 2·area/perimeter (NaN where it has no perimeter). */
  readonly slenderFrom: number;
  readonly slenderTo: number;
  readonly lineLike: boolean;
  readonly minSharedKept: number;
  readonly minSharedKeptAt: number;
  readonly frames: ReadonlyArray<{ readonly t: number; readonly ink: Ink; readonly sharedKept: number }>;
}

/**
 * The painting half of judgeInkPrepared, or null where `sharedOnly` and the ends share too
 * little ink for the measure to apply (no frame painted then).
 */
export function paintJudgement(
  ctx: InkContext, from: readonly Polyline[], to: readonly Polyline[],
  frameAt: (t: number) => readonly Polyline[], times: readonly number[],
  width: ((t: number) => number) | null, resolution: number, sharedOnly = false,
): PaintedInk | null {
  const { h } = ctx.lattice;
  const ends = ctx.endsFilled ? { ...ctx, stroke: null, rule: ctx.endsFilled } : ctx;
  const a = paint(ends, from, width ? width(0) : 0, true);
  const b = paint(ends, to, width ? width(1) : 0, true);
  const shared = intersectSpans(a.spans, b.spans, h);
  const sharedArea = shared.area;
  const sharedApplies = sharedArea > 0 && sharedArea >= SHARED_INK_MIN_FRACTION * Math.min(a.area, b.area);
  if (sharedOnly && !sharedApplies) return null;
  const slenderFrom = a.perimeter > 0 ? (2 * a.area) / a.perimeter : NaN;
  const slenderTo = b.perimeter > 0 ? (2 * b.area) / b.perimeter : NaN;
  const lineLike = bandLike(a.area, slenderFrom) && bandLike(b.area, slenderTo);
  const frames: Array<{ t: number; ink: Ink; sharedKept: number }> = [];
  let minSharedKept = 1, minSharedKeptAt = NaN;
  for (const t of times) {
    const f = paint(ctx, frameAt(t), width ? width(t) : 0, lineLike);
    const sharedKept = sharedApplies ? Math.min(1, overlapArea(f.spans, shared, h) / sharedArea) : 1;
    if (sharedApplies && (sharedKept < minSharedKept || Number.isNaN(minSharedKeptAt))) {
      minSharedKept = Math.min(minSharedKept, sharedKept);
      minSharedKeptAt = t;
    }
    frames.push({ t, ink: f, sharedKept });
  }
  return { ctx, resolution, from: a, to: b, sharedArea, sharedApplies, slenderFrom, slenderTo, lineLike, minSharedKept, minSharedKeptAt, frames };
}

/** The weighing half of judgeInkPrepared: the line weights and the counters of a painted judgement, and the whole judgement. */
export function weighJudgement(p: PaintedInk): InkJudgement {
  const { ctx, resolution, from: a, to: b } = p;
  const w = weighFrames(p);
  // The counters both ends keep open, and how much of them each frame leaves open.
  const h = ctx.lattice.h;
  const counters = intersectSpans(counterSpans(a.spans, h), counterSpans(b.spans, h), h);
  const countersArea = counters.area;
  const countersApply = countersArea > 0 && countersArea >= SHARED_INK_MIN_FRACTION * Math.min(a.area, b.area);
  let minCountersKept = 1, minCountersKeptAt = NaN;
  const frames: InkFrameJudgement[] = p.frames.map(({ t, ink: f, sharedKept }, k) => {
    const countersKept = countersApply ? Math.max(0, 1 - overlapArea(f.spans, counters, h) / countersArea) : 1;
    if (countersApply && (countersKept < minCountersKept || Number.isNaN(minCountersKeptAt))) {
      minCountersKept = Math.min(minCountersKept, countersKept);
      minCountersKeptAt = t;
    }
    return { t, sharedKept, weight: w.frames[k].weight, weightDrift: w.frames[k].weightDrift, area: f.area, countersKept };
  });
  return {
    fillRule: ctx.rule, resolution, cell: ctx.lattice.h,
    areaFrom: a.area, areaTo: b.area,
    sharedArea: p.sharedArea, sharedApplies: p.sharedApplies, minSharedKept: p.minSharedKept, minSharedKeptAt: p.minSharedKeptAt,
    countersArea, countersApply, minCountersKept, minCountersKeptAt,
    lineLike: p.lineLike, weightFrom: w.weightFrom, weightTo: w.weightTo, maxWeightDrift: w.maxWeightDrift, maxWeightDriftAt: w.maxWeightDriftAt,
    maxPerimeterWeightDrift: w.maxPerimeterWeightDrift, maxInterpolatedWeightDrift: w.maxInterpolatedWeightDrift,
    frames,
  };
}

/**
 * The largest weight drift of a painted judgement (weighJudgement's `maxWeightDrift`, the same
 * number), without the rest of the judgement: the quality guard reads only this.
 */
export function maxWeightDriftOf(p: PaintedInk): number {
  return weighFrames(p).maxWeightDrift;
}

/** The line weights of a painted judgement: its ends', each frame's and the drifts (a distance transform per painted set, where lineLike). */
function weighFrames(p: PaintedInk) {
  const { ctx, resolution, from: a, to: b, lineLike, slenderFrom, slenderTo } = p;
  const thickness = ctx.lineWeight === 'thickness';
  const step = Math.max(1, Math.round(resolution / THICKNESS_CELLS));
  // (Ink thinner than the thickness measure's cells covers none of their centres: 2·area/perimeter then.)
  const weightOf = (ink: Ink, slender: number) => {
    const w = thickness ? lineWeight(ink.spans, ctx.lattice, step) : 0;
    return w > 0 ? w : slender;
  };
  const driftOf = (w: number, expected: number) => (expected > 0 ? Math.abs(w / expected - 1) : w > 0 ? Infinity : 0);
  const weightFrom = a.area > 0 ? weightOf(a, slenderFrom) : NaN;
  const weightTo = b.area > 0 ? weightOf(b, slenderTo) : NaN;
  let maxWeightDrift = 0, maxWeightDriftAt = NaN, maxPerimeterWeightDrift = 0, maxInterpolatedWeightDrift = 0;
  const frames = p.frames.map(({ t, ink: f }) => {
    let weight: number | null = null, weightDrift: number | null = null;
    if (lineLike) {
      const slender = f.perimeter > 0 ? (2 * f.area) / f.perimeter : 0;
      weight = f.area > 0 ? weightOf(f, slender) : 0;
      weightDrift = weightDriftOf(weight, weightFrom, weightTo);
      maxInterpolatedWeightDrift = Math.max(maxInterpolatedWeightDrift, driftOf(weight, (1 - t) * weightFrom + t * weightTo));
      maxPerimeterWeightDrift = Math.max(maxPerimeterWeightDrift, driftOf(slender, (1 - t) * slenderFrom + t * slenderTo));
      if (weightDrift > maxWeightDrift || Number.isNaN(maxWeightDriftAt)) {
        maxWeightDrift = Math.max(maxWeightDrift, weightDrift);
        maxWeightDriftAt = t;
      }
    }
    return { weight, weightDrift };
  });
  return { weightFrom, weightTo, maxWeightDrift, maxWeightDriftAt, maxPerimeterWeightDrift, maxInterpolatedWeightDrift, frames };
}

/**
 * The drift of a frame's line weight w from the ends' weights a and b: how far w lies outside
 * [min(a, b), max(a, b)], relative to the nearer end (1 − w / min below, w / max − 1 above, 0
 * between). A frame whose lines keep either end's width has not drifted: a badge's dot or a
 * filled part that appears late raises the end's mean thickness, not the lines'. Infinity where
 * an end has no weight and the frame has some.
 */
export function weightDriftOf(w: number, a: number, b: number): number {
  const lo = Math.min(a, b), hi = Math.max(a, b);
  if (!(lo > 0)) return w > 0 ? Infinity : 0;
  return w < lo ? 1 - w / lo : w > hi ? w / hi - 1 : 0;
}

/** Whether ink of this area and thickness is band-like. */
function bandLike(area: number, weight: number): boolean {
  return area > 0 && weight > 0 && weight <= BAND_MAX_SLENDERNESS * Math.sqrt(area);
}

/** Paints flattened contours (filled, or stroked at `width`) on the context's lattice. */
function paint(ctx: InkContext, polylines: readonly Polyline[], width: number, perimeter: boolean): Ink {
  const edges: InkEdges = ctx.stroke ? strokeEdges(polylines, width / 2, ctx.stroke) : fillEdges(polylines);
  const { h, oy, ox } = ctx.lattice;
  if (edges.count === 0) return { spans: scanEdges(edges, ctx.lattice, 0, 0, ctx.rule, false, ctx.eps), area: 0, perimeter: 0 };
  const r0 = Math.floor((edges.minY - oy) / h) - 1, r1 = Math.ceil((edges.maxY - oy) / h) + 1;
  const spans = scanEdges(edges, ctx.lattice, r0, r1, ctx.rule, false, ctx.eps);
  let p = NaN;
  if (perimeter) {
    const c0 = Math.floor((edges.minX - ox) / h) - 1, c1 = Math.ceil((edges.maxX - ox) / h) + 1;
    p = spans.boundary + scanEdges(edges, ctx.lattice, c0, c1, ctx.rule, true, ctx.eps).boundary;
  }
  return { spans, area: spans.area, perimeter: p };
}
