// The measurable parts of how a blend looks (docs/design.md §9.1), over sampled
// frames: crossings, collapse of the filled area, holes keeping their winding.

import { frameContours } from '../frame/frame-contours.js';
import { checkDrawable } from '../format/check-drawable.js';
import type { BlendDocumentV1 } from '../format/types.js';
import { signedArea } from '../shape/signed-area.js';
import type { CubicContour } from '../shape/types.js';
import type { Polyline } from '../shape/polyline.js';
import { analyzeFlattened, flattenFrame, type ResolvedFrameOptions } from './analyze-frame.js';
import { resolveTimes, resolveTolerance, type AnalyzeBlendOptions } from './analyze-options.js';
import { documentExtent } from './document-extent.js';
import { inkContext, judgeInkPrepared, DEFAULT_INK_RESOLUTION, type InkJudgeOptions } from './ink.js';
import { inkPolylines } from './ink-raster.js';
import type { BlendAnalysis, BlendFrameAnalysis, FirstCrossing } from './types.js';

/**
 * Analyses a blend document at sampled frames (by default t = 0.05, 0.10, …, 0.95) and at its
 * two ends, with {@link analyzeFrame} on `frameContours(doc, t)` (the linear vertex path):
 *
 * - clean: no contour crosses itself and no two contours cross in any sampled frame; the ends
 *   are analysed too (`endsClean`), because a blend can only be asked to be clean when its
 *   inputs are. Judged under the document's fill rule (`fillRule`): under 'nonzero', outlines
 *   of the outline orientation may overlap (their union is painted; `overlaps`, see
 *   `analyzeFrame`); under 'evenodd' every crossing is a defect; a stroke document paints the
 *   union of its strokes, so two lines crossing overlap and only a line crossing itself is one;
 * - no collapse: minAreaRatio = min over the frames of |area(t)| / min(|area(0)|, |area(1)|),
 *   area being the filled area Σ signed areas, oriented so that the ends are positive;
 * - holes stay holes: every closed contour of odd depth keeps the orientation opposite to the
 *   outlines' in every frame, where the outline orientation is read from the document at t = 0
 *   (the depth-0 contours' summed area; at t = 1 if that is 0; `blend()` makes outlines
 *   positive). Contours collapsed to a point (|area| ≤ τ², e.g. at the degenerate end of a
 *   contour that grows from nothing) are not flips;
 * - ink (`judgeInk` on the same frames, unless the option `ink` is false): the share of the
 *   ink both ends paint that every frame keeps, and for line icons the drift of the line weight.
 *   A stroke document's ink is the stroked area at each frame's width (caps and joins as
 *   recorded; miters as bevels). The frames' polylines are shared with the crossing tests.
 *
 * Every frame is judged at the same resolution τ = tolerance × extent, the extent being that
 * of the whole document (`documentExtent`); see `findCrossings` for the tolerance policy.
 *
 * Cost: one `analyzeFrame` per time plus two, and one ink scan each (about 0.1 ms per frame
 * of an icon); a 19-frame analysis of a glyph blend takes a few milliseconds.
 *
 * @param doc - a blend document (format 1), e.g. from `blend()`; not modified
 * @param options - frames or times, and the resolution (see {@link AnalyzeBlendOptions})
 * @returns a new analysis
 * @throws FormatError if `doc` is not a drawable format-1 document
 * @throws RangeError for bad options
 */
export function analyzeBlend(doc: BlendDocumentV1, options: AnalyzeBlendOptions = {}): BlendAnalysis {
  return analyzeBlendReusing(doc, options, {});
}

/** What {@link analyzeBlendReusing} may take instead of computing it again. */
export interface AnalysisReuse {
  /** The document's contours at t (frameContours(doc, t), from a cache: not to be modified). */
  readonly frameAt?: (t: number) => CubicContour[];
  /** The analysis of the document's ends, from an analysis of the same document at the same tolerance (`ends` of it). */
  readonly ends?: BlendAnalysis['ends'];
}

/**
 * {@link analyzeBlend}, with frames and the ends' analysis given where a caller has them (the
 * quality guard analyses a document's frames in two batches and paints the same frames for its
 * ink judgement): the same result.
 */
