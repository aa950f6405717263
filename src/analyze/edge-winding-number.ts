// Winding number of one closed polyline of a segment soup around a point, with exact signs.
// Reference: D. Sunday, "Inclusion of a point in a polygon", geomalgorithms.com, 2001, with
// Shewchuk's exact orientation predicate in place of the floating-point "is left" test.

import { orient2d } from './orient2d.js';
import type { SegmentSoup } from './segment-soup.js';

/**
 * Winding number of polyline p of the soup (closed: its edges form a loop) around (x, y),
 * counter-clockwise positive in y-up axes: +1 inside a contour of positive signed area.
 *
 * Each edge crossing the ray from (x, y) towards +x counts +1 upward with the point on its
 * left, −1 downward with the point on its right; edges are half-open in y. The side test is the
 * exact `orient2d`, so the answer is exact for every point not on the polyline.
 *
 * Cost: O(edges of p).
 *
 * @param soup - the edges
 * @param p - index of a closed polyline
 * @param x - the point, x
 * @param y - the point, y
 * @returns the integer winding number
 * @see D. Sunday, "Inclusion of a point in a polygon", 2001 (`wn_PnPoly`).
 */
export function edgeWindingNumber(soup: SegmentSoup, p: number, x: number, y: number): number {
  let wn = 0;
  for (let e = soup.first[p]; e < soup.first[p + 1]; e++) wn += edgeCrossing(soup, e, x, y);
  return wn;
}

/**
 * What edge e of the soup adds to the winding number around (x, y): +1 if it goes up across the
 * ray towards +x with the point on its left, −1 if it goes down with the point on its right
 * (half-open in y, exact orient2d), else 0.
 */
function edgeCrossing(soup: SegmentSoup, e: number, x: number, y: number): number {
  const ay = soup.y0[e], by = soup.y1[e];
  if (ay <= y) return by > y && orient2d(soup.x0[e], ay, soup.x1[e], by, x, y) > 0 ? 1 : 0;
  return by <= y && orient2d(soup.x0[e], ay, soup.x1[e], by, x, y) < 0 ? -1 : 0;
}

/**
 * The edges of one closed polyline of a soup binned by height, for many winding numbers around
 * it: see {@link edgeWindingRows}.
 */
export interface EdgeWindingRows {
  /** The polyline. */
  readonly polyline: number;
  /** Lowest and highest end point of its edges; rows are `height` high from `low`. */
  readonly low: number;
  readonly high: number;
  readonly scale: number;
  readonly rows: number;
  /** The edges of row r: edges[start[r]] … edges[start[r + 1] − 1], in increasing order. */
  readonly start: Int32Array;
  readonly edges: Int32Array;
}

/**
 * The non-horizontal edges of polyline p binned into rows of equal height (about the mean
 * height of an edge, and at most one row per edge), each edge in every row its height range
 * meets. An edge counts in {@link edgeWindingNumber} at height y only when its lower end is at
 * most y and its upper end above it, and a point's row is a non-decreasing function of its
 * height, so every such edge is listed in the row of y.
 *
 * Cost: O(edges of p): the rows hold at most 3 entries per edge.
 *
 * @param soup - the edges
 * @param p - index of a closed polyline
 * @returns the rows, or null when some end point's y (or the span of them) is not finite
 */
export function edgeWindingRows(soup: SegmentSoup, p: number): EdgeWindingRows | null {
  const { y0, y1 } = soup;
  const from = soup.first[p], to = soup.first[p + 1];
  let low = Infinity, high = -Infinity, span = 0, counted = 0;
  for (let e = from; e < to; e++) {
    const ay = y0[e], by = y1[e];
    if (!(Number.isFinite(ay) && Number.isFinite(by))) return null;
    if (ay === by) continue;
    const lo = ay < by ? ay : by, hi = ay < by ? by : ay;
    if (lo < low) low = lo;
    if (hi > high) high = hi;
    span += hi - lo;
    counted++;
  }
  const empty = { polyline: p, low: 0, high: 0, scale: 0, rows: 1, start: new Int32Array(2), edges: new Int32Array(0) };
  if (counted === 0) return empty;
  const extent = high - low;
  if (!Number.isFinite(extent) || !Number.isFinite(span)) return null;
  let height = span / counted;
  if (!(height >= extent / counted)) height = extent / counted;
  const scale = 1 / height;
  if (!(Number.isFinite(scale) && scale > 0)) return null;
  const rows = Math.min(Math.max(1, Math.ceil(extent * scale)), counted);
  const row = (y: number) => {
    const r = Math.floor((y - low) * scale);
    return r < 0 ? 0 : r >= rows ? rows - 1 : r;
  };
  const start = new Int32Array(rows + 1);
  for (let e = from; e < to; e++) {
    const ay = y0[e], by = y1[e];
    if (ay === by) continue;
    const r1 = row(ay < by ? by : ay);
    for (let r = row(ay < by ? ay : by); r <= r1; r++) start[r + 1]++;
  }
  for (let r = 0; r < rows; r++) start[r + 1] += start[r];
  const fill = start.slice(0, rows);
  const edges = new Int32Array(start[rows]);
  for (let e = from; e < to; e++) {
    const ay = y0[e], by = y1[e];
    if (ay === by) continue;
    const r1 = row(ay < by ? by : ay);
    for (let r = row(ay < by ? ay : by); r <= r1; r++) edges[fill[r]++] = e;
  }
  return { polyline: p, low, high, scale, rows, start, edges };
}

/**
 * {@link edgeWindingNumber} of the polyline of `rows` around (x, y), testing only the edges of
 * the row of y, each with edgeWindingNumber's own test: the same integer.
 *
 * Cost: O(edges in the row).
 *
 * @param soup - the edges (those `rows` was built from)
 * @param rows - from {@link edgeWindingRows}
 * @param x - the point, x
 * @param y - the point, y
 * @returns the integer winding number
 */
export function rowsWindingNumber(soup: SegmentSoup, rows: EdgeWindingRows, x: number, y: number): number {
  // Below the lowest end point, at or above the highest (or NaN), no edge counts.
  if (!(y >= rows.low && y < rows.high)) return 0;
  let r = Math.floor((y - rows.low) * rows.scale);
  if (r >= rows.rows) r = rows.rows - 1;
  let wn = 0;
  for (let k = rows.start[r]; k < rows.start[r + 1]; k++) wn += edgeCrossing(soup, rows.edges[k], x, y);
  return wn;
}
