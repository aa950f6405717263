// The least-work correspondence of two curves: a dynamic programme over the lattice of their
// distinct knots (Sederberg & Greenwood 1995, §5; SG92 §4), with an exact search over all
// starting correspondences of closed curves (docs/design.md §4.3–§4.5).

import { spanCount, type SpanTable } from '../bspline/span-table.js';
import { addTerms, sumTerms, zeroWork, type WorkBreakdown } from '../work/work-breakdown.js';
import type { WorkParams } from '../work/work-params.js';
import { kinkWork } from '../work/work-terms.js';
import { buildCostTables, type CostTables } from './cost-tables.js';
import { relaxedCostToGo } from './relaxed-cost-to-go.js';
import { arrivalKink, type EdgeCostContext, moveWork, spanTurning } from './edge-cost.js';
import { type Move, moveSet } from './moves.js';
import { BlendInputError } from '../shape/blend-input-error.js';

/** Options of the search. */
export interface SearchOptions {
  /** Longest run K of the multi-span moves (1,k), (k,1); 1 = the paper's unit moves only. Default 3. */
  readonly maxRun?: number;
  /**
   * Optional band (paper §7.1): only nodes whose normalised arc-length positions differ by at
   * most this fraction are searched. Faster, no longer exact. Default: no band.
   */
  readonly band?: number;
  /**
   * Closed curves: the order in which starting knots of curve a are tried (a good start first
   * makes the bound prune the rest sooner). Every start not listed is tried afterwards, so the
   * result stays the exact optimum whatever the order. Ignored for open curves.
   */
  readonly startOrder?: readonly number[];
  /**
   * Closed curves: restrict the search to these starting knots of curve a (e.g. a user anchor).
   * Default: all starts, which gives the exact optimum.
   */
  readonly starts?: readonly number[];
  /** Normalised knot positions for the travel term (see EdgeCostContext). */
  readonly positions?: EdgeCostContext['positions'];
  /**
   * Whether the end node's kinks go uncharged on the final arrival (it is the closed pair's seam,
   * charged at the start). Default: the curves are closed. The anchored search sets it for the
   * last segment of a closed pair.
   */
  readonly exemptEnd?: boolean;
  /**
   * Closed curves: node relaxations after which no further start is tried (the best path so far
   * is returned, `stats.tried < stats.starts`). Checked between starts, so the search relaxes at
   * most this many nodes plus one start's (R + 1)(C + 1). Default: no limit (exact).
   */
  readonly nodeBudget?: number;
}

/** What a search did. */
export interface SearchStats {
  /** Starting correspondences there were. */
  readonly starts: number;
  /**
   * Starts searched or ruled out by the bound; fewer than `starts` when the node budget ran
   * out first (the path is then the least-work one among these, not proven least).
   */
  readonly tried: number;
  /** Starts abandoned by the bound. */
  readonly pruned: number;
  /** Node relaxations. */
  readonly nodes: number;
  /** Longest run of the multi-span moves searched. */
  readonly maxRun: number;
}

/** The least-work path through the lattice. */
export interface LeastWorkPath {
  /** Distinct-knot index of curve a at which the path starts (0 for open curves). */
  readonly start: number;
  /**
   * Path nodes as pairs (i, j) relative to the start: node (i, j) pairs knot (start + i) mod R of
   * curve a with knot j of curve b. First (0, 0), last (R, C).
   */
  readonly nodes: ReadonlyArray<readonly [number, number]>;
  /** The move taken by each edge (nodes.length − 1 entries). */
  readonly moves: readonly Move[];
  /** Total work of the path, split into its terms. */
  readonly work: WorkBreakdown;
  /** Search statistics (see SearchStats). */
  readonly stats: SearchStats;
}

/**
 * Finds the correspondence of least total work between curve `a` (rows) and curve `b`
 * (columns).
 *
 * Path cost = W_k at the start node + Σ over edges (span work of the move + kink work at the
 * node it arrives at). The start node of a closed pair pairs the two seams and costs
 * W_k(θa(u_start), θb(v_0)); its end node is the same seam again and is not charged twice.
 * Open curves: the ends correspond (start 0, end (R, C)).
 *
 * Closed curves: curve b is cut at its seam v_0 and every starting knot of curve a is tried
 * (brute force, O(R²·C·|moves|) in the worst case), with branch and bound: a start is abandoned
 * as soon as every node of the last K rows (K = the longest row step of a move, so any path has
 * a node among them) costs at least the best complete path so far. All work terms are ≥ 0, so
 * this never discards the optimum: the result is exact for the move set (without `band`).
 *
 * Tie-break (deterministic): on equal cost the earlier start in trial order wins, and at a node
 * the moves are preferred in the order (1,1), (1,k)/(k,1) by k, (1,0), (0,1).
 *
 * Memory: one cost and one move byte per node for the current start and for the best one.
 */
