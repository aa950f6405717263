// A font file's glyphs as SVG path data: a .woff or .woff2 is first unwrapped to the sfnt it holds
// (WOFF with Node's zlib: opentype.js's inflater can loop on a damaged stream; WOFF2 with Google's
// decoder), so every format gives the same outlines; the sfnt is then read by sfnt-font.ts, which
// checks what opentype.js would trust blindly. Node only (the decoders); sfnt-font.ts is not.

// The WOFF2 decoder first: its WebAssembly compiles while opentype.js loads.
import { isWoff2, woff2ToSfnt } from './woff2-to-sfnt.js';
import type { Font } from 'opentype.js';
import { InputError } from '../cli-error.js';
import { isWoff, woffToSfnt } from './woff-to-sfnt.js';
import { parseSfntFont } from './sfnt-font.js';

export { readGlyph, sfntOf, CMAP_CODE_LIMIT, GLYPH_POINT_LIMIT, type GlyphOutline } from './sfnt-font.js';

const fonts = new Map<string, Font>();

/**
 * The sfnt inside a font file: a WOFF or WOFF2 unwrapped (their headers' sizes checked first:
 * see woff-to-sfnt, woff2-to-sfnt), anything else as it is.
 * @throws Error naming what is wrong
 */
export function unwrapFont(bytes: Uint8Array): Uint8Array {
  return isWoff2(bytes) ? woff2ToSfnt(bytes) : isWoff(bytes) ? woffToSfnt(bytes) : bytes;
}

/**
 * Parses a font file's content (cached by `cacheKey`): TrueType or OpenType (.ttf, .otf), WOFF
 * or WOFF2 (unwrapped by `unwrapFont`).
 * @throws InputError `font-parse` naming the file and what is wrong
 */
export function parseFont(bytes: Uint8Array, file: string, cacheKey?: string): Font {
  const cached = cacheKey !== undefined ? fonts.get(cacheKey) : undefined;
  if (cached) return cached;
  let sfnt: Uint8Array;
  try {
    sfnt = unwrapFont(bytes);
  } catch (e) {
    const msg = e instanceof Error ? e.message : String(e);
    throw new InputError('font-parse', `${file}: cannot read the font: ${msg}`, { cause: e });
  }
  const font = parseSfntFont(sfnt, file);
  if (cacheKey !== undefined) fonts.set(cacheKey, font);
  return font;
}
