// shapeblend/export: blend documents (and sequences of them) as animations for other engines:
// CSS keyframes (the `d` property), SMIL (<animate> in a standalone SVG), Lottie (JSON for
// lottie-web and other players), Android vector drawables (a VectorDrawable, or an
// AnimatedVectorDrawable in one file) and React Native Skia (an ES module of keyframe paths
// for usePathInterpolation). Imports only the player (and the document's types), not the precomputation core,
// so it runs in Node and in browsers.

export { toCssKeyframes, type CssExport } from './css.js';
export { toSmil, type SmilExport } from './smil.js';
export { toLottie, type LottieExport, type LottieShape } from './lottie.js';
export { sampleBlend, pathData, type Sampling, type Keyframe, type ContourData, type Hidden } from './sample.js';
export { sampleSequence, isSequence, JUNCTION } from './sample-sequence.js';
export { toSkia, type SkiaExport } from './skia.js';
export { toVectorDrawable, toAnimatedVectorDrawable, type VectorDrawableExport, type AnimatedVectorDrawableExport } from './vector-drawable.js';
export { resolveOptions, type ExportOptions, type ResolvedOptions, type EasingName } from './options.js';
export { ExportError, type ExportErrorCode } from './export-error.js';
export type { BlendDocumentJson } from '../player/index.js';
export type { BlendSequenceV1 } from '../format/types.js';
