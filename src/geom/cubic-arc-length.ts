// Arc length of one cubic Bézier segment and its inverse, with an absolute accuracy contract.
// Reference: adaptive Gauss–Legendre quadrature (P. J. Davis & P. Rabinowitz, Methods of Numerical
// Integration, 2nd ed., 1984, §6.2); the inverse is a safeguarded Newton iteration (Numerical
// Recipes, 3rd ed., §9.4 "rtsafe").

import { cubicHodograph, type CubicPoints, type Hodograph } from './cubic.js';
import { gaussLegendre } from './gauss-legendre.js';
import { solveQuadratic } from './roots.js';
import { DEFAULT_ACCURACY } from './tolerance.js';

/** Order of the base rule. 16 points integrate |B′| of a smooth cubic piece to ~1e-15 relative. */
const RULE = gaussLegendre(16);

/** Bisection depth limit of the adaptive quadrature: 2⁻⁵⁰ of the interval is below double resolution. */
const MAX_DEPTH = 50;

/** Speed |B′(t)| = 3|H(t)|. */
function speed(h: Hodograph, t: number): number {
  const x = (h.ax * t + h.bx) * t + h.cx;
  const y = (h.ay * t + h.by) * t + h.cy;
  return 3 * Math.hypot(x, y);
}

/** 16-point Gauss–Legendre estimate of ∫ₐᵇ |B′(t)| dt. */
function rule(h: Hodograph, a: number, b: number): number {
  const half = 0.5 * (b - a);
  const mid = 0.5 * (a + b);
  const { nodes, weights } = RULE;
  let sum = 0;
  for (let i = 0; i < nodes.length; i++) sum += weights[i] * speed(h, mid + half * nodes[i]);
  return sum * half;
}

/** Adaptive bisection: accept the two-half estimate once it agrees with the whole within `tol`. */
function adapt(h: Hodograph, a: number, b: number, whole: number, tol: number, depth: number): number {
  const m = 0.5 * (a + b);
  const left = rule(h, a, m);
  const right = rule(h, m, b);
  const sum = left + right;
  const err = Math.abs(sum - whole);
  if (err <= tol || err <= 8 * Number.EPSILON * sum || depth >= MAX_DEPTH) return sum;
  return adapt(h, a, m, left, tol / 2, depth + 1) + adapt(h, m, b, right, tol / 2, depth + 1);
}

/**
 * Parameters in (t0, t1) where the speed has a local minimum: sign changes − → + of
 * p(t) = H·H′ = ½ d|H|²/dt = 2|a|²t³ + 3(a·b)t² + (|b|² + 2a·c)t + b·c.
 * Splitting there makes |B′| monotone on every piece, so a zero of the speed (a cusp, a reversal
 * of a straight cubic: a kink of the integrand) or a near-zero (a sharp dip) only ever sits at a
 * piece's end, where Gauss–Legendre converges and the bisection error estimate is reliable.
 */
function speedMinima(h: Hodograph, t0: number, t1: number): number[] {
  const c3 = 2 * (h.ax * h.ax + h.ay * h.ay);
  const c2 = 3 * (h.ax * h.bx + h.ay * h.by);
  const c1 = h.bx * h.bx + h.by * h.by + 2 * (h.ax * h.cx + h.ay * h.cy);
  const c0 = h.bx * h.cx + h.by * h.cy;
  const p = (t: number) => ((c3 * t + c2) * t + c1) * t + c0;
  const cuts = [t0];
  for (const r of solveQuadratic(3 * c3, 2 * c2, c1)) if (r > t0 && r < t1) cuts.push(r);
  cuts.push(t1);
  cuts.sort((x, y) => x - y);
  const out: number[] = [];
  for (let i = 0; i + 1 < cuts.length; i++) {
    let lo = cuts[i], hi = cuts[i + 1];
    if (!(p(lo) < 0 && p(hi) > 0)) continue; // p is monotone on [lo, hi]
    for (let k = 0; k < 100 && hi - lo > 1e-16; k++) {
      const mid = 0.5 * (lo + hi);
      if (p(mid) < 0) lo = mid;
      else hi = mid;
    }
    out.push(0.5 * (lo + hi));
  }
  return out;
}

