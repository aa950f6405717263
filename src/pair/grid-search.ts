// The grid search both kinds of collapse point use: the best-scoring point of a 41 × 41 grid
// over a box, and the clearance of a point from polylines.

import type { Bounds } from '../shape/control-bounds.js';
import type { Polyline } from '../shape/polyline.js';

/** Grid resolution of the searches (points per side of the box, less one). */
export const GRID = 40;

/**
 * The point of a (GRID + 1)² grid over `b` (cell centres) with the least `score`, scanned column
 * by column, the first on a tie; null if `score` skips every point (returns null for it).
 */
export function bestGridPoint(b: Bounds, score: (x: number, y: number) => number | null): [number, number] | null {
  let best: [number, number] | null = null;
  let bestScore = Infinity;
  for (let i = 0; i <= GRID; i++) {
    for (let j = 0; j <= GRID; j++) {
      const x = b.minX + ((b.maxX - b.minX) * (i + 0.5)) / (GRID + 1);
      const y = b.minY + ((b.maxY - b.minY) * (j + 0.5)) / (GRID + 1);
      const v = score(x, y);
      if (v !== null && v < bestScore) {
        bestScore = v;
        best = [x, y];
      }
    }
  }
  return best;
}

/** Distance from (x, y) to the nearest edge of any polyline (every polyline closed by its last edge). */
export function clearance(polys: readonly Polyline[], x: number, y: number): number {
  return nearest(polys, x, y, true).d;
}

/**
 * The point of the polylines nearest (x, y): on an edge, an open polyline's edges only (no
 * closing edge), or null when there are none.
 */
export function nearestPoint(polys: readonly Polyline[], x: number, y: number): [number, number] | null {
  const r = nearest(polys, x, y, false);
  return r.d < Infinity ? [r.x, r.y] : null;
}

/**
 * The nearest point of the polylines' edges to (x, y) and its distance. `wrap`: every polyline
 * also has the edge from its last vertex back to its first; else only its own edges (a single
 * vertex counts as a point).
 */
function nearest(polys: readonly Polyline[], x: number, y: number, wrap: boolean): { d: number; x: number; y: number } {
  let d = Infinity, bx = NaN, by = NaN;
  for (const p of polys) {
    const v = p.vertices;
    const n = v.length / 2;
    const edges = wrap ? n : Math.max(1, n - 1);
    for (let i = 0; i < edges && n > 0; i++) {
      const j = (i + 1) % n;
      const x0 = v[2 * i], y0 = v[2 * i + 1];
      const dx = v[2 * j] - x0, dy = v[2 * j + 1] - y0;
      const len2 = dx * dx + dy * dy;
      const t = len2 > 0 ? Math.max(0, Math.min(1, ((x - x0) * dx + (y - y0) * dy) / len2)) : 0;
      const px = x0 + t * dx, py = y0 + t * dy;
      const e = Math.hypot(x - px, y - py);
      if (e < d) {
        d = e;
        bx = px;
        by = py;
      }
    }
  }
  return { d, x: bx, y: by };
}
