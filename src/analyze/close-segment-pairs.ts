// All pairs of edges that cross or come within a tolerance of each other, found without testing
// every pair: with a uniform grid where the edges are spread evenly, else with a tree of boxes.
// Reference: W. R. Franklin et al., "Uniform grids: a technique for intersection detection on
// serial and parallel machines", Auto-Carto 9, 1989 (edges binned in a uniform grid), and the
// reference-point rule that reports a pair once, C. Ericson, "Real-Time Collision Detection",
// 2005, §7.1; the static AABB tree built by median splits and its self-intersection traversal,
// Ericson §6.2 (top-down construction) and §6.3 (descending the larger volume), G. van den
// Bergen, "Efficient collision detection of complex deformable models using AABB trees",
// J. Graphics Tools 2(4), 1997.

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
 * The work done by the pair searches, for tests of their cost (not of their result): each call
 * given one adds to it.
 */
export interface PairSearchWork {
  /** Searches done with the grid / with the tree. */
  grid: number;
  tree: number;
  /** Pairs of tree nodes whose boxes were compared. */
  nodeTests: number;
  /** Pairs of edges whose grown boxes were compared. */
  boxTests: number;
  /** Pairs handed to {@link classifySegmentPair} (grown boxes overlap, not neighbours). */
  classified: number;
}

/**
 * The grid is used when its (cell, edge) entries are at most this many per edge and its pairs
 * of edges sharing a cell at most GRID_PAIR_LIMIT per edge; else the tree.
 */
const GRID_ENTRY_LIMIT = 16;
const GRID_PAIR_LIMIT = 32;

/** Most edges in a leaf of the tree. */
const LEAF_SIZE = 6;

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
 * The edges' bounding boxes grown by τ/2 on every side, 4 numbers per edge: min x, min y,
 * max x, max y. Two edges within τ of each other have overlapping grown boxes.
 */
function grownBoxes(soup: SegmentSoup, tolerance: number): Float64Array {
  const { x0, y0, x1, y1 } = soup;
  const n = soup.count;
  const g = tolerance / 2;
  const box = new Float64Array(4 * n);
  for (let e = 0; e < n; e++) {
    const ax = x0[e], ay = y0[e], bx = x1[e], by = y1[e];
    const k = 4 * e;
    box[k] = (ax < bx ? ax : bx) - g;
    box[k + 1] = (ay < by ? ay : by) - g;
    box[k + 2] = (ax < bx ? bx : ax) + g;
    box[k + 3] = (ay < by ? by : ay) + g;
  }
  return box;
}

/**
 * Every pair of edges that is a robust crossing or a contact at tolerance τ
 * ({@link classifySegmentPair}), except neighbour edges of one polyline
 * ({@link areNeighbourEdges}): the pairs whose bounding boxes, grown by τ/2 on every side,
 * overlap (two edges within τ of each other do) and that classify as either. Exactly the pairs
 * of {@link closeSegmentPairsAllPairs}.
 *
 * Method: the uniform grid of {@link closeSegmentPairsByGrid} when the edges are spread evenly
 * enough for it (at most GRID_ENTRY_LIMIT cells per edge, GRID_PAIR_LIMIT pairs sharing a cell
 * per edge, finite coordinates), which is the usual case of outlines and the faster one; else
 * the tree of {@link closeSegmentPairsByTree}, which has no such bound: a dense outline beside a
 * far-away one, long edges among short ones, a long thin ring.
 *
 * Cost: O(count) with the grid; with the tree O(count · log count) plus about the number of
 * pairs of nodes and edges whose boxes overlap. Worst case O(count²) when all boxes overlap (all
 * edges through one small region), which is the output's size there.
 *
 * @param soup - the edges
 * @param tolerance - τ ≥ 0, user units
 * @param work - if given, the work done is added to it
 * @returns new arrays of pairs (each with e < f), in no particular order
 */
export function closeSegmentPairs(soup: SegmentSoup, tolerance: number, work?: PairSearchWork): CloseSegmentPairs {
  if (soup.count < 2) return { crossings: [], contacts: [] };
  const box = grownBoxes(soup, tolerance);
  return gridPairs(soup, box, tolerance, GRID_ENTRY_LIMIT, GRID_PAIR_LIMIT, work) ?? treePairs(soup, box, tolerance, work);
}

