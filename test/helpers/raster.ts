// A raster oracle for "paints the same": contours drawn by resvg (tiny-skia, anti-aliased) into a
// square bitmap under a fill rule, and two such bitmaps compared pixel by pixel. Independent of
// paper.js and of the package's own scanline check (src/overlap/painted-difference.ts).
import { Resvg } from '@resvg/resvg-js';
import type { CubicContour, FillRule } from '../../src/shape/types.js';
import { contoursToPathData } from '../../src/svg/serialize.js';

export interface Box { readonly x: number; readonly y: number; readonly size: number }

/** The square box around contours, with a margin of 2 % of its side. */
export function boxOf(...sets: ReadonlyArray<readonly CubicContour[]>): Box {
  let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
  for (const cs of sets) for (const c of cs) for (let i = 0; i < c.points.length; i += 2) {
    minX = Math.min(minX, c.points[i]); maxX = Math.max(maxX, c.points[i]);
    minY = Math.min(minY, c.points[i + 1]); maxY = Math.max(maxY, c.points[i + 1]);
  }
  const size = Math.max(maxX - minX, maxY - minY) * 1.04 || 1;
  return { x: (minX + maxX - size) / 2, y: (minY + maxY - size) / 2, size };
}

/** Coverage (alpha, 0…255) of the contours filled black under `fillRule`, `px` × `px` pixels. */
export function rasterize(contours: readonly CubicContour[], fillRule: FillRule, box: Box, px: number): Uint8Array {
  const d = contoursToPathData(contours.filter((c) => c.closed));
  const svg = `<svg xmlns="http://www.w3.org/2000/svg" width="${px}" height="${px}" viewBox="${box.x} ${box.y} ${box.size} ${box.size}"><path d="${d}" fill="#000" fill-rule="${fillRule}"/></svg>`;
  const rgba = new Resvg(svg, { fitTo: { mode: 'original' } }).render().pixels;
  const alpha = new Uint8Array(px * px);
  for (let i = 0; i < alpha.length; i++) alpha[i] = rgba[4 * i + 3];
  return alpha;
}

export interface RasterDifference {
  /** The largest difference of one pixel's coverage (0…255). */
  readonly max: number;
  /** Pixels whose coverage differs by more than `threshold`. */
  readonly differing: number;
  /** Pixels covered (alpha > 127) in the first. */
  readonly inked: number;
  /** Σ |difference| / 255: the ink, in pixels, that only one of the two paints. */
  readonly total: number;
}

/** Pixel-by-pixel comparison of two shapes' paint, each under its own fill rule. */
export function rasterDifference(
  a: readonly CubicContour[], ruleA: FillRule, b: readonly CubicContour[], ruleB: FillRule, px = 256, threshold = 16,
): RasterDifference {
  const box = boxOf(a, b);
  const ra = rasterize(a, ruleA, box, px), rb = rasterize(b, ruleB, box, px);
  let max = 0, differing = 0, inked = 0, total = 0;
  for (let i = 0; i < ra.length; i++) {
    const d = Math.abs(ra[i] - rb[i]);
    total += d / 255;
    if (d > max) max = d;
    if (d > threshold) differing++;
    if (ra[i] > 127) inked++;
  }
  return { max, differing, inked, total };
}
