// fast-check generators for B-spline tests, biased toward degenerate input (docs/design.md
// §10.5, after polycool): coincident control points, collinear runs, repeated knots, tiny
// spans, C0–C3 joints of known kind.

import fc from 'fast-check';
import { boundsExtent, controlBounds } from '../../src/shape/control-bounds.js';
import type { BSpline } from '../../src/bspline/bspline.js';
import { insertKnots } from '../../src/bspline/insert-knot.js';
import type { JointKind } from '../../src/bspline/spline-from-cubics.js';

/** A coordinate in [−100, 100], sometimes a small integer (exact ties between points). */
export const arbCoord = (): fc.Arbitrary<number> =>
  fc.oneof(
    { weight: 4, arbitrary: fc.double({ min: -100, max: 100, noNaN: true, noDefaultInfinity: true }) },
    { weight: 1, arbitrary: fc.integer({ min: -3, max: 3 }) },
  );

/** A number uniformly distributed in [lo, hi] (no bias toward special values or ties). */
export const arbUniform = (lo: number, hi: number): fc.Arbitrary<number> =>
  fc.noBias(fc.integer({ min: 0, max: 0x7fffffff })).map((i) => lo + ((hi - lo) * i) / 0x7fffffff);

/** A generic coordinate in [−100, 100]: uniform, so ties and collinear triples are (almost) never drawn. */
export const arbGenericCoord = (): fc.Arbitrary<number> => arbUniform(-100, 100);

/** How the next control point relates to the previous ones. */
type PointMove = { kind: 'free'; x: number; y: number } | { kind: 'same' } | { kind: 'collinear'; f: number } | { kind: 'tiny'; dx: number; dy: number };

const arbMove = (degenerate: boolean): fc.Arbitrary<PointMove> =>
  degenerate
    ? fc.oneof(
        { weight: 5, arbitrary: fc.record({ kind: fc.constant('free' as const), x: arbCoord(), y: arbCoord() }) },
        { weight: 1, arbitrary: fc.record({ kind: fc.constant('same' as const) }) },
        { weight: 1, arbitrary: fc.record({ kind: fc.constant('collinear' as const), f: fc.double({ min: -2, max: 3, noNaN: true }) }) },
        { weight: 1, arbitrary: fc.record({ kind: fc.constant('tiny' as const), dx: fc.double({ min: -1e-9, max: 1e-9, noNaN: true }), dy: fc.double({ min: -1e-9, max: 1e-9, noNaN: true }) }) },
      )
    : fc.record({ kind: fc.constant('free' as const), x: arbGenericCoord(), y: arbGenericCoord() });

/** n control points (interleaved), with coincident points, collinear runs and tiny steps when `degenerate`. */
export const arbControlPoints = (n: number, degenerate = true): fc.Arbitrary<number[]> =>
  fc.array(arbMove(degenerate), { minLength: n, maxLength: n }).map((moves) => {
    const out: number[] = [];
    for (let i = 0; i < n; i++) {
      const m = moves[i];
      const k = out.length;
      if (m.kind === 'free' || k === 0) {
        out.push(m.kind === 'free' ? m.x : 0, m.kind === 'free' ? m.y : 0);
      } else if (m.kind === 'same') {
        out.push(out[k - 2], out[k - 1]);
      } else if (m.kind === 'tiny') {
        out.push(out[k - 2] + m.dx, out[k - 1] + m.dy);
      } else if (k >= 4) {
        // on the line through the previous two points
        out.push(out[k - 4] + m.f * (out[k - 2] - out[k - 4]), out[k - 3] + m.f * (out[k - 1] - out[k - 3]));
      } else {
        out.push(out[k - 2] + 1, out[k - 1]);
      }
    }
    return out;
  });

/**
 * A clamped cubic B-spline with 4…maxPoints control points and interior knots of multiplicity
 * 1–3 (repeated knots), occasionally tiny spans; knots in [0, ~30].
 */
export const arbBSpline = (options: { maxPoints?: number; degenerate?: boolean } = {}): fc.Arbitrary<BSpline> => {
  const maxPoints = options.maxPoints ?? 12;
  const degenerate = options.degenerate ?? true;
  return fc
    .record({
      start: fc.oneof(fc.constant(0), fc.double({ min: -10, max: 10, noNaN: true })),
      gaps: fc.array(
        fc.oneof(
          { weight: 6, arbitrary: fc.double({ min: 0.05, max: 3, noNaN: true }) },
          { weight: degenerate ? 1 : 0, arbitrary: fc.double({ min: 1e-6, max: 1e-3, noNaN: true }) },
        ),
        { minLength: 1, maxLength: maxPoints },
      ),
      mults: fc.array(fc.integer({ min: 1, max: 3 }), { minLength: maxPoints, maxLength: maxPoints }),
    })
    .chain(({ start, gaps, mults }) => {
      // Distinct knot values start < v1 < … ; interior ones get multiplicity mults[i].
      const values = [start];
      for (const g of gaps) values.push(values[values.length - 1] + g);
      const interior: number[] = [];
      let budget = maxPoints - 4;
      for (let i = 1; i < values.length - 1 && budget > 0; i++) {
        const m = Math.min(mults[i], budget);
        for (let k = 0; k < m; k++) interior.push(values[i]);
        budget -= m;
      }
      const a = values[0];
      const b = values[values.length - 1];
      const knots = [a, a, a, a, ...interior.filter((v) => v < b), b, b, b, b];
      const n = knots.length - 4;
      return arbControlPoints(n, degenerate).map((points): BSpline => ({ knots, points }));
    });
};

