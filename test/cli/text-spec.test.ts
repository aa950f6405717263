// Text inputs FONT:"TEXT" (src/cli/input/text-spec.ts): the escapes, the errors naming their
// character, every string round-tripping through quoteText, and the single-glyph forms that must
// keep their meaning (FONT:G, FONT:U+0047, FONT:glyphname, FONT:" as the quote's glyph).
import fc from 'fast-check';
import { resolve } from 'node:path';
import { describe, expect, test } from 'vitest';
import { UsageError } from '../../src/cli/cli-error.js';
import { parseInputSpec } from '../../src/cli/input/load-input.js';
import { isQuotedText, parseQuotedText, quoteText, TextSpecError } from '../../src/cli/input/text-spec.js';
import { canonicalId, parseMorphSpecifier, splitInput } from '../../src/vite/specifier.js';

/** The error parseQuotedText throws (fails if it reads). */
function fault(quoted: string, before = 0): TextSpecError {
  try {
    parseQuotedText(quoted, before);
  } catch (e) {
    expect(e).toBeInstanceOf(TextSpecError);
    return e as TextSpecError;
  }
  throw new Error(`${quoted} was read`);
}

/** Any UTF-16 string: every code unit, lone surrogates included (fast-check's 'binary' unit draws whole code points). */
const codeUnits = fc.string({ unit: fc.integer({ min: 0, max: 0xffff }).map((u) => String.fromCharCode(u)), maxLength: 24 });

/** Strings that stress the escapes: quotes, backslashes, "U+", hex digits, controls, lone surrogates. */
const nasty = fc.string({ unit: fc.constantFrom('"', '\\', 'U', '+', '0', '9', 'a', 'F', 'g', ' ', '\u0000', '\u001f', '\u007f', '\u2028', '\ud800', '\udfff', 'é', '😀', '中'), maxLength: 24 });

