// Point containment for polylines and cubic contours under the SVG fill rules.
// Reference: W3C SVG 2, §13.4.2 "Fill properties: the fill-rule property".

import type { CubicContour, FillRule } from './types.js';
import type { Polyline } from './polyline.js';
import { flattenContour } from './flatten-contour.js';
import { windingNumber } from './winding-number.js';
import { boundsExtent, controlBounds } from './control-bounds.js';

/**
 * Default flattening tolerance for containment tests on cubic contours, as a fraction of the
 * contour's control-point extent: 1e-4 (0.1 unit on a 1000-unit glyph, 0.0024 on a 24-unit
 * icon). Containment is exact for every point farther than this from the curve; nearer points
 * are on the boundary for any practical purpose.
 * (Belongs with the other defaults in geom/tolerance.ts; kept here until that file is shared.)
 */
export const DEFAULT_FLATNESS_FRACTION = 1e-4;

/**
 * Whether the point (x, y) is inside a polyline, a cubic contour, or a list of them taken
 * together as one filled path.
 *
 *   w = Σ windingNumber(part, x, y)   over the parts;
 *   nonzero: inside ⇔ w ≠ 0;   evenodd: inside ⇔ w is odd.
 *
 * Cubic contours are flattened with {@link flattenContour} at `tolerance` first, so the
 * answer is exact for points farther than `tolerance` from every curve. Open parts enclose
 * nothing and contribute 0 (unlike SVG rendering, which closes open subpaths when filling).
 * The fill rule matters for a single part too, when it crosses itself.
 *
 * Cost: O(flattened vertices); flattening dominates for contours. Callers testing many points
 * against one contour should flatten once and pass the polyline.
 *
 * @param target - one polyline or cubic contour, or a list of them (one filled path)
 * @param x - query point, user units
 * @param y - query point, user units
 * @param fillRule - 'nonzero' (default) or 'evenodd'
 * @param tolerance - flattening tolerance for cubic contours, user units; by default
 *   {@link DEFAULT_FLATNESS_FRACTION} × each contour's control-point extent
 * @returns true if the point is inside
 * @see W3C, Scalable Vector Graphics (SVG) 2, §13.4.2, the fill-rule property.
 */
export function containsPoint(
  target: Polyline | CubicContour | readonly (Polyline | CubicContour)[],
  x: number,
  y: number,
  fillRule: FillRule = 'nonzero',
  tolerance?: number,
): boolean {
  const parts: readonly (Polyline | CubicContour)[] = isPart(target) ? [target] : target;
  let w = 0;
  for (const part of parts) {
    if (!part.closed) continue;
    w += windingNumber(toPolyline(part, tolerance), x, y);
  }
  return fillRule === 'evenodd' ? (w & 1) !== 0 : w !== 0;
}

function isPart(t: Polyline | CubicContour | readonly (Polyline | CubicContour)[]): t is Polyline | CubicContour {
  return !Array.isArray(t);
}

function toPolyline(part: Polyline | CubicContour, tolerance: number | undefined): Polyline {
  if ('vertices' in part) return part;
  const tol = tolerance ?? DEFAULT_FLATNESS_FRACTION * boundsExtent(controlBounds(part.points));
  // A degenerate contour (all points equal) has extent 0: any positive tolerance flattens it.
  return flattenContour(part, tol > 0 ? tol : 1);
}
