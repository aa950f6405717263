// classifySegmentPair: textbook configurations, symmetries, monotonicity in τ, and at τ = 0 the
// exact (BigInt) segment-intersection oracle on degenerate small-integer input.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { classifySegmentPair } from '../../src/analyze/classify-segment-pair.js';
import { exactProperCrossing, exactSegmentsMeet } from './exact.js';

type Seg8 = readonly [number, number, number, number, number, number, number, number];
const rel = (s: Seg8, tol: number) => classifySegmentPair(s[0], s[1], s[2], s[3], s[4], s[5], s[6], s[7], tol);

const small = fc.integer({ min: -4, max: 4 });
const smallSegs = fc.tuple(small, small, small, small, small, small, small, small);
// (orient2d's contract excludes underflowing products: no coordinate below 1e-100 but 0.)
const generic = fc.double({ min: -10, max: 10, noNaN: true, noDefaultInfinity: true }).map((x) => (Math.abs(x) < 1e-100 ? 0 : x));
const genericSegs = fc.tuple(generic, generic, generic, generic, generic, generic, generic, generic);
const anySegs = fc.oneof(smallSegs, genericSegs);
const tols = fc.constantFrom(0, 1e-9, 0.01, 0.3, 1);

describe('classifySegmentPair', () => {
  test('an X is a crossing; a T, a shared end point and a collinear overlap are contacts', () => {
    expect(rel([0, 0, 2, 2, 0, 2, 2, 0], 0)).toBe('crossing');
    expect(rel([0, 0, 2, 2, 0, 2, 2, 0], 0.1)).toBe('crossing');
    expect(rel([0, 0, 2, 0, 1, 0, 1, 3], 0)).toBe('contact'); // T: end point on the other
    expect(rel([0, 0, 2, 0, 2, 0, 3, 5], 0)).toBe('contact'); // shared end point
    expect(rel([0, 0, 2, 0, 1, 0, 3, 0], 0)).toBe('contact'); // collinear overlap
    expect(rel([0, 0, 2, 0, 2, 0, 3, 0], 0)).toBe('contact'); // collinear, touching end to end
    expect(rel([0, 0, 1, 0, 2, 0, 3, 0], 0)).toBe('apart'); // collinear, disjoint
    expect(rel([0, 0, 1, 1, 0, 2, 2, 2], 0)).toBe('apart');
  });

  test('near misses and shallow crossings at a tolerance', () => {
    expect(rel([0, 0, 2, 0, 0, 0.5, 2, 0.5], 1)).toBe('contact'); // parallel, 0.5 apart
    expect(rel([0, 0, 2, 0, 0, 0.5, 2, 0.5], 0.1)).toBe('apart');
    // Crosses, but an end point is only 0.05 past the other's line: within τ = 0.1.
    expect(rel([0, 0, 2, 0, 1, -0.05, 1, 3], 0.1)).toBe('contact');
    expect(rel([0, 0, 2, 0, 1, -0.05, 1, 3], 0.01)).toBe('crossing');
    // Zero-length segments are points.
    expect(rel([1, 0, 1, 0, 0, 0, 2, 0], 0)).toBe('contact');
    expect(rel([1, 0.5, 1, 0.5, 0, 0, 2, 0], 0.1)).toBe('apart');
    expect(rel([1, 0.05, 1, 0.05, 0, 0, 2, 0], 0.1)).toBe('contact');
  });

  test('symmetric: swapping the segments or reversing either does not change the relation', () => {
    fc.assert(fc.property(anySegs, tols, (s, tol) => {
      const [ax, ay, bx, by, cx, cy, dx, dy] = s;
      const r = rel(s, tol);
      expect(rel([cx, cy, dx, dy, ax, ay, bx, by], tol)).toBe(r);
      expect(rel([bx, by, ax, ay, cx, cy, dx, dy], tol)).toBe(r);
      expect(rel([ax, ay, bx, by, dx, dy, cx, cy], tol)).toBe(r);
    }), { numRuns: 3000 });
  });

  test('at τ = 0 it is the exact intersection test (BigInt oracle), on degenerate input', () => {
    fc.assert(fc.property(anySegs, (s) => {
      const r = rel(s, 0);
      expect(r === 'crossing').toBe(exactProperCrossing(s));
      expect(r !== 'apart').toBe(exactSegmentsMeet(s));
    }), { numRuns: 5000 });
  });

  test('monotone in τ: a larger τ never turns a near pair apart, nor a contact into a crossing', () => {
    const order = { apart: 0, crossing: 1, contact: 2 } as const;
    fc.assert(fc.property(anySegs, tols, tols, (s, t1, t2) => {
      const [lo, hi] = t1 <= t2 ? [t1, t2] : [t2, t1];
      const a = rel(s, lo), b = rel(s, hi);
      if (a !== 'apart') expect(b).not.toBe('apart');
      if (b === 'crossing') expect(a).toBe('crossing');
      expect(order[b] >= order[a] || (a === 'crossing' && b === 'contact') || a === b).toBe(true);
    }), { numRuns: 3000 });
  });

  test('contact at τ means within τ: the segments are within τ of each other (sampled distance)', () => {
    fc.assert(fc.property(genericSegs, tols, (s, tol) => {
      const r = rel(s, tol);
      // Distance between the segments by dense sampling of both (an upper bound on the true distance).
      let best = Infinity;
      for (let i = 0; i <= 40; i++) {
        const u = i / 40;
        const px = s[0] + u * (s[2] - s[0]), py = s[1] + u * (s[3] - s[1]);
        for (let j = 0; j <= 40; j++) {
          const v = j / 40;
          best = Math.min(best, Math.hypot(px - s[4] - v * (s[6] - s[4]), py - s[5] - v * (s[7] - s[5])));
        }
      }
      const spacing = Math.max(Math.hypot(s[2] - s[0], s[3] - s[1]), Math.hypot(s[6] - s[4], s[7] - s[5])) / 40;
      if (r === 'apart') expect(best).toBeGreaterThan(tol - 1e-12);
      else expect(best).toBeLessThanOrEqual(tol + spacing + 1e-12);
    }), { numRuns: 1000 });
  });
});
