// Line weight as a viewer reads it: the width of the bands the ink is drawn with, measured
// across them, so that a band's ends, its length and the cuts between pieces do not count
// (docs/design.md §9.2).

import type { InkLattice, InkSpans } from './ink-raster.js';

/**
 * The line weight of a painted set: the mean over its ink of the local thickness τ(x), after
 * Hildebrand & Rüegsegger's model-independent thickness (1997, "A new method for the
 * model-independent assessment of thickness in three-dimensional images", J. Microscopy 185:
 * τ(x) is the diameter of the largest inscribed disc that contains x, and the mean thickness
 * is τ's mean over the volume). Here a cell takes the diameter of the inscribed disc at the
 * point of the medial axis it climbs to along the distance to the boundary, which is the same
 * on bands and discs and keeps a rectangle's corners at its width. So:
 * - a w × L bar, an annulus of width w, a plus or a ring reads w, however short it is and
 *   however many pieces it is cut into (2·area/perimeter reads w·L/(L + w) for the bar: a short
 *   piece reads as thin);
 * - a disc of diameter D, a D × D square read D: a band that swells into a blob moves the mean
 *   by the blob's share of the ink times how much thicker it is;
 * - ink drawn as a hairline counts in proportion to its (small) area.
 *
 * Computed on the lattice's rows, in square cells of `step` lattice spacings: the cells whose
 * centres the spans paint; the exact Euclidean distance d of each to the nearest unpainted cell
 * (Felzenszwalb & Huttenlocher 2012, "Distance transforms of sampled functions", Theory of
 * Computing 8); each cell climbs to its deepest neighbour while one is deeper, and a cell with
 * none (on the medial axis) has thickness 2d − ½ cell (a band k cells wide: k + ½ when k is odd,
 * k − ½ when even, so half a cell either way).
 *
 * Cost: O(cells of the painted box); a 2-unit line of a 24-unit icon is about 21 cells wide at
 * step 2 of a 512-line lattice, about 2 ms a frame (bench/ink.bench.ts).
 *
 * @param spans - the painted set
 * @param lattice - its lattice
 * @param step - cell size in lattice spacings (an integer ≥ 1): rows step apart are read
 * @param spread - where given, receives the 10th and 90th percentiles of the thickness over the
 *   painted cells (user units; 0 when none is painted): how far the ink is from one width
 * @returns the weight in user units, 0 when no cell centre is painted
 */
