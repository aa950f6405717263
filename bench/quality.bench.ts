// Blend quality and speed on the real corpus, shapeblend against GSAP MorphSVG (under jsdom,
// bench/gsap-peer.ts), flubber 0.4.2 and a naive arc-length-resample-and-rotate baseline, every
// figure from this run. Quality as docs/design.md §9.1 judges it: across t = 0.05 … 0.95 no
// contour crosses itself or another (for pairs whose ends are clean), the smallest area
// relative to the ends, holes keeping their winding. The judging itself is in judge.ts (shared
// with icon-sets.bench.ts).
import { analyzeBlend } from '../src/analyze/analyze-blend.js';
import { blend } from '../src/blend/blend.js';
import { GLYPH_PAIRS, ICON_PAIRS } from './corpus.js';
import { median, table, writeResults } from './harness.js';
import { flubberBlend, gsapBlend, naiveBlend, shapeblend, TIMES, type Verdict } from './judge.js';

const methods = { shapeblend, gsap: gsapBlend, flubber: flubberBlend, 'resample+rotate': naiveBlend } as const;
/** Pairs that leave ≥ 90 % of the counters both ends enclose open in every frame, of those whose ends' counters overlap (a declined pair counts as failing). */
const COUNTERS_KEPT = 0.9;
/** The pairs whose ends' counters overlap decide (shapeblend always judges them; the ends, not the method, decide), keyed like `results`. */
function countersCell(name: string, kind: string): string {
  const keys = Object.keys(results.shapeblend).filter((k) => k.startsWith(kind) && results.shapeblend[k].endsClean && results.shapeblend[k].countersKept != null);
  const kept = keys.filter((k) => { const r = results[name][k]; return r.ok && r.countersKept != null && r.countersKept >= COUNTERS_KEPT; });
  return `${kept.length}/${keys.length}`;
}
const results: Record<string, Record<string, Verdict & { pair: string; endsClean: boolean }>> = {};
for (const p of [...GLYPH_PAIRS, ...ICON_PAIRS]) {
  const ends = analyzeBlend(blend(p.from, p.to), { times: [] });
  for (const [name, f] of Object.entries(methods)) {
    (results[name] ??= {})[`${p.kind}:${p.name}`] = { pair: p.name, endsClean: ends.endsClean, ...f(p) };
  }
}
const rows = (kind: string) => Object.entries(methods).map(([name]) => {
  const v = Object.entries(results[name]).filter(([k, r]) => k.startsWith(kind) && r.endsClean).map(([, r]) => r);
  const done = v.filter((r) => r.ok);
  return [name, `${v.filter((r) => r.ok && r.clean).length}/${v.length}`, `${((100 * v.filter((r) => r.ok && r.clean).length) / v.length).toFixed(0)}%`,
    median(done.map((r) => r.minArea)), `${done.filter((r) => r.holesKept).length}/${v.length}`, countersCell(name, kind), `${v.length - done.length}`, median(done.map((r) => r.prepMs)), median(done.filter((r) => Number.isFinite(r.frameUs)).map((r) => r.frameUs))];
});
for (const kind of ['glyph', 'icon']) {
  console.log(`${kind === 'glyph' ? 'Glyph pairs: Courier Prime → Tinos, A–Z a–z 0–9' : 'Icon pairs: mdi ↔ bootstrap-icons'} (pairs whose ends are clean), 19 frames each.\n`);
  table(['method', 'clean blends', 'share', 'min area ratio (median)', 'holes kept', 'counters ≥ 90 % open (pairs whose ends share counters)', 'declined', 'prepare ms (median)', 'frame µs (median)'], rows(kind));
}
const unclean = Object.values(results.shapeblend).filter((r) => r.endsClean && !r.clean).map((r) => r.pair);
console.log(`shapeblend blends with crossings: ${unclean.join(' ') || 'none'}\n`);
writeResults('quality', { times: TIMES, results });
