import { describe, expect, test } from 'vitest';
import fc from 'fast-check';
import { solveAssignment } from '../../src/correspond/solve-assignment.js';

function permutations(n: number): number[][] {
  if (n === 0) return [[]];
  return permutations(n - 1).flatMap((p) => Array.from({ length: n }, (_, k) => [...p.slice(0, k), n - 1, ...p.slice(k)]));
}
const total = (c: number[][], p: number[]) => p.reduce((s, j, i) => s + c[i][j], 0);

describe('solveAssignment', () => {
  test('matches brute force over all permutations (with ties, zeros and forbidden entries)', () => {
    const cell = fc.oneof(fc.constant(0), fc.constant(1), fc.constant(Infinity), fc.double({ min: 0, max: 100, noNaN: true }));
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 6 }).chain((n) => fc.array(fc.array(cell, { minLength: n, maxLength: n }), { minLength: n, maxLength: n })), (c) => {
        const best = Math.min(...permutations(c.length).map((p) => total(c, p)));
        if (!Number.isFinite(best)) {
          expect(() => solveAssignment(c)).toThrow(RangeError);
          return;
        }
        const p = solveAssignment(c);
        expect([...p].sort((a, b) => a - b)).toEqual(c.map((_, i) => i));
        expect(total(c, p)).toBeCloseTo(best, 9);
      }),
      { numRuns: 400 },
    );
  });
  test('rejects non-square and NaN input', () => {
    expect(() => solveAssignment([[1, 2]])).toThrow(RangeError);
    expect(() => solveAssignment([[NaN]])).toThrow(RangeError);
    expect(solveAssignment([])).toEqual([]);
  });
});
