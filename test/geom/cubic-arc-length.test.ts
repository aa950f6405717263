// cubicArcLength / cubicParamAtLength (src/geom/cubic-arc-length.ts, the per-span quadrature of the
// kernel): closed forms (line, uneven straight cubic, reversing line, parabola, a cusp), bezier-js
// as a cross-check oracle, and an accuracy sweep 1e-2 … 1e-10 (kurbo's test style).
import { Bezier } from 'bezier-js';
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { cubicArcLength, cubicParamAtLength } from '../../src/geom/cubic-arc-length.js';
import { gaussLegendre } from '../../src/geom/gauss-legendre.js';
import { arbGenericCoord } from '../helpers/arbitraries.js';
import { expectClose } from '../helpers/expect-close.js';

/** Closed-form cases: [name, cubic, exact length]. */
const CLOSED_FORMS: [string, number[], number][] = [
  ['line, uniform speed', [0, 0, 1, 2, 2, 4, 3, 6], Math.hypot(3, 6)],
  ['straight cubic, uneven speed (handles bunched at the start)', [0, 0, 0.1, 0, 0.2, 0, 10, 0], 10],
  // x(t) with controls 0, 5, −3, 1 goes forward, back and forward: length = total variation
  ['straight cubic that reverses twice', [0, 0, 5, 0, -3, 0, 1, 0], totalVariation([0, 5, -3, 1])],
  // x = t, y = t²: ∫₀¹ √(1 + 4t²) dt = √5/2 + asinh(2)/4
  ['parabola y = x²', [0, 0, 1 / 3, 0, 2 / 3, 1 / 3, 1, 1], Math.sqrt(5) / 2 + Math.asinh(2) / 4],
  // B′ = 3(1 − 2t)·(1 − 2t, 1): a cusp at t = ½; length 2√2 − 1
  ['cusp', [0, 0, 1, 1, 0, 1, 1, 0], 2 * Math.SQRT2 - 1],
  ['a point', [3, 4, 3, 4, 3, 4, 3, 4], 0],
];

/** Total variation of the 1-D cubic with Bernstein coefficients b (exact: split at x′ = 0). */
function totalVariation(b: number[]): number {
  const h0 = b[1] - b[0], h1 = b[2] - b[1], h2 = b[3] - b[2];
  const A = h0 - 2 * h1 + h2, B = 2 * (h1 - h0), C = h0;
  const disc = B * B - 4 * A * C;
  const ts = [0, 1];
  if (disc > 0) for (const r of [(-B - Math.sqrt(disc)) / (2 * A), (-B + Math.sqrt(disc)) / (2 * A)]) if (r > 0 && r < 1) ts.push(r);
  ts.sort((p, q) => p - q);
  const x = (t: number) => (1 - t) ** 3 * b[0] + 3 * t * (1 - t) ** 2 * b[1] + 3 * t * t * (1 - t) * b[2] + t ** 3 * b[3];
  let v = 0;
  for (let i = 1; i < ts.length; i++) v += Math.abs(x(ts[i]) - x(ts[i - 1]));
  return v;
}

/** Independent reference: composite 16-point Gauss–Legendre on `pieces` equal sub-intervals. */
function composite(c: number[], pieces = 4096): number {
  const { nodes, weights } = gaussLegendre(16);
  let sum = 0;
  for (let p = 0; p < pieces; p++) {
    const a = p / pieces, h = 1 / pieces;
    for (let i = 0; i < 16; i++) {
      const t = a + (h * (nodes[i] + 1)) / 2;
      const s = 1 - t;
      const dx = 3 * (s * s * (c[2] - c[0]) + 2 * s * t * (c[4] - c[2]) + t * t * (c[6] - c[4]));
      const dy = 3 * (s * s * (c[3] - c[1]) + 2 * s * t * (c[5] - c[3]) + t * t * (c[7] - c[5]));
      sum += (weights[i] * h * Math.hypot(dx, dy)) / 2;
    }
  }
  return sum;
}

