// One contour made ready for the correspondence search: oriented, converted to a B-spline,
// refined with soft knots, measured.

import type { BSpline } from '../bspline/bspline.js';
import { evaluateAt } from '../bspline/evaluate-at.js';
import { buildSpanTable } from '../bspline/build-span-table.js';
import { insertSoftKnots } from '../bspline/insert-soft-knots.js';
import { insertKnots } from '../bspline/insert-knot.js';
import type { SpanTable } from '../bspline/span-table.js';
import { splineFromCubics } from '../bspline/spline-from-cubics.js';
import type { Contour, CubicContour } from '../shape/types.js';
import { controlBounds, type Bounds } from '../shape/control-bounds.js';

/** A contour with everything the search and the pairing need. */
export interface PreparedContour {
  /** Index of the contour in its shape. */
  readonly index: number;
  readonly closed: boolean;
  readonly depth: number;
  readonly parent: number;
  /** The contour's cubics, reoriented if needed (see `prepareContour`). */
  readonly cubics: CubicContour;
  /** Whether the contour was reversed to get its canonical orientation. */
  readonly reversed: boolean;
  /** Its B-spline after soft knots. */
  readonly spline: BSpline;
  readonly table: SpanTable;
  /** Total arc length. */
  readonly length: number;
  /** Area centroid for closed contours (arc-length centroid of the control polygon for open). */
  readonly centroid: readonly [number, number];
  readonly bounds: Bounds;
  /** |signed area|. */
  readonly area: number;
  /**
   * Position of each distinct knot of `table` (R + 1 points, interleaved), relative to the
   * centroid and divided by the contour's RMS radius about it: where a knot sits on the contour,
   * independent of the contour's place and size (for the travel term).
   */
  readonly knotPositions: Float64Array;
  /** The soft-knot length it was prepared with (0: none). */
  readonly softKnotLength: number;
}

/**
 * Prepares one contour of a shape.
 *
 * Orientation: closed contours of even depth (outlines) are made to have positive signed area,
 * odd depth (holes) negative, so that every pair of corresponding contours turns the same way
 * (the kink signs and turnings are only comparable then, docs/design.md §3.5) and a hole winds
 * against its outline at every t. The contour then fills the same region under either fill
 * rule (for contours that do not cross), so the blend is drawn with 'nonzero'.
 *
 * @param softKnotLength L_max in the contour's units (0: none)
 * @param extraKnots parameters (of the spline after soft knots) to make knots as well, e.g. anchors
 */
export function prepareContour(c: Contour, index: number, softKnotLength: number, extraKnots: readonly number[] = []): PreparedContour {
  const wantPositive = c.depth % 2 === 0;
  const reversed = c.closed && c.area !== 0 && (c.area > 0) !== wantPositive;
  const cubics = reversed ? reverseContour(c) : { closed: c.closed, points: c.points };
  const base = splineFromCubics(cubics).spline;
  const soft = softKnotLength > 0 ? insertSoftKnots(base, softKnotLength) : base;
  const fresh = extraKnots.filter((u) => !soft.knots.includes(u));
  const spline = fresh.length ? insertKnots(soft, fresh) : soft;
  const table = buildSpanTable(spline, c.closed);
  const length = table.cumLength[table.cumLength.length - 1];
  const centroid = centroidOf(cubics, c.area);
  return {
    index, closed: c.closed, depth: c.depth, parent: c.parent, cubics, reversed, spline, table, length,
    centroid, bounds: controlBounds(cubics.points), area: Math.abs(c.area),
    knotPositions: normalizedKnotPositions(spline, table, centroid), softKnotLength,
  };
}

/** Knot positions relative to the centroid, divided by the RMS radius (see PreparedContour). */
export function normalizedKnotPositions(spline: BSpline, table: SpanTable, centroid: readonly [number, number]): Float64Array {
  const n = table.u.length;
  const out = new Float64Array(2 * n);
  let sum = 0;
  for (let i = 0; i < n; i++) {
    const [x, y] = evaluateAt(spline, table.u[i]);
    out[2 * i] = x - centroid[0];
    out[2 * i + 1] = y - centroid[1];
  }
  // RMS radius weighted by arc length (the knots are not evenly spread).
  let wsum = 0;
  for (let i = 0; i < n - 1; i++) {
    const w = table.spanLength[i];
    const mx = (out[2 * i] + out[2 * i + 2]) / 2;
    const my = (out[2 * i + 1] + out[2 * i + 3]) / 2;
    sum += w * (mx * mx + my * my);
    wsum += w;
  }
  const rho = wsum > 0 && sum > 0 ? Math.sqrt(sum / wsum) : 1;
  for (let i = 0; i < out.length; i++) out[i] /= rho;
  return out;
}

/** The same contour traversed the other way (points reversed pairwise). */
export function reverseContour(c: CubicContour): CubicContour {
  const p = c.points;
  const out = new Array<number>(p.length);
  const n = p.length / 2;
  for (let i = 0; i < n; i++) {
    out[2 * i] = p[2 * (n - 1 - i)];
    out[2 * i + 1] = p[2 * (n - 1 - i) + 1];
  }
  return { closed: c.closed, points: out };
}

/**
 * Area centroid of a closed cubic contour (Green's theorem on the control polygon is not exact
 * for cubics, so the curve is sampled densely: 16 points per segment, polygon centroid formula).
 * Falls back to the mean of the samples when the area vanishes.
 */
function centroidOf(c: CubicContour, area: number): [number, number] {
  const p = c.points;
  const segs = (p.length - 2) / 6;
  const xs: number[] = [];
  const ys: number[] = [];
  for (let s = 0; s < segs; s++) {
    const o = 6 * s;
    for (let k = 0; k < 16; k++) {
      const t = k / 16;
      const mt = 1 - t;
      const b0 = mt * mt * mt, b1 = 3 * mt * mt * t, b2 = 3 * mt * t * t, b3 = t * t * t;
      xs.push(b0 * p[o] + b1 * p[o + 2] + b2 * p[o + 4] + b3 * p[o + 6]);
      ys.push(b0 * p[o + 1] + b1 * p[o + 3] + b2 * p[o + 5] + b3 * p[o + 7]);
    }
  }
  if (xs.length === 0) return [p[0], p[1]];
  let a2 = 0, cx = 0, cy = 0;
  const m = xs.length;
  for (let i = 0; i < m; i++) {
    const j = (i + 1) % m;
    const cr = xs[i] * ys[j] - xs[j] * ys[i];
    a2 += cr;
    cx += (xs[i] + xs[j]) * cr;
    cy += (ys[i] + ys[j]) * cr;
  }
  if (!c.closed || Math.abs(a2) < 1e-12 * Math.max(1, Math.abs(area))) {
    let sx = 0, sy = 0;
    for (let i = 0; i < m; i++) {
      sx += xs[i];
      sy += ys[i];
    }
    return [sx / m, sy / m];
  }
  return [cx / (3 * a2), cy / (3 * a2)];
}
