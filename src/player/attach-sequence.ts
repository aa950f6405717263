// The sequence chunk of the components and the element (loaded by load-sequence.ts with a
// dynamic import): decodes a blend sequence and plays it as one animation into an SVG <path> or
// a <canvas>, with everything attachBlend does for a document (reduced motion as a cross-fade,
// loop, alternate, reverse, a canvas's look).

import { decodeSequence } from '../format/decode-sequence.js';
import type { BlendSequenceV1 } from '../format/types.js';
import { attachBlend, clampProgress, isCanvas, staticFrame, type CanvasLook, type PlayProps } from './attach-blend.js';
import { easings, type Easing } from './easing.js';
import type { Player } from './create-player.js';
import { loadedIntrinsic } from './load-intrinsic.js';
import { pathAt } from './path-at.js';
import type { BlendSequenceJson, SequencePlayProps, StepTiming } from './load-sequence.js';
import { sequencePlace, type SequenceTiming } from './sequence.js';

const decoded = new WeakMap<object, BlendSequenceV1>();

/**
 * decodeSequence, once per sequence object (a component renders the same data many times).
 * @throws FormatError with a JSON path inside its step ($.steps[1].contours[0]…)
 */
export function decodeOnce(seq: BlendSequenceV1 | BlendSequenceJson | string): BlendSequenceV1 {
  if (typeof seq === 'string') return decodeSequence(seq);
  let d = decoded.get(seq);
  if (!d) decoded.set(seq, (d = decodeSequence(seq)));
  return d;
}

const easingOf = (e: PlayProps['easing']): Easing | undefined => (typeof e === 'function' ? e : e !== undefined && Object.hasOwn(easings, e) ? easings[e] : undefined);

/**
 * The timing of a run through `n` steps: step i lasts steps[i].duration ms (else `duration`,
 * else 1000) and is eased by steps[i].easing (else `easing`, else easeInOut); `linear` drops the
 * easings (a `progress` prop is linear, as it is for a document). `total` is the run's length.
 * Unusable values fall back like the props do (a duration that is not positive, an unknown name).
 * The timing's durations are the steps' when any step gives one, else absent (equal shares).
 */
export function stepTiming(n: number, p: SequencePlayProps, linear = false): { timing: SequenceTiming; total: number } {
  const base = p.duration! > 0 && p.duration! < Infinity ? p.duration! : 1000;
  const ease = easingOf(p.easing) ?? easings.easeInOut;
  const durations: number[] = [];
  const eased: Easing[] = [];
  for (let i = 0; i < n; i++) {
    const s: StepTiming | undefined = p.steps?.[i];
    const d = s?.duration;
    durations.push(d! > 0 && d! < Infinity ? d! : base);
    eased.push(easingOf(s?.easing) ?? ease);
  }
  // Without per-step durations the steps share the run equally: no durations for sequencePlace,
  // so that each frame is sequencePathAt(seq, s, { easings }) to the last digit (its arithmetic
  // on 1000 ms steps rounds differently from that on steps of 1).
  const given = p.steps?.some((st) => st?.duration !== undefined) ? durations : undefined;
  return { timing: linear ? { durations: given } : { durations: given, easings: eased }, total: durations.reduce((a, b) => a + b, 0) };
}

/**
 * A frame of the sequence at run progress p (linear over the run: the step durations place the
 * step boundaries, no easing), and a stroke sequence's width there: what a component renders
 * statically. A step that needs the intrinsic path without `o.intrinsic` is drawn as
 * staticFrame draws such a document (exact at its ends, else the nearer end, `pending`).
 */
export function sequenceFrame(seq: BlendSequenceV1, p: number, props: SequencePlayProps, o: Pick<PlayProps, 'path' | 'intrinsic'> = {}): { d: string; strokeWidth?: number; pending?: boolean } {
  const { step, t } = sequencePlace(seq, clampProgress(p), stepTiming(seq.steps.length, props, true).timing);
  return staticFrame(seq.steps[step], t, o);
}

/**
 * The value attachBlend's player is to take for "step `step` at time t": its timeline over the
 * n steps draws document ⌊e·n⌋ at e·n − ⌊e·n⌋. Rounding in (step + t)/n·n could land on the
 * neighbouring step (the previous one's end for t = 0, the next one's start for t near 1), which
 * is the same shape listed differently: e is moved by a few ulps until it lands in `step`. The
 * time drawn is then t to within an ulp or so, which can still flip the last rounded digit of a
 * coordinate; an SVG path gets the exact frame afterwards (see attachSequence).
 */