export function findLeastWorkPath(
  a: SpanTable, b: SpanTable, params: WorkParams, scale: number, options: SearchOptions = {},
): LeastWorkPath {
  if (a.closed !== b.closed) throw new RangeError('both curves must be closed, or both open');
  if (!(scale > 0) || !Number.isFinite(scale)) throw new RangeError(`scale must be a positive finite number, got ${scale}`);
  const maxRun = options.maxRun ?? 3;
  const moves = moveSet(maxRun);
  const ctx: EdgeCostContext = { a, b, params, scale, positions: options.positions };
  const tables = buildCostTables(ctx, moves);
  const R = tables.R;
  let starts = a.closed ? startSequence(R, options) : [0];
  const exemptEnd = options.exemptEnd ?? a.closed;
  // Closed pairs with several starts: a lower bound of every start's remaining work, used to
  // try the most promising starts first, to skip hopeless ones and to prune nodes.
  const H = a.closed && exemptEnd && starts.length > 1 && R > 0 ? relaxedCostToGo(tables) : undefined;
  const startBound = (k: number) => (H ? tables.kinkBoth[k * tables.W] + H[k * tables.W] : 0);
  if (H) {
    const rank = new Map(starts.map((k, i) => [k, i]));
    starts = [...starts].sort((x, y) => startBound(x) - startBound(y) || rank.get(x)! - rank.get(y)!);
  }
  const solver = new LatticeSolver({ tables, a, b, closed: a.closed, exemptEnd, band: options.band, params, scale, costToGo: H });
  let best = Infinity;
  let bestStart = -1;
  let pruned = 0;
  let tried = 0;
  const budget = options.nodeBudget ?? Infinity;
  for (const k of starts) {
    if (bestStart >= 0 && solver.relaxed >= budget) break;
    tried++;
    if (startBound(k) >= best) {
      pruned++;
      continue;
    }
    const cost = solver.solve(k, best);
    if (cost < best) {
      best = cost;
      bestStart = k;
      solver.keepCurrentAsBest();
    } else if (cost === Infinity && solver.lastAborted) {
      pruned++;
    }
  }
  if (bestStart < 0) throw new BlendInputError('bad-option', 'options.band', `no path through the correspondence lattice within a band of ${String(options.band)}: widen it`);
  const { nodes, moveList } = solver.tracePath(moves);
  const work = pathWork(ctx, bestStart, nodes, moveList, a.closed, exemptEnd);
  return { start: bestStart, nodes, moves: moveList, work, stats: { starts: starts.length, tried, pruned, nodes: solver.relaxed, maxRun } };
}

/** Every start once: the requested order first, then the rest ascending. */
function startSequence(R: number, options: SearchOptions): number[] {
  const allowed = options.starts ? new Set(options.starts.map((s) => ((s % R) + R) % R)) : null;
  const seen = new Set<number>();
  const out: number[] = [];
  const add = (k: number) => {
    const m = ((k % R) + R) % R;
    if (seen.has(m) || (allowed && !allowed.has(m))) return;
    seen.add(m);
    out.push(m);
  };
  for (const k of options.startOrder ?? []) add(k);
  for (const k of allowed ?? []) add(k);
  if (!allowed) for (let k = 0; k < R; k++) add(k);
  return out;
}

/**
 * Work of a given path, term by term, recomputed edge by edge (the DP only keeps totals).
 * Also the oracle for the DP's total in tests.
 */
export function pathWork(
  ctx: EdgeCostContext, start: number, nodes: ReadonlyArray<readonly [number, number]>,
  moves: readonly Move[], closed: boolean, exemptEnd = closed,
): WorkBreakdown {
  const R = spanCount(ctx.a);
  const w = zeroWork();
  w.kink += kinkWork(ctx.a.kink[closed ? start % R : 0], ctx.b.kink[0], ctx.params);
  for (let e = 0; e < moves.length; e++) {
    const [i, j] = nodes[e];
    const m = moves[e];
    const r = closed ? (start + i) % R : i;
    addTerms(w, moveWork(ctx, r, j, m));
    const last = e === moves.length - 1;
    if (!(exemptEnd && last)) w.kink += arrivalKink(ctx, r + m.dr, j + m.dc, m);
  }
  return sumTerms(w);
}

