// Two fuzz classes the first harness missed, as fast-check arbitraries, and the builders behind
// them (test/cli/font-bombs.test.ts and the hostile-input tests use the builders directly):
//
// - compression and amplification bombs in every font container the CLI reads: WOFF tables
//   that claim far more than they hold (or all point at one stream), WOFF2 headers claiming a
//   huge font, cmap ranges that opentype.js walks code by code, composite glyphs nested two by
//   two, tables past the end of the file, font collections, in TrueType, WOFF and WOFF2;
// - counts far past each limit, in the shapes that make the reader slow: one path of tens of
//   thousands of tiny, nested or identical subpaths, one subpath of tens of thousands of
//   segments, SVG files of tens of thousands of elements, tens of thousands of anchors, and
//   options and shapes whose getters or Proxy traps throw.
//
// Each case is built in milliseconds and must end, in the target, in a typed error that names
// the limit (or a result), never in minutes. Wiring (test/fuzz/targets.ts): fontBombs → fontCase,
// hostileCountSvgs → svgCase, hostileCountBlends → blendCase(from, to, options).
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { deflateSync } from 'node:zlib';
import fc from 'fast-check';
import { woffToSfnt } from '../../src/cli/input/woff-to-sfnt.js';

const require = createRequire(import.meta.url);

// ---------------------------------------------------------------------------------------------
// Font builders.

/** An sfnt (TrueType flavour) holding `tables` in the order given, each padded to 4 bytes. */
export function sfntOf(tables: ReadonlyArray<readonly [string, Uint8Array]>, flavor = 0x00010000): Uint8Array {
  const n = tables.length;
  let size = 12 + 16 * n;
  for (const [, d] of tables) size += (d.length + 3) & ~3;
  const out = new Uint8Array(size);
  const v = new DataView(out.buffer);
  v.setUint32(0, flavor);
  v.setUint16(4, n);
  let at = 12 + 16 * n;
  tables.forEach(([tag, d], i) => {
    const r = 12 + 16 * i;
    for (let k = 0; k < 4; k++) out[r + k] = tag.charCodeAt(k);
    v.setUint32(r + 8, at);
    v.setUint32(r + 12, d.length);
    out.set(d, at);
    at += (d.length + 3) & ~3;
  });
  return out;
}

/** The tables of an sfnt, in directory order (copies). */
export function tablesOf(sfnt: Uint8Array): Array<[string, Uint8Array]> {
  const v = new DataView(sfnt.buffer, sfnt.byteOffset, sfnt.byteLength);
  const out: Array<[string, Uint8Array]> = [];
  for (let i = 0; i < v.getUint16(4); i++) {
    const r = 12 + 16 * i;
    const tag = String.fromCharCode(sfnt[r], sfnt[r + 1], sfnt[r + 2], sfnt[r + 3]);
    out.push([tag, sfnt.slice(v.getUint32(r + 8), v.getUint32(r + 8) + v.getUint32(r + 12))]);
  }
  return out;
}

/** The sfnt wrapped as a WOFF 1.0 file, every table stored uncompressed. */
export function woffOf(sfnt: Uint8Array): Uint8Array {
  const tables = tablesOf(sfnt);
  const n = tables.length;
  let size = 44 + 20 * n;
  for (const [, d] of tables) size += (d.length + 3) & ~3;
  const out = new Uint8Array(size);
  const v = new DataView(out.buffer);
  v.setUint32(0, 0x774f4646); // "wOFF"
  v.setUint32(4, new DataView(sfnt.buffer, sfnt.byteOffset).getUint32(0));
  v.setUint32(8, size);
  v.setUint16(12, n);
  v.setUint32(16, sfnt.length);
  let at = 44 + 20 * n;
  tables.forEach(([tag, d], i) => {
    const e = 44 + 20 * i;
    for (let k = 0; k < 4; k++) out[e + k] = tag.charCodeAt(k);
    v.setUint32(e + 4, at);
    v.setUint32(e + 8, d.length);
    v.setUint32(e + 12, d.length);
    out.set(d, at);
    at += (d.length + 3) & ~3;
  });
  return out;
}

/**
 * The sfnt compressed as WOFF2 by Google's encoder (wawoff2), copied out of the encoder's heap.
 * Await each call before the next: the result views a heap that the next call reuses.
 */
export async function woff2Of(sfnt: Uint8Array): Promise<Uint8Array> {
  const compress = require('wawoff2/compress.js') as (b: Uint8Array) => Promise<Uint8Array>;
  return (await compress(sfnt)).slice();
}

