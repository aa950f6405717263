// The plan of a blend: everything decided before anything is encoded. The scale of the work
// model, the prepared contours of both shapes, which contour pairs with which, and each pair's
// least-work correspondence. blend() encodes a plan; the demo's inspector reads one.

import type { PairSearchSettings } from '../correspond/correspond-pair.js';
import { anchorKnots, locateAnchors, type ForcedPair } from '../pair/anchored-pairs.js';
import { sharedBoundaryPairs } from '../pair/shared-boundary.js';
import { alternativePairings, pairAllAlternative, pairContours, type ContourPairing, type PairingContext } from '../pair/pair-contours.js';
import { prepareContour, type PreparedContour } from '../prepare/prepare-contour.js';
import { boundsExtent, controlBounds, type Bounds } from '../shape/control-bounds.js';
import type { Contour, Shape } from '../shape/types.js';
import type { ResolvedBlendOptions } from './blend-options.js';
import { IDENTITY_FRAME, pointToCanonical, type CanonicalFrame } from './canonical-frame.js';

/**
 * The work model's unit of length as a fraction of the mean bounding-box diagonal.
 *
 * W_s grows with length and W_b shrinks with it, so the unit decides which dominates: it plays
 * the part of the wire's thickness (c_b/c_s ∝ r², paper §4). With the whole diagonal as unit
 * (a wire as thick as the shape) bending a short rounded terminal costs hundreds of times more
 * than stretching, and the search scrambles glyphs to keep every small arc's turning; at 1/20
 * (the soft-knot spacing, paper §5: 3–10 % of the width) a span of typical length costs about
 * as much to stretch as to bend, and the paper's coefficients (c_s = c_b = 1, c_k = 4) give
 * natural correspondences on the bundled glyphs and icons (docs/design.md §3).
 */
export const WIRE_UNIT_FRACTION = 1 / 20;

/** Everything decided about a blend before it is encoded. */
export interface BlendPlan {
  readonly options: ResolvedBlendOptions;
  /** Decimal places of the document's coordinates (in the caller's frame). */
  readonly decimals: number;
  /**
   * The canonical frame the shapes were planned in (canonical-frame.ts): every length and point
   * of the plan is canonical; the document is written back in the caller's frame.
   */
  readonly frame: CanonicalFrame;
  /** The larger bounding-box extent of the two shapes (the unit of relative tolerances). */
  readonly extent: number;
  /** What every pair's search used: coefficients, the unit of length (`scale`), runs, band. */
  readonly settings: PairSearchSettings;
  /** What the pairing used (with every correspondence it searched), to pair again differently. */
  readonly pairing: PairingContext;
  /** Every contour of each shape, prepared for the search (index = contour index in the shape). */
  readonly from: readonly PreparedContour[];
  readonly to: readonly PreparedContour[];
  /** The pairs in document order: matched pairs with their correspondence, and vanishing contours. */
  readonly pairs: readonly ContourPairing[];
}

/** How a plan pins contours to each other besides the caller's anchors. */
export interface PlanPins {
  /**
   * Pin the runs of outline that two contours share (sharedBoundaryPairs): the ink-keeping
   * alternative of the quality guard (docs/design.md §6.8). Ignored when the caller gave anchors.
   */
  readonly sharedRuns?: boolean;
  /** Only these contour pairs ([index in the first shape, in the second]) may pair; every other contour vanishes or appears. */
  readonly only?: ReadonlyArray<readonly [number, number]>;
}

/** Plans the blend of two shapes (depths as painted) with resolved options. */
export function planBlend(shapeA: Shape, shapeB: Shape, opts: ResolvedBlendOptions, frame: CanonicalFrame = IDENTITY_FRAME, pins: PlanPins = {}): BlendPlan {
  const boxA = shapeBounds(shapeA);
  const boxB = shapeBounds(shapeB);
  const extent = Math.max(boundsExtent(boxA), boundsExtent(boxB));
  const diag = (meanDiagonal(boxA, boxB) || 1);
  const settings: PairSearchSettings = { work: opts.work, scale: diag * WIRE_UNIT_FRACTION, maxRun: opts.maxRun, band: opts.band, maxLattice: opts.limits.lattice };
  const softLength = opts.softKnots * extent;
  const anchors = opts.anchors.map((an) => ({ from: pointToCanonical(an.from, frame), to: pointToCanonical(an.to, frame) }));
  const { from, to, forced } = prepareShapes(shapeA, shapeB, softLength, anchors, pins.sharedRuns === true ? extent : 0);
  const pairing: PairingContext = { settings, diag, forced, searched: new Map(), collapsePoints: new Map(), paint: opts.paint };
  const allowed = pins.only && new Set(pins.only.map(([a, b]) => `${a}:${b}`));
  const forbid = allowed ? from.flatMap((a) => to.filter((b) => !allowed.has(`${a.index}:${b.index}`)).map((b) => [a.index, b.index] as [number, number])) : undefined;
  const pairs = pairContours(from, to, pairing, forbid ? { forbid } : {});
  return { options: opts, decimals: opts.precision ?? defaultPrecision(extent / frame.scale), frame, extent, settings, pairing, from, to, pairs };
}

