import { describe, expect, test } from 'vitest';
import fc from 'fast-check';
import { findAnchoredPath } from '../../src/correspond/find-anchored-path.js';
import { findLeastWorkPath, pathWork } from '../../src/correspond/find-least-work-path.js';
import { moveSet, type Move } from '../../src/correspond/moves.js';
import { DEFAULT_WORK_PARAMS } from '../../src/work/work-params.js';
import type { SpanTable } from '../../src/bspline/span-table.js';
import { randomSpec, rng, spanTableFrom } from './synthetic-span-table.js';

const P = DEFAULT_WORK_PARAMS;

/** Cheapest path from (0,0) to (R,C) through every anchor node, start fixed at 0, by enumeration. */
function bruteAnchored(a: SpanTable, b: SpanTable, anchors: Array<[number, number]>, maxRun: number): number {
  const moves = moveSet(maxRun);
  const R = a.spanLength.length;
  const C = b.spanLength.length;
  const ctx = { a, b, params: P, scale: 1 };
  let best = Infinity;
  const nodes: Array<[number, number]> = [[0, 0]];
  const used: Move[] = [];
  const walk = (i: number, j: number) => {
    if (i === R && j === C) {
      if (anchors.every(([x, y]) => nodes.some(([p, q]) => p === x && q === y))) {
        best = Math.min(best, pathWork(ctx, 0, nodes, used, a.closed).total);
      }
      return;
    }
    for (const m of moves) {
      if (i + m.dr > R || j + m.dc > C) continue;
      nodes.push([i + m.dr, j + m.dc]);
      used.push(m);
      walk(i + m.dr, j + m.dc);
      nodes.pop();
      used.pop();
    }
  };
  walk(0, 0);
  return best;
}

describe('findAnchoredPath', () => {
  test('equals enumeration of the paths through the anchors (open and closed, tiny lattices)', () => {
    fc.assert(
      fc.property(fc.integer({ min: 2, max: 5 }), fc.integer({ min: 2, max: 5 }), fc.boolean(), fc.integer({ min: 1, max: 3 }), fc.integer(), (R, C, closed, maxRun, seed) => {
        const rand = rng(seed);
        const a = spanTableFrom(randomSpec(rand, R, closed), closed);
        const b = spanTableFrom(randomSpec(rand, C, closed), closed);
        const anchor: [number, number] = [1 + Math.floor(rand() * (R - 1)), 1 + Math.floor(rand() * (C - 1))];
        const got = findAnchoredPath(a, b, P, 1, [anchor], { maxRun });
        expect(got.work.total).toBeCloseTo(bruteAnchored(a, b, [anchor], maxRun), 9);
        expect(got.nodes.some(([i, j]) => i === anchor[0] && j === anchor[1])).toBe(true);
        expect(pathWork({ a, b, params: P, scale: 1 }, 0, got.nodes, got.moves, closed).total).toBeCloseTo(got.work.total, 9);
      }),
      { numRuns: 300 },
    );
  });

  test('without anchors it is the open search with the start fixed', () => {
    const rand = rng(42);
    const a = spanTableFrom(randomSpec(rand, 7, true), true);
    const b = spanTableFrom(randomSpec(rand, 6, true), true);
    expect(findAnchoredPath(a, b, P, 1, []).work.total).toBeCloseTo(findLeastWorkPath(a, b, P, 1, { starts: [0] }).work.total, 12);
  });

  test('anchors out of order along the two curves are a RangeError', () => {
    const rand = rng(1);
    const a = spanTableFrom(randomSpec(rand, 5, false), false);
    const b = spanTableFrom(randomSpec(rand, 5, false), false);
    expect(() => findAnchoredPath(a, b, P, 1, [[1, 3], [2, 2]])).toThrow(RangeError);
  });
});
