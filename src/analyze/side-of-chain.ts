// Which side of a stretch of polyline a point lies on, decided at its nearest feature.
// Reference: J. A. Bærentzen & H. Aanæs, "Signed distance computation using the angle weighted
// pseudonormal", IEEE TVCG 11(3), 2005 (the sign of the nearest feature; here its 2-D
// polyline form: the nearest edge, or the wedge at the nearest vertex).

import { orient2d } from './orient2d.js';
import type { SegmentSoup } from './segment-soup.js';

/**
 * The side of a run of consecutive edges of one polyline on which the point p lies: +1 left,
 * −1 right (in y-up axes, walking along the polyline), 0 when p is within τ of the run.
 *
 * The side is taken at the run's feature nearest to p:
 * - the inside of an edge: the sign of orient(edge start, edge end, p);
 * - a vertex q between edges p₀q and qr: p is left iff it is left of both edges when the chain
 *   turns left at q (a convex wedge), left of either when it turns right (a reflex wedge);
 *   undecided (0) at a reversal (p₀, q, r collinear with the chain doubling back);
 * - an end vertex of the run with no edge beyond it (the polyline's end, or the run's end when
 *   `outside` is false): the sign for the one edge there.
 *
 * Cost: O(count).
 *
 * @param soup - the edges
 * @param polyline - index of the polyline
 * @param start - local index (0 = the polyline's first edge) of the run's first edge
 * @param count - number of edges in the run, 1 … the polyline's edge count; a closed polyline's
 *   run may wrap past its last edge
 * @param px - the point, x
 * @param py - the point, y
 * @param tolerance - τ ≥ 0, user units
 * @param outside - whether the edges just before and after the run may decide at its end vertices
 * @returns +1, −1 or 0
 */
export function sideOfChain(
  soup: SegmentSoup, polyline: number, start: number, count: number,
  px: number, py: number, tolerance: number, outside: boolean,
): -1 | 0 | 1 {
  const f = soup.first[polyline];
  const m = soup.first[polyline + 1] - f;
  const closed = soup.closed[polyline] === 1;
  const { x0, y0, x1, y1 } = soup;
  let best = Infinity, bestK = 0, bestS = 0;
  for (let k = 0; k < count; k++) {
    const e = f + ((start + k) % m);
    const ux = x1[e] - x0[e], uy = y1[e] - y0[e];
    const wx = px - x0[e], wy = py - y0[e];
    let s = (wx * ux + wy * uy) / (ux * ux + uy * uy);
    if (s < 0) s = 0;
    else if (s > 1) s = 1;
    const ex = wx - s * ux, ey = wy - s * uy;
    const d2 = ex * ex + ey * ey;
    if (d2 < best) {
      best = d2; bestK = k; bestS = s;
    }
  }
  if (!(best > tolerance * tolerance)) return 0;
  const local = (start + bestK) % m;
  const e = f + local;
  if (bestS > 0 && bestS < 1) return sign(orient2d(x0[e], y0[e], x1[e], y1[e], px, py));
  // Nearest at a vertex: find the edge on its other side, if it may be used.
  let before: number, after: number;
  if (bestS <= 0) {
    const hasPrev = outside ? (closed || local > 0) : bestK > 0;
    if (!hasPrev) return sign(orient2d(x0[e], y0[e], x1[e], y1[e], px, py));
    before = f + ((local - 1 + m) % m);
    after = e;
  } else {
    const hasNext = outside ? (closed || local < m - 1) : bestK < count - 1;
    if (!hasNext) return sign(orient2d(x0[e], y0[e], x1[e], y1[e], px, py));
    before = e;
    after = f + ((local + 1) % m);
  }
  const qx = x1[before], qy = y1[before];
  const s1 = sign(orient2d(x0[before], y0[before], qx, qy, px, py));
  const s2 = sign(orient2d(qx, qy, x1[after], y1[after], px, py));
  const turn = orient2d(x0[before], y0[before], qx, qy, x1[after], y1[after]);
  if (turn > 0) return s1 > 0 && s2 > 0 ? 1 : -1;
  if (turn < 0) return s1 > 0 || s2 > 0 ? 1 : -1;
  return s1 === s2 ? s1 : 0;
}

function sign(x: number): -1 | 0 | 1 {
  return x > 0 ? 1 : x < 0 ? -1 : 0;
}
