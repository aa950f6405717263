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
  const K = spline.knots;
  const P = spline.points;
  const x = [P[2 * (j - 3)], P[2 * (j - 2)], P[2 * (j - 1)], P[2 * j]];
  const y = [P[2 * (j - 3) + 1], P[2 * (j - 2) + 1], P[2 * (j - 1) + 1], P[2 * j + 1]];
  const args = [t1, t2, t3];
  for (let r = 1; r <= 3; r++) {
    const t = args[r - 1];
    for (let l = 3; l >= r; l--) {
      const i = j - 3 + l;
      const alpha = (t - K[i]) / (K[i + 4 - r] - K[i]);
      const beta = 1 - alpha;
      x[l] = beta * x[l - 1] + alpha * x[l];
      y[l] = beta * y[l - 1] + alpha * y[l];
    }
  }
  return [x[3], y[3]];
}
