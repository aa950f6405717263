// Clean-up of converted subpaths: zero-length segments and empty subpaths go, closed ones close exactly.
// Reference: docs/design.md §2.1 ("zero-length segments are dropped"); src/geom/tolerance.ts.

import type { CubicContour } from '../shape/types.js';
import { ZERO_LENGTH_RELATIVE_TOLERANCE } from '../geom/tolerance.js';
import type { RawSubpath } from './normalize-to-cubics.js';

/**
 * Removes degenerate geometry from converted subpaths and returns the final contours.
 *
 * 1. The path extent E is the larger side of the bounding box of all points (control points
 *    included) of the subpaths that have segments. The tolerance is
 *    τ = relativeTolerance · E (absolute, in user units).
 * 2. A segment is zero-length when its c1, c2 and end each lie within τ of the contour's
 *    current end point in both coordinates (max-norm); it is dropped. The current end point
 *    is that of the last kept segment, so dropped pieces cannot accumulate into a visible
 *    gap: the next kept segment simply starts there (moved by at most τ). A segment whose end
 *    equals its start but whose control points differ (a loop) is kept. Duplicate points
 *    (`L` to the current point) are zero-length segments.
 * 3. A subpath left with no segments is dropped: it draws nothing in SVG (a lone `M`, `M Z`).
 *    (Round line caps can paint a dot for a zero-length subpath; outlines have no caps.)
 * 4. A closed subpath gets its last end point set to its start point by copying the numbers,
 *    so it closes bit for bit even when a closing segment shorter than τ was dropped.
 *
 * Cost: O(points). The input is not modified.
 *
 * @param subpaths - output of `normalizeToCubics`, finite numbers only
 * @param relativeTolerance - fraction of the path extent under which a segment is zero-length;
 *   default {@link ZERO_LENGTH_RELATIVE_TOLERANCE}
 * @returns new contours, in path order
 * @see docs/design.md §2.1 (input normalisation).
 * @internal
 */
export function dropDegenerateSegments(
  subpaths: readonly RawSubpath[],
  relativeTolerance: number = ZERO_LENGTH_RELATIVE_TOLERANCE,
): CubicContour[] {
  const tol = relativeTolerance * extent(subpaths);
  const out: CubicContour[] = [];
  for (const sub of subpaths) {
    const p = sub.points;
    const kept = [p[0], p[1]];
    let ex = p[0];
    let ey = p[1];
    for (let k = 2; k + 6 <= p.length; k += 6) {
      const d = Math.max(
        Math.abs(p[k] - ex), Math.abs(p[k + 1] - ey),
        Math.abs(p[k + 2] - ex), Math.abs(p[k + 3] - ey),
        Math.abs(p[k + 4] - ex), Math.abs(p[k + 5] - ey),
      );
      if (d <= tol) continue;
      kept.push(p[k], p[k + 1], p[k + 2], p[k + 3], p[k + 4], p[k + 5]);
      ex = p[k + 4];
      ey = p[k + 5];
    }
    if (kept.length === 2) continue;
    if (sub.closed) {
      kept[kept.length - 2] = kept[0];
      kept[kept.length - 1] = kept[1];
    }
    out.push({ closed: sub.closed, points: kept });
  }
  return out;
}

/**
 * Larger side of the bounding box of the points of all subpaths with segments; 0 if none.
 * Computed from halved coordinates so that it cannot overflow for finite input.
 */
function extent(subpaths: readonly RawSubpath[]): number {
  let minX = Infinity;
  let minY = Infinity;
  let maxX = -Infinity;
  let maxY = -Infinity;
  for (const sub of subpaths) {
    const p = sub.points;
    if (p.length < 8) continue;
    for (let k = 0; k < p.length; k += 2) {
      if (p[k] < minX) minX = p[k];
      if (p[k] > maxX) maxX = p[k];
      if (p[k + 1] < minY) minY = p[k + 1];
      if (p[k + 1] > maxY) maxY = p[k + 1];
    }
  }
  if (minX > maxX) return 0;
  const half = Math.max(maxX / 2 - minX / 2, maxY / 2 - minY / 2);
  return Number.isFinite(2 * half) ? 2 * half : Number.MAX_VALUE;
}
