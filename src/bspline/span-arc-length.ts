// Arc length of a cubic B-spline between two parameters, with an absolute accuracy contract.
// Reference: adaptive Gauss–Legendre quadrature per polynomial piece (src/geom/cubic-arc-length.ts).

import { cubicArcLength } from '../geom/cubic-arc-length.js';
import { DEFAULT_ACCURACY } from '../geom/tolerance.js';
import { controlPointCount, type BSpline } from './bspline.js';
import { spanToCubic } from './spline-to-cubics.js';

/**
 * Arc length of the spline between parameters a and b, within `accuracy`.
 *
 *   L(a, b) = ∫ₐᵇ |C′(u)| du = Σ over the knot spans met: ∫ |B_j′(t)| dt on the span's Bézier
 *
 * Each non-degenerate span overlapping [a, b] is converted to its Bézier (eqs. 1–4) and integrated
 * by adaptive 16-point Gauss–Legendre quadrature (`cubicArcLength`) with an equal share of
 * `accuracy`. Degenerate spans contribute nothing.
 *
 * Accuracy contract: |L − exact| < accuracy (absolute, in the curve's units), down to the rounding
 * floor of ≈ 1e-15·L.
 *
 * @param spline - the B-spline
 * @param a - start parameter (clamped to the domain)
 * @param b - end parameter (clamped to the domain); b < a gives −L(b, a)
 * @param accuracy - absolute accuracy in the curve's units, > 0; default DEFAULT_ACCURACY
 * @returns the (signed) arc length
 * @throws RangeError if accuracy is not positive
 * @see P. J. Davis & P. Rabinowitz, Methods of Numerical Integration, 2nd ed., 1984, §6.2.
 * @see T. W. Sederberg & E. Greenwood, "Shape blending of 2-D piecewise curves", 1995, §5 (arc
 *      length of the spans between knots).
 */
export function spanArcLength(spline: BSpline, a: number, b: number, accuracy = DEFAULT_ACCURACY): number {
  if (!(accuracy > 0)) throw new RangeError(`spanArcLength: accuracy must be > 0, got ${accuracy}`);
  if (b < a) return -spanArcLength(spline, b, a, accuracy);
  const n = controlPointCount(spline);
  const K = spline.knots;
  const lo = Math.max(a, K[3]);
  const hi = Math.min(b, K[n]);
  if (!(hi > lo)) return 0;
  const spans: number[] = [];
  for (let j = 3; j <= n - 1; j++) if (K[j] < K[j + 1] && K[j + 1] > lo && K[j] < hi) spans.push(j);
  const share = accuracy / spans.length;
  let total = 0;
  for (const j of spans) {
    const w = K[j + 1] - K[j];
    const t0 = lo > K[j] ? (lo - K[j]) / w : 0;
    const t1 = hi < K[j + 1] ? (hi - K[j]) / w : 1;
    total += cubicArcLength(spanToCubic(spline, j), t0, t1, share);
  }
  return total;
}

/**
 * Total arc length of the spline over its domain, within `accuracy`.
 *
 *   L = spanArcLength(spline, K[3], K[n], accuracy)
 *
 * @param spline - the B-spline
 * @param accuracy - absolute accuracy in the curve's units, > 0
 * @returns the length
 * @see spanArcLength
 */
export function splineArcLength(spline: BSpline, accuracy = DEFAULT_ACCURACY): number {
  const n = controlPointCount(spline);
  return spanArcLength(spline, spline.knots[3], spline.knots[n], accuracy);
}
