// A cubic B-spline drawn as Bézier segments (Sederberg & Greenwood 1995, §3.2, eqs. 1–4).

import type { PathSink } from './path-sink.js';

/**
 * Draws the clamped cubic B-spline (knots `k`, n control points `p` interleaved) into `sink`:
 * a moveTo, then one bezierCurveTo per span of positive width, then closePath if `closed`.
 *
 * For the span [u₂, u₃] with neighbouring knots u₀ … u₅ and control points d₀ … d₃, the Bézier
 * points are the blossom values f(u₂,u₂,u₂), f(u₂,u₂,u₃), f(u₂,u₃,u₃), f(u₃,u₃,u₃):
 *   Q₁ = ((u₄−u₂)d₁ + (u₂−u₁)d₂)/(u₄−u₁),  Q₂ = ((u₄−u₃)d₁ + (u₃−u₁)d₂)/(u₄−u₁),
 *   Q₃ = ((u₄−u₃)Q₂ + (u₃−u₂)·f(u₃,u₃,u₄))/(u₄−u₂),  f(u₃,u₃,u₄) = ((u₅−u₃)d₂ + (u₃−u₂)d₃)/(u₅−u₂).
 * Q₀ is the previous span's Q₃; for the first span of positive width it is d₀, because the
 * start is clamped (k₁ = k₂ = k₃, checked by checkDrawable, so u₀ = u₁ = u₂ there and
 * f(u₂,u₂,u₂) = d₀). Every denominator is at least u₃ − u₂ > 0. Zero-width spans (eq. 5: a
 * point) are skipped; the string stays continuous because consecutive segments share their end
 * points.
 */
export function emitSpline(sink: PathSink, k: Float64Array, p: Float64Array, closed: boolean): void {
  const n = p.length / 2;
  let first = true;
  for (let j = 3; j < n; j++) {
    if (!(k[j + 1] > k[j])) continue;
    const o = 2 * (j - 3);
    if (first) sink.moveTo(p[o], p[o + 1]);
    bezier(k, p, j, o, 0);
    bezier(k, p, j, o + 1, 1);
    sink.bezierCurveTo(q[0], q[1], q[2], q[3], q[4], q[5]);
    first = false;
  }
  // The domain is never empty (checkDrawable), so at least one segment was drawn.
  if (closed) sink.closePath();
}

/** Scratch for one segment: Q₁, Q₂, Q₃ as x, y pairs, bezierCurveTo's argument order (no allocation per frame). */
const q = new Float64Array(6);

/** One coordinate of the span's Q₁…Q₃ (see emitSpline), from p[o], p[o+2], p[o+4], p[o+6]. */
function bezier(k: Float64Array, p: Float64Array, j: number, o: number, at: number): void {
  const u1 = k[j - 1], u2 = k[j], u3 = k[j + 1], u4 = k[j + 2], u5 = k[j + 3];
  const d1 = p[o + 2], d2 = p[o + 4], d3 = p[o + 6];
  const w = u4 - u1;
  const q2 = ((u4 - u3) * d1 + (u3 - u1) * d2) / w;
  q[at] = ((u4 - u2) * d1 + (u2 - u1) * d2) / w;
  q[at + 2] = q2;
  q[at + 4] = ((u4 - u3) * q2 + ((u3 - u2) * ((u5 - u3) * d2 + (u3 - u2) * d3)) / (u5 - u2)) / (u4 - u2);
}
