// insertKnot / insertKnots: Boehm insertion (paper eqs. 6–8) leaves the curve unchanged, including
// repeated knots, existing knots, the ends and multiplicity above 3; it equals the paper's printed
// formulas; it never mutates its input.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import type { BSpline } from '../../src/bspline/bspline.js';
import { evaluateAt } from '../../src/bspline/evaluate-at.js';
import { insertKnot, insertKnots } from '../../src/bspline/insert-knot.js';
import { arbBSpline, arbDomainParam, coordinateScale, domainSamples } from '../helpers/arbitraries.js';
import { expectClose } from '../helpers/expect-close.js';

const withParam = (n?: number) => arbBSpline({ maxPoints: n }).chain((s) => fc.tuple(fc.constant(s), arbDomainParam(s)));

function expectSameCurve(a: BSpline, b: BSpline, tol: number): void {
  for (const u of domainSamples(a, 33)) expectClose(evaluateAt(b, u), evaluateAt(a, u), { abs: tol }, `u = ${u}`);
}

/** The paper's eqs. 6–8 verbatim, in 1-based paper indices: k_m = K[m+2], P_j = P[j−1]. */
function paperInsert(s: BSpline, kj: number): BSpline {
  const K = s.knots;
  const n = s.points.length / 2;
  const k = (m: number) => K[m + 2];
  const P = (j: number): [number, number] => [s.points[2 * (j - 1)], s.points[2 * (j - 1) + 1]];
  // i with k_i ≤ kj < k_{i+1} (k_i < kj ≤ k_{i+1} at the right end), 1 ≤ i ≤ n − 3
  let i = 1;
  if (kj >= k(n - 2)) {
    for (let m = 1; m <= n - 3; m++) if (k(m) < kj) i = m;
  } else {
    for (let m = 1; m <= n - 3; m++) if (k(m) <= kj && kj < k(m + 1)) i = m;
  }
  const comb = (wa: number, a: [number, number], wb: number, b: [number, number], d: number) => [(wa * a[0] + wb * b[0]) / d, (wa * a[1] + wb * b[1]) / d];
  const PA = comb(k(i + 1) - kj, P(i), kj - k(i - 2), P(i + 1), k(i + 1) - k(i - 2));
  const PB = comb(k(i + 2) - kj, P(i + 1), kj - k(i - 1), P(i + 2), k(i + 2) - k(i - 1));
  const PC = comb(k(i + 3) - kj, P(i + 2), kj - k(i), P(i + 3), k(i + 3) - k(i));
  const points = [...s.points.slice(0, 2 * i), ...PA, ...PB, ...PC, ...s.points.slice(2 * (i + 2))];
  const knots = [...K.slice(0, i + 3), kj, ...K.slice(i + 3)];
  return { knots, points };
}

describe('insertKnot(spline, u)', () => {
  test('leaves the curve unchanged (random splines, repeated knots, existing knots, ends)', () => {
    fc.assert(
      fc.property(withParam(), ([s, u]) => {
        const r = insertKnot(s, u);
        expect(r.points.length).toBe(s.points.length + 2);
        expect(r.knots.length).toBe(s.knots.length + 1);
        for (let m = 1; m < r.knots.length; m++) expect(r.knots[m]).toBeGreaterThanOrEqual(r.knots[m - 1]);
        expectSameCurve(s, r, 1e-11 * coordinateScale(s.points));
      }),
      { numRuns: 300 },
    );
  });

  test('equals the paper\'s printed eqs. 6–8', () => {
    fc.assert(
      fc.property(withParam(), ([s, u]) => {
        const r = insertKnot(s, u);
        const p = paperInsert(s, u);
        expect(r.knots).toEqual(p.knots);
        expectClose(r.points, p.points, { abs: 1e-12 * coordinateScale(s.points) });
      }),
      { numRuns: 200 },
    );
  });

  test('repeated insertion beyond multiplicity 3 duplicates the control point, curve unchanged', () => {
    fc.assert(
      fc.property(withParam(8), fc.integer({ min: 1, max: 6 }), ([s, u], times) => {
        let r = s;
        for (let k = 0; k < times; k++) r = insertKnot(r, u);
        const mult = r.knots.filter((v) => v === u).length;
        expect(mult).toBeGreaterThanOrEqual(times);
        expectSameCurve(s, r, 1e-11 * coordinateScale(s.points));
        if (mult >= 4) {
          // some control point occurs (at least) twice in a row, and equals the curve point at u
          const [x, y] = evaluateAt(s, u);
          const tol = 1e-11 * coordinateScale(s.points);
          let found = false;
          for (let j = 0; j + 1 < r.points.length / 2; j++) {
            const same = r.points[2 * j] === r.points[2 * j + 2] && r.points[2 * j + 1] === r.points[2 * j + 3];
            if (same && Math.abs(r.points[2 * j] - x) <= tol && Math.abs(r.points[2 * j + 1] - y) <= tol) found = true;
          }
          expect(found).toBe(true);
        }
      }),
      { numRuns: 200 },
    );
  });

  test('at the ends, duplicates P_1 / P_n exactly', () => {
    const s: BSpline = { knots: [0, 0, 0, 0, 1, 2, 2, 2, 2], points: [0, 0, 1, 2, 3, 3, 4, 1, 5, 0] };
    const a = insertKnot(s, 0);
    expect(a.points.slice(0, 4)).toEqual([0, 0, 0, 0]);
    const b = insertKnot(insertKnot(s, 2), 2);
    expect(b.points.slice(-6)).toEqual([5, 0, 5, 0, 5, 0]);
    expect(b.knots.slice(-6)).toEqual([2, 2, 2, 2, 2, 2]);
    expectSameCurve(s, b, 1e-14);
  });

  test('does not mutate its input', () => {
    fc.assert(
      fc.property(withParam(), ([s, u]) => {
        const copy = { knots: [...s.knots], points: [...s.points] };
        const frozen = { knots: Object.freeze([...s.knots]), points: Object.freeze([...s.points]) };
        insertKnot(frozen, u);
        insertKnots(frozen, [u, u]);
        expect(s).toEqual(copy);
      }),
      { numRuns: 50 },
    );
  });

  test('throws RangeError outside the domain', () => {
    const s: BSpline = { knots: [0, 0, 0, 0, 1, 1, 1, 1], points: [0, 0, 1, 1, 2, 1, 3, 0] };
    expect(() => insertKnot(s, -1e-9)).toThrow(RangeError);
    expect(() => insertKnot(s, 1.5)).toThrow(RangeError);
    expect(() => insertKnot(s, Number.NaN)).toThrow(RangeError);
  });
});

describe('insertKnots(spline, us)', () => {
  test('leaves the curve unchanged and does not depend on the order', () => {
    fc.assert(
      fc.property(
        arbBSpline({ maxPoints: 8 }).chain((s) => fc.tuple(fc.constant(s), fc.array(arbDomainParam(s), { minLength: 0, maxLength: 8 }))),
        ([s, us]) => {
          const a = insertKnots(s, us);
          const b = insertKnots(s, [...us].reverse());
          expect(a.points.length).toBe(s.points.length + 2 * us.length);
          expect(a).toEqual(b);
          expectSameCurve(s, a, 1e-10 * coordinateScale(s.points));
        },
      ),
      { numRuns: 150 },
    );
  });
});
