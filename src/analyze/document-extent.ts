// The size of a blend document: what the relative tolerances of the analysis are relative to.

import type { BlendDocumentV1 } from '../format/types.js';

/**
 * The larger side of the bounding box of every control point of both ends of a document.
 *
 * The B-spline control points contain the curves (convex-hull property), so this bounds every
 * frame of the linear vertex path too (each frame's control points are convex combinations of
 * the ends'). Cost: O(control points).
 *
 * @param doc - the document
 * @returns max(width, height) ≥ 0, user units (0 for a document that is a single point)
 * @see G. Farin, Curves and Surfaces for CAGD, 5th ed., §4.2 (convex hull property).
 */
export function documentExtent(doc: BlendDocumentV1): number {
  let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
  for (const c of doc.contours) {
    for (const p of [c.from.points, c.to.points]) {
      for (let i = 0; i + 1 < p.length; i += 2) {
        const x = p[i], y = p[i + 1];
        if (x < minX) minX = x;
        if (x > maxX) maxX = x;
        if (y < minY) minY = y;
        if (y > maxY) maxY = y;
      }
    }
  }
  const e = Math.max(maxX - minX, maxY - minY);
  return e > 0 ? e : 0;
}
