// How control points travel between the two ends of a contour.

import type { VertexPathFn } from '../motion/vertex-path-fn.js';

export type { VertexPathFn };

/**
 * Vertex path options of drawAt, pathAt and createPlayer:
 * - `path`: force one mode for every contour ('linear' or 'intrinsic'); default: each contour's
 *   own `path` field;
 * - `intrinsic`: the implementation used where a contour is drawn intrinsically.
 * A contour to be drawn intrinsically without an implementation is an error at first use
 * (FormatError naming the contour), never a silent fallback.
 */
export interface VertexPathOptions {
  path?: 'linear' | 'intrinsic';
  intrinsic?: VertexPathFn;
}
