// Knot span search for evaluation and insertion, with the end rule that survives end knots of
// multiplicity above 4 (docs/design.md §2.2).
// Reference: L. Piegl & W. Tiller, The NURBS Book, 2nd ed., 1997, Algorithm A2.1 (FindSpan).

/**
 * Index j (into `knots`) of the non-degenerate span that contains u.
 *
 *   side 'right' (default): knots[j] ≤ u < knots[j+1], knots[j] < knots[j+1]   (half-open span)
 *   side 'left':            knots[j] < u ≤ knots[j+1]                          (closed on the right)
 *
 * with 3 ≤ j ≤ n − 1, so the span is one of the domain [knots[3], knots[n]]. At the right end of
 * the domain (u ≥ knots[n]) the closed rule is always used; at the left end (u ≤ knots[3]) the
 * half-open one. This picks the last (first) span of positive length even when the end knot has
 * multiplicity above 4 — the case where scipy's BSpline picks a degenerate span and evaluates
 * wrongly (docs/design.md §2.2). Values outside the domain are clamped to it. Binary search,
 * O(log n).
 *
 * @param knots - n + 4 non-decreasing knots (the paper's k_{−2}..k_{n+1}, 0-based as in bspline.ts)
 * @param n - number of control points, ≥ 4
 * @param u - parameter (clamped to the domain)
 * @param side - which one-sided span to take when u is an interior knot
 * @returns j with knots[j] < knots[j+1]; the span uses control points j−3 … j (0-based)
 * @throws RangeError if the domain is empty (knots[3] = knots[n]) or n < 4
 * @see L. Piegl & W. Tiller, The NURBS Book, 2nd ed., Springer 1997, §2.5, Algorithm A2.1.
 * @see T. W. Sederberg & E. Greenwood, "Shape blending of 2-D piecewise curves", 1995, §3.3.
 */
export function findSpan(knots: readonly number[], n: number, u: number, side: 'left' | 'right' = 'right'): number {
  if (n < 4 || knots.length < n + 4) throw new RangeError(`findSpan: need n ≥ 4 and n + 4 knots, got n = ${n}, ${knots.length} knots`);
  const a = knots[3];
  const b = knots[n];
  if (!(a < b)) throw new RangeError(`findSpan: empty domain [${a}, ${b}]`);
  if (u >= b || (side === 'left' && u > a)) {
    // Last j in [3, n−1] with knots[j] < min(u, b).
    const v = Math.min(u, b);
    let lo = 3;
    let hi = n - 1; // knots[lo] < v is guaranteed (knots[3] = a < v)
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (knots[mid] < v) lo = mid;
      else hi = mid - 1;
    }
    return lo;
  }
  // Last j in [3, n−1] with knots[j] ≤ max(u, a); then knots[j+1] > u automatically.
  const v = Math.max(u, a);
  let lo = 3;
  let hi = n - 1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (knots[mid] <= v) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}
