// Adaptive flattening of a cubic contour into a polyline, by recursive flatness-based subdivision.
// Reference: R. Willcocks, "Sufficiently flat" test, as used in Anti-Grain Geometry and pdf.js.

import type { CubicContour } from './types.js';
import type { Polyline } from './polyline.js';

/**
 * Deepest recursion per segment. 2^-18 of a segment's parameter range is far below any
 * flatness anyone asks for; the cap only guards against NaN or infinite input looping forever.
 */
const MAX_DEPTH = 18;

/**
 * Flatten a cubic contour to a polyline whose edges stay within `tolerance` of the curve.
 *
 * Each segment P0..P3 is halved by de Casteljau until it is "sufficiently flat":
 *
 *   u = 3·P1 − 2·P0 − P3,  v = 3·P2 − P0 − 2·P3,
 *   flat ⇔ max(uₓ², vₓ²) + max(u_y², v_y²) ≤ 16·tolerance².
 *
 * Why this bounds the error: B(t) − L(t), with L(t) = (1−t)·P0 + t·P3 the chord at the same
 * parameter, equals (1−t)²t·u + (1−t)t²·v, so each coordinate is at most
 * t(1−t)·max(|uᵢ|, |vᵢ|) ≤ max(|uᵢ|, |vᵢ|)/4. Hence |B(t) − L(t)| ≤ tolerance for every t, and
 * every point of the curve lies within `tolerance` of its polyline edge (and vice versa).
 *
 * Output size grows like O(segments · √(curvature·size / tolerance)); straight segments (lines
 * elevated to cubics) always produce a single edge.
 *
 * @param contour - cubic contour (`points` interleaved: start, then c1, c2, end per segment)
 * @param tolerance - largest allowed distance between curve and polyline, in user units; > 0
 *   (raised to 2^-40 of the largest coordinate: finer only measures rounding)
 * @returns a new polyline that starts at the contour's start and passes through every segment
 *   end point (so a closed contour gives a closed polyline whose last vertex equals its first)
 * @throws RangeError if `tolerance` is not a positive finite number
 * @see R. Willcocks, "Piecewise linear approximation of Bézier curves", 2000 (the flatness
 *   test); M. Shemanarev, Anti-Grain Geometry, "Adaptive subdivision of Bezier curves", 2005.
 */
export function flattenContour(contour: CubicContour, tolerance: number): Polyline {
  if (!(tolerance > 0 && Number.isFinite(tolerance))) {
    throw new RangeError(`flattenContour: tolerance must be a positive finite number, got ${tolerance}`);
  }
  const p = contour.points;
  const out: number[] = [p[0], p[1]];
  // No finer than the coordinates' own rounding (about 1e-12 of their magnitude): below it the
  // flatness test only measures rounding noise, and every cubic would split to MAX_DEPTH.
  let m = 0;
  for (let i = 0; i < p.length; i++) m = Math.max(m, Math.abs(p[i]));
  const tol = Math.max(tolerance, m * 2 ** -40);
  const limit = 16 * tol * tol;
  const segments = (p.length - 2) / 6;
  for (let s = 0; s < segments; s++) {
    const k = 6 * s;
    subdivide(out, p[k], p[k + 1], p[k + 2], p[k + 3], p[k + 4], p[k + 5], p[k + 6], p[k + 7], limit, 0);
  }
  return { closed: contour.closed, vertices: out };
}

/** Append the flattened segment (without its start point) to `out`. */
function subdivide(
  out: number[],
  x0: number, y0: number, x1: number, y1: number,
  x2: number, y2: number, x3: number, y3: number,
  limit: number, depth: number,
): void {
  const ux = 3 * x1 - 2 * x0 - x3, uy = 3 * y1 - 2 * y0 - y3;
  const vx = 3 * x2 - x0 - 2 * x3, vy = 3 * y2 - y0 - 2 * y3;
  const d = Math.max(ux * ux, vx * vx) + Math.max(uy * uy, vy * vy);
  if (!(d > limit) || depth >= MAX_DEPTH) {
    out.push(x3, y3);
    return;
  }
  // de Casteljau at t = ½.
  const ax = (x0 + x1) / 2, ay = (y0 + y1) / 2;
  const bx = (x1 + x2) / 2, by = (y1 + y2) / 2;
  const cx = (x2 + x3) / 2, cy = (y2 + y3) / 2;
  const abx = (ax + bx) / 2, aby = (ay + by) / 2;
  const bcx = (bx + cx) / 2, bcy = (by + cy) / 2;
  const mx = (abx + bcx) / 2, my = (aby + bcy) / 2;
  subdivide(out, x0, y0, ax, ay, abx, aby, mx, my, limit, depth + 1);
  subdivide(out, mx, my, bcx, bcy, cx, cy, x3, y3, limit, depth + 1);
}
