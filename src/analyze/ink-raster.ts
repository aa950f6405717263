// Ink on a scanline lattice: which parts of the plane a set of contours paints under a fill rule,
// as exact painted intervals on horizontal lines through the cell centres (docs/design.md §9.2).
// Reference: the classic even-odd / non-zero winding scanline fill (Foley, van Dam, Feiner &
// Hughes, Computer Graphics, 2nd ed., §3.6, "Filling polygons"), here kept as exact x intervals
// per row instead of cells; boundary length by a two-direction Cauchy–Crofton count.

import { flattenContour } from '../shape/flatten-contour.js';
import type { Polyline } from '../shape/polyline.js';
import type { CubicContour } from '../shape/types.js';

/** The fill rules the ink is judged under. */
export type InkFillRule = 'nonzero' | 'evenodd';

/**
 * Directed edges in one flat array, 4 numbers each (x0, y0, x1, y1), with their box. A closed
 * ring of edges winds +1 around the points it encircles counter-clockwise (y-up axes).
 */
export interface InkEdges {
  readonly count: number;
  readonly xy: readonly number[];
  readonly minX: number;
  readonly minY: number;
  readonly maxX: number;
  readonly maxY: number;
}

/**
 * The lattice every scan of one judgement uses: row r is the horizontal line y = oy + (r + ½)·h,
 * column c the vertical line x = ox + (c + ½)·h.
 */
export interface InkLattice {
  readonly ox: number;
  readonly oy: number;
  readonly h: number;
}

/**
 * The painted set on rows r0 … r0 + rows − 1: row r's painted intervals are
 * xs[2k], xs[2k + 1] for k = offsets[r − r0] … offsets[r − r0 + 1] − 1, sorted and disjoint.
 */
export interface InkSpans {
  readonly r0: number;
  readonly rows: number;
  readonly offsets: Int32Array;
  readonly xs: Float64Array;
  /** Σ interval lengths × h: the painted area, by the midpoint rule in y and exactly in x. */
  readonly area: number;
  /** The horizontal scan's share of the painted boundary's length (see {@link scanEdges}). */
  readonly boundary: number;
}

/** An empty edge set. */
function edgeBuilder() {
  const xy: number[] = [];
  let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
  return {
    add(x0: number, y0: number, x1: number, y1: number): void {
      if (x0 === x1 && y0 === y1) return;
      xy.push(x0, y0, x1, y1);
      if (x0 < minX) minX = x0;
      if (x0 > maxX) maxX = x0;
      if (y0 < minY) minY = y0;
      if (y0 > maxY) maxY = y0;
      if (x1 < minX) minX = x1;
      if (x1 > maxX) maxX = x1;
      if (y1 < minY) minY = y1;
      if (y1 > maxY) maxY = y1;
    },
    done(): InkEdges {
      return { count: xy.length / 4, xy, minX, minY, maxX, maxY };
    },
  };
}

/**
 * The filled edges of polylines: every polyline closed (a renderer fills every subpath as if it
 * were closed, SVG 2 §9.3), repeated vertices skipped. Cost: O(vertices).
 *
 * @param polylines - the polylines; not modified
 * @returns a new edge set
 */
export function fillEdges(polylines: readonly Polyline[]): InkEdges {
  const b = edgeBuilder();
  for (const p of polylines) {
    const v = p.vertices;
    const n = v.length >> 1;
    if (n < 2) continue;
    for (let i = 0; i < n; i++) {
      const j = i + 1 === n ? 0 : i + 1;
      b.add(v[2 * i], v[2 * i + 1], v[2 * j], v[2 * j + 1]);
    }
  }
  return b.done();
}

/** Sides of the polygons that stand in for the discs of round caps and joins. */
const DISC_SIDES = 16;
/** Radius factor giving the regular DISC_SIDES-gon the area of the disc it stands for. */
const DISC_SCALE = Math.sqrt((2 * Math.PI) / (DISC_SIDES * Math.sin((2 * Math.PI) / DISC_SIDES)));

/** How a stroke's ends and corners are painted (SVG's stroke-linecap and stroke-linejoin). */
export interface InkStroke {
  readonly cap: 'butt' | 'round' | 'square';
  readonly join: 'miter' | 'round' | 'bevel';
}

