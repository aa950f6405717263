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

/**
 * {@link windingNumber} for many points of few distinct heights (a grid): the edges that cross
 * each height are found once per height and kept, so a query tests only those. Each test is
 * windingNumber's own expression on the same edge, so the result is the same integer.
 */
export class WindingRows {
  private readonly rows = new Map<number, Float64Array>();

  constructor(private readonly polyline: Polyline) {}

  /** The winding number of the polyline around (x, y): exactly `windingNumber(polyline, x, y)`. */
  at(x: number, y: number): number {
    let edges = this.rows.get(y);
    if (!edges) this.rows.set(y, (edges = this.crossing(y)));
    let wn = 0;
    for (let k = 0; k < edges.length; k += 4) {
      const ax = edges[k], ay = edges[k + 1], bx = edges[k + 2], by = edges[k + 3];
      if (ay <= y) {
        if ((bx - ax) * (y - ay) - (x - ax) * (by - ay) > 0) wn++;
      } else if ((bx - ax) * (y - ay) - (x - ax) * (by - ay) < 0) {
        wn--;
      }
    }
    return wn;
  }

  /** The edges (ax, ay, bx, by) that windingNumber counts at height y, for some x. */
  private crossing(y: number): Float64Array {
    const p = this.polyline;
    const out: number[] = [];
    if (!p.closed) return new Float64Array(0);
    const v = p.vertices;
    const n = v.length / 2;
    if (n < 2) return new Float64Array(0);
    let ax = v[2 * n - 2], ay = v[2 * n - 1];
    for (let i = 0; i < n; i++) {
      const bx = v[2 * i], by = v[2 * i + 1];
      if ((ay <= y && by > y) || (ay > y && by <= y)) out.push(ax, ay, bx, by);
      ax = bx;
      ay = by;
    }
    return Float64Array.from(out);
  }
}
