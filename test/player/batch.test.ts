// shapeblend/player/batch: drawPlacedAt draws drawAt's frame with every point placed by a
// matrix, into one sink shared by many morphs; its size beside the player.
import { readFileSync, readdirSync } from 'node:fs';
import { resolve } from 'node:path';
import { gzipSync } from 'node:zlib';
import { build } from 'esbuild';
import fc from 'fast-check';
import { beforeAll, describe, expect, test } from 'vitest';
import { blend } from '../../src/blend/blend.js';
import type { BlendDocumentV1 } from '../../src/format/types.js';
import { drawPlacedAt, type Placement } from '../../src/player/batch.js';
import { drawAt, FormatError, type PathSink } from '../../src/player/index.js';
import { intrinsic } from '../../src/player/intrinsic.js';
import { glyph, tinos } from '../helpers/fixtures.js';
import { recorder } from '../helpers/player-doubles.js';

const root = resolve(import.meta.dirname, '../..');

/** drawAt's calls with each point mapped by m (in doubles, the formula drawPlacedAt documents). */
function placedOracle(doc: BlendDocumentV1, t: number, m: Placement, close: boolean): Array<[string, ...number[]]> {
  const r = recorder();
  drawAt(r, doc, t, { intrinsic });
  return r.calls
    .filter((c) => close || c[0] !== 'Z')
    .map(([k, ...v]) => [k, ...v.flatMap((x, i) => (i % 2 ? [] : [m.a * x + m.c * v[i + 1] + m.e, m.b * x + m.d * v[i + 1] + m.f]))]);
}

const dir = resolve(import.meta.dirname, '../fixtures/format/v1');
const goldens: BlendDocumentV1[] = readdirSync(dir)
  .filter((f) => f.endsWith('.json') && f !== 'cases.json')
  .map((f) => JSON.parse(readFileSync(resolve(dir, f), 'utf8')));

let docs: BlendDocumentV1[] = [];
beforeAll(() => {
  docs = [...goldens, ...['AB', 'eo', 'gs'].map(([a, b]) => blend(glyph(tinos, a), glyph(tinos, b)))];
});

const num = fc.double({ min: -100, max: 100, noNaN: true });
const placement = fc.record({ a: num, b: num, c: num, d: num, e: num, f: num });

describe('drawPlacedAt', () => {
  test("drawPlacedAt: drawAt's frame with every point placed (random placements and times, glyph blends and the format fixtures)", () => {
    fc.assert(
      fc.property(fc.integer({ min: 0, max: 100 }), placement, fc.double({ min: -0.2, max: 1.2, noNaN: true }), fc.boolean(), (k, m, t, close) => {
        const doc = docs[k % docs.length];
        const got = recorder();
        drawPlacedAt(got, doc, t, m, { intrinsic, close });
        expect(got.calls).toEqual(placedOracle(doc, t, m, close));
      }),
      { numRuns: 200 },
    );
  });

  test('drawPlacedAt: many morphs into one sink, each with its own placement, are the morphs one after the other', () => {
    const all = recorder();
    const want: Array<[string, ...number[]]> = [];
    docs.forEach((doc, i) => {
      const m = { a: 0.05, b: 0, c: 0, d: -0.05, e: 64 * i, f: 100 };
      drawPlacedAt(all, doc, i / docs.length, m, { intrinsic });
      want.push(...placedOracle(doc, i / docs.length, m, true));
    });
    expect(all.calls).toEqual(want);
  });

  test('drawPlacedAt: closed contours are closed unless close is false (a fill closes them itself)', () => {
    const doc = docs.find((d) => d.contours.some((c) => c.closed) && d.contours.some((c) => !c.closed)) ?? docs[0];
    const m = { a: 1, b: 0, c: 0, d: 1, e: 0, f: 0 };
    const plain = recorder(), closed = recorder(), open = recorder();
    drawAt(plain, doc, 0.4, { intrinsic });
    drawPlacedAt(closed, doc, 0.4, m, { intrinsic });
    drawPlacedAt(open, doc, 0.4, m, { intrinsic, close: false });
    const zs = plain.calls.filter((c) => c[0] === 'Z').length;
    expect(zs).toBeGreaterThan(0);
    expect(closed.calls.filter((c) => c[0] === 'Z')).toHaveLength(zs);
    expect(open.calls.filter((c) => c[0] === 'Z')).toHaveLength(0);
    expect(open.calls).toEqual(closed.calls.filter((c) => c[0] !== 'Z'));
  });

  test("drawPlacedAt: a DOMMatrix's fields (getters into the browser) are read once per call, not at every point", () => {
    const reads: string[] = [];
    const fields = { a: 2, b: 0, c: 0, d: 2, e: 5, f: 7 };
    const m = Object.defineProperties({}, Object.fromEntries(Object.entries(fields).map(([k, v]) => [k, { get: () => (reads.push(k), v), enumerable: true }]))) as Placement;
    const got = recorder();
    drawPlacedAt(got, docs[docs.length - 1], 0.5, m, { intrinsic });
    expect(got.calls.length).toBeGreaterThan(20);
    expect(reads.sort()).toEqual(['a', 'b', 'c', 'd', 'e', 'f']);
    expect(got.calls).toEqual(placedOracle(docs[docs.length - 1], 0.5, fields, true));
  });

  test('drawPlacedAt: a document drawAt cannot draw fails as drawAt fails (FormatError), and the next call draws normally', () => {
    const doc = docs.find((d) => d.contours.some((c) => c.path === 'intrinsic'))!;
    const m = { a: 1, b: 0, c: 0, d: 1, e: 1, f: 1 };
    expect(() => drawPlacedAt(recorder(), doc, 0.5, m)).toThrow(FormatError);
    const got = recorder();
    drawPlacedAt(got, doc, 0.5, m, { intrinsic });
    expect(got.calls).toEqual(placedOracle(doc, 0.5, m, true));
  });

  test('shapeblend/player/batch stays within 2048 bytes gzipped, adds at most 300 beside the player, and imports nothing', async () => {
    const size = async (contents: string) => {
      const r = await build({ stdin: { contents, resolveDir: root, loader: 'ts' }, bundle: true, minify: true, format: 'esm', target: 'es2022', write: false, metafile: true, logLevel: 'error' });
      const imports = Object.values(r.metafile.outputs).flatMap((o) => o.imports.map((i) => i.path));
      return { bytes: gzipSync(Buffer.from(r.outputFiles[0].contents), { level: 9 }).length, imports };
    };
    const alone = await size("export * from './src/player/batch.ts';");
    const player = await size("export * from './src/player/index.ts';");
    const both = await size("export * from './src/player/index.ts'; export * from './src/player/batch.ts';");
    console.log(`player/batch: ${alone.bytes} bytes alone, ${both.bytes - player.bytes} beside the player`);
    expect(alone.imports).toEqual([]);
    expect(alone.bytes).toBeLessThanOrEqual(2048);
    expect(both.bytes - player.bytes).toBeLessThanOrEqual(300);
  });
});
