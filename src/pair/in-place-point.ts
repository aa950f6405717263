// Where a part without a partner shrinks to (or grows from) in place: a point well inside its
// own outline, clear of what the other shape paints.

import { flattenContour } from '../shape/flatten-contour.js';
import { WindingRows } from '../shape/winding-number.js';
import type { PreparedContour } from '../prepare/prepare-contour.js';
import { bestGridPointBounded, clearanceBound, ClearanceField } from './grid-search.js';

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
  // Plans of the same shapes (the guard's alternatives) meet the same prepared contours again.
  let list = found.get(own);
  const hit = list?.find((e) => e.avoid.length === avoid.length && e.avoid.every((c, k) => c === avoid[k]));
  if (hit) return hit.point && [hit.point[0], hit.point[1]];
  const point = search(own, avoid);
  if (!list) found.set(own, (list = []));
  if (list.length < FOUND_PER_CONTOUR) list.push({ avoid: [...avoid], point: point && [point[0], point[1]] });
  return point;
}

/** inPlacePoint's points, per contour and contours avoided (prepared contours are never modified). */
const found = new WeakMap<PreparedContour, Array<{ avoid: readonly PreparedContour[]; point: readonly [number, number] | null }>>();

/** At most this many points are kept per contour. */
const FOUND_PER_CONTOUR = 8;

function search(own: PreparedContour, avoid: readonly PreparedContour[]): [number, number] | null {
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
  // The clearance is at most the distance to the box's nearest side (clearanceBound), and the
  // cover adds 0 or 2·size: points near the box's sides are not measured, nor, where they cannot
  // win even uncovered, tested against the other shape.
  return bestGridPointBounded(b, (x, y) => {
    if (inSelf.at(x, y) === 0) return null;
    return -clearanceBound(b, x, y) + 0.01 * Math.hypot(x - cx, y - cy);
  }, (x, y, _k, best) => {
    const cover = inOthers.some((o) => o.at(x, y) !== 0) ? 2 * size : 0;
    if (-(clearanceBound(b, x, y) - cover) + 0.01 * Math.hypot(x - cx, y - cy) > best) return Infinity;
    return -(field.at(x, y) - cover) + 0.01 * Math.hypot(x - cx, y - cy);
  });
}
