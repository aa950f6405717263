// How two straight segments meet: apart, in contact (within a tolerance), or crossing.
// Reference: the segment-intersection test of Cormen, Leiserson, Rivest & Stein, "Introduction
// to Algorithms", §33.1 (SEGMENTS-INTERSECT), with Shewchuk's exact orientation predicate.

import { orient2d } from './orient2d.js';
import { pointSegmentDistanceSquared } from './point-segment-distance-squared.js';

/**
 * The relation of two segments at a distance tolerance τ:
 * - `'crossing'`: they cross transversally, robustly: each segment's end points lie strictly on
 *   opposite sides of the other segment's line, every one of the four farther than τ from that
 *   line (for τ = 0: the classic proper intersection);
 * - `'contact'`: not a robust crossing, but the segments come within τ of each other (touch,
 *   share an end point, overlap collinearly, or cross so close to an end point that moving
 *   points by τ could undo it);
 * - `'apart'`: farther than τ from each other.
 */
export type SegmentRelation = 'apart' | 'contact' | 'crossing';

/**
 * Classifies the segments ab and cd (see {@link SegmentRelation}).
 *
 *   o₁ = orient(a, b, c), o₂ = orient(a, b, d), o₃ = orient(c, d, a), o₄ = orient(c, d, b)
 *   crossing ⇔ o₁·o₂ < 0 ∧ o₃·o₄ < 0 ∧ |o₁|, |o₂| > τ·|ab| ∧ |o₃|, |o₄| > τ·|cd|
 *   contact  ⇔ ¬crossing ∧ dist(ab, cd) ≤ τ
 *
 * (|oᵢ| / |ab| is the distance of a point from the line ab.) Whether the segments touch at all
 * is decided with exact orientation signs ({@link orient2d}): a shared end point, an end point
 * on the other segment and a collinear overlap are contacts for every τ ≥ 0, however the
 * coordinates round. The distance test for disjoint segments (the least of the four end-point
 * to segment distances) is in floating point, which only matters for distances within a few
 * ulps of τ.
 *
 * Zero-length segments are points: they are never crossings, and in contact when within τ.
 *
 * Cost: O(1), four orientation predicates.
 *
 * @param ax - first segment, start x (user units)
 * @param ay - first segment, start y
 * @param bx - first segment, end x
 * @param by - first segment, end y
 * @param cx - second segment, start x
 * @param cy - second segment, start y
 * @param dx - second segment, end x
 * @param dy - second segment, end y
 * @param tolerance - τ ≥ 0, user units
 * @returns the relation
 * @see T. H. Cormen, C. E. Leiserson, R. L. Rivest, C. Stein, Introduction to Algorithms,
 *   3rd ed., §33.1, SEGMENTS-INTERSECT and ON-SEGMENT.
 */
export function classifySegmentPair(
  ax: number, ay: number, bx: number, by: number,
  cx: number, cy: number, dx: number, dy: number,
  tolerance: number,
): SegmentRelation {
  // Each segment in a canonical direction (lexicographically smaller end first), so that the
  // floating-point distance tests at exactly τ answer the same for either direction.
  if (ax > bx || (ax === bx && ay > by)) [ax, ay, bx, by] = [bx, by, ax, ay];
  if (cx > dx || (cx === dx && cy > dy)) [cx, cy, dx, dy] = [dx, dy, cx, cy];
  // Boxes farther apart than τ on either axis: apart.
  if (Math.min(ax, bx) - Math.max(cx, dx) > tolerance || Math.min(cx, dx) - Math.max(ax, bx) > tolerance) return 'apart';
  if (Math.min(ay, by) - Math.max(cy, dy) > tolerance || Math.min(cy, dy) - Math.max(ay, by) > tolerance) return 'apart';
  const o1 = orient2d(ax, ay, bx, by, cx, cy);
  const o2 = orient2d(ax, ay, bx, by, dx, dy);
  const o3 = orient2d(cx, cy, dx, dy, ax, ay);
  const o4 = orient2d(cx, cy, dx, dy, bx, by);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) {
    if (tolerance === 0) return 'crossing';
    const tab = tolerance * Math.sqrt((bx - ax) * (bx - ax) + (by - ay) * (by - ay));
    const tcd = tolerance * Math.sqrt((dx - cx) * (dx - cx) + (dy - cy) * (dy - cy));
    if (Math.abs(o1) > tab && Math.abs(o2) > tab && Math.abs(o3) > tcd && Math.abs(o4) > tcd) return 'crossing';
    return 'contact';
  }
  if (
    (o1 === 0 && inBox(ax, ay, bx, by, cx, cy)) || (o2 === 0 && inBox(ax, ay, bx, by, dx, dy)) ||
    (o3 === 0 && inBox(cx, cy, dx, dy, ax, ay)) || (o4 === 0 && inBox(cx, cy, dx, dy, bx, by))
  ) {
    return 'contact';
  }
  if (tolerance > 0) {
    const t2 = tolerance * tolerance;
    if (
      pointSegmentDistanceSquared(cx, cy, ax, ay, bx, by) <= t2 || pointSegmentDistanceSquared(dx, dy, ax, ay, bx, by) <= t2 ||
      pointSegmentDistanceSquared(ax, ay, cx, cy, dx, dy) <= t2 || pointSegmentDistanceSquared(bx, by, cx, cy, dx, dy) <= t2
    ) {
      return 'contact';
    }
  }
  return 'apart';
}

/** Whether p, known to be collinear with ab, lies on the closed segment ab (exact). */
function inBox(ax: number, ay: number, bx: number, by: number, px: number, py: number): boolean {
  return Math.min(ax, bx) <= px && px <= Math.max(ax, bx) && Math.min(ay, by) <= py && py <= Math.max(ay, by);
}
