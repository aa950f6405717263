// Compression and amplification bombs in every font container the CLI reads (TrueType/OpenType
// through opentype.js, WOFF through zlib, WOFF2 through Google's decoder): each is a typed
// font-parse error that names the limit, at once and in little memory. The hostile files are
// built here from a few bytes (tests/fuzz/hostile-counts.ts builds the same kinds at random).
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { describe, expect, test } from 'vitest';
import { InputError } from '../../src/cli/cli-error.js';
import { CMAP_CODE_LIMIT, GLYPH_POINT_LIMIT, parseFont, readGlyph } from '../../src/cli/input/read-glyph.js';
import { WOFF_SFNT_LIMIT, woffToSfnt } from '../../src/cli/input/woff-to-sfnt.js';
import { WOFF2_SFNT_LIMIT } from '../../src/cli/input/woff2-to-sfnt.js';
import fc from 'fast-check';
import { cmapBombSfnt, compositeBombSfnt, fontBombs, sfntOf, woffBomb, woffOf, woff2Of } from '../fuzz/hostile-counts.js';
import { fontCase } from '../fuzz/targets.js';
import { thrown } from '../helpers/thrown.js';

const require = createRequire(import.meta.url);
const tinosWoff = new Uint8Array(readFileSync(require.resolve('@fontsource/tinos/files/tinos-latin-400-normal.woff')));
const tinos = woffToSfnt(tinosWoff);

/** Reads the font and glyph `g` as the CLI does; what it throws. */
function loadError(bytes: Uint8Array, file: string, g = 'a'): unknown {
  return thrown(() => readGlyph(parseFont(bytes, file), g, file));
}

function expectFontParse(e: unknown, file: string, message: RegExp): void {
  expect(e, 'an error').toBeInstanceOf(InputError);
  expect((e as InputError).code).toBe('font-parse');
  expect((e as Error).message.startsWith(`${file}: `), (e as Error).message).toBe(true);
  expect((e as Error).message).toMatch(message);
}

describe('WOFF 1.0 decompression bomb', () => {
  test('four tables pointing at one deflate stream, each claiming 400 MiB, are refused before anything is inflated (was: 5.4 GB, 10 s)', () => {
    const bomb = woffBomb({ tables: 4, claim: 400 * 2 ** 20, streamBytes: 2 ** 16 });
    expect(bomb.length).toBeLessThan(2000);
    const e = loadError(bomb, 'bomb.woff');
    expectFontParse(e, 'bomb.woff', new RegExp(`the WOFF tables claim ${4 * 400 * 2 ** 20} bytes decompressed, more than the limit of ${WOFF_SFNT_LIMIT} bytes \\(30 MiB\\)`));
  });

  test('tables that really inflate to what they claim are refused by their sum, not one by one (4 × 8 MiB from one stream)', () => {
    const bomb = woffBomb({ tables: 4, claim: 8 * 2 ** 20, streamBytes: 8 * 2 ** 20 });
    expect(() => woffToSfnt(bomb)).toThrow(/claim 33554432 bytes decompressed, more than the limit of 31457280 bytes/);
    // Under a raised limit the same file inflates, every table to exactly its claim.
    expect(woffToSfnt(bomb, 40 * 2 ** 20).length).toBe(12 + 16 * 4 + 4 * 8 * 2 ** 20);
  });

  test('a table whose stream inflates past its claim stops at the claim', () => {
    const bomb = woffBomb({ tables: 1, claim: 4096, streamBytes: 2 ** 20 });
    expect(() => woffToSfnt(bomb)).toThrow(/WOFF table "t000" does not inflate: .*4096/);
  });

  test('WOFF and WOFF2 have the same limit, and an intact WOFF is far under it', () => {
    expect(WOFF_SFNT_LIMIT).toBe(WOFF2_SFNT_LIMIT);
    expect(tinos.length).toBeLessThan(WOFF_SFNT_LIMIT / 100);
    expect(readGlyph(parseFont(tinosWoff, 'tinos.woff'), 'a', 'tinos.woff').d.length).toBeGreaterThan(10);
  });
});

describe('cmap code-range bomb (TrueType, WOFF, WOFF2)', () => {
  test('one 12-byte group mapping 0…0xFFFFFFFF is refused before opentype.js walks it (was: four billion steps)', async () => {
    const sfnt = cmapBombSfnt(tinos, { format: 12, first: 0, last: 0xffffffff });
    const woff = woffOf(sfnt);
    const woff2 = await woff2Of(sfnt);
    const message = /cmap subtable \d+ \(format 12\) maps more than 2\^32 character codes, more than the limit of 1114112/;
    for (const [bytes, file] of [[sfnt, 'bomb.ttf'], [woff, 'bomb.woff'], [woff2, 'bomb.woff2']] as const) {
      expectFontParse(loadError(bytes, file), file, message);
    }
  });

  test('format 4 segments whose ranges add up past every Unicode code point are refused', () => {
    const sfnt = cmapBombSfnt(tinos, { format: 4, segments: 40 });
    expectFontParse(loadError(sfnt, 'seg.ttf'), 'seg.ttf', new RegExp(`\\(format 4\\) maps ${40 * 65536} character codes, more than the limit of ${CMAP_CODE_LIMIT}`));
  });
});

describe('composite-glyph bomb', () => {
  test('forty glyphs each made of two copies of the one before (2^40 points) are refused before the outline is built', () => {
    const sfnt = compositeBombSfnt(tinos, 40);
    const e = loadError(sfnt, 'nest.ttf', 'U+0041');
    expectFontParse(e, 'nest.ttf', new RegExp(`glyph U\\+0041: its composite components make more outline points than the limit of ${GLYPH_POINT_LIMIT}$`));
    // The glyphs below the limit still read: three levels are 8 copies of the simple glyph.
    const font = parseFont(compositeBombSfnt(tinos, 3), 'three.ttf');
    const d = readGlyph(font, 'U+0041', 'three.ttf').d;
    const base = readGlyph(parseFont(tinos, 'tinos.ttf'), 'U+0042', 'tinos.ttf').d;
    expect(d.split('M').length - 1).toBe(8 * (base.split('M').length - 1));
  });
});

describe('sfnt tables outside the file, and collections', () => {
  test('a table claiming bytes past the end of the file names it', () => {
    const b = sfntOf([['cmap', new Uint8Array(8)], ['head', new Uint8Array(54)]]);
    new DataView(b.buffer).setUint32(12 + 16 + 12, 0x7fffffff); // head's length
    expectFontParse(loadError(b, 'far.ttf'), 'far.ttf', /table "head" \(2147483647 bytes at \d+\) lies outside the file/);
  });

  test('a font collection is refused by name', () => {
    const b = new Uint8Array(64);
    b.set([0x74, 0x74, 0x63, 0x66, 0, 1, 0, 0, 0, 0, 0, 1]);
    expectFontParse(loadError(b, 'set.ttc'), 'set.ttc', /a font collection \(ttcf: \.ttc, \.otc\) is not supported/);
  });
});

describe('font bombs, sampled (the fuzz class of test/fuzz/hostile-counts.ts)', () => {
  test('every bomb in every container is a typed error at once (seeded property)', () => {
    fc.assert(fc.property(fontBombs, (bytes) => {
      expect(bytes.length).toBeLessThan(2 ** 20);
      expect(fontCase(bytes).kind).not.toBe('violation');
      expectFontParse(loadError(bytes, 'bomb.font'), 'bomb.font', /limit|lies outside the file|does not inflate|longer compressed/);
    }), { numRuns: 60 });
  });
});
