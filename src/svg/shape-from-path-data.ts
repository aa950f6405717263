// A shape straight from SVG path data: parse to cubic contours, then nest them.

import type { FillRule, Shape } from '../shape/types.js';
import { parsePath } from './parse-path.js';
import { buildShape } from '../shape/build-shape.js';

/**
 * Parse SVG path data and build its {@link Shape}: `buildShape(parsePath(d), fillRule)`.
 *
 * Every subpath becomes one contour; subpaths closed with `Z` are closed contours, the others
 * are open (area 0, depth 0, see `buildShape`), unless `closeSubpaths` reads them as a fill
 * paints them (see parsePath).
 *
 * @param d - SVG path data (M L H V C S Q T A Z, absolute or relative)
 * @param fillRule - the fill rule the path is drawn with ('nonzero' by default, as in SVG)
 * @param options - `closeSubpaths`: close every subpath, as a fill paints it [false]
 * @returns a new shape
 * @throws SvgPathError (from `parsePath`) if `d` is not valid path data
 * @see W3C, Scalable Vector Graphics (SVG) 2, §9.3 "Path data".
 */
export function shapeFromPathData(d: string, fillRule: FillRule = 'nonzero', options: { readonly closeSubpaths?: boolean } = {}): Shape {
  return buildShape(parsePath(d, options), fillRule);
}
