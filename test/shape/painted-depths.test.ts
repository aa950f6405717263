import { describe, expect, test } from 'vitest';
import { paintedDepths } from '../../src/shape/painted-depths.js';
import { shapeFromPathData } from '../../src/svg/shape-from-path-data.js';
import { containsPoint } from '../../src/shape/contains-point.js';

const depths = (d: string, rule: 'nonzero' | 'evenodd' = 'nonzero') => paintedDepths(shapeFromPathData(d, rule)).contours.map((c) => c.depth);
const cw = (x: number, y: number, s: number) => `M${x} ${y}H${x + s}V${y + s}H${x}Z`;
const ccw = (x: number, y: number, s: number) => `M${x} ${y}V${y + s}H${x + s}V${y}Z`;

describe('paintedDepths', () => {
  test('nonzero: a same-winding inner contour is painted over (no hole), an opposite one is a hole', () => {
    expect(depths(cw(0, 0, 100) + cw(20, 20, 60))).toEqual([0, 0]);
    expect(depths(cw(0, 0, 100) + ccw(20, 20, 60))).toEqual([0, 1]);
  });
  test('an island in a hole is depth 2 whichever way it winds, as long as it is painted', () => {
    // outer +1, hole −1 (W = 0 inside), island winding −1 (W = −1: painted) or +1 (W = +1: painted)
    expect(depths(cw(0, 0, 100) + ccw(10, 10, 80) + ccw(40, 40, 20))).toEqual([0, 1, 2]);
    expect(depths(cw(0, 0, 100) + ccw(10, 10, 80) + cw(40, 40, 20))).toEqual([0, 1, 2]);
  });
  test('odd depth is exactly "not painted just inside", checked against the renderer rule on every fixture-like case', () => {
    const cases = [
      cw(0, 0, 100) + cw(20, 20, 60) + ccw(40, 40, 20),
      cw(0, 0, 100) + ccw(10, 10, 80) + ccw(40, 40, 20) + cw(45, 45, 10),
      ccw(0, 0, 100) + ccw(10, 10, 80) + cw(20, 20, 60),
    ];
    for (const d of cases) {
      const s = paintedDepths(shapeFromPathData(d));
      s.contours.forEach((c) => {
        // A point just inside the contour's first edge (the contours are axis-aligned squares).
        const x = c.points[0] + 0.5, y = c.points[1] + 0.5;
        expect(containsPoint(s.contours, x, y, 'nonzero'), d).toBe(c.depth % 2 === 0);
      });
    }
  });
  test('evenodd keeps the nesting depth', () => {
    expect(depths(cw(0, 0, 100) + cw(20, 20, 60), 'evenodd')).toEqual([0, 1]);
  });
});
