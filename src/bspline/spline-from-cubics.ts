// Conversion of a string of cubic Bézier segments into one cubic B-spline, merging C1/C2/C3 joints
// (the paper's §3.4 append procedure with the corrected formulas of docs/design.md §2.4).
// Reference: T. W. Sederberg & E. Greenwood, "Shape blending of 2-D piecewise curves", 1995, §3.4.

import { cubicArcLength } from '../geom/cubic-arc-length.js';
import {
  COLLINEAR_ANGLE_TOLERANCE,
  CONTINUITY_RELATIVE_TOLERANCE,
  ZERO_LENGTH_RELATIVE_TOLERANCE,
} from '../geom/tolerance.js';
import type { CubicContour } from '../shape/types.js';
import type { BSpline } from './bspline.js';
import { boundsExtent, controlBounds } from '../shape/control-bounds.js';

/** Continuity class of a joint between consecutive Bézier segments, as merged into the spline. */
export type JointKind = 'C0' | 'C1' | 'C2' | 'C3';

/** How the parameter length e − b of a segment that starts a new C0 piece is chosen. */
export type KnotSpacing = 'arc-length' | 'chord' | 'uniform';

/** Options of `splineFromCubics`. */
export interface SplineFromCubicsOptions {
  /** Angle (radians) within which d0 = P_n − P_{n−1} and d1 = Q1 − P_n count as the same direction.
   * Default COLLINEAR_ANGLE_TOLERANCE. */
  readonly angleTolerance?: number;
  /** Distance (world units) for the C2 and C3 tests. Default CONTINUITY_RELATIVE_TOLERANCE × the
   * contour's extent (the larger side of its control-point bounding box). */
  readonly tolerance?: number;
  /** Highest continuity merged; 'C0' keeps every Bézier joint as a triple knot. Default 'C3'. */
  readonly maxContinuity?: JointKind;
  /** Parameter length of the first segment and of each segment after a C0 joint: its arc length
   * (default), its chord |Q3 − Q0|, or 1 (the paper's [0,0,0,0,1,1,1,1]). Never below
   * ZERO_LENGTH_RELATIVE_TOLERANCE × extent (1 if the extent is 0), so always > 0. */
  readonly spacing?: KnotSpacing;
}

/** Result of `splineFromCubics`. */
export interface SplineFromCubicsResult {
  /** The clamped cubic B-spline, first knot 0. For a closed contour P_1 = P_n exactly (the seam). */
  readonly spline: BSpline;
  /** Kind of each interior joint: joints[s] is between segments s and s + 1 (segments − 1 entries). */
  readonly joints: JointKind[];
  /** Parameter of every segment end (segments + 1 entries, ascending from 0): segment s of the
   * input is the curve on [params[s], params[s+1]]. At a C3 joint this value is no knot any more;
   * `insertKnots(spline, [p, p, p])` there restores the segment boundary. */
  readonly params: number[];
}

const ORDER: Record<JointKind, number> = { C0: 0, C1: 1, C2: 2, C3: 3 };

