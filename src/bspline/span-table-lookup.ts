// Queries on a SpanTable's dense sample table: arc length, parameter and smooth turning of any
// sub-interval, by monotone piecewise-linear interpolation (docs/design.md §2.8, §4.3, §5.2).

import type { SpanTable } from './span-table.js';

/** First index k ≥ 1 with arr[k] ≥ x (arr non-decreasing, arr[0] < x ≤ arr[last]). */
function firstAtLeast(arr: readonly number[], x: number): number {
  let lo = 0;
  let hi = arr.length - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (arr[mid] >= x) hi = mid;
    else lo = mid;
  }
  return hi;
}

function interpolate(xs: readonly number[], ys: readonly number[], x: number): number {
  const last = xs.length - 1;
  if (!(x > xs[0])) return ys[0];
  if (x >= xs[last]) return ys[firstAtLeast(xs, xs[last])];
  const hi = firstAtLeast(xs, x);
  if (xs[hi] === x) return ys[hi]; // exact at samples (knots included)
  const lo = hi - 1;
  const dx = xs[hi] - xs[lo];
  if (!(dx > 0)) return ys[hi];
  return ys[lo] + ((x - xs[lo]) / dx) * (ys[hi] - ys[lo]);
}

/**
 * The parameter u at which the cumulative arc length reaches s.
 *
 *   linear interpolation of (samples.s, samples.u); where a zero-length piece makes s flat, the
 *   smallest such u; clamped to [0, total length]
 *
 * Used to place the new knot v* = s₂⁻¹(s₂(v_c) + σ·L_run) of the block rule (docs/design.md §5.2).
 *
 * @param table - the span table
 * @param s - arc length from the domain start
 * @returns parameter in [u_0, u_R]
 * @see docs/design.md §5.2.
 */
export function tableParamAtLength(table: SpanTable, s: number): number {
  return interpolate(table.samples.s, table.samples.u, s);
}

/**
 * Cumulative smooth turning Φ at arc length s (radians; kinks excluded).
 *
 *   linear interpolation of (samples.s, samples.phi); clamped to the table's range
 *
 * Φ(s₂) − Φ(s₁) is the net smooth turning α of the sub-interval [s₁, s₂] (docs/design.md §4.3,
 * multi-span moves).
 *
 * @param table - the span table
 * @param s - arc length from the domain start
 * @returns radians
 * @see docs/design.md §2.8, §4.3.
 */
export function tableTurningAtLength(table: SpanTable, s: number): number {
  return interpolate(table.samples.s, table.samples.phi, s);
}

/**
 * tableTurningAtLength for an arc length s inside span r (cumLength[r] < s < cumLength[r+1]):
 * the same value, found among that span's samples only (the table has the same number of
 * samples in every span, so span r's are at r·N … (r+1)·N), in about log₂ N steps instead of
 * log₂ of the whole table. The multi-span moves of the search ask this for every piece.
 */
export function tableTurningInSpan(table: SpanTable, r: number, s: number): number {
  const { s: xs, phi } = table.samples;
  const R = table.spanLength.length;
  const N = (xs.length - 1) / R;
  let lo = r * N, hi = lo + N;
  // Invariant: xs[lo] < s ≤ xs[hi]; find the first index with xs ≥ s, as firstAtLeast does.
  if (!(xs[lo] < s) || !(s <= xs[hi])) return tableTurningAtLength(table, s);
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (xs[mid] >= s) hi = mid;
    else lo = mid;
  }
  if (xs[hi] === s) return phi[hi];
  const dx = xs[hi] - xs[hi - 1];
  if (!(dx > 0)) return phi[hi];
  return phi[hi - 1] + ((s - xs[hi - 1]) / dx) * (phi[hi] - phi[hi - 1]);
}
