// removeKnotsPair: knots that knot insertion added come out again exactly; whatever it removes,
// neither end nor any checked in-between frame moves by more than the tolerance (checked by
// dense evaluation, not by the bound the code computes); both splines keep one knot structure.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import type { BSpline } from '../../src/bspline/bspline.js';
import { evaluateAt } from '../../src/bspline/evaluate-at.js';
import { insertKnots } from '../../src/bspline/insert-knot.js';
import { LEAN_CHECK_TIMES, removeKnotsPair } from '../../src/bspline/remove-knot.js';
import { arbBSpline, arbControlPoints, controlExtent } from '../helpers/arbitraries.js';

/** Knots mapped onto [0, 1] over the domain (what removeKnotsPair returns, and the document stores up to scale). */
function unit(s: BSpline): BSpline {
  const n = s.points.length / 2;
  const lo = s.knots[3], w = s.knots[n] - lo;
  return { knots: s.knots.map((k) => (k - lo) / w), points: [...s.points] };
}

/** The frame at t of a pair with one knot structure: knots and points interpolated linearly. */
function frame(a: BSpline, b: BSpline, t: number): BSpline {
  return { knots: a.knots.map((k, i) => (1 - t) * k + t * b.knots[i]), points: a.points.map((p, i) => (1 - t) * p + t * b.points[i]) };
}

/** Largest distance between two splines on [0, 1] (both with unit domains), at 400 parameters and every knot of both. */
function maxDistance(a: BSpline, b: BSpline): number {
  const us = [...Array.from({ length: 401 }, (_, i) => i / 400), ...a.knots, ...b.knots].filter((u) => u >= 0 && u <= 1);
  let worst = 0;
  for (const u of us) {
    const p = evaluateAt(a, u), q = evaluateAt(b, u);
    worst = Math.max(worst, Math.hypot(p[0] - q[0], p[1] - q[1]));
  }
  return worst;
}

/** A second spline with the same knot structure as `s` (same multiplicities, other values) and other points. */
const arbPartner = (s: BSpline): fc.Arbitrary<BSpline> => {
  const n = s.points.length / 2;
  return fc.tuple(fc.double({ min: 0.3, max: 3, noNaN: true }), arbControlPoints(n, true)).map(([warp, points]) => {
    // A monotone warp of the knot values keeps their order and their equalities.
    const lo = s.knots[0], hi = s.knots[s.knots.length - 1];
    const knots = s.knots.map((k) => lo + (hi - lo) * ((k - lo) / (hi - lo || 1)) ** warp);
    return { knots, points };
  });
};

const arbPair = arbBSpline({ maxPoints: 10 }).chain((a) => fc.tuple(fc.constant(a), arbPartner(a)));

