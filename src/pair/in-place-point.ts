// Where a part without a partner shrinks to (or grows from) in place: a point well inside its
// own outline, clear of what the other shape paints.

import { flattenContour } from '../shape/flatten-contour.js';
import type { Polyline } from '../shape/polyline.js';
import { windingNumber } from '../shape/winding-number.js';
import type { PreparedContour } from '../prepare/prepare-contour.js';

/** Grid resolution of the search (points per side of the contour's box). */
const GRID = 40;

/**
 * The point a vanishing (or appearing) part collapses to, chosen inside the part's own outline
 * `own` so that the part shrinks where it is rather than travelling through its neighbours:
 * every point of the part moves straight towards it, a uniform scaling about it, so a part
 * shrinks within its own footprint wherever that is star-shaped about the point. Among the
 * points of a 40 × 40 grid over `own`'s box that lie inside `own`, those outside `avoid` (the
 * other shape's outlines, at the other end) first, so that a part appearing in place does not
 * start inside what the other end paints; then the point farthest from `own`'s boundary.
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
  let best: [number, number] | null = null;
  let bestScore = -Infinity;
  for (let i = 0; i <= GRID; i++) {
    for (let j = 0; j <= GRID; j++) {
      const x = b.minX + ((b.maxX - b.minX) * (i + 0.5)) / (GRID + 1);
      const y = b.minY + ((b.maxY - b.minY) * (j + 0.5)) / (GRID + 1);
      if (windingNumber(self, x, y) === 0) continue;
      const covered = others.some((o) => windingNumber(o, x, y) !== 0);
      const score = clearance([self], x, y) - (covered ? 2 * size : 0);
      if (score > bestScore) {
        bestScore = score;
        best = [x, y];
      }
    }
  }
  return best;
}

/** Distance from (x, y) to the nearest edge of any polyline. */
export function clearance(polys: readonly Polyline[], x: number, y: number): number {
  let best = Infinity;
  for (const p of polys) {
    const v = p.vertices;
    const n = v.length / 2;
    for (let i = 0; i < n; i++) {
      const j = (i + 1) % n;
      const x0 = v[2 * i], y0 = v[2 * i + 1];
      const dx = v[2 * j] - x0, dy = v[2 * j + 1] - y0;
      const len2 = dx * dx + dy * dy;
      const t = len2 > 0 ? Math.max(0, Math.min(1, ((x - x0) * dx + (y - y0) * dy) / len2)) : 0;
      const d = Math.hypot(x - x0 - t * dx, y - y0 - t * dy);
      if (d < best) best = d;
    }
  }
  return best;
}
