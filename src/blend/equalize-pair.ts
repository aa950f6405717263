// A correspondence made into knots: both splines of a pair get one knot structure (or, for a
// contour without a partner, the collapsed spline with its own knots).

import type { BSpline } from '../bspline/bspline.js';
import { buildSpanTable } from '../bspline/build-span-table.js';
import { rotateClosedSpline } from '../bspline/rotate-closed-spline.js';
import type { PairCorrespondence } from '../correspond/correspond-pair.js';
import type { PreparedContour } from '../prepare/prepare-contour.js';
import { equalizeSplines } from './equalize-splines.js';
import { pathToBlocks } from './path-to-blocks.js';

/**
 * Turns a correspondence into two splines with identical knot structure: each closed spline is
 * re-cut at its starting knot, the path becomes blocks (the block rule), and the knots the
 * blocks require are inserted. Both curves are exactly unchanged.
 */
export function equalizePair(a: PreparedContour, b: PreparedContour, c: PairCorrespondence): [BSpline, BSpline] {
  const sa = a.closed && c.startA > 0 ? rotateClosedSpline(a.spline, a.table.u[c.startA]) : a.spline;
  const sb = b.closed && c.startB > 0 ? rotateClosedSpline(b.spline, b.table.u[c.startB]) : b.spline;
  const ta = sa === a.spline ? a.table : buildSpanTable(sa, a.closed);
  const tb = sb === b.spline ? b.table : buildSpanTable(sb, b.closed);
  const blocks = pathToBlocks(ta, tb, c.nodes, c.moves);
  return equalizeSplines(sa, sb, blocks);
}

/**
 * The spline of a contour collapsed to the point p: the same knots, every control point at p.
 * With `keep` (a unit direction), collapsed onto the line through p along it instead: each
 * control point moved to p + ((P − p)·keep)·keep, so that the blend shortens the contour along
 * the other direction and keeps its extent along `keep` (a band's width). The collapsed end has
 * no area either way; the player does not draw it.
 */
export function collapsedSpline(s: BSpline, p: readonly [number, number], keep?: readonly [number, number]): BSpline {
  const points = new Array<number>(s.points.length);
  for (let i = 0; i < points.length; i += 2) {
    if (keep) {
      const d = (s.points[i] - p[0]) * keep[0] + (s.points[i + 1] - p[1]) * keep[1];
      points[i] = p[0] + d * keep[0];
      points[i + 1] = p[1] + d * keep[1];
    } else {
      points[i] = p[0];
      points[i + 1] = p[1];
    }
  }
  return { knots: [...s.knots], points };
}