/** The plan with another pairing of the same prepared contours (the guard's next-best pairings). */
export function withPairs(plan: BlendPlan, pairs: ContourPairing[]): BlendPlan {
  return { ...plan, pairs };
}

/** The plan's pairing with every contour paired that can be, or null (see pairAllAlternative). */
export function pairAllPairing(plan: BlendPlan) {
  return pairAllAlternative(plan.from, plan.to, plan.pairing, plan.pairs);
}

/**
 * The plan's least-cost pairing with these pairs forbidden ([index in the first shape, index in
 * the second]): their contours vanish and appear instead, unless they find other partners.
 */
export function pairingWithout(plan: BlendPlan, forbid: ReadonlyArray<readonly [number, number]>): ContourPairing[] {
  return pairContours(plan.from, plan.to, plan.pairing, { forbid: forbid.map(([a, b]) => [a, b] as [number, number]) });
}

/** The next-best pairings of a plan, cheapest first (see alternativePairings). */
export function nextBestPairings(plan: BlendPlan, limit: number) {
  return alternativePairings(plan.from, plan.to, plan.pairing, plan.pairs, limit);
}

/**
 * Both shapes' contours prepared for the search. Anchors pin a point of the first shape to a
 * point of the second: their contours must pair, and the anchor points become knots that the
 * correspondence passes through, so anchored contours are prepared again with those knots.
 */
function prepareShapes(shapeA: Shape, shapeB: Shape, softLength: number, anchors: ResolvedBlendOptions['anchors'], sharedRunsExtent: number) {
  let from = shapeA.contours.map((c, i) => prepared(c, i, softLength));
  let to = shapeB.contours.map((c, i) => prepared(c, i, softLength));
  // The caller's anchors, else (for the ink-keeping alternative) the runs of outline both shapes share.
  const forced: ReadonlyMap<number, ForcedPair> = anchors.length === 0 && sharedRunsExtent > 0
    ? sharedBoundaryPairs(from, to, sharedRunsExtent)
    : locateAnchors(from, to, anchors);
  if (forced.size > 0) {
    const knots = anchorKnots(forced);
    from = shapeA.contours.map((c, i) => (knots.a.has(i) ? prepared(c, i, softLength, knots.a.get(i)) : from[i]));
    to = shapeB.contours.map((c, i) => (knots.b.has(i) ? prepared(c, i, softLength, knots.b.get(i)) : to[i]));
  }
  return { from, to, forced };
}

/**
 * prepareContour, made once per contour, index, soft-knot length and extra knots: the quality
 * guard plans the same shapes again (other work coefficients, the shared outline pinned), and a
 * contour prepared alike is the same (shapes and prepared contours are never mutated).
 */
function prepared(c: Contour, index: number, softLength: number, extraKnots: readonly number[] = []): PreparedContour {
  let list = preparations.get(c);
  const hit = list?.find((e) => e.index === index && e.softLength === softLength && e.extraKnots.length === extraKnots.length && e.extraKnots.every((u, k) => u === extraKnots[k]));
  if (hit) return hit.contour;
  const contour = prepareContour(c, index, softLength, extraKnots);
  if (!list) preparations.set(c, (list = []));
  if (list.length < PREPARATIONS_PER_CONTOUR) list.push({ index, softLength, extraKnots: [...extraKnots], contour });
  return contour;
}

const preparations = new WeakMap<Contour, Array<{ index: number; softLength: number; extraKnots: readonly number[]; contour: PreparedContour }>>();

/** At most this many preparations are kept per contour (the guard asks for two or three). */
const PREPARATIONS_PER_CONTOUR = 4;

function meanDiagonal(a: Bounds, b: Bounds): number {
  const diag = (x: Bounds) => Math.hypot(x.maxX - x.minX, x.maxY - x.minY);
  return (diag(a) + diag(b)) / 2;
}

function shapeBounds(s: Shape): Bounds {
  const all: number[] = [];
  for (const c of s.contours) for (const v of c.points) all.push(v);
  return controlBounds(all);
}

/** Decimal places so that rounding stays under a millionth of the extent. */
export function defaultPrecision(extent: number): number {
  if (!(extent > 0)) return 6;
  return Math.min(15, Math.max(0, Math.ceil(6 - Math.log10(extent))));
}
