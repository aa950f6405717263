// A blend with everything the demo shows about it: the document, its timing, the analysis of
// its frames, the corresponding knots of every contour pair, and the correspondence lattice of
// the largest pair with its least-work path. Runs in the demo's Web Worker and in
// scripts/make-figures.mjs (bundled by esbuild); DOM-free.

import { analyzeBlend } from '../src/analyze/index.js';
import { blendWithPlan } from '../src/blend/blend.js';
import type { BlendOptions } from '../src/blend/blend-options.js';
import type { BlendPlan } from '../src/blend/plan-blend.js';
import { evaluateAt } from '../src/bspline/evaluate-at.js';
import { arrivalKink, moveWork, type EdgeCostContext } from '../src/correspond/edge-cost.js';
import type { BlendDocumentV1, SplineV1, StrokeV1, WorkV1 } from '../src/format/types.js';
import type { PreparedContour } from '../src/prepare/prepare-contour.js';
import type { FillRule } from '../src/shape/types.js';
import { shapeFromPathData } from '../src/svg/shape-from-path-data.js';
import { roundWork } from '../src/work/work-breakdown.js';

/** One end of a blend as the page sends it: filled path data, or centre lines and their stroke. */
export interface InsightShape {
  readonly d: string;
  readonly fillRule: FillRule;
  readonly paint?: 'fill' | 'stroke';
  readonly stroke?: { readonly width: number; readonly cap: StrokeV1['cap']; readonly join: StrokeV1['join'] } | null;
}

/**
 * blend()'s paint options for two ends: both filled (none), or both stroked (paint 'stroke',
 * the width of each end, the first end's caps and joins).
 * @throws RangeError if one end is stroked and the other filled (as the CLI's paint-mismatch)
 */
export function paintOptions(from: InsightShape, to: InsightShape): Pick<BlendOptions, 'paint' | 'stroke'> {
  const a = from.paint === 'stroke', b = to.paint === 'stroke';
  if (a !== b) throw new RangeError(`the ${a ? 'start' : 'end'} is stroked (centre lines) and the ${a ? 'end' : 'start'} filled: give two filled or two stroked shapes`);
  if (!a) return {};
  const w = (s: InsightShape) => s.stroke?.width ?? 1;
  return { paint: 'stroke', stroke: { width: [w(from), w(to)], cap: from.stroke?.cap ?? 'round', join: from.stroke?.join ?? 'round' } };
}

/** The options the demo lets the user change (the rest are blend()'s defaults). */
export type InsightOptions = Pick<BlendOptions, 'stretch' | 'bend' | 'kink' | 'travel' | 'softKnots' | 'vanishSpan'>;

/** The measurable look of the blend (analyzeBlend over t = 0.05 … 0.95, linear path). */
export interface AnalysisSummary {
  readonly clean: boolean;
  readonly endsClean: boolean;
  readonly selfCrossingFrames: number;
  readonly mutualCrossingFrames: number;
  readonly frames: number;
  readonly firstCrossingAt: number | null;
  readonly minAreaRatio: number;
  readonly minAreaRatioAt: number;
  readonly holesKeepWinding: boolean;
}

/**
 * The correspondence lattice of one contour pair (Sederberg & Greenwood 1995, §5): row i is the
 * distinct knot (startA + i) mod R of the first contour, column j the knot (startB + j) mod C of
 * the second (open contours: startA = startB = 0). The least-work path runs from node (0, 0) to
 * node (R, C).
 */
export interface LatticeInsight {
  /** Index of the pair in doc.contours. */
  readonly pair: number;
  readonly closed: boolean;
  /** Span counts R (rows of cells) and C (columns of cells). */
  readonly rows: number;
  readonly cols: number;
  readonly startA: number;
  readonly startB: number;
  readonly nodes: ReadonlyArray<readonly [number, number]>;
  /** The points of the R + 1 row knots and C + 1 column knots in lattice order, interleaved x, y. */
  readonly rowPoints: readonly number[];
  readonly colPoints: readonly number[];
  /** Whether each row / column knot is a corner (a kink θ ≠ 0). */
  readonly rowCorner: readonly boolean[];
  readonly colCorner: readonly boolean[];
  /**
   * Work of the diagonal move from node (i, j) to (i + 1, j + 1): span i mapped onto span j,
   * with the kink at the node it arrives at; R·C numbers, row-major.
   */
  readonly heat: readonly number[];
  /** Work of the path as the search reports it (equals the pair's work in the document). */
  readonly work: WorkV1;
  readonly stats: { readonly starts: number; readonly pruned: number; readonly nodes: number };
}

/** Corresponding points of one contour pair: the i-th knot of one end and the i-th of the other. */
export interface KnotLinks {
  readonly from: readonly number[];
  readonly to: readonly number[];
}

/** Everything the demo shows about one blend. */
export interface BlendInsight {
  readonly doc: BlendDocumentV1;
  /** Milliseconds spent in blend(). */
  readonly blendMs: number;
  readonly analysis: AnalysisSummary | null;
  readonly analysisMs: number;
  /** Why the analysis is missing, if it is. */
  readonly analysisError?: string;
  /** One entry per doc.contours entry. */
  readonly links: readonly KnotLinks[];
  readonly lattice: LatticeInsight | null;
}

