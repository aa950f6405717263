// Tests of containsPoint: the two SVG fill rules on nested and self-crossing outlines.
import { describe, expect, test } from 'vitest';
import fc from 'fast-check';
import { containsPoint } from '../../src/shape/contains-point.js';
import { flattenContour } from '../../src/shape/flatten-contour.js';
import type { Polyline } from '../../src/shape/polyline.js';
import { circleContour, polygonContour, rectContour, reverseContour } from './contour-builders.js';

describe('containsPoint', () => {
  const outer = circleContour(0, 0, 10);
  const innerSame = circleContour(0, 0, 5);
  const innerOpposite = reverseContour(innerSame);

  test('containsPoint: an annulus wound oppositely is a hole under both fill rules', () => {
    for (const rule of ['nonzero', 'evenodd'] as const) {
      expect(containsPoint([outer, innerOpposite], 0, 0, rule)).toBe(false);
      expect(containsPoint([outer, innerOpposite], 7.5, 0, rule)).toBe(true);
      expect(containsPoint([outer, innerOpposite], 11, 0, rule)).toBe(false);
    }
  });

  test('containsPoint: an annulus wound the same way is filled under nonzero, a hole under evenodd', () => {
    expect(containsPoint([outer, innerSame], 0, 0, 'nonzero')).toBe(true);
    expect(containsPoint([outer, innerSame], 0, 0, 'evenodd')).toBe(false);
  });

  test('containsPoint: the pentagram centre is inside under nonzero, outside under evenodd', () => {
    const v: number[] = [];
    for (let i = 0; i < 5; i++) {
      const a = Math.PI / 2 + (i * 4 * Math.PI) / 5;
      v.push(Math.cos(a), Math.sin(a));
    }
    const star = polygonContour(v);
    expect(containsPoint(star, 0, 0)).toBe(true);
    expect(containsPoint(star, 0, 0, 'evenodd')).toBe(false);
  });

  test('containsPoint agrees on a contour and on its flattening, away from the boundary', () => {
    const c = circleContour(3, 4, 20);
    const pl: Polyline = flattenContour(c, 1e-3);
    fc.assert(fc.property(fc.double({ min: -30, max: 30, noNaN: true }), fc.double({ min: -30, max: 30, noNaN: true }), (x, y) => {
      const d = Math.hypot(x - 3, y - 4);
      fc.pre(Math.abs(d - 20) > 0.1);
      expect(containsPoint(c, x, y)).toBe(d < 20);
      expect(containsPoint(pl, x, y)).toBe(d < 20);
    }));
  });

  test('containsPoint ignores open contours', () => {
    const open = { closed: false, points: rectContour(0, 0, 10, 10).points };
    expect(containsPoint(open, 5, 5)).toBe(false);
  });
});
