// Extraction of the Bézier segments of a cubic B-spline (paper eqs. 1–5, in blossom form).
// Reference: T. W. Sederberg & E. Greenwood, "Shape blending of 2-D piecewise curves", 1995, §3.2.

import type { CubicContour } from '../shape/types.js';
import { blossomInto } from './blossom.js';
import { controlPointCount, type BSpline } from './bspline.js';

/**
 * The Bézier control points of knot span j, as eight numbers [x0, y0, …, x3, y3].
 *
 *   Q0 = f(a, a, a),  Q1 = f(a, a, b),  Q2 = f(a, b, b),  Q3 = f(b, b, b),  a = K[j], b = K[j+1]
 *
 * with f the blossom of the span's piece. This equals the paper's eqs. 1–4 (Q1, Q0, Q2, Q3 in
 * terms of P_i..P_{i+3} and k_{i−2}..k_{i+3}, paper index i = j − 2); all denominators are
 * ≥ b − a > 0. The Bézier is parametrised by t = (u − a)/(b − a).
 *
 * @param spline - the B-spline
 * @param j - knot span index, 3 ≤ j ≤ n − 1, with K[j] < K[j+1] (a degenerate span, eq. 5, is a
 *   point: do not pass it)
 * @returns a new array of 8 numbers
 * @throws RangeError if the span is degenerate or out of range
 * @see T. W. Sederberg & E. Greenwood, "Shape blending of 2-D piecewise curves", Mathematical
 *      Methods in CAGD III, 1995, §3.2, eqs. 1–4.
 * @see L. Ramshaw, "Blossoms are polar forms", CAGD 6(4), 1989.
 */
export function spanToCubic(spline: BSpline, j: number): number[] {
  const n = controlPointCount(spline);
  const K = spline.knots;
  if (!(j >= 3 && j <= n - 1 && K[j] < K[j + 1])) throw new RangeError(`spanToCubic: span ${j} is degenerate or outside 3…${n - 1}`);
  const a = K[j];
  const b = K[j + 1];
  const q = [0, 0, 0, 0, 0, 0, 0, 0];
  blossomInto(spline, j, a, a, a, q, 0);
  blossomInto(spline, j, a, a, b, q, 2);
  blossomInto(spline, j, a, b, b, q, 4);
  blossomInto(spline, j, b, b, b, q, 6);
  return q;
}

/**
 * Indices j of the non-degenerate knot spans of the domain (K[j] < K[j+1], 3 ≤ j ≤ n − 1), in order.
 *
 * @param spline - the B-spline
 * @returns a new array
 * @see T. W. Sederberg & E. Greenwood, 1995, §3.2: a spline with n control points has n − 3
 *      segments, some of them degenerate (eq. 5).
 */
export function spanIndices(spline: BSpline): number[] {
  const n = controlPointCount(spline);
  const K = spline.knots;
  const out: number[] = [];
  for (let j = 3; j <= n - 1; j++) if (K[j] < K[j + 1]) out.push(j);
  return out;
}

/**
 * The spline as a string of cubic Bézier segments: one per non-degenerate knot span.
 *
 *   points = Q0 of the first span, then (Q1, Q2, Q3) of every span (eqs. 1–4 via `spanToCubic`)
 *
 * Degenerate spans (K[j] = K[j+1], eq. 5: the segment collapses to one point, which equals the
 * curve point there) are skipped; a segment's start is the previous segment's end, so the string
 * is continuous by construction. Precondition: the curve is continuous (interior multiplicity ≤ 3,
 * or higher only with duplicated control points, as knot insertion produces).
 *
 * Exactness: at clamped ends Q0 = P_1 and the last Q3 = P_n bit for bit; at C0 knots the joint is
 * the control point there bit for bit. `splineToCubics(splineFromCubics(c).spline)` reproduces c to
 * rounding (≈1e-15 relative; C1/C2/C3 joints are recomputed).
 *
 * @param spline - the B-spline (non-empty domain)
 * @param closed - mark the result closed; its last point is then set to its first exactly (the
 *   CubicContour invariant), which the caller asserts holds for the spline (P_1 = P_n)
 * @returns a new CubicContour with (number of non-degenerate spans) segments
 * @see T. W. Sederberg & E. Greenwood, "Shape blending of 2-D piecewise curves", 1995, §3.2,
 *      eqs. 1–5.
 */
export function splineToCubics(spline: BSpline, closed = false): CubicContour {
  const spans = spanIndices(spline);
  if (spans.length === 0) throw new RangeError('splineToCubics: empty domain');
  const points: number[] = [];
  for (let s = 0; s < spans.length; s++) {
    const q = spanToCubic(spline, spans[s]);
    if (s === 0) points.push(q[0], q[1]);
    points.push(q[2], q[3], q[4], q[5], q[6], q[7]);
  }
  if (closed) {
    points[points.length - 2] = points[0];
    points[points.length - 1] = points[1];
  }
  return { closed, points };
}
