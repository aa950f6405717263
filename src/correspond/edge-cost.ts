// The work of one edge of the correspondence graph: every term depends only on the edge, so
// the dynamic programme over the lattice is exact for its move set (docs/design.md §4.3).

import type { SpanTable } from '../bspline/span-table.js';
import { tableTurningInSpan } from '../bspline/span-table-lookup.js';
import { sumTerms, zeroWork, type WorkBreakdown } from '../work/work-breakdown.js';
import type { WorkParams } from '../work/work-params.js';
import { bendWork, kinkWork, stretchWork } from '../work/work-terms.js';
import type { Move } from './moves.js';

/** The two curves of one correspondence problem, in normalised length units. */
export interface EdgeCostContext {
  readonly a: SpanTable;
  readonly b: SpanTable;
  readonly params: WorkParams;
  /** Lengths are divided by this before any work is computed (the blend's common scale). */
  readonly scale: number;
  /**
   * Normalised positions of the distinct knots of each curve, interleaved x,y (R + 1 and C + 1
   * points), for the travel term; without them the travel work is 0.
   */
  readonly positions?: { readonly a: ArrayLike<number>; readonly b: ArrayLike<number> };
}

/**
 * Work of the spans covered by a move leaving node (r, c): rows r…r+dr−1 of curve a and columns
 * c…c+dc−1 of curve b (indices taken modulo the span count for closed curves). Excludes the
 * kink at the node the move arrives at (see `arrivalKink`), includes the kinks at knots strictly
 * inside a multi-span run (the other curve is smooth there).
 *
 * Unit moves: W_s(L1, L2) + W_b(α1, α2; L1, L2) with a collapsed side L = α = 0.
 * (1,k): the one span of a is mapped onto the k spans of b by proportional arc length; the
 * stretch is W_s of the run lengths (equal to the sum over the pieces, W_s being 1-homogeneous),
 * the bending is summed over the pieces with each piece's turning read from a's Φ table, and
 * each interior knot of b adds W_k(0, θ). (k,1) is the mirror image.
 */
export function moveWork(ctx: EdgeCostContext, r: number, c: number, move: Move): WorkBreakdown {
  const { a, b, params, scale } = ctx;
  const out = zeroWork();
  if (move.dr <= 1 && move.dc <= 1) {
    const l1 = move.dr ? a.spanLength[wrap(r, a)] / scale : 0;
    const l2 = move.dc ? b.spanLength[wrap(c, b)] / scale : 0;
    const t1 = move.dr ? spanTurning(a, wrap(r, a)) : 0;
    const t2 = move.dc ? spanTurning(b, wrap(c, b)) : 0;
    out.stretch = stretchWork(l1, l2, params);
    out.bend = bendWork(t1, t2, l1, l2, params);
  } else if (move.dr === 1) {
    runWork(a, r, b, c, move.dc, params, scale, out);
  } else if (move.dc === 1) {
    runWork(b, c, a, r, move.dr, params, scale, out);
  } else {
    throw new RangeError(`unsupported move (${move.dr},${move.dc})`);
  }
  if (ctx.positions && params.travel > 0) out.travel = travelWork(ctx, r, c, move);
  return sumTerms(out);
}

/**
 * Travel work of an edge: c_t·(d²(start) + d²(end))/2·(L1 + L2)/2, with d the distance between
 * the normalised positions of the paired knots at each end of the edge (trapezoid rule along
 * the edge).
 */
function travelWork(ctx: EdgeCostContext, r: number, c: number, move: Move): number {
  const { a, b, positions, params, scale } = ctx;
  let l1 = 0;
  for (let q = 0; q < move.dr; q++) l1 += a.spanLength[wrap(r + q, a)];
  let l2 = 0;
  for (let q = 0; q < move.dc; q++) l2 += b.spanLength[wrap(c + q, b)];
  const d2 = (i: number, j: number) => {
    const pa = positions!.a;
    const pb = positions!.b;
    const ii = wrap(i, a);
    const jj = wrap(j, b);
    const dx = pa[2 * ii] - pb[2 * jj];
    const dy = pa[2 * ii + 1] - pb[2 * jj + 1];
    return dx * dx + dy * dy;
  };
  return (params.travel * (d2(r, c) + d2(r + move.dr, c + move.dc)) * (l1 + l2)) / (4 * scale);
}