/**
 * The edges of the area a stroke of half width r paints along centre lines, as a union of
 * counter-clockwise pieces (so the non-zero fill of them is their union): one rectangle per
 * centre edge, a disc (a 16-gon of the same area) at every corner for round joins or a bevel
 * triangle for bevel and miter joins (a miter's spike is left out), and at the ends of open
 * lines a disc (round caps), a half-square extension (square caps) or nothing (butt).
 * A closed line's first vertex is a corner. A line of no length paints a dot for round and
 * square caps, as renderers do. Cost: O(vertices · DISC_SIDES).
 *
 * @param polylines - the centre lines; not modified
 * @param r - half the stroke width, ≥ 0 (0 paints nothing)
 * @param stroke - caps and joins
 * @param miters - paint miter joins with their spikes (within SVG's miter limit 4) instead of as bevels
 * @returns a new edge set
 */
export function strokeEdges(polylines: readonly Polyline[], r: number, stroke: InkStroke, miters = false): InkEdges {
  const b = edgeBuilder();
  if (!(r > 0)) return b.done();
  const polygon = (pts: readonly number[]) => {
    // Counter-clockwise (positive area) whatever order the points came in.
    let a = 0;
    const n = pts.length >> 1;
    for (let i = 0; i < n; i++) {
      const j = (i + 1) % n;
      a += pts[2 * i] * pts[2 * j + 1] - pts[2 * j] * pts[2 * i + 1];
    }
    for (let i = 0; i < n; i++) {
      const j = (i + 1) % n;
      if (a >= 0) b.add(pts[2 * i], pts[2 * i + 1], pts[2 * j], pts[2 * j + 1]);
      else b.add(pts[2 * j], pts[2 * j + 1], pts[2 * i], pts[2 * i + 1]);
    }
  };
  const disc = (x: number, y: number) => {
    const pts: number[] = [];
    const R = r * DISC_SCALE;
    for (let k = 0; k < DISC_SIDES; k++) {
      const a = (2 * Math.PI * k) / DISC_SIDES;
      pts.push(x + R * Math.cos(a), y + R * Math.sin(a));
    }
    polygon(pts);
  };
  for (const p of polylines) {
    // Distinct consecutive vertices; a closed line's repeated first vertex dropped.
    const v: number[] = [];
    const src = p.vertices;
    for (let i = 0; i + 1 < src.length; i += 2) {
      const n = v.length;
      if (n >= 2 && v[n - 2] === src[i] && v[n - 1] === src[i + 1]) continue;
      v.push(src[i], src[i + 1]);
    }
    if (p.closed && v.length >= 4 && v[0] === v[v.length - 2] && v[1] === v[v.length - 1]) v.length -= 2;
    const n = v.length >> 1;
    if (n === 0) continue;
    if (n === 1) {
      if (stroke.cap === 'round') disc(v[0], v[1]);
      else if (stroke.cap === 'square') polygon([v[0] - r, v[1] - r, v[0] + r, v[1] - r, v[0] + r, v[1] + r, v[0] - r, v[1] + r]);
      continue;
    }
    const closed = p.closed && n >= 3;
    const edges = closed ? n : n - 1;
    for (let i = 0; i < edges; i++) {
      const j = (i + 1) % n;
      let ax = v[2 * i], ay = v[2 * i + 1], bx = v[2 * j], by = v[2 * j + 1];
      const len = Math.hypot(bx - ax, by - ay);
      const ux = (bx - ax) / len, uy = (by - ay) / len;
      if (!closed && stroke.cap === 'square') {
        if (i === 0) { ax -= ux * r; ay -= uy * r; }
        if (i === edges - 1) { bx += ux * r; by += uy * r; }
      }
      const nx = -uy * r, ny = ux * r;
      polygon([ax + nx, ay + ny, ax - nx, ay - ny, bx - nx, by - ny, bx + nx, by + ny]);
    }
    for (let i = 0; i < n; i++) {
      const end = !closed && (i === 0 || i === n - 1);
      if (end) {
        if (stroke.cap === 'round') disc(v[2 * i], v[2 * i + 1]);
        continue;
      }
      if (stroke.join === 'round') {
        disc(v[2 * i], v[2 * i + 1]);
        continue;
      }
      // Bevel: the triangle between the two edges' outer corners and the vertex.
      const k = (i + n - 1) % n, j = (i + 1) % n;
      const x = v[2 * i], y = v[2 * i + 1];
      const l0 = Math.hypot(x - v[2 * k], y - v[2 * k + 1]), l1 = Math.hypot(v[2 * j] - x, v[2 * j + 1] - y);
      const n0x = -(y - v[2 * k + 1]) / l0 * r, n0y = (x - v[2 * k]) / l0 * r;
      const n1x = -(v[2 * j + 1] - y) / l1 * r, n1y = (v[2 * j] - x) / l1 * r;
      // With `miters`, a miter join within SVG's default limit (4) paints its spike: the kite
      // from the vertex through both outer corners to where the offset edges meet.
      const cos = (n0x * n1x + n0y * n1y) / (r * r);
      const limit = miters && stroke.join === 'miter' && 2 / (1 + cos) <= 16;
      for (const side of [1, -1]) {
        const ax = x + side * n0x, ay = y + side * n0y, bx = x + side * n1x, by = y + side * n1y;
        if (limit && cos < 1 - 1e-12) {
          const mx = (n0x + n1x) / 2, my = (n0y + n1y) / 2;
          const f = (r * r) / (mx * mx + my * my);
          polygon([x, y, ax, ay, x + side * mx * f, y + side * my * f, bx, by]);
        } else polygon([x, y, ax, ay, bx, by]);
      }
    }
  }
  return b.done();
}

