// Drawing a frame of a blend document.

import { FormatError } from '../format/format-error.js';
import type { BlendDocumentV1 } from '../format/types.js';
import { emitSpline } from './emit-spline.js';
import { evaluate } from './evaluate.js';
import type { PathSink } from './path-sink.js';
import { prepare } from './prepare.js';
import type { VertexPathOptions } from './vertex-path.js';

function fail(i: number): never {
  throw new FormatError('bad-value', `$.contours[${i}].path`, 'needs the intrinsic option');
}

/**
 * Draws the blend at time t (clamped to [0, 1]; NaN counts as 0) into `sink`: every contour as
 * moveTo + bezierCurveTo… + closePath. Fill the result with the document's `fillRule`. The
 * document is checked on first use (FormatError if it cannot be drawn), never again after.
 * @throws FormatError if a contour is to be drawn intrinsically and `o.intrinsic` is missing
 */
export function drawAt(sink: PathSink, doc: BlendDocumentV1, t: number, o: VertexPathOptions = {}): void {
  const u = t > 0 ? (t < 1 ? t : 1) : 0;
  prepare(doc).pairs.forEach((q, i) => {
    const fn = (o.path ?? q.c.path) === 'intrinsic' ? o.intrinsic ?? fail(i) : undefined;
    evaluate(q, u, fn);
    emitSpline(sink, q.k, q.p, q.c.closed);
  });
}
