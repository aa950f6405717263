// Precomputed edge costs of the correspondence lattice, shared by every starting
// correspondence of a closed curve (rotating the rows only re-indexes them).

import { spanCount, type SpanTable } from '../bspline/span-table.js';
import { kinkWork } from '../work/work-terms.js';
import { type EdgeCostContext, spanTurning } from './edge-cost.js';
import type { Move } from './moves.js';
import { tableTurningInSpan } from '../bspline/span-table-lookup.js';
import type { WorkParams } from '../work/work-params.js';

/**
 * Costs indexed by actual span/knot indices. Row r is span r of curve a, column c span c of
 * curve b; W = C + 1 is the row stride. Each entry equals `moveWork(ctx, r, c, move).total`
 * (the reference definition; test/correspond/cost-tables.test.ts checks it), computed here
 * without allocation.
 *
 * - `diag[(r·W + c)·nd + m]` for the nd moves with dr > 0 and dc > 0 (`dr[m]`, `dc[m]`, move-set
 *   order): work of move m ARRIVING at node (r, c), r a knot (< R for closed curves, ≤ R for
 *   open), i.e. leaving (r − dr, c − dc) (rows modulo R when closed); +∞ where no such move
 *   exists. Indexed by destination so that the DP reads one contiguous cache line per node.
 * - `down[r·W + c]`: (1,0) leaving node (r, c), r a span; `right[r·W + c]`: (0,1) leaving node
 *   (r, c), r a knot (≤ R), c a span.
 * - `kinkBoth[r·W + c]` = W_k(θa_r, θb_c), `kinkRow[r]` = W_k(θa_r, 0), `kinkCol[c]` = W_k(0, θb_c),
 *   indexed by distinct-knot index (r ≤ R, c ≤ C).
 */
export interface CostTables {
  readonly R: number;
  readonly C: number;
  readonly W: number;
  readonly diagMoves: readonly Move[];
  readonly dr: Int32Array;
  readonly dc: Int32Array;
  readonly diag: Float64Array;
  readonly down: Float64Array;
  readonly right: Float64Array;
  readonly kinkBoth: Float64Array;
  readonly kinkRow: Float64Array;
  readonly kinkCol: Float64Array;
}

