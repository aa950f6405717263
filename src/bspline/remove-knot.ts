// Knot removal for pairs of splines that share one knot structure (the two ends of a blend),
// with a bound on how far every curve involved moves: both ends and in-between frames.
//
// Removing one copy of the knot u = U[r] (the last copy: U[r] < U[r+1]) from a cubic spline
// is knot insertion run backwards. Inserting u back into the reduced spline (knots U without
// U[r], control points Q) gives the old control points where removal is exact:
//   P_i = Q_i                               for i < first = r − 3,
//   P_i = α_i·Q_i + (1 − α_i)·Q_{i−1}        for first ≤ i ≤ last = r − s (s: the multiplicity),
//   P_i = Q_{i−1}                           for i > last,
// with α_i = (u − U[i]) / (U[i+4] − U[i]) (Boehm's insertion written with the old knots; cf.
// Piegl & Tiller, The NURBS Book, §5.4). That is last − first + 1 equations for the
// last − first unknowns Q_first … Q_{last−1}: one too many. They are solved in the least-squares
// sense, and the residuals bound the error: inserting u into the reduced curve gives control
// points that differ from P by the residuals on the knots U, so (B-spline basis functions are
// non-negative and sum to one) the curves differ by at most the largest residual anywhere.

import type { BSpline } from './bspline.js';

/** The rows of one removal: the affected control points and the insertion weights. */
interface Rows {
  readonly first: number;
  readonly last: number;
  /** α_first … α_last. */
  readonly alpha: number[];
}

/**
 * Whether one copy of knot index r can be removed from a spline with knots U (r must be the
 * last copy of its value, strictly inside the domain), and the rows of that removal.
 */
function removalRows(U: ArrayLike<number>, r: number): Rows | null {
  const n = U.length - 4;
  const u = U[r];
  if (!(u < U[r + 1]) || !(u > U[3]) || !(u < U[n])) return null;
  let s = 1;
  while (U[r - s] === u) s++;
  const first = r - 3, last = r - s;
  if (last < first) return null;
  const alpha: number[] = [];
  for (let i = first; i <= last; i++) alpha.push((u - U[i]) / (U[i + 4] - U[i]));
  return { first, last, alpha };
}

/**
 * The least-squares new control points Q_first … Q_{last−1} (x, y interleaved) of removing the
 * knot of `rows` from control points P, and the largest residual.
 */
function solveRows(P: ArrayLike<number>, { first, last, alpha }: Rows): { q: number[]; residual: number } {
  const m = last - first; // unknowns; m + 1 equations
  const q = new Array<number>(2 * m);
  // All the points involved at one place (a collapsed end): the new ones are that point exactly.
  let same = true;
  for (let i = first; i <= last + 1 && same; i++) same = P[2 * i] === P[2 * first - 2] && P[2 * i + 1] === P[2 * first - 1];
  if (same) {
    for (let k = 0; k < m; k++) (q[2 * k] = P[2 * first - 2]), (q[2 * k + 1] = P[2 * first - 1]);
    return { q, residual: 0 };
  }
  const res = new Array<number>(2 * (m + 1)).fill(0);
  for (let d = 0; d < 2; d++) {
    // Row k (i = first + k): α_k·x_k + (1 − α_k)·x_{k−1} = P_i, with x_{−1} = P_{first−1} and
    // x_m = P_{last+1} known. Normal equations AᵀA x = Aᵀb (m ≤ 3 unknowns), in the scratch
    // arrays below: A[k][k] = α_k (k < m), A[k][k−1] = 1 − α_k (k ≥ 1), so AᵀA is tridiagonal;
    // its entries are summed row k by row k, as a dense product would (the same numbers).
    const lo = P[2 * (first - 1) + d], hi = P[2 * (last + 1) + d];
    for (let k = 0; k <= m; k++) {
      let v = P[2 * (first + k) + d];
      if (k === 0) v -= (1 - alpha[0]) * lo;
      if (k === m) v -= alpha[m] * hi;
      B[k] = v;
    }
    const w = m + 1;
    N.fill(0, 0, m * w);
    for (let k = 0; k <= m; k++) {
      const bk = B[k];
      if (k < m) {
        const a1 = alpha[k];
        N[k * w + m] += a1 * bk;
        N[k * w + k] += a1 * a1;
        if (k >= 1) N[k * w + k - 1] += a1 * (1 - alpha[k]);
      }
      if (k >= 1) {
        const a1 = 1 - alpha[k];
        N[(k - 1) * w + m] += a1 * bk;
        if (k < m) N[(k - 1) * w + k] += a1 * alpha[k];
        N[(k - 1) * w + k - 1] += a1 * a1;
      }
    }
    solveSmall(N, m, X);
    for (let k = 0; k < m; k++) q[2 * k + d] = X[k];
    for (let k = 0; k <= m; k++) res[2 * k + d] = (k < m ? alpha[k] * X[k] : 0) + (k >= 1 ? (1 - alpha[k]) * X[k - 1] : 0) - B[k];
  }
  let residual = 0;
  for (let k = 0; k <= m; k++) residual = Math.max(residual, Math.hypot(res[2 * k], res[2 * k + 1]));
  return { q, residual };
}

