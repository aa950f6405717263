// Correspondence speed: the exact optimal-start search (branch and bound with the relaxed
// cost-to-go) against plain brute force over every start, on the same contours in the same run,
// plus the whole blend() per pair. Checks on the way that both find the same least work.
import { correspondPair, type PairSearchSettings } from '../src/correspond/correspond-pair.js';
import { blend } from '../src/blend/blend.js';
import { resolveBlendOptions } from '../src/blend/blend-options.js';
import { planBlend } from '../src/blend/plan-blend.js';
import type { PreparedContour } from '../src/prepare/prepare-contour.js';
import { findLeastWorkPath } from '../src/correspond/find-least-work-path.js';
import { paintedDepths } from '../src/shape/painted-depths.js';
import { shapeFromPathData } from '../src/svg/shape-from-path-data.js';
import { BUTTERFLY_PAIR, GLYPH_PAIRS, ICON_PAIRS, type Pair } from './corpus.js';
import { median, quantile, table, timeMs, writeResults } from './harness.js';

/** The largest outline of each side, as blend()'s plan prepared it, with the plan's settings. */
function setup(p: Pair): { a: PreparedContour; b: PreparedContour; s: PairSearchSettings; segs: [number, number] } {
  const A = paintedDepths(shapeFromPathData(p.from));
  const B = paintedDepths(shapeFromPathData(p.to));
  const plan = planBlend(A, B, resolveBlendOptions({}));
  const big = (s: typeof A) => s.contours.reduce((x, c, i) => (Math.abs(c.area) > Math.abs(s.contours[x].area) ? i : x), 0);
  const ia = big(A);
  const ib = big(B);
  return { a: plan.from[ia], b: plan.to[ib], s: plan.settings, segs: [(A.contours[ia].points.length - 2) / 6, (B.contours[ib].points.length - 2) / 6] };
}

/** Brute force: every start of the rows curve searched on its own, no bound. */
function bruteForce(a: PreparedContour, b: PreparedContour, s: PairSearchSettings): number {
  const transposed = b.table.spanLength.length < a.table.spanLength.length;
  const rows = transposed ? b : a;
  const cols = transposed ? a : b;
  let best = Infinity;
  for (let k = 0; k < rows.table.spanLength.length; k++) {
    const r = findLeastWorkPath(rows.table, cols.table, s.work, s.scale, { maxRun: s.maxRun, starts: [k], positions: { a: rows.knotPositions, b: cols.knotPositions } });
    best = Math.min(best, r.work.total);
  }
  return best;
}

interface Row { name: string; kind: string; segs: [number, number]; R: number; C: number; exactMs: number; bruteMs: number; speedup: number; blendMs: number; sameOptimum: boolean; nodes: number; starts: number; pruned: number }
const rows: Row[] = [];
const runs = Number(process.env.BENCH_RUNS ?? 5);
for (const p of [...GLYPH_PAIRS, ...ICON_PAIRS, BUTTERFLY_PAIR]) {
  const { a, b, s, segs } = setup(p);
  let res = correspondPair(a, b, s);
  const exactMs = timeMs(() => (res = correspondPair(a, b, s)), runs, 1);
  let brute = 0;
  const bruteMs = timeMs(() => (brute = bruteForce(a, b, s)), Math.max(1, Math.floor(runs / 2)), 0);
  const blendMs = timeMs(() => blend(p.from, p.to), runs, 1);
  rows.push({
    name: p.name, kind: p.kind, segs, R: a.table.spanLength.length, C: b.table.spanLength.length, exactMs, bruteMs, speedup: bruteMs / exactMs, blendMs,
    sameOptimum: Math.abs(brute - res.work.total) <= 1e-9 * Math.max(1, brute), nodes: res.stats.nodes, starts: res.stats.starts, pruned: res.stats.pruned,
  });
}

const summary = (kind: string) => {
  const r = rows.filter((x) => x.kind === kind);
  return [kind, r.length, `${median(r.map((x) => x.segs[0]))}×${median(r.map((x) => x.segs[1]))}`, `${median(r.map((x) => x.R))}×${median(r.map((x) => x.C))}`,
    median(r.map((x) => x.exactMs)), quantile(r.map((x) => x.exactMs), 0.9), median(r.map((x) => x.bruteMs)), median(r.map((x) => x.speedup)),
    median(r.map((x) => x.blendMs)), `${r.filter((x) => x.sameOptimum).length}/${r.length}`];
};
console.log('Exact optimal-start search of the largest contour pair (ms, median over pairs; one Node thread).');
console.log('Baseline: brute force over every start without bounds, same contours, same run.\n');
table(['corpus', 'pairs', 'cubics (median)', 'knot lattice R×C', 'exact search ms', 'p90 ms', 'brute force ms', 'speed-up ×', 'whole blend() ms', 'same optimum'],
  ['glyph', 'icon', 'synthetic'].map(summary));
const slow = [...rows].sort((x, y) => y.exactMs - x.exactMs).slice(0, 5);
console.log('Slowest pairs:');
table(['pair', 'cubics', 'R×C', 'exact ms', 'brute ms', 'nodes relaxed', 'starts (skipped or abandoned)'],
  slow.map((x) => [x.name, `${x.segs[0]}×${x.segs[1]}`, `${x.R}×${x.C}`, x.exactMs, x.bruteMs, x.nodes, `${x.starts} (${x.pruned})`]));
writeResults('correspondence', { runs, rows });
