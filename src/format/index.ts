// The blend document: types, identity, decoding.
export type { BlendDocument, BlendDocumentV1, BlendOptionsV1, ContourPairV1, SplineV1, VertexPathV1, WorkV1 } from './types.js';
export { FORMAT_NAME, FORMAT_VERSION } from './version.js';
export { decodeDocument } from './decode.js';
export { DEFAULT_DOCUMENT_LIMITS, type DocumentLimits } from './check-size.js';
export { FormatError, type FormatErrorCode } from './format-error.js';
