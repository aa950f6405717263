// Contours of the two shapes that draw the same edges: where one shape is nearly the other plus
// or minus a part (wifi-off → wifi, bell → bell with a badge), most of a contour's outline lies
// on its partner's. Pinning those shared runs to each other (anchors, docs/design.md §4.7)
// makes the least-work search keep them where they are, so the ink both ends paint stays put
// and only the parts that differ move (docs/design.md §6.8).

import { flattenContour } from '../shape/flatten-contour.js';
import { locatePoint } from '../prepare/locate-point.js';
import type { PreparedContour } from '../prepare/prepare-contour.js';
import type { ForcedPair } from './anchored-pairs.js';

/** Tuning of the shared-run search, as fractions of the shapes' extent. */
const SAMPLE_STEP = 0.005; // spacing of the samples along the first contour
const ON_EDGE = 0.004; // a sample closer than this to the other contour lies on it
const MIN_RUN = 0.04; // shorter shared runs pin nothing (corners, tangencies)
const ANCHOR_SPACING = 0.12; // anchors along a run, at about this spacing
/** Flattening tolerance for the distance tests, as a fraction of the extent. */
const FLATNESS = 1e-3;

/** Cells of the uniform grid over the second contour's edges, per side (at most). */
const GRID = 32;

/** A pair of contours with shared runs, and the anchors pinning them. */
interface SharedRuns {
  readonly a: number;
  readonly b: number;
  /** Summed length of the shared runs (user units). */
  readonly length: number;
  /** Parameters pinned on each contour, in the order along `a`. */
  readonly anchors: Array<{ a: number; b: number }>;
}

/**
 * The pairs of contours (same depth and closedness) whose outlines share runs of at least
 * MIN_RUN × extent, at most one partner per contour (longest shared length first), each with
 * anchors along its shared runs: both ends of every run (inset by a sample or two) and points
 * between them at about ANCHOR_SPACING × extent. A pair whose anchors come in a different order
 * along the two contours (possible only when they cross each other) pins nothing.
 *
 * Returned as the forced pairs the pairing and the search take (`ForcedPair`, keyed by the
 * first shape's contour index), so a caller may merge them with the user's anchors.
 *
 * Cost: O(samples of a × edges of b near them) per candidate pair, through a uniform grid;
 * candidate pairs are those whose bounding boxes meet.
 */
export function sharedBoundaryPairs(A: readonly PreparedContour[], B: readonly PreparedContour[], extent: number): Map<number, ForcedPair> {
  const found: SharedRuns[] = [];
  if (!(extent > 0)) return new Map();
  const flat = (c: PreparedContour) => flattenContour(c.cubics, extent * FLATNESS).vertices;
  const fa = A.map(flat);
  const fb = B.map(flat);
  const gridB = fb.map((v) => edgeGrid(v));
  for (const a of A) {
    const samples = resample(fa[a.index], extent * SAMPLE_STEP);
    if (samples.length < 4) continue;
    for (const b of B) {
      if (a.depth !== b.depth || a.closed !== b.closed || !boxesMeet(a.bounds, b.bounds, extent * ON_EDGE)) continue;
      const runs = sharedRuns(samples, gridB[b.index], extent, a.closed);
      if (runs.length === 0) continue;
      const anchors = anchorsOf(runs, samples, a, b, extent);
      if (anchors.length === 0) continue;
      found.push({ a: a.index, b: b.index, length: runs.reduce((s, r) => s + r.length, 0), anchors });
    }
  }
  found.sort((x, y) => y.length - x.length || x.a - y.a || x.b - y.b);
  const out = new Map<number, ForcedPair>();
  const usedB = new Set<number>();
  for (const f of found) {
    if (out.has(f.a) || usedB.has(f.b)) continue;
    out.set(f.a, { b: f.b, anchors: f.anchors });
    usedB.add(f.b);
  }
  return out;
}

/**
 * The runs of centre line that two stroked shapes share (the stroke analogue of the common ink):
 * for each line of A, the runs of at least MIN_RUN × extent along which a line of B lies within
 * ON_EDGE × extent, as open polylines through the samples (every SAMPLE_STEP × extent) of A's
 * line. Stroked at the document's width they paint what both ends paint along those lines.
 * Runs of one line of A with several lines of B are listed once per B line; overlapping runs are
 * harmless (a stroke over a stroke paints the same).
 */
