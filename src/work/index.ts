// The work model: coefficients, the three work terms and travel, the breakdown every part of
// the pipeline accumulates, and the work of collapsing a contour.
export { DEFAULT_WORK_PARAMS, resolveWorkParams } from './work-params.js';
export type { WorkParams } from './work-params.js';
export { stretchWork, bendWork, kinkWork } from './work-terms.js';
export { zeroWork, addTerms, sumTerms, addWork, roundWork } from './work-breakdown.js';
export type { WorkBreakdown } from './work-breakdown.js';
export { collapseWork } from './collapse-work.js';
