// How control points travel between the two ends of a contour.

/**
 * A vertex path: writes the control points at t ∈ (0, 1) into `out`, from the two ends' points
 * (interleaved x, y, equal lengths). The linear path is built in; the intrinsic one (SG93) is
 * `intrinsic` from `shapeblend/player/intrinsic`, kept out of the base player so that it stays
 * within its 2 KB budget (it adds about 0.6 KB).
 */
export type VertexPathFn = (out: Float64Array, from: readonly number[], to: readonly number[], t: number, closed: boolean) => void;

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