/** Builds the tables for a move set containing (1,1), (1,0), (0,1) and any (1,k)/(k,1). */
export function buildCostTables(ctx: EdgeCostContext, moves: readonly Move[]): CostTables {
  const { a, b, params, scale } = ctx;
  const R = spanCount(a);
  const C = spanCount(b);
  const W = C + 1;
  const cs = params.stretch;
  const cb = params.bend;
  const ct = ctx.positions ? params.travel : 0;
  const knotA = (r: number) => (a.closed && R > 0 ? r % R : r);
  const knotB = (c: number) => (b.closed && C > 0 ? c % C : c);
  // Squared distance between the normalised positions of knot r of a and knot c of b.
  const d2 = new Float64Array((R + 1) * W);
  if (ct > 0) {
    const pa = ctx.positions!.a;
    const pb = ctx.positions!.b;
    for (let r = 0; r <= R; r++) {
      const ra = knotA(r);
      for (let c = 0; c <= C; c++) {
        const cb2 = knotB(c);
        const dx = pa[2 * ra] - pb[2 * cb2];
        const dy = pa[2 * ra + 1] - pb[2 * cb2 + 1];
        d2[r * W + c] = dx * dx + dy * dy;
      }
    }
  }
  const la = new Float64Array(R);
  const ta = new Float64Array(R);
  for (let r = 0; r < R; r++) {
    la[r] = a.spanLength[r] / scale;
    ta[r] = spanTurning(a, r);
  }
  const lb = new Float64Array(C);
  const tb = new Float64Array(C);
  for (let c = 0; c < C; c++) {
    lb[c] = b.spanLength[c] / scale;
    tb[c] = spanTurning(b, c);
  }
  const kinkRow = new Float64Array(R + 1);
  const kinkCol = new Float64Array(C + 1);
  for (let r = 0; r <= R; r++) kinkRow[r] = kinkWork(knotKink(a, r), 0, params);
  for (let c = 0; c <= C; c++) kinkCol[c] = kinkWork(0, knotKink(b, c), params);
  const diagMoves = moves.filter((m) => m.dr > 0 && m.dc > 0);
  const nd = diagMoves.length;
  const dr = Int32Array.from(diagMoves, (m) => m.dr);
  const dc = Int32Array.from(diagMoves, (m) => m.dc);
  const rowsIn = a.closed ? R : R + 1;
  const diag = new Float64Array(Math.max(1, rowsIn) * W * nd).fill(Infinity);
  // Multi-span entries: one span of a onto mc spans of b (runA), or one of b onto mr of a (runB).
  const runA = new RunShape(a, b, params, scale, kinkCol);
  const runB = new RunShape(b, a, params, scale, kinkRow);
  for (let m = 0; m < nd; m++) {
    const mr = dr[m];
    const mc = dc[m];
    for (let r = 0; r < R; r++) {
      if (!a.closed && r + mr > R) continue;
      const rEnd = r + mr <= R ? r + mr : (r + mr) % R;
      const dest = a.closed ? rEnd % R : rEnd;
      for (let c = 0; c + mc <= C; c++) {
        let shape: number;
        let l1: number;
        let l2: number;
        if (mr === 1 && mc === 1) {
          l1 = la[r];
          l2 = lb[c];
          const sum = l1 + l2;
          const dl = l2 - l1;
          const dt = tb[c] - ta[r];
          shape = sum > 0 ? (cs * dl * dl + cb * dt * dt) / sum : 0;
        } else {
          shape = mr === 1 ? runA.shape(r, c, mc) : runB.shape(c, r, mr);
          l1 = 0;
          for (let q = 0; q < mr; q++) l1 += la[knotA(r + q)];
          l2 = 0;
          for (let q = 0; q < mc; q++) l2 += lb[c + q];
        }
        const v = ct > 0 ? shape + (ct * (d2[r * W + c] + d2[rEnd * W + c + mc]) * (l1 + l2)) / 4 : shape;
        diag[(dest * W + c + mc) * nd + m] = v;
      }
    }
  }
  const down = new Float64Array(R * W);
  for (let r = 0; r < R; r++) {
    const l1 = la[r];
    const shape = cs * l1 + (l1 > 0 ? (cb * ta[r] * ta[r]) / l1 : 0);
    for (let c = 0; c <= C; c++) {
      down[r * W + c] = ct > 0 ? shape + (ct * (d2[r * W + c] + d2[(r + 1) * W + c]) * l1) / 4 : shape;
    }
  }
  const right = new Float64Array((R + 1) * W);
  for (let c = 0; c < C; c++) {
    const l2 = lb[c];
    const shape = cs * l2 + (l2 > 0 ? (cb * tb[c] * tb[c]) / l2 : 0);
    for (let r = 0; r <= R; r++) {
      right[r * W + c] = ct > 0 ? shape + (ct * (d2[r * W + c] + d2[r * W + c + 1]) * l2) / 4 : shape;
    }
  }
  const kinkBoth = new Float64Array((R + 1) * W);
  for (let r = 0; r <= R; r++) {
    const t1 = knotKink(a, r);
    for (let c = 0; c <= C; c++) kinkBoth[r * W + c] = kinkWork(t1, knotKink(b, c), params);
  }
  return { R, C, W, diagMoves, dr, dc, diag, down, right, kinkBoth, kinkRow, kinkCol };
}

function knotKink(t: SpanTable, i: number): number {
  return t.kink[i];
}

/**
 * The shape work (stretch + bend + interior kinks, travel excluded) of one span of `one` mapped
 * onto k spans of `many`: runWork's value, bit for bit (the same operations in the same order),
 * without its per-call overhead: the tables are read as typed arrays, the interior kinks
 * W_k(0, θ) come precomputed (`kinkMany`, the same function of the same angle), and Φ is looked
 * up among the span's own samples inline. About four fifths of the cost-table entries are these.
 */
