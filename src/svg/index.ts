// SVG path input and output: path data ⇄ cubic Bézier contours.
// Reference: docs/design.md §10.1 (area `svg`); W3C SVG 1.1 (Second Edition), §8.3.

// Parsing
export { parsePath } from './parse-path.js';
export { SvgPathError, type SvgPathErrorCode } from './svg-path-error.js';
export { shapeFromPathData } from './shape-from-path-data.js';

// Writing
export { contoursToPathData } from './serialize.js';