/**
 * A WOFF 1.0 decompression bomb: `tables` table records that all point at one deflate stream of
 * `streamBytes` zeros, each claiming `claim` bytes decompressed (the file stays a few KB).
 */
export function woffBomb(o: { tables: number; claim: number; streamBytes: number }): Uint8Array {
  const stream = deflateSync(new Uint8Array(o.streamBytes), { level: 9 });
  const head = 44 + 20 * o.tables;
  const out = new Uint8Array(head + stream.length);
  const v = new DataView(out.buffer);
  v.setUint32(0, 0x774f4646);
  v.setUint32(4, 0x00010000);
  v.setUint32(8, out.length);
  v.setUint16(12, o.tables);
  v.setUint32(16, Math.min(0xffffffff, 12 + 16 * o.tables + o.tables * o.claim));
  for (let i = 0; i < o.tables; i++) {
    const e = 44 + 20 * i;
    const tag = `t${String(i).padStart(3, '0')}`;
    for (let k = 0; k < 4; k++) out[e + k] = tag.charCodeAt(k);
    v.setUint32(e + 4, head);
    v.setUint32(e + 8, stream.length);
    v.setUint32(e + 12, o.claim);
  }
  out.set(stream, head);
  return out;
}

/**
 * `base` with its cmap replaced by one hostile subtable: format 12, one group mapping
 * first…last; or format 4, `segments` segments each mapping 0…0xFFFF.
 */
export function cmapBombSfnt(base: Uint8Array, o: { format: 12; first: number; last: number } | { format: 4; segments: number }): Uint8Array {
  let sub: Uint8Array;
  if (o.format === 12) {
    sub = new Uint8Array(28);
    const v = new DataView(sub.buffer);
    v.setUint16(0, 12);
    v.setUint32(4, 28);
    v.setUint32(12, 1);
    v.setUint32(16, o.first);
    v.setUint32(20, o.last);
    v.setUint32(24, 1);
  } else {
    const n = o.segments;
    sub = new Uint8Array(16 + 8 * n);
    const v = new DataView(sub.buffer);
    v.setUint16(0, 4);
    v.setUint16(2, sub.length);
    v.setUint16(6, 2 * n);
    for (let k = 0; k < n; k++) {
      v.setUint16(14 + 2 * k, 0xffff); // endCode
      v.setUint16(16 + 2 * n + 2 * k, 0); // startCode
    }
  }
  const cmap = new Uint8Array(12 + sub.length);
  const v = new DataView(cmap.buffer);
  v.setUint16(2, 1);
  v.setUint16(4, 3);
  v.setUint16(6, o.format === 12 ? 10 : 1);
  v.setUint32(8, 12);
  cmap.set(sub, 12);
  return sfntOf(tablesOf(base).map(([tag, d]) => [tag, tag === 'cmap' ? cmap : d] as [string, Uint8Array]));
}

/**
 * A TrueType sfnt (`base`, with glyf, loca, head, maxp and a cmap mapping `top` and B) whose
 * glyph for `top` (A by default) is made of two copies of a glyph made of two copies of …
 * `depth` levels down to B's simple glyph: 2^depth copies of B. The level glyphs overwrite
 * other glyphs' records in place.
 */
export function compositeBombSfnt(base: Uint8Array, depth: number, top = 0x41): Uint8Array {
  const tables = tablesOf(base);
  const get = (tag: string) => tables.find(([t]) => t === tag)![1];
  const glyf = get('glyf'), loca = new DataView(get('loca').buffer), head = new DataView(get('head').buffer);
  const long = head.getInt16(50) !== 0;
  const numGlyphs = new DataView(get('maxp').buffer).getUint16(4);
  const at = (i: number) => (long ? loca.getUint32(4 * i) : 2 * loca.getUint16(2 * i));
  const [a, b] = [glyphIndexOf(base, top), glyphIndexOf(base, 0x42)];
  const levels = [b];
  for (let i = 1; i < numGlyphs && levels.length < depth; i++) if (i !== a && i !== b && at(i + 1) - at(i) >= 22) levels.push(i);
  levels.push(a);
  if (levels.length !== depth + 1) throw new Error(`the font has too few glyphs for ${depth} levels`);
  const g = new DataView(glyf.buffer);
  for (let k = 1; k <= depth; k++) {
    const p = at(levels[k]);
    glyf.fill(0, p, at(levels[k] + 1));
    g.setInt16(p, -1); // composite; the bounding box stays 0
    g.setUint16(p + 10, 0x20 | 0x02); // MORE_COMPONENTS | ARGS_ARE_XY_VALUES, byte offsets 0, 0
    g.setUint16(p + 12, levels[k - 1]);
    g.setUint16(p + 16, 0x02);
    g.setUint16(p + 18, levels[k - 1]);
  }
  return sfntOf(tables);
}