export function sharedLineRuns(A: readonly PreparedContour[], B: readonly PreparedContour[], extent: number): Array<Array<readonly [number, number]>> {
  const out: Array<Array<readonly [number, number]>> = [];
  if (!(extent > 0)) return out;
  const flat = (c: PreparedContour) => flattenContour(c.cubics, extent * FLATNESS).vertices;
  const gridB = B.map((b) => edgeGrid(flat(b)));
  for (const a of A) {
    const samples = resample(flat(a), extent * SAMPLE_STEP);
    if (samples.length < 4) continue;
    for (const b of B) {
      if (!boxesMeet(a.bounds, b.bounds, extent * ON_EDGE)) continue;
      for (const r of sharedRuns(samples, gridB[b.index], extent, a.closed)) {
        const pts: Array<readonly [number, number]> = [];
        for (let k = r.first; k <= r.last; k++) pts.push(samples[k % samples.length]);
        out.push(pts);
      }
    }
  }
  return out;
}

/**
 * Two stroked shapes' lines cut into pieces (the stroke analogue of the filled ink pieces,
 * docs/design.md §6.8): every line of each shape, sampled every SAMPLE_STEP × extent, is cut
 * where it stops or starts lying on a line of the other (within ON_EDGE × extent, runs of at
 * least MIN_RUN × extent). The runs A draws on B's lines are the shared pieces; what lies off
 * the other's lines is each shape's own. Neighbouring pieces share their end samples, so the
 * pieces stroked together paint the line. Null where nothing is shared or nothing is own.
 */
export function linePieces(
  A: readonly PreparedContour[], B: readonly PreparedContour[], extent: number,
): { shared: Array<Array<readonly [number, number]>>; ownA: Array<Array<readonly [number, number]>>; ownB: Array<Array<readonly [number, number]>> } | null {
  if (!(extent > 0)) return null;
  const flat = (c: PreparedContour) => flattenContour(c.cubics, extent * FLATNESS).vertices;
  const tol = extent * ON_EDGE;
  /** Each line of X cut into its runs on Y's lines and off them. */
  const cut = (X: readonly PreparedContour[], Y: readonly PreparedContour[]) => {
    const grids = Y.map((y) => ({ y, grid: edgeGrid(flat(y)) }));
    const on: Array<Array<readonly [number, number]>> = [], off: Array<Array<readonly [number, number]>> = [];
    for (const x of X) {
      const samples = resample(flat(x), extent * SAMPLE_STEP);
      // A closed line's samples end where they began (the seam sample again).
      if (x.closed && samples.length > 1) samples.push(samples[0]);
      const n = samples.length;
      if (n < 2) continue;
      const near = samples.map((p) => grids.some(({ y, grid }) => boxesMeet(x.bounds, y.bounds, tol) && nearestOnGrid(grid, p[0], p[1], tol) !== null));
      // Runs on the other's lines shorter than MIN_RUN (a crossing, a tangency) are off them.
      const minSamples = Math.ceil(MIN_RUN / SAMPLE_STEP);
      for (let i = 0; i < n;) {
        let j = i;
        while (j + 1 < n && near[j + 1] === near[i]) j++;
        if (near[i] && j - i < minSamples) for (let k = i; k <= j; k++) near[k] = false;
        i = j + 1;
      }
      if (near.every(Boolean)) { on.push(samples); continue; }
      if (!near.some(Boolean)) { off.push(samples); continue; }
      // A closed line is read from a change of state, so that no piece is cut by the seam.
      const start = x.closed ? near.findIndex((v, k) => k > 0 && v !== near[k - 1]) : 0;
      const order = x.closed ? [...samples.slice(start, n - 1), ...samples.slice(0, start + 1)] : samples;
      const state = x.closed ? [...near.slice(start, n - 1), ...near.slice(0, start + 1)] : near;
      for (let i = 0; i < order.length - 1;) {
        let j = i;
        while (j + 1 < order.length && state[j + 1] === state[i]) j++;
        // The piece runs to the first sample of the next one (pieces meet).
        const piece = order.slice(i, Math.min(order.length, j + 2));
        if (piece.length >= 2) (state[i] ? on : off).push(piece);
        i = j + 1;
      }
    }
    return { on, off };
  };
  const a = cut(A, B), b = cut(B, A);
  if (a.on.length === 0 || a.off.length + b.off.length === 0) return null;
  return { shared: a.on, ownA: a.off, ownB: b.off };
}

