// Squared distance from a point to a closed segment.

/**
 * Squared distance from the point p to the closed segment ab (a point when a = b).
 *
 * @param px - the point, x
 * @param py - the point, y
 * @param ax - segment start x
 * @param ay - segment start y
 * @param bx - segment end x
 * @param by - segment end y
 * @returns |p − q|² for the nearest point q of ab, in squared user units
 * @see D. Eberly, "Distance between point and line, ray, or line segment", Geometric Tools, 2020.
 */
export function pointSegmentDistanceSquared(px: number, py: number, ax: number, ay: number, bx: number, by: number): number {
  const ux = bx - ax, uy = by - ay;
  const wx = px - ax, wy = py - ay;
  const uu = ux * ux + uy * uy;
  let s = uu > 0 ? (wx * ux + wy * uy) / uu : 0;
  if (s < 0) s = 0;
  else if (s > 1) s = 1;
  const ex = wx - s * ux, ey = wy - s * uy;
  return ex * ex + ey * ey;
}