/**
 * Flattens contours for the ink scan.
 *
 * @param contours - the contours; not modified
 * @param tolerance - flattening tolerance, user units, > 0
 * @returns one polyline per contour (empty for a contour of fewer than 2 points)
 */
export function inkPolylines(contours: readonly CubicContour[], tolerance: number): Polyline[] {
  return contours.map((c) => (c.points.length >= 2 ? flattenContour(c, tolerance) : { closed: c.closed, vertices: [] }));
}

/**
 * Scans edges along the rows r0 … r1 − 1 of a lattice (or, with `vertical`, along its columns,
 * x and y swapped) and fills them under a fill rule.
 *
 * An edge crosses line ℓ when ℓ lies in [min, max) of its ends' ordinates (half-open, so a
 * shared vertex is counted once and horizontal edges never). On each line the crossings are
 * sorted; the winding number changes by ±1 at each (crossings within `eps` of each other are one
 * change, so coincident edges of two contours cancel exactly), and the line is painted where the
 * rule says so. Where painting changes, the crossing is a boundary point and adds
 * h · len / (|Δx| + |Δy|) of its edge to `boundary`: summed over the rows and the columns, an
 * edge of the painted boundary is counted (|Δy| + |Δx|)/h times on average, so the two scans
 * together measure its length without bias (a Cauchy–Crofton count in two directions, weighted
 * per edge so that it is exact on average for every slope, not only on average over slopes).
 *
 * Cost: O(edges + crossings · log(crossings per line)).
 *
 * @param edges - the edges
 * @param lattice - the lattice
 * @param r0 - first line
 * @param r1 - one past the last line
 * @param rule - the fill rule
 * @param vertical - scan the columns instead of the rows (no spans are kept then)
 * @param eps - crossings closer than this are one
 * @returns the spans (rows only) and the boundary share
 */
