// spanArcLength / splineArcLength / paramAtLength on whole splines: additivity, invariance under
// knot insertion, the sum of the Bézier pieces, closed forms, and the inverse's accuracy contract.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import type { BSpline } from '../../src/bspline/bspline.js';
import { derivativeAt } from '../../src/bspline/evaluate-at.js';
import { insertKnots } from '../../src/bspline/insert-knot.js';
import { paramAtLength } from '../../src/bspline/param-at-length.js';
import { spanArcLength, splineArcLength } from '../../src/bspline/span-arc-length.js';
import { splineFromCubics } from '../../src/bspline/spline-from-cubics.js';
import { spanIndices, spanToCubic } from '../../src/bspline/spline-to-cubics.js';
import { cubicArcLength } from '../../src/geom/cubic-arc-length.js';
import { arbBSpline, arbDomainParam } from '../helpers/arbitraries.js';
import { expectClose } from '../helpers/expect-close.js';

const withTwoParams = arbBSpline().chain((s) => fc.tuple(fc.constant(s), arbDomainParam(s), arbDomainParam(s)));

describe('spanArcLength(spline, a, b, accuracy)', () => {
  test('adds up: L(a, c) = L(a, b) + L(b, c), and is antisymmetric', () => {
    fc.assert(
      fc.property(withTwoParams, ([s, p, q]) => {
        const n = s.points.length / 2;
        const a = s.knots[3], z = s.knots[n];
        const acc = 1e-9;
        expectClose(spanArcLength(s, a, p, acc) + spanArcLength(s, p, z, acc), splineArcLength(s, acc), { abs: 3 * acc });
        expectClose(spanArcLength(s, p, q, acc), -spanArcLength(s, q, p, acc), { abs: 0 });
      }),
      { numRuns: 150 },
    );
  });

  test('equals the sum of its Bézier pieces and is unchanged by knot insertion', () => {
    fc.assert(
      fc.property(arbBSpline().chain((s) => fc.tuple(fc.constant(s), fc.array(arbDomainParam(s), { maxLength: 5 }))), ([s, us]) => {
        const acc = 1e-9;
        const pieces = spanIndices(s).reduce((sum, j) => sum + cubicArcLength(spanToCubic(s, j), 0, 1, 1e-12), 0);
        expectClose(splineArcLength(s, acc), pieces, { abs: 2 * acc });
        expectClose(splineArcLength(insertKnots(s, us), acc), pieces, { abs: 2 * acc });
      }),
      { numRuns: 150 },
    );
  });

  test('closed forms: a straight spline with uneven knots has its chord length; a 4-arc circle ≈ 2π', () => {
    const line: BSpline = { knots: [0, 0, 0, 0, 0.1, 5, 5, 5, 5], points: [0, 0, 0.5, 0, 1, 0, 7, 0, 10, 0] };
    expectClose(splineArcLength(line, 1e-12), 10, { abs: 1e-12 });
    expectClose(spanArcLength(line, 0, 0.1, 1e-12) + spanArcLength(line, 0.1, 5, 1e-12), 10, { abs: 1e-12 });
    const k = 0.5522847498307936;
    const circle = splineFromCubics({ closed: true, points: [1, 0, 1, k, k, 1, 0, 1, -k, 1, -1, k, -1, 0, -1, -k, -k, -1, 0, -1, k, -1, 1, -k, 1, 0] }).spline;
    // a standard-kappa arc overshoots the radius by at most 2.7e-4, so its length is slightly > π/2
    const L = splineArcLength(circle, 1e-12);
    expect(L).toBeGreaterThan(2 * Math.PI);
    expect(L - 2 * Math.PI).toBeLessThan(2.7e-4 * 2 * Math.PI);
    expectClose(L / 4, cubicArcLength([1, 0, 1, k, k, 1, 0, 1], 0, 1, 1e-13), { abs: 1e-12 });
  });

  test('clamps to the domain and rejects a non-positive accuracy', () => {
    const s: BSpline = { knots: [0, 0, 0, 0, 1, 1, 1, 1], points: [0, 0, 1, 0, 2, 0, 3, 0] };
    expectClose(spanArcLength(s, -5, 5), 3, { abs: 1e-9 });
    expect(spanArcLength(s, 2, 3)).toBe(0);
    expect(() => spanArcLength(s, 0, 1, 0)).toThrow(RangeError);
  });
});

describe('paramAtLength(spline, s, accuracy)', () => {
  test('inverts spanArcLength to the accuracy: |L(K[3], u(s)) − s| ≤ accuracy', () => {
    fc.assert(
      fc.property(arbBSpline(), fc.double({ min: 0, max: 1, noNaN: true }), fc.integer({ min: 3, max: 10 }), (s, w, e) => {
        const accuracy = 10 ** -e;
        const n = s.points.length / 2;
        const L = splineArcLength(s, 1e-12);
        const u = paramAtLength(s, w * L, accuracy);
        expect(u >= s.knots[3] && u <= s.knots[n]).toBe(true);
        // where a tiny span is traversed fast, u's own rounding (an ulp) can be worth more than accuracy
        const [dx, dy] = derivativeAt(s, u);
        const quantum = 4 * Math.hypot(dx, dy) * Number.EPSILON * Math.max(Math.abs(u), 1e-300);
        expect(Math.abs(spanArcLength(s, s.knots[3], u, 1e-12) - w * L)).toBeLessThanOrEqual(accuracy + 1e-11 + quantum);
      }),
      { numRuns: 200 },
    );
  });

  test('is monotone and clamps to the domain ends', () => {
    const s: BSpline = { knots: [0, 0, 0, 0, 1, 2, 2, 2, 2], points: [0, 0, 1, 3, 4, 3, 5, 0, 2, -1] };
    const L = splineArcLength(s);
    let prev = -Infinity;
    for (let k = 0; k <= 20; k++) {
      const u = paramAtLength(s, (L * k) / 20);
      expect(u).toBeGreaterThanOrEqual(prev);
      prev = u;
    }
    expect(paramAtLength(s, -1)).toBe(0);
    expect(paramAtLength(s, L + 1)).toBe(2);
  });
});