/** The glyph index of a code point in an sfnt's format-4 cmap subtable (platform 3, encoding 1). */
function glyphIndexOf(sfnt: Uint8Array, code: number): number {
  const cmap = tablesOf(sfnt).find(([t]) => t === 'cmap')![1];
  const v = new DataView(cmap.buffer);
  for (let i = 0; i < v.getUint16(2); i++) {
    if (v.getUint16(4 + 8 * i) !== 3 || v.getUint16(6 + 8 * i) !== 1) continue;
    const s = v.getUint32(8 + 8 * i);
    const n = v.getUint16(s + 6) >> 1;
    for (let k = 0; k < n; k++) {
      const end = v.getUint16(s + 14 + 2 * k), start = v.getUint16(s + 16 + 2 * n + 2 * k);
      if (code < start || code > end) continue;
      const delta = v.getInt16(s + 16 + 4 * n + 2 * k), ro = v.getUint16(s + 16 + 6 * n + 2 * k);
      if (ro === 0) return (code + delta) & 0xffff;
      const gi = v.getUint16(s + 16 + 6 * n + 2 * k + ro + 2 * (code - start));
      return gi === 0 ? 0 : (gi + delta) & 0xffff;
    }
  }
  throw new Error(`no glyph for U+${code.toString(16)}`);
}

// ---------------------------------------------------------------------------------------------
// Class 1: compression bombs in every font container (→ fontCase).

const tinosWoff = new Uint8Array(readFileSync(require.resolve('@fontsource/tinos/files/tinos-latin-400-normal.woff')));
const tinosWoff2 = new Uint8Array(readFileSync(require.resolve('@fontsource/tinos/files/tinos-latin-400-normal.woff2')));
const tinos = woffToSfnt(tinosWoff);

/**
 * WOFF2 needs an asynchronous encoder: the WOFF2 bombs are made once, when the module loads, one
 * after the other (the encoder's result views its heap, which its next call reuses).
 */
const woff2Bombs: Uint8Array[] = [];
for (const sfnt of [
  cmapBombSfnt(tinos, { format: 12, first: 0, last: 0xffffffff }),
  cmapBombSfnt(tinos, { format: 4, segments: 200 }),
  compositeBombSfnt(tinos, 30, 0x61),
]) woff2Bombs.push(await woff2Of(sfnt));

/** A WOFF2 whose header claims `size` bytes decompressed (2^32 − 1 at most). */
function woff2Claiming(size: number): Uint8Array {
  const b = tinosWoff2.slice();
  new DataView(b.buffer).setUint32(16, size);
  return b;
}

/** A TrueType, WOFF or WOFF2 container around the same hostile sfnt. */
const container = (sfnt: Uint8Array) => fc.constantFrom<(s: Uint8Array) => Uint8Array>((s) => s, woffOf).map((wrap) => wrap(sfnt));

/**
 * Compression and amplification bombs in TrueType, WOFF and WOFF2, each a few KB to a few
 * hundred: parseFont, or readGlyph of "a", must give a typed font-parse error at once (every one
 * claims more than a limit); fontCase reports that as 'typed' or (a glyph's error) 'result'.
 */
export const fontBombs: fc.Arbitrary<Uint8Array> = fc.oneof(
  // WOFF tables all pointing at one stream, claiming 31 MiB … 4 GiB together.
  fc.record({ tables: fc.integer({ min: 1, max: 64 }), claim: fc.integer({ min: 31 * 2 ** 20, max: 0xffffffff }), streamBytes: fc.integer({ min: 1, max: 2 ** 16 }) })
    .map((o) => woffBomb({ ...o, claim: Math.ceil(o.claim / o.tables) + 2 ** 20 })),
  // A WOFF table whose stream inflates past its claim.
  fc.record({ claim: fc.integer({ min: 1, max: 4096 }), extra: fc.integer({ min: 1, max: 2 ** 16 }) })
    .map((o) => woffBomb({ tables: 1, claim: o.claim, streamBytes: o.claim + o.extra })),
  // A WOFF2 header claiming more than the decoder's cap.
  fc.integer({ min: 30 * 2 ** 20 + 1, max: 0xffffffff }).map(woff2Claiming),
  // cmap ranges past every Unicode code point.
  fc.record({ first: fc.integer({ min: 0, max: 0xffff }), span: fc.integer({ min: 0x110001, max: 0xfffeffff }) })
    .chain((o) => container(cmapBombSfnt(tinos, { format: 12, first: o.first, last: o.first + o.span }))),
  fc.integer({ min: 18, max: 400 }).chain((n) => container(cmapBombSfnt(tinos, { format: 4, segments: n }))),
  // Composite glyphs nested two by two past the point limit (2^17 copies and more).
  // (The top glyph is "a", which fontCase reads.)
  fc.integer({ min: 17, max: 60 }).chain((depth) => container(compositeBombSfnt(tinos, depth, 0x61))),
  // The same bombs through WOFF2.
  fc.constantFrom(...woff2Bombs),
  // A table claiming bytes past the end of the file.
  fc.integer({ min: 1, max: 0x7fffffff }).map((extra) => {
    const b = tinos.slice();
    const v = new DataView(b.buffer);
    v.setUint32(12 + 12, Math.min(0xffffffff, b.length + extra));
    return b;
  }),
);

