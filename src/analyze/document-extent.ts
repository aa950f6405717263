// The size of a blend document: what the relative tolerances of the analysis are relative to.

import type { BlendDocumentV1 } from '../format/types.js';
import { boundsExtent, controlBounds } from '../shape/control-bounds.js';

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
  const all: number[] = [];
  for (const c of doc.contours) {
    for (const v of c.from.points) all.push(v);
    for (const v of c.to.points) all.push(v);
  }
  return boundsExtent(controlBounds(all));
}
