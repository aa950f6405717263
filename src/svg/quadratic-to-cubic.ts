// A quadratic Bézier segment as an exact cubic Bézier (degree elevation from 2 to 3).
// Reference: G. Farin, "Curves and Surfaces for CAGD", 5th ed., 2002, §5.1, eq. (5.3).

import { atThirds } from './line-to-cubic.js';

/**
 * Appends the degree-elevated cubic of the quadratic Bézier (p0, q, p3) to `out`:
 *
 *   c1 = p0 + 2·(q − p0)/3,   c2 = p3 + 2·(q − p3)/3,   end = p3 (copied exactly)
 *
 * The cubic is the same polynomial curve (same parametrisation), so the elevation is exact
 * up to the rounding of c1 and c2 (a few ulps).
 *
 * @param out - array to append 6 numbers to (c1x, c1y, c2x, c2y, x, y)
 * @param x0 - start x
 * @param y0 - start y
 * @param qx - control point x
 * @param qy - control point y
 * @param x - end x
 * @param y - end y
 * @returns `out`
 * @see G. Farin, "Curves and Surfaces for CAGD: A Practical Guide", 5th ed., Morgan Kaufmann,
 *      2002, §5.1 "Degree elevation".
 * @internal
 */
export function quadraticToCubic(
  out: number[],
  x0: number,
  y0: number,
  qx: number,
  qy: number,
  x: number,
  y: number,
): number[] {
  out.push(atThirds(x0, qx, 2), atThirds(y0, qy, 2), atThirds(x, qx, 2), atThirds(y, qy, 2), x, y);
  return out;
}
