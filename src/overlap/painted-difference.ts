// "Paints the same", checked: two sets of closed contours rasterised by scanlines, each row's
// painted intervals computed exactly from the flattened contours' edges under a fill rule, and
// the two compared. Independent of paper.js: removeOverlaps keeps a union only if it passes.
// Reference: the even-odd and nonzero rules as scanline renderers apply them (W3C SVG 2 §13.4.2).
import { flattenContour } from '../shape/flatten-contour.js';
import type { CubicContour, FillRule } from '../shape/types.js';

export interface PaintedDifference {
  /** Area painted by exactly one of the two (Σ over rows of the symmetric difference × row pitch). */
  readonly area: number;
  /** The largest symmetric difference of one row (length in user units), and its y. */
  readonly maxRow: number;
  readonly maxRowY: number;
  /** Area painted by the first (same estimate). */
  readonly painted: number;
  /** The larger side of the two's common box. */
  readonly extent: number;
}

type Edges = Float64Array; // x0 y0 x1 y1 per edge

function edgesOf(contours: readonly CubicContour[], tolerance: number): Edges {
  const out: number[] = [];
  for (const c of contours) {
    if (!c.closed) continue;
    const v = flattenContour(c, tolerance).vertices;
    const n = v.length / 2;
    for (let i = 0; i < n; i++) {
      const j = (i + 1) % n;
      if (v[2 * i + 1] !== v[2 * j + 1]) out.push(v[2 * i], v[2 * i + 1], v[2 * j], v[2 * j + 1]);
    }
  }
  return Float64Array.from(out);
}

/** Edge indices by the rows they cross: row k at y = y0 + (k + offset)·pitch. */
function rowsOf(e: Edges, y0: number, pitch: number, offset: number, rows: number): number[][] {
  const out: number[][] = Array.from({ length: rows }, () => []);
  for (let k = 0; k < e.length; k += 4) {
    const lo = Math.min(e[k + 1], e[k + 3]), hi = Math.max(e[k + 1], e[k + 3]);
    const r0 = Math.max(0, Math.ceil((lo - y0) / pitch - offset) - 1);
    const r1 = Math.min(rows - 1, Math.floor((hi - y0) / pitch - offset) + 1);
    for (let r = r0; r <= r1; r++) out[r].push(k);
  }
  return out;
}

/** Painted intervals of the row at y, as sorted [start, end, start, end, …]. */
function rowIntervals(e: Edges, edges: readonly number[], y: number, fillRule: FillRule): number[] {
  const hits: Array<[number, number]> = [];
  for (const k of edges) {
    const y0 = e[k + 1], y1 = e[k + 3];
    const up = y1 > y0;
    if (up ? y >= y0 && y < y1 : y >= y1 && y < y0) {
      const x = e[k] + ((y - y0) / (y1 - y0)) * (e[k + 2] - e[k]);
      hits.push([x, up ? 1 : -1]);
    }
  }
  hits.sort((a, b) => a[0] - b[0]);
  const out: number[] = [];
  let w = 0;
  for (const [x, d] of hits) {
    const was = fillRule === 'nonzero' ? w !== 0 : (w & 1) !== 0;
    w += d;
    const is = fillRule === 'nonzero' ? w !== 0 : (w & 1) !== 0;
    if (was !== is) out.push(x);
  }
  return out;
}

function lengthOf(iv: number[]): number {
  let s = 0;
  for (let i = 0; i + 1 < iv.length; i += 2) s += iv[i + 1] - iv[i];
  return s;
}

/** Length of the symmetric difference of two sorted interval lists. */
function xorLength(a: number[], b: number[]): number {
  const ev: Array<[number, number]> = [];
  for (let i = 0; i + 1 < a.length; i += 2) ev.push([a[i], 1], [a[i + 1], -1]);
  for (let i = 0; i + 1 < b.length; i += 2) ev.push([b[i], 2], [b[i + 1], -2]);
  ev.sort((p, q) => p[0] - q[0]);
  let inA = 0, inB = 0, s = 0, last = 0;
  for (const [x, k] of ev) {
    if ((inA > 0) !== (inB > 0)) s += x - last;
    last = x;
    if (k === 1) inA++; else if (k === -1) inA--; else if (k === 2) inB++; else inB--;
  }
  return s;
}

/**
 * Whether `b` paints what `a` paints, up to the flattening: at most 10⁻⁴ of the painted area
 * differs, and no row by more than 2·10⁻³ of the extent (a lost hole or a stray sliver a few
 * thousandths of the extent wide fails; tangent rows of two flattenings of one curve do not).
 */
export function paintsAlike(a: readonly CubicContour[], ruleA: FillRule, b: readonly CubicContour[], ruleB: FillRule): boolean {
  const d = paintedDifference(a, ruleA, b, ruleB);
  return d.area <= 1e-4 * d.painted && d.maxRow <= 2e-3 * d.extent;
}

/**
 * Compares what `a` paints under `ruleA` with what `b` paints under `ruleB`, on `rows` scanlines
 * across their common box (rows at irrational offsets, so that they do not pass through the
 * vertices of integer outlines), contours flattened to `tolerance` (user units; 10⁻⁵ of the
 * extent by default). Cost: O(edges + rows · crossings per row).
 */
export function paintedDifference(
  a: readonly CubicContour[], ruleA: FillRule, b: readonly CubicContour[], ruleB: FillRule,
  options: { rows?: number; tolerance?: number } = {},
): PaintedDifference {
  let minY = Infinity, maxY = -Infinity, minX = Infinity, maxX = -Infinity;
  for (const c of [...a, ...b]) for (let i = 0; i < c.points.length; i += 2) {
    minX = Math.min(minX, c.points[i]); maxX = Math.max(maxX, c.points[i]);
    minY = Math.min(minY, c.points[i + 1]); maxY = Math.max(maxY, c.points[i + 1]);
  }
  const extent = Math.max(maxX - minX, maxY - minY) || 1;
  const tol = options.tolerance ?? 1e-5 * extent;
  const rows = options.rows ?? 400;
  const ea = edgesOf(a, tol), eb = edgesOf(b, tol);
  const pitch = (maxY - minY) / rows || 1;
  // Rows at an irrational offset, so that they miss the vertices of integer outlines.
  const offset = 0.5 + (Math.SQRT2 - 1.4);
  const ra = rowsOf(ea, minY, pitch, offset, rows), rb = rowsOf(eb, minY, pitch, offset, rows);
  let area = 0, painted = 0, maxRow = 0, maxRowY = NaN;
  for (let k = 0; k < rows; k++) {
    const y = minY + (k + offset) * pitch;
    const ia = rowIntervals(ea, ra[k], y, ruleA), ib = rowIntervals(eb, rb[k], y, ruleB);
    const d = xorLength(ia, ib);
    area += d * pitch;
    painted += lengthOf(ia) * pitch;
    if (d > maxRow) { maxRow = d; maxRowY = y; }
  }
  return { area, maxRow, maxRowY, painted, extent };
}
