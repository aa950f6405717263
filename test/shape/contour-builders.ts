// Test-only builders of cubic contours from simple geometry (not shipped).

import type { CubicContour } from '../../src/shape/types.js';

/** Closed contour through the polygon's vertices, each edge a line elevated to a cubic. */
export function polygonContour(xy: readonly number[]): CubicContour {
  const n = xy.length / 2;
  const points: number[] = [xy[0], xy[1]];
  for (let i = 0; i < n; i++) {
    const ax = xy[2 * i], ay = xy[2 * i + 1];
    const bx = xy[(2 * i + 2) % (2 * n)], by = xy[(2 * i + 3) % (2 * n)];
    points.push(ax + (bx - ax) / 3, ay + (by - ay) / 3, ax + (2 * (bx - ax)) / 3, ay + (2 * (by - ay)) / 3, bx, by);
  }
  return { closed: true, points };
}

/** Axis-aligned rectangle, counter-clockwise in y-up axes when `ccw` (positive area). */
export function rectContour(x0: number, y0: number, x1: number, y1: number, ccw = true): CubicContour {
  const c = polygonContour([x0, y0, x1, y0, x1, y1, x0, y1]);
  return ccw ? c : reverseContour(c);
}

/** Kappa for a quarter circle by one cubic: 4(√2 − 1)/3 (tangent-matched at the ends and the middle). */
export const KAPPA = (4 * (Math.SQRT2 - 1)) / 3;

/** Circle of four cubic quarter arcs, counter-clockwise in y-up axes, starting at (cx + r, cy). */
export function circleContour(cx: number, cy: number, r: number, k = KAPPA): CubicContour {
  const q = [
    [1, 0, 1, k, k, 1, 0, 1],
    [0, 1, -k, 1, -1, k, -1, 0],
    [-1, 0, -1, -k, -k, -1, 0, -1],
    [0, -1, k, -1, 1, -k, 1, 0],
  ];
  const points: number[] = [cx + r, cy];
  for (const s of q) points.push(cx + r * s[2], cy + r * s[3], cx + r * s[4], cy + r * s[5], cx + r * s[6], cy + r * s[7]);
  points[points.length - 2] = points[0];
  points[points.length - 1] = points[1];
  return { closed: true, points };
}

/** The same contour traversed backwards. */
export function reverseContour(c: CubicContour): CubicContour {
  const n = c.points.length / 2;
  const points: number[] = [];
  for (let i = n - 1; i >= 0; i--) points.push(c.points[2 * i], c.points[2 * i + 1]);
  return { closed: c.closed, points };
}

/** The contour moved by (dx, dy). */
export function translateContour(c: CubicContour, dx: number, dy: number): CubicContour {
  return { closed: c.closed, points: c.points.map((v, i) => v + (i % 2 === 0 ? dx : dy)) };
}

/** Point on segment s of a contour at parameter t (de Casteljau). */
export function pointOnSegment(c: CubicContour, s: number, t: number): [number, number] {
  const p = c.points, k = 6 * s;
  const mt = 1 - t;
  const b0 = mt * mt * mt, b1 = 3 * mt * mt * t, b2 = 3 * mt * t * t, b3 = t * t * t;
  return [
    b0 * p[k] + b1 * p[k + 2] + b2 * p[k + 4] + b3 * p[k + 6],
    b0 * p[k + 1] + b1 * p[k + 3] + b2 * p[k + 5] + b3 * p[k + 7],
  ];
}

/** Number of cubic segments of a contour. */
export function segmentCount(c: CubicContour): number {
  return (c.points.length - 2) / 6;
}

/** Shoelace area of interleaved polygon vertices (closing edge implied). */
export function shoelace(v: readonly number[]): number {
  const n = v.length / 2;
  let s = 0;
  for (let i = 0; i < n; i++) {
    const j = (i + 1) % n;
    s += v[2 * i] * v[2 * j + 1] - v[2 * j] * v[2 * i + 1];
  }
  return s / 2;
}