/**
 * The pairs of {@link closeSegmentPairs} from a uniform grid, or null when the grid would be
 * too full or cannot be laid: the coordinates of some grown box are not finite, or their span
 * or the cell size overflow.
 *
 * Method: the edges' grown boxes are binned into a uniform grid (counting sort, no per-cell
 * arrays); only edges sharing a cell are compared, and a pair is compared only in the cell
 * holding the lower-left corner of the intersection of its two boxes, so each pair is seen once.
 * Two boxes that overlap share that cell: a coordinate's cell is floor((x − min) / side), a
 * non-decreasing function of x in floating point, clamped to the grid. The cell side is the mean
 * edge length, enlarged when needed so that the grid has at most about 2·count cells.
 *
 * Cost: O(count + cells + Σ cell occupancy²), at most O((1 + entryLimit + pairLimit) · count):
 * the entries and the pairs sharing a cell are counted before any pair is tested.
 *
 * @param soup - the edges
 * @param tolerance - τ ≥ 0, user units
 * @param entryLimit - most (cell, edge) entries per edge, else null
 * @param pairLimit - most pairs of edges sharing a cell per edge, else null
 * @param work - if given, the work done is added to it
 * @returns new arrays of pairs (each with e < f), in no particular order, or null
 */
export function closeSegmentPairsByGrid(
  soup: SegmentSoup, tolerance: number, entryLimit = GRID_ENTRY_LIMIT, pairLimit = GRID_PAIR_LIMIT, work?: PairSearchWork,
): CloseSegmentPairs | null {
  if (soup.count < 2) return { crossings: [], contacts: [] };
  return gridPairs(soup, grownBoxes(soup, tolerance), tolerance, entryLimit, pairLimit, work);
}

function gridPairs(
  soup: SegmentSoup, box: Float64Array, tolerance: number, entryLimit: number, pairLimit: number, work: PairSearchWork | undefined,
): CloseSegmentPairs | null {
  const n = soup.count;
  const { x0, y0, x1, y1, owner } = soup;
  let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
  let lengthSum = 0, nan = false;
  for (let e = 0; e < n; e++) {
    const k = 4 * e;
    const lx = box[k], ly = box[k + 1], hx = box[k + 2], hy = box[k + 3];
    if (lx < minX) minX = lx;
    if (ly < minY) minY = ly;
    if (hx > maxX) maxX = hx;
    if (hy > maxY) maxY = hy;
    if (lx !== lx || ly !== ly || hx !== hx || hy !== hy) nan = true;
    const dx = x1[e] - x0[e], dy = y1[e] - y0[e];
    lengthSum += Math.sqrt(dx * dx + dy * dy);
  }
  const width = maxX - minX, height = maxY - minY;
  // Every box finite and their span too, so that x − minX is finite for every box coordinate.
  if (nan || !Number.isFinite(width) || !Number.isFinite(height)) return null;
  let cell = lengthSum / n;
  const least = Math.sqrt((width * height) / (2 * n));
  if (!(cell >= least)) cell = least;
  if (!(cell > 0)) cell = Math.max(width, height, 1);
  const nx = Math.min(Math.max(1, Math.ceil(width / cell)), 4 * n + 1);
  const ny = Math.min(Math.max(1, Math.ceil(height / cell)), 4 * n + 1);
  const cells = nx * ny;
  const inv = 1 / cell;
  // A finite scale (so (x − minX)·inv is never NaN), and no more cells than about 2·count (more
  // only when width · height underflows).
  if (!Number.isFinite(inv) || cells > 16 * n + 16) return null;

  // Cell ranges of every box (4 per edge: i0, j0, i1, j1) and the number of entries.
  const range = new Int32Array(4 * n);
  let entries = 0;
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
    entries += (i1 - i0 + 1) * (j1 - j0 + 1);
  }
  if (entries > entryLimit * n) return null;
  // A counting sort of the (cell, edge) entries, after counting the pairs sharing a cell.
  const start = new Int32Array(cells + 1);
  for (let e = 0; e < n; e++) {
    const k = 4 * e;
    for (let j = range[k + 1]; j <= range[k + 3]; j++) for (let i = range[k]; i <= range[k + 2]; i++) start[j * nx + i + 1]++;
  }
  let sharing = 0;
  for (let c = 1; c <= cells; c++) sharing += (start[c] * (start[c] - 1)) / 2;
  if (sharing > pairLimit * n) return null;
  for (let c = 0; c < cells; c++) start[c + 1] += start[c];
  const fill = start.slice(0, cells);
  const items = new Int32Array(start[cells]);
  for (let e = 0; e < n; e++) {
    const k = 4 * e;
    for (let j = range[k + 1]; j <= range[k + 3]; j++) for (let i = range[k]; i <= range[k + 2]; i++) items[fill[j * nx + i]++] = e;
  }

  const crossings: number[] = [];
  const contacts: number[] = [];
  let boxTests = 0, classified = 0;
  for (let c = 0; c < cells; c++) {
    const lo = start[c], hi = start[c + 1];
    if (hi - lo < 2) continue;
    const ci = c % nx, cj = (c - ci) / nx;
    for (let a = lo; a < hi - 1; a++) {
      const e = items[a], ke = 4 * e;
      for (let b = a + 1; b < hi; b++) {
        const f = items[b], kf = 4 * f;
        boxTests++;
        // Grown boxes must overlap…
        if (box[ke] > box[kf + 2] || box[kf] > box[ke + 2] || box[ke + 1] > box[kf + 3] || box[kf + 1] > box[ke + 3]) continue;
        // …and this cell must hold the lower-left corner of their intersection.
        if ((box[ke] > box[kf] ? range[ke] : range[kf]) !== ci) continue;
        if ((box[ke + 1] > box[kf + 1] ? range[ke + 1] : range[kf + 1]) !== cj) continue;
        const p = e < f ? e : f, q = e < f ? f : e;
        if (owner[p] === owner[q] && areNeighbourEdges(soup, p, q, tolerance)) continue;
        classified++;
        const r = classifySegmentPair(x0[p], y0[p], x1[p], y1[p], x0[q], y0[q], x1[q], y1[q], tolerance);
        if (r === 'crossing') crossings.push(p, q);
        else if (r === 'contact') contacts.push(p, q);
      }
    }
  }
  if (work) {
    work.grid++;
    work.boxTests += boxTests;
    work.classified += classified;
  }
  return { crossings, contacts };
}

