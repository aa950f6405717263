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

/** Speed |B′(t)| = 3|H(t)| (sqrt of the sum of squares: Math.hypot is ~10× slower in V8, and
 * coordinates below 1e150 cannot overflow). */
function speed(h: Hodograph, t: number): number {
  const x = (h.ax * t + h.bx) * t + h.cx;
  const y = (h.ay * t + h.by) * t + h.cy;
  return 3 * Math.sqrt(x * x + y * y);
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
  // Stop at the tolerance, or at the rounding floor: relative to the sum, and absolute from the
  // evaluation of the speed itself (≈ ε·3M per point), which no bisection can beat (near a cusp the
  // speed is tiny and noisy; without this floor the recursion would double to MAX_DEPTH).
  const floor = 8 * Number.EPSILON * (sum + 12 * h.scale * (b - a));
  if (err <= tol || err <= floor || depth >= MAX_DEPTH) return sum;
  return adapt(h, a, m, left, tol / 2, depth + 1) + adapt(h, m, b, right, tol / 2, depth + 1);
}

/** A local minimum of the squared speed: where, how deep (v = |H(t)|) and how curved (q). */
interface Dip {
  readonly t: number;
  readonly v: number;
  readonly q: number;
}

/** A cubic prepared for repeated length queries: its hodograph and its speed dips. */
interface Prepared {
  readonly h: Hodograph;
  readonly dips: readonly Dip[];
}

/**
 * Every real t (not only in [0, 1]) where the squared speed |H|² has a local minimum: the sign
 * changes − → + of p(t) = H·H′ = ½ d|H|²/dt = 2|a|²t³ + 3(a·b)t² + (|b|² + 2a·c)t + b·c, with
 * v = |H(t)| and q = |H′(t)|² + 2H(t)·a (½ d²|H|²/dt²) there.
 */
function prepare(c: CubicPoints): Prepared {
  const h = cubicHodograph(c);
  const c3 = 2 * (h.ax * h.ax + h.ay * h.ay);
  const c2 = 3 * (h.ax * h.bx + h.ay * h.by);
  const c1 = h.bx * h.bx + h.by * h.by + 2 * (h.ax * h.cx + h.ay * h.cy);
  const c0 = h.bx * h.cx + h.by * h.cy;
  const roots: number[] = [];
  if (c3 === 0) {
    if (c1 > 0) roots.push(-c0 / c1); // a = 0: H is linear, |H|² a parabola
  } else {
    const p = (t: number) => ((c3 * t + c2) * t + c1) * t + c0;
    const bound = 1 + Math.max(Math.abs(c2), Math.abs(c1), Math.abs(c0)) / c3; // Cauchy's root bound
    const cuts = [-bound, ...solveQuadratic(3 * c3, 2 * c2, c1).filter((r) => r > -bound && r < bound), bound];
    for (let i = 0; i + 1 < cuts.length; i++) {
      let lo = cuts[i], hi = cuts[i + 1];
      if (!(p(lo) < 0 && p(hi) > 0)) continue; // p is monotone on [lo, hi]
      // bisection to 1e-13 of the bracket scale: a cusp then sits ≤ 1e-13 inside a piece, where
      // its kink costs the 16-point rule ~|H′|·1e-26
      const tol = 1e-13 * (1 + Math.abs(lo) + Math.abs(hi));
      while (hi - lo > tol) {
        const mid = 0.5 * (lo + hi);
        if (p(mid) < 0) lo = mid;
        else hi = mid;
      }
      roots.push(0.5 * (lo + hi));
    }
  }
  const dips = roots.map((t): Dip => {
    const x = (h.ax * t + h.bx) * t + h.cx, y = (h.ay * t + h.by) * t + h.cy;
    const dx = 2 * h.ax * t + h.bx, dy = 2 * h.ay * t + h.by;
    return { t, v: Math.hypot(x, y), q: dx * dx + dy * dy + 2 * (x * h.ax + y * h.ay) };
  });
  return { h, dips };
}

/**
 * Cut points of [t0, t1] that make |B′| easy for Gauss–Legendre on every piece.
 *
 * The only non-smooth features of the speed of a cubic are its dips: near a local minimum t* of
 * |H|², |H(t)| ≈ √(v² + q(t − t*)²), a near-kink of width δ = v/√q (a true kink, δ = 0, at a cusp
 * or at the reversal of a straight cubic). So cut at t* itself and, if the dip is sharp (its
 * distance d = √((t* − c)² + δ²) from the nearest point c of the interval is below an eighth of
 * the interval), at c ± d·2^k, k = 0, 1, …: geometrically graded pieces, each about as long as its
 * distance from the dip, on which the 16-point rule converges fast and the bisection error estimate
 * is reliable. (Without the grading an endpoint dip can fool the estimate: the whole and the halves
 * miss it alike.)
 */
