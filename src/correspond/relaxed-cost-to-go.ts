// An admissible lower bound on the remaining work of any start of a closed pair, computed once:
// the exact cost-to-go of the lattice whose rows run twice round the first curve and whose path
// may end anywhere in the last column.

import type { CostTables } from './cost-tables.js';

/**
 * H(q, j) for rows q = 0…2R of the doubled lattice (row q is knot q mod R of the closed curve a)
 * and columns j = 0…C: the least work from node (q, j) to any node (e, C), e ≥ q, with every
 * arrival in column C free of kink work.
 *
 * Why it bounds every start from below: the remaining path of start k from its node (i, j) is
 * a path from (k + i, j) of this lattice to (k + R, C), whose end kink is exempt; the relaxation
 * admits that path and more (other end rows, free kinks in the last column), so its minimum is
 * no larger. The search prunes a node when D + H ≥ the best complete path, and skips a start k
 * outright when W_k(start) + H(k, 0) does.
 *
 * Cost: one backward sweep over (2R + 1)(C + 1) nodes, about two starts' worth.
 *
 * @returns H, row stride C + 1
 */
export function relaxedCostToGo(t: CostTables): Float64Array {
  const { R, C, W, dr, dc, diag, down, right, kinkBoth, kinkRow, kinkCol } = t;
  const nd = dr.length;
  const rows = 2 * R + 1;
  const H = new Float64Array(rows * W).fill(Infinity);
  for (let q = rows - 1; q >= 0; q--) {
    const rq = q % R;
    H[q * W + C] = 0;
    for (let j = C - 1; j >= 0; j--) {
      let best = Infinity;
      // (0,1): arrival in column C is free.
      const rightCost = right[rq * W + j] + (j + 1 === C ? 0 : kinkCol[j + 1]);
      best = rightCost + H[q * W + j + 1];
      if (q + 1 < rows) {
        const v = down[rq * W + j] + kinkRow[(q + 1) % R] + H[(q + 1) * W + j];
        if (v < best) best = v;
      }
      for (let m = 0; m < nd; m++) {
        const mr = dr[m];
        const mc = dc[m];
        if (q + mr >= rows || j + mc > C) continue;
        const dest = (q + mr) % R;
        const kink = j + mc === C ? 0 : kinkBoth[dest * W + j + mc];
        const v = diag[(dest * W + j + mc) * nd + m] + kink + H[(q + mr) * W + j + mc];
        if (v < best) best = v;
      }
      H[q * W + j] = best;
    }
  }
  return H;
}
