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

/**
 * {@link bestGridPoint} for a score with a cheap lower bound: `bound(x, y, k)` is null where
 * point k (in bestGridPoint's scan order) is skipped, else at most `exact(x, y, k)`, the score.
 * Points are scored in increasing order of their bounds (scan order on ties), and the search
 * stops at the first bound above the best score so far: no point left can reach it. The same
 * point as `bestGridPoint(b, (x, y) => bound(x, y) === null ? null : exact(x, y))`, the least
 * score first in scan order, with `exact` called for far fewer points where the bound is tight.
 * `exact` is told the best score so far: where it finds the point's score above it before it
 * has the score, it may return any number above it (Infinity).
 */
export function bestGridPointBounded(
  b: Bounds, bound: (x: number, y: number, k: number) => number | null, exact: (x: number, y: number, k: number, best: number) => number,
): [number, number] | null {
  const n = (GRID + 1) * (GRID + 1);
  const xs = new Float64Array(n), ys = new Float64Array(n), lbs = new Float64Array(n);
  const order: number[] = [];
  for (let i = 0, k = 0; i <= GRID; i++) {
    for (let j = 0; j <= GRID; j++, k++) {
      const x = b.minX + ((b.maxX - b.minX) * (i + 0.5)) / (GRID + 1);
      const y = b.minY + ((b.maxY - b.minY) * (j + 0.5)) / (GRID + 1);
      xs[k] = x;
      ys[k] = y;
      const lb = bound(x, y, k);
      if (lb === null) continue;
      lbs[k] = lb;
      order.push(k);
    }
  }
  order.sort((p, q) => lbs[p] - lbs[q] || p - q);
  let best = -1, bestScore = Infinity;
  for (const k of order) {
    if (lbs[k] > bestScore) break;
    const v = exact(xs[k], ys[k], k, bestScore);
    if (v < bestScore || (v === bestScore && k < best)) {
      bestScore = v;
      best = k;
    }
  }
  return best < 0 ? null : [xs[best], ys[best]];
}

/**
 * An upper bound of the clearance of a point inside a closed polyline whose vertices lie in `b`
 * (its distance to the nearest side of `b`: the way there leaves the polyline), grown by a
 * billionth so that rounding cannot bring it below the clearance as computed.
 */
export function clearanceBound(b: Bounds, x: number, y: number): number {
  const d = Math.min(x - b.minX, b.maxX - x, y - b.minY, b.maxY - y);
  return Math.max(0, d) * (1 + 1e-9) + 1e-9 * Math.max(b.maxX - b.minX, b.maxY - b.minY);
}

/** Distance from (x, y) to the nearest edge of any polyline (every polyline closed by its last edge). */
export function clearance(polys: readonly Polyline[], x: number, y: number): number {
  return nearest(polys, x, y, true).d;
}

/** Cells per side of a ClearanceField's bucket grid. */
const FIELD_CELLS = 24;

/**
 * {@link clearance} for many points against the same polylines: the edges are bucketed in a
 * uniform grid over their box, and a query visits cells ring by ring around its own until no
 * unvisited cell can hold a nearer edge. Each edge's distance is computed by the same formula
 * as `clearance`'s, and the least of them is the same number: exactly `clearance`'s value
 * (test/pair/grid-search.test.ts), at a fraction of the edges.
 */
export class ClearanceField {
  private readonly x0: Float64Array;
  private readonly y0: Float64Array;
  private readonly dx: Float64Array;
  private readonly dy: Float64Array;
  /** Edges of each cell: cellStart[c] … cellStart[c + 1] − 1 index `cellEdges`. */
  private readonly cellStart: Int32Array;
  private readonly cellEdges: Int32Array;
  private readonly seen: Int32Array;
  private stamp = 0;
  private readonly minX: number;
  private readonly minY: number;
  private readonly cell: number;
  private readonly n: number;
  private readonly slack: number;

