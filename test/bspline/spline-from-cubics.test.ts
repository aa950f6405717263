// splineFromCubics: Bézier string → B-spline with the corrected §3.4 append (docs/design.md §2.4).
// Oracle: strings cut from random B-splines with joints of known kind (docs/design.md Appendix A.2: "200 random
// strings with mixed C0–C3 joints"); the rebuilt spline must classify every joint and reproduce the
// string. Plus degenerate strings, real glyph outlines and the printed formulas' failure.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { distinctKnots } from '../../src/bspline/distinct-knots.js';
import { evaluateAt } from '../../src/bspline/evaluate-at.js';
import { insertKnots } from '../../src/bspline/insert-knot.js';
import { splineFromCubics } from '../../src/bspline/spline-from-cubics.js';
import { splineToCubics } from '../../src/bspline/spline-to-cubics.js';
import { cubicArcLength } from '../../src/geom/cubic-arc-length.js';
import type { CubicContour } from '../../src/shape/types.js';
import { arbControlPoints, arbJointedSpline, controlExtent, coordinateScale } from '../helpers/arbitraries.js';
import { expectClose, maxAbsDiff } from '../helpers/expect-close.js';
import { glyphContours, GLYPHS, type GlyphName } from '../helpers/glyph-outlines.js';

const KAPPA = 0.5522847498307936; // 4(√2 − 1)/3
/** Unit circle from 4 standard-kappa arcs, counter-clockwise from (1, 0). */
export const circle: CubicContour = {
  closed: true,
  points: [1, 0, 1, KAPPA, KAPPA, 1, 0, 1, -KAPPA, 1, -1, KAPPA, -1, 0, -1, -KAPPA, -KAPPA, -1, 0, -1, KAPPA, -1, 1, -KAPPA, 1, 0],
};

