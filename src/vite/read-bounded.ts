// A morph input's bytes, read with a size bound: the file is opened without blocking (so a FIFO
// with no writer cannot hang the dev server), must be a regular file (no devices, FIFOs or
// sockets: /dev/zero is endless), and at most `limit` bytes are read, whatever fstat claims (a
// file growing while it is read stops at the limit too).
// Reference: open(2) O_NONBLOCK, fstat(2); Node.js fs.openSync, fs.fstatSync, fs.readSync.

import { closeSync, constants, fstatSync, openSync, readSync } from 'node:fs';
import { fileErrorReason, InputError } from '../cli/cli-error.js';

/** The most bytes a morph input may have: 32 MiB (the decoders' own limits come far below it). */
export const MAX_INPUT_BYTES = 32 * 1024 * 1024;

/**
 * The file's bytes.
 * @param shown the file as messages name it
 * @throws InputError `file-unreadable` (cannot open or read), `not-a-file` (a device, FIFO,
 *   socket or folder), `input-too-large` (more than `limit` bytes), each naming the file
 */
export function readBoundedFile(file: string, shown: string, limit = MAX_INPUT_BYTES): Buffer {
  let fd: number;
  try {
    // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer. Windows has none.
    fd = openSync(file, constants.O_RDONLY | (constants.O_NONBLOCK ?? 0));
  } catch (e) {
    throw new InputError('file-unreadable', `${shown}: cannot read: ${fileErrorReason(e)}`, { cause: e });
  }
  try {
    const st = fstatSync(fd);
    if (!st.isFile()) {
      const what = st.isDirectory() ? 'a folder' : st.isFIFO() ? 'a FIFO' : st.isCharacterDevice() || st.isBlockDevice() ? 'a device' : st.isSocket() ? 'a socket' : 'not a regular file';
      throw new InputError('not-a-file', `${shown}: is ${what}; a morph reads regular files only`);
    }
    const tooLarge = () => new InputError('input-too-large', `${shown}: larger than the limit of ${limit} bytes (${limit / 1024 / 1024} MiB) for a morph input`);
    if (st.size > limit) throw tooLarge();
    // Read until the end or one byte past the limit: fstat's size is only a hint (a file may grow
    // while it is read), so the limit is counted on what is read.
    const chunks: Buffer[] = [];
    let total = 0;
    for (;;) {
      const chunk = Buffer.allocUnsafe(Math.min(Math.max(st.size - total, 64 * 1024), limit + 1 - total));
      let got: number;
      try {
        got = readSync(fd, chunk, 0, chunk.length, null);
      } catch (e) {
        throw new InputError('file-unreadable', `${shown}: cannot read: ${fileErrorReason(e)}`, { cause: e });
      }
      if (got === 0) break;
      chunks.push(chunk.subarray(0, got));
      total += got;
      if (total > limit) throw tooLarge();
    }
    return chunks.length === 1 ? chunks[0] : Buffer.concat(chunks, total);
  } finally {
    closeSync(fd);
  }
}