/**
 * The pairs of {@link closeSegmentPairs} from a tree of boxes, for any spread of the edges.
 *
 * Method: the grown boxes are the leaves of a binary tree built top-down: each node's box is
 * the exact min / max of its edges' boxes, and its edges are split at the median of their box
 * centres along the wider spread (a selection, not a sort), down to at most LEAF_SIZE edges.
 * The tree is then intersected with itself: a node with itself gives its two children with
 * themselves and with each other; two nodes whose boxes are apart are dropped, else the one with
 * more edges is split; leaves compare their edges' boxes. Every pair of edges is reached at most
 * once, and every pair whose boxes overlap is reached, since the box of every node above an edge
 * holds the edge's box. Only the boxes' numbers are compared (no arithmetic on them, so no
 * rounding or overflow, whatever the coordinates); a box with a NaN makes the boxes above it
 * infinite, so it is compared with everything, as in the all-pairs reference.
 *
 * Cost: O(count · log count) to build, then about the number of pairs of nodes and of edges whose
 * boxes overlap.
 *
 * @param soup - the edges
 * @param tolerance - τ ≥ 0, user units
 * @param work - if given, the work done is added to it
 * @returns new arrays of pairs (each with e < f), in no particular order
 */
export function closeSegmentPairsByTree(soup: SegmentSoup, tolerance: number, work?: PairSearchWork): CloseSegmentPairs {
  if (soup.count < 2) return { crossings: [], contacts: [] };
  return treePairs(soup, grownBoxes(soup, tolerance), tolerance, work);
}

