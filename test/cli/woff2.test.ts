// WOFF2 font inputs: a .woff2 gives, glyph for glyph and command for command, the outlines the
// CLI's loader reads from the .woff of the same file (the WOFF goes through Node's zlib, an
// independent path); a CFF font (Font Awesome ships only .woff2) gives what fontkit, an independent
// WOFF2 decoder and CFF interpreter, reads from it. Damaged or hostile files are a font-parse
// InputError naming the file, at once, and leave the decoder working.
import { readFileSync, rmSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { join } from 'node:path';
import fc from 'fast-check';
import type { Font, Glyph, PathCommand } from 'opentype.js';
import { beforeAll, describe, expect, test } from 'vitest';
import { InputError } from '../../src/cli/cli-error.js';
import { parseFont, readGlyph } from '../../src/cli/input/read-glyph.js';
import { isWoff2, readWoff2Header, WOFF2_SFNT_LIMIT, woff2ToSfnt } from '../../src/cli/input/woff2-to-sfnt.js';
import { cli, ensureBuilt, tempDir } from './run-cli.js';

const require = createRequire(import.meta.url);
const read = (p: string) => new Uint8Array(readFileSync(require.resolve(p)));

/** What opentype.js has beyond src/cli/input/opentype.d.ts: every glyph, and the cmap. */
interface FullFont extends Font {
  glyphs: { get(i: number): Glyph };
  tables: { cmap: { glyphIndexMap: Record<string, number> } };
}
const full = (f: Font) => f as FullFont;

/** Fontsource files (TrueType outlines) present as both .woff and .woff2, and an icon font. */
const PAIRS = [
  '@fontsource/tinos/files/tinos-latin-400-normal',
  '@fontsource/tinos/files/tinos-greek-700-italic',
  '@fontsource/courier-prime/files/courier-prime-latin-400-normal',
  '@fontsource/courier-prime/files/courier-prime-latin-ext-700-italic',
  'bootstrap-icons/font/fonts/bootstrap-icons',
];
const TINOS2 = '@fontsource/tinos/files/tinos-latin-400-normal.woff2';
const CFF = ['@fortawesome/fontawesome-free/webfonts/fa-regular-400.woff2', '@fortawesome/fontawesome-free/webfonts/fa-brands-400.woff2'];

/** The error `f` throws (or undefined). */
function thrown(f: () => unknown): unknown {
  try {
    f();
  } catch (e) {
    return e;
  }
  return undefined;
}

/** Reads the font and one glyph as the CLI does; the error, or the path data. */
function load(bytes: Uint8Array, file: string, glyph = 'a'): { error: unknown } | { d: string } {
  try {
    return { d: readGlyph(parseFont(bytes, file), glyph, file).d };
  } catch (error) {
    return { error };
  }
}

function expectFontParse(e: unknown, file: string, message?: RegExp): void {
  expect(e, 'an error').toBeInstanceOf(InputError);
  expect((e as InputError).code).toBe('font-parse');
  expect((e as Error).message.startsWith(`${file}: cannot read the font: `), (e as Error).message).toBe(true);
  if (message) expect((e as Error).message).toMatch(message);
}

describe('WOFF2 outlines equal the WOFF\'s', () => {
  for (const base of PAIRS) {
    test(`every glyph of ${base.split('/').pop()}`, () => {
      const woff = parseFont(read(`${base}.woff`), 'x.woff');
      const woff2Bytes = read(`${base}.woff2`);
      expect(isWoff2(woff2Bytes)).toBe(true);
      const woff2 = parseFont(woff2Bytes, 'x.woff2');
      expect(woff2.numGlyphs).toBe(woff.numGlyphs);
      expect(woff2.unitsPerEm).toBe(woff.unitsPerEm);
      expect(woff2.outlinesFormat).toBe('truetype');
      let commands = 0;
      for (let i = 0; i < woff.numGlyphs; i++) {
        const a = full(woff).glyphs.get(i), b = full(woff2).glyphs.get(i);
        expect(b.path.commands, `glyph #${i}`).toEqual(a.path.commands);
        expect(b.advanceWidth, `glyph #${i} advance`).toBe(a.advanceWidth);
        expect(b.name).toBe(a.name);
        commands += a.path.commands.length;
      }
      expect(commands).toBeGreaterThan(woff.numGlyphs * 5);
      // What the CLI makes of each character the font maps: the same path data and advance.
      const cmap = full(woff).tables.cmap.glyphIndexMap;
      expect(full(woff2).tables.cmap.glyphIndexMap).toEqual(cmap);
      let drawn = 0;
      for (const cp of Object.keys(cmap).map(Number)) {
        const spec = `U+${cp.toString(16)}`;
        const r1 = thrown(() => readGlyph(woff, spec, 'f')) ?? readGlyph(woff, spec, 'f');
        const r2 = thrown(() => readGlyph(woff2, spec, 'f')) ?? readGlyph(woff2, spec, 'f');
        expect(r2, spec).toEqual(r1);
        if (!(r1 instanceof Error)) drawn++;
      }
      expect(drawn).toBeGreaterThan(50);
    });
  }

  for (const file of CFF) {
    test(`every glyph of the CFF font ${file.split('/').pop()} equals fontkit's reading`, async () => {
      const bytes = read(file);
      expect(readWoff2Header(bytes).flavor).toBe(0x4f54544f); // "OTTO": CFF outlines
      const font = parseFont(bytes, 'fa.woff2');
      expect(font.outlinesFormat).toBe('cff');
      const fontkit = await import('fontkit');
      const fk = fontkit.create(Buffer.from(bytes)) as unknown as { numGlyphs: number; getGlyph(i: number): { path: { commands: Array<{ command: string; args: number[] }> }; advanceWidth: number } };
      expect(fk.numGlyphs).toBe(font.numGlyphs);
      const T: Record<string, PathCommand['type']> = { moveTo: 'M', lineTo: 'L', quadraticCurveTo: 'Q', bezierCurveTo: 'C', closePath: 'Z' };
      const fromFontkit = (cs: Array<{ command: string; args: number[] }>) => cs.map((c) => [T[c.command], ...c.args]);
      const fromOpentype = (cs: PathCommand[]) => cs.map((c) => (c.type === 'Z' ? ['Z'] : c.type === 'C' ? ['C', c.x1, c.y1, c.x2, c.y2, c.x, c.y] : c.type === 'Q' ? ['Q', c.x1, c.y1, c.x, c.y] : [c.type, c.x, c.y]));
      for (let i = 0; i < font.numGlyphs; i++) {
        const g = full(font).glyphs.get(i);
        expect(fromOpentype(g.path.commands), `glyph #${i}`).toEqual(fromFontkit(fk.getGlyph(i).path.commands));
        expect(g.advanceWidth, `glyph #${i} advance`).toBe(fk.getGlyph(i).advanceWidth);
      }
    });
  }
});

describe('the CLI on .woff2 glyphs', () => {
  let dir = '';
  beforeAll(() => {
    ensureBuilt();
  }, 240_000);

  test('outline and blend give what the .woff gives', () => {
    dir = tempDir();
    try {
      const tinos = require.resolve('@fontsource/tinos/files/tinos-latin-400-normal.woff');
      const courier = require.resolve('@fontsource/courier-prime/files/courier-prime-latin-400-normal.woff');
      const o1 = cli(['outline', `${tinos}:g`]);
      const o2 = cli(['outline', `${tinos}2:g`]);
      expect(o1.status, o1.stderr).toBe(0);
      expect(o2.status, o2.stderr).toBe(0);
      expect(o2.stdout).toBe(o1.stdout);
      expect(o2.stdout).toMatch(/^M[\d. -]+[CQL]/);
      const b1 = cli(['blend', `${courier}:a`, `${tinos}:a`, '-o', join(dir, 'woff.json')]);
      const b2 = cli(['blend', `${courier}2:a`, `${tinos}2:U+0061`, '-o', join(dir, 'woff2.json')]);
      expect(b1.status, b1.stderr).toBe(0);
      expect(b2.status, b2.stderr).toBe(0);
      expect(readFileSync(join(dir, 'woff2.json'), 'utf8')).toBe(readFileSync(join(dir, 'woff.json'), 'utf8'));
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });

  test('a truncated .woff2 is exit 2, font-parse, naming the file', () => {
    dir = tempDir();
    try {
      const bytes = read(TINOS2);
      writeFileSync(join(dir, 'cut.woff2'), bytes.subarray(0, 5000));
      const r = cli(['outline', 'cut.woff2:a'], { cwd: dir });
      expect(r.status).toBe(2);
      expect(r.stderr).toMatch(/^shapeblend: error \[font-parse\]: cut\.woff2: cannot read the font: the WOFF2 header says the file is \d+ bytes, it has 5000/);
      expect(r.stderr).not.toMatch(/\n\s+at /);
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });
});

describe('damaged and hostile WOFF2', () => {
  const good = read(TINOS2);
  const goodD = (load(good, 'good.woff2') as { d: string }).d;
  /** A copy with a header field (a 32-bit big-endian number at `at`) set. */
  const patched = (b: Uint8Array, at: number, value: number) => {
    const c = b.slice();
    new DataView(c.buffer).setUint32(at, value);
    return c;
  };

  test('a header claiming more than the limit decompressed is refused before decoding', () => {
    for (const size of [WOFF2_SFNT_LIMIT + 1, 0xfffffff0]) {
      const hostile = patched(good, 16, size); // totalSfntSize
      expect(() => readWoff2Header(hostile)).toThrow(/more than the limit of 31457280 bytes \(30 MiB\)/);
      const r = load(hostile, 'huge.woff2');
      expectFontParse((r as { error: unknown }).error, 'huge.woff2', new RegExp(`font is ${size} bytes decompressed, more than the limit`));
    }
    // A lower limit refuses the intact file by its header, whose size it reports.
    const { totalSfntSize } = readWoff2Header(good);
    expect(totalSfntSize).toBeGreaterThan(good.length);
    expect(() => woff2ToSfnt(good, totalSfntSize - 1)).toThrow(new RegExp(`font is ${totalSfntSize} bytes decompressed`));
    expect(woff2ToSfnt(good, totalSfntSize).length).toBeLessThanOrEqual(totalSfntSize);
  });

  test('header damage names what is wrong', () => {
    const cases: Array<[Uint8Array, RegExp]> = [
      [good.subarray(0, 30), /a WOFF2 header is 48 bytes, the file has 30/],
      [good.subarray(0, 2000), /says the file is \d+ bytes, it has 2000 \(truncated\?\)/],
      [patched(good, 8, good.length + 4), /says the file is \d+ bytes, it has \d+ \(truncated\?\)/],
      [patched(good, 12, 0), /lists no tables/],
      [patched(good, 20, good.length), /bytes are compressed, more than the file holds/],
      [patched(good, 16, 20), /too few for its \d+ tables' directory/],
    ];
    for (const [bytes, message] of cases) expectFontParse((load(bytes, 'bad.woff2') as { error: unknown }).error, 'bad.woff2', message);
  });

  test('a damaged compressed stream is font-parse, and the next intact file still reads', () => {
    // The brotli stream follows the table directory and ends the file (Fontsource's have no metadata).
    const start = good.length - readWoff2Header(good).totalCompressedSize;
    expect(start).toBeGreaterThan(48);
    expect(start).toBeLessThan(48 + 12 * readWoff2Header(good).numTables);
    const b = good.slice();
    b.fill(0xa5, start + 200, good.length - 400); // most of the stream
    expectFontParse((load(b, 'zapped.woff2') as { error: unknown }).error, 'zapped.woff2', /WOFF2 data does not decode/);
    expect(load(good, 'good.woff2')).toEqual({ d: goodD });
  });

  test('truncations with a matching header length, and bit flips: a typed error or finite outlines, never anything else (seeded property)', () => {
    const firstData = good.length - readWoff2Header(good).totalCompressedSize;
    fc.assert(
      fc.property(
        fc.oneof(
          fc.record({ cut: fc.integer({ min: 0, max: good.length - 1 }) }),
          fc.record({ flips: fc.array(fc.record({ at: fc.integer({ min: 0, max: good.length - 1 }), bit: fc.integer({ min: 0, max: 7 }) }), { minLength: 1, maxLength: 8 }) }),
        ),
        (c) => {
          let b: Uint8Array;
          if ('cut' in c) {
            b = good.slice(0, c.cut);
            if (b.length >= 12) new DataView(b.buffer).setUint32(8, b.length); // past the length check
          } else {
            b = good.slice();
            for (const f of c.flips) b[f.at] ^= 1 << f.bit;
          }
          const r = load(b, 'fuzz.woff2', 'g');
          if ('error' in r) {
            expect(r.error).toBeInstanceOf(InputError);
            expect((r.error as InputError).code).toMatch(/^font-(parse|no-glyph|empty-glyph)$/);
            expect((r.error as Error).message.startsWith('fuzz.woff2: ')).toBe(true);
            // A cut inside the compressed data never reads.
            if ('cut' in c && c.cut > firstData && c.cut < good.length - 3) expect((r.error as InputError).code).toBe('font-parse');
          } else {
            expect(r.d).not.toMatch(/NaN|Infinity|undefined/);
          }
        },
      ),
      { seed: 14, numRuns: 300 },
    );
    // The decoder is not left in a bad state.
    expect(load(good, 'good.woff2')).toEqual({ d: goodD });
  });
});
