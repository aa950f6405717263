// A morph input's bytes, read as the CLI reads its inputs (src/cli/input/read-input-file.ts): a
// regular file only (a FIFO with no writer cannot hang the dev server, /dev/zero is refused
// before a byte is read), opened without blocking, and stopped at the limit, whatever the file
// claims. One reader for both, so the plugin's fence and the CLI refuse the same files.

import { MAX_FONT_BYTES, readInputFile } from '../cli/input/read-input-file.js';

/** The most bytes a morph input may have: 32 MiB, the CLI's font limit (an input may be a font). */
export const MAX_INPUT_BYTES = MAX_FONT_BYTES;

/**
 * The file's bytes.
 * @param shown the file as messages name it
 * @throws InputError `file-unreadable` (cannot open or read), `input-not-regular` (a device,
 *   FIFO, socket or folder), `input-too-large` (more than `limit` bytes), each naming the file
 */
export function readBoundedFile(file: string, shown: string, limit = MAX_INPUT_BYTES): Buffer {
  return readInputFile(file, shown, limit);
}
