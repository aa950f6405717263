// All pairs of edges that cross or come within a tolerance of each other, found with a uniform
// grid instead of testing every pair.
// Reference: W. R. Franklin et al., "Uniform grids: a technique for intersection detection on
// serial and parallel machines", Auto-Carto 9, 1989 (edges binned in a uniform grid), and the
// reference-point rule that reports a pair once, C. Ericson, "Real-Time Collision Detection",
// 2005, §7.1.

import { classifySegmentPair } from './classify-segment-pair.js';
import type { SegmentSoup } from './segment-soup.js';

/** The pairs found by {@link closeSegmentPairs}: edge indices of the soup, two per pair. */
export interface CloseSegmentPairs {
  /** Robust transversal crossings: [e, f, e, f, …] with e < f. */
  readonly crossings: number[];
  /** Contacts (within τ, not a robust crossing): [e, f, …] with e < f. */
  readonly contacts: number[];
}

/**
 * Whether edges e < f of the same polyline are neighbours at resolution τ: the polyline between
 * them (not counting e and f) is at most τ long, the short way round for a closed polyline.
 * Consecutive edges share an end point and are always neighbours; they are never compared.
 *
 * @param soup - the edges
 * @param e - first edge
 * @param f - second edge, same polyline, f > e
 * @param tolerance - τ ≥ 0, user units
 * @returns true when the pair is not tested
 */
export function areNeighbourEdges(soup: SegmentSoup, e: number, f: number, tolerance: number): boolean {
  if (soup.arcStart[f] - soup.arcEnd[e] <= tolerance) return true;
  const p = soup.owner[e];
  if (!soup.closed[p]) return false;
  const total = soup.arcEnd[soup.first[p + 1] - 1];
  return total - soup.arcEnd[f] + soup.arcStart[e] <= tolerance;
}

/**
 * Every pair of edges that is a robust crossing or a contact at tolerance τ
 * ({@link classifySegmentPair}), except neighbour edges of one polyline
 * ({@link areNeighbourEdges}).
 *
 * Method: the edges' bounding boxes, grown by τ/2 on every side, are binned into a uniform grid
 * (counting sort, no per-cell arrays); only edges sharing a cell are compared, and a pair is
 * compared only in the cell holding the lower-left corner of the intersection of its two boxes,
 * so each pair is seen once. Two edges within τ of each other have overlapping grown boxes, hence
 * share that cell. The cell side is the mean edge length, enlarged when needed so that the grid
 * has at most about 2·count cells.
 *
 * Cost: O(count + cells + Σ cell occupancy²): about linear for the edges of outlines, where each
 * edge overlaps a few cells and each cell holds a few edges. Worst case O(count²) (all edges in
 * one cell), which is the brute-force cost.
 *
 * @param soup - the edges
 * @param tolerance - τ ≥ 0, user units
 * @returns new arrays of pairs (each with e < f), in no particular order
 */
export function closeSegmentPairs(soup: SegmentSoup, tolerance: number): CloseSegmentPairs {
  const crossings: number[] = [];
  const contacts: number[] = [];
  const n = soup.count;
  if (n < 2) return { crossings, contacts };
  const { x0, y0, x1, y1, owner } = soup;
  const g = tolerance / 2;
  // Grown boxes, 4 numbers per edge: min x, min y, max x, max y.
  const box = new Float64Array(4 * n);
  let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
  let lengthSum = 0;
  for (let e = 0; e < n; e++) {
    const ax = x0[e], ay = y0[e], bx = x1[e], by = y1[e];
    const lx = (ax < bx ? ax : bx) - g, hx = (ax < bx ? bx : ax) + g;
    const ly = (ay < by ? ay : by) - g, hy = (ay < by ? by : ay) + g;
    const k = 4 * e;
    box[k] = lx; box[k + 1] = ly; box[k + 2] = hx; box[k + 3] = hy;
    if (lx < minX) minX = lx;
    if (ly < minY) minY = ly;
    if (hx > maxX) maxX = hx;
    if (hy > maxY) maxY = hy;
    const dx = bx - ax, dy = by - ay;
    lengthSum += Math.sqrt(dx * dx + dy * dy);
  }
  const width = maxX - minX, height = maxY - minY;
  let cell = lengthSum / n;
  const least = Math.sqrt((width * height) / (2 * n));
  if (!(cell >= least)) cell = least;
  if (!(cell > 0)) cell = Math.max(width, height, 1);
  const nx = Math.min(Math.max(1, Math.ceil(width / cell)), 4 * n + 1);
  const ny = Math.min(Math.max(1, Math.ceil(height / cell)), 4 * n + 1);
  const cells = nx * ny;
  const inv = 1 / cell;

  // Cell ranges of every box (4 per edge: i0, j0, i1, j1), then a counting sort of the
  // (cell, edge) entries.
  const range = new Int32Array(4 * n);
  const start = new Int32Array(cells + 1);
  for (let e = 0; e < n; e++) {
    const k = 4 * e;
    let i0 = Math.floor((box[k] - minX) * inv), j0 = Math.floor((box[k + 1] - minY) * inv);
    let i1 = Math.floor((box[k + 2] - minX) * inv), j1 = Math.floor((box[k + 3] - minY) * inv);
    if (i0 < 0) i0 = 0;
    if (j0 < 0) j0 = 0;
    if (i1 >= nx) i1 = nx - 1;
    if (j1 >= ny) j1 = ny - 1;
    if (i0 > i1) i0 = i1;
    if (j0 > j1) j0 = j1;
    range[k] = i0; range[k + 1] = j0; range[k + 2] = i1; range[k + 3] = j1;
    for (let j = j0; j <= j1; j++) for (let i = i0; i <= i1; i++) start[j * nx + i + 1]++;
  }
  for (let c = 0; c < cells; c++) start[c + 1] += start[c];
  const fill = start.slice(0, cells);
  const items = new Int32Array(start[cells]);
  for (let e = 0; e < n; e++) {
    const k = 4 * e;
    for (let j = range[k + 1]; j <= range[k + 3]; j++) for (let i = range[k]; i <= range[k + 2]; i++) items[fill[j * nx + i]++] = e;
  }

  for (let c = 0; c < cells; c++) {
    const lo = start[c], hi = start[c + 1];
    if (hi - lo < 2) continue;
    const ci = c % nx, cj = (c - ci) / nx;
    for (let a = lo; a < hi - 1; a++) {
      const e = items[a], ke = 4 * e;
      for (let b = a + 1; b < hi; b++) {
        const f = items[b], kf = 4 * f;
        // Grown boxes must overlap…
        if (box[ke] > box[kf + 2] || box[kf] > box[ke + 2] || box[ke + 1] > box[kf + 3] || box[kf + 1] > box[ke + 3]) continue;
        // …and this cell must hold the lower-left corner of their intersection.
        if ((box[ke] > box[kf] ? range[ke] : range[kf]) !== ci) continue;
        if ((box[ke + 1] > box[kf + 1] ? range[ke + 1] : range[kf + 1]) !== cj) continue;
        const p = e < f ? e : f, q = e < f ? f : e;
        if (owner[p] === owner[q] && areNeighbourEdges(soup, p, q, tolerance)) continue;
        const r = classifySegmentPair(x0[p], y0[p], x1[p], y1[p], x0[q], y0[q], x1[q], y1[q], tolerance);
        if (r === 'crossing') crossings.push(p, q);
        else if (r === 'contact') contacts.push(p, q);
      }
    }
  }
  return { crossings, contacts };
}
