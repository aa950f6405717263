// Animation control: a timeline over one or more blend documents, drawn into an SVG <path>, a
// canvas, or a callback.

import type { BlendDocumentJson } from '../format/json-types.js';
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

/** How a player honours reduced motion: see PlayerOptions.reducedMotion. */
export type ReducedMotion = 'user' | 'always' | 'never' | boolean;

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
  /**
   * Reduced motion ['user']: 'user' (or true) follows the reader's prefers-reduced-motion, read
   * whenever a run starts; 'always' reduces; 'never' (or false) always animates. Reduced, a run
   * shows no in-between frames: play() (and autoplay) jumps straight to the timeline's end in the
   * direction of travel, draws it and calls onEnd; a timeline that loops forever stays on the
   * frame it shows (one still frame). seek() still shows the frame asked for.
   */
  reducedMotion?: ReducedMotion;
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
export function createPlayer(docs: BlendDocumentV1 | BlendDocumentJson | readonly (BlendDocumentV1 | BlendDocumentJson)[], target: PlayerTarget, o: PlayerOptions = {}): Player {
  // Checked below (pathAt checks each document on first use), then used as the strict type.
  const list = ([] as BlendDocumentV1[]).concat(docs as BlendDocumentV1[]);
  // Check every document (and its vertex paths) before the first frame: errors surface here.
  list.map((d) => pathAt(d, 0.5, o));
  const sch: Scheduler = o.scheduler ?? { request: (cb) => requestAnimationFrame(cb), cancel: (id) => cancelAnimationFrame(id), now: () => performance.now() };
  // A name is looked up; a function is not a key of `easings` (bytes count: no typeof test).
  const ease = (easings[(o.easing ?? 'easeInOut') as 'linear'] ?? o.easing) as Easing;
  const reps = o.loop === true ? Infinity : (o.loop as number) > 1 ? +o.loop! : 1;
  // The repetitions a seek spans: all of them, or the first of a timeline looping forever.
  const span = reps < Infinity ? reps : 1;
  let pos = 0; // position in repetitions, 0 … reps
  let dir = 1;
  let id = 0;
  let last = 0;
  let alive = 1; // 0 once destroyed
  const draw = () => {
    const e = ease(p.progress);
    const x = (e > 0 ? (e < 1 ? e : 1) : 0) * list.length;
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
    // Ends only at the far end in the direction of travel (pos is clamped to [0, reps]; a first
    // frame stamped no later than play() leaves pos where it was, which must not count as the end).
    id = pos !== (dir > 0 ? reps : 0) ? sch.request(tick) : 0;
    if (!id) o.onEnd?.();
  };
  // Reduced motion from the option's text (bytes count here): 'always' < 'b'; 'true', 'user' and
  // 'undefined' > 'o' follow the media query; 'never' and 'false' lie between and never reduce.
  const m = '' + o.reducedMotion;
  const p: Player = {
    play() {
      if (id || !alive) return;
      // At the end in the direction of travel, start over from the other end (running back
      // through a timeline looping forever starts from the end of its first repetition).
      if (pos === (dir > 0 ? reps : 0)) pos = span - pos;
      last = sch.now();
      // Reduced motion (see PlayerOptions): the bare player has one path to draw into, so the
      // change is an instant jump: one tick at t = ∞ covers any distance, lands on the end,
      // draws it and ends the run. A timeline looping forever has no end: it stays put.
      if (!(m > 'o' ? globalThis.matchMedia?.('(prefers-reduced-motion:reduce)').matches : m < 'b')) id = sch.request(tick);
      else if (span === reps) tick(Infinity);
    },
    pause() {
      if (id) sch.cancel(id);
      id = 0;
    },
    seek(q) {
      // NaN counts as 0, like every t the player is given. Reduced motion or not, seek shows the
      // frame asked for: the caller chose it (a slider, scroll position, a static picture).
      pos = (q > 0 ? (q < 1 ? q : 1) : 0) * span;
      if (alive) draw();
    },
    reverse() {
      dir = -dir;
    },
    destroy() {
      p.pause();
      alive = 0;
    },
    get playing() {
      return id > 0;
    },
    get progress() {
      // Within the current repetition; every other one backwards when alternating.
      const rep = Math.min(Math.floor(pos), reps - 1);
      return o.alternate && rep % 2 ? 1 + rep - pos : pos - rep;
    },
  };
  draw();
  if (o.autoplay !== false) p.play();
  return p;
}
