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

/**
 * The point of the polylines nearest (x, y): on an edge, an open polyline's edges only (no
 * closing edge), or null when there are none.
 */
export function nearestPoint(polys: readonly Polyline[], x: number, y: number): [number, number] | null {
  let best: [number, number] | null = null;
  let bestD = Infinity;
  for (const p of polys) {
    const v = p.vertices;
    const n = v.length / 2;
    if (n === 1 && Math.hypot(x - v[0], y - v[1]) < bestD) {
      bestD = Math.hypot(x - v[0], y - v[1]);
      best = [v[0], v[1]];
    }
    for (let i = 0; i + 1 < n; i++) {
      const x0 = v[2 * i], y0 = v[2 * i + 1];
      const dx = v[2 * i + 2] - x0, dy = v[2 * i + 3] - y0;
      const len2 = dx * dx + dy * dy;
      const t = len2 > 0 ? Math.max(0, Math.min(1, ((x - x0) * dx + (y - y0) * dy) / len2)) : 0;
      const px = x0 + t * dx, py = y0 + t * dy;
      const d = Math.hypot(x - px, y - py);
      if (d < bestD) {
        bestD = d;
        best = [px, py];
      }
    }
  }
  return best;
}
