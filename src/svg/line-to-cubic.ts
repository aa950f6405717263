// A straight line segment as an exact cubic Bézier (degree elevation from 1 to 3).
// Reference: docs/design.md §2.1; G. Farin, "Curves and Surfaces for CAGD", 5th ed., 2002, §5.1 (degree elevation).

/**
 * The coordinate at k thirds of the way from `a` to `b`: a + k·(b − a)/3, for k = 1 or 2.
 *
 * Falls back to a·(1 − k/3) + b·(k/3) when b − a overflows (|a|, |b| near 1.8e308), so the
 * result is finite whenever `a` and `b` are.
 *
 * @internal
 */
export function atThirds(a: number, b: number, k: 1 | 2): number {
  const r = a + (k * (b - a)) / 3;
  return Number.isFinite(r) ? r : a * (1 - k / 3) + b * (k / 3);
}

/**
 * Appends the cubic Bézier of the straight segment p0 → p3 to `out`:
 *
 *   c1 = p0 + (p3 − p0)/3,   c2 = p0 + 2·(p3 − p0)/3,   end = p3 (copied exactly)
 *
 * This is exact: B(t) = p0 + t·(p3 − p0), so the cubic is the same line with the same
 * (uniform) parametrisation, up to the rounding of c1 and c2.
 *
 * @param out - array to append 6 numbers to (c1x, c1y, c2x, c2y, x, y)
 * @param x0 - start x
 * @param y0 - start y
 * @param x - end x
 * @param y - end y
 * @returns `out`
 * @see T. W. Sederberg & E. Greenwood, "Shape blending of 2-D piecewise curves", 1995, §7
 *      (lines are treated as degree-elevated cubics); docs/design.md §2.1.
 * @internal
 */
export function lineToCubic(out: number[], x0: number, y0: number, x: number, y: number): number[] {
  out.push(atThirds(x0, x, 1), atThirds(y0, y, 1), atThirds(x0, x, 2), atThirds(y0, y, 2), x, y);
  return out;
}
