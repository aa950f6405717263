// The ink lattice's per-line sort (src/analyze/ink-raster.ts sortLine): crossings ordered by
// position, stably (the first crossing of a tie gives the boundary its weight), for lines short
// (insertion) and long (runs merged through scratch, grown as needed).
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { counterSpans, fillEdges, overlapArea, scanEdges, sortLine, type InkSpans } from '../../src/analyze/ink-raster.js';

describe('sortLine', () => {
  test('property: the same order as a stable sort by position, ties (many) in their first order, outside the range untouched', () => {
    // Positions from a small set so that ties are common; lengths across the insertion/merge border.
    const line = fc.array(fc.integer({ min: 0, max: 12 }), { minLength: 0, maxLength: 300 });
    fc.assert(fc.property(line, fc.nat({ max: 5 }), fc.nat({ max: 5 }), (xs, before, after) => {
      const n = before + xs.length + after;
      const cx = new Float64Array(n), cd = new Int8Array(n), cw = new Float64Array(n);
      for (let i = 0; i < n; i++) {
        cx[i] = i < before || i >= before + xs.length ? -1 - i : xs[i - before] / 4;
        cd[i] = i % 2 ? 1 : -1;
        cw[i] = i; // the original index: identifies each crossing
      }
      const want = Array.from({ length: xs.length }, (_, k) => before + k).sort((p, q) => cx[p] - cx[q]);
      const snapshot = { x: Array.from(cx), d: Array.from(cd) };
      sortLine(cx, cd, cw, before, before + xs.length);
      expect(Array.from(cw.subarray(before, before + xs.length))).toEqual(want);
      for (let k = 0; k < xs.length; k++) {
        expect(cx[before + k]).toBe(snapshot.x[want[k]]);
        expect(cd[before + k]).toBe(snapshot.d[want[k]]);
      }
      for (let i = 0; i < before; i++) expect(cw[i]).toBe(i);
      for (let i = before + xs.length; i < n; i++) expect(cw[i]).toBe(i);
    }), { numRuns: 300 });
  });

  test('a line longer than the scratch it started with (256) sorts too', () => {
    const n = 3000;
    const cx = Float64Array.from({ length: n }, (_, i) => (i * 7919) % 1000), cd = new Int8Array(n), cw = Float64Array.from({ length: n }, (_, i) => i);
    sortLine(cx, cd, cw, 0, n);
    for (let i = 1; i < n; i++) {
      expect(cx[i]).toBeGreaterThanOrEqual(cx[i - 1]);
      if (cx[i] === cx[i - 1]) expect(cw[i]).toBeGreaterThan(cw[i - 1]);
    }
  });
});

/** Spans of rows of intervals (rows r0 …), as the scan makes them. */
function spansOf(r0: number, rows: ReadonlyArray<ReadonlyArray<readonly [number, number]>>, h: number): InkSpans {
  const xs: number[] = [];
  const offsets = new Int32Array(rows.length + 1);
  let area = 0;
  rows.forEach((row, i) => {
    for (const [a, b] of row) {
      xs.push(a, b);
      area += b - a;
    }
    offsets[i + 1] = xs.length / 2;
  });
  return { r0, rows: rows.length, offsets, xs: Float64Array.from(xs), area: area * h, boundary: 0 };
}

/**
 * The counters by brute force: every row cut at every interval end of every row into cells,
 * each cell painted or not; the unpainted cells flooded (4 neighbours: along the row, and the
 * same cell of the rows above and below) from the outside (the first and last cell of each row,
 * and the rows above the first and below the last, which are unpainted). The area left unflooded.
 */
function bruteCounters(s: InkSpans, h: number): number {
  const cuts = [...new Set(Array.from(s.xs))].sort((a, b) => a - b);
  const xs = [-Infinity, ...cuts, Infinity];
  const W = xs.length - 1, H = s.rows + 2;
  const painted = new Uint8Array(W * H);
  for (let i = 0; i < s.rows; i++) {
    for (let k = s.offsets[i]; k < s.offsets[i + 1]; k++) {
      for (let c = 0; c < W; c++) if (xs[c] >= s.xs[2 * k] && xs[c + 1] <= s.xs[2 * k + 1]) painted[(i + 1) * W + c] = 1;
    }
  }
  const out = new Uint8Array(W * H);
  const stack: number[] = [];
  for (let c = 0; c < W; c++) stack.push(c, (H - 1) * W + c);
  for (let r = 0; r < H; r++) stack.push(r * W, r * W + W - 1);
  while (stack.length) {
    const p = stack.pop()!;
    if (out[p] || painted[p]) continue;
    out[p] = 1;
    const r = Math.floor(p / W), c = p % W;
    if (c > 0) stack.push(p - 1);
    if (c < W - 1) stack.push(p + 1);
    if (r > 0) stack.push(p - W);
    if (r < H - 1) stack.push(p + W);
  }
  let area = 0;
  for (let r = 1; r < H - 1; r++) for (let c = 1; c < W - 1; c++) if (!painted[r * W + c] && !out[r * W + c]) area += xs[c + 1] - xs[c];
  return area * h;
}