export function analyzeBlendReusing(doc: BlendDocumentV1, options: AnalyzeBlendOptions, reuse: AnalysisReuse): BlendAnalysis {
  checkDrawable(doc);
  const frameAt = reuse.frameAt ?? ((t: number) => frameContours(doc, t));
  if (options === null || typeof options !== 'object') throw new TypeError('analyzeBlend options must be an object');
  const times = resolveTimes(options);
  const tolerance = resolveTolerance(options.tolerance);
  const inkOption = options.ink ?? true;
  if (inkOption !== true && inkOption !== false && (inkOption === null || typeof inkOption !== 'object')) {
    throw new RangeError(`option "ink" must be true, false or { resolution }, got ${String(inkOption)}`);
  }
  const extent = documentExtent(doc) || 1;
  const depths = doc.contours.map((c) => c.depth);
  // A stroke document paints the union of its strokes: lines crossing each other overlap.
  const fillRule = doc.fillRule;
  const strokes = doc.stroke !== undefined;

  const start = frameAt(0);
  const end = frameAt(1);
  const orientation = outlineSign(start, depths) || outlineSign(end, depths) || 1;
  // The still common ink is a layer under the moving contours (ResolvedFrameOptions.layers).
  const layers = doc.contours.some((c) => c.ink === 'shared') ? doc.contours.map((c) => (c.ink === 'shared' ? 1 : 0)) : undefined;
  const frameOptions: ResolvedFrameOptions = { tau: tolerance * extent, orientation, fillRule, strokes, ...(layers ? { layers } : {}) };
  // Between the ends, the still common ink is left out of the crossing search (it is the same
  // at every frame: the ends show its crossings; with moving contours it overlaps).
  const still = layers ? doc.contours.map((c) => c.ink === 'shared' && sameSpline(c.from, c.to)) : undefined;
  const betweenOptions: ResolvedFrameOptions = still && still.some(Boolean) ? { ...frameOptions, still } : frameOptions;
  // Ends analysed before are taken as they are, unless the ink judgement needs their polylines.
  const reuseEnds = inkOption === false ? reuse.ends : undefined;
  const endLines = reuseEnds ? null : { start: flattenFrame(start, frameOptions.tau), end: flattenFrame(end, frameOptions.tau) };
  const from = reuseEnds ? reuseEnds.from : analyzeFlattened(start, endLines!.start, depths, frameOptions);
  const to = reuseEnds ? reuseEnds.to : analyzeFlattened(end, endLines!.end, depths, frameOptions);
  const reference = Math.min(Math.abs(from.area), Math.abs(to.area));

  const frames: BlendFrameAnalysis[] = [];
  const frameLines: Polyline[][] = [];
  for (const t of times) {
    const contours = frameAt(t);
    const lines = flattenFrame(contours, frameOptions.tau);
    frameLines.push(lines);
    const a = analyzeFlattened(contours, lines, depths, betweenOptions);
    frames.push({ t, areaRatio: reference > 0 ? Math.abs(a.area) / reference : NaN, ...a });
  }
  let ink = null;
  if (inkOption !== false) {
    const inkOptions: InkJudgeOptions = {
      fillRule: doc.fillRule,
      resolution: inkOption === true ? DEFAULT_INK_RESOLUTION : inkOption.resolution,
      ...(doc.stroke ? { stroke: doc.stroke } : {}),
    };
    const ctx = inkContext(start, end, inkOptions);
    // The crossing tests' polylines serve when they are at least as fine as the lattice needs.
    const share = frameOptions.tau <= ctx.tolerance;
    const lines = (cs: readonly Polyline[], t: number) => (share ? cs : inkPolylines(frameAt(t), ctx.tolerance));
    const byTime = new Map<number, Polyline[]>();
    times.forEach((t, k) => byTime.set(t, frameLines[k]));
    const w = doc.stroke?.width;
    ink = judgeInkPrepared(
      ctx, lines(endLines!.start, 0), lines(endLines!.end, 1), (t) => lines(byTime.get(t)!, t), times,
      w ? (t) => (1 - t) * w[0] + t * w[1] : null, inkOptions.resolution ?? DEFAULT_INK_RESOLUTION,
    );
  }
  const sum = summarizeFrames(frames, depths);
  // (The fields in the order analyses have always had: reports print them.)
  return {
    clean: sum.clean,
    fillRule,
    endsClean: from.clean && to.clean,
    ends: { from, to },
    frames,
    selfCrossingFrames: sum.selfCrossingFrames,
    mutualCrossingFrames: sum.mutualCrossingFrames,
    selfCrossings: sum.selfCrossings,
    mutualCrossings: sum.mutualCrossings,
    overlapFrames: sum.overlapFrames,
    overlaps: sum.overlaps,
    firstCrossing: sum.firstCrossing,
    areaFrom: from.area,
    areaTo: to.area,
    minAreaRatio: sum.minAreaRatio,
    minAreaRatioAt: sum.minAreaRatioAt,
    holesKeepWinding: sum.holesKeepWinding,
    flips: sum.flips,
    firstFlip: sum.firstFlip,
    orientation,
    tolerance: tolerance * extent,
    extent,
    ink,
  };
}

