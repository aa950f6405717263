// The polyline type: a contour flattened to straight edges, for containment tests.

/**
 * A polygonal chain in the plane.
 *
 * `vertices` is interleaved x,y (vertex i at [2i, 2i+1]). A closed polyline repeats its
 * first vertex as its last one, exactly, mirroring {@link CubicContour}; the edge from the
 * last vertex back to the first is implied for closed polylines either way.
 * The field is named `vertices` (not `points`) so a polyline and a cubic contour can be told
 * apart structurally.
 */
export interface Polyline {
  readonly closed: boolean;
  readonly vertices: readonly number[];
}
