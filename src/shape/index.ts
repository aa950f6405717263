// Shapes: contours with area and nesting, containment, flattening.

// Types
export type { Point, CubicContour, Contour, Shape, FillRule } from './types.js';
export type { Polyline } from './polyline.js';
export type { Bounds } from './control-bounds.js';

// Building shapes
export { buildShape } from './build-shape.js';
export { isHole } from './is-hole.js';
export { paintedDepths } from './painted-depths.js';

// Measures
export { signedArea } from './signed-area.js';
export { controlBounds, boundsExtent } from './control-bounds.js';

// Containment
export { flattenContour } from './flatten-contour.js';
export { windingNumber } from './winding-number.js';
export { containsPoint, DEFAULT_FLATNESS_FRACTION } from './contains-point.js';
