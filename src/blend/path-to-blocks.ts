// The "block rule": how a least-work path through the knot lattice becomes knot insertions that
// give both splines identical knot structure (docs/design.md §5.2; it replaces the paper's §5
// rule, which gives unequal knot counts when the path has horizontal or vertical steps).

import type { SpanTable } from '../bspline/span-table.js';
import { tableParamAtLength } from '../bspline/span-table-lookup.js';
import type { Move } from '../correspond/moves.js';

/**
 * One block of the equalised knot vectors: knot value `u` of the first curve and `v` of the
 * second, each repeated `m` times. Both equalised knot vectors are
 * [noise, u₁×m₁, u₂×m₂, …, noise] and [noise, v₁×m₁, v₂×m₂, …, noise].
 */
export interface KnotBlock {
  readonly u: number;
  readonly v: number;
  readonly m: number;
}

/**
 * Turns a path (nodes and moves, indices into the two tables) into blocks.
 *
 * - One block per path node, with m = max(a, b): a = the multiplicity of the row's knot if this
 *   is the first block using that row, else 0; b likewise for the column. A kink is thereby
 *   charged, and a knot's continuity kept, at its first visit only (as the search charges it).
 * - A multi-span move (1,k) adds one block per interior knot of the k columns, in order: that
 *   knot of the second curve paired with a *new* knot of the first curve, placed inside the row's
 *   span at the same fraction of arc length; (k,1) is the mirror image.
 *
 * Every block has m ≥ 1 (each move reaches a new row or column), and the first block of a row
 * has m ≥ its multiplicity, so no knot ever has to be removed.
 *
 * @param a table of the first curve (rows), already cut at the path's start for closed curves
 * @param b table of the second curve (columns)
 */
export function pathToBlocks(
  a: SpanTable, b: SpanTable, nodes: ReadonlyArray<readonly [number, number]>, moves: readonly Move[],
): KnotBlock[] {
  const usedRow = new Uint8Array(a.u.length);
  const usedCol = new Uint8Array(b.u.length);
  const blocks: KnotBlock[] = [];
  const nodeBlock = (i: number, j: number) => {
    const ma = usedRow[i] ? 0 : a.mult[i];
    const mb = usedCol[j] ? 0 : b.mult[j];
    usedRow[i] = 1;
    usedCol[j] = 1;
    blocks.push({ u: a.u[i], v: b.u[j], m: Math.max(ma, mb) });
  };
  nodeBlock(nodes[0][0], nodes[0][1]);
  for (let e = 0; e < moves.length; e++) {
    const [i, j] = nodes[e];
    const mv = moves[e];
    if (mv.dr === 1 && mv.dc > 1) {
      for (const { index, param } of interiorEvents(a, i, b, j, mv.dc)) {
        usedCol[index] = 1;
        blocks.push({ u: param, v: b.u[index], m: b.mult[index] });
      }
    } else if (mv.dc === 1 && mv.dr > 1) {
      for (const { index, param } of interiorEvents(b, j, a, i, mv.dr)) {
        usedRow[index] = 1;
        blocks.push({ u: a.u[index], v: param, m: a.mult[index] });
      }
    }
    nodeBlock(nodes[e + 1][0], nodes[e + 1][1]);
  }
  return blocks;
}

/**
 * The interior knots of `many`'s run of k spans from knot c, each with the parameter of `one`'s
 * span r at the same fraction of arc length (equal fractions when the run has no length).
 */
function interiorEvents(one: SpanTable, r: number, many: SpanTable, c: number, k: number): Array<{ index: number; param: number }> {
  let total = 0;
  for (let q = 0; q < k; q++) total += many.spanLength[c + q];
  const l1 = one.spanLength[r];
  const out: Array<{ index: number; param: number }> = [];
  let acc = 0;
  for (let q = 1; q < k; q++) {
    acc += many.spanLength[c + q - 1];
    const sigma = total > 0 ? acc / total : q / k;
    let param = l1 > 0
      ? tableParamAtLength(one, one.cumLength[r] + sigma * l1)
      : one.u[r] + sigma * (one.u[r + 1] - one.u[r]);
    // Keep the new knot inside the span (interpolation could round onto or past an end).
    param = Math.min(Math.max(param, one.u[r]), one.u[r + 1]);
    out.push({ index: c + q, param });
  }
  return out;
}
