// Inverse arc length of a cubic B-spline: the parameter at which a given length is reached.
// Reference: bracketing by span, then safeguarded Newton within the span (Numerical Recipes, 3rd
// ed., §9.4).

import { cubicArcLength, cubicParamAtLength } from '../geom/cubic-arc-length.js';
import { DEFAULT_ACCURACY } from '../geom/tolerance.js';
import { controlPointCount, type BSpline } from './bspline.js';
import { spanToCubic } from './spline-to-cubics.js';

/**
 * The parameter u at which the arc length from the domain start reaches s.
 *
 *   find u with L(K[3], u) = s
 *
 * The span holding s is found from the cumulative span lengths (each measured to an equal share
 * of accuracy/2); inside it the Bézier's own inverse (`cubicParamAtLength`, safeguarded Newton on
 * a shrinking bracket) is solved to accuracy/2, and mapped back by u = K[j] + t·(K[j+1] − K[j]).
 * Where several parameters have the same length (zero-length pieces) the smallest is returned.
 *
 * Accuracy contract: |L(K[3], u) − s| ≤ accuracy, or u is within an ulp or two of the exact
 * answer (a tiny span traversed fast can have |dL/du|·ulp(u) > accuracy).
 *
 * @param spline - the B-spline
 * @param s - arc length from the domain start, clamped to [0, total length]
 * @param accuracy - absolute accuracy in the curve's units, > 0
 * @returns u in the domain
 * @throws RangeError if accuracy is not positive
 * @see W. H. Press et al., Numerical Recipes, 3rd ed., 2007, §9.4 (rtsafe).
 */
export function paramAtLength(spline: BSpline, s: number, accuracy = DEFAULT_ACCURACY): number {
  if (!(accuracy > 0)) throw new RangeError(`paramAtLength: accuracy must be > 0, got ${accuracy}`);
  const n = controlPointCount(spline);
  const K = spline.knots;
  if (!(s > 0)) return K[3];
  const spans: number[] = [];
  for (let j = 3; j <= n - 1; j++) if (K[j] < K[j + 1]) spans.push(j);
  const share = accuracy / (2 * spans.length);
  let before = 0;
  for (const j of spans) {
    const cubic = spanToCubic(spline, j);
    const len = cubicArcLength(cubic, 0, 1, share);
    if (before + len >= s && len > 0) {
      const t = cubicParamAtLength(cubic, s - before, accuracy / 2);
      return t >= 1 ? K[j + 1] : K[j] + t * (K[j + 1] - K[j]);
    }
    before += len;
  }
  return K[n];
}
