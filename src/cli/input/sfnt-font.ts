// A font's glyphs as SVG path data, via opentype.js, in the frame of test/fixtures/glyphs, from the
// sfnt (TrueType or OpenType data; read-glyph.ts unwraps WOFF and WOFF2 to it in Node). No Node
// module is imported here, so browsers can read fonts with it too (shapeblend/text).
// Before opentype.js sees an sfnt, what it would trust blindly is checked: every table inside the
// file, and the character ranges of the cmap, which opentype.js walks code by code without
// reading data (one 28-byte format-12 group claiming 0…0xFFFFFFFF is four billion steps). Before a
// glyph's outline is built, its composite components are counted: each level of components
// copies the points of the one below, so forty small glyphs nested two by two make 2^40 points.
// Reference: opentype.js 2.0.0 (Glyph.getPath); scripts/extract-glyphs.mjs (the same frame and the
// Z that getPath drops).

import opentype, { type Font, type Glyph, type PathCommand } from 'opentype.js'; // CJS/UMD: default import only (docs/design.md §10.6)
import { InputError } from '../cli-error.js';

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


/** The sfnt each parsed font was read from (its glyphs' components are counted in it). */
const sfnts = new WeakMap<Font, Uint8Array>();

/** The sfnt a font parsed by `parseSfntFont` was read from, or undefined. */
export function sfntOf(font: Font): Uint8Array | undefined {
  return sfnts.get(font);
}

/**
 * Parses an sfnt (TrueType or OpenType data), after checking what opentype.js would trust (see
 * checkSfnt).
 * @throws InputError `font-parse` naming the file and what is wrong
 */
