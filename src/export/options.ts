// Options shared by the three exporters, and their checks (every bad value is an ExportError
// naming the option and what it expects).

import { easings, type Easing } from '../player/index.js';
import { ExportError } from './export-error.js';

/** Named easings (the player's). */
export type EasingName = keyof typeof easings;

/** Options of toCssKeyframes, toSmil and toLottie. */
export interface ExportOptions {
  /** Milliseconds of one run from the first shape to the second [1000]. */
  duration?: number;
  /**
   * Number of keyframes, evenly spaced in time (at least 2). Default: as many as needed for
   * linear interpolation between keyframes to stay within `tolerance` of the true frames,
   * placed where they are needed (denser where the motion bends; every contour's start and end
   * of motion is a keyframe).
   */
  frames?: number;
  /** Largest deviation between the engine's interpolation and the true frame, in output pixels, that the default keyframes allow [0.25]. */
  tolerance?: number;
  /**
   * Timing of the morph, sampled into the keyframes (the engine interpolates linearly between
   * them): a player easing name or a non-decreasing function on [0, 1] with f(0) = 0, f(1) = 1 [linear].
   */
  easing?: EasingName | Easing;
  /** Runs in all, a run being one way (as CSS animation-iteration-count) ['infinite']. */
  iterations?: number | 'infinite';
  /** Every other run goes backwards, from the second shape to the first [true]. */
  alternate?: boolean;
  /** Paint colour: a CSS colour for CSS and SMIL [currentColor]; #rgb or #rrggbb for Lottie [#000000]. */
  color?: string;
  /** Name of the animation: the CSS class and @keyframes name, Lottie's nm ["shapeblend"]. */
  name?: string;
  /** The document's area shown, [x, y, width, height] in its units. Default: the box the document records (its inputs' viewBox), else a box around every keyframe, widened to whole units. */
  viewBox?: readonly [number, number, number, number];
  /** Width of the output in pixels (the height follows the view box's aspect) [the view box's width: 1 unit = 1 px]. */
  width?: number;
  /** Lottie's frame rate, frames per second [60]. */
  frameRate?: number;
  /** Most keyframes the default sampling places [2000]. */
  maxFrames?: number;
  /**
   * A sequence's steps (blendSequence): each one's duration in milliseconds and easing, one
   * entry per step [every step `duration` long, eased by `easing`]. A run is the whole sequence.
   */
  steps?: readonly { readonly duration?: number; readonly easing?: EasingName | Easing }[];
}

/** The options after their checks, defaults filled in. */
export interface ResolvedOptions {
  readonly duration: number;
  readonly frames: number | undefined;
  readonly tolerance: number;
  readonly easing: Easing;
  readonly iterations: number;
  readonly alternate: boolean;
  readonly color: string | undefined;
  readonly name: string;
  readonly viewBox: readonly [number, number, number, number] | undefined;
  readonly width: number | undefined;
  readonly frameRate: number;
  readonly maxFrames: number;
  /** Per-step timing of a sequence, or undefined (every step as duration and easing). */
  readonly steps: readonly { readonly duration: number; readonly easing: Easing }[] | undefined;
}

function bad(name: string, expected: string, value: unknown): never {
  let shown: string;
  try {
    shown = typeof value === 'function' ? 'a function' : JSON.stringify(value) ?? String(value);
  } catch {
    shown = String(value);
  }
  throw new ExportError('bad-option', `options.${name}`, `expected ${expected}, got ${shown}`);
}

const positive = (x: unknown): x is number => typeof x === 'number' && Number.isFinite(x) && x > 0;

/** A CSS identifier that is also safe in XML attributes and Lottie names. */
const NAME = /^[A-Za-z_][A-Za-z0-9_-]{0,63}$/;

/**
 * Colours the CSS and SMIL exports accept: hex, a name, rgb()/hsl() of digits, spaces, points,
 * commas and % (the render command's set). Nothing that could end an attribute, a declaration or
 * a <style> element (no quote, ; } < or &), and no control character: only the space separates
 * (`\s` let vertical tab and form feed through, which no XML document may hold).
 */
