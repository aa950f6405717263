// shapeblend/player/decode: the player's validating decoder, untrusted JSON to a drawable
// document or a FormatError. An entry of its own, outside the player's 2 KB: drawing does not
// need it (pathAt, drawAt and createPlayer run the same checks on a document's first use).
// Named apart from the core's decodeDocument, which checks the metadata as well.

import { checkDrawable } from '../format/check-drawable.js';
import { FormatError } from '../format/format-error.js';
import type { BlendDocumentV1 } from '../format/types.js';

export { FormatError, type FormatErrorCode } from '../format/format-error.js';

/**
 * Parses (if given a string) and checks a blend document for drawing: the checks that keep
 * every frame finite (see checkDrawable). The core's `decodeDocument` checks the metadata too.
 * @throws FormatError with `code` and JSON `path`
 */
export function decodeDrawable(input: unknown): BlendDocumentV1 {
  let d = input;
  if (typeof d === 'string') {
    try {
      d = JSON.parse(d);
    } catch {
      throw new FormatError('not-json', '$');
    }
  }
  checkDrawable(d);
  return d;
}
