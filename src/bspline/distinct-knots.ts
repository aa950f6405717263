// The distinct knots of a cubic B-spline's domain and their multiplicities (the rows or columns of
// the correspondence graph, paper §5 and docs/design.md §2.8).

import { controlPointCount, type BSpline } from './bspline.js';

/**
 * The distinct knot values u_0 < … < u_R of the domain [K[3], K[n]] and their multiplicities.
 *
 *   mult(u) = #{m : K[m] = u} for an interior value; the two ends count as 3 (docs/design.md §2.2:
 *   the clamped ends carry 4 copies, one of them the noise knot; extra end insertions do not count)
 *
 * Interior multiplicity 1 → C2, 2 → C1, 3 → C0, ≥ 4 → a duplicated control point.
 *
 * @param spline - the B-spline
 * @returns new arrays `u` and `mult` of equal length R + 1 ≥ 2
 * @throws RangeError if the domain is empty
 * @see T. W. Sederberg & E. Greenwood, "Shape blending of 2-D piecewise curves", 1995, §5 ("a
 *      multiple knot corresponds to a single row or column").
 */
export function distinctKnots(spline: BSpline): { u: number[]; mult: number[] } {
  const n = controlPointCount(spline);
  const K = spline.knots;
  if (!(K[3] < K[n])) throw new RangeError(`distinctKnots: empty domain [${K[3]}, ${K[n]}]`);
  const u: number[] = [K[3]];
  const mult: number[] = [3];
  for (let m = 4; m <= n; m++) {
    if (K[m] === u[u.length - 1]) {
      mult[mult.length - 1]++;
    } else {
      u.push(K[m]);
      mult.push(1);
    }
  }
  mult[0] = 3;
  mult[mult.length - 1] = 3;
  return { u, mult };
}
