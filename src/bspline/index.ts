// The cubic B-spline kernel: types, evaluation, conversion from and to Bézier strings, knot
// insertion, arc length, soft knots and the per-span table of the work model.

// Types and conventions
export type { BSpline } from './bspline.js';
export { controlPointCount } from './bspline.js';
export { spanCount, type SpanTable } from './span-table.js';

// Evaluation
export { findSpan } from './find-span.js';
export { blossomAt } from './blossom.js';
export { evaluateAt, derivativeAt } from './evaluate-at.js';
export type { DerivativeOptions } from './evaluate-at.js';

// Conversion between Bézier strings and B-splines
export { splineFromCubics } from './spline-from-cubics.js';
export type { JointKind, KnotSpacing, SplineFromCubicsOptions, SplineFromCubicsResult } from './spline-from-cubics.js';
export { splineToCubics, spanToCubic, spanIndices } from './spline-to-cubics.js';

// Knot insertion
export { insertKnot, insertKnots } from './insert-knot.js';
export { insertSoftKnots } from './insert-soft-knots.js';
export type { SoftKnotOptions } from './insert-soft-knots.js';

// Measures
export { spanArcLength, splineArcLength } from './span-arc-length.js';
export { paramAtLength } from './param-at-length.js';

// Per-span data of the work model
export { distinctKnots } from './distinct-knots.js';
export { buildSpanTable } from './build-span-table.js';
export type { SpanTableOptions } from './build-span-table.js';
export { tableParamAtLength, tableTurningAtLength } from './span-table-lookup.js';
