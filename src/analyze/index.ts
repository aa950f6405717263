// Blend analysis: crossings, area, orientation and ink of sampled frames (docs/design.md §9.1).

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

// Ink: the painted area a viewer sees
export { judgeInk, DEFAULT_INK_RESOLUTION, SHARED_INK_MIN_FRACTION, BAND_MAX_SLENDERNESS } from './ink.js';
export type { InkJudgeOptions, InkJudgement, InkFrameJudgement } from './ink.js';

// Geometry
export { findCrossings } from './find-crossings.js';
export { classifySegmentPair } from './classify-segment-pair.js';
export { orient2d } from './orient2d.js';