/** A parameter in the spline's domain, biased to existing knots and the ends. */
export const arbDomainParam = (s: BSpline): fc.Arbitrary<number> => {
  const n = s.points.length / 2;
  const a = s.knots[3];
  const b = s.knots[n];
  const domainKnots = s.knots.slice(3, n + 1);
  return fc.oneof(
    { weight: 3, arbitrary: fc.double({ min: 0, max: 1, noNaN: true }).map((w) => Math.min(b, a + w * (b - a))) },
    { weight: 2, arbitrary: fc.constantFrom(...domainKnots) },
    { weight: 1, arbitrary: fc.constantFrom(a, b) },
  );
};

/** Parameters at which to compare two curves on the same domain: uniform samples plus every knot. */
export function domainSamples(s: BSpline, count = 33): number[] {
  const n = s.points.length / 2;
  const a = s.knots[3];
  const b = s.knots[n];
  const out: number[] = [];
  for (let i = 0; i < count; i++) out.push(a + ((b - a) * i) / (count - 1));
  out[count - 1] = b;
  for (let m = 3; m <= n; m++) out.push(s.knots[m]);
  return out;
}

/** Larger side of the control-point bounding box (≥ 1e-300 so it can scale a tolerance). */
export function controlExtent(points: readonly number[]): number {
  return Math.max(boundsExtent(controlBounds(points)), 1e-300);
}

/** Largest |coordinate| (≥ 1e-300): the scale of the rounding error of computed points. */
export function coordinateScale(points: readonly number[]): number {
  let m = 1e-300;
  for (const v of points) m = Math.max(m, Math.abs(v));
  return m;
}

/** A B-spline whose Bézier string has interior joints of known kind (as in docs/design.md Appendix A.2:
 * "200 random strings with mixed C0–C3 joints"). */
export interface JointedSpline {
  /** The spline with a triple knot at every C3 joint (so its Bézier segments are the string). */
  readonly spline: BSpline;
  /** The kind of each joint of the string, in order. */
  readonly joints: JointKind[];
  /** The spline without the C3 knots: what splineFromCubics should rebuild (up to knot scaling). */
  readonly reduced: BSpline;
}

const MULT: Record<Exclude<JointKind, 'C3'>, number> = { C0: 3, C1: 2, C2: 1 };

/**
 * A random spline whose Bézier string has 1…maxJoints interior joints with random kinds C0–C3:
 * C0/C1/C2 joints are knots of multiplicity 3/2/1 of a random spline with generic control points
 * (so no joint is accidentally smoother); each C3 joint is a triple knot inserted inside one
 * polynomial piece afterwards. Span lengths vary over 0.05…5 (non-uniform knots).
 */
export const arbJointedSpline = (maxJoints = 10): fc.Arbitrary<JointedSpline> =>
  fc
    .record({
      kinds: fc.array(fc.constantFrom<JointKind>('C0', 'C1', 'C2', 'C3'), { minLength: 1, maxLength: maxJoints }),
      start: arbUniform(-5, 5),
      gaps: fc.array(arbUniform(0.05, 5), { minLength: maxJoints + 1, maxLength: maxJoints + 1 }),
    })
    .chain(({ kinds, start, gaps }) => {
      const values = [start];
      for (let i = 0; i <= kinds.length; i++) values.push(values[values.length - 1] + gaps[i]);
      const a = values[0];
      const b = values[values.length - 1];
      const interior: number[] = [];
      const c3: number[] = [];
      kinds.forEach((k, i) => {
        const v = values[i + 1];
        if (k === 'C3') c3.push(v, v, v);
        else for (let m = 0; m < MULT[k]; m++) interior.push(v);
      });
      const knots = [a, a, a, a, ...interior, b, b, b, b];
      const n = knots.length - 4;
      return arbControlPoints(n, false).map((points): JointedSpline => {
        const reduced: BSpline = { knots, points };
        return { spline: insertKnots(reduced, c3), joints: kinds, reduced };
      });
    });