function treePairs(soup: SegmentSoup, box: Float64Array, tolerance: number, work: PairSearchWork | undefined): CloseSegmentPairs {
  const crossings: number[] = [];
  const contacts: number[] = [];
  const n = soup.count;
  const { x0, y0, x1, y1, owner } = soup;
  // Box centres (halves added, so that huge coordinates do not overflow); NaN → 0, which only
  // places the edge in the tree.
  const cx = new Float64Array(n), cy = new Float64Array(n);
  for (let e = 0; e < n; e++) {
    const k = 4 * e;
    const x = box[k] * 0.5 + box[k + 2] * 0.5, y = box[k + 1] * 0.5 + box[k + 3] * 0.5;
    cx[e] = x === x ? x : 0;
    cy[e] = y === y ? y : 0;
  }

  // Top-down build. Node v holds the edges order[lo[v]] … order[hi[v] − 1]; its children are
  // left[v] and left[v] + 1 (left[v] = −1 for a leaf, of 1 … LEAF_SIZE edges): fewer than
  // 2·count nodes.
  const order = new Int32Array(n);
  for (let e = 0; e < n; e++) order[e] = e;
  const cap = 2 * n;
  const nodeBox = new Float64Array(4 * cap);
  const lo = new Int32Array(cap), hi = new Int32Array(cap), left = new Int32Array(cap);
  let nodes = 1;
  lo[0] = 0;
  hi[0] = n;
  let seed = 0x2545f491;
  const build: number[] = [0];
  while (build.length > 0) {
    const v = build.pop()!;
    const a0 = lo[v], a1 = hi[v];
    let bx0 = Infinity, by0 = Infinity, bx1 = -Infinity, by1 = -Infinity, nan = false;
    let kx0 = Infinity, ky0 = Infinity, kx1 = -Infinity, ky1 = -Infinity;
    for (let a = a0; a < a1; a++) {
      const e = order[a], k = 4 * e;
      const lx = box[k], ly = box[k + 1], hx = box[k + 2], hy = box[k + 3];
      if (lx < bx0) bx0 = lx;
      if (ly < by0) by0 = ly;
      if (hx > bx1) bx1 = hx;
      if (hy > by1) by1 = hy;
      if (lx !== lx || ly !== ly || hx !== hx || hy !== hy) nan = true;
      const x = cx[e], y = cy[e];
      if (x < kx0) kx0 = x;
      if (x > kx1) kx1 = x;
      if (y < ky0) ky0 = y;
      if (y > ky1) ky1 = y;
    }
    if (nan) {
      bx0 = -Infinity; by0 = -Infinity; bx1 = Infinity; by1 = Infinity;
    }
    const k = 4 * v;
    nodeBox[k] = bx0; nodeBox[k + 1] = by0; nodeBox[k + 2] = bx1; nodeBox[k + 3] = by1;
    if (a1 - a0 <= LEAF_SIZE) {
      left[v] = -1;
      continue;
    }
    const mid = (a0 + a1) >> 1;
    // Spreads halved: their difference cannot overflow.
    seed = select(order, a0, a1, mid, kx1 * 0.5 - kx0 * 0.5 >= ky1 * 0.5 - ky0 * 0.5 ? cx : cy, seed);
    const c = nodes;
    nodes += 2;
    left[v] = c;
    lo[c] = a0; hi[c] = mid;
    lo[c + 1] = mid; hi[c + 1] = a1;
    build.push(c + 1, c);
  }

  // The grown boxes in tree order, so that a leaf's edges are adjacent in memory.
  const leafBox = new Float64Array(4 * n);
  for (let a = 0; a < n; a++) {
    const k = 4 * order[a], j = 4 * a;
    leafBox[j] = box[k]; leafBox[j + 1] = box[k + 1]; leafBox[j + 2] = box[k + 2]; leafBox[j + 3] = box[k + 3];
  }

  let nodeTests = 0, boxTests = 0, classified = 0;
  // The tree against itself: a stack of node pairs (u, w), u = w for a node with itself.
  let stack = new Int32Array(256);
  let top = 0;
  stack[top++] = 0;
  stack[top++] = 0;
  while (top > 0) {
    const w = stack[--top], u = stack[--top];
    const cu = left[u], cw = left[w];
    if (u !== w) {
      nodeTests++;
      const ku = 4 * u, kw = 4 * w;
      if (nodeBox[ku] > nodeBox[kw + 2] || nodeBox[kw] > nodeBox[ku + 2] || nodeBox[ku + 1] > nodeBox[kw + 3] || nodeBox[kw + 1] > nodeBox[ku + 3]) continue;
    }
    if (cu >= 0 || cw >= 0) {
      if (top + 6 > stack.length) {
        const grown = new Int32Array(2 * stack.length);
        grown.set(stack);
        stack = grown;
      }
      if (u === w) {
        stack[top++] = cu; stack[top++] = cu + 1;
        stack[top++] = cu + 1; stack[top++] = cu + 1;
        stack[top++] = cu; stack[top++] = cu;
      } else if (cw < 0 || (cu >= 0 && hi[u] - lo[u] >= hi[w] - lo[w])) {
        stack[top++] = cu; stack[top++] = w;
        stack[top++] = cu + 1; stack[top++] = w;
      } else {
        stack[top++] = u; stack[top++] = cw;
        stack[top++] = u; stack[top++] = cw + 1;
      }
      continue;
    }
    // Two leaves, or a leaf with itself: the edges at tree positions a and b.
    const self = u === w, bEnd = hi[w];
    for (let a = lo[u]; a < hi[u]; a++) {
      const ka = 4 * a;
      const alx = leafBox[ka], aly = leafBox[ka + 1], ahx = leafBox[ka + 2], ahy = leafBox[ka + 3];
      for (let b = self ? a + 1 : lo[w]; b < bEnd; b++) {
        boxTests++;
        const kb = 4 * b;
        // Grown boxes must overlap.
        if (alx > leafBox[kb + 2] || leafBox[kb] > ahx || aly > leafBox[kb + 3] || leafBox[kb + 1] > ahy) continue;
        const e = order[a], f = order[b];
        const p = e < f ? e : f, q = e < f ? f : e;
        if (owner[p] === owner[q] && areNeighbourEdges(soup, p, q, tolerance)) continue;
        classified++;
        const r = classifySegmentPair(x0[p], y0[p], x1[p], y1[p], x0[q], y0[q], x1[q], y1[q], tolerance);
        if (r === 'crossing') crossings.push(p, q);
        else if (r === 'contact') contacts.push(p, q);
      }
    }
  }
  if (work) {
    work.tree++;
    work.nodeTests += nodeTests;
    work.boxTests += boxTests;
    work.classified += classified;
  }
  return { crossings, contacts };
}