// ---------------------------------------------------------------------------------------------
// Class 2: counts far past each limit, in the shapes that make the reader slow.

/** Subpaths laid out as the slow cases lay them: a grid of tiny squares, nested squares or circles, one square repeated. */
export function manySubpaths(kind: 'grid' | 'nested' | 'circles' | 'same', n: number): string {
  const parts: string[] = [];
  for (let i = 0; i < n; i++) {
    if (kind === 'grid') parts.push(`M${(i % 400) * 3} ${Math.floor(i / 400) * 3}h1v1z`);
    else if (kind === 'nested') parts.push(`M${-i - 1} ${-i - 1}H${i + 1}V${i + 1}H${-i - 1}z`);
    else if (kind === 'circles') parts.push(`M${i + 1} 0A${i + 1} ${i + 1} 0 1 0 ${-i - 1} 0A${i + 1} ${i + 1} 0 1 0 ${i + 1} 0z`);
    else parts.push('M0 0h1v1z');
  }
  return parts.join('');
}

/** One subpath of `n` segments (a zigzag, so none is dropped as degenerate). */
export function manySegments(n: number, command: 'L' | 'C' | 'A' = 'L'): string {
  const parts = ['M0 0'];
  for (let i = 1; i <= n; i++) {
    const y = i % 2;
    parts.push(command === 'L' ? `L${i} ${y}` : command === 'C' ? `C${i - 0.7} ${y + 1} ${i - 0.3} ${-y} ${i} ${y}` : `A1 1 0 0 1 ${i} ${y}`);
  }
  return `${parts.join('')}Z`;
}

/** An SVG document of `n` elements of one kind, flat or each in its own group. */
export function manyElements(n: number, kind: 'path' | 'rect' | 'g-path' | 'circle'): string {
  const el = (i: number) => {
    const x = i % 1000, y = Math.floor(i / 1000);
    if (kind === 'rect') return `<rect x="${x}" y="${y}" width="0.5" height="0.5"/>`;
    if (kind === 'circle') return `<circle cx="${x}" cy="${y}" r="0.4"/>`;
    const p = `<path d="M${x} ${y}h.5v.5z"/>`;
    return kind === 'g-path' ? `<g>${p}</g>` : p;
  };
  const body: string[] = [];
  for (let i = 0; i < n; i++) body.push(el(i));
  return `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 1000 1000">${body.join('')}</svg>`;
}

const subpathKinds = fc.constantFrom('grid', 'nested', 'circles', 'same') as fc.Arbitrary<'grid' | 'nested' | 'circles' | 'same'>;

/** Path data with 2× to 400× the default limits' subpaths or segments. */
export const hostileCountPaths: fc.Arbitrary<string> = fc.oneof(
  fc.record({ kind: subpathKinds, n: fc.integer({ min: 401, max: 80_000 }) }).map(({ kind, n }) => manySubpaths(kind, n)),
  fc.record({ n: fc.integer({ min: 20_001, max: 200_000 }), c: fc.constantFrom('L', 'C', 'A') as fc.Arbitrary<'L' | 'C' | 'A'> }).map(({ n, c }) => manySegments(n, c)),
);

/** SVG files far past the reader's counts: many elements, or one path of many subpaths (→ svgCase). */
export const hostileCountSvgs: fc.Arbitrary<string> = fc.oneof(
  fc.record({ n: fc.integer({ min: 2_001, max: 60_000 }), kind: fc.constantFrom('path', 'rect', 'g-path', 'circle') as fc.Arbitrary<'path' | 'rect' | 'g-path' | 'circle'> })
    .map(({ n, kind }) => manyElements(n, kind)),
  hostileCountPaths.map((d) => `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 1000 1000"><path d="${d}"/></svg>`),
);

