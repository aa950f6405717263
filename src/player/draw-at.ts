// Drawing a frame of a blend document.

import { FormatError } from '../format/format-error.js';
import type { BlendDocumentJson } from '../format/json-types.js';
import type { BlendDocumentV1 } from '../format/types.js';
import { emitSpline } from './emit-spline.js';
import type { PathSink } from './path-sink.js';
import { prepare } from './prepare.js';
import type { VertexPathOptions } from './vertex-path.js';

function fail(i: number): never {
  throw new FormatError('bad-value', `$.contours[${i}].path`, 'needs option intrinsic from shapeblend/player/intrinsic');
}

/**
 * Draws the blend at time t (clamped to [0, 1]; NaN counts as 0) into `sink`: every contour as
 * moveTo + bezierCurveTo… + closePath. Fill the result with the document's `fillRule`. The
 * document is checked on first use (FormatError if it cannot be drawn), never again after.
 * @throws FormatError if a contour is to be drawn intrinsically and `o.intrinsic` is missing: the
 *   message names the option and the entry it comes from (`intrinsic` from
 *   'shapeblend/player/intrinsic'); the components and <shape-blend> load it themselves
 */
export function drawAt(sink: PathSink, doc: BlendDocumentV1 | BlendDocumentJson, t: number, o: VertexPathOptions = {}): void {
  prepare(doc).pairs.map(({ c, k, p }, i) => {
    const fn = (o.path ?? c.path) == 'intrinsic' && (o.intrinsic ?? fail(i));
    // The contour's own time over its `time` [t₀, t₁] (absent: [0, 1], where u is t itself,
    // (t − 0) / (1 − 0), with no array made per frame), clamped; NaN counts as 0. Indexed, not
    // destructured, so that no malformed value can throw in a frame.
    const w = c.time;
    let u = w ? (t - w[0]) / (w[1] - w[0]) : t;
    u = u > 0 ? (u < 1 ? u : 1) : 0;
    // At an end where the contour is collapsed (it appears or vanishes) nothing is drawn: the
    // input has nothing there, and a stroked point would paint a dot. In between u names no end,
    // and is not looked up: a fractional index would be turned into a string, every frame.
    if (u % 1 || c.source?.[u ? 'to' : 'from'] !== null) {
      // Knots always linearly; control points linearly (the paper's path) or along the vertex
      // path between the ends. At t = 0 and t = 1 this is the stored end exactly (1·x + 0·y = x).
      lerp(k, c.from.knots, c.to.knots, u);
      (fn && u % 1 ? fn : lerp)(p, c.from.points, c.to.points, u, c.closed);
      emitSpline(sink, k, p, c.closed);
    }
  });
}

/** out = (1 − t)·a + t·b, element by element (a VertexPathFn: `closed` does not matter to it). */
function lerp(out: Float64Array, a: readonly number[], b: readonly number[], t: number, _closed?: boolean): void {
  for (let i = 0; i < out.length; i++) out[i] = (1 - t) * a[i] + t * b[i];
}
