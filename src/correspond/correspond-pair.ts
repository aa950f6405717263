// One pair of corresponding contours: the least-work search between two prepared contours,
// closed pairs over every start, anchored pairs through their anchors.

import { BlendInputError } from '../shape/blend-input-error.js';
import { buildSpanTable } from '../bspline/build-span-table.js';
import { evaluateAt } from '../bspline/evaluate-at.js';
import { rotateClosedSpline } from '../bspline/rotate-closed-spline.js';
import { normalizedKnotPositions, type PreparedContour } from '../prepare/prepare-contour.js';
import type { WorkBreakdown } from '../work/work-breakdown.js';
import type { WorkParams } from '../work/work-params.js';
import { findAnchoredPath } from './find-anchored-path.js';
import { findLeastWorkPath, type LeastWorkPath } from './find-least-work-path.js';
import type { Move } from './moves.js';

/**
 * Node relaxations after which a closed pair's search tries no further start (about 40 ms of
 * lattice search on the bench machine). No pair of the bench corpus comes near it (the most,
 * 'm' of Courier → Tinos, relaxes 190,000); a nearly symmetric closed curve of a few hundred
 * spans, whose bound prunes little, needs millions (docs/design.md §4.8).
 */
export const SEARCH_NODE_BUDGET = 1_000_000;

/**
 * Lattice nodes (R + 1)(C + 1) above which a pair is searched with unit moves only (maxRun 1):
 * the multi-span entries of the cost tables are most of their cost, and a lattice this fine
 * (over 400 × 400 spans) has spans short enough for unit moves to follow any correspondence.
 */
export const UNIT_MOVES_LATTICE = 160_000;

/** The longest run a pair of R and C spans is searched with, given the one asked for. */
export function pairMaxRun(R: number, C: number, maxRun: number): number {
  return (R + 1) * (C + 1) > UNIT_MOVES_LATTICE ? 1 : maxRun;
}

/** What the search needs besides the two contours. */
export interface PairSearchSettings {
  readonly work: WorkParams;
  /** Common length scale of the blend (lengths are divided by it). */
  readonly scale: number;
  readonly maxRun: number;
  readonly band: number | null;
  /** Most lattice nodes (R + 1)(C + 1) a pair may have (BlendOptions.limits.lattice) [no limit]. */
  readonly maxLattice?: number;
  /**
   * Anchors of this pair: parameter values (knots of the prepared splines) that must
   * correspond, one on each contour.
   */
  readonly anchors?: ReadonlyArray<{ readonly a: number; readonly b: number }>;
}

/** The correspondence of a pair, in the first contour's and second contour's own indices. */
export interface PairCorrespondence {
  /** Starting distinct knot on each contour (0 for open contours). */
  readonly startA: number;
  readonly startB: number;
  /** Nodes (i, j): knot (startA + i) of a with knot (startB + j) of b, modulo the span counts. */
  readonly nodes: ReadonlyArray<readonly [number, number]>;
  readonly moves: readonly Move[];
  readonly work: WorkBreakdown;
  readonly stats: LeastWorkPath['stats'];
}

/**
 * The least-work correspondence of two prepared contours (both closed or both open).
 *
 * Bounded work: a lattice over UNIT_MOVES_LATTICE nodes is searched with unit moves, and a
 * closed pair tries no further start once SEARCH_NODE_BUDGET nodes are relaxed; the document
 * records either (ContourPairV1.search).
 *
 * Closed pairs search every start of the contour with fewer spans against the other's seam
 * (the work model is symmetric, so either may be rotated; fewer rows means fewer starts),
 * trying first the starts whose point sits where the other's seam sits relative to the
 * contours' centroids and sizes: a good first bound lets the exact search prune the rest.
 */
