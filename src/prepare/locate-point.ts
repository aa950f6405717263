// The point of a shape's contours nearest to a given point (for anchors).

import { evaluateAt } from '../bspline/evaluate-at.js';
import type { PreparedContour } from './prepare-contour.js';

/** Where a point falls on a shape: which contour, at which parameter, how far away. */
export interface ContourLocation {
  readonly contour: number;
  readonly u: number;
  readonly distance: number;
}

/**
 * The nearest point to (x, y) over all contours: 16 samples per span, then golden-section
 * refinement on the bracketing samples (distance is unimodal there for all but pathological
 * spans; the sampling alone is within 1/16 of a span).
 */
export function locatePoint(contours: readonly PreparedContour[], x: number, y: number): ContourLocation {
  let best: ContourLocation = { contour: -1, u: 0, distance: Infinity };
  const dist = (c: PreparedContour, u: number) => {
    const [px, py] = evaluateAt(c.spline, u);
    return Math.hypot(px - x, py - y);
  };
  for (let ci = 0; ci < contours.length; ci++) {
    const c = contours[ci];
    const us = c.table.u;
    for (let r = 0; r + 1 < us.length; r++) {
      const lo = us[r];
      const hi = us[r + 1];
      for (let k = 0; k <= 16; k++) {
        const u = lo + ((hi - lo) * k) / 16;
        const d = dist(c, u);
        if (d < best.distance) best = { contour: ci, u, distance: d };
      }
    }
  }
  if (best.contour < 0) return best;
  const c = contours[best.contour];
  const us = c.table.u;
  // Refine within one sample step either side (clamped to the domain).
  let r = 0;
  while (r + 2 < us.length && us[r + 1] < best.u) r++;
  const step = (us[r + 1] - us[r]) / 16;
  let a = Math.max(us[0], best.u - step);
  let b = Math.min(us[us.length - 1], best.u + step);
  const g = (Math.sqrt(5) - 1) / 2;
  for (let it = 0; it < 40; it++) {
    const m1 = b - g * (b - a);
    const m2 = a + g * (b - a);
    if (dist(c, m1) < dist(c, m2)) b = m2;
    else a = m1;
  }
  const u = (a + b) / 2;
  const d = dist(c, u);
  return d < best.distance ? { contour: best.contour, u, distance: d } : best;
}