/**
 * Back-pointer codes, one byte per node: 0…nd−1 index the diagonal moves (CostTables.diagMoves,
 * nd of them), then the (1,0) and the (0,1) move; NO_MOVE marks the start node and nodes outside
 * the band.
 */
const NO_MOVE = 255;
/** Back-pointer code of the (1,0) move, given the number nd of diagonal moves. */
const downMove = (nd: number): number => nd;
/** Back-pointer code of the (0,1) move, given the number nd of diagonal moves. */
const rightMove = (nd: number): number => nd + 1;

/** What the lattice solver needs from the search. */
interface LatticeSolverOptions {
  readonly tables: CostTables;
  /** Rows curve. */
  readonly a: SpanTable;
  /** Columns curve. */
  readonly b: SpanTable;
  readonly closed: boolean;
  /** Whether the end node's kinks go uncharged (see SearchOptions.exemptEnd). */
  readonly exemptEnd: boolean;
  readonly band: number | undefined;
  readonly params: WorkParams;
  readonly scale: number;
  /** Optional relaxed cost-to-go (relaxedCostToGo), a lower bound of every node's remaining work. */
  readonly costToGo?: Float64Array;
}

/**
 * Suffix sums of one curve along the lattice, for the cost-to-go bound: from step i to the end,
 * the span lengths (/ scale), the span turnings, and the kinks of the knots strictly between.
 */
class SuffixSums {
  readonly arcLength: Float64Array;
  readonly turning: Float64Array;
  readonly kink: Float64Array;

  constructor(n: number) {
    this.arcLength = new Float64Array(n + 1);
    this.turning = new Float64Array(n + 1);
    this.kink = new Float64Array(n + 1);
  }

  /** Sums over steps i…n−1, step i being span knots[i] of `s` and then knot knots[i + 1] (the last, knot n, uncharged). */
  fill(s: SpanTable, knots: Int32Array, n: number, scale: number): void {
    const L = this.arcLength, A = this.turning, K = this.kink;
    L[n] = A[n] = K[n] = 0;
    for (let i = n - 1; i >= 0; i--) {
      const r = knots[i];
      L[i] = L[i + 1] + s.spanLength[r] / scale;
      A[i] = A[i + 1] + spanTurning(s, r);
      K[i] = K[i + 1] + (i + 1 < n ? s.kink[knots[i + 1]] : 0);
    }
  }
}

/** The DP over the lattice of one start; buffers are reused across starts. */
class LatticeSolver {
  private readonly t: CostTables;
  private readonly a: SpanTable;
  private readonly closed: boolean;
  private readonly exemptEnd: boolean;
  private readonly costToGo: Float64Array | undefined;
  private readonly band: number | undefined;
  private readonly scale: number;
  private readonly sA: readonly number[];
  private readonly sB: readonly number[];
  private readonly totalA: number;
  private readonly totalB: number;
  private cost: Float64Array;
  private back: Uint8Array;
  private bestBack: Uint8Array;
  /** Knot of curve a at row i for the current start; also the span from row i to row i + 1. */
  private readonly rowKnot: Int32Array;
  private readonly rowMin: Float64Array;
  private readonly maxDr: number;
  // Lower bound of the cost-to-go (see `lowerBoundToGo`): remaining length, turning and kink sums.
  private readonly cs: number;
  private readonly cb: number;
  private readonly ck: number;
  private readonly rows: SuffixSums;
  private readonly cols: SuffixSums;
  private readonly seamB: number;
  /** Kink of the seam knot of curve a (row R) for the current start. */
  private seamA = 0;
  /** The current start. */
  private start = 0;
  lastAborted = false;
  relaxed = 0;

