// Whether two letters of a text blend can touch at some time (docs/design.md §11.7), bounded
// without drawing a frame. With the linear vertex path a control point at time t ∈ [t₀, t₁]
// lies on the segment between its places at t₀ and t₁ (a contour with its own `time` window
// moves monotonically in it), and each span of a cubic B-spline lies in the convex hull of its
// four control points: so the box of a span's control points at t₀ and t₁ holds that span at
// every time between. Letters whose span boxes never meet cannot touch; where they do, the time
// interval is halved, down to 1/32 of the blend. The intrinsic path has no such bound.

import type { ContourPairV1 } from '../format/types.js';
import { resolveTimes } from '../analyze/analyze-options.js';
import { splineAt } from '../frame/frame-contours.js';

/** Halvings of the timeline before two letters are taken to possibly touch. */
const DEPTH = 5;

type Box = [number, number, number, number];

/** Where two letters may meet: at an end, and at which of the analysis' 19 frames. */
export interface ContactTimes {
  /** Their span boxes meet at t = 0 or t = 1. */
  readonly ends: boolean;
  /** The frames among t = 0.05 … 0.95 (analyzeBlend's default) at which they may meet. */
  readonly times: readonly number[];
}

/**
 * Where the letters' contours (`a`, `b`) may meet. With the linear path: the time intervals
 * whose span boxes still meet after DEPTH halvings, and the frames inside them (a frame outside
 * every such interval provably has no contact). With a contour on the intrinsic path, whose
 * frames have no bound between times: the frames at which the span boxes of the frames' own
 * control points meet (the verdict is about those frames, as the letters' own checks are).
 * @param margin how close counts as touching (the analysis' resolution)
 */
export function contactTimes(a: readonly ContourPairV1[], b: readonly ContourPairV1[], margin: number): ContactTimes {
  if (a.length === 0 || b.length === 0) return { ends: false, times: [] };
  if (a.some((c) => c.path === 'intrinsic') || b.some((c) => c.path === 'intrinsic')) {
    const boxesAt = (group: readonly ContourPairV1[], t: number, m: number) => spanBoxesOf(group.map((c) => [splineAt(c, t).points]), m);
    const at = (t: number) => boxesMeet(boxesAt(a, t, margin), boxesAt(b, t, 0));
    return { ends: at(0) || at(1), times: FRAME_TIMES.filter(at) };
  }
  const meet = (t0: number, t1: number) => boxesMeet(spanBoxes(a, t0, t1, margin), spanBoxes(b, t0, t1, 0));
  const flagged: Array<[number, number]> = [];
  const visit = (t0: number, t1: number, depth: number): void => {
    if (!meet(t0, t1)) return;
    if (depth === DEPTH) return void flagged.push([t0, t1]);
    const m = (t0 + t1) / 2;
    visit(t0, m, depth + 1);
    visit(m, t1, depth + 1);
  };
  visit(0, 1, 0);
  if (flagged.length === 0) return { ends: false, times: [] };
  return { ends: meet(0, 0) || meet(1, 1), times: FRAME_TIMES.filter((t) => flagged.some(([t0, t1]) => t0 <= t && t <= t1)) };
}

/** False when the letters provably never meet (neither at an end nor in a frame: see contactTimes), else true. */
export function lettersMayMeet(a: readonly ContourPairV1[], b: readonly ContourPairV1[], margin: number): boolean {
  const c = contactTimes(a, b, margin);
  return c.ends || c.times.length > 0;
}

/** The analysis' 19 frames, t = 0.05 … 0.95 (analyzeBlend's default times). */
const FRAME_TIMES: readonly number[] = resolveTimes({});

/**
 * The span boxes of contours (grown by `margin`), with the box of them all first. Each contour
 * is given as its control polygons at one or more times (one polygon: a frame; two: the ends of
 * a time interval, between which a linear-path control point moves on a segment); span s takes
 * control points s … s + 3 of every polygon.
 */
function spanBoxesOf(contours: readonly (readonly (readonly number[])[])[], margin: number): Box[] {
  const all: Box = [Infinity, Infinity, -Infinity, -Infinity];
  const out: Box[] = [all];
  for (const polygons of contours) {
    const n = polygons[0].length / 2;
    for (let s = 0; s === 0 || s + 3 < n; s++) {
      const box: Box = [Infinity, Infinity, -Infinity, -Infinity];
      for (const p of polygons) {
        for (let i = s; i < Math.min(n, s + 4); i++) {
          if (p[2 * i] < box[0]) box[0] = p[2 * i];
          if (p[2 * i + 1] < box[1]) box[1] = p[2 * i + 1];
          if (p[2 * i] > box[2]) box[2] = p[2 * i];
          if (p[2 * i + 1] > box[3]) box[3] = p[2 * i + 1];
        }
      }
      box[0] -= margin; box[1] -= margin; box[2] += margin; box[3] += margin;
      out.push(box);
      if (box[0] < all[0]) all[0] = box[0];
      if (box[1] < all[1]) all[1] = box[1];
      if (box[2] > all[2]) all[2] = box[2];
      if (box[3] > all[3]) all[3] = box[3];
    }
  }
  return out;
}

/** Every span's box over [t0, t1] of linear-path contours (grown by `margin`), with the box of them all first. */
function spanBoxes(group: readonly ContourPairV1[], t0: number, t1: number, margin: number): Box[] {
  return spanBoxesOf(group.map((c) => [splineAt(c, t0).points, splineAt(c, t1).points]), margin);
}

function overlap(a: Box, b: Box): boolean {
  return a[0] <= b[2] && b[0] <= a[2] && a[1] <= b[3] && b[1] <= a[3];
}

/** Whether any span box of one meets any of the other (the boxes of all first). */
function boxesMeet(a: readonly Box[], b: readonly Box[]): boolean {
  if (!overlap(a[0], b[0])) return false;
  for (let i = 1; i < a.length; i++) {
    if (!overlap(a[i], b[0])) continue;
    for (let j = 1; j < b.length; j++) if (overlap(a[i], b[j])) return true;
  }
  return false;
}
