// WOFF unwrapped with Node's zlib before opentype.js: the same glyphs from an intact file, a typed
// error at once from a damaged one.
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import opentype from 'opentype.js';
import { describe, expect, test } from 'vitest';
import { InputError } from '../../src/cli/cli-error.js';
import { parseFont, readGlyph } from '../../src/cli/input/read-glyph.js';
import { isWoff, woffToSfnt } from '../../src/cli/input/woff-to-sfnt.js';
import { isWoff2 } from '../../src/cli/input/woff2-to-sfnt.js';

const require = createRequire(import.meta.url);
const woff = new Uint8Array(readFileSync(require.resolve('@fontsource/tinos/files/tinos-latin-400-normal.woff')));
const ab = (b: Uint8Array) => b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength) as ArrayBuffer;

/** The WOFF with the compressed data of one table zeroed (its zlib header kept). */
function damaged(tag: string): Uint8Array {
  const b = woff.slice();
  const v = new DataView(b.buffer);
  for (let i = 0; i < v.getUint16(12); i++) {
    const e = 44 + 20 * i;
    if (String.fromCharCode(b[e], b[e + 1], b[e + 2], b[e + 3]) !== tag) continue;
    const offset = v.getUint32(e + 4), comp = v.getUint32(e + 8);
    b.fill(0, offset + 2, offset + comp);
    return b;
  }
  throw new Error(`no table ${tag}`);
}

describe('WOFF through zlib', () => {
  test('an intact WOFF gives the glyph outlines opentype.js reads from the WOFF itself', () => {
    expect(isWoff(woff)).toBe(true);
    const direct = opentype.parse(ab(woff));
    const font = parseFont(woff, 'tinos.woff');
    expect(isWoff(woffToSfnt(woff))).toBe(false);
    for (const ch of 'aBg8&') {
      expect(font.charToGlyph(ch)!.path.commands).toEqual(direct.charToGlyph(ch)!.path.commands);
      expect(readGlyph(font, ch, 'tinos.woff').d.length).toBeGreaterThan(10);
    }
  });

  test('a WOFF with a damaged compressed table is a typed font-parse error at once (was: opentype.js\'s inflater looping for minutes)', () => {
    for (const tag of ['cmap', 'glyf', 'loca']) {
      let err: unknown;
      try {
        const font = parseFont(damaged(tag), 'bad.woff');
        readGlyph(font, 'a', 'bad.woff');
      } catch (e) {
        err = e;
      }
      expect(err, tag).toBeInstanceOf(InputError);
      expect((err as InputError).code).toBe('font-parse');
      expect((err as Error).message).toMatch(/^bad\.woff: /);
    }
  });

  test('WOFF and WOFF2 are told apart by their signatures (they differ in the fourth byte only)', () => {
    const woff2 = new Uint8Array(readFileSync(require.resolve('@fontsource/tinos/files/tinos-latin-400-normal.woff2')));
    expect([isWoff(woff), isWoff2(woff)]).toEqual([true, false]);
    expect([isWoff(woff2), isWoff2(woff2)]).toEqual([false, true]);
    const sfnt = woffToSfnt(woff);
    expect([isWoff(sfnt), isWoff2(sfnt)]).toEqual([false, false]);
    expect(() => woffToSfnt(woff2)).toThrow();
  });

  test('a truncated WOFF names what lies outside the file', () => {
    expect(() => woffToSfnt(woff.slice(0, 30))).toThrow(/44 bytes/);
    expect(() => woffToSfnt(woff.slice(0, 2000))).toThrow(/lies outside the file|does not fit/);
  });
});
