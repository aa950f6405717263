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
  // o = 2(j − 3): the span's d₀. Each knot difference is taken once per span, for x and y
  // alike, straight into bezierCurveTo's arguments: the formula above term for term (the same
  // doubles), and cheaper than working it out per coordinate through a scratch array.
  for (let j = 3, o = 0, first = 1; j < p.length / 2; j++, o += 2) {
    const u1 = k[j - 1], u2 = k[j], u3 = k[j + 1], u4 = k[j + 2], u5 = k[j + 3];
    if (u3 > u2) {
      if (first) sink.moveTo(p[o], p[o + 1]);
      first = 0;
      const w = u4 - u1, a = u4 - u3, b = u3 - u1, c = u4 - u2, d = u2 - u1, e = u3 - u2, f = u5 - u3, g = u5 - u2;
      const x1 = p[o + 2], y1 = p[o + 3], x2 = p[o + 4], y2 = p[o + 5];
      const qx = (a * x1 + b * x2) / w, qy = (a * y1 + b * y2) / w;
      sink.bezierCurveTo((c * x1 + d * x2) / w, (c * y1 + d * y2) / w, qx, qy, (a * qx + (e * (f * x2 + e * p[o + 6])) / g) / c, (a * qy + (e * (f * y2 + e * p[o + 7])) / g) / c);
    }
  }
  // The domain is never empty (checkDrawable), so at least one segment was drawn.
  if (closed) sink.closePath();
}
