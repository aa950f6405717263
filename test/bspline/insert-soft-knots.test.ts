// insertSoftKnots (paper §5, docs/design.md §2): no span longer than L_max,
// ⌊L/L_max⌋ knots per long span at equal arc-length (or parameter) fractions, multiplicity 1, the
// curve unchanged; optional inflection knots.
import { Bezier } from 'bezier-js';
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import type { BSpline } from '../../src/bspline/bspline.js';
import { distinctKnots } from '../../src/bspline/distinct-knots.js';
import { evaluateAt } from '../../src/bspline/evaluate-at.js';
import { insertSoftKnots } from '../../src/bspline/insert-soft-knots.js';
import { DEFAULT_SOFT_KNOT_FRACTION } from '../../src/geom/tolerance.js';
import { spanArcLength } from '../../src/bspline/span-arc-length.js';
import { splineFromCubics } from '../../src/bspline/spline-from-cubics.js';
import { spanIndices, spanToCubic } from '../../src/bspline/spline-to-cubics.js';
import { cubicInflections } from '../../src/geom/cubic-turning.js';
import { arbBSpline, coordinateScale, domainSamples } from '../helpers/arbitraries.js';
import { expectClose } from '../helpers/expect-close.js';
import { glyphContours } from '../helpers/glyph-outlines.js';

function spanLengths(s: BSpline): { a: number; b: number; L: number }[] {
  return spanIndices(s).map((j) => ({ a: s.knots[j], b: s.knots[j + 1], L: spanArcLength(s, s.knots[j], s.knots[j + 1], 1e-12) }));
}

describe('insertSoftKnots(spline, lMax, options)', () => {
  test('leaves the curve unchanged, adds ⌊L/L_max⌋ simple knots per long span; by arc length none is longer than L_max', () => {
    fc.assert(
      fc.property(arbBSpline(), fc.double({ min: 0.02, max: 0.5, noNaN: true }), fc.constantFrom('arc-length' as const, 'parameter' as const), (s, frac, placement) => {
        const total = spanLengths(s).reduce((a, x) => a + x.L, 0);
        if (!(total > 1e-6)) return;
        const lMax = frac * total;
        // counts at a ratio within 1e-6 of an integer depend on the last digits of each length
        if (spanLengths(s).some((x) => Math.abs(x.L / lMax - Math.round(x.L / lMax)) < 1e-6 && x.L > lMax / 2)) return;
        const r = insertSoftKnots(s, lMax, { placement });
        const expected = spanLengths(s).reduce((a, x) => a + Math.floor((x.L / lMax) * (1 - 1e-12)), 0);
        expect(r.points.length / 2 - s.points.length / 2).toBe(expected);
        // arc-length pieces are placed to the default accuracy (1e-6 absolute); the paper's
        // uniform-in-parameter pieces can exceed L_max where the speed varies
        if (placement === 'arc-length') for (const x of spanLengths(r)) expect(x.L).toBeLessThanOrEqual(lMax + 2e-6);
        const tol = 1e-10 * coordinateScale(s.points);
        for (const u of domainSamples(s, 25)) expectClose(evaluateAt(r, u), evaluateAt(s, u), { abs: tol });
        // old knots keep their multiplicities; every new one is simple
        const before = distinctKnots(s), after = distinctKnots(r);
        for (let i = 0; i < after.u.length; i++) {
          const k = before.u.indexOf(after.u[i]);
          expect(after.mult[i]).toBe(k >= 0 ? before.mult[k] : 1);
        }
      }),
      { numRuns: 200 },
    );
  });

  test('arc-length placement cuts a long span into equal lengths; parameter placement into equal parameter steps', () => {
    const s = splineFromCubics({ closed: false, points: [0, 0, 0.2, 0, 0.4, 0, 10, 0] }).spline; // uneven speed
    const byLength = spanLengths(insertSoftKnots(s, 3, { accuracy: 1e-12 }));
    expect(byLength.length).toBe(4);
    for (const x of byLength) expectClose(x.L, 2.5, { abs: 1e-10 });
    const byParam = spanLengths(insertSoftKnots(s, 3, { placement: 'parameter' }));
    expect(byParam.length).toBe(4);
    const w = byParam[0].b - byParam[0].a;
    for (const x of byParam) expectClose(x.b - x.a, w, { rel: 1e-12 });
    expect(Math.max(...byParam.map((x) => x.L)) - Math.min(...byParam.map((x) => x.L))).toBeGreaterThan(1);
  });

  test('spans at most L_max long get no knot; exactly k·L_max gets k − 1 (k pieces of L_max)', () => {
    const s = splineFromCubics({ closed: false, points: [0, 0, 1, 0, 2, 0, 3, 0] }).spline;
    expect(insertSoftKnots(s, 3).points.length).toBe(8);
    expect(insertSoftKnots(s, 2.9).points.length / 2).toBe(5);
    const r = insertSoftKnots(s, 1);
    expect(r.points.length / 2).toBe(6);
    for (const x of spanLengths(r)) expectClose(x.L, 1, { abs: 1e-9 });
  });

  test('with inflections: every span of an S-curve has one sign of curvature', () => {
    const s = splineFromCubics({ closed: false, points: [0, 0, 1, 1, 2, -1, 3, 0] }).spline;
    const r = insertSoftKnots(s, 100, { inflections: true });
    expect(spanIndices(r).length).toBe(2);
    for (const j of spanIndices(r)) expect(cubicInflections(spanToCubic(r, j))).toEqual([]);
    // bezier-js agrees that the cut is at the inflection
    expectClose(r.knots[4], s.knots[4] / 2, { rel: 1e-12 });
    expect(new Bezier([0, 0, 1, 1, 2, -1, 3, 0]).inflections()).toEqual([0.5]);
  });

  test('real glyphs: at the default 10% of the extent, every span of Tinos "g" is ≤ L_max and the outline is unchanged', () => {
    for (const contour of glyphContours('tinos-g')) {
      const s = splineFromCubics(contour).spline;
      const lMax = DEFAULT_SOFT_KNOT_FRACTION * Math.max(1200, 1500);
      expect(lMax).toBe(150);
      const r = insertSoftKnots(s, lMax);
      for (const x of spanLengths(r)) expect(x.L).toBeLessThanOrEqual(lMax + 2e-6);
      for (const u of domainSamples(s, 50)) expectClose(evaluateAt(r, u), evaluateAt(s, u), { abs: 1e-9 });
    }
  });

  test('rejects a non-positive or infinite L_max, and does not mutate the input', () => {
    const s: BSpline = { knots: Object.freeze([0, 0, 0, 0, 1, 1, 1, 1]), points: Object.freeze([0, 0, 1, 0, 2, 0, 3, 0]) };
    expect(() => insertSoftKnots(s, 0)).toThrow(RangeError);
    expect(() => insertSoftKnots(s, Infinity)).toThrow(RangeError);
    expect(insertSoftKnots(s, 0.5).points.length / 2).toBe(9); // 3 = 6·0.5: five knots, six pieces
  });
});
