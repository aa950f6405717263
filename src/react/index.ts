// shapeblend/react: the <ShapeBlend> component and the useShapeBlend hook. React is an optional
// peer dependency (18 or later); this entry imports only react and the player.

export { ShapeBlend, type ShapeBlendProps } from './shape-blend.js';
export { useShapeBlend, type UseShapeBlendOptions, type UseShapeBlendResult } from './use-shape-blend.js';
export type { BlendData, PlayProps, ViewBox } from '../player/attach-blend.js';
export type { BlendDocument, Player } from '../player/index.js';
