// cubicTurningProfile / cubicTurning / cubicTangent / cubicInflections (src/geom/cubic-turning.ts,
// α of the span table): closed forms, the integral ∫κ ds as an independent oracle, bezier-js's
// inflections() as a cross-check, cusps and retracted handles.
import { Bezier } from 'bezier-js';
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { gaussLegendre } from '../../src/geom/gauss-legendre.js';
import { cubicInflections, cubicTangent, cubicTurning, cubicTurningProfile } from '../../src/geom/cubic-turning.js';
import { arbGenericCoord } from '../helpers/arbitraries.js';
import { expectClose } from '../helpers/expect-close.js';

/** ∫ (B′ × B″)/|B′|² dt by composite Gauss–Legendre (an independent oracle, smooth away from cusps). */
function kappaIntegral(c: readonly number[], t0 = 0, t1 = 1, pieces = 512): number {
  const { nodes, weights } = gaussLegendre(16);
  let sum = 0;
  const h = (t1 - t0) / pieces;
  for (let p = 0; p < pieces; p++) {
    for (let i = 0; i < 16; i++) {
      const t = t0 + h * (p + (nodes[i] + 1) / 2);
      const s = 1 - t;
      const dx = 3 * (s * s * (c[2] - c[0]) + 2 * s * t * (c[4] - c[2]) + t * t * (c[6] - c[4]));
      const dy = 3 * (s * s * (c[3] - c[1]) + 2 * s * t * (c[5] - c[3]) + t * t * (c[7] - c[5]));
      const ddx = 6 * (s * (c[4] - 2 * c[2] + c[0]) + t * (c[6] - 2 * c[4] + c[2]));
      const ddy = 6 * (s * (c[5] - 2 * c[3] + c[1]) + t * (c[7] - 2 * c[5] + c[3]));
      const q = dx * dx + dy * dy;
      if (q > 0) sum += (weights[i] * h * (dx * ddy - dy * ddx)) / q / 2;
    }
  }
  return sum;
}

/** Smallest speed over 1001 samples relative to the hodograph scale. */
function relMinSpeed(c: readonly number[]): number {
  const M = Math.max(Math.hypot(c[2] - c[0], c[3] - c[1]), Math.hypot(c[4] - c[2], c[5] - c[3]), Math.hypot(c[6] - c[4], c[7] - c[5]));
  let m = Infinity;
  for (let k = 0; k <= 1000; k++) {
    const t = k / 1000, s = 1 - t;
    m = Math.min(m, Math.hypot(s * s * (c[2] - c[0]) + 2 * s * t * (c[4] - c[2]) + t * t * (c[6] - c[4]), s * s * (c[3] - c[1]) + 2 * s * t * (c[5] - c[3]) + t * t * (c[7] - c[5])));
  }
  return m / M;
}

describe('cubicTurning(c, t0, t1)', () => {
  test('a semicircle-like span turns by +π counter-clockwise and −π clockwise (unwrapped, not 0)', () => {
    expectClose(cubicTurning([1, 0, 1, 4 / 3, -1, 4 / 3, -1, 0]), Math.PI, { abs: 1e-14 });
    expectClose(cubicTurning([-1, 0, -1, 4 / 3, 1, 4 / 3, 1, 0]), -Math.PI, { abs: 1e-14 });
  });

  test('a loop turns by more than π: 3π/2 for this one, equal to ∫κ ds', () => {
    const loop = [0, 0, 3, 3, -2, 3, 1, 0];
    expectClose(cubicTurning(loop), kappaIntegral(loop, 0, 1, 4096), { abs: 1e-9 });
    expectClose(cubicTurning(loop), (3 * Math.PI) / 2, { abs: 1e-12 });
  });

  test('an S-curve: the halves turn by opposite amounts, the whole by 0 (point symmetry)', () => {
    const S = [0, 0, 1, 1, 2, -1, 3, 0];
    const a = cubicTurning(S, 0, 0.5), b = cubicTurning(S, 0.5, 1);
    expect(a).toBeLessThan(0);
    expect(b).toBeGreaterThan(0);
    expectClose(a, -b, { abs: 1e-14 });
    expectClose(cubicTurning(S), 0, { abs: 1e-14 });
  });

  test('a cusp: the π reversal is excluded, leaving ∫κ ds = π/2 (closed form for this curve)', () => {
    const cusp = [0, 0, 1, 1, 0, 1, 1, 0];
    expectClose(cubicTurning(cusp), Math.PI / 2, { abs: 1e-12 });
    expectClose(kappaIntegral(cusp), Math.PI / 2, { abs: 1e-6 });
    // samples landing exactly on the cusp do not change the total
    const prof = cubicTurningProfile(cusp, [0, 0.25, 0.5, 0.75, 1]);
    expectClose(prof[4], Math.PI / 2, { abs: 1e-12 });
    expectClose(prof[2], Math.PI / 4, { abs: 1e-12 });
  });

  test('straight cubics turn by exactly 0, also when they reverse', () => {
    expect(cubicTurning([0, 0, 5, 0, -3, 0, 1, 0])).toBe(0);
    expect(cubicTurning([0, 0, 1, 1, 2, 2, 3, 3])).toBe(0);
    expect(cubicTurning([2, 2, 2, 2, 2, 2, 2, 2])).toBe(0);
  });

  test('equals ∫κ ds on random cubics away from cusps (independent quadrature oracle)', () => {
    fc.assert(
      fc.property(fc.array(arbGenericCoord(), { minLength: 8, maxLength: 8 }), (c) => {
        if (relMinSpeed(c) < 0.02) return; // the oracle's integrand spikes near a cusp
        expectClose(cubicTurning(c), kappaIntegral(c, 0, 1, 1024), { abs: 1e-7 });
      }),
      { numRuns: 300 },
    );
  });

  test('the profile is additive and never NaN (degenerate handles included)', () => {
    fc.assert(
      fc.property(fc.array(fc.oneof(arbGenericCoord(), fc.constantFrom(0, 1)), { minLength: 8, maxLength: 8 }), (c) => {
        const ts = [0, 0.1, 0.25, 0.5, 0.5, 0.9, 1];
        const prof = cubicTurningProfile(c, ts);
        for (const v of prof) expect(Number.isFinite(v)).toBe(true);
        expect(prof[0]).toBe(0);
        expectClose(prof[6], cubicTurning(c), { abs: 1e-9 });
        expectClose(prof[3] + cubicTurning(c, 0.5, 1), prof[6], { abs: 1e-9 });
        expect(prof[3]).toBe(prof[4]);
      }),
      { numRuns: 300 },
    );
  });
});

