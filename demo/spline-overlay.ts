// What the gallery draws on top of a contour: its B-spline control polygon and knots.

import { splineFromCubics } from '../src/bspline/spline-from-cubics.js';
import { evaluateAt, derivativeAt } from '../src/bspline/evaluate-at.js';
import { COLLINEAR_ANGLE_TOLERANCE } from '../src/geom/tolerance.js';
import type { CubicContour } from '../src/shape/types.js';

/** The B-spline of one contour, reduced to what is drawn. */
export interface SplineOverlay {
  readonly closed: boolean;
  /** Control points P_1..P_n, interleaved x,y. */
  readonly controlPoints: readonly number[];
  /** Points on the curve at the distinct knots that are smooth joints (C1, C2), interleaved. */
  readonly knotPoints: readonly number[];
  /** Points on the curve at C0 knots (corners), interleaved; includes a cornered seam. */
  readonly cornerPoints: readonly number[];
  /** Start point and unit tangent there: [x, y, tx, ty]. */
  readonly start: readonly [number, number, number, number];
  /** Number of control points and of distinct knots in the domain. */
  readonly n: number;
  readonly distinctKnots: number;
}

/**
 * Convert one cubic contour to its B-spline (splineFromCubics) and collect the drawable parts.
 *
 * @param contour - a contour with at least one segment
 * @returns a new overlay
 */
export function splineOverlay(contour: CubicContour): SplineOverlay {
  const { spline } = splineFromCubics(contour);
  const K = spline.knots;
  const n = spline.points.length / 2;
  const lo = K[3], hi = K[n];
  const knotPoints: number[] = [];
  const cornerPoints: number[] = [];
  let distinct = 0;
  // Walk the distinct knot values of the domain [K[3], K[n]] (knot k_m sits at K[m + 2]).
  for (let m = 3; m <= n; ) {
    let e = m;
    while (e + 1 <= n && K[e + 1] === K[m]) e++;
    const u = K[m];
    const multiplicity = e - m + 1;
    distinct++;
    m = e + 1;
    // A closed contour's two ends are the same point (the seam): draw it once, at the start.
    if (u === hi && contour.closed && u !== lo) continue;
    const [x, y] = evaluateAt(spline, u);
    const isEnd = u === lo || u === hi;
    // Interior multiplicity 3 = C0. Ends: an open contour's ends are marked like corners; a
    // closed contour's seam is a corner when the end and start tangents disagree.
    const corner = isEnd ? !contour.closed || seamIsCorner() : multiplicity >= 3;
    (corner ? cornerPoints : knotPoints).push(x, y);
  }
  function seamIsCorner(): boolean {
    const a = derivativeAt(spline, hi, { side: 'left' });
    const b = derivativeAt(spline, lo, { side: 'right' });
    const angle = Math.abs(Math.atan2(a[0] * b[1] - a[1] * b[0], a[0] * b[0] + a[1] * b[1]));
    return !(angle <= COLLINEAR_ANGLE_TOLERANCE);
  }
  const [sx, sy] = evaluateAt(spline, lo);
  const [dx, dy] = derivativeAt(spline, lo, { side: 'right' });
  const len = Math.hypot(dx, dy) || 1;
  return {
    closed: contour.closed,
    controlPoints: spline.points,
    knotPoints,
    cornerPoints,
    start: [sx, sy, dx / len, dy / len],
    n,
    distinctKnots: distinct,
  };
}