  constructor(polys: readonly Polyline[]) {
    const xs: number[] = [], ys: number[] = [], ex: number[] = [], ey: number[] = [];
    for (const p of polys) {
      const v = p.vertices;
      const n = v.length / 2;
      for (let i = 0; i < n; i++) {
        const j = (i + 1) % n;
        xs.push(v[2 * i]);
        ys.push(v[2 * i + 1]);
        ex.push(v[2 * j] - v[2 * i]);
        ey.push(v[2 * j + 1] - v[2 * i + 1]);
      }
    }
    const m = xs.length;
    this.x0 = Float64Array.from(xs);
    this.y0 = Float64Array.from(ys);
    this.dx = Float64Array.from(ex);
    this.dy = Float64Array.from(ey);
    this.seen = new Int32Array(m);
    let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
    for (let e = 0; e < m; e++) {
      minX = Math.min(minX, xs[e], xs[e] + ex[e]);
      maxX = Math.max(maxX, xs[e], xs[e] + ex[e]);
      minY = Math.min(minY, ys[e], ys[e] + ey[e]);
      maxY = Math.max(maxY, ys[e], ys[e] + ey[e]);
    }
    const n = FIELD_CELLS;
    const cell = Math.max(maxX - minX, maxY - minY) / n;
    this.n = n;
    this.minX = minX;
    this.minY = minY;
    this.cell = cell > 0 && Number.isFinite(cell) ? cell : 0;
    this.slack = 1e-9 * (Math.abs(minX) + Math.abs(minY) + n * this.cell);
    // Each edge in every cell its box overlaps (counted first, then filled).
    const range = (e: number) => {
      const c = this.cell;
      const clampI = (t: number) => Math.min(n - 1, Math.max(0, Math.floor(t)));
      return c > 0
        ? [clampI((Math.min(xs[e], xs[e] + ex[e]) - minX) / c), clampI((Math.max(xs[e], xs[e] + ex[e]) - minX) / c),
          clampI((Math.min(ys[e], ys[e] + ey[e]) - minY) / c), clampI((Math.max(ys[e], ys[e] + ey[e]) - minY) / c)]
        : [0, 0, 0, 0];
    };
    const count = new Int32Array(n * n + 1);
    for (let e = 0; e < m; e++) {
      const [i0, i1, j0, j1] = range(e);
      for (let i = i0; i <= i1; i++) for (let j = j0; j <= j1; j++) count[i * n + j + 1]++;
    }
    for (let c = 0; c < n * n; c++) count[c + 1] += count[c];
    this.cellStart = count.slice();
    const fill = count.slice();
    this.cellEdges = new Int32Array(count[n * n]);
    for (let e = 0; e < m; e++) {
      const [i0, i1, j0, j1] = range(e);
      for (let i = i0; i <= i1; i++) for (let j = j0; j <= j1; j++) this.cellEdges[fill[i * n + j]++] = e;
    }
  }

  /** Distance from (x, y) to the nearest edge: the same value as `clearance(polys, x, y)`. */
  at(x: number, y: number): number {
    if (this.x0.length === 0) return Infinity;
    const n = this.n, c = this.cell;
    if (c === 0) {
      let d = Infinity;
      for (let e = 0; e < this.x0.length; e++) d = Math.min(d, this.edgeDistance(e, x, y));
      return d;
    }
    const stamp = ++this.stamp;
    // Rings of cells around the query's cell, clamped into the grid.
    const clampI = (t: number) => Math.min(n - 1, Math.max(0, Math.floor(t)));
    const ci = clampI((x - this.minX) / c);
    const cj = clampI((y - this.minY) / c);
    let d = Infinity;
    const visit = (i: number, j: number) => {
      if (i < 0 || j < 0 || i >= n || j >= n) return;
      const cellIndex = i * n + j;
      for (let k = this.cellStart[cellIndex]; k < this.cellStart[cellIndex + 1]; k++) {
        const e = this.cellEdges[k];
        if (this.seen[e] === stamp) continue;
        this.seen[e] = stamp;
        const v = this.edgeDistance(e, x, y);
        if (v < d) d = v;
      }
    };
    for (let r = 0; r < n; r++) {
      const i0 = ci - r, i1 = ci + r, j0 = cj - r, j1 = cj + r;
      for (let j = j0; j <= j1; j++) {
        visit(i0, j);
        if (r > 0) visit(i1, j);
      }
      for (let i = i0 + 1; i < i1; i++) {
        visit(i, j0);
        visit(i, j1);
      }
      // A cell not yet visited lies beyond one of the block's sides that is inside the grid:
      // no edge there is nearer than the query's distance to that side's line.
      let lb = Infinity;
      if (i1 < n - 1) lb = Math.min(lb, Math.max(0, this.minX + (i1 + 1) * c - x));
      if (i0 > 0) lb = Math.min(lb, Math.max(0, x - (this.minX + i0 * c)));
      if (j1 < n - 1) lb = Math.min(lb, Math.max(0, this.minY + (j1 + 1) * c - y));
      if (j0 > 0) lb = Math.min(lb, Math.max(0, y - (this.minY + j0 * c)));
      // Less a margin for rounding in the cell arithmetic (relative to the coordinates' size).
      if (lb === Infinity || d < lb - this.slack) break;
    }
    return d;
  }

  /** `nearest`'s distance from (x, y) to edge e: the same foot (edgeFoot), the same hypot. */
  private edgeDistance(e: number, x: number, y: number): number {
    const x0 = this.x0[e], y0 = this.y0[e], dx = this.dx[e], dy = this.dy[e];
    const t = edgeFoot(x0, y0, dx, dy, x, y);
    return Math.hypot(x - (x0 + t * dx), y - (y0 + t * dy));
  }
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
      const t = edgeFoot(x0, y0, dx, dy, x, y);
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

/** Parameter in [0, 1] of the point of edge (x0, y0) + t·(dx, dy) nearest (x, y); 0 for a point. */
function edgeFoot(x0: number, y0: number, dx: number, dy: number, x: number, y: number): number {
  const len2 = dx * dx + dy * dy;
  return len2 > 0 ? Math.max(0, Math.min(1, ((x - x0) * dx + (y - y0) * dy) / len2)) : 0;
}
