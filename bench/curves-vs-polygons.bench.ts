// The paper's headline (§7.1): blending the curves themselves against the polygon method —
// every cubic split into five line segments (the paper's butterfly/moth runs used 420 and 225
// vertices for 84 and 45 cubics), then the same least-work search. Time and work, same run.
import { blend } from '../src/blend/blend.js';
import { parsePath } from '../src/svg/parse-path.js';
import { BUTTERFLY_PAIR, GLYPH_PAIRS, ICON_PAIRS, type Pair } from './corpus.js';
import { median, table, timeMs, writeResults } from './harness.js';

/** Each cubic replaced by the polygon through its points at t = 0, 0.2, …, 1. */
function polygonize(d: string): string {
  return parsePath(d).map((c) => {
    const p = c.points;
    const pt = (o: number, t: number) => {
      const m = 1 - t;
      return [m * m * m * p[o] + 3 * m * m * t * p[o + 2] + 3 * m * t * t * p[o + 4] + t * t * t * p[o + 6],
        m * m * m * p[o + 1] + 3 * m * m * t * p[o + 3] + 3 * m * t * t * p[o + 5] + t * t * t * p[o + 7]];
    };
    let s = `M${p[0]} ${p[1]}`;
    for (let o = 0; o + 7 < p.length; o += 6) for (let k = 1; k <= 5; k++) s += `L${pt(o, k / 5).join(' ')}`;
    return s + (c.closed ? 'Z' : '');
  }).join('');
}

const rows: Array<{ name: string; kind: string; curveMs: number; polygonMs: number; curveWork: number; polygonWork: number }> = [];
const opts = { guard: false } as const;
for (const p of [...GLYPH_PAIRS, ...ICON_PAIRS, BUTTERFLY_PAIR] as Pair[]) {
  const pf = polygonize(p.from);
  const pt = polygonize(p.to);
  let c = blend(p.from, p.to, opts);
  let q = blend(pf, pt, { ...opts, softKnots: 0 });
  const curveMs = timeMs(() => (c = blend(p.from, p.to, opts)), 3, 1);
  const polygonMs = timeMs(() => (q = blend(pf, pt, { ...opts, softKnots: 0 })), 3, 1);
  rows.push({ name: p.name, kind: p.kind, curveMs, polygonMs, curveWork: c.work.total, polygonWork: q.work.total });
}
console.log('Curves (default soft knots) against polygons (5 segments per cubic, no soft knots), blend() without the guard.');
console.log('The paper reports the curve method about ten times faster (3 s against 29 s on an HP 730).\n');
table(['corpus', 'pairs', 'curve ms', 'polygon ms', 'polygon / curve time', 'curve work', 'polygon work'],
  ['glyph', 'icon', 'synthetic'].map((k) => {
    const r = rows.filter((x) => x.kind === k);
    return [k, r.length, median(r.map((x) => x.curveMs)), median(r.map((x) => x.polygonMs)), median(r.map((x) => x.polygonMs / x.curveMs)), median(r.map((x) => x.curveWork)), median(r.map((x) => x.polygonWork))];
  }));
writeResults('curves-vs-polygons', { rows });
