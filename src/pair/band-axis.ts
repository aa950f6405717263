// The axis a straight band keeps while it vanishes: a designer draws a slash, a bar or a dash
// in and out along its length at its own width, not as a shrinking copy (a copy scaled by s is
// s times as thin, so a line icon's slash starts as a hairline and its weight drifts).

import { flattenContour } from '../shape/flatten-contour.js';
import type { PreparedContour } from '../prepare/prepare-contour.js';

/**
 * A band is at least this many widths long (its extent along its major axis, √(12·I_major), over
 * its width w = 2·area/perimeter): shorter parts (a dot, a badge, a square) shrink as they are.
 */
const MIN_BAND_LENGTH = 3;

/**
 * …and straight: its extent across the major axis, √(12·I_minor), at most this many widths (a
 * straight band of width w spans w, about 1.2 w as 2·area/perimeter counts a 5 : 1 bar; an arc,
 * an L or a ring spans more and keeps the uniform scaling, under which it cannot leave its own
 * footprint).
 */
const MAX_BAND_SPREAD = 1.5;

/**
 * The unit direction across a straight band (its minor principal axis), or null when the
 * contour is not one. A vanishing band collapses onto the line through its point along this
 * direction: every control point moves parallel to the band's length, so each frame is the band
 * shortened about that line, at full width (equalize-pair.ts collapsedSpline). Principal axes
 * from the second moments of the flattened outline's area (Green's theorem, exact for the
 * polygon).
 */
export function bandAxis(c: PreparedContour): [number, number] | null {
  if (!c.closed) return null;
  const b = c.bounds;
  const size = Math.max(b.maxX - b.minX, b.maxY - b.minY);
  if (!(size > 0)) return null;
  const v = flattenContour(c.cubics, size * 1e-3).vertices;
  const n = v.length / 2;
  if (n < 3) return null;
  // Centred on the first vertex, for precision.
  const ox = v[0], oy = v[1];
  let a = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0, per = 0;
  for (let i = 0; i < n; i++) {
    const j = (i + 1) % n;
    const x0 = v[2 * i] - ox, y0 = v[2 * i + 1] - oy, x1 = v[2 * j] - ox, y1 = v[2 * j + 1] - oy;
    const cr = x0 * y1 - x1 * y0;
    a += cr;
    sx += (x0 + x1) * cr;
    sy += (y0 + y1) * cr;
    sxx += (x0 * x0 + x0 * x1 + x1 * x1) * cr;
    syy += (y0 * y0 + y0 * y1 + y1 * y1) * cr;
    sxy += (x0 * y1 + 2 * x0 * y0 + 2 * x1 * y1 + x1 * y0) * cr;
    per += Math.hypot(x1 - x0, y1 - y0);
  }
  a /= 2;
  if (!(Math.abs(a) > 0) || !(per > 0)) return null;
  const cx = sx / (6 * a), cy = sy / (6 * a);
  // Central second moments (divided by the area).
  const ixx = sxx / (12 * a) - cx * cx, iyy = syy / (12 * a) - cy * cy, ixy = sxy / (24 * a) - cx * cy;
  // The major axis is the eigenvector of the larger eigenvalue of [[ixx, ixy], [ixy, iyy]].
  const angle = 0.5 * Math.atan2(2 * ixy, ixx - iyy);
  const mx = Math.cos(angle), my = Math.sin(angle);
  const width = (2 * Math.abs(a)) / per;
  // The extents along and across the axes as a rectangle of the same second moments would have
  // them (√(12·I): exactly L and w for an L × w rectangle): a piece's foot, such as the seam
  // overlap of an ink piece (shared-ink.ts), widens it a little, an arc or an L a lot.
  const mean = (ixx + iyy) / 2, dev = Math.hypot((ixx - iyy) / 2, ixy);
  const length = Math.sqrt(12 * (mean + dev)), spread = Math.sqrt(12 * Math.max(0, mean - dev));
  if (length < MIN_BAND_LENGTH * width || spread > MAX_BAND_SPREAD * width) return null;
  return [-my, mx];
}
