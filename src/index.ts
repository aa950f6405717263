// shapeblend: least-work shape blending of 2-D piecewise curves (Sederberg & Greenwood 1995).
// The precomputation core: path data in, blend document out. DOM-free; runs in Node and browsers.

// Blending
export { blend, defaultPrecision } from './blend/blend.js';
export type { BlendOptions, Anchor } from './blend/blend-options.js';
export { frameContours, splineAt } from './blend/frame-contours.js';

// Quality analysis of a blend's frames
export { analyzeBlend, analyzeFrame } from './analyze/index.js';
export type { BlendAnalysis, BlendFrameAnalysis, FrameAnalysis, Crossing } from './analyze/index.js';

// The blend document
export type {
  BlendDocument, BlendDocumentV1, BlendOptionsV1, ContourPairV1, SplineV1, VertexPathV1, WorkV1,
} from './format/types.js';
export { FORMAT_NAME, FORMAT_VERSION } from './format/version.js';
export { decodeDocument, FormatError } from './format/index.js';
export type { FormatErrorCode } from './format/index.js';

// SVG path data
export { parsePath, contoursToPathData, SvgPathError } from './svg/index.js';
export type { SvgPathErrorCode } from './svg/index.js';

// Shapes
export { buildShape, shapeFromPathData, signedArea, isHole, containsPoint, flattenContour } from './shape/index.js';
export type { Point, CubicContour, Contour, Shape, FillRule, Polyline } from './shape/index.js';

// B-splines
export {
  splineFromCubics, splineToCubics, insertKnot, insertKnots, insertSoftKnots, evaluateAt, derivativeAt,
  spanArcLength, splineArcLength, paramAtLength, buildSpanTable,
} from './bspline/index.js';
export type { BSpline, SpanTable, JointKind } from './bspline/index.js';

// Work model and correspondence search
export { DEFAULT_WORK_PARAMS, stretchWork, bendWork, kinkWork } from './work/index.js';
export type { WorkParams } from './work/index.js';
export { findLeastWorkPath } from './correspond/find-least-work-path.js';
export type { LeastWorkPath, SearchOptions } from './correspond/find-least-work-path.js';
export type { WorkBreakdown } from './correspond/edge-cost.js';