/**
 * Blends two outlines and gathers what the demo draws about the blend.
 *
 * @param now - a clock in milliseconds (performance.now where there is one)
 * @throws SvgPathError / RangeError as blend() does
 */
export function blendInsight(from: InsightShape, to: InsightShape, options: InsightOptions, now: () => number = () => performance.now()): BlendInsight {
  const shapeA = shapeFromPathData(from.d, from.fillRule);
  const shapeB = shapeFromPathData(to.d, to.fillRule);
  const t0 = now();
  const { doc, plan } = blendWithPlan(shapeA, shapeB, { ...options, ...paintOptions(from, to) });
  const blendMs = now() - t0;

  const { analysis, analysisError, analysisMs } = analyseDocument(doc, now);
  const lattice = largestLattice(plan);
  return { doc, blendMs, analysis, analysisMs, analysisError, links: doc.contours.map((c) => knotLinks(c.from, c.to, c.closed)), lattice };
}

/** The analysis the page shows (analyzeBlend's summary), its time, or why it is missing. */
export function analyseDocument(doc: BlendDocumentV1, now: () => number = () => performance.now()): Pick<BlendInsight, 'analysis' | 'analysisError' | 'analysisMs'> {
  let analysis: AnalysisSummary | null = null;
  let analysisError: string | undefined;
  const t1 = now();
  try {
    const a = analyzeBlend(doc);
    analysis = {
      clean: a.clean,
      endsClean: a.endsClean,
      selfCrossingFrames: a.selfCrossingFrames,
      mutualCrossingFrames: a.mutualCrossingFrames,
      frames: a.frames.length,
      firstCrossingAt: a.firstCrossing ? a.firstCrossing.t : null,
      minAreaRatio: a.minAreaRatio,
      minAreaRatioAt: a.minAreaRatioAt,
      holesKeepWinding: a.holesKeepWinding,
    };
  } catch (e) {
    analysisError = (e as Error).message;
  }
  const analysisMs = now() - t1;
  return { analysis, analysisError, analysisMs };
}

/** The points at the distinct knots of both ends (a closed contour's seam once). */
export function knotLinks(a: SplineV1, b: SplineV1, closed: boolean): KnotLinks {
  const K = a.knots;
  const n = a.points.length / 2;
  const from: number[] = [];
  const to: number[] = [];
  for (let m = 3; m <= n; m++) {
    if (m > 3 && K[m] === K[m - 1]) continue;
    if (m === n && closed && n > 3) break;
    from.push(...evaluateAt(a, K[m]));
    to.push(...evaluateAt(b, b.knots[m]));
  }
  return { from, to };
}

/**
 * The lattice of the contour pair with the most arc length (both ends present), read from the
 * plan of the document blend() kept: its prepared contours, correspondence and settings.
 */
function largestLattice(plan: BlendPlan): LatticeInsight | null {
  let pair = -1;
  plan.pairs.forEach((p, k) => {
    if (!p.a || !p.b || !p.corr) return;
    const best = pair >= 0 ? plan.pairs[pair] : null;
    if (!best || p.a.length + p.b.length > best.a!.length + best.b!.length) pair = k;
  });
  if (pair < 0) return null;
  const { a, b, corr } = plan.pairs[pair] as Required<BlendPlan['pairs'][number]>;
  const { work: params, scale } = plan.settings;
  const R = a.table.spanLength.length;
  const C = b.table.spanLength.length;
  const row = (i: number) => (a.closed ? (corr.startA + i) % R : i);
  const col = (j: number) => (b.closed ? (corr.startB + j) % C : j);
  const ctx: EdgeCostContext = { a: a.table, b: b.table, params, scale, positions: { a: a.knotPositions, b: b.knotPositions } };
  const diagonal = { dr: 1, dc: 1 } as const;
  const heat: number[] = [];
  for (let i = 0; i < R; i++) {
    for (let j = 0; j < C; j++) {
      heat.push(moveWork(ctx, row(i), col(j), diagonal).total + arrivalKink(ctx, row(i + 1), col(j + 1), diagonal));
    }
  }
  const points = (c: PreparedContour, n: number, at: (k: number) => number) => {
    const out: number[] = [];
    for (let k = 0; k <= n; k++) out.push(...evaluateAt(c.spline, c.table.u[at(k)]));
    return out;
  };
  const corners = (c: PreparedContour, n: number, at: (k: number) => number) =>
    Array.from({ length: n + 1 }, (_, k) => c.table.kink[at(k)] !== 0);
  return {
    pair, closed: a.closed, rows: R, cols: C, startA: corr.startA, startB: corr.startB,
    nodes: corr.nodes.map(([i, j]) => [i, j] as const),
    rowPoints: points(a, R, row), colPoints: points(b, C, col),
    rowCorner: corners(a, R, row), colCorner: corners(b, C, col),
    heat,
    work: roundWork(corr.work),
    stats: corr.stats,
  };
}
