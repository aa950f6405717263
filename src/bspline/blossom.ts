// The blossom (polar form) of one polynomial piece of a cubic B-spline: the de Boor triangle with
// a different argument at each level.
// Reference: L. Ramshaw, "Blossoms are polar forms", Computer Aided Geometric Design 6(4), 1989.

import type { BSpline } from './bspline.js';

/**
 * Blossom f_j(t1, t2, t3) of the polynomial piece on knot span j, as an [x, y] pair.
 *
 *   level r = 1, 2, 3, for i = j, …, j−3+r (0-based knots K, points P):
 *     α = (t_r − K[i]) / (K[i+4−r] − K[i]),   d_i ← (1 − α)·d_{i−1} + α·d_i,
 *   starting from d_i = P[i] for i = j−3 … j; the result is d_j.
 *
 * Symmetric and affine in each argument; f_j(u, u, u) is the curve point, and the paper's control
 * points are P_m = f(k_{m−2}, k_{m−1}, k_m) (docs/design.md §2.2). The (1 − α)·a + α·b form returns an
 * operand exactly when α is exactly 0 or 1, so clamped ends and C0 knots reproduce control points
 * bit for bit.
 *
 * @param spline - the B-spline
 * @param j - knot span index with K[j] < K[j+1], 3 ≤ j ≤ n − 1 (see findSpan)
 * @param t1 - first argument (applied at level 1)
 * @param t2 - second argument
 * @param t3 - third argument
 * @returns a new [x, y]
 * @see L. Ramshaw, "Blossoms are polar forms", Computer Aided Geometric Design 6(4):323–358, 1989.
 * @see C. de Boor, "On calculating with B-splines", J. Approximation Theory 6:50–62, 1972.
 */
export function blossomAt(spline: BSpline, j: number, t1: number, t2: number, t3: number): [number, number] {
  const out: [number, number] = [0, 0];
  blossomInto(spline, j, t1, t2, t3, out, 0);
  return out;
}

/**
 * {@link blossomAt} written into out[o], out[o + 1] instead of a new pair (the same numbers: the
 * triangle's levels in the same order, its entries in locals rather than arrays).
 */
export function blossomInto(spline: BSpline, j: number, t1: number, t2: number, t3: number, out: number[] | Float64Array, o: number): void {
  const K = spline.knots;
  const P = spline.points;
  let x0 = P[2 * (j - 3)], x1 = P[2 * (j - 2)], x2 = P[2 * (j - 1)], x3 = P[2 * j];
  let y0 = P[2 * (j - 3) + 1], y1 = P[2 * (j - 2) + 1], y2 = P[2 * (j - 1) + 1], y3 = P[2 * j + 1];
  // Level 1 (t1): i = j, j − 1, j − 2, each from the entry below it before that one changes.
  let a = (t1 - K[j]) / (K[j + 3] - K[j]), b = 1 - a;
  x3 = b * x2 + a * x3; y3 = b * y2 + a * y3;
  a = (t1 - K[j - 1]) / (K[j + 2] - K[j - 1]); b = 1 - a;
  x2 = b * x1 + a * x2; y2 = b * y1 + a * y2;
  a = (t1 - K[j - 2]) / (K[j + 1] - K[j - 2]); b = 1 - a;
  x1 = b * x0 + a * x1; y1 = b * y0 + a * y1;
  // Level 2 (t2): i = j, j − 1.
  a = (t2 - K[j]) / (K[j + 2] - K[j]); b = 1 - a;
  x3 = b * x2 + a * x3; y3 = b * y2 + a * y3;
  a = (t2 - K[j - 1]) / (K[j + 1] - K[j - 1]); b = 1 - a;
  x2 = b * x1 + a * x2; y2 = b * y1 + a * y2;
  // Level 3 (t3): i = j.
  a = (t3 - K[j]) / (K[j + 1] - K[j]); b = 1 - a;
  out[o] = b * x2 + a * x3;
  out[o + 1] = b * y2 + a * y3;
}