/**
 * The reference for {@link closeSegmentPairs}: the same pairs by comparing the grown boxes of
 * every pair of edges, O(count²). For tests.
 *
 * @param soup - the edges
 * @param tolerance - τ ≥ 0, user units
 * @param work - if given, the work done is added to it
 * @returns new arrays of pairs (each with e < f), in increasing (e, f) order
 */
export function closeSegmentPairsAllPairs(soup: SegmentSoup, tolerance: number, work?: PairSearchWork): CloseSegmentPairs {
  const crossings: number[] = [];
  const contacts: number[] = [];
  const n = soup.count;
  const { x0, y0, x1, y1, owner } = soup;
  const box = grownBoxes(soup, tolerance);
  let boxTests = 0, classified = 0;
  for (let e = 0; e < n; e++) {
    const ke = 4 * e;
    for (let f = e + 1; f < n; f++) {
      const kf = 4 * f;
      boxTests++;
      if (box[ke] > box[kf + 2] || box[kf] > box[ke + 2] || box[ke + 1] > box[kf + 3] || box[kf + 1] > box[ke + 3]) continue;
      if (owner[e] === owner[f] && areNeighbourEdges(soup, e, f, tolerance)) continue;
      classified++;
      const r = classifySegmentPair(x0[e], y0[e], x1[e], y1[e], x0[f], y0[f], x1[f], y1[f], tolerance);
      if (r === 'crossing') crossings.push(e, f);
      else if (r === 'contact') contacts.push(e, f);
    }
  }
  if (work) {
    work.boxTests += boxTests;
    work.classified += classified;
  }
  return { crossings, contacts };
}

/**
 * Rearranges order[from … to − 1] so that position k holds the edge of k-th smallest key, none
 * before it larger and none after it smaller (Hoare's FIND with a pseudo-random pivot: expected
 * linear time whatever the input's order). Keys are never NaN.
 *
 * @returns the next state of the pivot generator (a 32-bit xorshift)
 */
function select(order: Int32Array, from: number, to: number, k: number, key: Float64Array, seed: number): number {
  let l = from, r = to - 1;
  while (r > l) {
    seed ^= seed << 13;
    seed ^= seed >>> 17;
    seed ^= seed << 5;
    const pivot = key[order[l + ((seed >>> 0) % (r - l + 1))]];
    let i = l, j = r;
    while (i <= j) {
      while (key[order[i]] < pivot) i++;
      while (key[order[j]] > pivot) j--;
      if (i <= j) {
        const t = order[i];
        order[i] = order[j];
        order[j] = t;
        i++;
        j--;
      }
    }
    if (k <= j) r = j;
    else if (k >= i) l = i;
    else break;
  }
  return seed;
}
