// The work model: coefficients and the three work terms.
export { DEFAULT_WORK_PARAMS, resolveWorkParams } from './work-params.js';
export type { WorkParams } from './work-params.js';
export { stretchWork, bendWork, kinkWork } from './work-terms.js';
