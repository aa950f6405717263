// bandAxis: which parts without a partner are straight bands (they are drawn in and out along
// their length at their own width) and which keep the uniform scaling (docs/design.md §6.4).
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { bandAxis } from '../../src/pair/band-axis.js';
import { prepareContour } from '../../src/prepare/prepare-contour.js';
import { paintedDepths } from '../../src/shape/painted-depths.js';
import { shapeFromPathData } from '../../src/svg/shape-from-path-data.js';

const prepared = (d: string) => prepareContour(paintedDepths(shapeFromPathData(d, 'nonzero', { closeSubpaths: true })).contours[0], 0, 0);
/** A w × L rectangle centred at (cx, cy), its length turned by `a` radians. */
const band = (cx: number, cy: number, L: number, w: number, a: number) => {
  const ux = Math.cos(a), uy = Math.sin(a), vx = -uy, vy = ux;
  const p = (s: number, r: number) => `${cx + s * ux + r * vx} ${cy + s * uy + r * vy}`;
  return `M${p(-L / 2, -w / 2)}L${p(L / 2, -w / 2)}L${p(L / 2, w / 2)}L${p(-L / 2, w / 2)}Z`;
};

describe('bandAxis', () => {
  test('a straight band at any angle: the unit direction across it (closed form: perpendicular to its length)', () => {
    fc.assert(fc.property(
      fc.double({ min: 0, max: Math.PI, noNaN: true }), fc.double({ min: 3.5, max: 40, noNaN: true }), fc.double({ min: 0.5, max: 5, noNaN: true }),
      (a, ratio, w) => {
        const n = bandAxis(prepared(band(50, -20, ratio * w, w, a)));
        expect(n).not.toBeNull();
        const [nx, ny] = n!;
        expect(Math.hypot(nx, ny)).toBeCloseTo(1, 9);
        // Perpendicular to the length (±).
        expect(Math.abs(nx * Math.cos(a) + ny * Math.sin(a))).toBeLessThan(1e-6);
      },
    ), { numRuns: 60, seed: 21 });
  });

  test('parts that are not straight bands: a square, a short bar, a disc, a ring, an L, an arc', () => {
    const circle = (r: number) => `M${r} 0A${r} ${r} 0 1 1 ${-r} 0A${r} ${r} 0 1 1 ${r} 0Z`;
    for (const d of [
      band(0, 0, 10, 10, 0.3), // a square
      band(0, 0, 3, 2, 0), // 1.5 widths long
      circle(5),
      'M0 0H10V2H2V10H0Z', // an L of 2-unit bars
      'M0 10A10 10 0 0 1 20 10H18A8 8 0 0 0 2 10Z', // a half ring (an arc band)
    ]) expect(bandAxis(prepared(d)), d).toBeNull();
  });
});
