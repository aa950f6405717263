// Tests for contoursToPathData: exact format, number formatting (full precision and `digits`),
// argument validation, and round trips through parsePath.

import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import type { CubicContour } from '../../src/shape/types.js';
import { contoursToPathData, parsePath } from '../../src/svg/index.js';
import { expectSameContours } from './svg-test-utils.js';

const tri: CubicContour = { closed: true, points: [0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 0, 0] };

describe('contoursToPathData', () => {
  test('writes M, one C per segment and Z for closed contours', () => {
    expect(contoursToPathData([tri])).toBe('M 0 0 C 1 2 3 4 5 6 C 7 8 9 10 0 0 Z');
    expect(contoursToPathData([{ closed: false, points: [1, 1, 2, 2, 3, 3, 4, 4] }, tri]))
      .toBe('M 1 1 C 2 2 3 3 4 4 M 0 0 C 1 2 3 4 5 6 C 7 8 9 10 0 0 Z');
    expect(contoursToPathData([])).toBe('');
    expect(contoursToPathData([{ closed: true, points: [3, 4] }])).toBe('M 3 4 Z');
  });

  test('full precision: shortest round-trip decimal, −0 as 0, exponents kept valid for SVG', () => {
    const c: CubicContour = { closed: false, points: [-0, 0.1, 1 / 3, 1e21, 1e-7, -5e-324, 1.7976931348623157e308, 123.456] };
    expect(contoursToPathData([c])).toBe(
      'M 0 0.1 C 0.3333333333333333 1e+21 1e-7 -5e-324 1.7976931348623157e+308 123.456',
    );
  });

  test('digits: rounded to that many decimals, trailing zeros and −0 removed', () => {
    const c: CubicContour = { closed: false, points: [1.23456, -0.0001, 2.5, 10, 0.1 + 0.2, -1.005, 99.9999, 1e21] };
    // -1.005 is -1.00499999999999989… in binary, so it rounds to -1.00 at two places.
    expect(contoursToPathData([c], 2)).toBe('M 1.23 0 C 2.5 10 0.3 -1 100 1e+21');
    expect(contoursToPathData([c], 0)).toBe('M 1 0 C 3 10 0 -1 100 1e+21');
    expect(contoursToPathData([c], 6)).toBe('M 1.23456 -0.0001 C 2.5 10 0.3 -1.005 99.9999 1e+21');
    expect(contoursToPathData([{ closed: true, points: [-0, -0.4, 7, 7, 7, 7, -0, -0.4] }], 0)).toBe('M 0 0 C 7 7 7 7 0 0 Z');
  });

  test('digits: every number has at most `digits` decimals and is within half a unit of the last place', () => {
    fc.assert(fc.property(
      fc.array(fc.double({ min: -1e6, max: 1e6, noNaN: true }), { minLength: 8, maxLength: 8 }),
      fc.integer({ min: 0, max: 8 }),
      (pts, digits) => {
        const text = contoursToPathData([{ closed: false, points: pts }], digits);
        const nums = text.split(' ').filter((t) => t !== 'M' && t !== 'C');
        expect(nums).toHaveLength(8);
        nums.forEach((t, i) => {
          expect(t).toMatch(/^-?\d+(\.\d*[1-9])?$/);
          expect(t.split('.')[1]?.length ?? 0).toBeLessThanOrEqual(digits);
          expect(t).not.toBe('-0');
          const err = Math.abs(Number(t) - pts[i]);
          expect(err).toBeLessThanOrEqual(0.5 * 10 ** -digits * (1 + 1e-9) + Math.abs(pts[i]) * 1e-15);
        });
      }));
  });

  test('full precision round trip: parsePath(contoursToPathData(c)) === c for clean contours', () => {
    // Points on distinct integer-offset positions: no zero-length segments to drop.
    fc.assert(fc.property(
      fc.array(fc.tuple(fc.boolean(), fc.array(fc.double({ min: -1e9, max: 1e9, noNaN: true }), { minLength: 8, maxLength: 20 })), { minLength: 1, maxLength: 4 }),
      (raw) => {
        const contours: CubicContour[] = raw.map(([closed, xs]) => {
          const n = Math.floor((xs.length - 2) / 6);
          const points = xs.slice(0, 2 + 6 * n).map((v, i) => v + 1e10 * (i >> 1)); // distinct points
          if (closed) { points[points.length - 2] = points[0]; points[points.length - 1] = points[1]; }
          return { closed, points };
        });
        expectSameContours(parsePath(contoursToPathData(contours)), contours);
      }));
  });

  test('rejects bad digits and contours that path data cannot express', () => {
    for (const d of [-1, 1.5, 101, NaN, Infinity]) {
      expect(() => contoursToPathData([tri], d)).toThrow(RangeError);
    }
    expect(() => contoursToPathData([{ closed: false, points: [0, 0, 1] }])).toThrow(RangeError);
    expect(() => contoursToPathData([{ closed: false, points: [] }])).toThrow(RangeError);
    expect(() => contoursToPathData([{ closed: false, points: [0, 0, 1, 1, 2, 2, NaN, 3] }])).toThrow(/points\[6\]/);
    expect(() => contoursToPathData([{ closed: false, points: [0, Infinity] }])).toThrow(RangeError);
  });

  test('does not modify its input', () => {
    const c = { closed: true, points: Object.freeze([...tri.points]) };
    contoursToPathData([c], 3);
    expect(c.points).toEqual(tri.points);
  });
});
