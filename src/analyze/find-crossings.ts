// Where polylines cross themselves or each other, at a tolerance below which they only touch.
// Reference: exact predicates after J. R. Shewchuk (1997); uniform-grid pair search after
// W. R. Franklin et al. (1989) and C. Ericson (2005), with a box tree (Ericson §6) where the
// edges are unevenly spread; contact classification after the
// degenerate-case handling of polygon clippers (Greiner & Hormann 1998; Foster, Hormann & Popa
// 2019).

import type { Polyline } from '../shape/polyline.js';
import { closeSegmentPairs, type PairSearchWork } from './close-segment-pairs.js';
import { DEFAULT_CONTACT_SEARCH, resolveContacts, type ContactWork } from './resolve-contacts.js';
import { buildSegmentSoup } from './segment-soup.js';
import type { Crossing } from './types.js';

/**
 * Every place where the polylines cross: a polyline crossing itself, or two polylines crossing
 * each other. Touching is not crossing.
 *
 * Tolerance policy, at distance τ:
 * 1. two edges that cross with all four end points farther than τ from the other edge's line
 *    are a crossing, one per such pair;
 * 2. edges that come within τ of each other otherwise are a contact: shared vertices, shared
 *    or overlapping edges, curves that touch, crossings within τ of a vertex. Contacts whose
 *    stretches meet form a run (absorbing edge crossings within τ of it), and a run is a
 *    crossing only if one polyline passes from one side of the other to the other side there
 *    ({@link resolveContacts}: for two polylines of which one is closed, by the closed one's
 *    exact winding number on either side of the run; for a polyline meeting itself, by the
 *    side of its other stretch). A touching — coming back to the side it came from — never
 *    counts, however the coordinates round;
 * 3. edges of one polyline joined by at most τ of that polyline are never compared (consecutive
 *    edges share a vertex; a loop smaller than τ is not a crossing).
 * Consequences: two closed polylines always cross an even number of times; shapes that touch
 * are clean; a crossing counts whenever the edges there pass each other by more than τ.
 * τ = 0 gives exact topology (only proper crossings, and sign changes across exact contacts).
 *
 * Robustness: every side decision uses the exact orientation predicate `orient2d`; distances
 * are compared with τ in floating point.
 *
 * Speed: close edge pairs come from a uniform grid, or a tree of boxes where the edges are
 * unevenly spread (`closeSegmentPairs`), and contacts are joined into runs by a sweep along the
 * polylines (`resolveContacts`), so the cost is about linear in the number of edges for
 * outlines, never a test of every pair: some 40 µs for the few hundred edges of a glyph frame,
 * about 0.1 ms for a thousand, some 0.1 s for a hundred thousand. Bounded where contacts pile
 * up: a group of close pairs too deep for the sweep's budget (one contour lying on itself over
 * thousands of overlapping edges) counts as one crossing at its first contact.
 *
 * @param polylines - the polylines (closed ones get their closing edge); not modified
 * @param tolerance - τ ≥ 0, user units
 * @param work - if given, the work done is added to it (for tests of the cost)
 * @returns new crossings, ordered by (first polyline, second polyline); within a pair the edge
 *   crossings in edge order, then those found at contact runs
 * @throws RangeError if `tolerance` is negative or not finite
 * @see J. R. Shewchuk, "Adaptive Precision Floating-Point Arithmetic and Fast Robust Geometric
 *   Predicates", Discrete & Computational Geometry 18(3), 1997.
 * @see E. L. Foster, K. Hormann & R. T. Popa, "Clipping simple polygons with degenerate
 *   intersections", Computers & Graphics: X 2, 2019 (touching versus crossing at shared points).
 */
export function findCrossings(polylines: readonly Polyline[], tolerance: number, work?: CrossingWork): Crossing[] {
  if (!(tolerance >= 0 && Number.isFinite(tolerance))) {
    throw new RangeError(`findCrossings: tolerance must be a finite number ≥ 0, got ${String(tolerance)}`);
  }
  const soup = buildSegmentSoup(polylines);
  const pairs = closeSegmentPairs(soup, tolerance, work);
  const found = resolveContacts(soup, pairs, tolerance, DEFAULT_CONTACT_SEARCH, work);
  const rank = (x: Crossing) => x.contours[0] * polylines.length + x.contours[1];
  return found.sort((x, y) => rank(x) - rank(y));
}

/** The work done by {@link findCrossings}: the pair search's and the contacts'. */
export interface CrossingWork extends PairSearchWork, ContactWork {}