/**
 * Convert a string of cubic Bézier segments into one clamped cubic B-spline (first knot 0).
 *
 * Start: the first Bézier with knots [0,0,0,0,b,b,b,b]. Then, with the spline ending in knots
 * […, k_{i−2}, k_{i−1}, k_i, b, b, b, (b)] and points …, P_{n−3}, P_{n−2}, P_{n−1}, P_n, append the
 * Bézier P_n, Q1, Q2, Q3 (d0 = P_n − P_{n−1}, d1 = Q1 − P_n):
 *
 *   C0  if d0 or d1 is zero (≤ ZERO_LENGTH_RELATIVE_TOLERANCE·extent), or their angle exceeds the
 *       angle tolerance, or they point in opposite directions, or (after e below) the C1 joint
 *       ((e − b)·P_{n−1} + (b − k_i)·Q1)/(e − k_i) misses P_n by more than TOL:
 *       knots […, b, b, b, e, e, e, e], points […, P_n, Q1, Q2, Q3]; e − b from `spacing`.
 *   else e = b + (b − k_i)·|d1|/|d0|                                       (corrected C1 condition)
 *       Pα(old) = ((b − e)·P_{n−2} + (e − k_{i−1})·P_{n−1}) / (b − k_{i−1})
 *       Pα(new) = ((e − k_i)·Q1 − (b − k_i)·Q2) / (e − b)                     (corrected)
 *   C1  if |Pα(old) − Pα(new)| > TOL: knots […, k_i, b, b, e×4], points […, P_{n−1}, Q1, Q2, Q3].
 *   else Pα = Pα(old),
 *       Pβ = ((b − e)·P_{n−3} + (e − k_{i−2})·P_{n−2}) / (b − k_{i−2})        (corrected)
 *       Pγ = ((b − k_i)·Q3 + (k_i − e)·Q2) / (b − e)
 *   C3  if |Pα − ((e − b)·Pβ + (b − k_{i−1})·Pγ) / (e − k_{i−1})| ≤ TOL:
 *       knots […, k_{i−1}, k_i, e×4] (b removed), points […, P_{n−3}, Pβ, Pγ, Q3].
 *   C2  otherwise: knots […, k_i, b, e×4], points […, P_{n−2}, Pα, Q2, Q3].
 *
 * All denominators are positive (k_{i−2} ≤ k_{i−1} ≤ k_i < b < e). TOL is in world units (the
 * paper's printed C2 test carries a parameter-squared factor, so |Pα(old) − Pα(new)| is compared
 * directly). The joint-position check [ours] bounds the round-trip error at merged joints by
 * about TOL: handles collinear within the angle tolerance but long enough that the dropped P_n
 * would move by more than TOL stay C0.
 *
 * Degenerate input is kept, never dropped: a zero-length segment becomes a span of parameter
 * length ZERO_LENGTH_RELATIVE_TOLERANCE·extent whose control points coincide. A contour without
 * segments (one point) gives four copies of the point on [0, 1].
 *
 * Complexity O(segments).
 *
 * @param contour - the Bézier string (`points`: start, then c1, c2, end per segment); not modified
 * @param options - tolerances, highest merged continuity, knot spacing
 * @returns a new spline, the joint kinds and the parameter of every segment end
 * @throws RangeError if `contour.points` does not have length 2 + 6·segments
 * @see T. W. Sederberg & E. Greenwood, "Shape blending of 2-D piecewise curves", Mathematical
 *      Methods in CAGD III, 1995, §3.4 (table of appended knots and control points).
 * @see docs/design.md §2.4 for the three corrected formulas (C1 condition, Pα(new), Pβ) and their
 *      numerical verification (200/200 random strings rebuilt).
 */