export function parseSfntFont(sfnt: Uint8Array, file: string): Font {
  let font: Font;
  try {
    checkSfnt(sfnt);
    font = opentype.parse(sfnt.buffer.slice(sfnt.byteOffset, sfnt.byteOffset + sfnt.byteLength) as ArrayBuffer);
  } catch (e) {
    const msg = e instanceof Error ? e.message : String(e);
    throw new InputError('font-parse', `${file}: cannot read the font: ${msg}`, { cause: e });
  }
  sfnts.set(font, sfnt);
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
  const sfnt = sfnts.get(font);
  const points = sfnt ? compositePoints(sfnt, glyph.index) : 0;
  if (points > GLYPH_POINT_LIMIT) {
    // The count stops soon after the limit: say that it is past it, not how far.
    throw new InputError('font-parse', `${file}: glyph ${label}: its composite components make more outline points than the limit of ${GLYPH_POINT_LIMIT}`);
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

/**
 * The most character codes one cmap subtable may map, counted over its ranges: every Unicode
 * code point (0…0x10FFFF) once. A well-formed subtable's ranges do not overlap and end at
 * 0x10FFFF, so no real font comes near it; opentype.js spends one step per code.
 */
export const CMAP_CODE_LIMIT = 0x110000;

/**
 * The most outline points one glyph may have once its composite components are resolved. The
 * largest glyphs of CJK and icon fonts have a few thousand; blend() takes 10,000 cubic segments.
 */
export const GLYPH_POINT_LIMIT = 100_000;

/** The sfnt's tables, each inside the data: tag → [offset, length]. */
function sfntTables(v: DataView): Map<string, [number, number]> {
  const tables = new Map<string, [number, number]>();
  const numTables = v.getUint16(4);
  if (12 + 16 * numTables > v.byteLength) throw new Error(`the table directory (${numTables} tables) does not fit in the file`);
  for (let i = 0; i < numTables; i++) {
    const e = 12 + 16 * i;
    const name = String.fromCharCode(v.getUint8(e), v.getUint8(e + 1), v.getUint8(e + 2), v.getUint8(e + 3));
    const offset = v.getUint32(e + 8), length = v.getUint32(e + 12);
    if (offset + length > v.byteLength) throw new Error(`table "${name}" (${length} bytes at ${offset}) lies outside the file (${v.byteLength} bytes)`);
    tables.set(name, [offset, length]);
  }
  return tables;
}

/**
 * Checks what opentype.js would trust: the table directory, and the code ranges of every cmap
 * subtable of format 4 (segments) or 12/13 (groups), at most CMAP_CODE_LIMIT codes each.
 * @throws Error naming the table and what is wrong
 */
function checkSfnt(b: Uint8Array): void {
  const v = new DataView(b.buffer, b.byteOffset, b.byteLength);
  const signature = b.length >= 4 ? v.getUint32(0) : 0;
  if (signature === 0x74746366) throw new Error('a font collection (ttcf: .ttc, .otc) is not supported: give one of its fonts as a .ttf or .otf');
  // 0x00010000, "true", "typ1", "OTTO": the sfnts opentype.js reads; it names anything else itself.
  if (![0x00010000, 0x74727565, 0x74797031, 0x4f54544f].includes(signature) || b.length < 12) return;
  const tables = sfntTables(v);
  const cmap = tables.get('cmap');
  if (!cmap || cmap[1] < 4) return; // opentype.js says what is missing
  const [at, length] = cmap;
  const end = at + length;
  const u16 = (p: number) => (p + 2 <= end ? v.getUint16(p) : 0);
  const u32 = (p: number) => (p + 4 <= end ? v.getUint32(p) : 0);
  const count = u16(at + 2);
  for (let i = 0; i < count && at + 4 + 8 * i + 8 <= end; i++) {
    const sub = at + u32(at + 4 + 8 * i + 4);
    const format = u16(sub);
    let codes = 0;
    if (format === 4) {
      const segments = u16(sub + 6) >> 1;
      for (let k = 0; k < segments; k++) {
        const last = u16(sub + 14 + 2 * k), first = u16(sub + 16 + 2 * segments + 2 * k);
        if (last >= first) codes += last - first + 1;
      }
    } else if (format === 12 || format === 13) {
      // Only the groups inside the table: opentype.js stops with an error at the first one past it.
      const groups = Math.min(u32(sub + 12), Math.floor(Math.max(0, end - sub - 16) / 12));
      for (let k = 0; k < groups && codes <= CMAP_CODE_LIMIT; k++) {
        const first = u32(sub + 16 + 12 * k), last = u32(sub + 20 + 12 * k);
        if (last >= first) codes += last - first + 1;
      }
    } else continue;
    if (codes > CMAP_CODE_LIMIT) {
      throw new Error(`cmap subtable ${i} (format ${format}) maps ${codes > 0xffffffff ? 'more than 2^32' : codes} character codes, more than the limit of ${CMAP_CODE_LIMIT} (every Unicode code point once)`);
    }
  }
}

/**
 * The outline points of glyph `index` of a TrueType sfnt with its composite components resolved
 * as opentype.js resolves them (a component already being resolved is skipped), counted from the
 * glyf and loca tables without building anything; the count stops growing past
 * GLYPH_POINT_LIMIT. 0 for a font without glyf (CFF outlines have no components) or a glyph the
 * tables do not describe (building its outline then says what is wrong).
 * Reference: Microsoft OpenType 1.9, "glyf" (simple and composite glyph descriptions), "loca", "head".
 */
function compositePoints(sfnt: Uint8Array, index: number): number {
  const v = new DataView(sfnt.buffer, sfnt.byteOffset, sfnt.byteLength);
  let tables: Map<string, [number, number]>;
  try {
    tables = sfntTables(v);
  } catch {
    return 0;
  }
  const glyf = tables.get('glyf'), loca = tables.get('loca'), head = tables.get('head'), maxp = tables.get('maxp');
  if (!glyf || !loca || !head || !maxp || head[1] < 54 || maxp[1] < 6) return 0;
  const long = v.getInt16(head[0] + 50) !== 0;
  const numGlyphs = v.getUint16(maxp[0] + 4);
  if (loca[1] < (numGlyphs + 1) * (long ? 4 : 2)) return 0;
  const offsetOf = (i: number) => (long ? v.getUint32(loca[0] + 4 * i) : 2 * v.getUint16(loca[0] + 2 * i));
  const memo = new Map<number, number>();
  const resolving = new Set<number>();
  const count = (i: number): number => {
    const known = memo.get(i);
    if (known !== undefined) return known;
    if (i >= numGlyphs) return 0;
    let p = glyf[0] + offsetOf(i);
    const end = glyf[0] + offsetOf(i + 1);
    if (end > glyf[0] + glyf[1] || p + 10 > end) return 0; // empty or outside: no points
    const contours = v.getInt16(p);
    if (contours >= 0) return contours === 0 || p + 10 + 2 * contours > end ? 0 : v.getUint16(p + 10 + 2 * (contours - 1)) + 1;
    resolving.add(i);
    let n = 0;
    p += 10;
    for (let more = true; more && p + 4 <= end && n <= GLYPH_POINT_LIMIT;) {
      const flags = v.getUint16(p), component = v.getUint16(p + 2);
      p += 4 + (flags & 0x1 ? 4 : 2) + (flags & 0x8 ? 2 : flags & 0x40 ? 4 : flags & 0x80 ? 8 : 0);
      more = (flags & 0x20) !== 0;
      if (!resolving.has(component)) n += count(component);
    }
    resolving.delete(i);
    memo.set(i, n);
    return n;
  };
  try {
    return count(index);
  } catch {
    return 0; // components nested past the stack: opentype.js's own recursion fails the same way
  }
}
