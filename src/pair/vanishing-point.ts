// Where a contour that has no partner shrinks to (or grows from).

import { flattenContour } from '../shape/flatten-contour.js';
import { windingNumber } from '../shape/winding-number.js';
import type { PreparedContour } from '../prepare/prepare-contour.js';
import { clearance } from './in-place-point.js';

/** Grid resolution of the search for a solid point (per side of the region's box). */
const GRID = 40;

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
  const all = [outer, ...holes];
  const solid = (x: number, y: number) => windingNumber(outer, x, y) !== 0 && holes.every((h) => windingNumber(h, x, y) === 0);
  if (solid(candidate[0], candidate[1]) && clearance(all, candidate[0], candidate[1]) >= size / GRID) {
    return [candidate[0], candidate[1]];
  }
  let best: [number, number] = [candidate[0], candidate[1]];
  let bestScore = Infinity;
  for (let i = 0; i <= GRID; i++) {
    for (let j = 0; j <= GRID; j++) {
      const x = b.minX + ((b.maxX - b.minX) * (i + 0.5)) / (GRID + 1);
      const y = b.minY + ((b.maxY - b.minY) * (j + 0.5)) / (GRID + 1);
      if (!solid(x, y)) continue;
      const score = Math.hypot(x - candidate[0], y - candidate[1]) - clearance(all, x, y);
      if (score < bestScore) {
        bestScore = score;
        best = [x, y];
      }
    }
  }
  return best;
}