class RunShape {
  private readonly closed: boolean;
  private readonly nOne: number;
  private readonly nMany: number;
  private readonly lenOne: Float64Array;
  private readonly lenMany: Float64Array;
  private readonly turnMany: Float64Array;
  private readonly cumLen: Float64Array;
  private readonly cumTurn: Float64Array;
  private readonly turnOne: Float64Array;
  private readonly xs: Float64Array;
  private readonly phi: Float64Array;
  /** Samples per span of `one`'s dense table. */
  private readonly perSpan: number;
  private readonly cs: number;
  private readonly cb: number;

  constructor(private readonly one: SpanTable, many: SpanTable, params: WorkParams, private readonly scale: number, private readonly kinkMany: Float64Array) {
    this.closed = many.closed;
    this.nOne = one.spanLength.length;
    this.nMany = many.spanLength.length;
    this.lenOne = Float64Array.from(one.spanLength);
    this.lenMany = Float64Array.from(many.spanLength);
    this.turnMany = Float64Array.from(many.turning);
    this.cumLen = Float64Array.from(one.cumLength);
    this.cumTurn = Float64Array.from(one.cumTurning);
    this.turnOne = Float64Array.from(one.turning);
    this.xs = Float64Array.from(one.samples.s);
    this.phi = Float64Array.from(one.samples.phi);
    this.perSpan = this.nOne > 0 ? (this.xs.length - 1) / this.nOne : 0;
    this.cs = params.stretch;
    this.cb = params.bend;
  }

  /** runWork(one, r, many, c, k) as stretch + bend + kink (see edge-cost.ts). */
  shape(r: number, c: number, k: number): number {
    const nOne = this.nOne, nMany = this.nMany, closed = this.closed, scale = this.scale, cb = this.cb;
    const lengths = this.lenMany;
    const ri = this.one.closed && r >= nOne ? r - nOne : r;
    const l1 = this.lenOne[ri];
    let l2 = 0;
    for (let j = 0; j < k; j++) {
      const cj = c + j;
      l2 += lengths[closed && cj >= nMany ? cj - nMany : cj];
    }
    // stretchWork(l1 / scale, l2 / scale)
    const a1 = l1 / scale, a2 = l2 / scale;
    const sum = a1 + a2;
    let stretch = 0;
    if (sum > 0) {
      const d = a2 - a1;
      stretch = (this.cs * d * d) / sum;
    }
    const s0 = this.cumLen[ri];
    const phiEnd = this.cumTurn[ri] + this.turnOne[ri];
    let sigmaPrev = 0;
    let phiPrev = this.cumTurn[ri];
    let acc = 0;
    let bend = 0;
    let kink = 0;
    for (let j = 0; j < k; j++) {
      const cj0 = c + j;
      const cj = closed && cj0 >= nMany ? cj0 - nMany : cj0;
      const lj = lengths[cj];
      acc += lj;
      const last = j === k - 1;
      const sigma = last ? 1 : l2 > 0 ? acc / l2 : (j + 1) / k;
      const phi = !(l1 > 0) || sigma <= 0 ? phiPrev : last || sigma >= 1 ? phiEnd : this.turningIn(ri, s0 + sigma * l1);
      // bendWork(phi − phiPrev, α_cj, (σ − σprev)·l1 / scale, lj / scale)
      const p1 = ((sigma - sigmaPrev) * l1) / scale, p2 = lj / scale;
      const ps = p1 + p2;
      if (ps > 0) {
        const d = (lj > 0 ? this.turnMany[cj] : 0) - (phi - phiPrev);
        bend += (cb * d * d) / ps;
      }
      if (j > 0) kink += this.kinkMany[cj];
      sigmaPrev = sigma;
      phiPrev = phi;
    }
    return stretch + bend + kink;
  }

  /** tableTurningInSpan(one, r, s), on the typed copies. */
  private turningIn(r: number, s: number): number {
    const xs = this.xs, phi = this.phi;
    let lo = r * this.perSpan, hi = lo + this.perSpan;
    if (!(xs[lo] < s) || !(s <= xs[hi])) return tableTurningInSpan(this.one, r, s);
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
}
