// Evaluation of a cubic B-spline and of its first derivative by de Boor's algorithm.
// Reference: C. de Boor, "On calculating with B-splines", J. Approximation Theory 6, 1972;
// L. Piegl & W. Tiller, The NURBS Book, 2nd ed., 1997, Algorithms A3.1 and A3.2.

import { blossomAt } from './blossom.js';
import { controlPointCount, type BSpline } from './bspline.js';
import { findSpan } from './find-span.js';

/**
 * Point of the spline at parameter u (de Boor's algorithm).
 *
 *   C(u) = f_j(u, u, u) on the span j with K[j] ≤ u < K[j+1] (K[j] < u ≤ K[j+1] at the right end)
 *
 * The span rule of `findSpan` makes this correct at both ends even with end knots of
 * multiplicity above 4. Exact at the clamped ends: C(K[3]) = P_1 and C(K[n]) = P_n bit for bit.
 *
 * @param spline - the B-spline (n ≥ 4 control points, non-empty domain)
 * @param u - parameter; clamped to the domain [K[3], K[n]]
 * @returns a new [x, y]
 * @throws RangeError if the domain is empty
 * @see C. de Boor, "On calculating with B-splines", J. Approximation Theory 6:50–62, 1972.
 * @see T. W. Sederberg & E. Greenwood, "Shape blending of 2-D piecewise curves", 1995, §3.2.
 */
export function evaluateAt(spline: BSpline, u: number): [number, number] {
  const n = controlPointCount(spline);
  const K = spline.knots;
  const v = Math.min(Math.max(u, K[3]), K[n]);
  const j = findSpan(K, n, v);
  return blossomAt(spline, j, v, v, v);
}

/** Options of `derivativeAt`. */
export interface DerivativeOptions {
  /**
   * One-sided limit at a knot: 'right' (default) takes the span starting at u, 'left' the span
   * ending at u. The two limits differ only at knots of multiplicity ≥ 3 (C0 corners; at a
   * multiplicity-2 knot only the second derivative jumps). At the domain ends the only available
   * side is used.
   */
  readonly side?: 'left' | 'right';
}

/**
 * First derivative C′(u) = dC/du of the spline (de Boor's derivative form).
 *
 *   run two levels of de Boor at u on span j, giving d_{j−1}, d_j; then
 *   C′(u) = 3·(d_j − d_{j−1}) / (K[j+1] − K[j])
 *
 * At a knot of multiplicity 3 (a C0 corner) the two one-sided derivatives differ; choose with
 * `options.side`. The derivative is per unit of the spline parameter u.
 *
 * @param spline - the B-spline
 * @param u - parameter; clamped to the domain
 * @param options - which one-sided limit to take at a knot
 * @returns a new [dx/du, dy/du]; [0, 0] where the curve is stationary (duplicated control points)
 * @throws RangeError if the domain is empty
 * @see L. Piegl & W. Tiller, The NURBS Book, 2nd ed., Springer 1997, §3.3, eq. 3.4 / Algorithm A3.2.
 */
export function derivativeAt(spline: BSpline, u: number, options: DerivativeOptions = {}): [number, number] {
  const n = controlPointCount(spline);
  const K = spline.knots;
  const v = Math.min(Math.max(u, K[3]), K[n]);
  const j = findSpan(K, n, v, options.side ?? 'right');
  // Level-2 de Boor points d_{j−1} = f(u, u, K[j]) and d_j = f(u, u, K[j+1]).
  const a = blossomAt(spline, j, v, v, K[j]);
  const b = blossomAt(spline, j, v, v, K[j + 1]);
  const w = 3 / (K[j + 1] - K[j]);
  return [w * (b[0] - a[0]), w * (b[1] - a[1])];
}
