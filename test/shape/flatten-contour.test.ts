// Tests of flattenContour: the flatness bound as an accuracy sweep, exact end points, lines.
import { describe, expect, test } from 'vitest';
import { flattenContour } from '../../src/shape/flatten-contour.js';
import type { CubicContour } from '../../src/shape/types.js';
import { circleContour, pointOnSegment, polygonContour, segmentCount } from './contour-builders.js';

function distanceToPolyline(v: readonly number[], x: number, y: number): number {
  let best = Infinity;
  for (let i = 0; i + 3 < v.length; i += 2) {
    const ax = v[i], ay = v[i + 1], dx = v[i + 2] - ax, dy = v[i + 3] - ay;
    const l2 = dx * dx + dy * dy;
    const t = l2 > 0 ? Math.min(1, Math.max(0, ((x - ax) * dx + (y - ay) * dy) / l2)) : 0;
    best = Math.min(best, Math.hypot(ax + t * dx - x, ay + t * dy - y));
  }
  return best;
}

const wiggly: CubicContour = {
  closed: false,
  points: [0, 0, 300, 400, -200, 500, 100, 100, 150, 0, 400, 50, 420, 300],
};

describe('flattenContour', () => {
  for (const tol of [1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6]) {
    test(`flattenContour(c, ${tol}) keeps every curve point within ${tol} of the polyline`, () => {
      for (const c of [wiggly, circleContour(0, 0, 250)]) {
        const v = flattenContour(c, tol).vertices;
        for (let s = 0; s < segmentCount(c); s++) {
          for (let q = 0; q <= 64; q++) {
            const [x, y] = pointOnSegment(c, s, q / 64);
            expect(distanceToPolyline(v, x, y)).toBeLessThanOrEqual(tol * (1 + 1e-9));
          }
        }
      }
    });
  }

  test('flattenContour passes through every segment end point, starts at the start, closes exactly', () => {
    const c = circleContour(10, 20, 30);
    const pl = flattenContour(c, 0.01);
    expect(pl.closed).toBe(true);
    const v = pl.vertices;
    expect([v[0], v[1]]).toEqual([c.points[0], c.points[1]]);
    expect([v[v.length - 2], v[v.length - 1]]).toEqual([v[0], v[1]]);
    for (let s = 1; s <= 4; s++) {
      const x = c.points[6 * s], y = c.points[6 * s + 1];
      let found = false;
      for (let i = 0; i < v.length; i += 2) if (v[i] === x && v[i + 1] === y) found = true;
      expect(found).toBe(true);
    }
  });

  test('flattenContour turns lines elevated to cubics into single edges', () => {
    const pl = flattenContour(polygonContour([0, 0, 10, 0, 10, 10, 0, 10]), 1e-9);
    expect(pl.vertices).toEqual([0, 0, 10, 0, 10, 10, 0, 10, 0, 0]);
  });

  test('flattenContour needs about √(1/tolerance) more vertices as the tolerance shrinks', () => {
    const c = circleContour(0, 0, 100);
    const n1 = flattenContour(c, 1e-2).vertices.length;
    const n2 = flattenContour(c, 1e-4).vertices.length;
    expect(n2 / n1).toBeGreaterThan(5);
    expect(n2 / n1).toBeLessThan(20);
  });

  test('flattenContour rejects a non-positive tolerance with a RangeError', () => {
    expect(() => flattenContour(wiggly, 0)).toThrow(RangeError);
    expect(() => flattenContour(wiggly, Number.NaN)).toThrow(RangeError);
  });

  test('flattenContour terminates on non-finite input', () => {
    const pl = flattenContour({ closed: false, points: [0, 0, Number.NaN, 1, 2, Infinity, 3, 3] }, 0.1);
    expect(pl.vertices.length).toBeLessThan(2 ** 20);
  });
});
