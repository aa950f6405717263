// splineBounds / splineExtent: the tight box of the curve (not the control polygon), checked against
// dense sampling and bezier-js bbox().
import { Bezier } from 'bezier-js';
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { evaluateAt } from '../../src/bspline/evaluate-at.js';
import { splineBounds, splineExtent } from '../../src/bspline/spline-bounds.js';
import { splineFromCubics } from '../../src/bspline/spline-from-cubics.js';
import { spanIndices, spanToCubic } from '../../src/bspline/spline-to-cubics.js';
import { arbBSpline, coordinateScale, domainSamples } from '../helpers/arbitraries.js';
import { expectClose } from '../helpers/expect-close.js';

describe('splineBounds(spline)', () => {
  test('contains every curve point (dense sampling)', () => {
    fc.assert(
      fc.property(arbBSpline(), (s) => {
        const b = splineBounds(s);
        const tol = 1e-12 * coordinateScale(s.points);
        for (const u of domainSamples(s, 401)) {
          const [x, y] = evaluateAt(s, u);
          expect(x >= b.minX - tol && x <= b.maxX + tol && y >= b.minY - tol && y <= b.maxY + tol).toBe(true);
        }
      }),
      { numRuns: 100 },
    );
  });

  test('equals the union of bezier-js bbox() over the spans (generic splines)', () => {
    fc.assert(
      fc.property(arbBSpline({ degenerate: false }), (s) => {
        const b = splineBounds(s);
        let minX = Infinity, maxX = -Infinity, minY = Infinity, maxY = -Infinity;
        for (const j of spanIndices(s)) {
          const bb = new Bezier(spanToCubic(s, j)).bbox();
          minX = Math.min(minX, bb.x.min); maxX = Math.max(maxX, bb.x.max);
          minY = Math.min(minY, bb.y.min); maxY = Math.max(maxY, bb.y.max);
        }
        expectClose([b.minX, b.minY, b.maxX, b.maxY], [minX, minY, maxX, maxY], { abs: 1e-9 * coordinateScale(s.points) });
      }),
      { numRuns: 200 },
    );
  });

  test('a circle of kappa arcs spans ±1 exactly (the arcs meet the axes at their ends)', () => {
    const k = 0.5522847498307936;
    const s = splineFromCubics({ closed: true, points: [1, 0, 1, k, k, 1, 0, 1, -k, 1, -1, k, -1, 0, -1, -k, -k, -1, 0, -1, k, -1, 1, -k, 1, 0] }).spline;
    const b = splineBounds(s);
    expectClose([b.minX, b.minY, b.maxX, b.maxY], [-1, -1, 1, 1], { abs: 1e-15 });
    expectClose(splineExtent(s), 2, { abs: 1e-15 });
    // the control polygon is wider (±1 vs the handles at ±1 too here, but a bulging cubic is not)
    const bulge = splineFromCubics({ closed: false, points: [0, 0, 0, 4, 3, 4, 3, 0] }).spline;
    expectClose(splineBounds(bulge).maxY, 3, { abs: 1e-14 });
  });
});