/** Scratch of solveRows: the right-hand sides, the augmented normal equations (m rows of m + 1), the solution. */
const B = new Float64Array(4), N = new Float64Array(12), X = new Float64Array(3);

/**
 * Gaussian elimination with partial pivoting on a small dense system (m ≤ 3), augmented: row r
 * is a[r·(m + 1) …], its last entry the right-hand side; x receives the solution (NaN where a
 * pivot is 0). The augmented rows are overwritten.
 */
function solveSmall(a: Float64Array, m: number, x: Float64Array): void {
  const w = m + 1;
  for (let c = 0; c < m; c++) {
    let p = c;
    for (let r = c + 1; r < m; r++) if (Math.abs(a[r * w + c]) > Math.abs(a[p * w + c])) p = r;
    if (p !== c) {
      for (let k = 0; k < w; k++) {
        const v = a[c * w + k];
        a[c * w + k] = a[p * w + k];
        a[p * w + k] = v;
      }
    }
    const piv = a[c * w + c];
    if (!(Math.abs(piv) > 0)) {
      x.fill(NaN, 0, m);
      return;
    }
    for (let r = c + 1; r < m; r++) {
      const f = a[r * w + c] / piv;
      for (let k = c; k <= m; k++) a[r * w + k] -= f * a[c * w + k];
    }
  }
  for (let c = m - 1; c >= 0; c--) {
    let v = a[c * w + m];
    for (let k = c + 1; k < m; k++) v -= a[c * w + k] * x[k];
    x[c] = v / a[c * w + c];
  }
}

/** Removes knot index r from `s` in place, rows first … last of its points becoming q. */
function removeInPlace(s: { knots: number[]; points: number[] }, r: number, rows: Rows, q: number[]): void {
  s.knots.splice(r, 1);
  s.points.splice(2 * rows.first, 2 * (rows.last - rows.first + 1), ...q);
}

/**
 * The largest residual of the removal rows of a frame: how far its curve moves. The frame's
 * knots are interpolated only where the rows need them (indices r − 4 … r + 4), not copied whole.
 */
function frameResidual(Ka: number[], Kb: number[], Pa: number[], Pb: number[], Qa: number[], Qb: number[], r: number, rows: Rows, t: number): number {
  const lerp = (x: number, y: number) => (1 - t) * x + t * y;
  const U = (i: number) => lerp(Ka[i], Kb[i]);
  const n = Ka.length - 4;
  const u = U(r);
  if (!(u < U(r + 1)) || !(u > U(3)) || !(u < U(n))) return Infinity;
  let s = 1;
  while (U(r - s) === u) s++;
  const { first, last } = rows;
  if (r - s !== last) return Infinity;
  // The frame's points: old P_t = lerp(Pa, Pb); new Q_t = lerp(Qa, Qb), with the boundary points unchanged.
  const Q = (i: number, d: number) => (i < first ? lerp(Pa[2 * i + d], Pb[2 * i + d]) : i >= last ? lerp(Pa[2 * (i + 1) + d], Pb[2 * (i + 1) + d]) : lerp(Qa[2 * (i - first) + d], Qb[2 * (i - first) + d]));
  let worst = 0;
  for (let i = first; i <= last; i++) {
    const a = (u - U(i)) / (U(i + 4) - U(i));
    const dx = a * Q(i, 0) + (1 - a) * Q(i - 1, 0) - lerp(Pa[2 * i], Pb[2 * i]);
    const dy = a * Q(i, 1) + (1 - a) * Q(i - 1, 1) - lerp(Pa[2 * i + 1], Pb[2 * i + 1]);
    worst = Math.max(worst, Math.hypot(dx, dy));
  }
  return worst;
}

