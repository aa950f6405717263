// buildSpanTable (docs/design.md §2.8): L, α, θ, multiplicities, cumulative arrays and the dense sample
// table, on a circle (Σα = 2π, θ = 0), a square (α = 0, θ = π/2 at every corner and the seam), an
// S-curve (halves of opposite sign), degenerate input (zero-length spans, retracted handles) and real
// glyphs (the turning-number theorem Σα + Σθ = ±2π for a simple closed curve).
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import type { BSpline } from '../../src/bspline/bspline.js';
import { buildSpanTable } from '../../src/bspline/build-span-table.js';
import { insertKnot } from '../../src/bspline/insert-knot.js';
import { insertSoftKnots } from '../../src/bspline/insert-soft-knots.js';
import { splineArcLength } from '../../src/bspline/span-arc-length.js';
import type { SpanTable } from '../../src/bspline/span-table.js';
import { splineFromCubics } from '../../src/bspline/spline-from-cubics.js';
import { findSpan } from '../../src/bspline/find-span.js';
import { spanToCubic } from '../../src/bspline/spline-to-cubics.js';
import { cubicArcLength } from '../../src/geom/cubic-arc-length.js';
import { cubicTurning } from '../../src/geom/cubic-turning.js';
import type { CubicContour } from '../../src/shape/types.js';
import { arbBSpline } from '../helpers/arbitraries.js';
import { expectClose } from '../helpers/expect-close.js';
import { GLYPHS, glyphContours, type GlyphName } from '../helpers/glyph-outlines.js';
import { Bezier } from 'bezier-js';

const KAPPA = 0.5522847498307936;
const circle: CubicContour = {
  closed: true,
  points: [1, 0, 1, KAPPA, KAPPA, 1, 0, 1, -KAPPA, 1, -1, KAPPA, -1, 0, -1, -KAPPA, -KAPPA, -1, 0, -1, KAPPA, -1, 1, -KAPPA, 1, 0],
};

/** A closed polygon as degree-elevated cubic lines. */
function polygon(xy: number[][], closed = true): CubicContour {
  const pts = [...xy[0]];
  const ring = closed ? [...xy.slice(1), xy[0]] : xy.slice(1);
  let [x0, y0] = xy[0];
  for (const [x, y] of ring) {
    pts.push(x0 + (x - x0) / 3, y0 + (y - y0) / 3, x0 + (2 * (x - x0)) / 3, y0 + (2 * (y - y0)) / 3, x, y);
    [x0, y0] = [x, y];
  }
  return { closed, points: pts };
}

/** Total turning of a closed curve: smooth turning plus every kink, the seam counted once. */
const totalTurning = (t: SpanTable) => t.cumTurning[t.cumTurning.length - 1] + t.kink.slice(0, -1).reduce((a, b) => a + b, 0);

function expectWellFormed(t: SpanTable): void {
  const R = t.u.length - 1;
  expect(t.mult.length).toBe(R + 1);
  expect(t.spanLength.length).toBe(R);
  expect(t.turning.length).toBe(R);
  expect(t.kink.length).toBe(R + 1);
  expect(t.cumLength.length).toBe(R + 1);
  expect(t.cumTurning.length).toBe(R + 1);
  for (const arr of [t.u, t.spanLength, t.turning, t.kink, t.cumLength, t.cumTurning, t.samples.u, t.samples.s, t.samples.phi]) {
    for (const v of arr) expect(Number.isFinite(v)).toBe(true);
  }
  for (let r = 0; r < R; r++) {
    expect(t.u[r + 1]).toBeGreaterThan(t.u[r]);
    expect(t.spanLength[r]).toBeGreaterThanOrEqual(0);
    expectClose(t.cumLength[r + 1], t.cumLength[r] + t.spanLength[r], { abs: 0 });
    expectClose(t.cumTurning[r + 1], t.cumTurning[r] + t.turning[r], { abs: 0 });
  }
  for (const k of t.kink) expect(k > -Math.PI && k <= Math.PI).toBe(true);
  if (!t.closed) expect([t.kink[0], t.kink[R]]).toEqual([0, 0]);
  else expect(t.kink[0]).toBe(t.kink[R]);
  expect(t.mult[0]).toBe(3);
  expect(t.mult[R]).toBe(3);
  // dense samples: monotone, knots included, consistent with the cumulative arrays
  const n = t.samples.u.length;
  for (let k = 1; k < n; k++) {
    expect(t.samples.u[k]).toBeGreaterThan(t.samples.u[k - 1]);
    expect(t.samples.s[k]).toBeGreaterThanOrEqual(t.samples.s[k - 1]);
  }
  const per = (n - 1) / R;
  expect(Number.isInteger(per)).toBe(true);
  for (let r = 0; r <= R; r++) {
    expect(t.samples.u[r * per]).toBe(t.u[r]);
    expect(t.samples.s[r * per]).toBe(t.cumLength[r]);
    expect(t.samples.phi[r * per]).toBe(t.cumTurning[r]);
  }
}

