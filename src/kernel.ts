// shapeblend/kernel: the pieces blend() is made of, for tools and experiments. Lower-level and
// less stable than the root entry: names and signatures may change in any minor version before
// 1.0. See docs/design.md for what each step computes.

// SVG path data ⇄ cubic contours
export { parsePath, contoursToPathData, shapeFromPathData, SvgPathError } from './svg/index.js';
export type { SvgPathErrorCode } from './svg/index.js';

// Shapes: nesting, area, containment
export {
  buildShape, paintedDepths, signedArea, isHole, containsPoint, flattenContour, windingNumber, controlBounds, boundsExtent,
} from './shape/index.js';
export type { Point, CubicContour, Contour, Shape, FillRule, Polyline } from './shape/index.js';

// Overlapping contours united (paper.js), before blending
export { removeOverlaps, uniteOverlaps, closedCrossings } from './overlap/remove-overlaps.js';
export type { UnitedShape } from './overlap/remove-overlaps.js';

// Cubic B-splines
export {
  splineFromCubics, splineToCubics, insertKnot, insertKnots, insertSoftKnots, evaluateAt, derivativeAt,
  spanArcLength, splineArcLength, paramAtLength, buildSpanTable,
} from './bspline/index.js';
export type { BSpline, SpanTable, JointKind } from './bspline/index.js';

// The work model
export { DEFAULT_WORK_PARAMS, resolveWorkParams, stretchWork, bendWork, kinkWork, collapseWork, roundWork } from './work/index.js';
export type { WorkParams, WorkBreakdown } from './work/index.js';

// The least-work search
export { findLeastWorkPath } from './correspond/find-least-work-path.js';
export type { LeastWorkPath, SearchOptions } from './correspond/find-least-work-path.js';
export { correspondPair } from './correspond/correspond-pair.js';
export type { PairCorrespondence, PairSearchSettings } from './correspond/correspond-pair.js';
export { prepareContour } from './prepare/prepare-contour.js';
export type { PreparedContour } from './prepare/prepare-contour.js';

// A blend step by step: plan (scale, prepared contours, pairing, correspondences), encode
export { planBlend, defaultPrecision, WIRE_UNIT_FRACTION } from './blend/plan-blend.js';
export type { BlendPlan } from './blend/plan-blend.js';
export type { ContourPairing } from './pair/pair-contours.js';
export { encodeBlend } from './blend/encode-blend.js';
export { blendWithPlan } from './blend/blend.js';
export type { PlannedBlend } from './blend/quality-guard.js';
export { resolveBlendOptions } from './blend/blend-options.js';
export type { ResolvedBlendOptions } from './blend/blend-options.js';

// Frames of a document on the core side
export { frameContours, splineAt } from './frame/frame-contours.js';

// Judging any blend by its ink (ends and a frame function: peers' frames too)
export { judgeInk } from './analyze/index.js';
export type { InkJudgeOptions, InkJudgement, InkFrameJudgement } from './analyze/index.js';