export function scanEdges(
  edges: InkEdges, lattice: InkLattice, r0: number, r1: number, rule: InkFillRule, vertical: boolean, eps: number,
): InkSpans {
  const rows = Math.max(0, r1 - r0);
  const { h } = lattice;
  const o = vertical ? lattice.ox : lattice.oy;
  const xy = edges.xy;
  const m = edges.count;
  // Crossings per line: count, then place (a counting sort by line).
  const count = new Int32Array(rows + 1);
  const { first, last } = edgeScratch(m);
  const a = vertical ? 0 : 1, b = vertical ? 1 : 0;
  let total = 0;
  for (let e = 0; e < m; e++) {
    const v0 = xy[4 * e + a], v1 = xy[4 * e + 2 + a];
    const lo = v0 < v1 ? v0 : v1, hi = v0 < v1 ? v1 : v0;
    let ra = Math.ceil((lo - o) / h - 0.5), rb = Math.ceil((hi - o) / h - 0.5);
    if (ra < r0) ra = r0;
    if (rb > r1) rb = r1;
    if (!(rb > ra)) { first[e] = 0; last[e] = 0; continue; }
    first[e] = ra; last[e] = rb;
    for (let r = ra; r < rb; r++) count[r - r0 + 1]++;
    total += rb - ra;
  }
  for (let i = 1; i <= rows; i++) count[i] += count[i - 1];
  const { cx, cd, cw } = crossingScratch(total);
  const fill = count.slice(0, rows);
  for (let e = 0; e < m; e++) {
    const ra = first[e], rb = last[e];
    if (!(rb > ra)) continue;
    const u0 = xy[4 * e + b], v0 = xy[4 * e + a], u1 = xy[4 * e + 2 + b], v1 = xy[4 * e + 2 + a];
    const du = u1 - u0, dv = v1 - v0;
    // Up-going edges (in y) wind +1 to their left: crossing them left to right enters (−1 …).
    // With x and y swapped the handedness flips, which does not change what is painted.
    const d = dv > 0 ? -1 : 1;
    const w = (h * Math.sqrt(du * du + dv * dv)) / (Math.abs(du) + Math.abs(dv));
    const slope = du / dv;
    for (let r = ra; r < rb; r++) {
      const line = o + (r + 0.5) * h;
      const k = fill[r - r0]++;
      cx[k] = u0 + (line - v0) * slope;
      cd[k] = d;
      cw[k] = w;
    }
  }
  let out = spanScratch, n = 0;
  const offsets = new Int32Array(rows + 1);
  let area = 0, boundary = 0;
  const evenodd = rule === 'evenodd';
  for (let i = 0; i < rows; i++) {
    const s = count[i], t = count[i + 1];
    sortLine(cx, cd, cw, s, t);
    let wind = 0, painted = false, start = 0;
    for (let k = s; k < t;) {
      const x = cx[k];
      let delta = 0;
      const weight = cw[k];
      while (k < t && cx[k] - x <= eps) delta += cd[k++];
      if (delta === 0) continue;
      wind += delta;
      const now = evenodd ? (wind & 1) !== 0 : wind !== 0;
      if (now === painted) continue;
      boundary += weight;
      painted = now;
      if (now) start = x;
      else if (!vertical) {
        if (n + 2 > out.length) out = grownSpans(out, n + 2);
        out[n++] = start;
        out[n++] = x;
        area += x - start;
      }
    }
    offsets[i + 1] = n >> 1;
  }
  return { r0, rows, offsets, xs: out.slice(0, n), area: area * h, boundary };
}

/**
 * scanEdges' scratch, reused from scan to scan (a judgement paints a few dozen sets of the same
 * size, and the allocations had been a good part of its collector's work): per edge its first
 * and last line, per crossing its place, direction and weight, and the interval ends written
 * before they are copied out. Each is grown as needed and kept up to SCRATCH_KEPT entries;
 * a larger scan gets arrays of its own (so that one huge scan does not keep megabytes alive).
 * Nothing in them outlives a call.
 */
const SCRATCH_KEPT = 1 << 18;
let edgeBuf = { first: new Int32Array(256), last: new Int32Array(256) };
let crossingBuf = { cx: new Float64Array(1024), cd: new Int8Array(1024), cw: new Float64Array(1024) };
let spanScratch: Float64Array = new Float64Array(4096);

/** Per-edge scratch for at least n edges (contents undefined). */
function edgeScratch(n: number): typeof edgeBuf {
  if (n <= edgeBuf.first.length) return edgeBuf;
  const grown = { first: new Int32Array(n), last: new Int32Array(n) };
  if (n <= SCRATCH_KEPT) edgeBuf = grown;
  return grown;
}

/** Per-crossing scratch for at least n crossings (contents undefined). */
function crossingScratch(n: number): typeof crossingBuf {
  if (n <= crossingBuf.cx.length) return crossingBuf;
  const grown = { cx: new Float64Array(n), cd: new Int8Array(n), cw: new Float64Array(n) };
  if (n <= SCRATCH_KEPT) crossingBuf = grown;
  return grown;
}

/** A copy of `out` (spanScratch, or one grown from it) with room for at least n numbers. */
function grownSpans(out: Float64Array, n: number): Float64Array {
  const grown = new Float64Array(Math.max(n, 2 * out.length));
  grown.set(out);
  if (grown.length <= SCRATCH_KEPT) spanScratch = grown;
  return grown;
}