export function lineWeight(spans: InkSpans, lattice: InkLattice, step: number, spread?: ThicknessSpread): number {
  const { h, ox } = lattice;
  const s = h * step;
  if (spread) spread.p10 = spread.p90 = 0;
  // The painted columns' range, over the rows read.
  let minX = Infinity, maxX = -Infinity;
  for (let i = 0; i < spans.rows; i += step) {
    const k0 = spans.offsets[i], k1 = spans.offsets[i + 1];
    if (k1 > k0) {
      if (spans.xs[2 * k0] < minX) minX = spans.xs[2 * k0];
      if (spans.xs[2 * k1 - 1] > maxX) maxX = spans.xs[2 * k1 - 1];
    }
  }
  if (!(maxX > minX)) return 0;
  // Columns c0 … c0 + W − 1 (centres ox + (c + ½)·s), one unpainted cell of margin each side.
  const c0 = Math.floor((minX - ox) / s) - 1;
  const W = Math.ceil((maxX - ox) / s) - c0 + 2;
  const H = Math.ceil(spans.rows / step) + 2;
  const size = W * H;
  const buf = scratch(size);
  /** Cells whose centre lies in [a, b) on lattice column units. */
  const first = (a: number) => Math.max(0, Math.ceil((a - ox) / s - 0.5) - c0);
  const end = (b: number) => Math.min(W, Math.ceil((b - ox) / s - 0.5) - c0);
  // The painted cells as runs per row (a row's intervals are disjoint, so no cell is listed
  // twice; intervals whose cells touch make one run), rows 1 … H − 2 (the margins stay unpainted).
  let count = 0;
  for (let i = 0; i < spans.rows; i += step) count += spans.offsets[i + 1] - spans.offsets[i];
  if (buf.runs.length < 2 * count) buf.runs = new Int32Array(2 * count);
  if (buf.rowRuns.length < H + 1) buf.rowRuns = new Int32Array(H + 1);
  const runs = buf.runs, rowRuns = buf.rowRuns;
  let r = 0, n = 0;
  rowRuns[0] = rowRuns[1] = 0;
  for (let i = 0, y = 1; i < spans.rows; i += step, y++) {
    for (let k = spans.offsets[i]; k < spans.offsets[i + 1]; k++) {
      const a = first(spans.xs[2 * k]), b = end(spans.xs[2 * k + 1]);
      if (b <= a) continue;
      n += b - a;
      if (r > 2 * rowRuns[y] && runs[r - 1] === a) runs[r - 1] = b;
      else {
        runs[r++] = a;
        runs[r++] = b;
      }
    }
    rowRuns[y + 1] = r / 2;
  }
  for (let y = Math.ceil(spans.rows / step) + 2; y <= H; y++) rowRuns[y] = r / 2;
  if (n === 0) return 0;
  const d2 = squaredDistances(runs, rowRuns, W, H, buf.g);
  // Cells per thickness (in cells: one value per depth of the ridges the cells climb to).
  const byThickness = spread ? new Map<number, number>() : null;
  let runT = NaN, runN = 0;
  // Each cell climbs the distance to the medial axis: it takes the thickness of its deepest
  // neighbour when that one lies deeper (the first such in a fixed order), and a ridge cell
  // (no deeper neighbour) twice its inscribed radius. The climb strictly deepens, so it ends;
  // every cell on a path takes the thickness found at its end.
  const tau = buf.tau;
  tau.fill(0, 0, size);
  const path = n <= buf.path.length ? buf.path : (buf.path = new Int32Array(n));
  let sum = 0;
  for (let y = 1; y < H - 1; y++) {
    for (let j = rowRuns[y]; j < rowRuns[y + 1]; j++) {
      for (let cell = y * W + runs[2 * j], last = y * W + runs[2 * j + 1]; cell < last; cell++) {
        let p = cell, len = 0;
        while (tau[p] === 0) {
          path[len++] = p;
          const q = deeper(d2, p, W);
          if (q === p) {
            tau[p] = 2 * Math.sqrt(d2[p]) - 0.5;
            break;
          }
          p = q;
        }
        const t = tau[p];
        for (let k = 0; k < len; k++) tau[path[k]] = t;
        sum += t;
        if (byThickness) {
          // Neighbouring cells mostly share a thickness: counted in runs, put in the map at a change.
          if (t === runT) runN++;
          else {
            if (runN > 0) byThickness.set(runT, (byThickness.get(runT) ?? 0) + runN);
            runT = t;
            runN = 1;
          }
        }
      }
    }
  }
  if (byThickness && runN > 0) byThickness.set(runT, (byThickness.get(runT) ?? 0) + runN);
  if (spread && byThickness) {
    // The percentiles by the cells' cumulative count over the thicknesses, thinnest first.
    const values = [...byThickness.keys()].sort((a, b) => a - b);
    let seen = 0, p10 = -1, p90 = -1;
    for (const v of values) {
      seen += byThickness.get(v)!;
      if (p10 < 0 && seen >= 0.1 * n) p10 = v;
      if (p90 < 0 && seen >= 0.9 * n) p90 = v;
    }
    spread.p10 = p10 * s;
    spread.p90 = p90 * s;
  }
  return (sum / n) * s;
}

/** The 10th and 90th percentiles of a painted set's thickness over its cells (lineWeight's `spread`). */
export interface ThicknessSpread {
  p10: number;
  p90: number;
}

/** Buffers reused from call to call (a judgement measures 20 frames of one size). */
let buffers = { g: new Int32Array(0), tau: new Float32Array(0), runs: new Int32Array(0), rowRuns: new Int32Array(0), path: new Int32Array(0) };
let rows = { f: new Float64Array(0), d: new Float64Array(0), z: new Float64Array(0), v: new Int32Array(0) };

/** The cell buffers, at least `size` long (contents undefined). */
function scratch(size: number): typeof buffers {
  if (buffers.g.length < size) buffers = { ...buffers, g: new Int32Array(size), tau: new Float32Array(size) };
  return buffers;
}

/** The envelope's buffers, for rows of at least n cells. */
function rowScratch(n: number): typeof rows {
  if (rows.f.length < n) rows = { f: new Float64Array(n), d: new Float64Array(n), z: new Float64Array(n + 1), v: new Int32Array(n) };
  return rows;
}

/** The deepest of p's eight neighbours if it is deeper than p (the first in reading order on a tie), else p. */
function deeper(d2: Int32Array, p: number, W: number): number {
  let best = p, deepest = d2[p], q: number;
  q = p - W - 1; if (d2[q] > deepest) { deepest = d2[q]; best = q; }
  q = p - W; if (d2[q] > deepest) { deepest = d2[q]; best = q; }
  q = p - W + 1; if (d2[q] > deepest) { deepest = d2[q]; best = q; }
  q = p - 1; if (d2[q] > deepest) { deepest = d2[q]; best = q; }
  q = p + 1; if (d2[q] > deepest) { deepest = d2[q]; best = q; }
  q = p + W - 1; if (d2[q] > deepest) { deepest = d2[q]; best = q; }
  q = p + W; if (d2[q] > deepest) { deepest = d2[q]; best = q; }
  q = p + W + 1; if (d2[q] > deepest) best = q;
  return best;
}