/** Sign of the summed area of the closed depth-0 contours (0 when it is 0). */
function outlineSign(contours: readonly CubicContour[], depths: readonly number[]): -1 | 0 | 1 {
  let sum = 0;
  contours.forEach((c, i) => {
    if (c.closed && depths[i] % 2 === 0) sum += signedArea(c);
  });
  return sum > 0 ? 1 : sum < 0 ? -1 : 0;
}

/** Whether two splines are the same (knots and control points equal). */
function sameSpline(a: { knots: readonly number[]; points: readonly number[] }, b: { knots: readonly number[]; points: readonly number[] }): boolean {
  if (a.knots.length !== b.knots.length || a.points.length !== b.points.length) return false;
  for (let i = 0; i < a.knots.length; i++) if (a.knots[i] !== b.knots[i]) return false;
  for (let i = 0; i < a.points.length; i++) if (a.points[i] !== b.points[i]) return false;
  return true;
}

/**
 * `analyzeBlend(doc, { ink: false })` at `base`'s times for a document that is `under`'s
 * contours (the same objects) followed by still contours (`ink: 'shared'`, `from` = `to`: the
 * common ink laid under a blend, docs/design.md §6.8), found from `under`'s analysis `base`
 * instead of analysing every frame again. Between the ends the still contours are left out of
 * the crossing search, and each moving contour's verdicts do not depend on them, so every
 * frame's crossings are `base`'s; what changes is known at once: the still contours' areas
 * (the same at every frame) join each frame's, their orientation and collapse are the ends',
 * and the ends themselves are analysed afresh. The same result as the full analysis (tested);
 * null where the document is not of that form or its extent differs (analyse it in full).
 */