/** Arc length between t0 ≤ t1 on a prepared hodograph. */
function lengthOn(h: Hodograph, t0: number, t1: number, accuracy: number): number {
  if (!(t1 > t0) || h.scale === 0) return 0;
  const cuts = [t0, ...speedMinima(h, t0, t1), t1];
  const share = accuracy / (cuts.length - 1);
  let total = 0;
  for (let i = 0; i + 1 < cuts.length; i++) {
    const a = cuts[i], b = cuts[i + 1];
    if (b > a) total += adapt(h, a, b, rule(h, a, b), share, 0);
  }
  return total;
}

/**
 * Arc length of the cubic between parameters t0 and t1, within `accuracy`.
 *
 *   L = ∫_{t0}^{t1} |B′(t)| dt
 *
 by adaptive 16-point Gauss–Legendre quadrature. [t0, t1] is first cut at the local minima of the
 * speed (roots of H·H′, a cubic), so that cusps and reversals (B′ = 0, a kink of |B′|) and sharp
 * dips of the speed lie only at piece ends; then each piece is bisected while the sum over its
 * halves differs from its own estimate by more than its share of `accuracy` (the share halves with
 * each bisection), and the finer sum is returned. A single point gives exactly 0.
 *
 * Accuracy contract: |L − exact| < accuracy, down to the rounding floor of about 1e-15·L.
 * Cost: 32 evaluations per accepted interval; a smooth segment needs 1–3 intervals.
 *
 * @param c - the cubic (8 numbers)
 * @param t0 - start parameter in [0, 1]
 * @param t1 - end parameter in [0, 1]; if t1 < t0 the result is −L(t1, t0)
 * @param accuracy - absolute accuracy in the curve's units, > 0
 * @returns the (signed) arc length
 * @see P. J. Davis & P. Rabinowitz, Methods of Numerical Integration, 2nd ed., Academic Press
 *      1984, §6.2 (adaptive quadrature).
 */
export function cubicArcLength(c: CubicPoints, t0 = 0, t1 = 1, accuracy = DEFAULT_ACCURACY): number {
  const h = cubicHodograph(c);
  return t1 >= t0 ? lengthOn(h, t0, t1, accuracy) : -lengthOn(h, t1, t0, accuracy);
}

/**
 * The parameter t ∈ [0, 1] at which the arc length from t = 0 reaches `s`.
 *
 *   find t with L(0, t) = s,   L(0, t) = ∫₀ᵗ |B′|
 *
 * Safeguarded Newton iteration on the bracket [0, 1] (rtsafe): a Newton step dt = −(L − s)/|B′(t)|
 * is taken when it stays inside the current bracket and shrinks it fast enough, otherwise the
 * bracket is bisected. Every arc length is measured from the bracket's lower end, so errors do not
 * accumulate. Where the speed is zero (a cusp, a point-like piece) bisection takes over.
 *
 * Accuracy contract: |L(0, t) − s| ≤ accuracy (or t is within 1e-15 of the exact answer).
 *
 * @param c - the cubic (8 numbers)
 * @param s - target arc length from Q0; clamped to [0, L(0, 1)]
 * @param accuracy - absolute accuracy in the curve's units, > 0
 * @returns t; 0 for s ≤ 0, 1 for s ≥ the segment length; for a zero-length cubic, 0
 * @see W. H. Press et al., Numerical Recipes, 3rd ed., 2007, §9.4 (rtsafe).
 */
export function cubicParamAtLength(c: CubicPoints, s: number, accuracy = DEFAULT_ACCURACY): number {
  const h = cubicHodograph(c);
  if (!(s > 0) || h.scale === 0) return 0;
  const pieceAccuracy = accuracy / 64;
  const total = lengthOn(h, 0, 1, pieceAccuracy);
  if (s >= total) return 1;
  let lo = 0;
  let loLength = 0;
  let hi = 1;
  let t = s / total; // the uniform-speed guess
  let checkedWidth = 1;
  for (let iter = 0; iter < 200; iter++) {
    const lt = loLength + lengthOn(h, lo, t, pieceAccuracy);
    const f = lt - s;
    if (Math.abs(f) <= accuracy / 2) return t;
    if (f < 0) {
      lo = t;
      loLength = lt;
    } else {
      hi = t;
    }
    if (hi - lo <= 1e-15) return 0.5 * (lo + hi);
    const v = speed(h, t);
    let next = v > 0 ? t - f / v : Number.NaN;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    // Every fourth step the bracket must have halved, else bisect (guaranteed convergence).
    if (iter % 4 === 3) {
      if (hi - lo > 0.5 * checkedWidth) next = 0.5 * (lo + hi);
      checkedWidth = hi - lo;
    }
    t = next;
  }
  return t;
}
