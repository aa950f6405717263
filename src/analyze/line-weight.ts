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
 * @returns the weight in user units, 0 when no cell centre is painted
 */
export function lineWeight(spans: InkSpans, lattice: InkLattice, step: number): number {
  const { h, ox } = lattice;
  const s = h * step;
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
  const painted = buf.painted;
  painted.fill(0, 0, size);
  /** Cells whose centre lies in [a, b) on lattice column units. */
  const first = (a: number) => Math.max(0, Math.ceil((a - ox) / s - 0.5) - c0);
  const end = (b: number) => Math.min(W, Math.ceil((b - ox) / s - 0.5) - c0);
  let count = 0;
  for (let i = 0; i < spans.rows; i += step) {
    for (let k = spans.offsets[i]; k < spans.offsets[i + 1]; k++) count += Math.max(0, end(spans.xs[2 * k + 1]) - first(spans.xs[2 * k]));
  }
  const cells = count <= buf.cells.length ? buf.cells : (buf.cells = new Int32Array(count));
  let n = 0;
  for (let i = 0, y = 1; i < spans.rows; i += step, y++) {
    // A row's intervals are disjoint, so no cell is listed twice.
    for (let k = spans.offsets[i]; k < spans.offsets[i + 1]; k++) {
      const cb = end(spans.xs[2 * k + 1]);
      for (let c = first(spans.xs[2 * k]); c < cb; c++) {
        painted[y * W + c] = 1;
        cells[n++] = y * W + c;
      }
    }
  }
  if (n === 0) return 0;
  const d2 = squaredDistances(painted, W, H, buf.g);
  // Each cell climbs the distance to the medial axis: it takes the thickness of its deepest
  // neighbour when that one lies deeper (the first such in a fixed order), and a ridge cell
  // (no deeper neighbour) twice its inscribed radius. The climb strictly deepens, so it ends;
  // every cell on a path takes the thickness found at its end.
  const tau = buf.tau;
  tau.fill(0, 0, size);
  const path = n <= buf.path.length ? buf.path : (buf.path = new Int32Array(n));
  let sum = 0;
  for (let i = 0; i < n; i++) {
    let p = cells[i], len = 0;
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
  }
  return (sum / n) * s;
}

/** Buffers reused from call to call (a judgement measures 20 frames of one size). */
let buffers = { painted: new Uint8Array(0), g: new Int32Array(0), tau: new Float32Array(0), cells: new Int32Array(0), path: new Int32Array(0) };
let rows = { f: new Float64Array(0), d: new Float64Array(0), z: new Float64Array(0), v: new Int32Array(0) };

/** The cell buffers, at least `size` long (contents undefined). */
function scratch(size: number): typeof buffers {
  if (buffers.painted.length < size) {
    buffers = { painted: new Uint8Array(size), g: new Int32Array(size), tau: new Float32Array(size), cells: buffers.cells, path: buffers.path };
  }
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
 * unpainted cells): the separable exact transform, columns then rows. Along a column the
 * distance is the nearer of the unpainted cells above and below (two sweeps); along a row, the lower envelope of
 * parabolas is taken over each painted run and the unpainted cell at either end of it (any
 * cell farther out is no nearer than those).
 */
function squaredDistances(painted: Uint8Array, W: number, H: number, g: Int32Array): Int32Array {
  g.fill(0, 0, W * H);
  // Cells to the nearest unpainted cell above (a sweep down), then below (a sweep up), row by row.
  for (let y = 1; y < H; y++) {
    const row = y * W;
    for (let x = 0; x < W; x++) if (painted[row + x]) g[row + x] = g[row - W + x] + 1;
  }
  for (let y = H - 2; y >= 0; y--) {
    const row = y * W;
    for (let x = 0; x < W; x++) {
      if (!painted[row + x]) continue;
      const below = g[row + W + x] + 1;
      if (below < g[row + x]) g[row + x] = below;
    }
  }
  for (let p = 0; p < W * H; p++) g[p] *= g[p];
  const n = W + 2;
  const { f, d, z, v } = rowScratch(n);
  for (let y = 0; y < H; y++) {
    const row = y * W;
    let x = 0;
    while (x < W) {
      if (!painted[row + x]) { x++; continue; }
      const xs = x;
      while (x < W && painted[row + x]) x++;
      // f over xs − 1 … x: zero at both unpainted ends.
      const m = x - xs + 2;
      f[0] = 0;
      for (let k = xs; k < x; k++) f[k - xs + 1] = g[row + k];
      f[m - 1] = 0;
      envelope(f, m, d, v, z);
      for (let k = xs; k < x; k++) g[row + k] = d[k - xs + 1];
    }
  }
  return g;
}

/** d[q] = min over p of (q − p)² + f[p], for q < n (Felzenszwalb & Huttenlocher's algorithm). */
function envelope(f: Float64Array, n: number, d: Float64Array, v: Int32Array, z: Float64Array): void {
  let k = 0;
  v[0] = 0;
  z[0] = -Infinity;
  z[1] = Infinity;
  for (let q = 1; q < n; q++) {
    let sx = ((f[q] + q * q) - (f[v[k]] + v[k] * v[k])) / (2 * q - 2 * v[k]);
    while (sx <= z[k]) {
      k--;
      sx = ((f[q] + q * q) - (f[v[k]] + v[k] * v[k])) / (2 * q - 2 * v[k]);
    }
    k++;
    v[k] = q;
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
