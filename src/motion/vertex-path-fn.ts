// The signature every vertex path implements (how control points travel between the two
// ends of a contour), shared by the player and the core's frame evaluation.

/**
 * A vertex path: writes the control points at t ∈ (0, 1) into `out`, from the two ends' points
 * (interleaved x, y, equal lengths). The linear path is built in; the intrinsic one (SG93) is
 * `intrinsic` from `shapeblend/player/intrinsic`, kept out of the base player so that it stays
 * within its 2 KB budget (it adds about 0.6 KB).
 */
export type VertexPathFn = (out: Float64Array, from: readonly number[], to: readonly number[], t: number, closed: boolean) => void;
