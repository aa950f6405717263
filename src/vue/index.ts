// shapeblend/vue: the ShapeBlend component for Vue 3. Vue is an optional peer dependency; this
// entry imports only vue and the player.

export { ShapeBlend } from './shape-blend.js';
export type { BlendData, PlayProps, ReducedMotion, ViewBox } from '../player/attach-blend.js';
export type { BlendDocument, BlendDocumentJson, Player } from '../player/index.js';
