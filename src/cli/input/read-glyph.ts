// A font glyph as SVG path data, via opentype.js, in the frame of test/fixtures/glyphs. A .woff or
// .woff2 is first unwrapped to the sfnt it holds, so every format gives the same outlines.
// Reference: opentype.js 2.0.0 (Glyph.getPath); scripts/extract-glyphs.mjs (the same frame and the
// Z that getPath drops).

// The WOFF2 decoder first: its WebAssembly compiles while opentype.js loads.
import { isWoff2, woff2ToSfnt } from './woff2-to-sfnt.js';
import opentype, { type Font, type Glyph, type PathCommand } from 'opentype.js'; // CJS/UMD: default import only (docs/design.md §10.6)
import { InputError } from '../cli-error.js';
import { isWoff, woffToSfnt } from './woff-to-sfnt.js';

/** The frame: y down, 1 em = 1000 units, baseline at y = 800, pen origin at x = 0. */
const EM = 1000;
const BASELINE = 800;

/** A glyph read from a font. */
export interface GlyphOutline {
  /** SVG path data, commands as the font has them (M L Q C Z), full precision. */
  readonly d: string;
  readonly name: string | null;
  /** Code point of the glyph, if it was asked for by character. */
  readonly codePoint: number | null;
  /** Advance width in the frame's units. */
  readonly advance: number;
  /** Units per em of the font. */
  readonly unitsPerEm: number;
}

const fonts = new Map<string, Font>();

/**
 * Parses a font file's content (cached by `cacheKey`): TrueType or OpenType (.ttf, .otf), WOFF
 * (unwrapped with Node's zlib: opentype.js's inflater can loop on a damaged stream) or WOFF2
 * (decompressed by Google's woff2 decoder, after its header's sizes are checked: see woff2-to-sfnt).
 * @throws InputError `font-parse` naming the file and what is wrong
 */
export function parseFont(bytes: Uint8Array, file: string, cacheKey?: string): Font {
  const cached = cacheKey !== undefined ? fonts.get(cacheKey) : undefined;
  if (cached) return cached;
  let font: Font;
  try {
    const sfnt = isWoff2(bytes) ? woff2ToSfnt(bytes) : isWoff(bytes) ? woffToSfnt(bytes) : bytes;
    font = opentype.parse(sfnt.buffer.slice(sfnt.byteOffset, sfnt.byteOffset + sfnt.byteLength) as ArrayBuffer);
  } catch (e) {
    const msg = e instanceof Error ? e.message : String(e);
    throw new InputError('font-parse', `${file}: cannot read the font: ${msg}`, { cause: e });
  }
  if (cacheKey !== undefined) fonts.set(cacheKey, font);
  return font;
}

/**
 * Finds a glyph and returns its outline as path data in the frame y down, 1 em = 1000 units,
 * baseline at y = 800, pen origin x = 0: (x, y)_font ↦ (x·s, 800 − y·s), s = 1000 / unitsPerEm —
 * the frame of `glyph.getPath(0, 800, 1000)`, computed the same way so the numbers are identical,
 * but keeping the `Z` commands that opentype.js 2.0.0's getPath drops (it writes them only when
 * a stroke is set, which would leave every contour open).
 *
 * @param font a parsed font
 * @param spec `G` (one character), `U+0047` (a code point in hex) or a glyph name (`A.alt`)
 * @param file the font's name, for messages
 * @throws InputError `font-no-glyph` (the font lacks it), `font-empty-glyph` (no outline, e.g. a
 *   space) or `font-parse` (the glyph's outline data is damaged)
 */
export function readGlyph(font: Font, spec: string, file: string): GlyphOutline {
  let glyph: Glyph | null | undefined;
  let codePoint: number | null = null;
  const u = /^[uU]\+([0-9a-fA-F]{1,6})$/.exec(spec);
  const chars = Array.from(spec);
  if (u) codePoint = parseInt(u[1], 16);
  else if (chars.length === 1) codePoint = chars[0].codePointAt(0)!;
  const label = codePoint !== null ? `U+${codePoint.toString(16).toUpperCase().padStart(4, '0')}${u ? '' : ` "${spec}"`}` : `glyph name "${spec}"`;
  if (codePoint !== null) {
    if (codePoint > 0x10ffff) throw new InputError('font-no-glyph', `${file}: ${spec} is not a Unicode code point`);
    const ch = String.fromCodePoint(codePoint);
    glyph = font.hasChar(ch) ? font.charToGlyph(ch) : null;
  } else {
    try {
      glyph = font.nameToGlyph(spec);
    } catch {
      glyph = null;
    }
  }
  if (!glyph || glyph.index === 0) {
    const hint = codePoint === null ? ' (a glyph is one character, U+XXXX, or a glyph name the font has)' : '';
    throw new InputError('font-no-glyph', `${file}: the font has no glyph for ${label}${hint}`);
  }
  let d: string;
  try {
    // opentype.js parses a glyph's outline on first use: a damaged font fails here.
    const s = (1 / (glyph.path.unitsPerEm || 1e3)) * EM;
    d = pathData(glyph.path.commands, s);
  } catch (e) {
    throw new InputError('font-parse', `${file}: glyph ${label}: the font's outline data is damaged (${(e as Error)?.message ?? String(e)})`, { cause: e });
  }
  if (d === '') throw new InputError('font-empty-glyph', `${file}: glyph ${label} (${glyph.name ?? `#${glyph.index}`}) has no outline`);
  return { d, name: glyph.name ?? null, codePoint, advance: (glyph.advanceWidth ?? 0) * (EM / font.unitsPerEm), unitsPerEm: font.unitsPerEm };
}

/** Shortest round-trip decimal, −0 written 0 (as scripts/extract-glyphs.mjs writes them). */
function num(v: number | undefined): string {
  if (v === undefined || !Number.isFinite(v)) throw new Error(`non-finite glyph coordinate ${String(v)}`);
  return Object.is(v, -0) ? '0' : String(v);
}

function pathData(commands: readonly PathCommand[], s: number): string {
  const X = (v: number | undefined) => 0 + v! * s;
  const Y = (v: number | undefined) => BASELINE + -v! * s;
  const parts: string[] = [];
  for (const c of commands) {
    switch (c.type) {
      case 'M': case 'L': parts.push(`${c.type}${num(X(c.x))} ${num(Y(c.y))}`); break;
      case 'Q': parts.push(`Q${num(X(c.x1))} ${num(Y(c.y1))} ${num(X(c.x))} ${num(Y(c.y))}`); break;
      case 'C': parts.push(`C${num(X(c.x1))} ${num(Y(c.y1))} ${num(X(c.x2))} ${num(Y(c.y2))} ${num(X(c.x))} ${num(Y(c.y))}`); break;
      case 'Z': parts.push('Z'); break;
      default: throw new Error(`unknown glyph path command ${String((c as PathCommand).type)}`);
    }
  }
  return parts.join('');
}
