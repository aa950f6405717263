// The results of the blend analysis: per frame and over a whole blend.

import type { Point } from '../shape/types.js';
import type { InkJudgement } from './ink.js';

/** One place where contours cross. */
export interface Crossing {
  /** The two contours, in increasing order; equal when a contour crosses itself. */
  readonly contours: readonly [number, number];
  /** Approximately where (user units): the crossing of two edges of the flattened contours. */
  readonly point: Point;
}

/** What {@link analyzeFrame} finds in one set of contours. */
export interface FrameAnalysis {
  /** No crossing that is a defect under the judged rule (overlaps are not defects). */
  readonly clean: boolean;
  /**
   * The rule the crossings were judged under: 'nonzero' when asked for, else 'evenodd' (strict:
   * every crossing between contours is a defect).
   */
  readonly fillRule: 'nonzero' | 'evenodd';
  /** Crossings of a contour with itself. */
  readonly selfCrossings: number;
  /** Crossings between two different contours that are defects (outlines, holes, any pair; not overlaps). */
  readonly mutualCrossings: number;
  /**
   * Under 'nonzero': crossings between two different closed contours that both wind like the
   * outlines (their union is painted, no defect). 0 under 'evenodd'.
   */
  readonly overlaps: number;
  /** Every crossing that is a defect, ordered by contour pair. */
  readonly crossings: readonly Crossing[];
  /** The overlaps' crossings, ordered by contour pair. */
  readonly overlapCrossings: readonly Crossing[];
  /**
   * Filled area: Σ signed areas of the closed contours times the outline orientation (so it is
   * positive for a well-formed frame). Equal to the area drawn when no contour crosses (where
   * outlines overlap it counts the overlap twice; the ink judgement measures what is painted).
   */
  readonly area: number;
  /** Signed area of each contour (exact for the cubics; 0 for open contours). */
  readonly areas: readonly number[];
  /**
   * Closed contours whose orientation is the opposite of the one their depth asks for
   * (outlines, even depth: the outline orientation; holes, odd depth: the other one).
   * Collapsed contours are never listed.
   */
  readonly flipped: readonly number[];
  /** Closed contours with |area| ≤ τ² (a point, or a sliver below the analysis resolution). */
  readonly collapsed: readonly number[];
  /** Number of edges of the flattened contours (vertices − 1 per contour): the size of the test. */
  readonly edges: number;
}

/** The analysis of one sampled frame of a blend. */
export interface BlendFrameAnalysis extends FrameAnalysis {
  /** The frame's time, 0 … 1. */
  readonly t: number;
  /** |area(t)| / min(|area(0)|, |area(1)|) (NaN when an end has no area). */
  readonly areaRatio: number;
}

/** The first crossing in time order, with its frame. */
export interface FirstCrossing extends Crossing {
  readonly t: number;
  /** 'self' when a contour crosses itself, 'mutual' when two contours cross. */
  readonly kind: 'self' | 'mutual';
}

/** What {@link analyzeBlend} finds in a blend document. */
export interface BlendAnalysis {
  /**
   * No crossing that is a defect under the judged rule (`fillRule`) in any sampled frame (the
   * ends are not sampled frames). Overlaps of outlines under 'nonzero' are not defects.
   */
  readonly clean: boolean;
  /**
   * The rule the crossings were judged under: the document's fill rule for a filled document;
   * 'evenodd' (strict) for a stroke document, whose stroked lines show every crossing whichever
   * way they run.
   */
  readonly fillRule: 'nonzero' | 'evenodd';
  /**
   * Neither end has a crossing. Cleanness can only be asked of a blend whose ends are clean:
   * when this is false, crossings in the frames may come from the inputs themselves.
   */
  readonly endsClean: boolean;
  /** The two ends, t = 0 and t = 1, analysed like the frames. */
  readonly ends: { readonly from: FrameAnalysis; readonly to: FrameAnalysis };
  /** The sampled frames, in the order of their times. */
  readonly frames: readonly BlendFrameAnalysis[];
  /** Sampled frames with a self-crossing / with a crossing between contours. */
  readonly selfCrossingFrames: number;
  readonly mutualCrossingFrames: number;
  /** Crossings summed over the sampled frames. */
  readonly selfCrossings: number;
  readonly mutualCrossings: number;
  /** Sampled frames where outlines overlap (under 'nonzero'; no defect), and those overlaps summed. */
  readonly overlapFrames: number;
  readonly overlaps: number;
  /** The first crossing of the earliest sampled frame that has one, or null. */
  readonly firstCrossing: FirstCrossing | null;
  /** Filled area of the ends (positive: oriented by the outlines at t = 0). */
  readonly areaFrom: number;
  readonly areaTo: number;
  /**
   * min over the sampled frames of |area(t)| / min(|area(0)|, |area(1)|): 1 for a blend of a
   * shape with itself, near 0 when a frame collapses. NaN when an end has no area (open
   * contours only) or no frame was sampled.
   */
  readonly minAreaRatio: number;
  /** The time of the frame with the least area ratio (NaN when minAreaRatio is NaN). */
  readonly minAreaRatioAt: number;
  /** No hole (odd-depth contour) has the orientation of an outline in any sampled frame. */
  readonly holesKeepWinding: boolean;
  /** (frame, contour) pairs, over the sampled frames, whose orientation flipped (holes or outlines). */
  readonly flips: number;
  /** The earliest flip, or null. */
  readonly firstFlip: { readonly t: number; readonly contour: number } | null;
  /** Outline orientation of the document: the sign of the depth-0 area at t = 0 (+1 or −1). */
  readonly orientation: 1 | -1;
  /** The analysis resolution τ in user units (tolerance × extent). */
  readonly tolerance: number;
  /** The document's extent: the larger side of the bounding box of both ends' control points. */
  readonly extent: number;
  /**
   * The ink judgement on the same frames (`judgeInk`: shared ink kept, line weight drift) under
   * the document's fill rule; for a stroke document, of the stroked area at each frame's width.
   * null when the option `ink` is false.
   */
  readonly ink: InkJudgement | null;
}