describe('splineFromCubics(contour)', () => {
  test('200 random strings with mixed C0–C3 joints: every joint classified, the string reproduced', () => {
    let worst = 0;
    fc.assert(
      fc.property(arbJointedSpline(10), ({ spline, joints, reduced }) => {
        const contour = splineToCubics(spline);
        expect((contour.points.length - 2) / 6).toBe(joints.length + 1);
        const r = splineFromCubics(contour);
        expect(r.joints).toEqual(joints);
        // C3 joints are no knots any more: re-insert them to compare segment by segment
        const c3 = r.params.slice(1, -1).filter((_, s) => joints[s] === 'C3');
        const back = splineToCubics(insertKnots(r.spline, c3.flatMap((p) => [p, p, p])));
        const err = maxAbsDiff(back.points, contour.points) / coordinateScale(contour.points);
        worst = Math.max(worst, err);
        expect(err).toBeLessThan(1e-9);
        // same structure as the generating spline without its C3 knots
        expect(r.spline.points.length).toBe(reduced.points.length);
        expect(distinctKnots(r.spline).mult).toEqual(distinctKnots(reduced).mult);
        expect(r.spline.knots[0]).toBe(0);
      }),
      { numRuns: 200 },
    );
    // measured on this generator: worst relative round-trip error ≈ 1e-13
    expect(worst).toBeLessThan(1e-9);
  });

  test('C0 joints are kept: the joint is a control point of a triple knot, bit for bit', () => {
    fc.assert(
      fc.property(arbJointedSpline(8), ({ spline, joints }) => {
        const contour = splineToCubics(spline);
        const r = splineFromCubics(contour);
        const K = r.spline.knots;
        joints.forEach((kind, s) => {
          if (kind !== 'C0') return;
          const x = contour.points[6 * (s + 1)], y = contour.points[6 * (s + 1) + 1];
          let found = false;
          for (let j = 0; j < r.spline.points.length / 2; j++) if (r.spline.points[2 * j] === x && r.spline.points[2 * j + 1] === y) found = true;
          expect(found).toBe(true);
        });
        const c0 = joints.filter((k) => k === 'C0').length;
        expect(distinctKnots(r.spline).mult.slice(1, -1).filter((m) => m === 3).length).toBe(c0);
        expect(K.length).toBe(r.spline.points.length / 2 + 4);
      }),
      { numRuns: 100 },
    );
  });

  test('degenerate strings (coincident points, collinear runs, tiny and zero-length segments) are reproduced', () => {
    const arbString = fc.integer({ min: 1, max: 8 }).chain((segments) => arbControlPoints(1 + 3 * segments, true));
    fc.assert(
      fc.property(arbString, fc.boolean(), (points, closed) => {
        if (closed) points[points.length - 2] = points[0];
        if (closed) points[points.length - 1] = points[1];
        const contour: CubicContour = { closed, points };
        const r = splineFromCubics(contour);
        const K = r.spline.knots;
        for (let m = 1; m < K.length; m++) expect(K[m]).toBeGreaterThanOrEqual(K[m - 1]);
        expect(K[3]).toBeLessThan(K[r.spline.points.length / 2]);
        for (let m = 0; m < K.length; m++) expect(Number.isFinite(K[m])).toBe(true);
        const merged = r.params.slice(1, -1).filter((_, s) => r.joints[s] === 'C3');
        const back = splineToCubics(insertKnots(r.spline, merged.flatMap((p) => [p, p, p])), closed);
        // Joints merged within the angle tolerance move by ≤ angle·|d|; coincident and collinear
        // generator points are exact up to rounding, so 1e-9 of the extent holds.
        expectClose(back.points, points, { abs: 1e-9 * controlExtent(points) });
        if (closed) {
          const n = r.spline.points.length / 2;
          expect(r.spline.points[0] === r.spline.points[2 * n - 2] && r.spline.points[1] === r.spline.points[2 * n - 1]).toBe(true);
        }
      }),
      { numRuns: 300 },
    );
  });

  test('C0 knot spacing: arc length (default), chord, or 1; always > 0 even for tiny or zero-length segments', () => {
    const pts = [0, 0, 1, 1, 2, 1, 3, 0, 3, 0, 3, 0, 3, 0, 4, 1, 5, 1, 6, 0];
    const c: CubicContour = { closed: false, points: pts };
    const arc = splineFromCubics(c).spline.knots;
    const L0 = cubicArcLength(pts.slice(0, 8), 0, 1, 1e-12);
    expectClose(arc[4], L0, { rel: 1e-9 });
    expect(arc[7]).toBeGreaterThan(arc[4]); // zero-length middle segment still gets a span
    expectClose(arc[7] - arc[4], 1e-12 * 6, { abs: 1e-15 });
    const chord = splineFromCubics(c, { spacing: 'chord' }).spline.knots;
    expect(chord.slice(0, 5)).toEqual([0, 0, 0, 0, 3]);
    const uni = splineFromCubics(c, { spacing: 'uniform' }).spline.knots;
    expect(uni).toEqual([0, 0, 0, 0, 1, 1, 1, 2, 2, 2, 3, 3, 3, 3]);
    expect(splineFromCubics(c).joints).toEqual(['C0', 'C0']);
  });

  test('maxContinuity "C0" keeps every joint as a triple knot', () => {
    const r = splineFromCubics(circle, { maxContinuity: 'C0' });
    expect(r.joints).toEqual(['C0', 'C0', 'C0']);
    expect(r.spline.points.length / 2).toBe(13);
    expectClose(splineToCubics(r.spline, true).points, circle.points, { abs: 1e-15 });
  });

  test('the 4-arc kappa circle has C1 joints (equal collinear handles, unequal second derivatives)', () => {
    const r = splineFromCubics(circle);
    expect(r.joints).toEqual(['C1', 'C1', 'C1']);
    const back = splineToCubics(r.spline, true);
    expect(maxAbsDiff(back.points, circle.points)).toBeLessThan(1e-15);
  });

  test('a straight line cut into pieces merges into one C3 segment; opposite handles are C0', () => {
    // y = 0, parametrised linearly: every joint is C3
    const line: CubicContour = { closed: false, points: [0, 0, 1, 0, 2, 0, 3, 0, 4, 0, 5, 0, 6, 0] };
    const r = splineFromCubics(line);
    expect(r.joints).toEqual(['C3']);
    expectClose(r.spline.points, [0, 0, 2, 0, 4, 0, 6, 0], { abs: 1e-14 });
    expectClose(evaluateAt(r.spline, r.params[1]), [3, 0], { abs: 1e-14 });
    // a hairpin: d1 points back along d0
    const hairpin: CubicContour = { closed: false, points: [0, 0, 1, 0, 2, 0, 3, 0, 2, 0, 1, 0, 0, 0] };
    expect(splineFromCubics(hairpin).joints).toEqual(['C0']);
  });

  test('C1 needs collinear handles within the angle tolerance and a dropped joint that moves ≤ TOL', () => {
    // the second segment's first handle at angle a from the first segment's last handle
    const make = (a: number, len = 1): CubicContour => ({
      closed: false,
      points: [0, 0, 1, 1, 2, 1, 3, 1, 3 + len * Math.cos(a), 1 + len * Math.sin(a), 5, 0, 6, 0],
    });
    expect(splineFromCubics(make(0)).joints).toEqual(['C1']);
    expect(splineFromCubics(make(0, 0.25)).joints).toEqual(['C1']);
    expect(splineFromCubics(make(2e-6)).joints).toEqual(['C0']); // beyond the angle tolerance
    // within the angle tolerance, but dropping P_n would move the joint by ≈ 2.5e-7 > 1e-9·extent
    expect(splineFromCubics(make(5e-7)).joints).toEqual(['C0']);
    expect(splineFromCubics(make(5e-7), { tolerance: 1e-6 }).joints).toEqual(['C1']);
    expect(splineFromCubics(make(2e-6), { angleTolerance: 1e-5, tolerance: 1e-5 }).joints).toEqual(['C1']);
    // a joint off by 1e-12 rad (rounding-level) merges and is reproduced to rounding
    const r = splineFromCubics(make(1e-12));
    expect(r.joints).toEqual(['C1']);
    expect(maxAbsDiff(splineToCubics(r.spline).points, make(1e-12).points)).toBeLessThan(1e-11);
  });

  test('a contour without segments becomes a point spline on [0, 1]', () => {
    const r = splineFromCubics({ closed: false, points: [2, 3] });
    expect(r.spline).toEqual({ knots: [0, 0, 0, 0, 1, 1, 1, 1], points: [2, 3, 2, 3, 2, 3, 2, 3] });
    expect(r.joints).toEqual([]);
    expect(() => splineFromCubics({ closed: false, points: [0, 0, 1] })).toThrow(RangeError);
  });

  test('does not mutate its input', () => {
    const pts = Object.freeze([...circle.points]);
    splineFromCubics({ closed: true, points: pts });
    expect([...pts]).toEqual(circle.points);
  });

  describe('real glyph outlines (Tinos, Courier Prime; TrueType quadratics elevated to cubics)', () => {
    for (const name of Object.keys(GLYPHS) as GlyphName[]) {
      test(`${name}: closed contours round-trip, implied on-curve points merge as C1 or better`, () => {
        for (const dropZeroLength of [false, true]) {
          for (const contour of glyphContours(name, { dropZeroLength })) {
            const r = splineFromCubics(contour);
            const c3 = r.params.slice(1, -1).filter((_, s) => r.joints[s] === 'C3');
            const back = splineToCubics(insertKnots(r.spline, c3.flatMap((p) => [p, p, p])), true);
            expect(maxAbsDiff(back.points, contour.points) / coordinateScale(contour.points)).toBeLessThan(1e-12);
            const n = r.spline.points.length / 2;
            expect(r.spline.points[0] === r.spline.points[2 * n - 2] && r.spline.points[1] === r.spline.points[2 * n - 1]).toBe(true);
            // a TrueType contour has smooth joints between consecutive off-curve points
            expect(r.joints.some((k) => k !== 'C0')).toBe(true);
          }
        }
      });
    }
  });
});

