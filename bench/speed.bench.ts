// How long blend() takes, with the quality guard and without it, against GSAP MorphSVG's
// preparation (the tween's creation and first render, under jsdom: bench/gsap-peer.ts) measured
// in the same run on the same pairs, and which of the guard's alternatives its documents keep.
// The targets of "Speed, second round" (docs/design.md §9.3) are printed beside the figures:
// - blend() median with the guard at most 4 × GSAP's preparation median, on glyphs and on icons;
// - the guard's share of the median (1 − median without ÷ median with) at most 30 %;
// - the slowest pair at most 100 ms, and the icon-set pairs' 99th percentile at most 60 ms.
// Pairs: Courier Prime → Tinos glyphs and the designer-style icon pairs (bench/corpus.ts), and
// every filled icon-set pair of the three halves (bench/icon-sets.ts). Each figure is the median
// of RUNS timed calls after one untimed call, the three methods interleaved pair by pair so that
// the machine's load weighs on all of them alike.
import { blend } from '../src/blend/blend.js';
import { GLYPH_PAIRS, ICON_PAIRS } from './corpus.js';
import { GSAP_VERSION, timedGsapMorph } from './gsap-peer.js';
import { median, quantile, table, timeMs, writeResults } from './harness.js';
import { FILLED_PAIRS, isLoaded, loadIcon } from './icon-sets.js';

const RUNS = 5;
const TARGET = { ratio: 4, guardShare: 0.3, slowestMs: 100, iconSetP99Ms: 60 };

interface Row { corpus: 'glyph' | 'icon' | 'icon-set'; name: string; guardMs: number; bareMs: number; gsapMs: number; chosen: string | null; tried: number }

const pairs: Array<{ corpus: Row['corpus']; name: string; from: string; to: string }> = [
  ...GLYPH_PAIRS.map((p) => ({ corpus: 'glyph' as const, name: p.name, from: p.from, to: p.to })),
  ...ICON_PAIRS.map((p) => ({ corpus: 'icon' as const, name: p.name, from: p.from, to: p.to })),
];
for (const p of FILLED_PAIRS) {
  const a = loadIcon(p.from), b = loadIcon(p.to);
  if (isLoaded(a) && isLoaded(b)) pairs.push({ corpus: 'icon-set', name: `${p.half}: ${p.name}`, from: a.d, to: b.d });
}

const rows: Row[] = [];
const t0 = performance.now();
for (const [i, p] of pairs.entries()) {
  let doc = blend(p.from, p.to);
  const guardMs = timeMs(() => (doc = blend(p.from, p.to)), RUNS, 1);
  const bareMs = timeMs(() => blend(p.from, p.to, { guard: false }), RUNS, 1);
  const { prepMs: gsapMs, morph } = timedGsapMorph(p.from, p.to, RUNS, 1);
  morph.kill();
  rows.push({ corpus: p.corpus, name: p.name, guardMs, bareMs, gsapMs, chosen: doc.quality?.chosen ?? null, tried: doc.quality?.tried.length ?? 0 });
  if ((i + 1) % 50 === 0) console.error(`  speed ${i + 1}/${pairs.length} (${((performance.now() - t0) / 1000).toFixed(0)} s)`);
}

const corpora = ['glyph', 'icon', 'icon-set'] as const;
const summary = Object.fromEntries(corpora.map((c) => {
  const r = rows.filter((x) => x.corpus === c);
  const on = median(r.map((x) => x.guardMs)), off = median(r.map((x) => x.bareMs)), gsap = median(r.map((x) => x.gsapMs));
  return [c, { pairs: r.length, guardMs: on, bareMs: off, gsapMs: gsap, ratio: on / gsap, guardShare: 1 - off / on, p99Ms: quantile(r.map((x) => x.guardMs), 0.99), maxMs: Math.max(...r.map((x) => x.guardMs)) }];
})) as Record<(typeof corpora)[number], { pairs: number; guardMs: number; bareMs: number; gsapMs: number; ratio: number; guardShare: number; p99Ms: number; maxMs: number }>;

