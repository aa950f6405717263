// Tests of signedArea: closed forms (Green's theorem on lines, parabolas, the 4-arc circle),
// an independent quadrature oracle, and the orientation / translation relations.
import { describe, expect, test } from 'vitest';
import fc from 'fast-check';
import { signedArea } from '../../src/shape/signed-area.js';
import { flattenContour } from '../../src/shape/flatten-contour.js';
import type { CubicContour } from '../../src/shape/types.js';
import {
  KAPPA, circleContour, polygonContour, rectContour, reverseContour, shoelace, translateContour,
} from './contour-builders.js';

const coord = fc.double({ min: -1000, max: 1000, noNaN: true, noDefaultInfinity: true });

/** Random closed contour of 1–5 cubic segments, last end point = start. */
const arbClosedContour = fc
  .integer({ min: 1, max: 5 })
  .chain((n) => fc.array(coord, { minLength: 6 * n, maxLength: 6 * n }))
  .map((tail): CubicContour => {
    const points = [...tail.slice(-2), ...tail];
    return { closed: true, points };
  });

/** ½∫(x y′ − y x′) dt by 16-point Gauss–Legendre per segment (exact for the degree-5 integrand). */
function quadratureArea(c: CubicContour): number {
  // 8 nodes suffice for degree 15; use them on [0, 1].
  const nodes = [-0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
    0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363];
  const weights = [0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
    0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763];
  const p = c.points;
  let a = 0;
  for (let k = 0; k + 7 < p.length; k += 6) {
    for (let q = 0; q < 8; q++) {
      const t = (nodes[q] + 1) / 2, w = weights[q] / 2, mt = 1 - t;
      const b = [mt * mt * mt, 3 * mt * mt * t, 3 * mt * t * t, t * t * t];
      const db = [-3 * mt * mt, 3 * mt * mt - 6 * mt * t, 6 * mt * t - 3 * t * t, 3 * t * t];
      let x = 0, y = 0, dx = 0, dy = 0;
      for (let i = 0; i < 4; i++) {
        x += b[i] * p[k + 2 * i]; y += b[i] * p[k + 2 * i + 1];
        dx += db[i] * p[k + 2 * i]; dy += db[i] * p[k + 2 * i + 1];
      }
      a += (w * (x * dy - y * dx)) / 2;
    }
  }
  return a;
}

describe('signedArea', () => {
  test('signedArea(square) is its side squared, positive counter-clockwise in y-up axes', () => {
    expect(signedArea(rectContour(0, 0, 10, 10))).toBeCloseTo(100, 12);
    expect(signedArea(rectContour(0, 0, 10, 10, false))).toBeCloseTo(-100, 12);
  });

  test('signedArea(triangle) is ½·base·height (shoelace)', () => {
    expect(signedArea(polygonContour([0, 0, 6, 0, 2, 5]))).toBeCloseTo(15, 12);
  });

  test('signedArea(parabolic segment) is Archimedes\' 2/3 of the enclosing parallelogram', () => {
    // Quadratic (0,0) (1,2) (2,0) elevated to a cubic, then the chord back: the curve's apex is
    // at height 1, so the area is 2/3 · 2 · 1 = 4/3; the loop is clockwise in y-up axes.
    const c: CubicContour = {
      closed: true,
      points: [0, 0, 2 / 3, 4 / 3, 4 / 3, 4 / 3, 2, 0, 4 / 3, 0, 2 / 3, 0, 0, 0],
    };
    expect(signedArea(c)).toBeCloseTo(-4 / 3, 14);
  });

  test('signedArea(4-arc kappa circle) = (10 + 12κ − 3κ²)/5 · r², slightly above π r²', () => {
    // Closed form from the polynomial: one quarter arc (1,0) (1,κ) (κ,1) (0,1) with the centre
    // has 20·A = 6κ + 3 + 1 + 3(1 − κ²) + 3 + 6κ.
    const r = 37.5;
    const a = signedArea(circleContour(5, -7, r));
    const exact = ((10 + 12 * KAPPA - 3 * KAPPA * KAPPA) / 5) * r * r;
    expect(a).toBeCloseTo(exact, 9);
    expect(a / (Math.PI * r * r) - 1).toBeGreaterThan(2e-4); // the known 0.027 % excess
    expect(a / (Math.PI * r * r) - 1).toBeLessThan(3e-4);
  });

  test('signedArea(circle) matches the shoelace area of a fine flattening', () => {
    const c = circleContour(100, 200, 50);
    const pl = flattenContour(c, 1e-7);
    expect(Math.abs(signedArea(c) - shoelace(pl.vertices))).toBeLessThan(50 * 2 * Math.PI * 1e-7 * 2);
  });

  test('signedArea equals a Gauss–Legendre quadrature of ½∮(x dy − y dx) on random contours', () => {
    fc.assert(fc.property(arbClosedContour, (c) => {
      const scale = 1e6; // max |coord|²
      expect(Math.abs(signedArea(c) - quadratureArea(c))).toBeLessThan(1e-9 * scale);
    }));
  });

  test('signedArea(reverse(c)) = −signedArea(c)', () => {
    fc.assert(fc.property(arbClosedContour, (c) => {
      expect(Math.abs(signedArea(reverseContour(c)) + signedArea(c))).toBeLessThan(1e-9 * 1e6);
    }));
  });

  test('signedArea is invariant under translation', () => {
    fc.assert(fc.property(arbClosedContour, coord, coord, (c, dx, dy) => {
      expect(Math.abs(signedArea(translateContour(c, dx, dy)) - signedArea(c))).toBeLessThan(1e-8 * 4e6);
    }));
  });

  test('signedArea of an open contour or an empty one is 0', () => {
    expect(signedArea({ closed: false, points: [0, 0, 1, 0, 1, 1, 0, 1] })).toBe(0);
    expect(signedArea({ closed: true, points: [3, 4] })).toBe(0);
  });
});
