// SVG path data of a frame.

import type { BlendDocumentJson } from '../format/json-types.js';
import type { BlendDocumentV1 } from '../format/types.js';
import { drawAt } from './draw-at.js';
import type { PathSink } from './path-sink.js';
import { prepare } from './prepare.js';
import type { VertexPathOptions } from './vertex-path.js';

/**
 * SVG path data of the blend at time t ∈ [0, 1] (clamped), e.g. for a `<path d>`. Numbers are
 * rounded to the document's precision. pathAt(doc, 0) and pathAt(doc, 1) draw the two input
 * outlines exactly as stored. Works on a document that went through JSON.stringify/parse, or a
 * JSON import (BlendDocumentJson: format and version are checked on first use).
 * @throws FormatError if the document cannot be drawn (see drawAt)
 */
export function pathAt(doc: BlendDocumentV1 | BlendDocumentJson, t: number, o?: VertexPathOptions): string {
  const f = 10 ** prepare(doc).digits;
  const r = (x: number) => Math.round(x * f) / f;
  let d = '';
  // Plain concatenation: number-to-string conversion is the cost of a frame (about 60 ns per
  // number), so no intermediate arrays.
  const sink: PathSink = {
    moveTo: (x, y) => (d += 'M' + r(x) + ' ' + r(y)),
    bezierCurveTo: (a, b, c, e, x, y) => (d += 'C' + r(a) + ' ' + r(b) + ' ' + r(c) + ' ' + r(e) + ' ' + r(x) + ' ' + r(y)),
    closePath: () => (d += 'Z'),
  };
  drawAt(sink, doc, t, o);
  return d;
}