/**
 * One span `r` of `one` mapped onto `k` spans of `many` starting at `c` (symmetric in roles):
 * adds its stretch, bend and interior-kink work to `out` (travel excluded).
 */
export function runWork(
  one: SpanTable, r: number, many: SpanTable, c: number, k: number,
  params: WorkParams, scale: number, out: WorkBreakdown,
): void {
  // Indices come in below twice the span count (a run never wraps more than once).
  const nOne = one.spanLength.length;
  const nMany = many.spanLength.length;
  const ri = one.closed && r >= nOne ? r - nOne : r;
  const lengths = many.spanLength;
  const l1 = one.spanLength[ri];
  let l2 = 0;
  for (let j = 0; j < k; j++) {
    const cj = c + j;
    l2 += lengths[many.closed && cj >= nMany ? cj - nMany : cj];
  }
  out.stretch += stretchWork(l1 / scale, l2 / scale, params);
  const s0 = one.cumLength[ri];
  let sigmaPrev = 0;
  let phiPrev = one.cumTurning[ri];
  let acc = 0;
  for (let j = 0; j < k; j++) {
    const cj0 = c + j;
    const cj = many.closed && cj0 >= nMany ? cj0 - nMany : cj0;
    const lj = lengths[cj];
    acc += lj;
    // Fraction of the run reached after piece j; equal division when the run has no length.
    const last = j === k - 1;
    const sigma = last ? 1 : l2 > 0 ? acc / l2 : (j + 1) / k;
    // Φ inside span ri only: its ends are taken from the span itself, so a neighbouring
    // zero-length span (several samples at the same arc length) cannot leak into a piece.
    const phi = !(l1 > 0) || sigma <= 0 ? phiPrev
      : last || sigma >= 1 ? one.cumTurning[ri] + one.turning[ri]
      : tableTurningInSpan(one, ri, s0 + sigma * l1);
    out.bend += bendWork(phi - phiPrev, lj > 0 ? many.turning[cj] : 0, ((sigma - sigmaPrev) * l1) / scale, lj / scale, params);
    if (j > 0) out.kink += kinkWork(0, many.kink[cj], params);
    sigmaPrev = sigma;
    phiPrev = phi;
  }
}

/**
 * Kink work charged at the node a move arrives at (docs/design.md §4.3): W_k(θ1, θ2) where θ1 is
 * the kink of a's knot if the move advanced in a (a row's kink counts on its first visit only)
 * and 0 otherwise, and likewise θ2.
 */
export function arrivalKink(ctx: EdgeCostContext, r: number, c: number, move: Move): number {
  const t1 = move.dr ? ctx.a.kink[wrap(r, ctx.a)] : 0;
  const t2 = move.dc ? ctx.b.kink[wrap(c, ctx.b)] : 0;
  return kinkWork(t1, t2, ctx.params);
}

/**
 * Net turning of span r, taken as 0 for a span of zero length: ∫κ ds over no length is 0. This
 * keeps W_b the convex closure of its formula (its 0/0 guard is then only met with α = 0), on
 * which the search's lower bound relies.
 */
export function spanTurning(t: SpanTable, r: number): number {
  return t.spanLength[r] > 0 ? t.turning[r] : 0;
}

/** Span or distinct-knot index modulo the span count (closed curves: knot R ≡ knot 0), or unchanged (open). */
export function wrap(i: number, t: SpanTable): number {
  const n = t.spanLength.length;
  return t.closed ? ((i % n) + n) % n : i;
}

