// One pair of corresponding contours: the least-work search, then knot insertion so both
// splines share one knot structure.

import type { BSpline } from '../bspline/bspline.js';
import { buildSpanTable } from '../bspline/build-span-table.js';
import { evaluateAt } from '../bspline/evaluate-at.js';
import { rotateClosedSpline } from '../bspline/rotate-closed-spline.js';
import { type WorkBreakdown, zeroWork } from '../correspond/edge-cost.js';
import { findAnchoredPath } from '../correspond/find-anchored-path.js';
import { findLeastWorkPath, type LeastWorkPath } from '../correspond/find-least-work-path.js';
import type { Move } from '../correspond/moves.js';
import type { WorkParams } from '../work/work-params.js';
import { bendWork, kinkWork, stretchWork } from '../work/work-terms.js';
import { equalizeSplines } from './equalize-splines.js';
import { pathToBlocks } from './path-to-blocks.js';
import { normalizedKnotPositions, type PreparedContour } from './prepare-contour.js';

/** What the search needs besides the two contours. */
export interface PairSearchSettings {
  readonly work: WorkParams;
  /** Common length scale of the blend (lengths are divided by it). */
  readonly scale: number;
  readonly maxRun: number;
  readonly band: number | null;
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
 * Closed pairs search every start of the contour with fewer spans against the other's seam
 * (the work model is symmetric, so either may be rotated; fewer rows means fewer starts),
 * trying first the starts whose point sits where the other's seam sits relative to the
 * contours' centroids and sizes: a good first bound lets the exact search prune the rest.
 */
export function correspondPair(a: PreparedContour, b: PreparedContour, s: PairSearchSettings): PairCorrespondence {
  if (s.anchors && s.anchors.length > 0) return correspondAnchored(a, b, s, s.anchors);
  const transposed = a.closed && b.table.length.length < a.table.length.length;
  const rows = transposed ? b : a;
  const cols = transposed ? a : b;
  const path = findLeastWorkPath(rows.table, cols.table, s.work, s.scale, {
    maxRun: s.maxRun,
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
    maxRun: s.maxRun,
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
  const R = rows.table.length.length;
  const scored: Array<[number, number]> = [];
  for (let k = 0; k < R; k++) {
    const q = norm(rows, evaluateAt(rows.spline, rows.table.u[k]));
    scored.push([(q[0] - target[0]) ** 2 + (q[1] - target[1]) ** 2, k]);
  }
  scored.sort((x, y) => x[0] - y[0] || x[1] - y[1]);
  return scored.map((x) => x[1]);
}

/**
 * Turns a correspondence into two splines with identical knot structure: each closed spline is
 * re-cut at its starting knot, the path becomes blocks (the block rule), and the knots the
 * blocks require are inserted. Both curves are exactly unchanged.
 */
export function equalizePair(a: PreparedContour, b: PreparedContour, c: PairCorrespondence): [BSpline, BSpline] {
  const sa = a.closed && c.startA > 0 ? rotateClosedSpline(a.spline, a.table.u[c.startA]) : a.spline;
  const sb = b.closed && c.startB > 0 ? rotateClosedSpline(b.spline, b.table.u[c.startB]) : b.spline;
  const ta = sa === a.spline ? a.table : buildSpanTable(sa, a.closed);
  const tb = sb === b.spline ? b.table : buildSpanTable(sb, b.closed);
  const blocks = pathToBlocks(ta, tb, c.nodes, c.moves);
  return equalizeSplines(sa, sb, blocks);
}

/**
 * Work to shrink a contour to a point (or grow it from one): every span collapses
 * (W_s(L, 0) + W_b(α, 0; L, 0)) and every corner straightens (W_k(θ, 0)); the seam of a closed
 * contour counts once.
 */
export function collapseWork(c: PreparedContour, work: WorkParams, scale: number): WorkBreakdown {
  const t = c.table;
  const out = zeroWork();
  for (let r = 0; r < t.length.length; r++) {
    const l = t.length[r] / scale;
    out.stretch += stretchWork(l, 0, work);
    out.bend += bendWork(l > 0 ? t.turning[r] : 0, 0, l, 0, work);
  }
  const knots = c.closed ? t.kink.length - 1 : t.kink.length;
  for (let k = 0; k < knots; k++) out.kink += kinkWork(t.kink[k], 0, work);
  out.total = out.stretch + out.bend + out.kink;
  return out;
}

/** The spline of a contour collapsed to the point p: the same knots, every control point at p. */
export function collapsedSpline(s: BSpline, p: readonly [number, number]): BSpline {
  const points = new Array<number>(s.points.length);
  for (let i = 0; i < points.length; i += 2) {
    points[i] = p[0];
    points[i + 1] = p[1];
  }
  return { knots: [...s.knots], points };
}