  constructor(o: LatticeSolverOptions) {
    const t = o.tables;
    const { a, b, scale, params } = o;
    this.t = t;
    this.a = a;
    this.closed = o.closed;
    this.exemptEnd = o.exemptEnd;
    this.costToGo = o.costToGo;
    this.band = o.band;
    this.scale = scale;
    this.cs = params.stretch;
    this.cb = params.bend;
    this.ck = params.kinkExponent === 1 ? params.kink : 0;
    // Column suffix sums: spans j…C−1 and the kinks of knots j+1…C−1 (knot C is the seam of a
    // closed curve, never charged at the end; 0 at the end of an open one).
    this.cols = new SuffixSums(t.C);
    this.cols.fill(b, Int32Array.from({ length: t.C + 1 }, (_, j) => j), t.C, scale);
    this.seamB = b.kink[t.C];
    this.rows = new SuffixSums(t.R);
    this.sA = a.cumLength;
    this.sB = b.cumLength;
    // Tables may be slices of longer ones (anchored search): measure from their own first knot.
    this.totalA = a.cumLength[t.R] - a.cumLength[0] || 1;
    this.totalB = b.cumLength[t.C] - b.cumLength[0] || 1;
    const size = (t.R + 1) * t.W;
    this.cost = new Float64Array(size);
    this.back = new Uint8Array(size);
    this.bestBack = new Uint8Array(size);
    this.rowKnot = new Int32Array(t.R + 1);
    this.rowMin = new Float64Array(t.R + 1);
    this.maxDr = Math.max(1, ...t.diagMoves.map((m) => m.dr));
  }

  /** Keeps the current start's back-pointers as the best (swaps the buffers). */
  keepCurrentAsBest(): void {
    const tmp = this.bestBack;
    this.bestBack = this.back;
    this.back = tmp;
  }

  /** Least cost from (0,0) to (R,C) for start k, or +∞ if it cannot beat `bound`. */
  solve(k: number, bound: number): number {
    const { R, C, W, kinkBoth } = this.t;
    this.lastAborted = false;
    for (let i = 0; i <= R; i++) this.rowKnot[i] = this.closed ? (k + i) % R : i;
    this.rows.fill(this.a, this.rowKnot, R, this.scale);
    this.start = k;
    this.seamA = this.a.kink[this.rowKnot[R]];
    this.cost[0] = kinkBoth[this.rowKnot[0] * W + 0];
    this.back[0] = NO_MOVE;
    for (let i = 0; i <= R; i++) {
      this.rowMin[i] = this.relaxRow(i, bound);
      this.relaxed += C + 1;
      if (i < R && this.windowBeaten(i, bound)) {
        this.lastAborted = true;
        return Infinity;
      }
    }
    return this.cost[R * W + C];
  }

  /** Relaxes the nodes of row i (the start node (0,0) is set by `solve`); returns the row's least cost. */
  private relaxRow(i: number, bound: number): number {
    const { R, C, W, diag, dr, dc, down, right, kinkBoth, kinkRow, kinkCol } = this.t;
    const D = this.cost, B = this.back, exemptEnd = this.exemptEnd, band = this.band;
    const nd = dr.length, DOWN = downMove(nd), RIGHT = rightMove(nd);
    const prune = bound < Infinity;
    const rk = this.rowKnot[i];
    const kRow = kinkRow[rk];
    // Row of knot rk in the tables indexed by knot (kinkBoth, right, diag); `down` is indexed by span.
    const kRowW = rk * W;
    const prevSpan = i > 0 ? this.rowKnot[i - 1] * W : 0;
    const posA = band === undefined ? 0 : this.rowPosition(i);
    let rowMin = i === 0 ? D[0] : Infinity;
    for (let j = i === 0 ? 1 : 0; j <= C; j++) {
      const idx = i * W + j;
      if (band !== undefined && this.outsideBand(posA, j, band) && !(i === R && j === C)) {
        D[idx] = Infinity;
        B[idx] = NO_MOVE;
        continue;
      }
      const final = exemptEnd && i === R && j === C;
      let best = Infinity;
      let bm = NO_MOVE;
      if (i > 0 && j > 0) {
        const din = (kRowW + j) * nd;
        let dBest = D[idx - W - 1] + diag[din];
        let dm = 0;
        for (let m = 1; m < nd; m++) {
          const mr = dr[m];
          const mc = dc[m];
          if (i < mr || j < mc) continue;
          const v = D[idx - mr * W - mc] + diag[din + m];
          if (v < dBest) {
            dBest = v;
            dm = m;
          }
        }
        best = dBest + (final ? 0 : kinkBoth[kRowW + j]);
        bm = dm;
      }
      if (i > 0) {
        const v = D[idx - W] + down[prevSpan + j] + (final ? 0 : kRow);
        if (v < best) {
          best = v;
          bm = DOWN;
        }
      }
      if (j > 0) {
        const v = D[idx - 1] + right[kRowW + j - 1] + (final ? 0 : kinkCol[j]);
        if (v < best) {
          best = v;
          bm = RIGHT;
        }
      }
      // A node that cannot beat the bound is dropped.
      if (prune && best < Infinity && best + this.lowerBoundToGo(i, j) >= bound) best = Infinity;
      D[idx] = best;
      B[idx] = bm;
      if (best < rowMin) rowMin = best;
    }
    return rowMin;
  }

