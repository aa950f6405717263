// Knot insertion (Boehm's algorithm, paper eqs. 6–8): adds a knot without changing the curve.
// Reference: W. Boehm, "Inserting new knots into B-spline curves", Computer-Aided Design 12(4),
// 1980; T. W. Sederberg & E. Greenwood, "Shape blending of 2-D piecewise curves", 1995, §3.3.

import { controlPointCount, type BSpline } from './bspline.js';
import { findSpan } from './find-span.js';

/**
 * Insert the knot u once, leaving the curve unchanged.
 *
 * With the span j of u (K[j] ≤ u < K[j+1]; K[j] < u ≤ K[j+1] at the right end of the domain),
 * control points P[j−2], P[j−1] (0-based) are replaced by the three points
 *
 *   Q_i = (1 − α_i)·P[i−1] + α_i·P[i],   α_i = (u − K[i]) / (K[i+3] − K[i]),   i = j−2, j−1, j,
 *
 * which are the paper's P_A, P_B, P_C (eqs. 6–8, paper index i = j − 2):
 *   P_A = ((k_{i+1} − u)P_i + (u − k_{i−2})P_{i+1}) / (k_{i+1} − k_{i−2}),  and so on.
 * Every denominator is ≥ K[j+1] − K[j] > 0. u is inserted after K[j].
 *
 * Works at existing knots and beyond multiplicity 3: at a knot of multiplicity ≥ 3, and at the
 * domain ends, the α's are exactly 0 or 1 and the control point there is duplicated bit for bit
 * (a zero-length segment pinned to a point, docs/design.md §2.2).
 *
 * Complexity O(n) (one copy of the arrays).
 *
 * @param spline - the B-spline; not modified
 * @param u - knot to insert, in the domain [K[3], K[n]]
 * @returns a new spline with n + 1 control points and n + 5 knots
 * @throws RangeError if u is outside the domain or not finite
 * @see W. Boehm, "Inserting new knots into B-spline curves", Computer-Aided Design 12(4):199–201,
 *      1980.
 * @see T. W. Sederberg & E. Greenwood, "Shape blending of 2-D piecewise curves", Mathematical
 *      Methods in CAGD III, 1995, §3.3, eqs. 6–8.
 */
export function insertKnot(spline: BSpline, u: number): BSpline {
  const n = controlPointCount(spline);
  const K = spline.knots;
  const P = spline.points;
  if (!(u >= K[3] && u <= K[n])) throw new RangeError(`insertKnot: u = ${u} is outside the domain [${K[3]}, ${K[n]}]`);
  const j = findSpan(K, n, u);
  const knots = new Array<number>(K.length + 1);
  for (let m = 0; m <= j; m++) knots[m] = K[m];
  knots[j + 1] = u;
  for (let m = j + 1; m < K.length; m++) knots[m + 1] = K[m];
  const points = new Array<number>(P.length + 2);
  for (let m = 0; m < 2 * (j - 2); m++) points[m] = P[m];
  for (let i = j - 2; i <= j; i++) {
    const alpha = (u - K[i]) / (K[i + 3] - K[i]);
    const beta = 1 - alpha;
    points[2 * i] = beta * P[2 * (i - 1)] + alpha * P[2 * i];
    points[2 * i + 1] = beta * P[2 * (i - 1) + 1] + alpha * P[2 * i + 1];
  }
  for (let m = 2 * j; m < P.length; m++) points[m + 2] = P[m];
  return { knots, points };
}

/**
 * Insert every value of `us` (repeats insert repeatedly), leaving the curve unchanged.
 *
 *   repeated Boehm insertion (insertKnot), in ascending order of the values
 *
 * The result does not depend on the order (knot insertion commutes); ascending order makes it
 * deterministic to the last bit. Complexity O(k·(n + k)) for k insertions.
 *
 * @param spline - the B-spline; not modified
 * @param us - knots to insert, each in the domain
 * @returns a new spline with n + us.length control points
 * @throws RangeError if any value is outside the domain
 * @see W. Boehm, "Inserting new knots into B-spline curves", Computer-Aided Design 12(4), 1980.
 */
export function insertKnots(spline: BSpline, us: readonly number[]): BSpline {
  const sorted = [...us].sort((a, b) => a - b);
  let s: BSpline = { knots: [...spline.knots], points: [...spline.points] };
  for (const u of sorted) s = insertKnot(s, u);
  return s;
}
