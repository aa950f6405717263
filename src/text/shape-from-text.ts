// Text as input (docs/design.md §11.7): a string laid out in a font as a reader would see it,
// letter by letter, each letter's outline read exactly as a single glyph is read
// (src/cli/input/read-glyph.ts, overlaps united by src/overlap), placed by the font's advance
// widths and kerning.
//
// Layout: glyph positions come from fontkit's OpenType layout (GPOS: pair kerning of every lookup
// of the "kern" feature, extension lookups included, and mark positioning within a letter), or
// the `kern` table where a font has no GPOS. No glyph is substituted (no ligature, no contextual
// alternate): each letter is drawn by its own code points' glyphs, so that letters can blend one
// by one. Left to right, one line. Given a parsed opentype.js Font instead of bytes, positions are
// opentype.js's own advance widths and `getKerningValue`, whose GPOS reader skips extension
// lookups (the kerning of Work Sans and Inter): pass the font's bytes for the full layout.

import * as fontkit from 'fontkit';
import type { Font } from 'opentype.js';
import { InputError } from '../cli/cli-error.js';
import { parseSfntFont, readGlyph, sfntOf } from '../cli/input/sfnt-font.js';
import { transformContours } from '../cli/input/parse-transform.js';
import { uniteShape } from '../cli/input/unite-input.js';
import { buildShape } from '../shape/build-shape.js';
import type { CubicContour, Shape } from '../shape/types.js';
import { shapeFromPathData } from '../svg/shape-from-path-data.js';
import { graphemes } from './graphemes.js';
import { TextError } from './text-error.js';

/**
 * The most letters (grapheme clusters, spaces included) one text may have: a word or a short line.
 * A blend document holds at most 2,000 contours and 120,000 numbers, and a letter pair's takes
 * about 1,000 to 3,000 numbers.
 */
export const MAX_TEXT_LETTERS = 64;

/** How a text is laid out. */
export interface TextLayoutOptions {
  /** The font size: the em in the document's units (default 1000, the frame of single glyphs: y down, baseline at 0.8 em). */
  readonly size?: number;
  /** Apply the font's kerning (default true). */
  readonly kerning?: boolean;
  /** How messages name the font (default: its full name from the font's name table). */
  readonly name?: string;
}

/** One letter of a laid-out text. */
export interface TextLetter {
  /** The letter: one grapheme cluster, NFC-normalised. */
  readonly text: string;
  /** Its outline with the pen at x = 0 on the baseline (y down, baseline at 0.8 × size), or null when it draws nothing (a space). */
  readonly shape: Shape | null;
  /** Where the pen stands when this letter is drawn, along the baseline. */
  readonly x: number;
  /** How far the pen moves after it, kerning with the next letter included. */
  readonly advance: number;
  /** Identity of what it draws (the font, the size, its glyphs and their offsets): equal keys draw equal outlines. */
  readonly key: string;
}

/** A text laid out in a font: a Shape of all its letters (what `blend()` takes), and its letters one by one (what `blendText` takes). */
export interface TextShape extends Shape {
  /** The text as given, NFC-normalised. */
  readonly text: string;
  readonly letters: readonly TextLetter[];
  /** The pen's travel over the whole text: its width as set. */
  readonly width: number;
  readonly size: number;
  /** How messages name the font. */
  readonly font: string;
  /** Observations, each a full sentence: letters whose contours still cross after their overlaps were removed. */
  readonly warnings: readonly string[];
}

/** A font read for layout: opentype.js for the outlines, fontkit (where there are bytes) for the positions. */
interface TextFont {
  readonly ot: Font;
  readonly fk: fontkit.Font | null;
  readonly id: number;
}

const byBytes = new WeakMap<object, TextFont>();
const byFont = new WeakMap<Font, TextFont>();
let fontIds = 0;

/**
 * A font parsed by opentype.js (`opentype.parse`), typed by what tells it apart here: the
 * package's declarations do not depend on opentype.js's.
 */
export interface OpentypeFont {
  readonly unitsPerEm: number;
  charToGlyph(char: string): unknown;
}

/** What the font argument may be: a font file's bytes, or a font opentype.js parsed. */
export type FontInput = OpentypeFont | Uint8Array | ArrayBuffer;

/**
 * Lays out `text` in `font`: each letter (grapheme cluster) drawn by the glyphs of its code
 * points, placed by the font's advance widths and kerning, starting at x = 0 on the baseline.
 *
 * @param font the font's bytes (.ttf, .otf, .woff, .woff2), or a font parsed by opentype.js
 * @param text one line of text: at most MAX_TEXT_LETTERS letters, not only white space
 * @throws TextError `text-empty`, `text-too-long`, `text-no-glyph` (naming the font, the
 *   character and its letter), `font-parse` (a font that cannot be read, a damaged glyph) or
 *   `bad-option`
 */