console.log(`blend() with and without the quality guard, and GSAP MorphSVG ${GSAP_VERSION}'s preparation, ms (median over pairs of each pair's median of ${RUNS} runs)\n`);
table(['corpus', 'pairs', 'blend()', 'no guard', 'GSAP', 'blend() ÷ GSAP (≤ 4)', "guard's share (≤ 30 %)", 'p99', 'slowest'],
  corpora.map((c) => {
    const s = summary[c];
    return [c, s.pairs, s.guardMs, s.bareMs, s.gsapMs, `${s.ratio.toFixed(1)}×`, `${(100 * s.guardShare).toFixed(0)} %`, s.p99Ms, s.maxMs];
  }));
const slowest = [...rows].sort((a, b) => b.guardMs - a.guardMs);
console.log('The slowest pairs (with the guard; what it kept, and how many alternatives it tried):\n');
table(['pair', 'ms', 'no guard', 'kept', 'tried'], slowest.slice(0, 8).map((r) => [`${r.corpus}: ${r.name}`, r.guardMs, r.bareMs, r.chosen ?? 'the least-work blend', r.tried]));

// Which alternative the documents keep (the guard's record), by corpus: what to try first.
// The icon-set pairs by half: only the glyphs and the tune half may decide what the guard tries first.
const columns = ['glyph', 'icon', 'tune', 'held-out', 'fresh'] as const;
const columnOf = (r: Row) => (r.corpus === 'icon-set' ? r.name.slice(0, r.name.indexOf(':')) : r.corpus) as (typeof columns)[number];
const kept = new Map<string, Record<string, number>>();
for (const r of rows) {
  const k = r.chosen === null ? 'the least-work blend' : r.chosen.replace(/^pairing: .*?(?=,|$)/, 'another pairing').replace(/^vanish span [\d.]+/, 'another vanish span');
  const e = kept.get(k) ?? Object.fromEntries(columns.map((c) => [c, 0]));
  e[columnOf(r)]++;
  kept.set(k, e);
}
console.log('What the guard kept, pairs per corpus (icon-set pairs by half):\n');
table(['kept', ...columns], [...kept].sort((a, b) => Object.values(b[1]).reduce((s, x) => s + x, 0) - Object.values(a[1]).reduce((s, x) => s + x, 0)).map(([k, e]) => [k, ...columns.map((c) => e[c])]));

const slowestMs = slowest[0].guardMs;
const checks = [
  ...(['glyph', 'icon', 'icon-set'] as const).map((c) => [`blend() median ≤ ${TARGET.ratio} × GSAP's on ${c}s`, summary[c].ratio <= TARGET.ratio, `${summary[c].ratio.toFixed(1)}×`] as const),
  ...(['glyph', 'icon', 'icon-set'] as const).map((c) => [`the guard's share ≤ ${100 * TARGET.guardShare} % on ${c}s`, summary[c].guardShare <= TARGET.guardShare, `${(100 * summary[c].guardShare).toFixed(0)} %`] as const),
  [`slowest pair ≤ ${TARGET.slowestMs} ms`, slowestMs <= TARGET.slowestMs, `${slowestMs.toFixed(0)} ms`] as const,
  [`icon-set p99 ≤ ${TARGET.iconSetP99Ms} ms`, summary['icon-set'].p99Ms <= TARGET.iconSetP99Ms, `${summary['icon-set'].p99Ms.toFixed(0)} ms`] as const,
];
console.log('Targets:\n');
table(['target', 'measured', 'met'], checks.map(([what, ok, v]) => [what, v, ok ? 'yes' : 'no']));
writeResults('speed', { gsap: GSAP_VERSION, runs: RUNS, summary, targets: Object.fromEntries(checks.map(([w, ok, v]) => [w, { measured: v, met: ok }])), rows });
