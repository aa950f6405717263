// lineWeight against a brute-force oracle: the same cells, each cell's squared distance to the
// nearest unpainted cell found by trying every cell, the same climb to the medial axis. The
// fast transform (painted runs only; the lower envelope of parabolas per long run, a direct
// search over short ones) must give the
// very same number, on random painted sets biased toward what breaks run bookkeeping: spans
// whose cells touch (two intervals less than a cell apart make one run), empty rows, one-cell
// runs, rows read at a step.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import type { InkLattice, InkSpans } from '../../src/analyze/ink-raster.js';
import { lineWeight, type ThicknessSpread } from '../../src/analyze/line-weight.js';

fc.configureGlobal({ seed: 20261224, numRuns: 300 });

/** lineWeight's definition, computed the slow way. */
function oracle(spans: InkSpans, lattice: InkLattice, step: number, taus?: number[]): number {
  const { h, ox } = lattice;
  const s = h * step;
  let minX = Infinity, maxX = -Infinity;
  for (let i = 0; i < spans.rows; i += step) {
    for (let k = spans.offsets[i]; k < spans.offsets[i + 1]; k++) {
      minX = Math.min(minX, spans.xs[2 * k]);
      maxX = Math.max(maxX, spans.xs[2 * k + 1]);
    }
  }
  if (!(maxX > minX)) return 0;
  const c0 = Math.floor((minX - ox) / s) - 1;
  const W = Math.ceil((maxX - ox) / s) - c0 + 2;
  const H = Math.ceil(spans.rows / step) + 2;
  const painted = new Uint8Array(W * H);
  const order: number[] = [];
  for (let i = 0, y = 1; i < spans.rows; i += step, y++) {
    for (let k = spans.offsets[i]; k < spans.offsets[i + 1]; k++) {
      const a = Math.max(0, Math.ceil((spans.xs[2 * k] - ox) / s - 0.5) - c0);
      const b = Math.min(W, Math.ceil((spans.xs[2 * k + 1] - ox) / s - 0.5) - c0);
      for (let c = a; c < b; c++) {
        painted[y * W + c] = 1;
        order.push(y * W + c);
      }
    }
  }
  if (order.length === 0) return 0;
  const d2 = new Int32Array(W * H);
  for (const p of order) {
    const py = Math.floor(p / W), px = p % W;
    let best = Infinity;
    for (let q = 0; q < W * H; q++) {
      if (painted[q]) continue;
      const dy = Math.floor(q / W) - py, dx = (q % W) - px;
      best = Math.min(best, dx * dx + dy * dy);
    }
    d2[p] = best;
  }
  const deeper = (p: number) => {
    let best = p;
    for (const q of [p - W - 1, p - W, p - W + 1, p - 1, p + 1, p + W - 1, p + W, p + W + 1]) if (d2[q] > d2[best]) best = q;
    return best;
  };
  const tau = new Float32Array(W * H);
  let sum = 0;
  for (const cell of order) {
    const path: number[] = [];
    let p = cell;
    while (tau[p] === 0) {
      path.push(p);
      const q = deeper(p);
      if (q === p) {
        tau[p] = 2 * Math.sqrt(d2[p]) - 0.5;
        break;
      }
      p = q;
    }
    for (const x of path) tau[x] = tau[p];
    sum += tau[p];
    taus?.push(tau[p] * s);
  }
  return (sum / order.length) * s;
}

/** Spans from per-row sorted cut points (pairs of them are the intervals), on the lattice. */
function spansOf(rows: number[][]): InkSpans {
  const offsets = new Int32Array(rows.length + 1);
  const xs: number[] = [];
  rows.forEach((r, i) => {
    for (let k = 0; k + 1 < r.length; k += 2) xs.push(r[k], r[k + 1]);
    offsets[i + 1] = xs.length / 2;
  });
  return { r0: 0, rows: rows.length, offsets, xs: Float64Array.from(xs), area: 0, boundary: 0 };
}

/** A row: sorted distinct cut points, gaps often under a cell (touching runs), sometimes none. */
const row = fc.array(fc.oneof(fc.double({ min: 0.05, max: 0.9, noNaN: true }), fc.double({ min: 0.9, max: 9, noNaN: true })), { maxLength: 8 })
  .map((steps) => {
    const cuts: number[] = [];
    let x = 0;
    for (const d of steps) cuts.push((x += d));
    return cuts.length % 2 ? cuts.slice(0, -1) : cuts;
  });

