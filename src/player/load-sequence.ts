// Blend sequences (blendSequence's documents) in the components and the element, on demand: the
// code that decodes and plays a sequence (attach-sequence.ts, with decodeSequence and
// shapeblend/player/sequence) is loaded with a dynamic import(), which bundlers split into a
// chunk of its own, so pages that show only single documents do not fetch it. What stays here is
// what a first render needs before that chunk is there (a server render included): telling a
// sequence from a document, its steps for the view box and paint, and a stand-in frame. Not part
// of the player's entry point, so not of its 2 KB.

import { FormatError } from '../format/format-error.js';
import type { BlendDocumentJson } from '../format/json-types.js';
import type { BlendSequenceV1 } from '../format/types.js';

/** The sequence type, for the layers above the player (the element imports only the player's modules). */
export type { BlendSequenceV1 };
import { checkData, staticFrame, type BlendData, type PlayProps } from './attach-blend.js';
import type { Easing, easings } from './easing.js';

/** A sequence as a JSON import or JSON.parse types it (checked when first drawn), or as blendSequence makes it. */
export interface BlendSequenceJson {
  format: string;
  version: number;
  loop?: boolean;
  steps: readonly BlendDocumentJson[];
}

/** What the components and the element show: one document, several as one timeline, or a sequence. */
export type ShapeBlendData = BlendData | BlendSequenceV1 | BlendSequenceJson;

/** One step's timing (the export option `steps` has the same shape). */
export interface StepTiming {
  /** Milliseconds of this step [the `duration` prop, 1000]. */
  readonly duration?: number;
  /** A named easing or a function [the `easing` prop, easeInOut]. */
  readonly easing?: keyof typeof easings | Easing;
}

/** The playback props, with a sequence's per-step timing. */
export interface SequencePlayProps extends PlayProps {
  /**
   * A sequence's steps: each one's duration (ms) and easing, one entry per step [every step
   * `duration` long, eased by `easing`]. A run is the whole sequence, as long as its steps
   * together. Ignored for a document that is not a sequence.
   */
  steps?: readonly StepTiming[];
}

/** Whether `data` is a blend sequence (by its format field; decodeSequence checks the rest). */
export function isSequence(data: unknown): data is BlendSequenceV1 | BlendSequenceJson {
  return typeof data === 'object' && data !== null && !Array.isArray(data) && (data as { format?: unknown }).format === 'shapeblend-sequence';
}

/**
 * The documents of `data` for what looks at every frame's geometry or paint (the view box, the
 * paint, whether the intrinsic path is needed): a sequence's steps, else `data` itself.
 */
export function docsOf(data: ShapeBlendData): BlendData {
  if (!isSequence(data)) return data;
  return Array.isArray(data.steps) ? (data.steps as BlendData) : [];
}

/**
 * Checks a sequence's envelope and every step for drawing (checkData), with the errors rooted in
 * their step ($.steps[1].contours[0]…), as decodeSequence names them. The lazily loaded
 * decodeSequence checks the rest (version, sizes, metadata) before anything plays.
 * @throws FormatError
 */
export function checkSequenceSteps(seq: BlendSequenceV1 | BlendSequenceJson): void {
  const steps = seq.steps as unknown;
  if (!Array.isArray(steps) || steps.length === 0) throw new FormatError('bad-structure', '$.steps', 'expected a non-empty array of blend documents');
  steps.forEach((step, i) => {
    try {
      checkData(step);
    } catch (e) {
      if (e instanceof FormatError) throw new FormatError(e.code, e.path.replace(/^\$/, `$.steps[${i}]`), e.message.slice(e.path.length + 2));
      throw e;
    }
  });
}

/**
 * The `steps` prop against the sequence: one entry per step, or absent.
 * @throws RangeError naming the prop and both counts
 */
export function checkStepTiming(seq: BlendSequenceV1 | BlendSequenceJson, steps: readonly StepTiming[] | undefined): void {
  if (steps === undefined || steps === null) return;
  const n = Array.isArray(seq.steps) ? seq.steps.length : 0;
  if (!Array.isArray(steps) || steps.length !== n) {
    throw new RangeError(`ShapeBlend steps: expected ${n} entries { duration, easing }, one per step of the sequence, got ${Array.isArray(steps) ? steps.length : typeof steps}`);
  }
}

/**
 * The frame shown before the sequence code is there (a server render, the first render in a
 * browser): at progress 0 step 0's start, at 1 the last step's end, both exact; strictly in
 * between the nearer of the two (`pending`), as staticFrame does for a document waiting for the
 * intrinsic path. The components draw the true frame once the chunk has loaded.
 * @throws FormatError (rooted in its step) if a step cannot be drawn
 */
export function sequenceStandIn(seq: BlendSequenceV1 | BlendSequenceJson, p: number, o: Pick<PlayProps, 'path' | 'intrinsic'> = {}): { d: string; strokeWidth?: number; pending?: boolean } {
  checkSequenceSteps(seq);
  const steps = seq.steps as BlendDocumentJson[];
  const q = p > 0 ? (p < 1 ? p : 1) : 0;
  const end = q > 0.5;
  const frame = staticFrame(steps[end ? steps.length - 1 : 0], end ? 1 : 0, o);
  return q % 1 ? { ...frame, pending: true } : frame;
}

/** The sequence chunk's exports. */
export type SequenceModule = typeof import('./attach-sequence.js');

let loaded: SequenceModule | undefined;
let loading: Promise<SequenceModule> | undefined;

/** The sequence chunk if it has been loaded already (synchronously usable), else undefined. */
export const loadedSequence = (): SequenceModule | undefined => loaded;

/**
 * Loads the sequence chunk (once; later calls share the promise). A failed load (a chunk that
 * could not be fetched) rejects, and the next call tries again.
 */
export function loadSequence(): Promise<SequenceModule> {
  loading ??= import('./attach-sequence.js').then(
    (m) => (loaded = m),
    (e: unknown) => {
      loading = undefined;
      throw e;
    },
  );
  return loading;
}
