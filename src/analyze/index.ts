// Blend analysis: crossings, area and orientation of sampled frames (docs/design.md §9.1).

// Types
export type {
  BlendAnalysis, BlendFrameAnalysis, Crossing, FirstCrossing, FrameAnalysis,
} from './types.js';
export type { AnalyzeBlendOptions, AnalyzeFrameOptions } from './analyze-options.js';
export type { SegmentRelation } from './classify-segment-pair.js';

// Analysis
export { analyzeBlend } from './analyze-blend.js';
export { analyzeFrame } from './analyze-frame.js';
export { DEFAULT_ANALYSIS_FRAMES, DEFAULT_ANALYSIS_TOLERANCE } from './analyze-options.js';

// Geometry
export { findCrossings } from './find-crossings.js';
export { classifySegmentPair } from './classify-segment-pair.js';
export { orient2d } from './orient2d.js';