export function analyzeOverStill(doc: BlendDocumentV1, under: BlendDocumentV1, base: BlendAnalysis, options: Pick<AnalyzeBlendOptions, 'tolerance'> = {}): BlendAnalysis | null {
  const n = under.contours.length;
  if (doc.stroke !== undefined || under.stroke !== undefined || doc.fillRule !== under.fillRule || doc.contours.length <= n) return null;
  for (let i = 0; i < n; i++) if (doc.contours[i] !== under.contours[i]) return null;
  for (let i = n; i < doc.contours.length; i++) {
    const c = doc.contours[i];
    if (c.ink !== 'shared' || !c.closed || !sameSpline(c.from, c.to)) return null;
  }
  const tolerance = resolveTolerance(options.tolerance);
  const extent = documentExtent(doc) || 1;
  if (extent !== base.extent || tolerance * extent !== base.tolerance) return null;
  const depths = doc.contours.map((c) => c.depth);
  const start = frameContours(doc, 0), end = frameContours(doc, 1);
  const orientation = outlineSign(start, depths) || outlineSign(end, depths) || 1;
  if (orientation !== base.orientation) return null;
  const layers = doc.contours.map((c) => (c.ink === 'shared' ? 1 : 0));
  const frameOptions: ResolvedFrameOptions = { tau: tolerance * extent, orientation, fillRule: doc.fillRule, strokes: false, layers };
  const startLines = flattenFrame(start, frameOptions.tau);
  const from = analyzeFlattened(start, startLines, depths, frameOptions);
  const to = analyzeFlattened(end, flattenFrame(end, frameOptions.tau), depths, frameOptions);
  const reference = Math.min(Math.abs(from.area), Math.abs(to.area));
  // The still contours, as at the ends: their areas, flips, collapses and edges.
  const tau = frameOptions.tau;
  const stillAreas: number[] = [], stillFlipped: number[] = [], stillCollapsed: number[] = [];
  let stillSum = 0, stillEdges = 0;
  for (let i = n; i < doc.contours.length; i++) {
    const a = from.areas[i];
    stillAreas.push(a);
    stillSum += a;
    stillEdges += Math.max(0, startLines[i].vertices.length / 2 - 1);
    if (!(Math.abs(a) > tau * tau)) stillCollapsed.push(i);
    else if (Math.sign(a) !== (depths[i] % 2 === 0 ? orientation : -orientation)) stillFlipped.push(i);
  }
  const frames: BlendFrameAnalysis[] = base.frames.map((f) => {
    const area = f.area + orientation * stillSum;
    return {
      ...f, area, areaRatio: reference > 0 ? Math.abs(area) / reference : NaN, areas: [...f.areas, ...stillAreas],
      flipped: [...f.flipped, ...stillFlipped], collapsed: [...f.collapsed, ...stillCollapsed], edges: f.edges + stillEdges,
    };
  });
  return {
    ...base,
    ...summarizeFrames(frames, depths),
    endsClean: from.clean && to.clean,
    ends: { from, to },
    frames,
    areaFrom: from.area,
    areaTo: to.area,
    ink: null,
  };
}

/**
 * What an analysis says of its frames as a whole: crossings counted (frames and crossings, self
 * and mutual, overlaps), the first crossing and flip in time order, the least area ratio, flips
 * and whether every hole kept its winding.
 */
function summarizeFrames(frames: readonly BlendFrameAnalysis[], depths: readonly number[]) {
  let selfCrossingFrames = 0, mutualCrossingFrames = 0, selfCrossings = 0, mutualCrossings = 0;
  let overlapFrames = 0, overlaps = 0;
  let firstCrossing: FirstCrossing | null = null;
  let minAreaRatio = Infinity, minAreaRatioAt = NaN;
  let holesKeepWinding = true, flips = 0;
  let firstFlip: { t: number; contour: number } | null = null;
  for (const a of frames) {
    const t = a.t;
    if (a.selfCrossings > 0) selfCrossingFrames++;
    if (a.mutualCrossings > 0) mutualCrossingFrames++;
    if (a.overlaps > 0) overlapFrames++;
    selfCrossings += a.selfCrossings;
    mutualCrossings += a.mutualCrossings;
    overlaps += a.overlaps;
    if (a.crossings.length > 0 && (firstCrossing === null || t < firstCrossing.t)) {
      const c = a.crossings[0];
      firstCrossing = { t, contours: c.contours, point: c.point, kind: c.contours[0] === c.contours[1] ? 'self' : 'mutual' };
    }
    if (a.areaRatio < minAreaRatio) {
      minAreaRatio = a.areaRatio;
      minAreaRatioAt = t;
    }
    flips += a.flipped.length;
    for (const i of a.flipped) {
      if (depths[i] % 2 === 1) holesKeepWinding = false;
      if (firstFlip === null || t < firstFlip.t) firstFlip = { t, contour: i };
    }
  }
  if (minAreaRatio === Infinity || Number.isNaN(minAreaRatioAt)) {
    minAreaRatio = NaN;
    minAreaRatioAt = NaN;
  }
  return {
    clean: selfCrossingFrames === 0 && mutualCrossingFrames === 0,
    selfCrossingFrames, mutualCrossingFrames, selfCrossings, mutualCrossings, overlapFrames, overlaps,
    firstCrossing, minAreaRatio, minAreaRatioAt, holesKeepWinding, flips, firstFlip,
  };
}
