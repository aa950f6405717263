// shapeblend/player/decode: the player's validating decoder, untrusted JSON to a drawable
// document or a FormatError. An entry of its own, outside the player's 2 KB: drawing does not
// need it (pathAt, drawAt and createPlayer run the same checks on a document's first use).
// Named apart from the core's decodeDocument, which checks the metadata as well.

import { checkDrawable } from '../format/check-drawable.js';
import { checkFields } from '../format/check-fields.js';
import { checkSize, type DocumentLimits } from '../format/check-size.js';
import { FormatError } from '../format/format-error.js';
import type { BlendDocumentV1 } from '../format/types.js';

export { FormatError, type FormatErrorCode } from '../format/format-error.js';
export { DEFAULT_DOCUMENT_LIMITS, type DocumentLimits } from '../format/check-size.js';

/**
 * Parses (if given a string) and checks a blend document for drawing: the checks that keep
 * every frame finite (see checkDrawable) and the named values drawing reads (fill rule, vertex
 * paths, time windows, stroke: checkFields), after the size limits (check-size.ts: 2,000 contours,
 * 120,000 numbers, unless `limits` says otherwise). The core's `decodeDocument` checks the
 * metadata too.
 * @throws FormatError with `code` and JSON `path`
 */
export function decodeDrawable(input: unknown, limits: DocumentLimits = {}): BlendDocumentV1 {
  let d = input;
  if (typeof d === 'string') {
    try {
      d = JSON.parse(d);
    } catch {
      throw new FormatError('not-json', '$');
    }
  }
  checkSize(d, limits);
  checkDrawable(d);
  checkFields(d);
  return d;
}
