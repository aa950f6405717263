// Reading a blend document argument (a file or "-") with the validating decoder.
// Reference: src/format/decode.ts (decodeDocument and its FormatError with a JSON path).

import { decodeDocument, parsedJson } from '../format/decode.js';
import type { BlendDocumentV1, BlendSequenceV1 } from '../format/types.js';
import { decodeSequence } from '../format/decode-sequence.js';
import { SEQUENCE_FORMAT_NAME } from '../format/version.js';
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

/**
 * Reads and validates a blend document or a blend sequence (by its format field).
 * @param arg a file name, or "-" for stdin
 * @throws InputError `file-unreadable`, or `format-<code>` with the JSON path of the problem
 */
export async function readDocumentOrSequence(arg: string): Promise<{ doc: BlendDocumentV1 | BlendSequenceV1; name: string }> {
  const name = arg === '-' ? '<stdin>' : arg;
  const text = arg === '-' ? await readStdin() : readInputFile(arg, arg).toString('utf8');
  try {
    const parsed = parsedJson(text);
    const isSeq = typeof parsed === 'object' && parsed !== null && (parsed as { format?: unknown }).format === SEQUENCE_FORMAT_NAME;
    return { doc: isSeq ? decodeSequence(parsed) : decodeDocument(parsed), name };
  } catch (e) {
    throw locateError(e, name);
  }
}
