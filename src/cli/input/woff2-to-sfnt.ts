// WOFF2 to the sfnt (TrueType / OpenType) it compresses, so that opentype.js reads a .woff2 exactly
// as it reads the .woff, .ttf or .otf of the same font: Google's woff2 decoder (brotli, and the
// glyf / loca / hmtx transforms undone), compiled to WebAssembly by the wawoff2 package. The
// header is checked here first, so a file claiming a huge font is refused before anything is
// allocated for it. Why this decoder, and what was measured: bench/woff2-choice.mjs.
// Reference: W3C, WOFF File Format 2.0 (2024), §3 (data types), §4 (header), §5 (table directory);
// google/woff2 (src/woff2_dec.cc: ConvertWOFF2ToTTF; include/woff2/output.h: kDefaultMaxSize).

import { createRequire } from 'node:module';

/** The most decompressed bytes a WOFF2 may claim: the decoder's own cap (woff2's kDefaultMaxSize). */
export const WOFF2_SFNT_LIMIT = 30 * 1024 * 1024;

/** The header's fixed part (W3C WOFF2 §4: 48 bytes before the table directory). */
const HEADER = 48;

/** wawoff2's compiled module: `decompress` returns a view into its heap, or false. */
interface Woff2Binding {
  decompress(input: Uint8Array): Uint8Array | false;
}

const require = createRequire(import.meta.url);

/**
 * The decoder, ready for synchronous calls. The WebAssembly module instantiates asynchronously,
 * once per process: wawoff2's public `decompress` waits for that, so one call to it on empty input
 * (which the decoder refuses) is the barrier; after it, the compiled module's own `decompress`
 * (the same module instance, from require's cache) runs synchronously, which `parseFont` needs.
 */
async function loadDecoder(): Promise<Woff2Binding> {
  const decompress = require('wawoff2/decompress.js') as (input: Uint8Array) => Promise<Uint8Array>;
  await decompress(new Uint8Array(0)).catch(() => undefined);
  const binding = require('wawoff2/build/decompress_binding.js') as Partial<Woff2Binding>;
  if (typeof binding.decompress !== 'function') throw new Error('wawoff2: the WOFF2 decoder did not initialise');
  return binding as Woff2Binding;
}

const decoder: Woff2Binding = await loadDecoder();

/** Whether the bytes start with the WOFF2 signature "wOF2". */
export function isWoff2(b: Uint8Array): boolean {
  return b.length >= 4 && b[0] === 0x77 && b[1] === 0x4f && b[2] === 0x46 && b[3] === 0x32;
}

/** What the WOFF2 header says, checked against the file. */
export interface Woff2Header {
  /** The sfnt's version: 0x00010000 (TrueType outlines), "OTTO" (CFF), "ttcf" (a collection). */
  readonly flavor: number;
  readonly numTables: number;
  /** The size of the font when decompressed. */
  readonly totalSfntSize: number;
  readonly totalCompressedSize: number;
}

/**
 * Reads and checks the WOFF2 header (W3C WOFF2 §4) without decompressing anything.
 * @throws Error naming what is wrong: a short file, a length other than the file's, no tables, a
 *   decompressed size over `limit`, compressed data larger than the file
 */
export function readWoff2Header(b: Uint8Array, limit = WOFF2_SFNT_LIMIT): Woff2Header {
  if (!isWoff2(b)) throw new Error('not a WOFF2 file (no "wOF2" signature)');
  if (b.length < HEADER) throw new Error(`a WOFF2 header is ${HEADER} bytes, the file has ${b.length}`);
  const v = new DataView(b.buffer, b.byteOffset, b.byteLength);
  const flavor = v.getUint32(4);
  const length = v.getUint32(8);
  const numTables = v.getUint16(12);
  const totalSfntSize = v.getUint32(16);
  const totalCompressedSize = v.getUint32(20);
  if (length !== b.length) {
    throw new Error(`the WOFF2 header says the file is ${length} bytes, it has ${b.length}${b.length < length ? ' (truncated?)' : ''}`);
  }
  if (numTables === 0) throw new Error('the WOFF2 header lists no tables');
  if (totalSfntSize > limit) {
    throw new Error(`the WOFF2 header says the font is ${totalSfntSize} bytes decompressed, more than the limit of ${limit} bytes (${(limit / 2 ** 20).toFixed(0)} MiB)`);
  }
  if (totalSfntSize < 12 + 16 * numTables) throw new Error(`the WOFF2 header says the font is ${totalSfntSize} bytes decompressed, too few for its ${numTables} tables' directory`);
  if (totalCompressedSize > b.length - HEADER) throw new Error(`the WOFF2 header says ${totalCompressedSize} bytes are compressed, more than the file holds`);
  return { flavor, numTables, totalSfntSize, totalCompressedSize };
}

/**
 * The sfnt font inside a WOFF2 file, every table decompressed and untransformed (a copy, owned by
 * the caller).
 * @param limit the most decompressed bytes accepted (at most the decoder's cap, WOFF2_SFNT_LIMIT)
 * @throws Error naming what is wrong (see `readWoff2Header`), or saying the data does not decode
 */
export function woff2ToSfnt(b: Uint8Array, limit = WOFF2_SFNT_LIMIT): Uint8Array {
  const header = readWoff2Header(b, Math.min(limit, WOFF2_SFNT_LIMIT));
  let out: Uint8Array | false;
  try {
    out = decoder.decompress(b);
  } catch (e) {
    // The compiled C++ can throw a bare pointer (a number) or a WebAssembly RuntimeError.
    throw new Error(`the WOFF2 data does not decode (${e instanceof Error ? e.message : `decoder exception ${String(e)}`})`);
  }
  if (out === false || !(out instanceof Uint8Array)) {
    throw new Error('the WOFF2 data does not decode: a table\'s compressed stream or transformed glyph data is damaged or truncated');
  }
  if (out.length > header.totalSfntSize) throw new Error(`the WOFF2 data decodes to ${out.length} bytes, more than its header's ${header.totalSfntSize}`);
  // The result views the decoder's heap, freed and reused by its next call: copy it now.
  return out.slice();
}
