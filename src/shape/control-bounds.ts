// Axis-aligned bounding box of interleaved points (control points or polyline vertices).

/** An axis-aligned box, user units. Empty input gives min = +∞, max = −∞. */
export interface Bounds {
  readonly minX: number;
  readonly minY: number;
  readonly maxX: number;
  readonly maxY: number;
}

/**
 * Bounding box of interleaved x,y points.
 *
 * Applied to the control points of a cubic contour it contains the whole curve (convex-hull
 * property of Bézier segments), though it may be larger than the curve's tight box.
 *
 * Cost: O(points).
 *
 * @param points - interleaved x,y (point i at [2i, 2i+1])
 * @returns a new box; min = +∞ and max = −∞ when `points` is empty
 * @see G. Farin, Curves and Surfaces for CAGD, 5th ed., §4.2 (convex hull property).
 */
export function controlBounds(points: readonly number[]): Bounds {
  let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
  for (let i = 0; i + 1 < points.length; i += 2) {
    const x = points[i], y = points[i + 1];
    if (x < minX) minX = x;
    if (x > maxX) maxX = x;
    if (y < minY) minY = y;
    if (y > maxY) maxY = y;
  }
  return { minX, minY, maxX, maxY };
}

/**
 * Bounding box of the control points of several contours (controlBounds of them all, without
 * concatenating them).
 *
 * @param contours - anything with interleaved x,y `points`
 * @returns a new box; min = +∞ and max = −∞ when there are no points
 */
export function contoursBounds(contours: readonly { readonly points: readonly number[] }[]): Bounds {
  let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
  for (const c of contours) {
    const b = controlBounds(c.points);
    if (b.minX < minX) minX = b.minX;
    if (b.maxX > maxX) maxX = b.maxX;
    if (b.minY < minY) minY = b.minY;
    if (b.maxY > maxY) maxY = b.maxY;
  }
  return { minX, minY, maxX, maxY };
}

/**
 * Larger side of a box (0 for an empty or degenerate box): the "extent" that relative
 * tolerances are multiplied by.
 *
 * @param b - the box
 * @returns max(width, height), ≥ 0
 */
export function boundsExtent(b: Bounds): number {
  const e = Math.max(b.maxX - b.minX, b.maxY - b.minY);
  return e > 0 ? e : 0;
}
