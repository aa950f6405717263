// Animation control: a timeline over one or more blend documents, drawn into an SVG <path>, a
// canvas, or a callback.

import type { BlendDocumentV1 } from '../format/types.js';
import { drawAt } from './draw-at.js';
import { type Easing, easings } from './easing.js';
import { pathAt } from './path-at.js';
import type { VertexPathOptions } from './vertex-path.js';

/**
 * Where frames go: an SVG `<path>` (its `d` is set, and a stroke document's `stroke-width`), a
 * 2-D canvas context (cleared, drawn, then filled with the document's fill rule or, for a
 * stroke document, stroked with its width at t, caps and joins), or a function given the path
 * data, the eased t and a stroke document's width at t.
 */
export type PlayerTarget = { setAttribute(name: string, value: string): void } | CanvasRenderingContext2D | ((d: string, t: number, strokeWidth?: number) => void);

/** The clock, injectable for tests; requestAnimationFrame and performance.now by default. */
export interface Scheduler {
  request(cb: (now: number) => void): number;
  cancel(id: number): void;
  now(): number;
}

export interface PlayerOptions extends VertexPathOptions {
  /** Milliseconds for the whole timeline (all documents) [1000]. */
  duration?: number;
  /** A named easing or a function [easeInOut]. */
  easing?: keyof typeof easings | Easing;
  /** Repeat forever (true) or this many times in all [false = once]. */
  loop?: boolean | number;
  /** Every other repetition runs backwards [false]. */
  alternate?: boolean;
  /** Start playing at once [true]. */
  autoplay?: boolean;
  /** Honour prefers-reduced-motion by showing the last frame instead of animating [true]. */
  reducedMotion?: boolean;
  /** Called after each frame is drawn, with the eased timeline progress in [0, 1]. */
  onFrame?: (t: number) => void;
  /** Called when the timeline ends (never while looping forever). */
  onEnd?: () => void;
  scheduler?: Scheduler;
}

export interface Player {
  play(): void;
  pause(): void;
  /** Shows timeline progress p ∈ [0, 1] (before easing, over all repetitions). */
  seek(p: number): void;
  /** Runs the other way from where it is. */
  reverse(): void;
  /** Stops for good; later calls do nothing. */
  destroy(): void;
  readonly playing: boolean;
  /** Progress within the current repetition, in [0, 1], before easing. */
  readonly progress: number;
}

/**
 * Plays one document, or several as one timeline (A→B, B→C, … each taking an equal share):
 * eased progress e maps to document ⌊e·m⌋ at its local t. Documents are checked here, once
 * (FormatError if one cannot be drawn, or asks for the intrinsic path without `o.intrinsic`):
 * the first frame is drawn before this returns, and frames never throw afterwards.
 */
export function createPlayer(docs: BlendDocumentV1 | BlendDocumentV1[], target: PlayerTarget, o: PlayerOptions = {}): Player {
  const list = ([] as BlendDocumentV1[]).concat(docs);
  // Check every document (and its vertex paths) before the first frame: errors surface here.
  list.forEach((d) => pathAt(d, 0.5, o));
  const sch: Scheduler = o.scheduler ?? { request: (cb) => requestAnimationFrame(cb), cancel: (id) => cancelAnimationFrame(id), now: () => performance.now() };
  const ease = typeof o.easing === 'function' ? o.easing : easings[o.easing ?? 'easeInOut'];
  const reps = o.loop === true ? Infinity : Math.max(1, +(o.loop || 1));
  let pos = 0; // position in repetitions, 0 … reps
  let dir = 1;
  let id = 0;
  let last = 0;
  let alive = true;
  const progress = () => {
    const rep = Math.min(Math.floor(pos), reps - 1);
    return o.alternate && rep % 2 ? 1 + rep - pos : pos - rep;
  };
  const draw = () => {
    const e = ease(progress());
    const x = Math.min(Math.max(e, 0), 1) * list.length;
    const i = Math.min(list.length - 1, Math.floor(x));
    const doc = list[i];
    const t = x - i;
    const s = doc.stroke;
    // A stroke document's width at t, like its knots (NaN in an unchecked width counts as 0).
    const w = s && ((1 - t) * s.width[0] + t * s.width[1] || 0);
    if (typeof target === 'function') target(pathAt(doc, t, o), e, w);
    else if ('canvas' in target) {
      target.clearRect(0, 0, target.canvas.width, target.canvas.height);
      target.beginPath();
      drawAt(target, doc, t, o);
      if (s) (target.lineWidth = w as number), (target.lineCap = s.cap), (target.lineJoin = s.join), target.stroke();
      else target.fill(doc.fillRule);
    } else {
      target.setAttribute('d', pathAt(doc, t, o));
      if (s) target.setAttribute('stroke-width', w as never);
    }
    o.onFrame?.(e);
  };
  const tick = (now: number) => {
    pos = Math.min(Math.max(pos + (dir * (now - last)) / (o.duration ?? 1000), 0), reps);
    last = now;
    draw();
    // Ends only at the far end in the direction of travel (a first frame stamped no later than
    // play() leaves pos where it was, which must not count as the end).
    id = (dir > 0 ? pos < reps : pos > 0) ? sch.request(tick) : 0;
    if (!id) o.onEnd?.();
  };
  const p: Player = {
    play() {
      if (id || !alive) return;
      if (pos === (dir > 0 ? reps : 0)) pos = dir > 0 ? 0 : reps;
      last = sch.now();
      id = sch.request(tick);
    },
    pause() {
      if (id) sch.cancel(id);
      id = 0;
    },
    seek(q) {
      // NaN counts as 0, like every t the player is given.
      pos = (Math.min(Math.max(q, 0), 1) || 0) * (reps < Infinity ? reps : 1);
      if (alive) draw();
    },
    reverse() {
      dir = -dir;
    },
    destroy() {
      p.pause();
      alive = false;
    },
    get playing() {
      return id > 0;
    },
    get progress() {
      return progress();
    },
  };
  if (o.reducedMotion !== false && globalThis.matchMedia?.('(prefers-reduced-motion: reduce)').matches) p.seek(1);
  else {
    draw();
    if (o.autoplay !== false) p.play();
  }
  return p;
}
