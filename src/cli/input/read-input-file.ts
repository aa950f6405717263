// Every input the CLI reads (SVG files, fonts, blend documents, manifests, stdin), read with a
// byte limit. A device (/dev/zero, /dev/urandom) or a FIFO is refused before a byte is read: one
// is endless, the other can block for ever, and a thread blocked in a system call cannot be
// stopped by --pair-timeout, nor can the process exit while it is (Node.js joins its threads).
// Reference: POSIX open(2) O_NONBLOCK (opening a FIFO for reading returns at once), fstat(2);
// Node.js fs.openSync / fs.readSync.

import { closeSync, constants, fstatSync, openSync, readSync, statSync, type Stats } from 'node:fs';
import { fileErrorReason, InputError } from '../cli-error.js';

/** Largest SVG file, blend document, manifest or stdin text the CLI reads: 16 MiB. */
export const MAX_INPUT_BYTES = 16 * 1024 * 1024;
/** Largest font file the CLI reads: 32 MiB (the largest single CJK fonts are about 20 MB). */
export const MAX_FONT_BYTES = 32 * 1024 * 1024;

/** "16 MiB": a limit as people write it. */
export function formatBytes(n: number): string {
  return n % (1024 * 1024) === 0 ? `${n / (1024 * 1024)} MiB` : `${n} bytes`;
}

/** What a file that is not a regular file is, for messages. */
function kindOf(st: Stats): string {
  return st.isFIFO() ? 'a FIFO' : st.isCharacterDevice() ? 'a character device' : st.isBlockDevice() ? 'a block device'
    : st.isSocket() ? 'a socket' : st.isDirectory() ? 'a folder' : 'not a regular file';
}

function notRegular(shown: string, st: Stats): InputError {
  return new InputError('input-not-regular', `${shown}: cannot read: it is ${kindOf(st)}, not a regular file (inputs are regular files, or "-" for stdin)`);
}

function tooLarge(shown: string, limit: number, size?: number): InputError {
  const have = size === undefined ? 'more bytes than' : `${size} bytes, over`;
  return new InputError('input-too-large', `${shown}: ${have} the input limit of ${formatBytes(limit)} (${limit} bytes)`);
}

/**
 * Reads a regular file of at most `limit` bytes. The file is looked at (stat) before it is
 * opened, opened without blocking (so a FIFO swapped in meanwhile cannot hang the open) and
 * looked at again (fstat) before reading; the reading stops at `limit` + 1 bytes, so a file that
 * grows or lies about its size is refused too.
 *
 * @param shown the name used in messages
 * @param limit largest size in bytes (MAX_INPUT_BYTES, or MAX_FONT_BYTES for a font)
 * @throws InputError `file-unreadable` (with the system's reason), `input-not-regular` (a FIFO, a
 *   device, a socket, a folder), `input-too-large` (naming the limit)
 */
export function readInputFile(file: string, shown: string, limit = MAX_INPUT_BYTES): Buffer {
  const unreadable = (e: unknown) => new InputError('file-unreadable', `${shown}: cannot read: ${fileErrorReason(e)}`, { cause: e });
  let st: Stats;
  try {
    st = statSync(file);
  } catch (e) {
    throw unreadable(e);
  }
  if (!st.isFile()) throw notRegular(shown, st);
  if (st.size > limit) throw tooLarge(shown, limit, st.size);
  let fd: number;
  try {
    fd = openSync(file, constants.O_RDONLY | constants.O_NONBLOCK | constants.O_NOCTTY);
  } catch (e) {
    throw unreadable(e);
  }
  try {
    const now = fstatSync(fd);
    if (!now.isFile()) throw notRegular(shown, now);
    if (now.size > limit) throw tooLarge(shown, limit, now.size);
    const chunks: Buffer[] = [];
    let total = 0;
    for (;;) {
      // One byte more than the limit: reading it proves the file is over the limit.
      const chunk = Buffer.allocUnsafe(Math.min(1024 * 1024, limit + 1 - total));
      let n: number;
      try {
        n = readSync(fd, chunk, 0, chunk.length, null);
      } catch (e) {
        throw unreadable(e);
      }
      if (n === 0) break;
      total += n;
      if (total > limit) throw tooLarge(shown, limit);
      chunks.push(n === chunk.length ? chunk : chunk.subarray(0, n));
    }
    return Buffer.concat(chunks, total);
  } finally {
    closeSync(fd);
  }
}

/**
 * The whole of a readable stream (standard input) as UTF-8 text, refused past `limit` bytes. The
 * stream is destroyed on refusal, so an endless writer (`< /dev/zero`) neither fills memory
 * nor keeps the process alive.
 *
 * @param shown the name used in messages, e.g. `<stdin>`
 * @throws InputError `input-too-large`, or `file-unreadable` for a failed read
 */
export function readStreamText(stream: NodeJS.ReadableStream & { destroy?: () => void }, shown: string, limit = MAX_INPUT_BYTES): Promise<string> {
  return new Promise<string>((resolve, reject) => {
    const chunks: Buffer[] = [];
    let total = 0;
    let done = false;
    const stop = (e: InputError) => {
      if (done) return;
      done = true;
      stream.removeListener('data', onData);
      stream.destroy?.();
      reject(e);
    };
    const onData = (c: Buffer | string) => {
      if (done) return;
      const b = typeof c === 'string' ? Buffer.from(c, 'utf8') : c;
      total += b.length;
      if (total > limit) return stop(tooLarge(shown, limit));
      chunks.push(b);
    };
    stream.on('data', onData);
    stream.on('end', () => {
      if (done) return;
      done = true;
      resolve(Buffer.concat(chunks, total).toString('utf8'));
    });
    stream.on('error', (e: unknown) => stop(new InputError('file-unreadable', `${shown}: cannot read: ${fileErrorReason(e)}`, { cause: e })));
  });
}
