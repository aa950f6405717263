// shapeblend/vue: the ShapeBlend component for Vue 3. Vue is an optional peer dependency; this
// entry imports only vue and the player.

export { ShapeBlend } from './shape-blend.js';
export type { BlendData, PlayProps, ReducedMotion, ViewBox } from '../player/attach-blend.js';
export type { BlendSequenceJson, SequencePlayProps, ShapeBlendData, StepTiming } from '../player/load-sequence.js';
export type { BlendSequenceV1 } from '../format/types.js';
export type { BlendDocument, BlendDocumentJson, Player } from '../player/index.js';
