// Winding number of a closed polyline around a point, by signed crossings of a horizontal ray.
// Reference: D. Sunday, "Inclusion of a point in a polygon", geomalgorithms.com, 2001.

import type { Polyline } from './polyline.js';

/**
 * Winding number of `polyline` around the point (x, y): how many times the polyline turns
 * around it, counter-clockwise counting positive in y-up axes (the sign convention of
 * {@link signedArea}: a contour with positive area has winding number +1 inside).
 *
 * Each edge that crosses the ray from (x, y) towards +x counts +1 if it goes upward (in y) with
 * the point on its left, −1 if it goes downward with the point on its right. Edges are taken
 * half-open in y (the lower end point included, the upper excluded), so a ray through a
 * vertex is counted once. Points exactly on an edge may get either answer.
 *
 * Cost: O(vertices), no trigonometry, no division.
 *
 * @param polyline - the polyline; a closed one gets its closing edge (last → first) implied
 * @param x - query point, user units
 * @param y - query point, user units
 * @returns the integer winding number; 0 for an open polyline (it encloses nothing)
 * @see D. Sunday, "Inclusion of a point in a polygon", 2001 (the `wn_PnPoly` algorithm).
 * @see K. Hormann, A. Agathos, "The point in polygon problem for arbitrary polygons",
 *   Computational Geometry 20(3), 2001, Algorithm 6.
 */
export function windingNumber(polyline: Polyline, x: number, y: number): number {
  if (!polyline.closed) return 0;
  const v = polyline.vertices;
  const n = v.length / 2;
  if (n < 2) return 0;
  let wn = 0;
  let ax = v[2 * n - 2], ay = v[2 * n - 1];
  for (let i = 0; i < n; i++) {
    const bx = v[2 * i], by = v[2 * i + 1];
    if (ay <= y) {
      if (by > y && (bx - ax) * (y - ay) - (x - ax) * (by - ay) > 0) wn++;
    } else if (by <= y && (bx - ax) * (y - ay) - (x - ax) * (by - ay) < 0) {
      wn--;
    }
    ax = bx;
    ay = by;
  }
  return wn;
}