describe('cubicArcLength(c, t0, t1, accuracy)', () => {
  for (const [name, c, exact] of CLOSED_FORMS) {
    test(`${name}: matches the closed form ${exact.toFixed(12)}`, () => {
      expectClose(cubicArcLength(c, 0, 1, 1e-12), exact, { abs: 1e-12 });
    });
  }

  test('accuracy sweep: |error| < accuracy for accuracy = 1e-2 … 1e-10 (closed forms and hard cases)', () => {
    const hard: [string, number[], number][] = [
      ...CLOSED_FORMS,
      ['loop', [0, 0, 3, 3, -2, 3, 1, 0], composite([0, 0, 3, 3, -2, 3, 1, 0])],
      ['near-cusp', [0, 0, 1, 1, 0, 1.0001, 1, 0], composite([0, 0, 1, 1, 0, 1.0001, 1, 0], 65536)],
      ['retracted handle', [0, 0, 0, 0, 50, 80, 100, 0], composite([0, 0, 0, 0, 50, 80, 100, 0])],
      ['large coordinates', [1000, 2000, 1500, 2600, 1800, 1900, 2048, 2048], composite([1000, 2000, 1500, 2600, 1800, 1900, 2048, 2048])],
    ];
    const rows: string[] = [];
    for (let e = 2; e <= 10; e++) {
      const accuracy = 10 ** -e;
      let worst = 0;
      for (const [name, c, exact] of hard) {
        const err = Math.abs(cubicArcLength(c, 0, 1, accuracy) - exact);
        worst = Math.max(worst, err);
        expect(err, `${name} at accuracy ${accuracy}`).toBeLessThan(accuracy);
      }
      rows.push(`${accuracy.toExponential(0)}: worst ${worst.toExponential(1)}`);
    }
    expect(rows.length).toBe(9);
  });

  test('agrees with bezier-js Bezier.length() (24-point Legendre–Gauss) on smooth random cubics', () => {
    const rel: number[] = [];
    fc.assert(
      fc.property(fc.array(arbGenericCoord(), { minLength: 8, maxLength: 8 }), (c) => {
        const ref = composite(c, 2048); // uniform pieces: its own error near a (near-)cusp reaches 1e-8
        const mine = cubicArcLength(c, 0, 1, 1e-10);
        expectClose(mine, ref, { abs: 1e-7 });
        // bezier-js uses one fixed 24-point rule: fine for smooth curves, not at (near-)cusps
        const minSpeed = Math.min(...Array.from({ length: 101 }, (_, i) => new Bezier(c).derivative(i / 100)).map((d) => Math.hypot(d.x, d.y)));
        // (measured over all random cubics: bezier-js median relative error 5e-7, worst 2.5e-3; on these
        // speed-bounded ones median ≈ 2e-9 — the composite reference above is the sharper oracle)
        if (minSpeed > 0.2 * ref) {
          expectClose(new Bezier(c).length(), mine, { rel: 1e-3 });
          rel.push(Math.abs(new Bezier(c).length() - mine) / mine);
        }
      }),
      { numRuns: 200 },
    );
    rel.sort((a, b) => a - b);
    expect(rel[Math.floor(rel.length / 2)]).toBeLessThan(1e-7);
  });

  test('adds up over a split: L(0, t) + L(t, 1) = L(0, 1), and L(t1, t0) = −L(t0, t1)', () => {
    fc.assert(
      fc.property(fc.array(arbGenericCoord(), { minLength: 8, maxLength: 8 }), fc.double({ min: 0, max: 1, noNaN: true }), (c, t) => {
        const acc = 1e-10;
        expectClose(cubicArcLength(c, 0, t, acc) + cubicArcLength(c, t, 1, acc), cubicArcLength(c, 0, 1, acc), { abs: 3 * acc });
        expect(cubicArcLength(c, t, 0, acc) === -cubicArcLength(c, 0, t, acc)).toBe(true);
      }),
      { numRuns: 100 },
    );
  });
});

describe('cubicParamAtLength(c, s, accuracy)', () => {
  test('inverts the arc length: |L(0, t(s)) − s| ≤ accuracy', () => {
    fc.assert(
      fc.property(fc.array(arbGenericCoord(), { minLength: 8, maxLength: 8 }), fc.double({ min: 0, max: 1, noNaN: true }), fc.integer({ min: 3, max: 10 }), (c, w, e) => {
        const accuracy = 10 ** -e;
        const L = cubicArcLength(c, 0, 1, 1e-12);
        const t = cubicParamAtLength(c, w * L, accuracy);
        expect(t >= 0 && t <= 1).toBe(true);
        expect(Math.abs(cubicArcLength(c, 0, t, 1e-12) - w * L)).toBeLessThanOrEqual(accuracy + 1e-11);
      }),
      { numRuns: 200 },
    );
  });

  test('handles cusps, reversals and clamping', () => {
    for (const [, c] of CLOSED_FORMS) {
      const L = cubicArcLength(c, 0, 1, 1e-12);
      for (const w of [0.1, 0.5, 0.9]) {
        const t = cubicParamAtLength(c, w * L, 1e-10);
        expect(Math.abs(cubicArcLength(c, 0, t, 1e-12) - w * L)).toBeLessThanOrEqual(1e-10 + 1e-11);
      }
      expect(cubicParamAtLength(c, -1)).toBe(0);
      expect(cubicParamAtLength(c, L + 1)).toBe(L > 0 ? 1 : 0);
    }
    // the cusp at t = ½ is at half the length, by symmetry
    expectClose(cubicParamAtLength([0, 0, 1, 1, 0, 1, 1, 0], Math.SQRT2 - 0.5, 1e-12), 0.5, { abs: 1e-6 });
  });
});