describe('the formulas as printed in the paper (why docs/design.md §2.4 corrects them)', () => {
  test('the printed C1 condition has an O(1) residual at true C1 joints; the corrected one ≈ 0', () => {
    fc.assert(
      fc.property(arbJointedSpline(1), ({ spline, joints }) => {
        if (joints[0] === 'C0') return;
        const c = splineToCubics(spline).points;
        // first Bézier on [0, b] with b = its arc length (as splineFromCubics does), then k_i = 0
        const b = cubicArcLength(c.slice(0, 8), 0, 1, 1e-12);
        const ki = 0;
        const d0 = [c[6] - c[4], c[7] - c[5]];
        const d1 = [c[8] - c[6], c[9] - c[7]];
        const e = b + ((b - ki) * Math.hypot(d1[0], d1[1])) / Math.hypot(d0[0], d0[1]);
        const printed = Math.hypot(d0[0] * (b - ki) - d1[0] * (e - b), d0[1] * (b - ki) - d1[1] * (e - b));
        const corrected = Math.hypot(d0[0] * (e - b) - d1[0] * (b - ki), d0[1] * (e - b) - d1[1] * (b - ki));
        const scale = Math.hypot(d0[0], d0[1]) * (e - ki);
        expect(corrected / scale).toBeLessThan(1e-12);
        // the printed residual vanishes only when |d0| = |d1| by accident
        if (Math.abs(Math.hypot(d0[0], d0[1]) / Math.hypot(d1[0], d1[1]) - 1) > 0.1) expect(printed / scale).toBeGreaterThan(1e-3);
      }),
      { numRuns: 100 },
    );
  });
});