describe('cubicTangent(c, t, side)', () => {
  test('uses the next derivative for a retracted handle and reverses at a cusp', () => {
    expect(cubicTangent([0, 0, 0, 0, 1, 1, 2, 0], 0)).toEqual([2, 2]); // direction of Q2 − Q0
    expect(cubicTangent([0, 0, 0, 0, 0, 0, 2, 0], 0)).toEqual([2, 0]); // of Q3 − Q0
    const end = cubicTangent([1, 0, 1, 1, 2, 1, 2, 1], 1, 'left')!; // Q2 = Q3: of Q3 − Q1 = (1, 0)
    expect(end[0]).toBeGreaterThan(0);
    expect(end[1] === 0).toBe(true);
    expect(cubicTangent([3, 3, 3, 3, 3, 3, 3, 3], 0)).toBeNull();
    const l = cubicTangent([0, 0, 1, 1, 0, 1, 1, 0], 0.5, 'left')!;
    const r = cubicTangent([0, 0, 1, 1, 0, 1, 1, 0], 0.5, 'right')!;
    expect(Math.sign(l[1])).toBe(-Math.sign(r[1]));
  });
});

describe('cubicInflections(c)', () => {
  test('agrees with bezier-js inflections() (roots of the aligned curvature numerator)', () => {
    fc.assert(
      fc.property(fc.array(arbGenericCoord(), { minLength: 8, maxLength: 8 }), (c) => {
        const mine = cubicInflections(c);
        const theirs = new Bezier(c).inflections().filter((t) => t > 1e-6 && t < 1 - 1e-6).sort((a, b) => a - b);
        // bezier-js also reports double roots and roots within its absolute epsilon; compare the simple ones
        for (const t of mine) expect(theirs.some((u) => Math.abs(u - t) < 1e-7)).toBe(true);
        // and the curvature really changes sign at each
        for (const t of mine) {
          const k = (x: number) => {
            const s = 1 - x;
            const dx = s * s * (c[2] - c[0]) + 2 * s * x * (c[4] - c[2]) + x * x * (c[6] - c[4]);
            const dy = s * s * (c[3] - c[1]) + 2 * s * x * (c[5] - c[3]) + x * x * (c[7] - c[5]);
            const ddx = s * (c[4] - 2 * c[2] + c[0]) + x * (c[6] - 2 * c[4] + c[2]);
            const ddy = s * (c[5] - 2 * c[3] + c[1]) + x * (c[7] - 2 * c[5] + c[3]);
            return dx * ddy - dy * ddx;
          };
          expect(Math.sign(k(t - 1e-4)) * Math.sign(k(t + 1e-4))).toBe(-1);
        }
      }),
      { numRuns: 300 },
    );
    expect(cubicInflections([0, 0, 1, 1, 2, -1, 3, 0])).toEqual([0.5]);
    // scale-free, unlike bezier-js (absolute epsilon): why the kernel does not call it in src/
    const tiny = [0, 0, 1, 1, 2, -1, 3, 0].map((v) => v * 1e-7);
    expect(cubicInflections(tiny)).toEqual([0.5]);
    expect(new Bezier(tiny).inflections()).toEqual([]);
    expectClose(cubicTurning(tiny, 0, 0.5), cubicTurning([0, 0, 1, 1, 2, -1, 3, 0], 0, 0.5), { abs: 1e-15 });
    expect(cubicInflections([1, 0, 1, 4 / 3, -1, 4 / 3, -1, 0])).toEqual([]);
  });
});