describe('lineWeight', () => {
  test('equals the brute-force transform and climb on random painted sets, at steps 1–3 (seeded property)', () => {
    fc.assert(fc.property(fc.array(row, { minLength: 1, maxLength: 24 }), fc.integer({ min: 1, max: 3 }), fc.double({ min: -3, max: 3, noNaN: true }), (rows, step, ox) => {
      const lattice = { ox, oy: 0, h: 1 };
      const spans = spansOf(rows);
      expect(lineWeight(spans, lattice, step)).toBe(oracle(spans, lattice, step));
    }));
  });

  test('runs both sides of SHORT_RUN (the direct search and the lower envelope) equal the brute force (seeded property)', () => {
    // Intervals 20–60 cells wide with narrow gaps: a row holds runs under and over 32 cells.
    const wide = fc.array(fc.tuple(fc.double({ min: 0.2, max: 2, noNaN: true }), fc.double({ min: 20, max: 60, noNaN: true })), { minLength: 1, maxLength: 3 })
      .map((ps) => {
        const cuts: number[] = [];
        let x = 0;
        for (const [gap, len] of ps) cuts.push((x += gap), (x += len));
        return cuts;
      });
    fc.assert(fc.property(fc.array(fc.oneof(wide, row), { minLength: 1, maxLength: 30 }), (rows) => {
      const lattice = { ox: 0, oy: 0, h: 1 };
      const spans = spansOf(rows);
      expect(lineWeight(spans, lattice, 1)).toBe(oracle(spans, lattice, 1));
    }), { numRuns: 60 });
  });

  test('spread: the 10th and 90th percentiles of the brute-force thickness over the cells, at steps 1–3 (seeded property)', () => {
    fc.assert(fc.property(fc.array(row, { minLength: 1, maxLength: 24 }), fc.integer({ min: 1, max: 3 }), (rows, step) => {
      const lattice = { ox: 0, oy: 0, h: 1 };
      const spans = spansOf(rows);
      const taus: number[] = [];
      oracle(spans, lattice, step, taus);
      const spread: ThicknessSpread = { p10: -1, p90: -1 };
      lineWeight(spans, lattice, step, spread);
      if (taus.length === 0) return void expect(spread).toEqual({ p10: 0, p90: 0 });
      taus.sort((a, b) => a - b);
      // The first thickness at which the cells counted so far, thinnest first, reach the share.
      const at = (share: number) => taus[taus.findIndex((_, i) => i + 1 >= share * taus.length)];
      expect(spread.p10).toBeCloseTo(at(0.1), 5);
      expect(spread.p90).toBeCloseTo(at(0.9), 5);
    }));
  });

  test('spread: a bar has one thickness; a bar beside one three times as thick (and a third as long) spreads about threefold', () => {
    const lattice = { ox: 0, oy: 0, h: 1 };
    const one: ThicknessSpread = { p10: 0, p90: 0 };
    lineWeight(spansOf(Array.from({ length: 9 }, () => [0, 90])), lattice, 1, one);
    expect(one.p10).toBe(one.p90);
    const two: ThicknessSpread = { p10: 0, p90: 0 };
    // Rows 0–26: a 27-cell bar 30 long; rows 0–8 also a 9-cell bar 90 long, far to its right.
    lineWeight(spansOf(Array.from({ length: 27 }, (_, y) => (y < 9 ? [0, 30, 100, 190] : [0, 30]))), lattice, 1, two);
    expect(two.p90 / two.p10).toBeGreaterThan(2.7);
    expect(two.p90 / two.p10).toBeLessThan(3.3);
  });

  test('a w-cell bar reads about w, a disc about its diameter (closed forms, half a cell)', () => {
    const bar = spansOf(Array.from({ length: 9 }, () => [0, 60]));
    expect(Math.abs(lineWeight(bar, { ox: 0, oy: 0, h: 1 }, 1) - 9)).toBeLessThanOrEqual(0.5);
    const R = 20;
    const disc = spansOf(Array.from({ length: 2 * R }, (_, i) => {
      const y = i + 0.5 - R, x = Math.sqrt(R * R - y * y);
      return [R - x, R + x];
    }));
    // Cells climb to the centre from everywhere: the mean is 2R less half a cell and the lattice's rounding.
    expect(Math.abs(lineWeight(disc, { ox: 0, oy: 0, h: 1 }, 1) - 2 * R)).toBeLessThanOrEqual(2);
  });
});
