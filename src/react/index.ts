'use client';
// shapeblend/react: the <ShapeBlend> component and the useShapeBlend hook. React is an optional
// peer dependency (18 or later); this entry imports only react and the player. 'use client'
// (first, as the directive must be): the Next.js App Router renders it on the server and hydrates
// it on the client, as it does any client component.

export { ShapeBlend, type ShapeBlendProps } from './shape-blend.js';
export { useShapeBlend, type UseShapeBlendOptions, type UseShapeBlendResult } from './use-shape-blend.js';
export type { BlendData, PlayProps, ReducedMotion, ViewBox } from '../player/attach-blend.js';
export type { BlendSequenceJson, SequencePlayProps, ShapeBlendData, StepTiming } from '../player/load-sequence.js';
export type { BlendSequenceV1 } from '../format/types.js';
export type { BlendDocument, BlendDocumentJson, Player } from '../player/index.js';
