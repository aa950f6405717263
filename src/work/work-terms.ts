// The three work terms of the wire model (Sederberg & Greenwood 1995, §4, eqs. 18–20).
//
// A span of the first curve with arc length L1 and net turning α1 becomes a span of the second
// with L2, α2; a corner with kink angle θ1 becomes θ2. Lengths are in the blend's normalised
// units (divided by the common scale), angles in radians, so every work value is dimensionless.

import type { WorkParams } from './work-params.js';

/**
 * Stretching work (paper eq. 18): W_s = c_s·(L2 − L1)²/(L1 + L2).
 *
 * Symmetric in the two lengths and 1-homogeneous (W_s(λa, λb) = λ·W_s(a, b)), so a run mapped
 * proportionally onto another costs the same whether taken whole or piece by piece. A collapse
 * (L2 = 0) costs c_s·L1, finite. Degenerate guard: L1 = L2 = 0 costs 0.
 */
export function stretchWork(l1: number, l2: number, p: WorkParams): number {
  const sum = l1 + l2;
  if (!(sum > 0)) return 0;
  const d = l2 - l1;
  return (p.stretch * d * d) / sum;
}

/**
 * Bending work (paper eq. 19): W_b = c_b·(α2 − α1)²/(L1 + L2), with α the net smooth turning of
 * the span (∫κ ds). Bending a short span costs more than bending a long one through the same
 * angle, as for a real wire. Degenerate guard: L1 + L2 = 0 costs 0.
 */
export function bendWork(alpha1: number, alpha2: number, l1: number, l2: number, p: WorkParams): number {
  const sum = l1 + l2;
  if (!(sum > 0)) return 0;
  const d = alpha2 - alpha1;
  return (p.bend * d * d) / sum;
}

/**
 * Kinking work (paper eq. 20, with the exponent discussed at the end of §4):
 * W_k = c_k·|θ2 − θ1|^e_k, θ the signed
 * corner angle (0 at a smooth knot). Straightening a right-angle corner costs c_k·π/2.
 */
export function kinkWork(theta1: number, theta2: number, p: WorkParams): number {
  const d = Math.abs(theta2 - theta1);
  if (d === 0) return 0;
  return p.kinkExponent === 1 ? p.kink * d : p.kink * Math.pow(d, p.kinkExponent);
}
