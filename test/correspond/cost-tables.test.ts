import { describe, expect, test } from 'vitest';
import { buildCostTables } from '../../src/correspond/cost-tables.js';
import { arrivalKink, moveWork, type EdgeCostContext } from '../../src/correspond/edge-cost.js';
import { moveSet } from '../../src/correspond/moves.js';
import { DEFAULT_WORK_PARAMS } from '../../src/work/work-params.js';
import { randomSpec, rng, spanTableFrom } from './synthetic-span-table.js';

describe('buildCostTables', () => {
  test('every entry equals the reference moveWork / arrivalKink (closed and open, with travel)', () => {
    for (const closed of [true, false]) {
      const rand = rng(closed ? 3 : 4);
      const R = 9;
      const C = 7;
      const a = spanTableFrom(randomSpec(rand, R, closed), closed);
      const b = spanTableFrom(randomSpec(rand, C, closed), closed);
      const pos = (n: number) => Array.from({ length: 2 * (n + 1) }, () => rand() * 2 - 1);
      const pa = pos(R);
      const pb = pos(C);
      if (closed) {
        pa[2 * R] = pa[0]; pa[2 * R + 1] = pa[1];
        pb[2 * C] = pb[0]; pb[2 * C + 1] = pb[1];
      }
      const ctx: EdgeCostContext = { a, b, params: DEFAULT_WORK_PARAMS, scale: 1.7, positions: { a: pa, b: pb } };
      const moves = moveSet(3);
      const t = buildCostTables(ctx, moves);
      const W = C + 1;
      const nd = t.diagMoves.length;
      t.diagMoves.forEach((m, k) => {
        // Entries are indexed by the node the move arrives at.
        for (let r = 0; r < (closed ? R : R + 1); r++) {
          for (let c = 0; c < W; c++) {
            const v = t.diag[(r * W + c) * nd + k];
            const src = r - m.dr;
            const valid = c - m.dc >= 0 && (closed || src >= 0);
            if (!valid) expect(v).toBe(Infinity);
            else expect(v).toBeCloseTo(moveWork(ctx, closed ? (src + R) % R : src, c - m.dc, m).total, 10);
          }
        }
      });
      for (let r = 0; r < R; r++) for (let c = 0; c <= C; c++) expect(t.down[r * W + c]).toBeCloseTo(moveWork(ctx, r, c, { dr: 1, dc: 0 }).total, 10);
      for (let r = 0; r <= R; r++) for (let c = 0; c < C; c++) expect(t.right[r * W + c]).toBeCloseTo(moveWork(ctx, r, c, { dr: 0, dc: 1 }).total, 10);
      for (let r = 0; r <= R; r++) {
        for (let c = 0; c <= C; c++) {
          expect(t.kinkBoth[r * W + c]).toBeCloseTo(arrivalKink(ctx, r, c, { dr: 1, dc: 1 }), 12);
        }
      }
    }
  });
});
