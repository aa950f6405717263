// shapeblend: least-work shape blending of 2-D piecewise curves (Sederberg & Greenwood 1995).
// The product: path data or shapes in, a blend document out, and the check of its frames.
// DOM-free; runs in Node and browsers. The lower-level pieces (parsing, B-splines, the work
// model, the search, the plan of a blend) are `shapeblend/kernel`.

// Blending
export { blend } from './blend/blend.js';
export type { BlendOptions, Anchor } from './blend/blend-options.js';
export { blendSequence, type SequenceOptions } from './blend/blend-sequence.js';
export { warmUp } from './blend/warm-up.js';
export { BlendInputError, type BlendInputErrorCode } from './shape/blend-input-error.js';

// Quality analysis of a blend's frames
export { analyzeBlend, analyzeFrame } from './analyze/index.js';
export type { BlendAnalysis, BlendFrameAnalysis, FrameAnalysis, Crossing } from './analyze/index.js';

// The blend document
export type {
  BlendDocument, BlendDocumentV1, BlendOptionsV1, ContourPairV1, SplineV1, VertexPathV1, WorkV1, QualityV1, StrokeV1, PaintModeV1,
} from './format/types.js';
/** A document as a JSON import types it (strings, number[]): what the drawing entries accept. */
export type { BlendDocumentJson } from './format/json-types.js';
export { FORMAT_NAME, FORMAT_VERSION, SEQUENCE_FORMAT_NAME, SEQUENCE_FORMAT_VERSION } from './format/version.js';
export type { BlendSequenceV1 } from './format/types.js';
export { decodeSequence, MAX_SEQUENCE_STEPS } from './format/decode-sequence.js';
export { decodeDocument, FormatError, DEFAULT_DOCUMENT_LIMITS, type DocumentLimits } from './format/index.js';
export type { FormatErrorCode } from './format/index.js';

// What blend() accepts besides path data, and the error it throws on bad path data
export type { Point, CubicContour, Contour, Shape, FillRule } from './shape/types.js';
export { SvgPathError, type SvgPathErrorCode } from './svg/svg-path-error.js';