export const CSS_COLOR = /^(?:#[0-9a-fA-F]{3,8}|[a-zA-Z]+|(?:rgb|hsl)a?\([\d .,%]+\))$/;

/**
 * Checks and completes export options.
 * @throws ExportError `bad-option` naming the option
 */
export function resolveOptions(o: ExportOptions = {}): ResolvedOptions {
  if (typeof o !== 'object' || o === null) bad('', 'an options object', o);
  const duration = o.duration ?? 1000;
  if (!positive(duration)) bad('duration', 'a positive number of milliseconds', o.duration);
  const maxFrames = o.maxFrames ?? 2000;
  if (!Number.isInteger(maxFrames) || maxFrames < 2 || maxFrames > 100000) bad('maxFrames', 'an integer from 2 to 100000', o.maxFrames);
  const frames = o.frames;
  if (frames !== undefined && (!Number.isInteger(frames) || frames < 2 || frames > 100000)) bad('frames', 'an integer from 2 to 100000', frames);
  const tolerance = o.tolerance ?? 0.25;
  if (!positive(tolerance)) bad('tolerance', 'a positive number of pixels', o.tolerance);
  let easing: Easing;
  if (o.easing === undefined) easing = easings.linear;
  else if (typeof o.easing === 'function') easing = o.easing;
  else if (typeof o.easing === 'string' && Object.hasOwn(easings, o.easing)) easing = easings[o.easing];
  else bad('easing', `one of ${Object.keys(easings).join(', ')} or a function`, o.easing);
  const iterations = o.iterations === undefined || o.iterations === 'infinite' ? Infinity : o.iterations;
  if (!(iterations === Infinity || positive(iterations))) bad('iterations', 'a positive number or "infinite"', o.iterations);
  if (o.alternate !== undefined && typeof o.alternate !== 'boolean') bad('alternate', 'true or false', o.alternate);
  if (o.color !== undefined && !(typeof o.color === 'string' && CSS_COLOR.test(o.color))) bad('color', 'a colour like #1f2937, red or rgb(31, 41, 55)', o.color);
  const name = o.name ?? 'shapeblend';
  if (typeof name !== 'string' || !NAME.test(name)) bad('name', 'a CSS identifier: a letter or _, then letters, digits, _ or - (at most 64)', o.name);
  const vb = o.viewBox;
  if (vb !== undefined && !(Array.isArray(vb) && vb.length === 4 && vb.every((x) => typeof x === 'number' && Number.isFinite(x)) && vb[2] > 0 && vb[3] > 0)) {
    bad('viewBox', '[x, y, width, height]: finite numbers, width and height positive', vb);
  }
  if (o.width !== undefined && !positive(o.width)) bad('width', 'a positive number of pixels', o.width);
  const frameRate = o.frameRate ?? 60;
  if (!positive(frameRate) || frameRate > 1000) bad('frameRate', 'a positive number of frames per second, at most 1000', o.frameRate);
  let steps: ResolvedOptions['steps'];
  if (o.steps !== undefined) {
    if (!Array.isArray(o.steps) || o.steps.length === 0 || o.steps.length > 64) bad('steps', 'an array of 1 to 64 { duration, easing } entries, one per step of the sequence', o.steps);
    steps = o.steps.map((st, i) => {
      if (typeof st !== 'object' || st === null) bad(`steps[${i}]`, 'an object { duration?, easing? }', st);
      const d = st.duration ?? duration;
      if (!positive(d)) bad(`steps[${i}].duration`, 'a positive number of milliseconds', st.duration);
      let e = easing;
      if (st.easing !== undefined) {
        if (typeof st.easing === 'function') e = st.easing;
        else if (typeof st.easing === 'string' && Object.hasOwn(easings, st.easing)) e = easings[st.easing as EasingName];
        else bad(`steps[${i}].easing`, `one of ${Object.keys(easings).join(', ')} or a function`, st.easing);
      }
      return { duration: d, easing: e };
    });
  }
  return {
    duration, frames, tolerance, easing, iterations, alternate: o.alternate ?? true, color: o.color, name,
    viewBox: vb ? [vb[0], vb[1], vb[2], vb[3]] : undefined, width: o.width, frameRate, maxFrames, steps,
  };
}
