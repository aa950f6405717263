// Encoding of one pair of equalised splines: knots mapped to a common length-like range and
// rounded together with the points.

import type { BSpline } from '../bspline/bspline.js';
import type { SplineV1 } from '../format/types.js';
import { roundNumber } from '../format/round-number.js';

/**
 * Both splines of a contour pair as stored in a document.
 *
 * Knots: each knot vector is mapped affinely onto [0, range] (the shapes do not change under an
 * affine map of the parameter), with `range` the mean arc length of the two curves, so knots are
 * in length units and the same `decimals` suit them and the points. If rounding would merge two
 * distinct knot values (which would change a curve's continuity structure), knots get more
 * decimals, up to 6 more.
 *
 * @param range common knot range, > 0
 * @param decimals decimal places of the points
 */
export function encodeSplinePair(a: BSpline, b: BSpline, range: number, decimals: number): [SplineV1, SplineV1] {
  const ka = normalizeKnots(a.knots, range);
  const kb = normalizeKnots(b.knots, range);
  let kd = decimals;
  while (kd < decimals + 6 && (!keepsDistinct(ka, kd) || !keepsDistinct(kb, kd))) kd++;
  const enc = (s: BSpline, k: number[]): SplineV1 => ({
    knots: k.map((x) => roundNumber(x, kd)),
    points: s.points.map((x) => roundNumber(x, decimals)),
  });
  return [enc(a, ka), enc(b, kb)];
}

/** Knots mapped affinely so the domain [K[3], K[n]] becomes [0, range]. */
function normalizeKnots(K: readonly number[], range: number): number[] {
  const n = K.length - 4;
  const lo = K[3];
  const hi = K[n];
  const f = hi > lo ? range / (hi - lo) : 0;
  return K.map((k) => (k - lo) * f);
}

function keepsDistinct(K: readonly number[], decimals: number): boolean {
  for (let i = 1; i < K.length; i++) {
    if (K[i] !== K[i - 1] && roundNumber(K[i], decimals) === roundNumber(K[i - 1], decimals)) return false;
  }
  return true;
}
