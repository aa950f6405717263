// The core's plain data types for outlines: cubic contours and shapes.

/** A 2-D point as a tuple, used at API boundaries. */
export type Point = readonly [number, number];

/**
 * One contour made of cubic Bézier segments.
 *
 * `points` is interleaved x,y: the start point, then (c1, c2, end) of each segment, so its
 * length is 2 + 6·segments. Segment s uses points s·3 … s·3+3 (point i at [2i, 2i+1]).
 * For a closed contour the last end point equals the start point exactly (the closing segment
 * of `Z` is explicit, as a degree-elevated line when it was implicit).
 */
export interface CubicContour {
  readonly closed: boolean;
  readonly points: readonly number[];
}

/** How the contours of a shape fill: the SVG / canvas fill rule. */
export type FillRule = 'nonzero' | 'evenodd';

/** A contour with its place in the shape's nesting. */
export interface Contour extends CubicContour {
  /** Signed area (Green's theorem, exact for cubics); positive = counter-clockwise in y-up axes
   * (which is clockwise on screen, where y points down). 0 for open contours. */
  readonly area: number;
  /** Nesting depth by containment: 0 for an outline, 1 for a hole in it, 2 for an island… */
  readonly depth: number;
  /** Index of the innermost contour that contains this one, or -1. */
  readonly parent: number;
}

/** A whole outline: every contour of a glyph or icon, with the fill rule. */
export interface Shape {
  readonly contours: readonly Contour[];
  readonly fillRule: FillRule;
}
