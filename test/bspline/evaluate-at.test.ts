// evaluateAt / derivativeAt: de Boor against an independent oracle (the Cox–de Boor basis
// recursion), exact ends, and one-sided derivatives at C0 knots.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import type { BSpline } from '../../src/bspline/bspline.js';
import { derivativeAt, evaluateAt } from '../../src/bspline/evaluate-at.js';
import { insertKnot } from '../../src/bspline/insert-knot.js';
import { spanToCubic } from '../../src/bspline/spline-to-cubics.js';
import { arbBSpline, arbDomainParam, coordinateScale, domainSamples } from '../helpers/arbitraries.js';
import { expectClose } from '../helpers/expect-close.js';

/** Cox–de Boor basis N_{i,p}(u) with the half-open convention; the right end uses the last span. */
function basis(K: readonly number[], i: number, p: number, u: number, lastSpan: number): number {
  if (p === 0) {
    if (K[i] <= u && u < K[i + 1]) return 1;
    return i === lastSpan && u === K[i + 1] ? 1 : 0;
  }
  let v = 0;
  const d1 = K[i + p] - K[i];
  const d2 = K[i + p + 1] - K[i + 1];
  if (d1 > 0) v += ((u - K[i]) / d1) * basis(K, i, p - 1, u, lastSpan);
  if (d2 > 0) v += ((K[i + p + 1] - u) / d2) * basis(K, i + 1, p - 1, u, lastSpan);
  return v;
}

function coxDeBoor(s: BSpline, u: number): [number, number] {
  const n = s.points.length / 2;
  let last = n - 1;
  while (!(s.knots[last] < s.knots[last + 1])) last--;
  let x = 0, y = 0;
  for (let i = 0; i < n; i++) {
    const b = basis(s.knots, i, 3, u, last);
    x += b * s.points[2 * i];
    y += b * s.points[2 * i + 1];
  }
  return [x, y];
}

describe('evaluateAt(spline, u)', () => {
  test('agrees with the Cox–de Boor basis recursion (random splines with repeated knots)', () => {
    fc.assert(
      fc.property(arbBSpline(), (s) => {
        const tol = 1e-11 * coordinateScale(s.points);
        for (const u of domainSamples(s, 17)) expectClose(evaluateAt(s, u), coxDeBoor(s, u), { abs: tol }, `u = ${u}`);
      }),
      { numRuns: 200 },
    );
  });

  test('is exact at the clamped ends: C(K[3]) = P_1 and C(K[n]) = P_n', () => {
    fc.assert(
      fc.property(arbBSpline(), (s) => {
        const n = s.points.length / 2;
        // === on each coordinate: bit for bit, except that −0 and +0 count as equal
        const a = evaluateAt(s, s.knots[3]);
        const b = evaluateAt(s, s.knots[n]);
        expect(a[0] === s.points[0] && a[1] === s.points[1]).toBe(true);
        expect(b[0] === s.points[2 * n - 2] && b[1] === s.points[2 * n - 1]).toBe(true);
      }),
      { numRuns: 100 },
    );
  });

  test('evaluates correctly at both ends when the end knots have multiplicity above 4', () => {
    // The scipy pitfall of docs/design.md §2.2: extra end insertions make the end spans degenerate.
    fc.assert(
      fc.property(arbBSpline(), fc.integer({ min: 1, max: 3 }), (s, extra) => {
        const n = s.points.length / 2;
        let t = s;
        for (let k = 0; k < extra; k++) t = insertKnot(insertKnot(t, t.knots[3]), t.knots[t.points.length / 2]);
        const tol = 1e-11 * coordinateScale(s.points);
        expectClose(evaluateAt(t, s.knots[3]), [s.points[0], s.points[1]], { abs: tol });
        expectClose(evaluateAt(t, s.knots[n]), [s.points[2 * n - 2], s.points[2 * n - 1]], { abs: tol });
        for (const u of domainSamples(s, 9)) expectClose(evaluateAt(t, u), evaluateAt(s, u), { abs: tol });
      }),
      { numRuns: 100 },
    );
  });

  test('clamps parameters outside the domain', () => {
    const s: BSpline = { knots: [0, 0, 0, 0, 1, 1, 1, 1], points: [0, 0, 1, 2, 3, 2, 4, 0] };
    expect(evaluateAt(s, -1)).toEqual([0, 0]);
    expect(evaluateAt(s, 2)).toEqual([4, 0]);
  });
});