describe('FONT:"TEXT": the escapes', () => {
  test('plain text, \\" a quote, \\\\ a backslash', () => {
    expect(parseQuotedText('"Hello, World"')).toBe('Hello, World');
    expect(parseQuotedText('"say \\"hi\\""')).toBe('say "hi"');
    expect(parseQuotedText('"a\\\\b"')).toBe('a\\b');
    expect(parseQuotedText('""')).toBe('');
  });

  test('\\U+ takes 4 to 6 hex digits, greedily: 6 digits written with leading zeros when a hex digit follows', () => {
    expect(parseQuotedText('"\\U+0041"')).toBe('A');
    expect(parseQuotedText('"\\U+00e9t\\U+00E9"')).toBe('été');
    expect(parseQuotedText('"\\U+1F600!"')).toBe('😀!');
    // Greedy: "\U+00411" is U+00411 (Б); "A" then "1" is written with six digits, "\U+0000411".
    expect(parseQuotedText('"\\U+00411"')).toBe('\u0411');
    expect(parseQuotedText('"\\U+0000411"')).toBe('A1');
    expect(parseQuotedText('"\\U+10FFFF"')).toBe(String.fromCodePoint(0x10ffff));
    expect(quoteText('A1')).toBe('"A1"');
    expect(quoteText('\u00001')).toBe('"\\U+0000001"');
    expect(quoteText('\u0000x')).toBe('"\\U+0000x"');
  });

  test('a backslash before anything else is refused, naming its character in the whole argument', () => {
    const e = fault('"ab\\qc"', 10);
    // 10 characters before the quote, then " a b: the backslash is character 14.
    expect(e.position).toBe(14);
    expect(e.message).toMatch(/backslash at character 14 before "q" is not an escape/);
    expect(fault('"\\u0041"').message).toMatch(/character 2 before "u"/);
    expect(fault('"ab\\"').message).toMatch(/no closing quote/);
    expect(fault('"ab\\').message).toMatch(/backslash at character 4 ends the argument/);
  });

  test('a short or too large \\U+, a missing closing quote, text after it', () => {
    expect(fault('"x\\U+12"').message).toMatch(/\\U\+ at character 3 takes 4 to 6 hex digits/);
    expect(fault('"\\U+110000"').message).toMatch(/past the last code point/);
    expect(fault('"abc').message).toMatch(/opened at character 1 has no closing quote/);
    const after = fault('"ab"c"');
    expect(after.position).toBe(4);
    expect(after.message).toMatch(/closing quote at character 4 is not the end/);
  });

  test('property: quoteText then parseQuotedText gives back any string, lone surrogates and controls included', () => {
    fc.assert(fc.property(fc.oneof(fc.string({ unit: 'binary' }), codeUnits, nasty), (s) => {
      const q = quoteText(s);
      expect(isQuotedText(q)).toBe(true);
      expect(parseQuotedText(q)).toBe(s);
    }), { numRuns: 2000 });
  });

  test('property: a quoted text never holds a raw control character or an unescaped quote', () => {
    fc.assert(fc.property(nasty, (s) => {
      const inner = quoteText(s).slice(1, -1);
      expect(inner).not.toMatch(/[\u0000-\u001f\u007f-\u009f\u2028\u2029]/);
      expect(inner.replace(/\\[\\"]/g, '')).not.toContain('"');
    }));
  });

  test('property: parsing any quoted argument either reads or throws a TextSpecError with a place inside it', () => {
    fc.assert(fc.property(nasty, (s) => {
      const arg = `"${s}`;
      try {
        parseQuotedText(arg);
      } catch (e) {
        expect(e).toBeInstanceOf(TextSpecError);
        const at = (e as TextSpecError).position;
        expect(at >= 1 && at <= Array.from(arg).length).toBe(true);
      }
    }));
  });
});

describe('parseInputSpec: texts beside glyphs', () => {
  test('FONT:"TEXT" is a text; the first .ttf:" splits the font from it', () => {
    expect(parseInputSpec('Tinos.ttf:"Hello"')).toEqual({ kind: 'text', file: resolve('Tinos.ttf'), quoted: '"Hello"', text: 'Hello' });
    expect(parseInputSpec('dir.ttf/Courier.woff2:"a.ttf:\\"b\\""', '/base')).toEqual({ kind: 'text', file: '/base/dir.ttf/Courier.woff2', quoted: '"a.ttf:\\"b\\""', text: 'a.ttf:"b"' });
    expect(parseInputSpec('Tinos.ttf:""')).toMatchObject({ kind: 'text', text: '' });
  });

  test('every single-glyph form keeps its meaning: FONT:G, FONT:U+0047, FONT:glyphname, FONT:" (the quote\'s glyph)', () => {
    expect(parseInputSpec('Tinos.ttf:G')).toEqual({ kind: 'glyph', file: resolve('Tinos.ttf'), glyph: 'G' });
    expect(parseInputSpec('Tinos.ttf:U+0047')).toMatchObject({ kind: 'glyph', glyph: 'U+0047' });
    expect(parseInputSpec('Tinos.woff2:quotedbl')).toMatchObject({ kind: 'glyph', glyph: 'quotedbl' });
    expect(parseInputSpec('Tinos.otf:"')).toMatchObject({ kind: 'glyph', glyph: '"' });
    expect(parseInputSpec('a.svg#x')).toMatchObject({ kind: 'svg', id: 'x' });
  });

  test('a text that does not read is a UsageError naming the argument and the character', () => {
    let err: unknown;
    try {
      parseInputSpec('Tinos.ttf:"a\\xb"');
    } catch (e) {
      err = e;
    }
    expect(err).toBeInstanceOf(UsageError);
    // T i n o s . t t f : " a \  → the backslash is character 13 of the argument.
    expect((err as Error).message).toBe('Tinos.ttf:"a\\xb": the backslash at character 13 before "x" is not an escape: inside the quotes, \\" is a quote, \\\\ a backslash and \\U+ with 4 to 6 hex digits a code point');
  });
});

describe('the Vite plugin\'s specifiers: texts survive the canonical id (a dev server\'s URL)', () => {
  test('splitInput splits a text as the CLI does', () => {
    expect(splitInput('./Courier.woff:"Hello"')).toEqual({ file: './Courier.woff', pick: ':"Hello"' });
    expect(splitInput('./Courier.woff:"x.ttf:y"')).toEqual({ file: './Courier.woff', pick: ':"x.ttf:y"' });
    expect(splitInput('./Courier.woff:a')).toEqual({ file: './Courier.woff', pick: ':a' });
  });

  test('before the "?" a text is percent-decoded once, as the query\'s values are', () => {
    const s = parseMorphSpecifier('./a.woff:"Why%3F 50%25"?to=./b.ttf:"A%26B%23"&morph');
    expect(s.from).toEqual({ file: './a.woff', pick: ':"Why? 50%"' });
    expect(s.to).toEqual({ file: './b.ttf', pick: ':"A&B#"' });
  });

  test('property: any text, quoted, comes back from the canonical id exactly', () => {
    fc.assert(fc.property(fc.oneof(fc.string({ unit: 'binary' }), codeUnits, nasty, fc.string({ unit: fc.constantFrom('?', '&', '#', '%', '=', '+', ' ', '"', '/', '%2') })), (s) => {
      const pick = `:${quoteText(s)}`;
      const id = canonicalId('/p/a.woff', pick, '/p/b.ttf', pick, [['align', 'center']]);
      const back = parseMorphSpecifier(id);
      expect(back.canonical).toBe(true);
      for (const p of [back.from, back.to]) expect(parseQuotedText(p.pick.slice(1))).toBe(s);
      expect(back.options).toEqual([['align', 'center']]);
    }), { numRuns: 1000 });
  });
});