describe('buildSpanTable(spline, closed)', () => {
  test('circle of 4 kappa arcs: Σα = 2π, every θ = 0 (C1 knots and the smooth seam), L ≈ 2π', () => {
    const t = buildSpanTable(splineFromCubics(circle).spline, true);
    expectWellFormed(t);
    expect(t.mult).toEqual([3, 2, 2, 2, 3]);
    expectClose(t.cumTurning[4], 2 * Math.PI, { abs: 1e-12 });
    for (const a of t.turning) expectClose(a, Math.PI / 2, { abs: 1e-12 });
    for (const k of t.kink) expectClose(k, 0, { abs: 1e-12 });
    expectClose(t.cumLength[4], 4 * cubicArcLength(circle.points.slice(0, 8), 0, 1, 1e-13), { abs: 1e-6 });
    // and with soft knots the sums are unchanged
    const soft = buildSpanTable(insertSoftKnots(splineFromCubics(circle).spline, 0.3), true);
    expectWellFormed(soft);
    expect(soft.u.length).toBeGreaterThan(20);
    expectClose(soft.cumTurning[soft.u.length - 1], 2 * Math.PI, { abs: 1e-10 });
    expectClose(soft.cumLength[soft.u.length - 1], t.cumLength[4], { abs: 2e-6 });
  });

  test('square: α = 0 on each side, θ = π/2 at each corner including the seam; clockwise gives −π/2', () => {
    const ccw = buildSpanTable(splineFromCubics(polygon([[0, 0], [1, 0], [1, 1], [0, 1]])).spline, true);
    expectWellFormed(ccw);
    expect(ccw.turning).toEqual([0, 0, 0, 0]);
    for (const k of ccw.kink) expectClose(k, Math.PI / 2, { abs: 1e-15 });
    expect(ccw.mult).toEqual([3, 3, 3, 3, 3]);
    for (const L of ccw.spanLength) expectClose(L, 1, { abs: 1e-9 });
    expectClose(totalTurning(ccw), 2 * Math.PI, { abs: 1e-14 });
    const cw = buildSpanTable(splineFromCubics(polygon([[0, 0], [0, 1], [1, 1], [1, 0]])).spline, true);
    for (const k of cw.kink) expectClose(k, -Math.PI / 2, { abs: 1e-15 });
  });

  test('open contour: θ at the ends is 0; an S-curve split at its inflection has halves of opposite α, net 0', () => {
    const s = insertSoftKnots(splineFromCubics({ closed: false, points: [0, 0, 1, 1, 2, -1, 3, 0] }).spline, 100, { inflections: true });
    const t = buildSpanTable(s, false);
    expectWellFormed(t);
    expect(t.mult).toEqual([3, 1, 3]);
    expect(t.turning[0]).toBeLessThan(-1);
    expect(t.turning[1]).toBeGreaterThan(1);
    expectClose(t.turning[0] + t.turning[1], 0, { abs: 1e-14 });
    expect(t.kink).toEqual([0, 0, 0]);
  });

  test('a semicircular span has α = π (unwrapped), a span with a loop more than π', () => {
    const semi = buildSpanTable(splineFromCubics({ closed: false, points: [1, 0, 1, 4 / 3, -1, 4 / 3, -1, 0] }).spline, false);
    expectClose(semi.turning[0], Math.PI, { abs: 1e-14 });
    const loop = buildSpanTable(splineFromCubics({ closed: false, points: [0, 0, 3, 3, -2, 3, 1, 0] }).spline, false);
    expectClose(loop.turning[0], (3 * Math.PI) / 2, { abs: 1e-12 });
  });

  test('L_r agrees with bezier-js Bezier.length() and the total with splineArcLength', () => {
    const s = splineFromCubics(circle).spline;
    const t = buildSpanTable(s, true, { accuracy: 1e-10 });
    for (let r = 0; r < 4; r++) expectClose(t.spanLength[r], new Bezier(circle.points.slice(6 * r, 6 * r + 8)).length(), { rel: 1e-12 });
    expectClose(t.cumLength[4], splineArcLength(s, 1e-12), { abs: 1e-10 });
  });

  test('zero-length spans (a degenerate segment at a corner): L = α = 0, the corner kink counted once', () => {
    // square whose second corner carries a zero-length segment (four equal points)
    const sq = polygon([[0, 0], [1, 0], [1, 1], [0, 1]]);
    const pts = [...sq.points.slice(0, 8), 1, 0, 1, 0, 1, 0, ...sq.points.slice(8)];
    const t = buildSpanTable(splineFromCubics({ closed: true, points: pts }).spline, true);
    expectWellFormed(t);
    expect(t.spanLength[1]).toBe(0);
    expect(t.turning[1]).toBe(0);
    expect(t.kink[1]).toBe(0);
    expectClose(t.kink[2], Math.PI / 2, { abs: 1e-15 });
    expectClose(totalTurning(t), 2 * Math.PI, { abs: 1e-14 });
    // the same with duplicated control points from knot insertion beyond multiplicity 3
    let s = splineFromCubics(sq).spline;
    const corner = s.knots[7];
    for (let k = 0; k < 3; k++) s = insertKnot(s, corner);
    const t2 = buildSpanTable(s, true);
    expectWellFormed(t2);
    expect(t2.mult[2]).toBe(6);
    expectClose(totalTurning(t2), 2 * Math.PI, { abs: 1e-14 });
  });

  test('a zero-length first span of an open contour borrows the next tangent; all-degenerate gives zeros', () => {
    const pts = [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 2, 1, 3, 1];
    const t = buildSpanTable(splineFromCubics({ closed: false, points: pts }).spline, false);
    expectWellFormed(t);
    expect(t.kink).toEqual([0, 0, 0]);
    const point = buildSpanTable(splineFromCubics({ closed: true, points: [2, 2, 2, 2, 2, 2, 2, 2] }).spline, true);
    expectWellFormed(point);
    expect([...point.spanLength, ...point.turning, ...point.kink]).toEqual([0, 0, 0, 0]);
  });

  test('retracted handles: the kink uses the direction of the next control point (Q2 − Q0)', () => {
    // segment 1 ends along +x, segment 2 starts with Q1 = Q0 and heads to Q2 = (2, 1): kink = 45°
    const pts = [0, 0, 0.3, 0, 0.6, 0, 1, 0, 1, 0, 2, 1, 3, 1];
    const t = buildSpanTable(splineFromCubics({ closed: false, points: pts }).spline, false);
    expectClose(t.kink[1], Math.PI / 4, { abs: 1e-15 });
  });

  test('random splines (degenerate-biased): well formed, L_r and α_r are the span Bézier\'s length and turning', () => {
    fc.assert(
      fc.property(arbBSpline(), fc.boolean(), fc.integer({ min: 1, max: 30 }), (s, closed, N) => {
        const t = buildSpanTable(s, closed, { samplesPerSpan: N });
        expectWellFormed(t);
        expectClose(t.cumLength[t.u.length - 1], splineArcLength(s, 1e-10), { abs: 2e-6 });
        for (let r = 0; r + 1 < t.u.length; r++) {
          const c = spanToCubic(s, findSpan(s.knots, s.points.length / 2, t.u[r]));
          if (t.spanLength[r] === 0) continue; // a zero-length span (within 1e-12 of the extent)
          expectClose(t.spanLength[r], cubicArcLength(c, 0, 1, 1e-12), { abs: 2e-6 });
          expectClose(t.turning[r], cubicTurning(c), { abs: 1e-9 });
        }
      }),
      { numRuns: 200 },
    );
  });

  test('rejects bad options', () => {
    const s: BSpline = splineFromCubics(circle).spline;
    expect(() => buildSpanTable(s, true, { samplesPerSpan: 0 })).toThrow(RangeError);
    expect(() => buildSpanTable(s, true, { accuracy: -1 })).toThrow(RangeError);
  });

  describe('real glyphs: Σα + Σθ = ±2π for every contour (turning-number theorem), with soft knots', () => {
    for (const name of Object.keys(GLYPHS) as GlyphName[]) {
      test(name, () => {
        for (const dropZeroLength of [false, true]) {
          for (const contour of glyphContours(name, { dropZeroLength })) {
            const s = insertSoftKnots(splineFromCubics(contour).spline, 60);
            const t = buildSpanTable(s, true);
            expectWellFormed(t);
            expectClose(Math.abs(totalTurning(t)), 2 * Math.PI, { abs: 1e-9 });
          }
        }
      });
    }
  });
});
