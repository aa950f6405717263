// Minimum-cost perfect matching of a square cost matrix (the assignment problem), used to pair
// the contours of two shapes.

/**
 * Solves the assignment problem: a permutation p minimising Σ_i cost[i][p[i]].
 *
 * The Hungarian method in its O(n³) shortest-augmenting-path form with row and column
 * potentials (Kuhn 1955; Munkres 1957; formulation of Jonker & Volgenant 1987).
 * Entries may be +∞ (forbidden) as long as a finite assignment exists.
 *
 * @param cost n×n matrix of finite numbers or +∞
 * @returns p with p[i] = the column assigned to row i
 * @throws RangeError if the matrix is not square, holds NaN, or admits no finite assignment
 */
export function solveAssignment(cost: readonly (readonly number[])[]): number[] {
  const n = cost.length;
  for (const row of cost) {
    if (row.length !== n) throw new RangeError('assignment cost matrix must be square');
    for (const v of row) if (Number.isNaN(v) || v === -Infinity) throw new RangeError('assignment cost must be a number or +Infinity');
  }
  if (n === 0) return [];
  // A large finite stand-in for +∞ keeps the potentials finite.
  let big = 1;
  for (const row of cost) for (const v of row) if (Number.isFinite(v)) big = Math.max(big, Math.abs(v));
  big *= 4 * (n + 1);
  const c = (i: number, j: number) => (Number.isFinite(cost[i][j]) ? cost[i][j] : big);
  // 1-based arrays as in the classical formulation; column 0 is a virtual column.
  const u = new Float64Array(n + 1);
  const v = new Float64Array(n + 1);
  const p = new Int32Array(n + 1); // p[j] = row matched to column j
  const way = new Int32Array(n + 1);
  for (let i = 1; i <= n; i++) {
    p[0] = i;
    let j0 = 0;
    const minv = new Float64Array(n + 1).fill(Infinity);
    const used = new Uint8Array(n + 1);
    do {
      used[j0] = 1;
      const i0 = p[j0];
      let delta = Infinity;
      let j1 = 0;
      for (let j = 1; j <= n; j++) {
        if (used[j]) continue;
        const cur = c(i0 - 1, j - 1) - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (let j = 0; j <= n; j++) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] !== 0);
    do {
      const j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0);
  }
  const out = new Array<number>(n);
  for (let j = 1; j <= n; j++) out[p[j] - 1] = j - 1;
  for (let i = 0; i < n; i++) {
    if (!Number.isFinite(cost[i][out[i]])) throw new RangeError('no finite assignment exists');
  }
  return out;
}