describe('removeKnotsPair(a, b, tol)', () => {
  test('knots inserted into both splines (same knot values) come out again, giving back the same curves', () => {
    // With equal knot values the in-between frames of the inserted pair are the frames of the
    // original pair with the knots inserted, so nothing checked moves. (With other values they
    // do move: insertion weights depend on the knots, and frames interpolate the knots.)
    const samePair = arbBSpline({ maxPoints: 10 }).chain((a) => fc.tuple(fc.constant(a), arbControlPoints(a.points.length / 2, true).map((points) => ({ knots: [...a.knots], points }))));
    fc.assert(
      fc.property(samePair, fc.array(fc.double({ min: 0.01, max: 0.99, noNaN: true }), { minLength: 1, maxLength: 4 }), ([a, b], ws) => {
        const A = unit(a), B = unit(b);
        // Insert the same new knots in both (at each spline's own parameter: the structures stay alike).
        const inserted = ws.map((w) => Math.round(w * 997) / 997);
        const A2 = insertKnots(A, inserted);
        const B2 = insertKnots(B, inserted);
        if (A2.knots.length !== B2.knots.length) return;
        const tol = 1e-7 * Math.max(controlExtent(A.points), controlExtent(B.points));
        const [ra, rb] = removeKnotsPair(A2, B2, tol);
        expect(ra.knots.length).toBe(rb.knots.length);
        expect(ra.knots.length).toBeLessThanOrEqual(A.knots.length);
        expect(maxDistance(ra, A)).toBeLessThanOrEqual(tol * 1.0001);
        expect(maxDistance(rb, B)).toBeLessThanOrEqual(tol * 1.0001);
      }),
      { numRuns: 200 },
    );
  });

  test('no end and no checked frame moves by more than the tolerance; the structure stays one', () => {
    fc.assert(
      fc.property(arbPair, fc.constantFrom(1e-4, 1e-3, 1e-2, 0.1), ([a, b], frac) => {
        const A = unit(a), B = unit(b);
        const tol = frac * Math.max(controlExtent(A.points), controlExtent(B.points));
        const [ra, rb] = removeKnotsPair(A, B, tol);
        expect(ra.knots.length).toBe(rb.knots.length);
        expect(ra.points.length).toBe(ra.knots.length * 2 - 8);
        expect(rb.points.length).toBe(ra.points.length);
        // Same multiplicity pattern in both.
        const pattern = (k: readonly number[]) => k.map((x, i) => (i && x === k[i - 1] ? 1 : 0)).join('');
        expect(pattern(ra.knots)).toBe(pattern(rb.knots));
        const slack = 1e-9 * Math.max(controlExtent(A.points), controlExtent(B.points));
        expect(maxDistance(ra, A)).toBeLessThanOrEqual(tol + slack);
        expect(maxDistance(rb, B)).toBeLessThanOrEqual(tol + slack);
        for (const t of LEAN_CHECK_TIMES) expect(maxDistance(frame(ra, rb, t), frame(A, B, t))).toBeLessThanOrEqual(tol + slack);
        for (const s of [...ra.points, ...rb.points, ...ra.knots, ...rb.knots]) expect(Number.isFinite(s)).toBe(true);
      }),
      { numRuns: 300 },
    );
  });

  test('one cubic carrying many soft knots loses all of them; a point (a collapsed end) is no obstacle', () => {
    const cubic: BSpline = { knots: [0, 0, 0, 0, 1, 1, 1, 1], points: [0, 0, 10, 40, 60, -20, 90, 30] };
    const soft = Array.from({ length: 9 }, (_, i) => (i + 1) / 10);
    const many = insertKnots(cubic, soft);
    const point: BSpline = { knots: many.knots, points: many.points.map((_, i) => (i % 2 ? 4 : 3)) };
    const [ra, rb] = removeKnotsPair(many, point, 1e-9);
    expect(ra.knots).toEqual(cubic.knots);
    expect(maxDistance(ra, cubic)).toBeLessThan(1e-9);
    expect(rb.points.every((v, i) => v === (i % 2 ? 4 : 3))).toBe(true);
  });

  test('two cubics with soft knots at the same parameters lose them all (no in-between frame moves)', () => {
    // Two different cubics, each with its own soft knots at one set of parameters: the pair's
    // frames are the frames of the cubics, so every soft knot goes.
    const a: BSpline = { knots: [0, 0, 0, 0, 1, 1, 1, 1], points: [0, 0, 10, 40, 60, -20, 90, 30] };
    const b: BSpline = { knots: [0, 0, 0, 0, 1, 1, 1, 1], points: [5, 5, 30, 10, 20, 60, 70, 70] };
    const soft = [0.2, 0.4, 0.6, 0.8];
    const [ra, rb] = removeKnotsPair(insertKnots(a, soft), insertKnots(b, soft), 1e-9);
    expect(ra.knots).toEqual(a.knots);
    expect(maxDistance(rb, b)).toBeLessThan(1e-9);
  });

  test('a tolerance of 0 keeps every knot; different structures are left alone', () => {
    const s: BSpline = { knots: [0, 0, 0, 0, 0.5, 1, 1, 1, 1], points: [0, 0, 1, 1, 2, 2, 3, 3, 4, 4] };
    expect(removeKnotsPair(s, s, 0)).toEqual([s, s]);
    const other: BSpline = { knots: [0, 0, 0, 0, 1, 1, 1, 1], points: [0, 0, 1, 1, 2, 2, 3, 3] };
    expect(removeKnotsPair(s, other, 1)).toEqual([s, other]);
  });

  test('a corner (a triple knot) stays sharp: removing one of its copies would round it off', () => {
    // An L: two straight legs meeting at a corner, the corner a triple knot.
    const knots = [0, 0, 0, 0, 0.5, 0.5, 0.5, 1, 1, 1, 1];
    const L: BSpline = { knots, points: [0, 0, 0, 10, 0, 20, 0, 30, 10, 30, 20, 30, 30, 30] };
    const [ra] = removeKnotsPair(L, L, 0.01);
    expect(ra.knots.filter((k) => k === 0.5)).toHaveLength(3);
    expect(maxDistance(ra, L)).toBeLessThan(0.01);
  });

  test('blend(): a bad lean tolerance is a RangeError naming the option; the document records the one used', async () => {
    const { blend } = await import('../../src/blend/blend.js');
    for (const v of [-0.001, 0.5, Number.NaN, '0.001']) expect(() => blend('M0 0H1V1H0Z', 'M0 0H2V2H0Z', { lean: v as number })).toThrow(/option "lean" must be a number in \[0, 0.01\]/);
    expect(blend('M0 0H1V1H0Z', 'M0 0H2V2H0Z', { lean: 0.004 }).options.lean).toBe(0.004);
    expect(blend('M0 0H1V1H0Z', 'M0 0H2V2H0Z', { lean: 0 }).options.lean).toBeUndefined();
  });
});
