// The ink lattice's per-line sort (src/analyze/ink-raster.ts sortLine): crossings ordered by
// position, stably (the first crossing of a tie gives the boundary its weight), for lines short
// (insertion) and long (runs merged through scratch, grown as needed).
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { sortLine } from '../../src/analyze/ink-raster.js';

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