function cutPoints(prep: Prepared, t0: number, t1: number): number[] {
  const cuts = [t0, t1];
  const width = t1 - t0;
  for (const { t, v, q } of prep.dips) {
    if (t > t0 && t < t1) cuts.push(t);
    if (!(q > 0)) continue;
    const c = Math.min(Math.max(t, t0), t1);
    const d = Math.hypot(t - c, v / Math.sqrt(q));
    if (!(d > 0 && d < width / 8)) continue;
    for (let step = d, k = 0; step < width && k < 64; step *= 2, k++) {
      if (c + step < t1) cuts.push(c + step);
      if (c - step > t0) cuts.push(c - step);
    }
  }
  if (cuts.length === 2) return cuts;
  cuts.sort((x, y) => x - y);
  return cuts.filter((v, i) => i === 0 || v > cuts[i - 1]);
}

/** Arc length between t0 ≤ t1 of a prepared cubic. */
function lengthOn(prep: Prepared, t0: number, t1: number, accuracy: number): number {
  const h = prep.h;
  if (!(t1 > t0) || h.scale === 0) return 0;
  const cuts = cutPoints(prep, t0, t1);
  const share = accuracy / (cuts.length - 1);
  let total = 0;
  for (let i = 0; i + 1 < cuts.length; i++) total += adapt(h, cuts[i], cuts[i + 1], rule(h, cuts[i], cuts[i + 1]), share, 0);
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
  const prep = prepare(c);
  return t1 >= t0 ? lengthOn(prep, t0, t1, accuracy) : -lengthOn(prep, t1, t0, accuracy);
}

/**
 * Cumulative arc length of the cubic at the ascending parameters `ts`, from ts[0], within
 * `accuracy` in total.
 *
 *   out[k] = L(ts[0], ts[k]) = Σ_{i<k} ∫_{ts[i]}^{ts[i+1]} |B′(t)| dt
 *
 * Same quadrature as `cubicArcLength`, with the cubic's speed analysis done once and the accuracy
 * shared equally by the steps (so |out[k] − exact| < accuracy for every k). When the 16-point rule
 * already resolves the whole interval (no speed dip near it), each step takes a single rule.
 *
 * @param c - the cubic (8 numbers)
 * @param ts - ascending parameters in [0, 1]
 * @param accuracy - absolute accuracy of the total in the curve's units, > 0
 * @returns a new array, same length as ts, starting with 0
 * @see cubicArcLength
 */
export function cubicArcLengthProfile(c: CubicPoints, ts: readonly number[], accuracy = DEFAULT_ACCURACY): number[] {
  const prep = prepare(c);
  const out = new Array<number>(ts.length).fill(0);
  const last = ts.length - 1;
  if (last < 1 || prep.h.scale === 0) return out;
  const t0 = ts[0], t1 = ts[last];
  if (cutPoints(prep, t0, t1).length === 2) {
    // Fast path: no dip near [t0, t1] and the 16-point rule already resolves the whole interval
    // (whole vs halves within accuracy/8). Each step is then much shorter than the distance to the
    // speed's nearest complex singularity, so one rule per step is accurate to far below that.
    const m = 0.5 * (t0 + t1);
    const whole = rule(prep.h, t0, t1);
    if (Math.abs(rule(prep.h, t0, m) + rule(prep.h, m, t1) - whole) <= accuracy / 8) {
      for (let k = 1; k <= last; k++) out[k] = out[k - 1] + rule(prep.h, ts[k - 1], ts[k]);
      return out;
    }
  }
  const share = accuracy / last;
  for (let k = 1; k <= last; k++) out[k] = out[k - 1] + lengthOn(prep, ts[k - 1], ts[k], share);
  return out;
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
  const prep = prepare(c);
  const h = prep.h;
  if (!(s > 0) || h.scale === 0) return 0;
  const pieceAccuracy = accuracy / 64;
  const total = lengthOn(prep, 0, 1, pieceAccuracy);
  if (s >= total) return 1;
  let lo = 0;
  let loLength = 0;
  let hi = 1;
  let t = s / total; // the uniform-speed guess
  let checkedWidth = 1;
  for (let iter = 0; iter < 200; iter++) {
    const lt = loLength + lengthOn(prep, lo, t, pieceAccuracy);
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
