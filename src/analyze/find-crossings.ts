// Where polylines cross themselves or each other, at a tolerance below which they only touch.

import type { Polyline } from '../shape/polyline.js';
import { closeSegmentPairs } from './close-segment-pairs.js';
import { resolveContacts } from './resolve-contacts.js';
import { buildSegmentSoup } from './segment-soup.js';
import type { Crossing } from './types.js';

/**
 * Every place where the polylines cross: a polyline crossing itself, or two polylines crossing
 * each other. Touching is not crossing.
 *
 * Tolerance policy, at distance τ:
 * 1. two edges that cross with all four end points farther than τ from the other edge's line
 *    are a crossing (one per such pair);
 * 2. edges that come within τ of each other otherwise are a contact: shared vertices, shared
 *    edges, collinear overlaps, curves that touch, and crossings within τ of a vertex. Runs of
 *    contacts are resolved by {@link resolveContacts}: a crossing when one polyline arrives on one
 *    side of the other and leaves on the other side (it passes through, e.g. at a vertex),
 *    a touching otherwise (it comes back to the side it came from);
 * 3. edges of one polyline joined by at most τ of that polyline are never compared (consecutive
 *    edges share a vertex; a loop smaller than τ is not a crossing).
 * So contacts within τ are never reported as crossings, and every crossing that survives
 * moving each vertex by less than τ/2 is. τ = 0 gives exact topology: only proper crossings and
 * sign changes across exact contacts count.
 *
 * Robustness: every "which side" decision uses the exact orientation predicate `orient2d`;
 * distances are compared with τ in floating point.
 *
 * Speed: edges are bucketed in a uniform grid (`closeSegmentPairs`), so the cost is about linear
 * in the number of edges for outlines; about 0.1–0.5 ms for a glyph's few thousand edges.
 *
 * @param polylines - the polylines (closed ones get their closing edge); not modified
 * @param tolerance - τ ≥ 0, user units
 * @returns new crossings, ordered by (first polyline, second polyline); within a pair the edge
 *   crossings in edge order, then the resolved contacts
 * @throws RangeError if `tolerance` is negative or not finite
 */
export function findCrossings(polylines: readonly Polyline[], tolerance: number): Crossing[] {
  if (!(tolerance >= 0 && Number.isFinite(tolerance))) {
    throw new RangeError(`findCrossings: tolerance must be a finite number ≥ 0, got ${String(tolerance)}`);
  }
  const soup = buildSegmentSoup(polylines);
  const pairs = closeSegmentPairs(soup, tolerance);
  const found = resolveContacts(soup, pairs, tolerance);
  const rank = (x: Crossing) => x.contours[0] * polylines.length + x.contours[1];
  return found.sort((x, y) => rank(x) - rank(y));
}
