// Where a part without a partner shrinks to (or grows from) in place: a point well inside its
// own outline, clear of what the other shape paints.

import { flattenContour } from '../shape/flatten-contour.js';
import { WindingRows } from '../shape/winding-number.js';
import type { PreparedContour } from '../prepare/prepare-contour.js';
import { bestGridPointBounded, clearanceBound, ClearanceField, GRID } from './grid-search.js';

/**
 * The point a vanishing (or appearing) part collapses to, chosen inside the part's own outline
 * `own` so that the part shrinks where it is rather than travelling through its neighbours:
 * every point of the part moves straight towards it, a uniform scaling about it, so a part
 * shrinks within its own footprint wherever that is star-shaped about the point. Among the
 * points of a 40 × 40 grid over `own`'s box that lie inside `own`, those outside `avoid` (the
 * other shape's outlines, at the other end) first, so that a part appearing in place does not
 * start inside what the other end paints; then the point farthest from `own`'s boundary (near
 * ties going to the point nearest the box's centre).
 * Returns null when no grid point lies inside `own` (a sliver).
 */
export function inPlacePoint(own: PreparedContour, avoid: readonly PreparedContour[] = []): [number, number] | null {
  const b = own.bounds;
  const size = Math.max(b.maxX - b.minX, b.maxY - b.minY);
  if (!(size > 0)) return null;
  const tol = size * 1e-3;
  const flat = (c: PreparedContour) => flattenContour(c.cubics, tol);
  const self = flat(own);
  const others = avoid.map(flat);
  // Farthest from the boundary first: the least negated clearance. Among points about as far
  // (a bar's whole centre line), the one nearest the box's centre, so that a bar shrinks to its
  // middle, not to one end: a hundredth of the distance to the centre breaks the near-ties.
  const cx = (b.minX + b.maxX) / 2, cy = (b.minY + b.maxY) / 2;
  const field = new ClearanceField([self]);
  const inSelf = new WindingRows(self);
  const inOthers = others.map((o) => new WindingRows(o));
  // The clearance is at most the distance to the box's nearest side (clearanceBound): points
  // near the box's sides are not measured.
  const cover = new Float64Array((GRID + 1) * (GRID + 1));
  return bestGridPointBounded(b, (x, y, k) => {
    if (inSelf.at(x, y) === 0) return null;
    cover[k] = inOthers.some((o) => o.at(x, y) !== 0) ? 2 * size : 0;
    return -(clearanceBound(b, x, y) - cover[k]) + 0.01 * Math.hypot(x - cx, y - cy);
  }, (x, y, k) => -(field.at(x, y) - cover[k]) + 0.01 * Math.hypot(x - cx, y - cy));
}