/**
 * Squared Euclidean distance (in cells) from every cell to the nearest unpainted cell (0 for
 * unpainted cells): the separable exact transform, columns then rows, visiting only the painted
 * runs (row y's runs are pairs rowRuns[y] … rowRuns[y + 1] − 1 of `runs`, each [first, end)
 * columns, no two touching). Along a column the distance is the nearer of the unpainted cells
 * above and below (two sweeps); along a row, the lower envelope of parabolas is taken over each
 * painted run and the unpainted cell at either end of it (any cell farther out is no nearer
 * than those), or, over a run of at most SHORT_RUN cells, the same minimum by direct search.
 */
function squaredDistances(runs: Int32Array, rowRuns: Int32Array, W: number, H: number, g: Int32Array): Int32Array {
  g.fill(0, 0, W * H);
  // Cells to the nearest unpainted cell above (a sweep down; unpainted cells stay 0), then below (a sweep up).
  for (let y = 1; y < H - 1; y++) {
    for (let j = rowRuns[y]; j < rowRuns[y + 1]; j++) {
      for (let p = y * W + runs[2 * j], last = y * W + runs[2 * j + 1]; p < last; p++) g[p] = g[p - W] + 1;
    }
  }
  for (let y = H - 2; y >= 1; y--) {
    for (let j = rowRuns[y]; j < rowRuns[y + 1]; j++) {
      for (let p = y * W + runs[2 * j], last = y * W + runs[2 * j + 1]; p < last; p++) {
        const below = g[p + W] + 1;
        if (below < g[p]) g[p] = below;
      }
    }
  }
  const { f, d, z, v } = rowScratch(W + 2);
  for (let y = 1; y < H - 1; y++) {
    for (let j = rowRuns[y]; j < rowRuns[y + 1]; j++) {
      const xs = y * W + runs[2 * j], x = y * W + runs[2 * j + 1];
      if (x - xs <= SHORT_RUN) {
        shortRun(g, xs, x - xs, f);
        continue;
      }
      // f over xs − 1 … x: zero at both unpainted ends.
      const m = x - xs + 2;
      f[0] = 0;
      for (let k = xs; k < x; k++) f[k - xs + 1] = g[k] * g[k];
      f[m - 1] = 0;
      envelope(f, m, d, v, z);
      for (let k = xs; k < x; k++) g[k] = d[k - xs + 1];
    }
  }
  return g;
}

/** Runs at most this long take the row pass by direct search (shortRun), longer ones by the lower envelope. */
const SHORT_RUN = 32;

/**
 * The row pass over one short run, g[xs] … g[xs + m − 1] (column distances in, squared distances
 * out), by direct search: a cell's squared distance is at most its own column distance squared
 * and its squared distance to either unpainted end of the run, and a cell o columns away can
 * only be nearer if o² is below the best found so far, so the search stops there. The same
 * integers as the envelope (both are the exact minimum), in O(m · min(m, depth)) steps without
 * divisions: the lines of an icon or a glyph are a few cells deep.
 */
function shortRun(g: Int32Array, xs: number, m: number, f: Float64Array): void {
  for (let k = 0; k < m; k++) f[k] = g[xs + k] * g[xs + k];
  for (let k = 0; k < m; k++) {
    let best = f[k];
    const l = (k + 1) * (k + 1), r = (m - k) * (m - k);
    if (l < best) best = l;
    if (r < best) best = r;
    for (let o = 1, oo = 1; oo < best; o++, oo = o * o) {
      if (k >= o && oo + f[k - o] < best) best = oo + f[k - o];
      if (k + o < m && oo + f[k + o] < best) best = oo + f[k + o];
    }
    g[xs + k] = best;
  }
}

/** d[q] = min over p of (q − p)² + f[p], for q < n (Felzenszwalb & Huttenlocher's algorithm). */
function envelope(f: Float64Array, n: number, d: Float64Array, v: Int32Array, z: Float64Array): void {
  // The parabola rooted at q is (x − q)² + f[q]; two of them meet at ((f[q] + q²) − (f[p] + p²)) / 2(q − p).
  // d holds f[p] + p² of each parabola kept (at the same index as v) until the second loop.
  let k = 0;
  v[0] = 0;
  d[0] = f[0];
  z[0] = -Infinity;
  z[1] = Infinity;
  for (let q = 1; q < n; q++) {
    const fq = f[q] + q * q;
    let sx = (fq - d[k]) / (2 * (q - v[k]));
    while (sx <= z[k]) {
      k--;
      sx = (fq - d[k]) / (2 * (q - v[k]));
    }
    k++;
    v[k] = q;
    d[k] = fq;
    z[k] = sx;
    z[k + 1] = Infinity;
  }
  k = 0;
  for (let q = 0; q < n; q++) {
    while (z[k + 1] < q) k++;
    const dq = q - v[k];
    d[q] = dq * dq + f[v[k]];
  }
}