describe('counterSpans', () => {
  test('closed forms: a ring encloses its hole, a C and a U enclose nothing, a ring in a ring\'s hole leaves the space between', () => {
    // A 5 × 5 square of rows with a 3 × 3 hole in the middle three rows.
    const ring = spansOf(10, [[[0, 5]], [[0, 1], [4, 5]], [[0, 1], [4, 5]], [[0, 1], [4, 5]], [[0, 5]]], 1);
    const c = counterSpans(ring, 1);
    expect(c.area).toBe(9);
    expect(c.r0).toBe(10);
    expect(Array.from(c.xs)).toEqual([1, 4, 1, 4, 1, 4]);
    // Open at the top (a U) or at a side (a C): nothing enclosed.
    expect(counterSpans(spansOf(0, [[[0, 1], [4, 5]], [[0, 1], [4, 5]], [[0, 5]]], 1), 1).area).toBe(0);
    expect(counterSpans(spansOf(0, [[[0, 5]], [[0, 1]], [[0, 5]]], 1), 1).area).toBe(0);
    // A gap that reaches the outside two rows away (an S-bend of unpainted space) is outside.
    expect(counterSpans(spansOf(0, [[[0, 5]], [[0, 1], [2, 5]], [[0, 3], [4, 5]], [[0, 5]]], 1), 1).area).toBe(2);
    // Rings nested: outer 9 wide, its hole 7 wide, an island 3 wide in it: the space between is the counter.
    const nested = spansOf(0, [
      [[0, 9]], [[0, 1], [8, 9]], [[0, 1], [3, 6], [8, 9]], [[0, 1], [3, 6], [8, 9]], [[0, 1], [8, 9]], [[0, 9]],
    ], 0.5);
    expect(counterSpans(nested, 0.5).area).toBeCloseTo((7 * 4 - 3 * 2) * 0.5, 12);
    // Empty rows and an empty set.
    expect(counterSpans(spansOf(0, [[], [[0, 1], [2, 3]], []], 1), 1).area).toBe(0);
    expect(counterSpans(spansOf(0, [], 1), 1).area).toBe(0);
  });

  test('equals a flood fill on random rows of intervals, touching ends and empty rows included (seeded)', () => {
    // Interval ends on a coarse lattice most of the time, so that intervals of adjacent rows share ends.
    const row = fc.array(fc.integer({ min: 0, max: 12 }), { maxLength: 8 }).map((ends) => {
      const e = [...new Set(ends)].sort((a, b) => a - b);
      const out: Array<[number, number]> = [];
      for (let k = 0; k + 1 < e.length; k += 2) out.push([e[k], e[k + 1]]);
      return out;
    });
    fc.assert(fc.property(fc.array(row, { maxLength: 12 }), fc.integer({ min: -5, max: 5 }), (rows, r0) => {
      const s = spansOf(r0, rows, 0.5);
      const c = counterSpans(s, 0.5);
      expect(c.area).toBeCloseTo(bruteCounters(s, 0.5), 9);
      // Counters are unpainted: none overlaps the set.
      expect(overlapArea(c, s, 0.5)).toBe(0);
    }), { seed: 20261224, numRuns: 400 });
  });
});

describe('scanEdges', () => {
  /** Edges of closed polygons given as flat vertex lists. */
  const edgesOf = (polys: number[][]) => fillEdges(polys.map((v) => ({ closed: true, vertices: v })));
  const lattice = { ox: 0, oy: 0, h: 1 };

  test('a scan is the same whatever was scanned before it: after small scans, and after one past the scratch it keeps (40 bars over 4,096 lines: 327,680 crossings)', () => {
    const square = edgesOf([[1, 1, 9, 1, 9, 9, 1, 9]]);
    // 40 bars one unit wide and 4,096 tall: each of the 4,096 lines crosses 80 edges.
    const big = edgesOf(Array.from({ length: 40 }, (_, k) => [2 * k, 0, 2 * k + 1, 0, 2 * k + 1, 4096, 2 * k, 4096]));
    const first = scanEdges(square, lattice, 0, 12, 'nonzero', false, 1e-12);
    expect(first.area).toBe(64);
    const wide = scanEdges(big, lattice, 0, 4100, 'nonzero', false, 1e-12);
    expect(wide.area).toBe(40 * 4096);
    expect(wide.xs.length).toBe(2 * 40 * 4096);
    expect(scanEdges(square, lattice, 0, 12, 'nonzero', false, 1e-12)).toEqual(first);
    const vertical = scanEdges(square, lattice, 0, 12, 'nonzero', true, 1e-12);
    expect(scanEdges(big, lattice, 0, 100, 'evenodd', true, 1e-12).rows).toBe(100);
    expect(scanEdges(square, lattice, 0, 12, 'nonzero', true, 1e-12)).toEqual(vertical);
  });
});
