// splineToCubics / spanToCubic: Bézier extraction agrees with the paper's printed eqs. 1–4, with de
// Boor evaluation, and collapses degenerate spans to the point of eq. 5.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import type { BSpline } from '../../src/bspline/bspline.js';
import { evaluateAt } from '../../src/bspline/evaluate-at.js';
import { insertKnot } from '../../src/bspline/insert-knot.js';
import { spanIndices, spanToCubic, splineToCubics } from '../../src/bspline/spline-to-cubics.js';
import { cubicPoint } from '../../src/geom/cubic.js';
import { arbBSpline, coordinateScale } from '../helpers/arbitraries.js';
import { expectClose } from '../helpers/expect-close.js';

/** The paper's eqs. 1–4 verbatim for segment i (1-based): k_m = K[m+2], P_j = P[j−1]. */
function paperSegment(s: BSpline, i: number): number[] {
  const k = (m: number) => s.knots[m + 2];
  const P = (j: number, c: number) => s.points[2 * (j - 1) + c];
  const out: number[] = [];
  const q = [0, 0, 0, 0, 0, 0, 0, 0];
  for (let c = 0; c < 2; c++) {
    const Q1 = ((k(i + 2) - k(i)) * P(i + 1, c) + (k(i) - k(i - 1)) * P(i + 2, c)) / (k(i + 2) - k(i - 1));
    const Q0 =
      ((k(i + 1) - k(i)) / (k(i + 1) - k(i - 1))) * (((k(i + 1) - k(i)) * P(i, c) + (k(i) - k(i - 2)) * P(i + 1, c)) / (k(i + 1) - k(i - 2))) +
      ((k(i) - k(i - 1)) / (k(i + 1) - k(i - 1))) * Q1;
    const Q2 = ((k(i + 2) - k(i + 1)) * P(i + 1, c) + (k(i + 1) - k(i - 1)) * P(i + 2, c)) / (k(i + 2) - k(i - 1));
    const Q3 =
      ((k(i + 1) - k(i)) / (k(i + 2) - k(i))) * (((k(i + 3) - k(i + 1)) * P(i + 2, c) + (k(i + 1) - k(i)) * P(i + 3, c)) / (k(i + 3) - k(i))) +
      ((k(i + 2) - k(i + 1)) / (k(i + 2) - k(i))) * Q2;
    q[c] = Q0;
    q[2 + c] = Q1;
    q[4 + c] = Q2;
    q[6 + c] = Q3;
  }
  out.push(...q);
  return out;
}

/** Eq. 5: the point a degenerate segment i (k_i = k_{i+1}) collapses to. */
function paperDegenerate(s: BSpline, i: number): [number, number] {
  const k = (m: number) => s.knots[m + 2];
  const P = (j: number, c: number) => s.points[2 * (j - 1) + c];
  const w = k(i + 2) - k(i - 1);
  return [0, 1].map((c) => ((k(i + 2) - k(i)) * P(i + 1, c) + (k(i) - k(i - 1)) * P(i + 2, c)) / w) as [number, number];
}

describe('spanToCubic(spline, j)', () => {
  test('equals the paper\'s eqs. 1–4 on every non-degenerate segment', () => {
    fc.assert(
      fc.property(arbBSpline(), (s) => {
        const tol = 1e-10 * coordinateScale(s.points);
        for (const j of spanIndices(s)) expectClose(spanToCubic(s, j), paperSegment(s, j - 2), { abs: tol }, `span ${j}`);
      }),
      { numRuns: 300 },
    );
  });

  test('agrees with de Boor evaluation at t = (u − a)/(b − a)', () => {
    fc.assert(
      fc.property(arbBSpline(), (s) => {
        const tol = 1e-11 * coordinateScale(s.points);
        for (const j of spanIndices(s)) {
          const c = spanToCubic(s, j);
          const a = s.knots[j], b = s.knots[j + 1];
          for (const w of [0, 0.125, 0.3, 0.5, 0.77, 1]) {
            const u = a + w * (b - a);
            expectClose(cubicPoint(c, (u - a) / (b - a)), evaluateAt(s, u), { abs: tol }); // t from the rounded u
          }
        }
      }),
      { numRuns: 200 },
    );
  });

  test('eq. 5: a degenerate span (equal knots, multiplicity 1–3) is the curve point at that knot', () => {
    fc.assert(
      fc.property(arbBSpline(), (s) => {
        const n = s.points.length / 2;
        const tol = 1e-11 * coordinateScale(s.points);
        for (let j = 4; j <= n - 2; j++) {
          if (s.knots[j] !== s.knots[j + 1]) continue;
          // only where the paper's denominators are positive (multiplicity ≤ 3)
          if (!(s.knots[j + 2] > s.knots[j - 1])) continue;
          expectClose(paperDegenerate(s, j - 2), evaluateAt(s, s.knots[j]), { abs: tol });
        }
      }),
      { numRuns: 200 },
    );
  });

  test('throws RangeError for a degenerate or out-of-range span', () => {
    const s: BSpline = { knots: [0, 0, 0, 0, 1, 1, 1, 1], points: [0, 0, 1, 1, 2, 1, 3, 0] };
    expect(() => spanToCubic(s, 2)).toThrow(RangeError);
    expect(() => spanToCubic(s, 4)).toThrow(RangeError);
  });
});

describe('splineToCubics(spline, closed)', () => {
  test('gives one segment per non-degenerate span, continuous, with exact ends', () => {
    fc.assert(
      fc.property(arbBSpline(), (s) => {
        const c = splineToCubics(s);
        const n = s.points.length / 2;
        expect((c.points.length - 2) / 6).toBe(spanIndices(s).length);
        expect(c.points[0] === s.points[0] && c.points[1] === s.points[1]).toBe(true);
        const L = c.points.length;
        expect(c.points[L - 2] === s.points[2 * n - 2] && c.points[L - 1] === s.points[2 * n - 1]).toBe(true);
        expect(c.closed).toBe(false);
      }),
      { numRuns: 100 },
    );
  });

  test('skips the zero-length segments created by multiplicity above 3', () => {
    const s: BSpline = { knots: [0, 0, 0, 0, 1, 2, 2, 2, 2], points: [0, 0, 1, 2, 3, 3, 4, 1, 5, 0] };
    let t = s;
    for (let k = 0; k < 4; k++) t = insertKnot(t, 1);
    const a = splineToCubics(s), b = splineToCubics(t);
    expect((b.points.length - 2) / 6).toBe(2);
    expectClose(b.points, a.points, { abs: 1e-14 }); // same curve, same parametrisation
    // the joint is the curve point at u = 1
    expectClose(b.points.slice(6, 8), evaluateAt(s, 1), { abs: 1e-14 });
  });

  test('closed: the last point is the first exactly', () => {
    const s: BSpline = { knots: [0, 0, 0, 0, 1, 2, 2, 2, 2], points: [0, 0, 4, 0, 4, 4, 0, 4, 0, 0] };
    const c = splineToCubics(s, true);
    expect(c.closed).toBe(true);
    expect(c.points.slice(-2)).toEqual(c.points.slice(0, 2));
  });
});
