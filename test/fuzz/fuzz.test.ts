// The fuzzing harness in `npm test`: a few thousand seeded cases (FC_SEED to explore others),
// biased toward what has broken before (generators.ts). Every case must end in a result or a
// typed error, with no NaN anywhere (targets.ts). The long run, 100,000 cases with a watchdog
// for hangs, is scripts/fuzz.mjs (`npm run fuzz`).
import { readFileSync, rmSync } from 'node:fs';
import { createRequire } from 'node:module';
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { blend } from '../../src/blend/blend.js';
import { courier, glyph, tinos } from '../helpers/fixtures.js';
import { blendOptions, damagedFont, hostileJson, hostileSvg, pathData } from './generators.js';
import { blendCase, decodeCase, fontCase, svgCase, type Outcome } from './targets.js';
import { endlessStreamCase, endlessStreams, hostileFileCase, hostileFiles, hostileFileSet } from './hostile-files.js';
import { fontBombs, hostileCountBlends, hostileCountSvgs } from './hostile-counts.js';
import { markupCases } from './markup-strings.js';

/** Runs of each target (FUZZ_SCALE multiplies them). */
const scale = Number(process.env.FUZZ_SCALE ?? 1);
const runs = (n: number) => Math.max(1, Math.round(n * scale));

/** Tallies outcomes, and fails the property on a violation (fast-check then shrinks it). */
function tally() {
  const counts = { result: 0, typed: 0 };
  const check = (o: Outcome) => {
    if (o.kind === 'violation') throw new Error(o.what);
    counts[o.kind]++;
  };
  return { counts, check };
}

const require = createRequire(import.meta.url);
const mdi = (name: string) => readFileSync(require.resolve(`@mdi/svg/svg/${name}.svg`), 'utf8');

describe('fuzzing: every case ends in a result or a typed error, never NaN', () => {
  test('blend() on hostile path data and options', () => {
    const t = tally();
    fc.assert(fc.property(pathData, pathData, blendOptions, (a, b, o) => t.check(blendCase(a, b, o))), { numRuns: runs(250) });
    // Both kinds of ending were reached: the generators are not all-valid or all-invalid.
    expect(t.counts.result).toBeGreaterThan(5);
    expect(t.counts.typed).toBeGreaterThan(25);
  }, 300_000);

  test('blend() on real glyphs with odd options, and on shapes that are not shapes', () => {
    const t = tally();
    const [a, b] = [glyph(courier, 'e'), glyph(tinos, 'e')];
    fc.assert(fc.property(blendOptions, (o) => t.check(blendCase(a, b, o))), { numRuns: runs(150) });
    const notShape = fc.oneof(fc.anything(), fc.record({ contours: fc.array(fc.anything(), { maxLength: 3 }) }), fc.record({ contours: fc.array(fc.record({ closed: fc.anything(), points: fc.array(fc.anything(), { maxLength: 14 }) }), { maxLength: 2 }) }));
    fc.assert(fc.property(notShape, (s) => t.check(blendCase(s, a, {}))), { numRuns: runs(400) });
    expect(t.counts.typed).toBeGreaterThan(100);
  }, 300_000);

  test('decodeDocument on mutated documents (truncated, bytes changed, values replaced, prototype keys, deep nesting)', () => {
    const t = tally();
    const doc = blend(glyph(courier, 'o'), glyph(tinos, 'o')) as unknown as Record<string, unknown>;
    fc.assert(fc.property(hostileJson(doc), (text) => t.check(decodeCase(text))), { numRuns: runs(1500) });
    expect(t.counts.result).toBeGreaterThan(10);
    expect(t.counts.typed).toBeGreaterThan(500);
  }, 300_000);

  test('readSvg on hostile XML (entity bombs, external entities, deep nesting, truncation, odd viewBoxes)', () => {
    const t = tally();
    fc.assert(fc.property(hostileSvg(mdi('cat')), (text) => t.check(svgCase(text))), { numRuns: runs(600) });
    expect(t.counts.typed).toBeGreaterThan(50);
  }, 300_000);

  test.each([
    ['WOFF', 'tinos-latin-400-normal.woff'],
    ['WOFF2 (the brotli stream and the glyf transform decoded by wawoff2)', 'tinos-latin-400-normal.woff2'],
  ])('fonts: truncated and damaged %s files', (_, file) => {
    const t = tally();
    const bytes = new Uint8Array(readFileSync(require.resolve(`@fontsource/tinos/files/${file}`)));
    fc.assert(fc.property(damagedFont(bytes), (b) => t.check(fontCase(b))), { numRuns: runs(200) });
    expect(t.counts.typed).toBeGreaterThan(20);
  }, 300_000);

  // The classes the hostile-input review found missing (issue 25); each has its own tests too.
  test('files that are not what they claim: devices, FIFOs, oversized files, and files an SVG refers to', async () => {
    const files = hostileFileSet();
    try {
      const t = tally();
      fc.assert(fc.property(hostileFiles(files), (c) => t.check(hostileFileCase(c))), { numRuns: runs(150) });
      await fc.assert(fc.asyncProperty(endlessStreams, async (s) => t.check(await endlessStreamCase(s))), { numRuns: runs(10) });
      expect(t.counts.typed).toBeGreaterThan(20);
    } finally {
      rmSync(files.dir, { recursive: true, force: true });
    }
  }, 300_000);

  test('compression and size bombs in every font container, and counts far past each limit', () => {
    const t = tally();
    fc.assert(fc.property(fontBombs, (b) => t.check(fontCase(b))), { numRuns: runs(20) });
    fc.assert(fc.property(hostileCountSvgs, (x) => t.check(svgCase(x))), { numRuns: runs(8) });
    fc.assert(fc.property(hostileCountBlends, ([a, b, o]) => t.check(blendCase(a, b, o))), { numRuns: runs(30) });
    expect(t.counts.typed).toBeGreaterThan(20);
  }, 300_000);

  test('markup-significant strings in every string field of a document, through every exporter', () => {
    const t = tally();
    fc.assert(fc.property(markupCases, (run) => t.check(run())), { numRuns: runs(150) });
    // Both kinds of ending were reached: payloads that are escaped, and payloads refused.
    expect(t.counts.result).toBeGreaterThan(10);
    expect(t.counts.typed).toBeGreaterThan(10);
  }, 300_000);
});
