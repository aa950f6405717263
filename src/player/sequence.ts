// shapeblend/player/sequence: plays a blend sequence (blendSequence's document) as one
// animation: progress s ∈ [0, 1] over the whole sequence picks a step and a time in it, with
// per-step durations and easings. Dependency-free, like the player; its own entry, so the
// 2 KB player does not grow for documents that are not sequences.

import type { BlendDocumentV1 } from '../format/types.js';
import type { BlendDocumentJson } from '../format/json-types.js';
import type { Easing } from './easing.js';
import { drawAt } from './draw-at.js';
import { pathAt } from './path-at.js';
import type { PathSink } from './path-sink.js';
import type { VertexPathOptions } from './vertex-path.js';

/** A sequence as blendSequence makes it, or as a JSON import types it: what is played is its steps. */
export interface SequenceLike {
  readonly steps: readonly (BlendDocumentV1 | BlendDocumentJson)[];
}

/** How long each step lasts, relative to the others, and how it is eased. */
export interface SequenceTiming {
  /** One positive duration per step (any unit: only their ratios count) [equal]. */
  readonly durations?: readonly number[];
  /** One easing per step, or one for every step [linear]. */
  readonly easings?: readonly Easing[] | Easing;
}

/** Where progress s of a sequence falls: the step drawn, and the (eased) time in it. */
export interface SequencePlace {
  readonly step: number;
  readonly t: number;
}

/**
 * The step and document time of progress s ∈ [0, 1] over the whole sequence (clamped; NaN
 * counts as 0). Step i covers [Dᵢ, Dᵢ₊₁] of the cumulative durations over their sum; at a
 * boundary the later step starts (t = 0), except at s = 1, the last step's end.
 * @throws RangeError for timing that does not fit the sequence (naming the field)
 */
export function sequencePlace(seq: SequenceLike, s: number, timing: SequenceTiming = {}): SequencePlace {
  const n = seq.steps.length;
  const d = timing.durations;
  if (d !== undefined && (d.length !== n || !d.every((x) => x > 0 && x < Infinity))) {
    throw new RangeError(`timing.durations: expected ${n} positive finite numbers, one per step`);
  }
  const e = timing.easings;
  if (Array.isArray(e) && e.length !== n) throw new RangeError(`timing.easings: expected ${n} easings, one per step, or one function`);
  const total = d ? d.reduce((a, b) => a + b, 0) : n;
  const at = (s > 0 ? (s < 1 ? s : 1) : 0) * total;
  const len = (i: number) => (d ? d[i] : 1);
  let step = 0, start = 0;
  while (step < n - 1 && at >= start + len(step)) start += len(step++);
  const u = Math.min(1, (at - start) / len(step));
  const ease = typeof e === 'function' ? e : e ? e[step] : undefined;
  return { step, t: ease ? ease(u) : u };
}

/** SVG path data of a sequence at progress s (see sequencePlace), as pathAt draws the step. */
export function sequencePathAt(seq: SequenceLike, s: number, timing?: SequenceTiming, o?: VertexPathOptions): string {
  const { step, t } = sequencePlace(seq, s, timing);
  return pathAt(seq.steps[step], t, o);
}

/** Draws a sequence at progress s into a sink (a canvas context, a Path2D), as drawAt does. */
export function drawSequenceAt(sink: PathSink, seq: SequenceLike, s: number, timing?: SequenceTiming, o?: VertexPathOptions): void {
  const { step, t } = sequencePlace(seq, s, timing);
  drawAt(sink, seq.steps[step], t, o);
}
