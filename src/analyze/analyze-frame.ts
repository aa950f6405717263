// The checks of "How blends will be judged" on one set of contours: crossings, filled area,
// orientation of outlines and holes.

import { boundsExtent, controlBounds } from '../shape/control-bounds.js';
import { flattenContour } from '../shape/flatten-contour.js';
import type { Polyline } from '../shape/polyline.js';
import { signedArea } from '../shape/signed-area.js';
import type { CubicContour } from '../shape/types.js';
import { resolveFillRule, resolveTolerance, type AnalyzeFrameOptions } from './analyze-options.js';
import { findCrossings } from './find-crossings.js';
import type { Crossing, FrameAnalysis } from './types.js';

/**
 * Analyses one frame (or any set of cubic contours with their nesting depths):
 *
 * - crossings: each contour is flattened adaptively to within τ = tolerance × extent
 *   (`flattenContour`), and the polylines are tested for self-crossings and crossings between
 *   any two contours by `findCrossings` at 2τ, so that contacts (shared vertices and edges,
 *   touching parts, and crossings no deeper than the flattening error of both curves) are not
 *   crossings;
 * - overlaps: with `fillRule: 'nonzero'`, a crossing between two different closed contours
 *   that both have the outline orientation (sign of their area = `orientation`, neither
 *   collapsed) is an overlap: what is painted is their union, the way designers build an X from
 *   two bars. Overlaps are listed apart (`overlaps`, `overlapCrossings`) and leave the frame
 *   clean. Still defects: a contour crossing itself, contours of opposite orientation crossing
 *   (an outline crossing a hole, or a reversed outline: the overlap is unpainted), and two
 *   holes crossing (where both are, the winding number is that of a painted region again: an
 *   island appears). Under 'evenodd' (and when no fill rule is given) every crossing is a
 *   defect: there any two contours' overlap is unpainted. The depths stay the caller's (for a
 *   frame of a document, the document's): overlapping outlines are both outlines;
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
 * @param options - resolution, extent, outline orientation and fill rule (see {@link AnalyzeFrameOptions})
 * @returns a new analysis
 * @throws RangeError if `depths` does not give a non-negative integer per contour, or for bad options
 */
export function analyzeFrame(
  contours: readonly CubicContour[], depths: readonly number[], options: AnalyzeFrameOptions = {},
): FrameAnalysis {
  const o = resolveFrameOptions(contours, depths, options);
  return analyzeFlattened(contours, flattenFrame(contours, o.tau), depths, o);
}

/** The checked options of {@link analyzeFrame}. */
export interface ResolvedFrameOptions {
  /** τ, user units. */
  readonly tau: number;
  readonly orientation: 1 | -1 | undefined;
  readonly fillRule: 'nonzero' | 'evenodd' | undefined;
  /**
   * The contours are stroked centre lines: what is painted is the union of the strokes, so two
   * different lines crossing is an overlap, as two outlines of one orientation under nonzero;
   * a line crossing itself stays a defect.
   */
  readonly strokes?: boolean;
  /**
   * Which layer each contour paints in (absent: one layer). Under nonzero, layers that are each
   * well wound (outlines one way, their holes the other) paint their union, whatever lies over
   * what: a crossing between contours of different layers, neither wound against its depth nor
   * collapsed, is an overlap. A blend's still common ink (`ink: 'shared'`, docs/design.md §6.8)
   * is a layer of its own under the moving contours, so a moving hole that passes over it is no
   * defect: the winding there is the still outline's plus the moving outline's minus the hole's.
   */
  readonly layers?: readonly number[];
  /**
   * Contours left out of the crossing search (absent: none): a blend's still common ink, the
   * same at every frame, whose crossings among themselves the ends show, and whose crossings
   * with the moving contours are overlaps (`layers`). Their areas and orientations still count.
   */
  readonly still?: readonly boolean[];
}

/**
 * Checks the depths and options of {@link analyzeFrame}.
 *
 * @throws RangeError if `depths` does not give a non-negative integer per contour, or for bad options
 */
export function resolveFrameOptions(
  contours: readonly CubicContour[], depths: readonly number[], options: AnalyzeFrameOptions,
): ResolvedFrameOptions {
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
  const orientation = options.orientation;
  if (orientation !== undefined && orientation !== 1 && orientation !== -1) {
    throw new RangeError(`option "orientation" must be 1 or -1, got ${String(orientation)}`);
  }
  return { tau: fraction * extent, orientation, fillRule: resolveFillRule(options.fillRule) };
}

/** The contours flattened to τ, as the analysis tests them (and the ink scan may reuse them). */
export function flattenFrame(contours: readonly CubicContour[], tau: number): Polyline[] {
  return contours.map((c) =>
    c.points.length >= 2 ? flattenContour(c, tau) : { closed: c.closed, vertices: [] });
}

/**
 * {@link analyzeFrame} on contours already flattened by {@link flattenFrame} at the options' τ.
 *
 * @param contours - the contours
 * @param polylines - `flattenFrame(contours, o.tau)`
 * @param depths - checked depths
 * @param o - from {@link resolveFrameOptions}
 */
export function analyzeFlattened(
  contours: readonly CubicContour[], polylines: readonly Polyline[], depths: readonly number[], o: ResolvedFrameOptions,
): FrameAnalysis {
  const tau = o.tau;
  const still = o.still;
  const found = findCrossings(still ? polylines.map((p, i) => (still[i] ? { closed: p.closed, vertices: [] } : p)) : polylines, 2 * tau);

  const areas = contours.map((c) => signedArea(c));
  let outlineArea = 0;
  contours.forEach((c, i) => {
    if (c.closed && depths[i] % 2 === 0) outlineArea += areas[i];
  });
  const orientation = o.orientation ?? (outlineArea < 0 ? -1 : 1);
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

  // Under nonzero, two closed contours that both wind like the outlines (and are not collapsed)
  // paint their union where they overlap: their crossings are overlaps, not defects.
  const paints = (i: number) => contours[i].closed && Math.abs(areas[i]) > tau * tau && Math.sign(areas[i]) === orientation;
  const layers = o.fillRule === 'nonzero' ? o.layers : undefined;
  const wound = (i: number) => contours[i].closed && Math.abs(areas[i]) > tau * tau && Math.sign(areas[i]) === (depths[i] % 2 === 0 ? orientation : -orientation);
  const crossings: Crossing[] = [];
  const overlapCrossings: Crossing[] = [];
  let selfCrossings = 0;
  for (const x of found) {
    const [i, j] = x.contours;
    if (i === j) {
      selfCrossings++;
      crossings.push(x);
    } else if (o.strokes || (o.fillRule === 'nonzero' && paints(i) && paints(j)) || (layers && layers[i] !== layers[j] && wound(i) && wound(j))) {
      overlapCrossings.push(x);
    } else {
      crossings.push(x);
    }
  }
  let edges = 0;
  for (const p of polylines) edges += Math.max(0, p.vertices.length / 2 - 1);
  return {
    clean: crossings.length === 0,
    fillRule: o.fillRule ?? 'evenodd',
    selfCrossings,
    mutualCrossings: crossings.length - selfCrossings,
    overlaps: overlapCrossings.length,
    crossings,
    overlapCrossings,
    area: orientation * sum,
    areas,
    flipped,
    collapsed,
    edges,
  };
}
