// Re-cutting a closed clamped spline at another knot, so that a chosen starting
// correspondence becomes the seam (docs/design.md §5.4).

import { controlPointCount, type BSpline } from './bspline.js';
import { insertKnot } from './insert-knot.js';

/**
 * The same closed curve, re-cut so its domain starts (and ends) at knot value `u`.
 *
 * The knot u is raised to multiplicity 3 by Boehm insertion (the curve passes through the
 * control point P = f(u,u,u) there), the spline is split at P into [u_0, u] and [u, u_R], and
 * the pieces are joined in the other order, the first shifted by the domain length u_R − u_0:
 *
 *   knots  [u, u, u, u, …(u, u_R]…, u_R, u_R, u_R, …([u_0, u] + Δ)…, u + Δ]
 *   points [f(u,u,u), …, P_n = P_1, …, f(u,u,u)]
 *
 * The old seam becomes an interior knot of multiplicity 3 (it was a clamped end, i.e. C0), the
 * new seam a clamped end. The curve traced is unchanged, only its start moves.
 *
 * @param spline closed clamped spline (first and last control points equal)
 * @param u a knot value inside the domain; u = the domain start returns a copy
 * @returns a new spline; `spline` is not modified
 * @throws RangeError if u is outside the open domain interval
 */
export function rotateClosedSpline(spline: BSpline, u: number): BSpline {
  const n0 = controlPointCount(spline);
  const K0 = spline.knots;
  const lo = K0[3];
  const hi = K0[n0];
  if (u === lo) return { knots: [...K0], points: [...spline.points] };
  if (!(u > lo && u < hi)) throw new RangeError(`rotateClosedSpline: u = ${u} is not inside the domain (${lo}, ${hi})`);
  let s: BSpline = spline;
  let mult = K0.filter((k) => k === u).length;
  while (mult < 3) {
    s = insertKnot(s, u);
    mult++;
  }
  const K = s.knots;
  const P = s.points;
  const n = controlPointCount(s);
  // First index p with K[p] = u; the point with blossom f(K[q+1], K[q+2], K[q+3]) = f(u,u,u) is q = p − 1.
  const p = K.indexOf(u);
  const q = p - 1;
  const delta = hi - lo;
  const knots: number[] = [u];
  for (let m = q + 1; m <= n + 2; m++) knots.push(K[m]);
  for (let m = 4; m <= q + 3; m++) knots.push(K[m] + delta);
  knots.push(u + delta);
  const points: number[] = [];
  for (let m = q; m < n; m++) points.push(P[2 * m], P[2 * m + 1]);
  for (let m = 1; m <= q; m++) points.push(P[2 * m], P[2 * m + 1]);
  return { knots, points };
}
