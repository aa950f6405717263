// Reading a blend document argument (a file or "-") with the validating decoder.
// Reference: src/format/decode.ts (decodeDocument and its FormatError with a JSON path).

import { decodeDocument } from '../format/decode.js';
import type { BlendDocumentV1 } from '../format/types.js';
import { locateError } from './cli-error.js';
import { readInputFile } from './input/read-input-file.js';
import { readStdin } from './io.js';

/**
 * Reads and validates a blend document.
 * @param arg a file name, or "-" for stdin
 * @throws InputError `file-unreadable`, or `format-<code>` with the JSON path of the problem
 */
export async function readDocument(arg: string): Promise<{ doc: BlendDocumentV1; name: string }> {
  const name = arg === '-' ? '<stdin>' : arg;
  const text = arg === '-' ? await readStdin() : readInputFile(arg, arg).toString('utf8');
  try {
    return { doc: decodeDocument(text), name };
  } catch (e) {
    throw locateError(e, name);
  }
}