  /**
   * Admissible lower bound of the cost-to-go from node (i, j) to (R, C): W_s and W_b are jointly
   * convex and 1-homogeneous, hence subadditive, so the remaining stretch is at least W_s of the
   * remaining lengths (likewise bending); the remaining kink work is at least c_k·|Σθ2 − Σθ1|
   * (e_k = 1) by the triangle inequality. Raised to the relaxed cost-to-go H where it is given.
   */
  private lowerBoundToGo(i: number, j: number): number {
    const { R, C, W } = this.t;
    const rows = this.rows, cols = this.cols;
    const l1 = rows.arcLength[i], l2 = cols.arcLength[j];
    const sum = l1 + l2;
    // The seam knots' kinks (knot R of a, knot C of b) are charged only if reached before
    // the end node, and then only one of them: take the least of the three cases.
    // With a charged end both end kinks are charged (first visits of row R and column C).
    const dk = cols.kink[j] - rows.kink[i];
    let kb: number;
    if (this.exemptEnd) {
      kb = Math.abs(dk);
      if (j < C) kb = Math.min(kb, Math.abs(dk + this.seamB));
      if (i < R) kb = Math.min(kb, Math.abs(dk - this.seamA));
    } else {
      kb = Math.abs(dk + (j < C ? this.seamB : 0) - (i < R ? this.seamA : 0));
    }
    let h = this.ck * kb;
    if (sum > 0) {
      const dl = l2 - l1, da = cols.turning[j] - rows.turning[i];
      h += (this.cs * dl * dl + this.cb * da * da) / sum;
    }
    const H = this.costToGo;
    if (H !== undefined) {
      const hh = H[(this.start + i) * W + j];
      if (hh > h) h = hh;
    }
    return h;
  }

  /** Normalised arc-length position of row i's knot along curve a, from the current start. */
  private rowPosition(i: number): number {
    const s = this.sA[this.rowKnot[i]] - this.sA[this.start];
    return i === this.t.R ? 1 : (s < 0 ? s + this.totalA : s) / this.totalA;
  }

  /** Whether column j lies outside the band around row position posA (paper §7.1). */
  private outsideBand(posA: number, j: number, band: number): boolean {
    return Math.abs(posA - (this.sB[j] - this.sB[0]) / this.totalB) > band;
  }

  /**
   * Whether the start can be abandoned after row i: every path has a node in any maxDr
   * consecutive rows and all costs are ≥ 0, so it cannot beat `bound` if none of those does.
   */
  private windowBeaten(i: number, bound: number): boolean {
    let windowMin = Infinity;
    for (let q = Math.max(0, i - this.maxDr + 1); q <= i; q++) windowMin = Math.min(windowMin, this.rowMin[q]);
    return windowMin >= bound;
  }

  /** Walks the best start's back-pointers from (R, C) to (0, 0). */
  tracePath(moves: readonly Move[]): { nodes: Array<readonly [number, number]>; moveList: Move[] } {
    const { R, C, W, diagMoves } = this.t;
    const nd = diagMoves.length;
    const nodes: Array<readonly [number, number]> = [];
    const moveList: Move[] = [];
    let i = R;
    let j = C;
    nodes.push([i, j]);
    while (i > 0 || j > 0) {
      const bm = this.bestBack[i * W + j];
      // moves[1], moves[2] of the move set are (1,0) and (0,1) (moveSet's order).
      const mv = bm < nd ? diagMoves[bm] : bm === downMove(nd) ? moves[1] : moves[2];
      if (bm === NO_MOVE || mv === undefined) throw new Error(`broken back-pointer at (${i}, ${j})`);
      i -= mv.dr;
      j -= mv.dc;
      nodes.push([i, j]);
      moveList.push(mv);
    }
    nodes.reverse();
    moveList.reverse();
    return { nodes, moveList };
  }
}