/** A value whose every read of `key` (or every property, for a Proxy) throws. */
export function throwingGetter<T extends object>(base: T, key: string): T {
  return Object.defineProperty({ ...base }, key, {
    enumerable: true,
    get() {
      throw new Error(`getter of ${key} threw`);
    },
  }) as T;
}

/**
 * A Proxy whose `trap` throws (the others forward to `base`). Symbol keys pass through: the
 * code under test reads string keys only, and fast-check itself looks for a symbol (its clone
 * method) on every value it generates, which must not throw in the harness.
 */
export function throwingProxy<T extends object>(base: T, trap: 'get' | 'ownKeys' | 'has' | 'getOwnPropertyDescriptor'): T {
  const fail = (): never => {
    throw new Error(`${trap} trap threw`);
  };
  const handler: ProxyHandler<T> = trap === 'ownKeys'
    ? { ownKeys: fail }
    : { [trap]: (t: T, key: string | symbol, ...rest: unknown[]) => (typeof key === 'symbol' ? (Reflect[trap] as (...a: unknown[]) => unknown)(t, key, ...rest) : fail()) };
  return new Proxy(base, handler);
}

const square = 'M0 0H10V10H0Z';
const squareShape = { fillRule: 'nonzero', contours: [{ closed: true, points: [0, 0, 3, 0, 7, 0, 10, 0, 10, 3, 10, 7, 10, 10, 7, 10, 3, 10, 0, 10, 0, 7, 0, 3, 0, 0] }] };

/** Anchors past the limit, each a valid point (so only the count is wrong). */
const manyAnchors = fc.integer({ min: 65, max: 100_000 }).map((n) => ({ anchors: Array.from({ length: n }, (_, i) => ({ from: [i % 10, 0], to: [0, i % 10] })) }));

/** Options whose reading throws: a getter on any option, a Proxy trap, an anchor or its point throwing. */
const throwingOptions = fc.oneof(
  fc.constantFrom('stretch', 'softKnots', 'anchors', 'limits', 'stroke', 'paint', 'guard').map((k) => throwingGetter({ paint: 'fill' }, k)),
  fc.constantFrom('get', 'ownKeys', 'has', 'getOwnPropertyDescriptor').map((t) => throwingProxy({}, t as 'get')),
  fc.integer({ min: 0, max: 5 }).map((i) => ({ anchors: Array.from({ length: 6 }, (_, k) => (k === i ? throwingGetter({ from: [0, 0], to: [0, 0] }, 'to') : { from: [0, 0], to: [0, 0] })) })),
  fc.constant({ anchors: throwingProxy([{ from: [0, 0], to: [0, 0] }], 'get') }),
  fc.constant({ limits: throwingProxy({ contours: 5 }, 'ownKeys') }),
);

/** Shapes whose reading throws: the shape, a contour, its points, a Proxy anywhere. */
const throwingShapes = fc.oneof(
  fc.constantFrom('contours', 'fillRule').map((k) => throwingGetter(squareShape, k)),
  fc.constantFrom('closed', 'points').map((k) => ({ ...squareShape, contours: [throwingGetter(squareShape.contours[0], k)] })),
  fc.constantFrom('get', 'ownKeys', 'has', 'getOwnPropertyDescriptor').map((t) => throwingProxy(squareShape, t as 'get')),
  fc.constant({ ...squareShape, contours: throwingProxy(squareShape.contours, 'get') }),
  fc.constant({ ...squareShape, contours: [{ closed: true, points: throwingProxy(squareShape.contours[0].points, 'get') }] }),
);

/**
 * blend() cases far past a limit or with throwing inputs: [from, to, options] for blendCase. Each
 * must end in a typed error (BlendInputError or SvgPathError) naming the limit or the field.
 */
export const hostileCountBlends: fc.Arbitrary<[unknown, unknown, unknown]> = fc.oneof(
  hostileCountPaths.map((d) => [d, square, {}] as [unknown, unknown, unknown]),
  hostileCountPaths.map((d) => [square, d, { paint: 'stroke' }] as [unknown, unknown, unknown]),
  manyAnchors.map((o) => [square, square, o] as [unknown, unknown, unknown]),
  throwingOptions.map((o) => [square, square, o] as [unknown, unknown, unknown]),
  throwingShapes.map((s) => [s, square, {}] as [unknown, unknown, unknown]),
);
