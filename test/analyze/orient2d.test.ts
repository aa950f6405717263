// orient2d: the sign must be exact. Oracle: the same determinant in BigInt arithmetic on the
// doubles' exact values, on random, nearly collinear, exactly collinear and far-off-origin triples.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { orient2d } from '../../src/analyze/orient2d.js';
import { exactOrientSign } from './exact.js';

const sign = (x: number) => (x > 0 ? 1 : x < 0 ? -1 : 0);
// orient2d's contract excludes products that underflow: no coordinate below 1e-100 but 0.
const coord = fc.double({ min: -1e6, max: 1e6, noNaN: true, noDefaultInfinity: true }).map((x) => (Math.abs(x) < 1e-100 ? 0 : x));

/** Three points nearly on a line: c = a + s·(b − a) rounded, then nudged by a few ulps. */
const nearlyCollinear = fc
  .record({ a: fc.tuple(coord, coord), b: fc.tuple(coord, coord), s: fc.double({ min: -2, max: 3, noNaN: true }), ux: fc.integer({ min: -3, max: 3 }), uy: fc.integer({ min: -3, max: 3 }), offset: fc.constantFrom(0, 1, 1e3, 1e8, 1e12) })
  .map(({ a, b, s, ux, uy, offset }) => {
    const ax = a[0] + offset, ay = a[1] + offset, bx = b[0] + offset, by = b[1] + offset;
    let cx = ax + s * (bx - ax), cy = ay + s * (by - ay);
    for (let k = 0; k < Math.abs(ux); k++) cx = ux > 0 ? nextUp(cx) : -nextUp(-cx);
    for (let k = 0; k < Math.abs(uy); k++) cy = uy > 0 ? nextUp(cy) : -nextUp(-cy);
    const clamp = (x: number) => (Math.abs(x) < 1e-100 ? 0 : x);
    return [ax, ay, bx, by, clamp(cx), clamp(cy)] as const;
  });

function nextUp(x: number): number {
  if (x === 0) return Number.MIN_VALUE;
  const view = new DataView(new ArrayBuffer(8));
  view.setFloat64(0, x);
  const bits = view.getBigUint64(0);
  view.setBigUint64(0, x > 0 ? bits + 1n : bits - 1n);
  return view.getFloat64(0);
}

describe('orient2d', () => {
  test('textbook cases: left turn positive, right turn negative, collinear zero', () => {
    expect(orient2d(0, 0, 1, 0, 0, 1)).toBe(1);
    expect(orient2d(0, 0, 1, 0, 0, -1)).toBe(-1);
    expect(sign(orient2d(0, 0, 1, 1, 2, 2))).toBe(0);
    expect(sign(orient2d(0, 0, 0, 0, 5, 7))).toBe(0);
  });

  test('value is twice the signed triangle area when well conditioned', () => {
    expect(orient2d(1, 1, 4, 1, 1, 5)).toBe(12);
  });

  test('the classic failure of the naive determinant: points near (0.5, 0.5) on y = x', () => {
    // Kettner et al., "Classroom examples of robustness problems in geometric computations"
    // (2008): the naive formula gives inconsistent signs on this grid; the predicate must agree
    // with exact arithmetic everywhere.
    const u = 2 ** -53;
    for (let i = 0; i < 64; i++) {
      for (let j = 0; j < 64; j++) {
        const px = 0.5 + i * u, py = 0.5 + j * u;
        expect(sign(orient2d(px, py, 12, 12, 24, 24))).toBe(exactOrientSign(px, py, 12, 12, 24, 24));
      }
    }
  });

  test('random triples: sign equals the exact BigInt sign', () => {
    fc.assert(fc.property(coord, coord, coord, coord, coord, coord, (ax, ay, bx, by, cx, cy) => {
      expect(sign(orient2d(ax, ay, bx, by, cx, cy))).toBe(exactOrientSign(ax, ay, bx, by, cx, cy));
    }), { numRuns: 2000 });
  });

  test('nearly collinear triples, far from the origin too: sign equals the exact sign', () => {
    fc.assert(fc.property(nearlyCollinear, ([ax, ay, bx, by, cx, cy]) => {
      expect(sign(orient2d(ax, ay, bx, by, cx, cy))).toBe(exactOrientSign(ax, ay, bx, by, cx, cy));
    }), { numRuns: 5000 });
  });

  test('exactly collinear small-integer triples give 0; swapping two points negates', () => {
    fc.assert(fc.property(fc.integer({ min: -50, max: 50 }), fc.integer({ min: -50, max: 50 }), fc.integer({ min: -50, max: 50 }), fc.integer({ min: -50, max: 50 }), fc.integer({ min: -4, max: 4 }), (ax, ay, dx, dy, k) => {
      expect(sign(orient2d(ax, ay, ax + dx, ay + dy, ax + k * dx, ay + k * dy))).toBe(0);
    }));
    fc.assert(fc.property(nearlyCollinear, ([ax, ay, bx, by, cx, cy]) => {
      expect(sign(orient2d(bx, by, ax, ay, cx, cy))).toBe(-sign(orient2d(ax, ay, bx, by, cx, cy)) || 0);
      expect(sign(orient2d(bx, by, cx, cy, ax, ay))).toBe(sign(orient2d(ax, ay, bx, by, cx, cy)));
    }), { numRuns: 2000 });
  });
});