/** Crossings of a line sorted by insertion; longer lines are sorted in runs of this many, then merged. */
const SORT_RUN = 32;
// Scratch for the merges, grown as needed (one line at a time).
let scratchX = new Float64Array(256), scratchD = new Int8Array(256), scratchW = new Float64Array(256);

/**
 * Sorts the crossings s … t − 1 of one line by position (parallel arrays), stably: crossings
 * at the same position keep their order (the first one's weight is the boundary's). Insertion
 * sort in runs of SORT_RUN, then bottom-up merges through a scratch copy: no allocation and no
 * comparator calls (a line of a stroked frame can hold hundreds of crossings). Exported for
 * its test.
 * @internal
 */
export function sortLine(cx: Float64Array, cd: Int8Array, cw: Float64Array, s: number, t: number): void {
  for (let lo = s; lo < t; lo += SORT_RUN) {
    const hi = Math.min(t, lo + SORT_RUN);
    for (let i = lo + 1; i < hi; i++) {
      const x = cx[i], d = cd[i], w = cw[i];
      let j = i - 1;
      while (j >= lo && cx[j] > x) {
        cx[j + 1] = cx[j]; cd[j + 1] = cd[j]; cw[j + 1] = cw[j];
        j--;
      }
      cx[j + 1] = x; cd[j + 1] = d; cw[j + 1] = w;
    }
  }
  const n = t - s;
  if (n <= SORT_RUN) return;
  if (scratchX.length < n) {
    const size = Math.max(n, 2 * scratchX.length);
    scratchX = new Float64Array(size); scratchD = new Int8Array(size); scratchW = new Float64Array(size);
  }
  for (let width = SORT_RUN; width < n; width *= 2) {
    scratchX.set(cx.subarray(s, t)); scratchD.set(cd.subarray(s, t)); scratchW.set(cw.subarray(s, t));
    for (let lo = 0; lo < n; lo += 2 * width) {
      const mid = Math.min(n, lo + width), hi = Math.min(n, lo + 2 * width);
      let i = lo, j = mid, k = s + lo;
      // The left run first on ties: stable.
      while (i < mid && j < hi) {
        if (scratchX[i] <= scratchX[j]) { cx[k] = scratchX[i]; cd[k] = scratchD[i]; cw[k++] = scratchW[i++]; }
        else { cx[k] = scratchX[j]; cd[k] = scratchD[j]; cw[k++] = scratchW[j++]; }
      }
      while (i < mid) { cx[k] = scratchX[i]; cd[k] = scratchD[i]; cw[k++] = scratchW[i++]; }
      while (j < hi) { cx[k] = scratchX[j]; cd[k] = scratchD[j]; cw[k++] = scratchW[j++]; }
    }
  }
}

/**
 * The intersection of two painted sets on the same lattice, on the rows both cover.
 *
 * @param p - one set
 * @param q - the other
 * @param h - the lattice spacing (for the area)
 * @returns new spans (boundary 0: not measured)
 */
export function intersectSpans(p: InkSpans, q: InkSpans, h: number): InkSpans {
  const r0 = Math.max(p.r0, q.r0), r1 = Math.min(p.r0 + p.rows, q.r0 + q.rows);
  const rows = Math.max(0, r1 - r0);
  let out = spanScratch, n = 0;
  const offsets = new Int32Array(rows + 1);
  let area = 0;
  for (let i = 0; i < rows; i++) {
    const r = r0 + i;
    let a = p.offsets[r - p.r0], b = q.offsets[r - q.r0];
    const ae = p.offsets[r - p.r0 + 1], be = q.offsets[r - q.r0 + 1];
    while (a < ae && b < be) {
      const lo = Math.max(p.xs[2 * a], q.xs[2 * b]), hi = Math.min(p.xs[2 * a + 1], q.xs[2 * b + 1]);
      if (hi > lo) {
        if (n + 2 > out.length) out = grownSpans(out, n + 2);
        out[n++] = lo;
        out[n++] = hi;
        area += hi - lo;
      }
      if (p.xs[2 * a + 1] < q.xs[2 * b + 1]) a++;
      else b++;
    }
    offsets[i + 1] = n >> 1;
  }
  return { r0, rows, offsets, xs: out.slice(0, n), area: area * h, boundary: 0 };
}

