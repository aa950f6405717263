// The long fuzzing run's worker (scripts/fuzz.mjs bundles and drives it): runs cases start …
// end − 1 of the seeded sequence, one JSON line per case on stdout, so that the driver sees
// progress and can tell a hang (no line for too long) from slow work.
import { readFileSync, rmSync } from 'node:fs';
import { createRequire } from 'node:module';
import fc from 'fast-check';
import { blend } from '../../src/blend/blend.js';
import { blendOptions, damagedFont, hostileJson, hostileSvg, pathData } from './generators.js';
import { blendCase, decodeCase, fontCase, svgCase, type Outcome } from './targets.js';
import { hostileFileCase, hostileFiles, hostileFileSet } from './hostile-files.js';
import { fontBombs, hostileCountBlends, hostileCountSvgs } from './hostile-counts.js';
import { markupCases } from './markup-strings.js';

const [start, end, seed] = process.argv.slice(2).map(Number);
const require = createRequire(import.meta.url);
const root = process.cwd();
const glyphs = (f: string) => JSON.parse(readFileSync(`${root}/test/fixtures/glyphs/${f}`, 'utf8')).glyphs as Array<{ char: string; d: string }>;
const [courier, tinos] = [glyphs('courier-prime.json'), glyphs('tinos.json')];
const g = (set: typeof courier, c: string) => set.find((x) => x.char === c)!.d;
const doc = blend(g(courier, 'o'), g(tinos, 'o')) as unknown as Record<string, unknown>;
const cat = readFileSync(require.resolve('@mdi/svg/svg/cat.svg'), 'utf8');
const woff = new Uint8Array(readFileSync(require.resolve('@fontsource/tinos/files/tinos-latin-400-normal.woff')));
const woff2 = new Uint8Array(readFileSync(require.resolve('@fontsource/tinos/files/tinos-latin-400-normal.woff2')));
// Devices, FIFOs, endless and oversized files, once per worker (removed with the temporary folder).
const files = hostileFileSet();
process.on('exit', () => rmSync(files.dir, { recursive: true, force: true }));
const notShape = fc.oneof(fc.anything(), fc.record({ contours: fc.array(fc.anything(), { maxLength: 3 }) }));

/** The targets and their share of the cases (out of 100). */
const TARGETS: Array<[string, number, fc.Arbitrary<() => Outcome>]> = [
  ['blend', 4, fc.tuple(pathData, pathData, blendOptions).map(([a, b, o]) => () => blendCase(a, b, o))],
  ['blend-glyph', 1, blendOptions.map((o) => () => blendCase(g(courier, 'e'), g(tinos, 'e'), o))],
  ['not-a-shape', 5, notShape.map((s) => () => blendCase(s, g(tinos, 'e'), {}))],
  ['decode', 40, hostileJson(doc).map((t) => () => decodeCase(t))],
  ['svg', 24, hostileSvg(cat).map((t) => () => svgCase(t))],
  // Issue 25's classes: files that are not what they claim (and files an SVG refers to), font
  // compression and size bombs, counts far past each limit, markup in every string field.
  ['hostile-file', 2, hostileFiles(files).map((c) => () => hostileFileCase(c))],
  ['font-bomb', 3, fontBombs.map((b) => () => fontCase(b))],
  ['svg-counts', 1, hostileCountSvgs.map((t) => () => svgCase(t))],
  ['blend-counts', 3, hostileCountBlends.map(([a, b, o]) => () => blendCase(a, b, o))],
  ['markup', 7, markupCases],
  ['font', 5, damagedFont(woff).map((b) => () => fontCase(b))],
  ['font-woff2', 5, damagedFont(woff2).map((b) => () => fontCase(b))],
];

/** Target of case i: a fixed pattern of 100, so any case can be rerun alone. */
function targetOf(i: number): [string, fc.Arbitrary<() => Outcome>] {
  let k = i % 100;
  for (const [name, share, arb] of TARGETS) {
    if (k < share) return [name, arb];
    k -= share;
  }
  throw new Error('shares do not add up to 100');
}

let maxRss = 0;
for (let i = start; i < end; i++) {
  const [name, arb] = targetOf(i);
  const [run] = fc.sample(arb, { seed: seed + i, numRuns: 1 });
  const t0 = performance.now();
  let o: Outcome;
  try {
    o = run();
  } catch (e) {
    o = { kind: 'violation', what: `threw out of the harness: ${(e as Error)?.message}` };
  }
  const ms = performance.now() - t0;
  maxRss = Math.max(maxRss, process.memoryUsage().rss);
  process.stdout.write(`${JSON.stringify({ i, target: name, ...o, ms: Math.round(ms), rss: Math.round(maxRss / 2 ** 20) })}\n`);
}