/**
 * The share of each shape's outline that lies on the other's (within ON_EDGE × extent, sampled
 * every SAMPLE_STEP × extent), [share of A's, share of B's]. Toggles drawn from one base share
 * most of their outlines (wifi-off → wifi, a bell and the bell with a badge); two silhouettes
 * that merely cover the same box (a cat and a dog) share little.
 */
export function sharedOutlineShares(A: readonly PreparedContour[], B: readonly PreparedContour[], extent: number): [number, number] {
  if (!(extent > 0)) return [0, 0];
  const flat = (c: PreparedContour) => flattenContour(c.cubics, extent * FLATNESS).vertices;
  const share = (X: readonly PreparedContour[], Y: readonly PreparedContour[]) => {
    const grids = Y.map((y) => ({ y, grid: edgeGrid(flat(y)) }));
    let on = 0, all = 0;
    for (const x of X) {
      for (const p of resample(flat(x), extent * SAMPLE_STEP)) {
        all++;
        if (grids.some(({ y, grid }) => boxesMeet(x.bounds, y.bounds, extent * ON_EDGE) && nearestOnGrid(grid, p[0], p[1], extent * ON_EDGE) !== null)) on++;
      }
    }
    return all > 0 ? on / all : 0;
  };
  return [share(A, B), share(B, A)];
}

interface Run {
  /** First and last sample index (last may pass the end on a closed contour: indices wrap). */
  readonly first: number;
  readonly last: number;
  readonly length: number;
  /** The nearest point of the other contour to each sample of the run. */
  readonly near: Array<readonly [number, number]>;
}

/** The runs of consecutive samples that lie on the other contour, at least MIN_RUN long. */
function sharedRuns(samples: Array<readonly [number, number]>, grid: EdgeGrid, extent: number, closed: boolean): Run[] {
  const n = samples.length;
  const tol = extent * ON_EDGE;
  const near = samples.map((p) => nearestOnGrid(grid, p[0], p[1], tol));
  const on = near.map((q) => q !== null);
  const step = extent * SAMPLE_STEP;
  const runs: Run[] = [];
  if (on.every(Boolean)) {
    return [{ first: 0, last: n - 1, length: (n - 1) * step, near: near as Array<readonly [number, number]> }];
  }
  // On a closed contour start after a sample that is off, so no run is cut by the seam.
  const start = closed ? on.findIndex((x) => !x) + 1 : 0;
  let k = 0;
  while (k < n) {
    const idx = (start + k) % n;
    if (!on[idx] || (!closed && start + k >= n)) {
      k++;
      continue;
    }
    let e = k;
    while (e + 1 < n && on[(start + e + 1) % n] && (closed || start + e + 1 < n)) e++;
    const length = (e - k) * step;
    if (length >= extent * MIN_RUN) {
      const pts: Array<readonly [number, number]> = [];
      for (let q = k; q <= e; q++) pts.push(near[(start + q) % n]!);
      runs.push({ first: start + k, last: start + e, length, near: pts });
    }
    k = e + 1;
  }
  return runs;
}

/** Anchors along the runs: parameters on both contours, checked to come in the same order. */
function anchorsOf(runs: Run[], samples: Array<readonly [number, number]>, a: PreparedContour, b: PreparedContour, extent: number) {
  const n = samples.length;
  const picks: Array<{ a: number; b: number }> = [];
  for (const r of runs) {
    const span = r.last - r.first;
    const inset = Math.min(2, Math.floor(span / 4));
    const m = Math.max(1, Math.round(r.length / (extent * ANCHOR_SPACING)));
    for (let q = 0; q <= m; q++) {
      const off = Math.round(inset + ((span - 2 * inset) * q) / m);
      const s = samples[(r.first + off) % n];
      const t = r.near[off];
      picks.push({ a: locatePoint([a], s[0], s[1]).u, b: locatePoint([b], t[0], t[1]).u });
    }
  }
  // Distinct parameters on both sides, in order along a; along b they must not go back more
  // than once (once for a closed contour's wrap-around, never for an open one).
  const uniq = dedupe(picks.sort((x, y) => x.a - y.a));
  if (new Set(uniq.map((p) => p.b)).size !== uniq.length) return [];
  let descents = 0;
  for (let i = 1; i < uniq.length; i++) if (uniq[i].b < uniq[i - 1].b) descents++;
  if (a.closed && uniq.length > 1 && uniq[0].b < uniq[uniq.length - 1].b) descents++;
  return descents <= (a.closed ? 1 : 0) ? uniq : [];
}

