// A shape straight from SVG path data: parse to cubic contours, then nest them.

import type { FillRule, Shape } from '../shape/types.js';
import { parsePath } from './parse-path.js';
import { buildShape, READ_LIMITS, type ShapeLimits } from '../shape/build-shape.js';

/**
 * Parse SVG path data and build its {@link Shape}: `buildShape(parsePath(d), fillRule)`.
 *
 * Every subpath becomes one contour; subpaths closed with `Z` are closed contours, the others
 * are open (area 0, depth 0, see `buildShape`), unless `closeSubpaths` reads them as a fill
 * paints them (see parsePath).
 *
 * @param d - SVG path data (M L H V C S Q T A Z, absolute or relative)
 * @param fillRule - the fill rule the path is drawn with ('nonzero' by default, as in SVG)
 * @param options - `closeSubpaths`: close every subpath, as a fill paints it [false];
 *   `limits`: the most contours and cubic segments [READ_LIMITS: 400 and 20,000], counted as
 *   written before parsing (SvgPathError 'too-large' with the offset), then as parsed before
 *   nesting (BlendInputError 'too-large'); `{ contours: Infinity, segments: Infinity }` for none
 * @returns a new shape
 * @throws SvgPathError (from `parsePath`) if `d` is not valid path data or has more subpaths or
 *   drawing commands than the limits
 * @see W3C, Scalable Vector Graphics (SVG) 2, §9.3 "Path data".
 */
export function shapeFromPathData(d: string, fillRule: FillRule = 'nonzero', options: { readonly closeSubpaths?: boolean; readonly limits?: ShapeLimits } = {}): Shape {
  const limits = { ...READ_LIMITS, ...options.limits };
  const contours = parsePath(d, { closeSubpaths: options.closeSubpaths, limits: { subpaths: limits.contours, segments: limits.segments } });
  return buildShape(contours, fillRule, limits);
}
