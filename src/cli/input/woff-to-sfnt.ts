// WOFF 1.0 to the sfnt (TrueType / OpenType) it wraps, with Node's zlib: opentype.js's own
// inflater loops without end on some damaged streams, where zlib stops with an error at once.
// Every table's recorded length is summed and checked against a limit before anything is
// inflated, and each table inflates into at most its recorded length: a small file whose tables
// all point at one stream of zeros, each claiming hundreds of MiB, is refused at once (it took
// 5.4 GB and 10 s before).
// Reference: W3C, WOFF File Format 1.0 (2012), §4 (header), §5 (table directory), §6 (data).

import { inflateSync } from 'node:zlib';

/**
 * The most bytes a WOFF's tables may claim together (their origLength, before the sfnt's own
 * directory and padding): the same 30 MiB as WOFF2's cap (woff2-to-sfnt.ts WOFF2_SFNT_LIMIT),
 * so both containers accept the same fonts. The largest Fontsource and icon fonts are under 2 MiB.
 */
export const WOFF_SFNT_LIMIT = 30 * 1024 * 1024;

/** Whether the bytes start with the WOFF 1.0 signature "wOFF". */
export function isWoff(b: Uint8Array): boolean {
  return b.length >= 4 && b[0] === 0x77 && b[1] === 0x4f && b[2] === 0x46 && b[3] === 0x46;
}

/**
 * The sfnt font inside a WOFF 1.0 file: every table inflated (to exactly its recorded length) or
 * copied, laid out with a fresh table directory.
 * @param limit the most bytes the tables may claim together [WOFF_SFNT_LIMIT]
 * @throws Error naming what is wrong (a table outside the file, tables claiming more than
 *   `limit` bytes, a bad stream, a wrong length)
 */
export function woffToSfnt(b: Uint8Array, limit = WOFF_SFNT_LIMIT): Uint8Array {
  const v = new DataView(b.buffer, b.byteOffset, b.byteLength);
  if (b.length < 44) throw new Error(`a WOFF header is 44 bytes, the file has ${b.length}`);
  const flavor = v.getUint32(4);
  const numTables = v.getUint16(12);
  if (numTables === 0 || 44 + 20 * numTables > b.length) throw new Error(`the WOFF table directory (${numTables} tables) does not fit in the file`);
  // The claimed sizes first, all of them, before a byte is inflated.
  let claimed = 0;
  for (let i = 0; i < numTables; i++) claimed += v.getUint32(44 + 20 * i + 12);
  if (claimed > limit) {
    throw new Error(`the WOFF tables claim ${claimed} bytes decompressed, more than the limit of ${limit} bytes (${(limit / 2 ** 20).toFixed(0)} MiB)`);
  }
  const tables: Array<{ tag: number; checksum: number; data: Uint8Array }> = [];
  for (let i = 0; i < numTables; i++) {
    const e = 44 + 20 * i;
    const tag = v.getUint32(e), offset = v.getUint32(e + 4), compLength = v.getUint32(e + 8), origLength = v.getUint32(e + 12), checksum = v.getUint32(e + 16);
    const name = String.fromCharCode(b[e], b[e + 1], b[e + 2], b[e + 3]);
    if (offset + compLength > b.length) throw new Error(`WOFF table "${name}" (${compLength} bytes at ${offset}) lies outside the file`);
    if (compLength > origLength) throw new Error(`WOFF table "${name}" is longer compressed (${compLength}) than its recorded length (${origLength})`);
    const raw = b.subarray(offset, offset + compLength);
    let data: Uint8Array;
    if (compLength === origLength) data = raw;
    else {
      try {
        // Never more than the table claims: a longer stream stops zlib with an error.
        data = inflateSync(raw, { maxOutputLength: Math.max(1, origLength) });
      } catch (err) {
        throw new Error(`WOFF table "${name}" does not inflate: ${(err as Error).message}`);
      }
      if (data.length !== origLength) throw new Error(`WOFF table "${name}" inflates to ${data.length} bytes, not its recorded ${origLength}`);
    }
    tables.push({ tag, checksum, data });
  }
  // sfnt: offset table, table records, then the tables, each padded to 4 bytes.
  const head = 12 + 16 * numTables;
  const size = tables.reduce((n, t) => n + ((t.data.length + 3) & ~3), head);
  const out = new Uint8Array(size);
  const w = new DataView(out.buffer);
  let p2 = 1, log = 0;
  while (p2 * 2 <= numTables) {
    p2 *= 2;
    log++;
  }
  w.setUint32(0, flavor);
  w.setUint16(4, numTables);
  w.setUint16(6, p2 * 16);
  w.setUint16(8, log);
  w.setUint16(10, numTables * 16 - p2 * 16);
  let at = head;
  tables.forEach((t, i) => {
    const r = 12 + 16 * i;
    w.setUint32(r, t.tag);
    w.setUint32(r + 4, t.checksum);
    w.setUint32(r + 8, at);
    w.setUint32(r + 12, t.data.length);
    out.set(t.data, at);
    at += (t.data.length + 3) & ~3;
  });
  return out;
}
