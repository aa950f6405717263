import { describe, expect, test } from 'vitest';
import fc from 'fast-check';
import { findLeastWorkPath, pathWork } from '../../src/correspond/find-least-work-path.js';
import { moveSet, type Move } from '../../src/correspond/moves.js';
import { moveWork, type EdgeCostContext } from '../../src/correspond/edge-cost.js';
import { DEFAULT_WORK_PARAMS } from '../../src/work/work-params.js';
import type { SpanTable } from '../../src/bspline/span-table.js';
import { randomSpec, rng, spanTableFrom } from './synthetic-span-table.js';

const P = DEFAULT_WORK_PARAMS;

/** Exhaustive oracle: the cheapest of all monotone paths (and all starts of closed curves). */
function bruteForce(a: SpanTable, b: SpanTable, maxRun: number): { total: number; start: number } {
  const moves = moveSet(maxRun);
  const R = a.spanLength.length;
  const C = b.spanLength.length;
  const ctx: EdgeCostContext = { a, b, params: P, scale: 1 };
  let best = Infinity;
  let bestStart = -1;
  const starts = a.closed ? Array.from({ length: R }, (_, k) => k) : [0];
  for (const k of starts) {
    const nodes: Array<[number, number]> = [[0, 0]];
    const used: Move[] = [];
    const walk = (i: number, j: number) => {
      if (i === R && j === C) {
        const w = pathWork(ctx, k, nodes, used, a.closed).total;
        if (w < best - 1e-12) {
          best = w;
          bestStart = k;
        }
        return;
      }
      for (const m of moves) {
        const ni = i + m.dr;
        const nj = j + m.dc;
        if (ni > R || nj > C) continue;
        nodes.push([ni, nj]);
        used.push(m);
        walk(ni, nj);
        nodes.pop();
        used.pop();
      }
    };
    walk(0, 0);
  }
  return { total: best, start: bestStart };
}

