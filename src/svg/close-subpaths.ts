// Fill semantics: a renderer fills every subpath as if it were closed, so a filled blend must
// close the subpaths that path data leaves open (Material Design Icons, for one, omit many `Z`s).

import type { CubicContour } from '../shape/types.js';
import { lineToCubic } from './line-to-cubic.js';

/**
 * Every contour closed as SVG and canvas fill it (SVG 2 §9.3: filling "implicitly closes" open
 * subpaths): an open contour whose end differs from its start gets the implicit closing line as
 * a real segment (a degree-elevated line, exactly what `Z` would have added); its last point is
 * then its first, bit for bit. Closed contours are returned as they are.
 *
 * For path data, `parsePath(d, { closeSubpaths: true })` does this before parsing drops
 * zero-length segments, and so agrees with `parsePath` of the data with every `Z` written.
 *
 * @returns new contours where something changed, the same objects elsewhere; the input is not modified
 */
export function closeSubpaths<T extends CubicContour>(contours: readonly T[]): Array<T | CubicContour> {
  return contours.map((c) => (c.closed ? c : { closed: true, points: closedPoints(c.points) }));
}

/** The points of an open contour with its closing segment (if its ends differ) and an exact seam. */
export function closedPoints(p: readonly number[]): number[] {
  const points = p.slice();
  const n = p.length;
  if (p[n - 2] !== p[0] || p[n - 1] !== p[1]) lineToCubic(points, p[n - 2], p[n - 1], p[0], p[1]);
  points[points.length - 2] = p[0];
  points[points.length - 1] = p[1];
  return points;
}
