// Tangent directions and net smooth turning of one cubic Bézier segment (the unwrapped change of
// its tangent angle, ∫κ ds), robust to retracted handles, inflections and cusps.
// Reference: the hodograph view of G. Farin, Curves and Surfaces for CAGD, 5th ed., 2002, §4.3;
// α as in T. W. Sederberg & E. Greenwood, "Shape blending of 2-D piecewise curves", 1995, eq. 19.

import { cubicHodograph, type CubicPoints, type Hodograph } from './cubic.js';
import { CUSP_RELATIVE_TOLERANCE, TANGENT_RELATIVE_TOLERANCE } from './tolerance.js';

/** Which one-sided limit to take at a parameter: from smaller t (`'left'`) or larger t (`'right'`). */
export type Side = 'left' | 'right';

/** A zero of B′ × B″ inside (0, 1). */
interface Break {
  readonly t: number;
  /** The hodograph passes through the origin here: the tangent reverses. */
  readonly cusp: boolean;
  /** A simple root: the curvature changes sign (an inflection). */
  readonly simple: boolean;
}

interface Analysis {
  readonly h: Hodograph;
  /** B′ × B″ ≡ 0 within tolerance: a straight (or point-like) cubic, turning 0. */
  readonly straight: boolean;
  /** Power-form coefficients of c(t) = H(t) × H′(t) = A t² + B t + C. */
  readonly A: number;
  readonly B: number;
  readonly C: number;
  readonly breaks: readonly Break[];
}

function hx(h: Hodograph, t: number): number {
  return (h.ax * t + h.bx) * t + h.cx;
}
function hy(h: Hodograph, t: number): number {
  return (h.ay * t + h.by) * t + h.cy;
}

/** The hodograph scaled to M = 1 (angles are scale-free; tiny cubics would underflow in the
 * cross products otherwise). A point (M = 0) stays as it is. */
function normalise(h: Hodograph): Hodograph {
  const M = h.scale;
  if (!(M > 0)) return h;
  return { ax: h.ax / M, ay: h.ay / M, bx: h.bx / M, by: h.by / M, cx: h.cx / M, cy: h.cy / M, scale: 1 };
}

/** c(t) = H(t) × H′(t) = A t² + B t + C for the hodograph h: −(a×b), 2(h0×a), h0×b. */
function crossCoefficients(h: Hodograph): [number, number, number] {
  return [-(h.ax * h.by - h.ay * h.bx), 2 * (h.cx * h.ay - h.cy * h.ax), h.cx * h.by - h.cy * h.bx];
}

/** Real roots of A t² + B t + C in (0, 1), each flagged simple (a sign change) or double. */
function crossRoots(A: number, B: number, C: number): { t: number; simple: boolean }[] {
  const cs = Math.max(Math.abs(A), Math.abs(B), Math.abs(C));
  const a = A / cs, b = B / cs, k = C / cs;
  const out: { t: number; simple: boolean }[] = [];
  if (Math.abs(a) <= 1e-14) {
    if (b !== 0) out.push({ t: -k / b, simple: true });
  } else {
    const disc = b * b - 4 * a * k;
    const scale = b * b + Math.abs(4 * a * k);
    if (Math.abs(disc) <= 1e-12 * scale) {
      out.push({ t: -b / (2 * a), simple: false });
    } else if (disc > 0) {
      const q = -0.5 * (b + (b >= 0 ? 1 : -1) * Math.sqrt(disc));
      out.push({ t: q / a, simple: true });
      if (q !== 0) out.push({ t: k / q, simple: true });
    }
  }
  return out.filter((r) => r.t > 0 && r.t < 1);
}

/** The parameter near t where |H| is smallest (Newton on g = H·H′ = ½ d|H|²/dt), or t itself. */
function closestApproach(h: Hodograph, t: number): number {
  let r = t;
  for (let i = 0; i < 8; i++) {
    const x = hx(h, r), y = hy(h, r);
    const dx = 2 * h.ax * r + h.bx, dy = 2 * h.ay * r + h.by;
    const g = x * dx + y * dy;
    const dg = dx * dx + dy * dy + 2 * (x * h.ax + y * h.ay);
    if (!(dg > 0)) break;
    const step = g / dg;
    r -= step;
    if (Math.abs(step) <= 1e-16) break;
  }
  return Math.abs(r - t) < 1e-2 ? r : t;
}

/**
 * Zeros of c(t) = H × H′ in (0, 1), refined and classified.
 *
 * A zero where the hodograph passes within CUSP_RELATIVE_TOLERANCE·M of the origin is a cusp. The
 * hodograph is then shifted by −H(t*) so that the cusp is exact (a change of ≤ 1e-7·M, which moves
 * tangent angles by ≤ ~1e-7 rad elsewhere): B′ × B″ becomes (t − t*)²·(H′(t*) × a), of one sign on
 * both sides, and every tangent direction near t* follows ±H′(t*). Every sampling of a near-cusp
 * then gives the same turning, with the reversal excluded. (Without the shift a sweep of almost π
 * through the near-cusp is counted or not depending on where samples fall.)
 */