export function correspondPair(a: PreparedContour, b: PreparedContour, s: PairSearchSettings): PairCorrespondence {
  const R = a.table.spanLength.length, C = b.table.spanLength.length;
  if (s.maxLattice !== undefined && (R + 1) * (C + 1) > s.maxLattice) {
    throw new BlendInputError('too-large', 'limits.lattice', `contour ${a.index} of "from" (${R} spans) and contour ${b.index} of "to" (${C} spans) make a lattice of ${(R + 1) * (C + 1)} nodes, more than the limit of ${s.maxLattice} (option limits.lattice raises it; fewer soft knots, option softKnots, make fewer spans)`);
  }
  if (s.anchors && s.anchors.length > 0) return correspondAnchored(a, b, s, s.anchors);
  const transposed = a.closed && b.table.spanLength.length < a.table.spanLength.length;
  const rows = transposed ? b : a;
  const cols = transposed ? a : b;
  const path = findLeastWorkPath(rows.table, cols.table, s.work, s.scale, {
    maxRun: pairMaxRun(rows.table.spanLength.length, cols.table.spanLength.length, s.maxRun),
    nodeBudget: SEARCH_NODE_BUDGET,
    band: s.band ?? undefined,
    startOrder: rows.closed ? startOrder(rows, cols) : undefined,
    positions: { a: rows.knotPositions, b: cols.knotPositions },
  });
  if (!transposed) {
    return { startA: path.start, startB: 0, nodes: path.nodes, moves: path.moves, work: path.work, stats: path.stats };
  }
  return {
    startA: 0,
    startB: path.start,
    nodes: path.nodes.map(([i, j]) => [j, i] as const),
    moves: path.moves.map((m) => ({ dr: m.dc, dc: m.dr })),
    work: path.work,
    stats: path.stats,
  };
}

/**
 * Anchored pairs: closed contours are cut at the anchor that comes first along `a`, so both
 * seams are anchored; the search then passes through every other anchor (findAnchoredPath).
 * @throws RangeError if the anchors do not follow each other in the same order on both contours
 */
function correspondAnchored(
  a: PreparedContour, b: PreparedContour, s: PairSearchSettings, anchors: ReadonlyArray<{ readonly a: number; readonly b: number }>,
): PairCorrespondence {
  const sorted = [...anchors].sort((x, y) => x.a - y.a);
  let ta = a.table;
  let tb = b.table;
  let pa: ArrayLike<number> = a.knotPositions;
  let pb: ArrayLike<number> = b.knotPositions;
  let startA = 0;
  let startB = 0;
  const unwrap = (c: PreparedContour, u0: number) => {
    const lo = c.table.u[0];
    const hi = c.table.u[c.table.u.length - 1];
    return (u: number) => (u >= u0 ? u : u + (hi - lo));
  };
  let mapA = (u: number) => u;
  let mapB = (u: number) => u;
  if (a.closed) {
    startA = a.table.u.indexOf(sorted[0].a);
    startB = b.table.u.indexOf(sorted[0].b);
    if (startA > 0) {
      const sp = rotateClosedSpline(a.spline, sorted[0].a);
      ta = buildSpanTable(sp, true);
      pa = normalizedKnotPositions(sp, ta, a.centroid);
      mapA = unwrap(a, sorted[0].a);
    }
    if (startB > 0) {
      const sp = rotateClosedSpline(b.spline, sorted[0].b);
      tb = buildSpanTable(sp, true);
      pb = normalizedKnotPositions(sp, tb, b.centroid);
      mapB = unwrap(b, sorted[0].b);
    }
  }
  const nodes = sorted.map((an) => [ta.u.indexOf(mapA(an.a)), tb.u.indexOf(mapB(an.b))] as const);
  if (nodes.some(([i, j]) => i < 0 || j < 0)) throw new Error('anchor is not a knot of its prepared contour (a bug)');
  const path = findAnchoredPath(ta, tb, s.work, s.scale, nodes, {
    maxRun: pairMaxRun(ta.spanLength.length, tb.spanLength.length, s.maxRun),
    band: s.band ?? undefined,
    positions: { a: pa, b: pb },
  });
  return { startA, startB, nodes: path.nodes, moves: path.moves, work: path.work, stats: path.stats };
}

/** Starts of `rows` ordered by how close their point is to `cols`' seam, in normalised coordinates. */
function startOrder(rows: PreparedContour, cols: PreparedContour): number[] {
  const norm = (c: PreparedContour, p: readonly number[]) => {
    const w = Math.max(c.bounds.maxX - c.bounds.minX, c.bounds.maxY - c.bounds.minY) || 1;
    return [(p[0] - c.centroid[0]) / w, (p[1] - c.centroid[1]) / w];
  };
  const target = norm(cols, evaluateAt(cols.spline, cols.table.u[0]));
  const R = rows.table.spanLength.length;
  const scored: Array<[number, number]> = [];
  for (let k = 0; k < R; k++) {
    const q = norm(rows, evaluateAt(rows.spline, rows.table.u[k]));
    scored.push([(q[0] - target[0]) ** 2 + (q[1] - target[1]) ** 2, k]);
  }
  scored.sort((x, y) => x[0] - y[0] || x[1] - y[1]);
  return scored.map((x) => x[1]);
}
