// Where a contour that has no partner shrinks to (or grows from).

import { flattenContour } from '../shape/flatten-contour.js';
import { WindingRows } from '../shape/winding-number.js';
import type { PreparedContour } from '../prepare/prepare-contour.js';
import { bestGridPointBounded, clearanceBound, ClearanceField, GRID } from './grid-search.js';

/**
 * A point of the other shape's solid region (inside `region`, outside every contour in
 * `avoid`), near `candidate` and well inside: it minimises |p − candidate| − clearance(p) over a
 * 40×40 grid of the region's box, clearance being the distance to the nearest boundary. A hole
 * that vanishes there shrinks into solid material rather than into another hole, and an
 * appearing contour grows from a point inside its outline.
 *
 * Returns `candidate` itself when it already has clearance of at least 1/40 of the region's
 * size, or when the region has no solid grid point (a sliver): never undefined.
 */
export function vanishingPoint(
  candidate: readonly [number, number], region: PreparedContour, avoid: readonly PreparedContour[],
): [number, number] {
  const b = region.bounds;
  const size = Math.max(b.maxX - b.minX, b.maxY - b.minY);
  if (!(size > 0)) return [candidate[0], candidate[1]];
  const tol = size * 1e-3;
  const outer = flattenContour(region.cubics, tol);
  const holes = avoid.map((c) => flattenContour(c.cubics, tol));
  const inOuter = new WindingRows(outer);
  const inHoles = holes.map((h) => new WindingRows(h));
  const solid = (x: number, y: number) => inOuter.at(x, y) !== 0 && inHoles.every((h) => h.at(x, y) === 0);
  const field = new ClearanceField([outer, ...holes]);
  if (solid(candidate[0], candidate[1]) && field.at(candidate[0], candidate[1]) >= size / GRID) {
    return [candidate[0], candidate[1]];
  }
  // The clearance is at most the distance to the box's nearest side (clearanceBound).
  const best = bestGridPointBounded(
    b, (x, y) => (solid(x, y) ? Math.hypot(x - candidate[0], y - candidate[1]) - clearanceBound(b, x, y) : null),
    (x, y) => Math.hypot(x - candidate[0], y - candidate[1]) - field.at(x, y),
  );
  return best ?? [candidate[0], candidate[1]];
}
