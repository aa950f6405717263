// The contours of a blend document at time t, on the core side (the player has its own,
// allocation-free version): for analysis, tests and contact sheets.

import type { BSpline } from '../bspline/bspline.js';
import { splineToCubics } from '../bspline/spline-to-cubics.js';
import type { BlendDocumentV1, ContourPairV1 } from '../format/types.js';
import type { CubicContour } from '../shape/types.js';
// The player's intrinsic path is dependency-free; sharing it keeps analysis and drawing equal.
import { intrinsic } from '../motion/intrinsic.js';

/**
 * The B-spline of one contour pair at time t: knots interpolated linearly,
 * k(t) = (1 − t)·k⁰ + t·k¹, and control points along the contour's vertex path — linearly,
 * P(t) = (1 − t)·P⁰ + t·P¹ (paper §6), or intrinsically (SG93, the same function the player's
 * `shapeblend/player/intrinsic` uses). t is clamped to [0, 1]; t = 0 and t = 1 return the
 * stored ends themselves.
 */
export function splineAt(pair: ContourPairV1, t: number): BSpline {
  t = localTime(pair, t);
  if (!(t > 0)) return pair.from;
  if (t >= 1) return pair.to;
  const a = pair.from;
  const b = pair.to;
  const s = 1 - t;
  let points: number[];
  if (pair.path === 'intrinsic') {
    const out = new Float64Array(a.points.length);
    intrinsic(out, a.points, b.points, t, pair.closed);
    points = Array.from(out);
  } else {
    points = a.points.map((p, i) => s * p + t * b.points[i]);
  }
  return { knots: a.knots.map((k, i) => s * k + t * b.knots[i]), points };
}

/**
 * A contour's own time at document time t: u = clamp((t − t₀)/(t₁ − t₀), 0, 1) over its
 * `time` [t₀, t₁] (absent: u = t). NaN counts as 0, as in the player.
 */
export function localTime(pair: ContourPairV1, t: number): number {
  const [a, b] = pair.time ?? [0, 1];
  const u = (t - a) / (b - a);
  return u > 0 ? (u < 1 ? u : 1) : 0;
}

/**
 * Every contour of the blend at time t, as cubic contours (degenerate spans skipped). A contour
 * at an end where it is not drawn (it appears or vanishes: `source` null there) is a point, as
 * the player draws nothing there: its collapsed end may be a line (a band collapsed across its
 * length, equalize-pair.ts collapsedSpline) that must not count as a crossing or as ink.
 */
export function frameContours(doc: BlendDocumentV1, t: number): CubicContour[] {
  return doc.contours.map((c) => {
    const s = splineAt(c, t);
    const u = localTime(c, t);
    const hidden = (u === 0 && c.source?.from === null) || (u === 1 && c.source?.to === null);
    if (!hidden) return splineToCubics(s, c.closed);
    const points = s.points.map((_, i) => s.points[i % 2]);
    return splineToCubics({ knots: s.knots, points }, c.closed);
  });
}
