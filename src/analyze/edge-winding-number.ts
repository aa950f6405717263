// Winding number of one closed polyline of a segment soup around a point, with exact signs.
// Reference: D. Sunday, "Inclusion of a point in a polygon", geomalgorithms.com, 2001, with
// Shewchuk's exact orientation predicate in place of the floating-point "is left" test.

import { orient2d } from './orient2d.js';
import type { SegmentSoup } from './segment-soup.js';

/**
 * Winding number of polyline p of the soup (closed: its edges form a loop) around (x, y),
 * counter-clockwise positive in y-up axes: +1 inside a contour of positive signed area.
 *
 * Each edge crossing the ray from (x, y) towards +x counts +1 upward with the point on its
 * left, −1 downward with the point on its right; edges are half-open in y. The side test is the
 * exact `orient2d`, so the answer is exact for every point not on the polyline.
 *
 * Cost: O(edges of p).
 *
 * @param soup - the edges
 * @param p - index of a closed polyline
 * @param x - the point, x
 * @param y - the point, y
 * @returns the integer winding number
 * @see D. Sunday, "Inclusion of a point in a polygon", 2001 (`wn_PnPoly`).
 */
export function edgeWindingNumber(soup: SegmentSoup, p: number, x: number, y: number): number {
  const { x0, y0, x1, y1 } = soup;
  let wn = 0;
  for (let e = soup.first[p]; e < soup.first[p + 1]; e++) {
    const ay = y0[e], by = y1[e];
    if (ay <= y) {
      if (by > y && orient2d(x0[e], ay, x1[e], by, x, y) > 0) wn++;
    } else if (by <= y && orient2d(x0[e], ay, x1[e], by, x, y) < 0) {
      wn--;
    }
  }
  return wn;
}
