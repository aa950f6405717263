// Precomputed edge costs of the correspondence lattice, shared by every starting
// correspondence of a closed curve (rotating the rows only re-indexes them).

import type { SpanTable } from '../bspline/span-table.js';
import { kinkWork } from '../work/work-terms.js';
import { type EdgeCostContext, moveWork, spanCount } from './edge-cost.js';
import type { Move } from './moves.js';

/**
 * Costs indexed by actual span/knot indices. Row r is span r of curve a, column c span c of
 * curve b; W = C + 1 is the row stride.
 *
 * - `diag[m]` (moves with dr > 0 and dc > 0, in move-set order): span work of move m leaving
 *   node (r, c) at `r·W + c`; +∞ where the move would leave the lattice (open curves, or
 *   columns past C, since curve b is never rotated).
 * - `down[r·W + c]` = work of (1,0) leaving node (r, c), r a span; `right[r·W + c]` = work of
 *   (0,1) leaving node (r, c), r a knot (≤ R), c a span.
 * - `kinkBoth[r·W + c]` = W_k(θa_r, θb_c), `kinkRow[r]` = W_k(θa_r, 0), `kinkCol[c]` = W_k(0, θb_c),
 *   indexed by distinct-knot index (r ≤ R, c ≤ C).
 */
export interface CostTables {
  readonly R: number;
  readonly C: number;
  readonly W: number;
  readonly diagMoves: readonly Move[];
  readonly diag: readonly Float64Array[];
  readonly down: Float64Array;
  readonly right: Float64Array;
  readonly kinkBoth: Float64Array;
  readonly kinkRow: Float64Array;
  readonly kinkCol: Float64Array;
}

/** Builds the tables for a move set containing (1,1), (1,0), (0,1) and any (1,k)/(k,1). */
export function buildCostTables(ctx: EdgeCostContext, moves: readonly Move[]): CostTables {
  const { a, b } = ctx;
  const R = spanCount(a);
  const C = spanCount(b);
  const W = C + 1;
  const diagMoves = moves.filter((m) => m.dr > 0 && m.dc > 0);
  const diag = diagMoves.map((m) => {
    const t = new Float64Array(R * W).fill(Infinity);
    for (let r = 0; r < R; r++) {
      if (!a.closed && r + m.dr > R) continue;
      for (let c = 0; c + m.dc <= C; c++) t[r * W + c] = moveWork(ctx, r, c, m).total;
    }
    return t;
  });
  // Without the travel term (1,0) and (0,1) depend on one index only; compute once and copy.
  const travel = ctx.positions !== undefined && ctx.params.travel > 0;
  const down = new Float64Array(R * W);
  for (let r = 0; r < R; r++) {
    for (let c = 0; c <= C; c++) {
      down[r * W + c] = travel || c === 0 ? moveWork(ctx, r, c, { dr: 1, dc: 0 }).total : down[r * W];
    }
  }
  const right = new Float64Array((R + 1) * W);
  for (let r = 0; r <= R; r++) {
    for (let c = 0; c < C; c++) {
      right[r * W + c] = travel || r === 0 ? moveWork(ctx, r, c, { dr: 0, dc: 1 }).total : right[c];
    }
  }
  const kinkBoth = new Float64Array((R + 1) * W);
  const kinkRow = new Float64Array(R + 1);
  const kinkCol = new Float64Array(C + 1);
  for (let r = 0; r <= R; r++) kinkRow[r] = kinkWork(knotKink(a, r), 0, ctx.params);
  for (let c = 0; c <= C; c++) kinkCol[c] = kinkWork(0, knotKink(b, c), ctx.params);
  for (let r = 0; r <= R; r++) {
    const t1 = knotKink(a, r);
    for (let c = 0; c <= C; c++) kinkBoth[r * W + c] = kinkWork(t1, knotKink(b, c), ctx.params);
  }
  return { R, C, W, diagMoves, diag, down, right, kinkBoth, kinkRow, kinkCol };
}

function knotKink(t: SpanTable, i: number): number {
  return t.kink[i];
}
