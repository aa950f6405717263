// shapeblend/export: blend documents as animations for other engines: CSS keyframes (the `d`
// property), SMIL (<animate> in a standalone SVG) and Lottie (JSON for lottie-web and other
// players). Imports only the player (and the document's types), not the precomputation core,
// so it runs in Node and in browsers.

export { toCssKeyframes, type CssExport } from './css.js';
export { toSmil, type SmilExport } from './smil.js';
export { toLottie, type LottieExport, type LottieShape } from './lottie.js';
export { sampleBlend, pathData, type Sampling, type Keyframe, type ContourData, type Hidden } from './sample.js';
export { resolveOptions, type ExportOptions, type ResolvedOptions, type EasingName } from './options.js';
export { ExportError, type ExportErrorCode } from './export-error.js';
export type { BlendDocumentJson } from '../player/index.js';