/** In-between frames at which a removal is checked, besides both ends. */
export const LEAN_CHECK_TIMES: readonly number[] = [0.25, 0.5, 0.75];

/**
 * Removes every knot of a pair of splines with one knot structure that it can while no curve
 * moves by more than `tol`: not end A, not end B, and not the frame at any of LEAN_CHECK_TIMES
 * (knots and control points interpolated linearly, as the player draws them). The same knot
 * goes from both splines, so they keep one structure. Errors add up over removals (each control
 * point carries the bound of what moved it), so the result stays within `tol` of the input
 * everywhere checked. Knots are first mapped affinely onto [0, 1] (as the document stores them,
 * up to scale), so that the frames checked are the frames drawn. Greedy, left to right, in
 * sweeps that allow 1/8, 1/4, 1/2 and then all of `tol` per removal, so the knots that cost
 * least go first and the budget is not spent on the first knots met.
 */
export function removeKnotsPair(a: BSpline, b: BSpline, tol: number): [BSpline, BSpline] {
  if (!(tol > 0) || a.knots.length !== b.knots.length) return [a, b];
  // A still contour (one spline at both ends): every frame is that spline, so the pair's
  // removals are the spline's own, each solved once and no frame checked (the same result).
  const still = a === b;
  const A = { knots: unitKnots(a.knots), points: [...a.points] };
  const B = still ? A : { knots: unitKnots(b.knots), points: [...b.points] };
  const err = new Array<number>(A.points.length / 2).fill(0);
  for (const share of [1 / 8, 1 / 4, 1 / 2, 1, 1]) {
    let removed = false;
    for (let r = 4; r < A.knots.length - 4; r++) {
      const ra = removalRows(A.knots, r);
      const rb = still ? ra : removalRows(B.knots, r);
      if (!ra || !rb || ra.first !== rb.first || ra.last !== rb.last) continue;
      let carried = 0;
      for (let i = Math.max(0, ra.first - 1); i <= Math.min(err.length - 1, ra.last + 1); i++) carried = Math.max(carried, err[i]);
      const budget = Math.min(tol * share, tol - carried);
      if (!(budget > 0)) continue;
      const sa = solveRows(A.points, ra);
      if (!(sa.residual <= budget)) continue;
      const sb = still ? sa : solveRows(B.points, rb);
      if (!(sb.residual <= budget)) continue;
      let e = Math.max(sa.residual, sb.residual);
      for (const t of still ? [] : LEAN_CHECK_TIMES) {
        e = Math.max(e, frameResidual(A.knots, B.knots, A.points, B.points, sa.q, sb.q, r, ra, t));
        if (!(e <= budget)) break;
      }
      if (!(e <= budget)) continue;
      removeInPlace(A, r, ra, sa.q);
      if (!still) removeInPlace(B, r, rb, sb.q);
      const m = ra.last - ra.first;
      err.splice(ra.first, m + 1, ...new Array<number>(m).fill(carried + e));
      removed = true;
      r--; // the next knot now sits at index r
    }
    if (!removed && share === 1) break;
  }
  return [A, B];
}

/** Knots mapped affinely so the domain [K[3], K[n]] becomes [0, 1]. */
function unitKnots(K: readonly number[]): number[] {
  const n = K.length - 4;
  const lo = K[3], w = K[n] - lo;
  return K.map((k) => (w > 0 ? (k - lo) / w : 0));
}
