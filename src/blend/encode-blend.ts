// A plan made into the document the player draws: per pair, both splines with one knot
// structure, knots on a common range, numbers rounded; the work of every pair and the whole.

import type { BSpline } from '../bspline/bspline.js';
import { GENERATOR } from '../format/generator.js';
import type { BlendDocumentV1, BlendOptionsV1, ContourPairV1, SplineV1 } from '../format/types.js';
import type { PreparedContour } from '../prepare/prepare-contour.js';
import { roundNumber } from '../format/round-number.js';
import { FORMAT_NAME, FORMAT_VERSION } from '../format/version.js';
import type { ContourPairing } from '../pair/pair-contours.js';
import { addWork, roundWork, zeroWork } from '../work/work-breakdown.js';
import type { ResolvedBlendOptions } from './blend-options.js';
import { encodeSplinePair } from './encode-spline.js';
import { collapsedSpline, equalizePair } from './equalize-pair.js';
import { removeKnotsPair } from '../bspline/remove-knot.js';
import type { BlendPlan } from './plan-blend.js';
import { fromCanonical, MAX_DOCUMENT_COORDINATE, type CanonicalFrame } from './canonical-frame.js';
import { BlendInputError } from '../shape/blend-input-error.js';

/** Largest knot range of a contour pair (its knots are on [0, mean length], up to this). */
const KNOT_RANGE = 1e12;

/** The blend document (format "shapeblend", version 1) of a plan. Deterministic. */
export function encodeBlend(plan: BlendPlan): BlendDocumentV1 {
  const opts = plan.options;
  const total = zeroWork();
  const contours = plan.pairs.map((p) => {
    addWork(total, p.work);
    return encodePair(p, plan.decimals, opts, opts.lean * plan.extent, plan.frame);
  });
  return {
    format: FORMAT_NAME,
    version: FORMAT_VERSION,
    generator: GENERATOR,
    options: encodeOptions(opts, plan.decimals),
    fillRule: 'nonzero',
    work: roundWork(total),
    contours,
    ...(opts.stroke ? { stroke: { width: [roundNumber(opts.stroke.width[0], plan.decimals), roundNumber(opts.stroke.width[1], plan.decimals)], cap: opts.stroke.cap, join: opts.stroke.join } } : {}),
  };
}

/** The options as a document records them, with `decimals` the precision its numbers keep. */
export function encodeOptions(opts: ResolvedBlendOptions, decimals: number): BlendOptionsV1 {
  return {
    ...opts.work,
    softKnots: opts.softKnots,
    maxRun: opts.maxRun,
    band: opts.band,
    path: opts.path,
    precision: decimals,
    anchors: opts.anchors.map((a) => ({ from: [a.from[0], a.from[1]], to: [a.to[0], a.to[1]] })),
    guard: opts.guard,
    ...(opts.paint === 'stroke' ? { paint: opts.paint } : {}),
    ...(opts.vanishSpan < 1 ? { vanishSpan: opts.vanishSpan } : {}),
    ...(opts.lean > 0 ? { lean: opts.lean } : {}),
    ...(!opts.centreLines && opts.paint === 'fill' ? { centreLines: false } : {}),
  };
}

/**
 * More pairs of a plan encoded as encodeBlend encodes its own (for pairs appended to an
 * encoded plan's: the still common ink, shared-ink.ts).
 */
export function encodePairs(plan: BlendPlan, pairs: readonly ContourPairing[]): ContourPairV1[] {
  return pairs.map((p) => encodePair(p, plan.decimals, plan.options, plan.options.lean * plan.extent, plan.frame));
}

/** One contour pair of the document: its splines (encodedSplines) and what the player needs besides. */
function encodePair(p: ContourPairing, decimals: number, opts: ResolvedBlendOptions, tol: number, frame: CanonicalFrame): ContourPairV1 {
  const [from, to] = encodedSplines(p, decimals, tol, frame);
  const c = (p.a ?? p.b)!;
  return {
    closed: c.closed,
    depth: c.depth,
    path: opts.path,
    from,
    to,
    source: { from: p.a ? p.a.index : null, to: p.b ? p.b.index : null },
    ...(p.ink ? { ink: p.ink } : {}),
    work: roundWork(p.work),
    ...timeOf(p, opts.vanishSpan),
    ...searchOf(p, opts.maxRun),
  };
}

/** One encoding of a pair's splines, and what it was made from (see encodedSplines). */
interface EncodedSplines {
  readonly a: PreparedContour | undefined;
  readonly b: PreparedContour | undefined;
  readonly point: readonly [number, number] | undefined;
  readonly keep: readonly [number, number] | undefined;
  readonly decimals: number;
  readonly tol: number;
  readonly frame: CanonicalFrame;
  readonly splines: readonly [SplineV1, SplineV1];
}

