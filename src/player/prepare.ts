// Per-document buffers of the player, made once per document and reused by every frame.

import { checkDrawable } from '../format/check-drawable.js';
import type { BlendDocumentJson } from '../format/json-types.js';
import type { BlendDocumentV1, ContourPairV1 } from '../format/types.js';

/** One contour of a document with the frame's knot and point buffers (written by `evaluate`). */
export interface PreparedPair {
  readonly c: ContourPairV1;
  readonly k: Float64Array;
  readonly p: Float64Array;
}

/** A checked document: its contours with buffers, and the decimals of emitted path data. */
export interface Prepared {
  readonly pairs: PreparedPair[];
  readonly digits: number;
}

const cache = new WeakMap<object, Prepared>();

/**
 * The prepared form of `doc`, made on first use and cached per document object (so a document
 * must not be mutated after it was first drawn).
 * @throws FormatError if the document cannot be drawn (checked once, never in a frame)
 */
export function prepare(doc: BlendDocumentV1 | BlendDocumentJson): Prepared {
  let p = cache.get(doc);
  if (!p) {
    checkDrawable(doc);
    const d = doc.options?.precision;
    p = {
      digits: d >= 0 && d < 16 ? d | 0 : 3,
      pairs: (doc as BlendDocumentV1).contours.map((c) => ({ c, k: new Float64Array(c.from.knots), p: new Float64Array(c.from.points) })),
    };
    cache.set(doc, p);
  }
  return p;
}