export function splineFromCubics(contour: CubicContour, options: SplineFromCubicsOptions = {}): SplineFromCubicsResult {
  const src = contour.points;
  const segments = (src.length - 2) / 6;
  if (!(src.length >= 2 && Number.isInteger(segments))) {
    throw new RangeError(`splineFromCubics: points must have length 2 + 6·segments, got ${src.length}`);
  }
  const extent = boundsExtent(controlBounds(src));
  const zeroTol = ZERO_LENGTH_RELATIVE_TOLERANCE * extent;
  const tol = options.tolerance ?? CONTINUITY_RELATIVE_TOLERANCE * extent;
  const angleTol = options.angleTolerance ?? COLLINEAR_ANGLE_TOLERANCE;
  const maxOrder = ORDER[options.maxContinuity ?? 'C3'];
  const spacing = options.spacing ?? 'arc-length';
  const floor = extent > 0 ? zeroTol : 1;

  if (segments === 0) {
    const [x, y] = [src[0], src[1]];
    return { spline: { knots: [0, 0, 0, 0, 1, 1, 1, 1], points: [x, y, x, y, x, y, x, y] }, joints: [], params: [0] };
  }

  /** Knot e after b for a segment starting a new C0 piece (offset o into src). */
  const c0Knot = (b: number, o: number): number => {
    let len: number;
    if (spacing === 'uniform') len = 1;
    else if (spacing === 'chord') len = Math.hypot(src[o + 6] - src[o], src[o + 7] - src[o + 1]);
    else len = cubicArcLength(src.slice(o, o + 8), 0, 1, Math.max(1e-9 * extent, Number.MIN_VALUE));
    const step = Math.max(len, floor, 4 * Number.EPSILON * Math.abs(b));
    const e = b + step;
    return e > b ? e : b + 1;
  };

  const K: number[] = [];
  const P: number[] = src.slice(0, 8);
  const b0 = c0Knot(0, 0);
  K.push(0, 0, 0, 0, b0, b0, b0, b0);
  const joints: JointKind[] = [];
  const params: number[] = [0, b0];

  for (let s = 1; s < segments; s++) {
    const o = 6 * s; // Q0 at src[o], Q1 at src[o+2], Q2 at src[o+4], Q3 at src[o+6]
    const q1x = src[o + 2], q1y = src[o + 3];
    const q2x = src[o + 4], q2y = src[o + 5];
    const q3x = src[o + 6], q3y = src[o + 7];
    const n = P.length / 2;
    const b = K[n]; // = K[n+1] = K[n+2] = K[n+3]
    const ki = K[n - 1];
    const ki1 = K[n - 2];
    const ki2 = K[n - 3];
    const pn = 2 * (n - 1), pn1 = 2 * (n - 2), pn2 = 2 * (n - 3), pn3 = 2 * (n - 4);
    const d0x = P[pn] - P[pn1], d0y = P[pn + 1] - P[pn1 + 1];
    const d1x = q1x - P[pn], d1y = q1y - P[pn + 1];
    const l0 = Math.hypot(d0x, d0y), l1 = Math.hypot(d1x, d1y);

    let kind: JointKind = 'C0';
    let e = Number.NaN;
    let pax = 0, pay = 0, pbx = 0, pby = 0, pgx = 0, pgy = 0;
    if (maxOrder >= 1 && l0 > zeroTol && l1 > zeroTol) {
      const angle = Math.atan2(Math.abs(d0x * d1y - d0y * d1x), d0x * d1x + d0y * d1y);
      if (angle <= angleTol) {
        e = b + ((b - ki) * l1) / l0;
        // The C1 spline drops P_n: its joint becomes ((e − b)·P_{n−1} + (b − k_i)·Q1)/(e − k_i),
        // on the segment P_{n−1}Q1. Accept only if that is P_n within TOL (handles collinear to
        // within the angle tolerance can still move a long joint visibly).
        const jx = ((e - b) * P[pn1] + (b - ki) * q1x) / (e - ki);
        const jy = ((e - b) * P[pn1 + 1] + (b - ki) * q1y) / (e - ki);
        if (e > b && Number.isFinite(e) && Math.hypot(jx - P[pn], jy - P[pn + 1]) <= tol) {
          kind = 'C1';
          if (maxOrder >= 2) {
            const wOld = b - ki1;
            const oldX = ((b - e) * P[pn2] + (e - ki1) * P[pn1]) / wOld;
            const oldY = ((b - e) * P[pn2 + 1] + (e - ki1) * P[pn1 + 1]) / wOld;
            const newX = ((e - ki) * q1x - (b - ki) * q2x) / (e - b);
            const newY = ((e - ki) * q1y - (b - ki) * q2y) / (e - b);
            if (Math.hypot(oldX - newX, oldY - newY) <= tol) {
              kind = 'C2';
              pax = oldX;
              pay = oldY;
              if (maxOrder >= 3) {
                pbx = ((b - e) * P[pn3] + (e - ki2) * P[pn2]) / (b - ki2);
                pby = ((b - e) * P[pn3 + 1] + (e - ki2) * P[pn2 + 1]) / (b - ki2);
                pgx = ((b - ki) * q3x + (ki - e) * q2x) / (b - e);
                pgy = ((b - ki) * q3y + (ki - e) * q2y) / (b - e);
                const cx = ((e - b) * pbx + (b - ki1) * pgx) / (e - ki1);
                const cy = ((e - b) * pby + (b - ki1) * pgy) / (e - ki1);
                if (Math.hypot(pax - cx, pay - cy) <= tol) kind = 'C3';
              }
            }
          }
        }
      }
    }

    switch (kind) {
      case 'C0':
        e = c0Knot(b, o);
        K.pop(); // the noise knot
        K.push(e, e, e, e);
        P.push(q1x, q1y, q2x, q2y, q3x, q3y);
        break;
      case 'C1':
        K.length -= 2;
        K.push(e, e, e, e);
        P.length -= 2;
        P.push(q1x, q1y, q2x, q2y, q3x, q3y);
        break;
      case 'C2':
        K.length -= 3;
        K.push(e, e, e, e);
        P.length -= 4;
        P.push(pax, pay, q2x, q2y, q3x, q3y);
        break;
      case 'C3':
        K.length -= 4;
        K.push(e, e, e, e);
        P.length -= 6;
        P.push(pbx, pby, pgx, pgy, q3x, q3y);
        break;
    }
    joints.push(kind);
    params.push(e);
  }
  return { spline: { knots: K, points: P }, joints, params };
}
