// shapeblend/player/batch: many morphs in one path. drawPlacedAt draws a document as drawAt
// does, with every point moved by a placement (a DOMMatrix or its six numbers) on the way into
// the sink, so that a page animating hundreds of morphs builds ONE Path2D per frame and fills it
// once, without a Path2D and an addPath per morph, which in headless Chromium 156 cost more than
// the morph's own path calls (bench/player-fps.mjs: 1,000 glyph morphs, 'addPath' against
// 'placed'). An entry of its own, so that the 2 KB player does not grow.

import type { BlendDocumentJson } from '../format/json-types.js';
import type { BlendDocumentV1 } from '../format/types.js';
import { drawAt } from './draw-at.js';
import type { PathSink } from './path-sink.js';
import type { VertexPathOptions } from './vertex-path.js';

/**
 * Where a morph goes: x′ = a·x + c·y + e, y′ = b·x + d·y + f (the document's user units in, the
 * sink's units out). A DOMMatrix is one; so is a plain object with the six numbers.
 */
export interface Placement {
  readonly a: number;
  readonly b: number;
  readonly c: number;
  readonly d: number;
  readonly e: number;
  readonly f: number;
}

/** drawPlacedAt's options: drawAt's vertex path options, and whether closed contours are closed. */
export interface PlacedOptions extends VertexPathOptions {
  /**
   * closePath after each closed contour [true], as drawAt does. Pass false for a path that is
   * only filled: a fill closes every subpath itself, so the filled area is the same; and in
   * Chromium 156 each closePath on a Path2D takes time in proportion to everything already in
   * it, so that closing every contour of 1,000 glyph morphs in one path took over half a second
   * per frame (bench/player-fps.mjs). A path that is stroked needs it (the joins at the closing
   * point).
   */
  close?: boolean;
}

// The placement of the call being drawn, copied out of the matrix once per call (a DOMMatrix's
// fields are getters into the browser, too slow to read at every point).
let out: PathSink;
let a = 1, b = 0, c = 0, d = 1, e = 0, f = 0, close: boolean | undefined = true;

/** The sink drawAt draws into: each point placed, then handed on. Made once, not per call. */
const placing: PathSink = {
  moveTo: (x, y) => out.moveTo(a * x + c * y + e, b * x + d * y + f),
  bezierCurveTo: (x1, y1, x2, y2, x, y) => out.bezierCurveTo(a * x1 + c * y1 + e, b * x1 + d * y1 + f, a * x2 + c * y2 + e, b * x2 + d * y2 + f, a * x + c * y + e, b * x + d * y + f),
  closePath: () => {
    if (close) out.closePath();
  },
};

/**
 * Draws the blend at time t into `sink` as drawAt(sink, doc, t, o) does, every point (x, y)
 * placed by `m` (see Placement); with `o.close` false, closed contours are left for the fill to
 * close. Call it once per morph into the frame's one Path2D, then fill that path once.
 * @throws FormatError as drawAt does
 */
export function drawPlacedAt(sink: PathSink, doc: BlendDocumentV1 | BlendDocumentJson, t: number, m: Placement, o: PlacedOptions = {}): void {
  out = sink;
  ({ a, b, c, d, e, f } = m);
  close = o.close ?? true;
  drawAt(placing, doc, t, o);
}
