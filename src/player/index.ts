// shapeblend/player: draws blend documents. Dependency-free; imports nothing from the
// precomputation core.

export { pathAt } from './path-at.js';
export { drawAt } from './draw-at.js';
export type { VertexPathFn, VertexPathOptions } from './vertex-path.js';
export type { PathSink } from './path-sink.js';
export { createPlayer, type Player, type PlayerOptions, type PlayerTarget, type ReducedMotion, type Scheduler } from './create-player.js';
export { easings, type Easing } from './easing.js';
export { FormatError, type FormatErrorCode } from '../format/format-error.js';
export type { BlendDocument, BlendDocumentV1 } from '../format/types.js';
export type { BlendDocumentJson, ContourPairJson, SplineJson } from '../format/json-types.js';