/**
 * The encodings made so far, per correspondence (matched pairs) or per contour (still and
 * vanishing ones). The quality guard's candidates re-pair, re-time and re-path the same
 * contours: a pair a candidate keeps is encoded once, not once per candidate (the splines are
 * the same numbers; documents are never mutated, so they may share them).
 */
const encodings = new WeakMap<object, EncodedSplines[]>();

/** At most this many encodings are kept per key (a key sees a few tolerances and collapse points at most). */
const ENCODINGS_PER_KEY = 8;

/**
 * Both splines of a pair as the document holds them: one knot structure, every knot removed
 * that moves no end and no checked frame by more than `tol` (removeKnotsPair; the search's soft
 * knots are for the search, a frame need not draw them), in the caller's frame, rounded.
 * @throws BlendInputError 'out-of-range' for control points beyond MAX_DOCUMENT_COORDINATE
 */
function encodedSplines(p: ContourPairing, decimals: number, tol: number, frame: CanonicalFrame): readonly [SplineV1, SplineV1] {
  const key: object = p.corr ?? (p.a ?? p.b)!;
  const same = (e: EncodedSplines) => e.a === p.a && e.b === p.b && e.decimals === decimals && e.tol === tol && e.frame === frame
    && samePoint(e.point, p.point) && samePoint(e.keep, p.keep);
  const list = encodings.get(key);
  const hit = list?.find(same);
  if (hit) return hit.splines;
  const splines = encodeSplines(p, decimals, tol, frame);
  const entry: EncodedSplines = { a: p.a, b: p.b, point: p.point, keep: p.keep, decimals, tol, frame, splines };
  if (!list) encodings.set(key, [entry]);
  else if (list.length < ENCODINGS_PER_KEY) list.push(entry);
  return splines;
}

function samePoint(x: readonly [number, number] | undefined, y: readonly [number, number] | undefined): boolean {
  return x === y || (x !== undefined && y !== undefined && x[0] === y[0] && x[1] === y[1]);
}

function encodeSplines(p: ContourPairing, decimals: number, tol: number, frame: CanonicalFrame): readonly [SplineV1, SplineV1] {
  const [sa, sb] = removeKnotsPair(...pairSplines(p), tol);
  const live = [p.a, p.b].filter((x) => x !== undefined);
  // Written in the caller's frame: points mapped back, knots on the mean length in its units
  // (at most KNOT_RANGE, so that a huge shape's knots stay numbers a document holds exactly; at
  // least a thousand units of the last decimal, so that a sliver's knots stay apart when rounded).
  const mean = live.reduce((s, c) => s + c.length, 0) / live.length / frame.scale;
  const range = Math.min(KNOT_RANGE, Math.max(mean, 10 ** (3 - decimals)));
  const back = (s: BSpline): BSpline => ({ ...s, points: fromCanonical(s.points, frame) });
  const [from, to] = encodeSplinePair(back(sa), back(sb), range, decimals);
  for (const [which, s] of [['from', from], ['to', to]] as const) {
    const i = s.points.findIndex((v) => !(Math.abs(v) <= MAX_DOCUMENT_COORDINATE));
    if (i >= 0) {
      const k = which === 'from' ? p.a?.index : p.b?.index;
      throw new BlendInputError('out-of-range', `${which}.contours[${k ?? '?'}]`, `its B-spline control points reach ${s.points[i]}, beyond ±${MAX_DOCUMENT_COORDINATE.toExponential()}, the largest a blend document holds: scale the input down`);
    }
  }
  return [from, to];
}

/** The record of a search its work bounds cut short (fewer starts tried, or shorter runs), or nothing. */
function searchOf(p: ContourPairing, maxRun: number): Pick<ContourPairV1, 'search'> {
  const st = p.corr?.stats;
  if (!st || (st.tried >= st.starts && st.maxRun >= maxRun)) return {};
  return { search: { starts: st.starts, tried: st.tried, maxRun: st.maxRun } };
}

/** A part with no partner vanishes in [0, s] or appears in [1 − s, 1]; others move in [0, 1]. */
function timeOf(p: ContourPairing, s: number): Pick<ContourPairV1, 'time'> {
  if (s >= 1 || (p.a && p.b)) return {};
  return { time: p.a ? [0, s] : [roundNumber(1 - s, 6), 1] };
}

/** Both ends' splines with one knot structure: equalised, or one end collapsed to its point. */
function pairSplines(p: ContourPairing): [BSpline, BSpline] {
  // A still contour (paired with itself) already has one knot structure.
  if (p.a && p.a === p.b) return [p.a.spline, p.a.spline];
  if (p.a && p.b && p.corr) return equalizePair(p.a, p.b, p.corr);
  if (p.a) return [p.a.spline, collapsedSpline(p.a.spline, p.point!, p.keep)];
  return [collapsedSpline(p.b!.spline, p.point!, p.keep), p.b!.spline];
}