export function shapeFromText(font: FontInput, text: string, options: TextLayoutOptions = {}): TextShape {
  if (typeof text !== 'string') throw new TextError('bad-option', `text: expected a string, got ${typeof text}`);
  const size = options.size ?? 1000;
  if (typeof size !== 'number' || !(size > 0 && size <= 1e6)) throw new TextError('bad-option', `option "size": expected a number in (0, 1e6], got ${String(size)}`);
  const kerning = options.kerning ?? true;
  if (typeof kerning !== 'boolean') throw new TextError('bad-option', `option "kerning": expected true or false, got ${String(kerning)}`);
  const f = textFont(font, options.name);
  const name = options.name ?? fontName(f.ot);
  const letters = graphemes(text);
  const shown = JSON.stringify(text.length > 40 ? `${text.slice(0, 40)}…` : text);
  if (letters.length === 0) throw new TextError('text-empty', `${name}: the text is empty`);
  if (letters.length > MAX_TEXT_LETTERS) throw new TextError('text-too-long', `${name}: the text ${shown} has ${letters.length} letters, more than the limit of ${MAX_TEXT_LETTERS}`);
  const s = size / 1000;
  const em = 1000 / f.ot.unitsPerEm;

  // Every code point's glyph, checked first: a missing one is named with its letter.
  const codes: number[] = [];
  const letterOf: number[] = [];
  letters.forEach((l, i) => {
    for (const ch of l) {
      const cp = ch.codePointAt(0)!;
      const hex = `U+${cp.toString(16).toUpperCase().padStart(4, '0')}`;
      if (cp < 0x20 || (cp >= 0x7f && cp < 0xa0) || cp === 0x2028 || cp === 0x2029) {
        throw new TextError('text-no-glyph', `${name}: letter ${i + 1} of ${shown} is the control character ${hex}: text is one line of printable characters`, i);
      }
      if (!f.ot.hasChar(ch) || (f.ot.charToGlyph(ch)?.index ?? 0) === 0) {
        throw new TextError('text-no-glyph', `${name}: the font has no glyph for ${hex} "${ch}" (letter ${i + 1} of ${shown})`, i);
      }
      codes.push(cp);
      letterOf.push(i);
    }
  });
  const pen = positions(f, codes, kerning);

  const warnings: string[] = [];
  const out: TextLetter[] = [];
  const all: CubicContour[] = [];
  for (let i = 0, k = 0; i < letters.length; i++) {
    const first = k;
    const contours: CubicContour[] = [];
    const parts: string[] = [];
    for (; k < codes.length && letterOf[k] === i; k++) {
      const hex = `U+${codes[k].toString(16).toUpperCase().padStart(4, '0')}`;
      // The glyph's offset from the letter's pen (a mark's attachment), in the 1000-unit em.
      const dx = (pen.x[k] - pen.x[first] + pen.dx[k]) * em;
      const dy = -pen.dy[k] * em;
      parts.push(`${hex}@${dx},${dy}`);
      let d: string;
      try {
        d = readGlyph(f.ot, hex, name).d;
      } catch (e) {
        if (e instanceof InputError && e.code === 'font-empty-glyph') continue; // a space draws nothing
        throw asTextError(e, i);
      }
      const glyph = shapeFromPathData(d, 'nonzero');
      contours.push(...transformContours(glyph.contours, [s, 0, 0, s, dx * s, dy * s]));
    }
    const x = pen.x[first] * em * s;
    const advance = (pen.x[k] - pen.x[first]) * em * s;
    let shape: Shape | null = null;
    if (contours.length > 0) {
      const united = uniteShape(buildShape(contours, 'nonzero'), `${name}: letter ${i + 1} "${letters[i]}"`, `units of a ${size}-unit em, y down`);
      shape = united.shape;
      warnings.push(...united.warnings);
      all.push(...transformContours(shape.contours, [1, 0, 0, 1, x, 0]));
    }
    out.push({ text: letters[i], shape, x, advance, key: `${f.id}|${size}|${parts.join(' ')}` });
  }
  if (all.length === 0) throw new TextError('text-empty', `${name}: the text ${shown} draws nothing (only white space)`);
  const shape = buildShape(all, 'nonzero');
  return { ...shape, text: letters.join(''), letters: out, width: pen.x[codes.length] * em * s, size, font: name, warnings };
}

/**
 * Pen positions in font units: x[k] where glyph k is drawn (x[n] the end), and each glyph's own
 * offset from its pen (marks), by fontkit's GPOS layout of the glyphs as they are (features that
 * substitute glyphs turned off), else opentype.js's advances and kerning.
 */
