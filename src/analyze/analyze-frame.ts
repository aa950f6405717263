// The checks of "How blends will be judged" on one set of contours: crossings, filled area,
// orientation of outlines and holes.

import { boundsExtent, controlBounds } from '../shape/control-bounds.js';
import { flattenContour } from '../shape/flatten-contour.js';
import type { Polyline } from '../shape/polyline.js';
import { signedArea } from '../shape/signed-area.js';
import type { CubicContour } from '../shape/types.js';
import { resolveTolerance, type AnalyzeFrameOptions } from './analyze-options.js';
import { findCrossings } from './find-crossings.js';
import type { FrameAnalysis } from './types.js';

/**
 * Analyses one frame (or any set of cubic contours with their nesting depths):
 *
 * - crossings: each contour is flattened adaptively to within τ = tolerance × extent
 *   (`flattenContour`), and the polylines are tested for self-crossings and crossings between
 *   any two contours by `findCrossings` at 2τ, so that contacts (shared vertices and edges,
 *   touching parts, and crossings no deeper than the flattening error of both curves) are not
 *   crossings;
 * - area: the exact signed area of every closed contour (`signedArea`), and the frame's filled
 *   area `orientation · Σ areas` (for contours that do not cross, outlines add and holes
 *   subtract: the drawn area under either fill rule);
 * - orientation: a closed contour should have the sign `orientation · (−1)^depth` (outlines
 *   one way, holes the other). A contour with |area| ≤ τ² is `collapsed` (a point, e.g. a hole
 *   growing from nothing at its degenerate end) and has no orientation; any other contour with
 *   the wrong sign is `flipped`.
 *
 * Open contours enclose nothing: they are tested for crossings only.
 *
 * Cost: O(control points + edges) for outlines (see `findCrossings`); well under a millisecond
 * for a glyph.
 *
 * @param contours - the contours, e.g. `frameContours(doc, t)`; not modified
 * @param depths - nesting depth of each contour (0 outline, 1 hole, 2 island, …), e.g. the
 *   document's `contours[i].depth`
 * @param options - resolution, extent and outline orientation (see {@link AnalyzeFrameOptions})
 * @returns a new analysis
 * @throws RangeError if `depths` does not give a non-negative integer per contour, or for bad options
 */
export function analyzeFrame(
  contours: readonly CubicContour[], depths: readonly number[], options: AnalyzeFrameOptions = {},
): FrameAnalysis {
  if (!Array.isArray(depths) || depths.length !== contours.length) {
    throw new RangeError(`analyzeFrame: expected one depth per contour (${contours.length}), got ${Array.isArray(depths) ? depths.length : String(depths)}`);
  }
  depths.forEach((d, i) => {
    if (!Number.isInteger(d) || d < 0) throw new RangeError(`analyzeFrame: depths[${i}] must be an integer ≥ 0, got ${String(d)}`);
  });
  const fraction = resolveTolerance(options.tolerance);
  let extent = options.extent;
  if (extent === undefined) {
    const all: number[] = [];
    for (const c of contours) for (const v of c.points) all.push(v);
    extent = boundsExtent(controlBounds(all)) || 1;
  } else if (typeof extent !== 'number' || !(extent > 0) || !Number.isFinite(extent)) {
    throw new RangeError(`option "extent" must be a positive finite number, got ${String(extent)}`);
  }
  const orientationOption = options.orientation;
  if (orientationOption !== undefined && orientationOption !== 1 && orientationOption !== -1) {
    throw new RangeError(`option "orientation" must be 1 or -1, got ${String(orientationOption)}`);
  }
  const tau = fraction * extent;

  const polylines: Polyline[] = contours.map((c) =>
    c.points.length >= 2 ? flattenContour(c, tau) : { closed: c.closed, vertices: [] });
  const crossings = findCrossings(polylines, 2 * tau);
  let selfCrossings = 0;
  for (const x of crossings) if (x.contours[0] === x.contours[1]) selfCrossings++;

  const areas = contours.map((c) => signedArea(c));
  let outlineArea = 0;
  contours.forEach((c, i) => {
    if (c.closed && depths[i] % 2 === 0) outlineArea += areas[i];
  });
  const orientation = orientationOption ?? (outlineArea < 0 ? -1 : 1);
  let sum = 0;
  const flipped: number[] = [];
  const collapsed: number[] = [];
  contours.forEach((c, i) => {
    if (!c.closed) return;
    sum += areas[i];
    if (!(Math.abs(areas[i]) > tau * tau)) {
      collapsed.push(i);
      return;
    }
    const expected = depths[i] % 2 === 0 ? orientation : -orientation;
    if (Math.sign(areas[i]) !== expected) flipped.push(i);
  });
  let edges = 0;
  for (const p of polylines) edges += Math.max(0, p.vertices.length / 2 - 1);
  return {
    clean: crossings.length === 0,
    selfCrossings,
    mutualCrossings: crossings.length - selfCrossings,
    crossings,
    area: orientation * sum,
    areas,
    flipped,
    collapsed,
    edges,
  };
}
