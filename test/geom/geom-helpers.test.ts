// The small numerical helpers of src/geom that the B-spline kernel relies on: Gauss–Legendre
// rules, stable quadratic roots, angle wrapping, cubic evaluation.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { cubicPoint } from '../../src/geom/cubic.js';
import { gaussLegendre } from '../../src/geom/gauss-legendre.js';
import { solveQuadratic } from '../../src/geom/roots.js';
import { wrapAngle } from '../../src/geom/wrap-angle.js';
import { expectClose } from '../helpers/expect-close.js';
import { Bezier } from 'bezier-js';

describe('gaussLegendre(n)', () => {
  test('integrates x^k exactly for k ≤ 2n − 1 and has weights summing to 2', () => {
    for (const n of [1, 2, 3, 5, 8, 16, 24]) {
      const { nodes, weights } = gaussLegendre(n);
      expectClose(weights.reduce((a, b) => a + b, 0), 2, { abs: 1e-14 });
      for (let k = 0; k <= 2 * n - 1; k++) {
        let s = 0;
        for (let i = 0; i < n; i++) s += weights[i] * nodes[i] ** k;
        expectClose(s, k % 2 === 1 ? 0 : 2 / (k + 1), { abs: 1e-14 }, `n = ${n}, k = ${k}`);
      }
    }
  });

  test('matches the tabulated 16-point node 0.9894009349916499 (Abramowitz & Stegun, Table 25.4)', () => {
    expectClose(gaussLegendre(16).nodes[15], 0.9894009349916499, { abs: 1e-16 });
    expectClose(gaussLegendre(16).weights[15], 0.0271524594117541, { abs: 1e-15 });
  });

  test('throws RangeError for n < 1', () => {
    expect(() => gaussLegendre(0)).toThrow(RangeError);
  });
});

describe('solveQuadratic(a, b, c)', () => {
  test('finds the roots of (x − r1)(x − r2) to relative precision, including widely separated ones', () => {
    fc.assert(
      fc.property(fc.double({ min: -1e3, max: 1e3, noNaN: true }), fc.double({ min: -1e3, max: 1e3, noNaN: true }), fc.double({ min: 0.1, max: 10, noNaN: true }), (r1, r2, a) => {
        if (Math.abs(r1 - r2) < 1e-3 * (Math.abs(r1) + Math.abs(r2) + 1)) return;
        const roots = solveQuadratic(a, -a * (r1 + r2), a * r1 * r2);
        expect(roots.length).toBe(2);
        const [lo, hi] = r1 < r2 ? [r1, r2] : [r2, r1];
        expectClose(roots[0], lo, { abs: 1e-12, rel: 1e-9 });
        expectClose(roots[1], hi, { abs: 1e-12, rel: 1e-9 });
      }),
    );
    expect(solveQuadratic(1, -1e8, 1)[0]).toBeCloseTo(1e-8, 20); // cancellation-free small root
  });

  test('handles double roots, no real roots and the linear case', () => {
    expect(solveQuadratic(1, -2, 1)).toEqual([1]);
    expect(solveQuadratic(1, 0, 1)).toEqual([]);
    expect(solveQuadratic(0, 2, -1)).toEqual([0.5]);
    expect(solveQuadratic(0, 0, 1)).toEqual([]);
  });
});

describe('wrapAngle(a)', () => {
  test('maps into (−π, π] and preserves the angle modulo 2π', () => {
    fc.assert(
      fc.property(fc.double({ min: -100, max: 100, noNaN: true }), (a) => {
        const w = wrapAngle(a);
        expect(w > -Math.PI && w <= Math.PI).toBe(true);
        expectClose(Math.cos(w), Math.cos(a), { abs: 1e-12 });
        expectClose(Math.sin(w), Math.sin(a), { abs: 1e-12 });
      }),
    );
    expect(wrapAngle(Math.PI)).toBe(Math.PI);
    expect(wrapAngle(-Math.PI)).toBe(Math.PI);
    expect(wrapAngle(0)).toBe(0);
  });
});

describe('cubicPoint', () => {
  test('agrees with bezier-js get()', () => {
    fc.assert(
      fc.property(fc.array(fc.double({ min: -100, max: 100, noNaN: true }), { minLength: 8, maxLength: 8 }), fc.double({ min: 0, max: 1, noNaN: true }), (c, t) => {
        const b = new Bezier(c);
        const p = b.get(t);
        expectClose(cubicPoint(c, t), [p.x, p.y], { abs: 1e-11 });
      }),
    );
  });
});