describe('findLeastWorkPath', () => {
  test('equals exhaustive enumeration on tiny open and closed lattices (all move sets)', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 1, max: 4 }), fc.integer({ min: 1, max: 4 }), fc.boolean(), fc.integer({ min: 1, max: 3 }), fc.integer(),
        (R, C, closed, maxRun, seed) => {
          const rand = rng(seed);
          const a = spanTableFrom(randomSpec(rand, R, closed), closed);
          const b = spanTableFrom(randomSpec(rand, C, closed), closed);
          const oracle = bruteForce(a, b, maxRun);
          const got = findLeastWorkPath(a, b, P, 1, { maxRun });
          expect(got.work.total).toBeCloseTo(oracle.total, 9);
          // The reported work is the work of the reported path.
          const ctx = { a, b, params: P, scale: 1 };
          expect(pathWork(ctx, got.start, got.nodes, got.moves, closed).total).toBeCloseTo(got.work.total, 12);
          expect(got.nodes[0]).toEqual([0, 0]);
          expect(got.nodes[got.nodes.length - 1]).toEqual([R, C]);
        },
      ),
      { numRuns: 1000 },
    );
  });

  test('branch and bound gives the same optimum whatever the start order', () => {
    const rand = rng(7);
    const a = spanTableFrom(randomSpec(rand, 9, true), true);
    const b = spanTableFrom(randomSpec(rand, 7, true), true);
    const plain = findLeastWorkPath(a, b, P, 1);
    for (const order of [[8, 7, 6], [4], [3, 1, 2]]) {
      const r = findLeastWorkPath(a, b, P, 1, { startOrder: order });
      expect(r.work.total).toBeCloseTo(plain.work.total, 12);
    }
    expect(plain.stats.starts).toBe(9);
  });

  test('pruned search over all starts equals the minimum of unpruned single-start searches (medium sizes)', () => {
    for (let seed = 1; seed <= 16; seed++) {
      const rand = rng(seed * 977);
      const R = 8 + Math.floor(rand() * 14);
      const C = 8 + Math.floor(rand() * 14);
      const a = spanTableFrom(randomSpec(rand, R, true), true);
      const b = spanTableFrom(randomSpec(rand, C, true), true);
      const maxRun = 1 + (seed % 3);
      // Half the cases with the travel term (random knot positions, closed: last = first).
      const pos = (n: number) => {
        const p = Array.from({ length: 2 * (n + 1) }, () => rand() * 2 - 1);
        p[2 * n] = p[0];
        p[2 * n + 1] = p[1];
        return p;
      };
      const positions = seed % 2 ? { a: pos(R), b: pos(C) } : undefined;
      let best = Infinity;
      for (let k = 0; k < R; k++) best = Math.min(best, findLeastWorkPath(a, b, P, 1, { maxRun, starts: [k], positions }).work.total);
      expect(findLeastWorkPath(a, b, P, 1, { maxRun, positions }).work.total).toBeCloseTo(best, 9);
    }
  });

  test('a node budget stops between starts: the path is the best of the starts tried, in trial order, within the budget plus one start', () => {
    for (let seed = 1; seed <= 12; seed++) {
      const rand = rng(seed * 313);
      const R = 6 + Math.floor(rand() * 14);
      const C = 6 + Math.floor(rand() * 14);
      const a = spanTableFrom(randomSpec(rand, R, true), true);
      const b = spanTableFrom(randomSpec(rand, C, true), true);
      const maxRun = 1 + (seed % 3);
      const exact = findLeastWorkPath(a, b, P, 1, { maxRun });
      expect(exact.stats.tried).toBe(exact.stats.starts);
      for (const budget of [0, (R + 1) * (C + 1), 3 * (R + 1) * (C + 1)]) {
        const got = findLeastWorkPath(a, b, P, 1, { maxRun, nodeBudget: budget });
        expect(got.stats.tried).toBeGreaterThanOrEqual(1);
        expect(got.stats.tried).toBeLessThanOrEqual(got.stats.starts);
        expect(got.stats.nodes).toBeLessThanOrEqual(budget + (R + 1) * (C + 1));
        expect(got.work.total).toBeGreaterThanOrEqual(exact.work.total - 1e-12);
        // Deterministic: the budget counts nodes, not time, so a second search stops at the same start.
        const again = findLeastWorkPath(a, b, P, 1, { maxRun, nodeBudget: budget });
        expect(again.stats).toEqual(got.stats);
        expect(again.nodes).toEqual(got.nodes);
        if (got.stats.tried === got.stats.starts) expect(got.work.total).toBe(exact.work.total);
      }
      // A budget no search reaches changes nothing.
      const big = findLeastWorkPath(a, b, P, 1, { maxRun, nodeBudget: 1e12 });
      expect(big.nodes).toEqual(exact.nodes);
      expect(big.stats).toEqual(exact.stats);
    }
  });

  test('budget 0 tries one start: the first in trial order, searched exactly', () => {
    const rand = rng(4242);
    const a = spanTableFrom(randomSpec(rand, 12, true), true);
    const b = spanTableFrom(randomSpec(rand, 10, true), true);
    const got = findLeastWorkPath(a, b, P, 1, { nodeBudget: 0, startOrder: [5] });
    expect(got.stats.tried).toBe(1);
    const only = findLeastWorkPath(a, b, P, 1, { starts: [got.start] });
    expect(got.work.total).toBe(only.work.total);
  });

  test('identical curves correspond with zero work along the diagonal', () => {
    const rand = rng(3);
    const spec = randomSpec(rand, 8, true);
    spec.length = spec.length.map((l) => l + 0.5); // no zero-length spans: the identity is unique
    const a = spanTableFrom(spec, true);
    const r = findLeastWorkPath(a, a, P, 1);
    expect(r.work.total).toBe(0);
    expect(r.start).toBe(0);
    expect(r.moves.every((m) => m.dr === 1 && m.dc === 1)).toBe(true);
  });

  test('a closed curve against itself with its seam moved finds the shift with zero work', () => {
    const rand = rng(11);
    const spec = randomSpec(rand, 10, true);
    spec.length = spec.length.map((l) => l + 0.5);
    spec.kink[3] = 1.2; // an asymmetric feature so the shift is unique
    const shift = 4;
    const rot = <T>(xs: T[]) => [...xs.slice(shift), ...xs.slice(0, shift)];
    const kinks = rot(spec.kink.slice(0, 10));
    const b = spanTableFrom({ length: rot(spec.length), turning: rot(spec.turning), kink: [...kinks, kinks[0]], mid: rot(spec.mid!) }, true);
    spec.kink[10] = spec.kink[0];
    const a = spanTableFrom(spec, true);
    const r = findLeastWorkPath(a, b, P, 1);
    expect(r.work.total).toBeCloseTo(0, 12);
    expect(r.start).toBe(shift);
  });

  test('a (1,2) move onto two proportional halves costs the two unit moves plus the interior kink', () => {
    // Curve a: one span of length 2, turning 1, uniform turning (mid fraction 0.5).
    const a = spanTableFrom({ length: [2], turning: [1], kink: [0, 0], mid: [0.5] }, false);
    // Curve b: two spans of length 1.5 and 1.5 (proportional halves), turnings 0.2 and 0.9, kink 0.3 between.
    const b = spanTableFrom({ length: [1.5, 1.5], turning: [0.2, 0.9], kink: [0, 0.3, 0] }, false);
    const ctx: EdgeCostContext = { a, b, params: P, scale: 1 };
    const run = moveWork(ctx, 0, 0, { dr: 1, dc: 2 });
    const half = spanTableFrom({ length: [1, 1], turning: [0.5, 0.5], kink: [0, 0, 0] }, false);
    const ctx2: EdgeCostContext = { a: half, b, params: P, scale: 1 };
    const u0 = moveWork(ctx2, 0, 0, { dr: 1, dc: 1 });
    const u1 = moveWork(ctx2, 1, 1, { dr: 1, dc: 1 });
    expect(run.stretch).toBeCloseTo(u0.stretch + u1.stretch, 12);
    expect(run.bend).toBeCloseTo(u0.bend + u1.bend, 12);
    expect(run.kink).toBeCloseTo(P.kink * 0.3, 12);
  });

  test('scale normalisation: scaling lengths and the scale together changes nothing', () => {
    const rand = rng(5);
    const sa = randomSpec(rand, 6, true);
    const sb = randomSpec(rand, 5, true);
    const r1 = findLeastWorkPath(spanTableFrom(sa, true), spanTableFrom(sb, true), P, 1);
    const scaled = (s: typeof sa) => ({ ...s, length: s.length.map((l) => l * 37) });
    const r2 = findLeastWorkPath(spanTableFrom(scaled(sa), true), spanTableFrom(scaled(sb), true), P, 37);
    expect(r2.work.total).toBeCloseTo(r1.work.total, 9);
    expect(r2.start).toBe(r1.start);
    expect(r2.nodes).toEqual(r1.nodes);
  });

  test('rejects mixed open/closed input and bad options with RangeError', () => {
    const a = spanTableFrom({ length: [1], turning: [0], kink: [0, 0] }, false);
    const b = spanTableFrom({ length: [1], turning: [0], kink: [0, 0] }, true);
    expect(() => findLeastWorkPath(a, b, P, 1)).toThrow(RangeError);
    expect(() => findLeastWorkPath(a, a, P, 0)).toThrow(RangeError);
    expect(() => findLeastWorkPath(a, a, P, 1, { maxRun: 0 })).toThrow(RangeError);
  });
});