describe('derivativeAt(spline, u, { side })', () => {
  test('matches a central difference inside spans', () => {
    fc.assert(
      fc.property(arbBSpline({ degenerate: false }), fc.double({ min: 0.05, max: 0.95, noNaN: true }), (s, w) => {
        const n = s.points.length / 2;
        const K = s.knots;
        // a point inside a span of length ≥ 0.05
        let j = 3;
        for (let m = 3; m < n; m++) if (K[m + 1] - K[m] > K[j + 1] - K[j]) j = m;
        const u = K[j] + w * (K[j + 1] - K[j]);
        const h = 1e-5 * (K[j + 1] - K[j]);
        const [xp, yp] = evaluateAt(s, u + h);
        const [xm, ym] = evaluateAt(s, u - h);
        const d = derivativeAt(s, u);
        const scale = coordinateScale(s.points) / (K[j + 1] - K[j]);
        expectClose(d, [(xp - xm) / (2 * h), (yp - ym) / (2 * h)], { abs: 1e-5 * scale });
      }),
      { numRuns: 100 },
    );
  });

  test('gives the two one-sided derivatives at a C0 knot: 3(Q3 − Q2)/Δ on the left, 3(Q1 − Q0)/Δ on the right', () => {
    // two Béziers meeting at a corner (triple knot at 2)
    const s: BSpline = {
      knots: [0, 0, 0, 0, 2, 2, 2, 5, 5, 5, 5],
      points: [0, 0, 1, 1, 2, 1, 3, 0, 4, 2, 5, 3, 6, 0],
    };
    const left = spanToCubic(s, 3);
    const right = spanToCubic(s, 6);
    expectClose(derivativeAt(s, 2, { side: 'left' }), [(3 * (left[6] - left[4])) / 2, (3 * (left[7] - left[5])) / 2], { abs: 1e-14 });
    expectClose(derivativeAt(s, 2, { side: 'right' }), [(3 * (right[2] - right[0])) / 3, (3 * (right[3] - right[1])) / 3], { abs: 1e-14 });
    expectClose(derivativeAt(s, 2), derivativeAt(s, 2, { side: 'right' }), { abs: 0 });
    // at the domain ends only one side exists
    expectClose(derivativeAt(s, 0, { side: 'left' }), [1.5, 1.5], { abs: 1e-14 });
    expectClose(derivativeAt(s, 5, { side: 'right' }), [1, -3], { abs: 1e-14 });
  });

  test('agrees from both sides at knots of multiplicity 1 and 2', () => {
    const s: BSpline = { knots: [0, 0, 0, 0, 1, 2, 2, 3, 3, 3, 3], points: [0, 0, 1, 3, 2, -1, 4, 4, 5, 0, 7, 1, 8, 3] };
    for (const u of [1, 2]) expectClose(derivativeAt(s, u, { side: 'left' }), derivativeAt(s, u, { side: 'right' }), { abs: 1e-12 });
  });

  test('property: one-sided derivatives at a random domain parameter are finite', () => {
    fc.assert(
      fc.property(arbBSpline().chain((s) => fc.tuple(fc.constant(s), arbDomainParam(s))), ([s, u]) => {
        for (const side of ['left', 'right'] as const) {
          const d = derivativeAt(s, u, { side });
          expect(Number.isFinite(d[0]) && Number.isFinite(d[1])).toBe(true);
        }
      }),
      { numRuns: 200 },
    );
  });
});
