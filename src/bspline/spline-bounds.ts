// Tight axis-aligned bounding box of a cubic B-spline curve (not of its control polygon).
// Reference: extrema of each Bézier piece where a coordinate's derivative vanishes (G. Farin,
// Curves and Surfaces for CAGD, 5th ed., 2002, §4.3).

import { cubicPoint } from '../geom/cubic.js';
import { solveQuadratic } from '../geom/roots.js';
import type { BSpline } from './bspline.js';
import { spanIndices, spanToCubic } from './spline-to-cubics.js';

/** An axis-aligned box. */
export interface Bounds {
  readonly minX: number;
  readonly minY: number;
  readonly maxX: number;
  readonly maxY: number;
}

/**
 * The tight bounding box of the curve.
 *
 *   over every span's Bézier: its end points and its points at the roots in (0, 1) of
 *   x′(t) = 0 and y′(t) = 0 (each a quadratic in t)
 *
 * @param spline - the B-spline
 * @returns a new Bounds
 * @throws RangeError if the domain is empty
 * @see G. Farin, Curves and Surfaces for CAGD, 5th ed., 2002, §4.3.
 */
export function splineBounds(spline: BSpline): Bounds {
  const spans = spanIndices(spline);
  if (spans.length === 0) throw new RangeError('splineBounds: empty domain');
  let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
  const add = (p: readonly number[]) => {
    minX = Math.min(minX, p[0]);
    maxX = Math.max(maxX, p[0]);
    minY = Math.min(minY, p[1]);
    maxY = Math.max(maxY, p[1]);
  };
  for (const j of spans) {
    const c = spanToCubic(spline, j);
    add([c[0], c[1]]);
    add([c[6], c[7]]);
    for (let axis = 0; axis < 2; axis++) {
      const h0 = c[2 + axis] - c[axis], h1 = c[4 + axis] - c[2 + axis], h2 = c[6 + axis] - c[4 + axis];
      for (const t of solveQuadratic(h0 - 2 * h1 + h2, 2 * (h1 - h0), h0)) if (t > 0 && t < 1) add(cubicPoint(c, t));
    }
  }
  return { minX, minY, maxX, maxY };
}

/**
 * The extent of the curve: the larger side of its tight bounding box (the paper's "width of a box
 * bounding the B-spline", used to scale L_max and tolerances).
 *
 *   max(maxX − minX, maxY − minY)
 *
 * @param spline - the B-spline
 * @returns the extent in the curve's units (0 for a point)
 * @see T. W. Sederberg & E. Greenwood, "Shape blending of 2-D piecewise curves", 1995, §5.
 */
export function splineExtent(spline: BSpline): number {
  const b = splineBounds(spline);
  return Math.max(b.maxX - b.minX, b.maxY - b.minY);
}