function analyse(c: CubicPoints): Analysis {
  let h = normalise(cubicHodograph(c));
  const M = h.scale;
  let [A, B, C] = crossCoefficients(h);
  const straight = (p: number, q: number, r: number) => Math.max(Math.abs(p), Math.abs(q), Math.abs(r)) <= TANGENT_RELATIVE_TOLERANCE * M * M;
  if (M === 0 || straight(A, B, C)) return { h, straight: true, A, B, C, breaks: [] };
  const roots = crossRoots(A, B, C);
  let cuspAt: number | null = null;
  let best = Infinity;
  for (const root of roots) {
    if (Math.hypot(hx(h, root.t), hy(h, root.t)) > 1e-3 * M) continue;
    const r = closestApproach(h, root.t);
    const v = Math.hypot(hx(h, r), hy(h, r));
    if (r > 0 && r < 1 && v <= CUSP_RELATIVE_TOLERANCE * M && v < best) {
      best = v;
      cuspAt = r;
    }
  }
  if (cuspAt === null) {
    return { h, straight: false, A, B, C, breaks: roots.map((r) => ({ t: r.t, cusp: false, simple: r.simple })) };
  }
  const t = cuspAt;
  h = { ...h, cx: h.cx - hx(h, t), cy: h.cy - hy(h, t) };
  [A, B, C] = crossCoefficients(h);
  if (straight(A, B, C)) return { h, straight: true, A, B, C, breaks: [] };
  return { h, straight: false, A, B, C, breaks: [{ t, cusp: true, simple: false }] };
}

/**
 * One-sided direction at t. `cusp`: at a detected cusp, skip H itself (±H′). Otherwise H is used
 * unless it is below TANGENT_RELATIVE_TOLERANCE·M — but that test only at the cubic's ends t = 0,
 * 1 (retracted handles); at an interior point only an exactly zero H falls through, so a sample that
 * happens to land in a tiny loop does not cut the loop's turning out.
 */
function direction(h: Hodograph, t: number, side: Side, cusp: boolean): [number, number] | null {
  const tol = TANGENT_RELATIVE_TOLERANCE * h.scale;
  if (h.scale === 0) return null;
  if (!cusp) {
    const x = hx(h, t), y = hy(h, t);
    const len = Math.sqrt(x * x + y * y);
    if (len > ((t === 0 || t === 1) ? tol : 0)) return [x, y];
  }
  const dx = 2 * h.ax * t + h.bx, dy = 2 * h.ay * t + h.by;
  if (Math.sqrt(dx * dx + dy * dy) > tol) return side === 'left' ? [-dx, -dy] : [dx, dy];
  if (Math.hypot(h.ax, h.ay) > tol) return [h.ax, h.ay];
  return null;
}

/**
 * Tangent direction of the cubic at t, as the one-sided limit from `side`.
 *
 *   B′(t) if |B′(t)| > TANGENT_RELATIVE_TOLERANCE·M (at t = 0 or 1; elsewhere if B′(t) ≠ 0),
 *   else ±B″(t) (− from the left), else B‴,
 *
 * where M = max|Q_{i+1} − Q_i|. So a retracted handle (Q1 = Q0) gives the direction of Q2 − Q0 at
 * t = 0, and at a cusp the two sides give opposite directions.
 *
 * @param c - the cubic (8 numbers)
 * @param t - parameter in [0, 1]
 * @param side - one-sided limit to take; use 'right' at t = 0 and 'left' at t = 1
 * @returns a new, not normalised, direction vector; null only if all four points coincide
 * @see G. Farin, Curves and Surfaces for CAGD, 5th ed., 2002, §4.3.
 */
export function cubicTangent(c: CubicPoints, t: number, side: Side = 'right'): [number, number] | null {
  return direction(cubicHodograph(c), t, side, false);
}

/**
 * Parameters in (0, 1) where the signed curvature of the cubic changes sign (inflections).
 *
 *   B′(t) × B″(t) = 0,  written as c(t) = −(a×b)t² + 2(h0×a)t + (h0×b) for the hodograph
 *   H = B′/3 = a t² + b t + h0,
 *
 * keeping simple roots only (a double root is a flat point or a cusp, where the sign does not
 * change). A straight cubic has none.
 *
 * @param c - the cubic (8 numbers)
 * @returns new array, ascending
 * @see M. C. Stone & T. D. DeRose, "A geometric characterization of parametric cubic curves",
 *      ACM Transactions on Graphics 8(3):147–163, 1989 (inflections as roots of B′ × B″).
 */
export function cubicInflections(c: CubicPoints): number[] {
  return analyse(c)
    .breaks.filter((b) => b.simple)
    .map((b) => b.t);
}