/**
 * The counters of a painted set: what it leaves unpainted and encloses (the inside of an "o",
 * the eye of a lock's keyhole ring), as spans on the same lattice. A row's gaps between its
 * intervals are joined to the gaps of the rows above and below that they overlap; a gap joined,
 * however far round, to the unpainted space before a row's first interval or after its last, or
 * to a row outside the set's rows, is outside, and the rest are counters.
 *
 * @param s - a painted set
 * @param h - the lattice spacing
 * @returns the counters (rows s.r0 …, the same number), area by the same midpoint rule
 */
export function counterSpans(s: InkSpans, h: number): InkSpans {
  const { rows, offsets, xs } = s;
  // Row i's gaps (one fewer than its intervals) are numbered from start[i]; node OUT is the outside.
  const start = new Int32Array(rows + 1);
  for (let i = 0; i < rows; i++) start[i + 1] = start[i] + Math.max(0, offsets[i + 1] - offsets[i] - 1);
  const OUT = start[rows];
  const parent = new Int32Array(OUT + 1);
  for (let g = 0; g <= OUT; g++) parent[g] = g;
  const find = (g: number): number => {
    while (parent[g] !== g) g = parent[g] = parent[parent[g]];
    return g;
  };
  // The outside stays its own root.
  const union = (a: number, b: number) => {
    const x = find(a), y = find(b);
    if (x === y) return;
    if (y === OUT) parent[x] = OUT;
    else parent[y] = x;
  };
  // Row i's unpainted pieces from left to right: [lo, hi, node], the outer two the outside.
  const pieces = (i: number): number[] => {
    const k0 = offsets[i], k1 = offsets[i + 1];
    if (k1 <= k0) return [-Infinity, Infinity, OUT];
    const out = [-Infinity, xs[2 * k0], OUT];
    for (let k = k0; k + 1 < k1; k++) out.push(xs[2 * k + 1], xs[2 * k + 2], start[i] + (k - k0));
    out.push(xs[2 * k1 - 1], Infinity, OUT);
    return out;
  };
  for (let i = 0; i < rows; i++) {
    // The rows before the first and after the last are unpainted.
    if (i === 0 || i === rows - 1) for (let g = start[i]; g < start[i + 1]; g++) union(g, OUT);
    if (i + 1 >= rows) break;
    const p = pieces(i), q = pieces(i + 1);
    for (let a = 0, b = 0; a < p.length && b < q.length;) {
      // Pieces meet where their open intervals overlap.
      if (Math.min(p[a + 1], q[b + 1]) > Math.max(p[a], q[b])) union(p[a + 2], q[b + 2]);
      if (p[a + 1] < q[b + 1]) a += 3;
      else b += 3;
    }
  }
  const out: number[] = [];
  const rowOffsets = new Int32Array(rows + 1);
  let area = 0;
  const outside = find(OUT);
  for (let i = 0; i < rows; i++) {
    for (let k = offsets[i]; k + 1 < offsets[i + 1]; k++) {
      const lo = xs[2 * k + 1], hi = xs[2 * k + 2];
      if (hi > lo && find(start[i] + (k - offsets[i])) !== outside) {
        out.push(lo, hi);
        area += hi - lo;
      }
    }
    rowOffsets[i + 1] = out.length >> 1;
  }
  return { r0: s.r0, rows, offsets: rowOffsets, xs: Float64Array.from(out), area: area * h, boundary: 0 };
}

/**
 * The area of the intersection of two painted sets on the same lattice, without building it.
 *
 * @param p - one set
 * @param q - the other
 * @param h - the lattice spacing
 * @returns |p ∩ q|, user units²
 */
export function overlapArea(p: InkSpans, q: InkSpans, h: number): number {
  const r0 = Math.max(p.r0, q.r0), r1 = Math.min(p.r0 + p.rows, q.r0 + q.rows);
  let area = 0;
  for (let r = r0; r < r1; r++) {
    let a = p.offsets[r - p.r0], b = q.offsets[r - q.r0];
    const ae = p.offsets[r - p.r0 + 1], be = q.offsets[r - q.r0 + 1];
    while (a < ae && b < be) {
      const lo = Math.max(p.xs[2 * a], q.xs[2 * b]), hi = Math.min(p.xs[2 * a + 1], q.xs[2 * b + 1]);
      if (hi > lo) area += hi - lo;
      if (p.xs[2 * a + 1] < q.xs[2 * b + 1]) a++;
      else b++;
    }
  }
  return area * h;
}