function dedupe(p: Array<{ a: number; b: number }>) {
  const out: Array<{ a: number; b: number }> = [];
  for (const x of p) if (out.length === 0 || x.a !== out[out.length - 1].a) out.push(x);
  return out;
}

/** Points every `step` along a polyline (its vertices interleaved x,y), the start included. */
function resample(v: readonly number[], step: number): Array<readonly [number, number]> {
  const out: Array<readonly [number, number]> = [];
  if (v.length < 2) return out;
  out.push([v[0], v[1]]);
  let carry = 0;
  for (let i = 2; i + 1 < v.length; i += 2) {
    const x0 = v[i - 2], y0 = v[i - 1], x1 = v[i], y1 = v[i + 1];
    const len = Math.hypot(x1 - x0, y1 - y0);
    let s = step - carry;
    while (s <= len) {
      out.push([x0 + ((x1 - x0) * s) / len, y0 + ((y1 - y0) * s) / len]);
      s += step;
    }
    carry = len - (s - step);
  }
  return out;
}

function boxesMeet(p: { minX: number; minY: number; maxX: number; maxY: number }, q: typeof p, pad: number): boolean {
  return p.minX <= q.maxX + pad && q.minX <= p.maxX + pad && p.minY <= q.maxY + pad && q.minY <= p.maxY + pad;
}

/** A polyline's edges bucketed by a uniform grid over their bounding box. */
interface EdgeGrid {
  readonly v: readonly number[];
  readonly x0: number;
  readonly y0: number;
  readonly cell: number;
  readonly cols: number;
  readonly rows: number;
  readonly cells: number[][];
}

function edgeGrid(v: readonly number[]): EdgeGrid {
  let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
  for (let i = 0; i + 1 < v.length; i += 2) {
    minX = Math.min(minX, v[i]);
    maxX = Math.max(maxX, v[i]);
    minY = Math.min(minY, v[i + 1]);
    maxY = Math.max(maxY, v[i + 1]);
  }
  const cell = Math.max(maxX - minX, maxY - minY, 1e-300) / GRID;
  const cols = Math.max(1, Math.ceil((maxX - minX) / cell) + 1);
  const rows = Math.max(1, Math.ceil((maxY - minY) / cell) + 1);
  const cells: number[][] = Array.from({ length: cols * rows }, () => []);
  for (let i = 2; i + 1 < v.length; i += 2) {
    const c0 = Math.floor((Math.min(v[i - 2], v[i]) - minX) / cell), c1 = Math.floor((Math.max(v[i - 2], v[i]) - minX) / cell);
    const r0 = Math.floor((Math.min(v[i - 1], v[i + 1]) - minY) / cell), r1 = Math.floor((Math.max(v[i - 1], v[i + 1]) - minY) / cell);
    for (let r = Math.max(0, r0); r <= Math.min(rows - 1, r1); r++) for (let c = Math.max(0, c0); c <= Math.min(cols - 1, c1); c++) cells[r * cols + c].push(i);
  }
  return { v, x0: minX, y0: minY, cell, cols, rows, cells };
}

/** The nearest point of the grid's polyline to (x, y) if it is within `tol`, else null. */
function nearestOnGrid(g: EdgeGrid, x: number, y: number, tol: number): readonly [number, number] | null {
  const c0 = Math.floor((x - tol - g.x0) / g.cell), c1 = Math.floor((x + tol - g.x0) / g.cell);
  const r0 = Math.floor((y - tol - g.y0) / g.cell), r1 = Math.floor((y + tol - g.y0) / g.cell);
  let best = tol * tol;
  let out: readonly [number, number] | null = null;
  const v = g.v;
  for (let r = Math.max(0, r0); r <= Math.min(g.rows - 1, r1); r++) {
    for (let c = Math.max(0, c0); c <= Math.min(g.cols - 1, c1); c++) {
      for (const i of g.cells[r * g.cols + c]) {
        const ax = v[i - 2], ay = v[i - 1], dx = v[i] - ax, dy = v[i + 1] - ay;
        const l2 = dx * dx + dy * dy;
        const t = l2 > 0 ? Math.max(0, Math.min(1, ((x - ax) * dx + (y - ay) * dy) / l2)) : 0;
        const px = ax + t * dx, py = ay + t * dy;
        const d2 = (x - px) ** 2 + (y - py) ** 2;
        if (d2 <= best) {
          best = d2;
          out = [px, py];
        }
      }
    }
  }
  return out;
}