/**
 * Cumulative net smooth turning of the cubic at the ascending parameters `ts`, relative to ts[0].
 *
 *   Φ(t) − Φ(ts[0]) = ∫ κ ds = ∫ (B′ × B″)/|B′|² dt      (radians, + = counter-clockwise)
 *
 * computed exactly, without quadrature: between consecutive zeros of B′ × B″ the tangent angle is
 * monotone, so each piece's change is atan2(d₀ × d₁, d₀ · d₁) of its end directions, moved by 2π
 * when its sign disagrees with that of B′ × B″ (a piece turning by more than π). Pieces are at most
 * 1/8 wide. The result is unwrapped: a semicircle gives π, a loop more than π.
 *
 * Degenerate input: a straight cubic (including a line that reverses) turns 0; at a cusp the
 * tangent's reversal is excluded (it is not smooth turning; its sign is undefined), which is the
 * mean of the two one-sided limits and equals the integral above (finite at a cusp). A near-cusp
 * (the hodograph within CUSP_RELATIVE_TOLERANCE·M of the origin at a zero of B′ × B″) is treated as
 * exact, so the result does not depend on where the samples fall. A tiny loop the hodograph does
 * not come that close for keeps its turning of about ±π. A point-like cubic turns 0. Never NaN for
 * finite input.
 *
 * @param c - the cubic (8 numbers)
 * @param ts - ascending parameters in [0, 1]
 * @returns a new array, same length as ts, starting with 0
 * @see T. W. Sederberg & E. Greenwood, "Shape blending of 2-D piecewise curves", Mathematical
 *      Methods in CAGD III, 1995, eq. 19 (α, the bending angle), read as ∫κ ds (docs/design.md §2.8).
 */
export function cubicTurningProfile(c: CubicPoints, ts: readonly number[]): number[] {
  const out = new Array<number>(ts.length).fill(0);
  if (ts.length < 2) return out;
  const an = analyse(c);
  if (an.straight) return out;
  const { h, A, B, C } = an;
  const cuspNear = (t: number): number | null => {
    for (const b of an.breaks) if (b.cusp && Math.abs(b.t - t) <= 1e-9) return b.t;
    return null;
  };
  // Events: the samples (each with its output slot) and the interior breaks not within 1e-9 of a
  // sample, ascending. A sample at a cusp takes the cusp's one-sided directions.
  interface Ev { t: number; slot: number; cuspAt: number | null }
  const events: Ev[] = ts.map((t, slot) => ({ t, slot, cuspAt: cuspNear(t) }));
  const first = ts[0], last = ts[ts.length - 1];
  for (const br of an.breaks) {
    if (!(br.t > first && br.t < last)) continue;
    if (ts.some((t) => Math.abs(t - br.t) <= 1e-9)) continue;
    events.push({ t: br.t, slot: -1, cuspAt: br.cusp ? br.t : null });
  }
  events.sort((p, q) => p.t - q.t || p.slot - q.slot);
  let phi = 0;
  for (let e = 1; e < events.length; e++) {
    const p = events[e - 1], q = events[e];
    if (q.t > p.t) {
      const pieces = Math.max(1, Math.ceil((q.t - p.t) * 8));
      let t0 = p.cuspAt ?? p.t;
      let d0 = direction(h, t0, 'right', p.cuspAt !== null);
      for (let j = 1; j <= pieces; j++) {
        const endsAtQ = j === pieces;
        const t1 = endsAtQ ? q.cuspAt ?? q.t : p.t + ((q.t - p.t) * j) / pieces;
        const d1 = direction(h, t1, 'left', endsAtQ && q.cuspAt !== null);
        if (d0 && d1) {
          let delta = Math.atan2(d0[0] * d1[1] - d0[1] * d1[0], d0[0] * d1[0] + d0[1] * d1[1]);
          const tm = 0.5 * (t0 + t1);
          const sgn = Math.sign((A * tm + B) * tm + C);
          if (sgn !== 0 && sgn * delta < 0 && Math.abs(delta) > Math.PI / 2) delta += 2 * Math.PI * sgn;
          phi += delta;
        }
        t0 = t1;
        if (!endsAtQ) d0 = direction(h, t1, 'right', false);
      }
    }
    if (q.slot >= 0) out[q.slot] = phi;
  }
  return out;
}

/**
 * Net smooth turning of the cubic between t0 and t1 (see `cubicTurningProfile`).
 *
 *   α = ∫_{t0}^{t1} κ ds,  unwrapped, cusp reversals excluded
 *
 * @param c - the cubic (8 numbers)
 * @param t0 - start parameter in [0, 1]
 * @param t1 - end parameter in [t0, 1]
 * @returns radians, positive counter-clockwise (from +x towards +y)
 * @see T. W. Sederberg & E. Greenwood, "Shape blending of 2-D piecewise curves", 1995, eq. 19.
 */
export function cubicTurning(c: CubicPoints, t0 = 0, t1 = 1): number {
  return cubicTurningProfile(c, [t0, t1])[1];
}