function positions(f: TextFont, codes: readonly number[], kerning: boolean): { x: number[]; dx: number[]; dy: number[] } {
  const n = codes.length;
  const x = new Array<number>(n + 1).fill(0);
  const dx = new Array<number>(n).fill(0);
  const dy = new Array<number>(n).fill(0);
  if (f.fk) {
    const fk = f.fk;
    const glyphs = codes.map((cp) => fk.glyphForCodePoint(cp));
    const features: Record<string, boolean> = { ...NO_SUBSTITUTION, kern: kerning };
    // fontkit lays out a glyph array as well as a string (its type declares only the string).
    const run = (fk.layout as unknown as (g: unknown[], f: Record<string, boolean>) => fontkit.GlyphRun)(glyphs, features);
    if (run.glyphs.length === n) {
      for (let k = 0; k < n; k++) {
        const p = run.positions[k];
        x[k + 1] = x[k] + p.xAdvance;
        dx[k] = p.xOffset;
        dy[k] = p.yOffset;
      }
      return { x, dx, dy };
    }
  }
  const glyphs = codes.map((cp) => f.ot.charToGlyph(String.fromCodePoint(cp))!);
  for (let k = 0; k < n; k++) {
    const kern = kerning && k + 1 < n ? f.ot.getKerningValue(glyphs[k], glyphs[k + 1]) : 0;
    x[k + 1] = x[k] + (glyphs[k].advanceWidth ?? 0) + kern;
  }
  return { x, dx, dy };
}

/** The layout features that replace glyphs (ligatures, contextual and localised forms, composition). */
const NO_SUBSTITUTION: Record<string, boolean> = {
  liga: false, clig: false, dlig: false, hlig: false, rlig: false, calt: false, ccmp: false, locl: false, rclt: false,
};

function textFont(font: FontInput, name: string | undefined): TextFont {
  if (font instanceof Uint8Array || font instanceof ArrayBuffer) {
    const known = byBytes.get(font);
    if (known) return known;
    const bytes = font instanceof Uint8Array ? font : new Uint8Array(font);
    const label = name ?? 'font';
    let sfnt = bytes;
    if (isWrapped(bytes)) {
      if (!unwrap) throw new TextError('font-parse', `${label}: a WOFF or WOFF2 font is unwrapped in Node only (shapeblend/text there): in a browser, give the font's TrueType or OpenType bytes, or a font parsed by opentype.js`);
      try {
        sfnt = unwrap(bytes);
      } catch (e) {
        throw new TextError('font-parse', `${label}: cannot read the font: ${e instanceof Error ? e.message : String(e)}`, null, { cause: e });
      }
    }
    let ot: Font;
    try {
      ot = parseSfntFont(sfnt, label);
    } catch (e) {
      throw asTextError(e, null);
    }
    // fontkit reads the same sfnt opentype.js read (a WOFF or WOFF2 unwrapped by the checked decoders).
    let fk: fontkit.Font | null = null;
    try {
      const made = fontkit.create(sfntOf(ot) ?? sfnt);
      fk = made && 'layout' in made ? made : null;
    } catch {
      fk = null; // opentype.js's own advances and kerning then
    }
    const f = { ot, fk, id: ++fontIds };
    byBytes.set(font, f);
    return f;
  }
  if (font === null || typeof font !== 'object' || typeof (font as Font).charToGlyph !== 'function' || typeof (font as Font).unitsPerEm !== 'number') {
    throw new TextError('bad-option', `font: expected a font's bytes (Uint8Array or ArrayBuffer) or an opentype.js Font, got ${font === null ? 'null' : typeof font}`);
  }
  const ot = font as unknown as Font;
  const known = byFont.get(ot);
  if (known) return known;
  const f = { ot, fk: null, id: ++fontIds };
  byFont.set(ot, f);
  return f;
}

/** Unwraps a WOFF or WOFF2 to its sfnt: set in Node by shapeblend/text's Node entry (src/text/node.ts). */
let unwrap: ((bytes: Uint8Array) => Uint8Array) | null = null;

/** Sets how WOFF and WOFF2 bytes are unwrapped (the Node entry passes its checked decoders). */
export function useFontUnwrap(f: (bytes: Uint8Array) => Uint8Array): void {
  unwrap = f;
}

/** A WOFF ("wOFF") or WOFF2 ("wOF2") file, by its signature. */
function isWrapped(b: Uint8Array): boolean {
  return b.length >= 4 && b[0] === 0x77 && b[1] === 0x4f && b[2] === 0x46 && (b[3] === 0x46 || b[3] === 0x32);
}

function fontName(f: Font): string {
  const names = f.names as unknown as Record<string, Record<string, string> | undefined>;
  return names.fullName?.en ?? names.fontFamily?.en ?? 'font';
}

function asTextError(e: unknown, letter: number | null): unknown {
  if (e instanceof InputError) {
    const code = e.code === 'font-no-glyph' ? 'text-no-glyph' : 'font-parse';
    return new TextError(code, e.message, letter, { cause: e });
  }
  return e;
}
