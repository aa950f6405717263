// findSpan: the half-open span rule, the closed rule at the right end, and end multiplicities
// above 4 (docs/design.md §2.2, where scipy's BSpline picks a degenerate span).
import { describe, expect, test } from 'vitest';
import { findSpan } from '../../src/bspline/find-span.js';

describe('findSpan(knots, n, u)', () => {
  // n = 7: knots k_{-2}..k_8 = K[0..10]; domain [K[3], K[7]] = [0, 3]
  const K = [0, 0, 0, 0, 1, 2, 2, 3, 3, 3, 3];
  const n = 7;

  test('returns the half-open span K[j] ≤ u < K[j+1] inside the domain', () => {
    expect(findSpan(K, n, 0)).toBe(3);
    expect(findSpan(K, n, 0.5)).toBe(3);
    expect(findSpan(K, n, 1)).toBe(4);
    expect(findSpan(K, n, 1.999)).toBe(4);
    expect(findSpan(K, n, 2)).toBe(6); // skips the degenerate span [K[5], K[6]] = [2, 2]
    expect(findSpan(K, n, 2.5)).toBe(6);
  });

  test('uses the closed span K[j] < u ≤ K[j+1] at the right end and for side "left"', () => {
    expect(findSpan(K, n, 3)).toBe(6);
    expect(findSpan(K, n, 2, 'left')).toBe(4);
    expect(findSpan(K, n, 1, 'left')).toBe(3);
    expect(findSpan(K, n, 0, 'left')).toBe(3); // no span ends at the left end: the half-open rule
  });

  test('clamps parameters outside the domain', () => {
    expect(findSpan(K, n, -5)).toBe(3);
    expect(findSpan(K, n, 7)).toBe(6);
  });

  test('end knots of multiplicity above 4 still give the span of positive length', () => {
    // multiplicity 6 at both ends (as after extra end insertions); n = 9, domain [K[3], K[9]]
    const K6 = [0, 0, 0, 0, 0, 0, 1, 2, 2, 2, 2, 2, 2];
    expect(findSpan(K6, 9, 0)).toBe(5);
    expect(findSpan(K6, 9, 2)).toBe(6);
    expect(findSpan(K6, 9, 1.5)).toBe(6);
  });

  test('every returned span has positive length and contains u', () => {
    const Ks = [-1, -1, -1, -1, 0, 0, 0, 0.5, 0.5, 2, 2, 2, 2, 2];
    const ns = Ks.length - 4;
    for (let u = -1; u <= 2; u += 0.0625) {
      for (const side of ['left', 'right'] as const) {
        const j = findSpan(Ks, ns, u, side);
        expect(Ks[j]).toBeLessThan(Ks[j + 1]);
        expect(u >= Ks[j] && u <= Ks[j + 1]).toBe(true);
      }
    }
  });

  test('throws RangeError on an empty domain', () => {
    expect(() => findSpan([1, 1, 1, 1, 1, 1, 1, 1], 4, 1)).toThrow(RangeError);
  });
});

import { distinctKnots } from '../../src/bspline/distinct-knots.js';

describe('distinctKnots(spline)', () => {
  test('lists the distinct domain knots with multiplicities, the ends counting 3', () => {
    const s = { knots: [0, 0, 0, 0, 0, 1, 2, 2, 3, 3, 3, 4, 4, 4, 4, 4], points: new Array(24).fill(0) };
    expect(distinctKnots(s)).toEqual({ u: [0, 1, 2, 3, 4], mult: [3, 1, 2, 3, 3] });
    expect(() => distinctKnots({ knots: [1, 1, 1, 1, 1, 1, 1, 1], points: new Array(8).fill(0) })).toThrow(RangeError);
  });
});