function timelineValue(step: number, t: number, n: number): number {
  const u = t > 0 ? (t < 1 ? t : 1) : 0;
  let e = (step + u) / n;
  for (let k = 0; k < 64 && step < n - 1 && Math.floor(e * n) > step; k++) e -= e * Number.EPSILON;
  for (let k = 0; k < 64 && Math.floor(e * n) < step; k++) e += e * Number.EPSILON;
  return e;
}

/**
 * A player drawing sequence `seq` into `el` (as attachBlend draws a document): progress s over
 * the whole run, step and step time from sequencePlace with stepTiming's durations and easings,
 * the run as long as its steps together. `live()` is read as attachBlend reads it: duration,
 * easing, steps, alternate and the callbacks on every frame; onFrame gets s (before the
 * per-step easings), and `progress` of the player is s. With `progress` set the player shows
 * that s, linear (durations count, easings do not), and never plays. Reduced motion: a run
 * cross-fades from its start frame (step 0's start, or the last step's end going back) to its
 * end frame; a sequence looping forever stands still.
 */
export function attachSequence(el: Element, seq: BlendSequenceV1, live: () => SequencePlayProps, look?: CanvasLook): Player {
  const init = live();
  const controlled = init.progress !== undefined && init.progress !== null;
  const n = seq.steps.length;
  // The run progress behind the frame being drawn, and its place (the player asks for its
  // easing, draws, then reports the frame: nothing else runs in between).
  let s = 0;
  let at = { step: 0, t: 0 };
  // Whether the player's own arithmetic misses the place (its step and time from the timeline
  // value, as createPlayer computes them): only then is the frame redrawn.
  let missed = false;
  const map: Easing = (x) => {
    s = x;
    at = sequencePlace(seq, x, stepTiming(n, live(), controlled).timing);
    const e = timelineValue(at.step, at.t, n);
    const v = (e > 0 ? (e < 1 ? e : 1) : 0) * n, drawn = Math.min(n - 1, Math.floor(v));
    missed = drawn !== at.step || v - drawn !== (at.t > 0 ? (at.t < 1 ? at.t : 1) : 0);
    return e;
  };
  // On an SVG path a frame the player drew off the step's exact time (by an ulp) is redrawn at
  // it, so that `d` is sequencePathAt's to the last digit (a canvas cannot show the difference).
  // With equal steps no frame misses (0 of 100,001 progress values on 3 steps); with unequal
  // durations about two thirds still do (61 % for 400/800/400 ms): those are drawn twice.
  const path = isCanvas(el) ? undefined : el;
  const o = { path: init.path, intrinsic: init.intrinsic ?? loadedIntrinsic() };
  const exact = () => {
    const doc = seq.steps[at.step];
    // Clamped as the player clamps it (an easing may overshoot).
    const t = at.t > 0 ? (at.t < 1 ? at.t : 1) : 0;
    path!.setAttribute('d', pathAt(doc, t, o));
    const w = doc.stroke?.width;
    // The player's stroke width at t, from the same t.
    if (w) path!.setAttribute('stroke-width', String((1 - t) * w[0] + t * w[1] || 0));
  };
  // attachBlend plays the steps as an uncontrolled timeline whose easing is `map`; a `progress`
  // prop is kept out of it (attachBlend would make it linear over equal shares) and applied by seeking.
  const props: PlayProps = {
    progress: undefined,
    get playing() { return !controlled && live().playing !== false; },
    get duration() { return stepTiming(n, live()).total; },
    easing: map,
    loop: controlled ? false : init.loop,
    get alternate() { return !controlled && Boolean(live().alternate); },
    path: init.path,
    intrinsic: init.intrinsic,
    reducedMotion: init.reducedMotion,
    scheduler: init.scheduler,
    onEnd: () => live().onEnd?.(),
    onFrame: () => {
      if (path && missed) exact();
      live().onFrame?.(s);
    },
  };
  const inner = attachBlend(el, seq.steps, () => props, look);
  if (controlled) inner.seek(clampProgress(init.progress));
  return inner;
}
