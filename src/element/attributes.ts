// The attributes of <shape-blend>: their names, how each value is read, and the settings they make.
// A value that cannot be used is a ShapeBlendElementError naming the attribute and what it takes;
// the setting then keeps its default.

import type { ReducedMotion } from '../player/attach-blend.js';
import { easings } from '../player/index.js';
import { ShapeBlendElementError } from './element-error.js';

/** Everything the attributes set (absent: the default in brackets in the element's docs). */
export interface ElementSettings {
  src?: string;
  duration?: number;
  /** A sequence's step durations in ms, one per step (`step-durations="400,800,400"`). */
  stepDurations?: readonly number[];
  easing?: keyof typeof easings;
  loop: boolean | number;
  alternate: boolean;
  paused: boolean;
  progress?: number;
  renderer: 'svg' | 'canvas';
  path?: 'linear' | 'intrinsic';
  reducedMotion: ReducedMotion;
  width?: number;
  height?: number;
  viewBox?: string;
  fill?: string;
  stroke?: string;
  strokeWidth?: number;
}

export const DEFAULT_SETTINGS: Readonly<ElementSettings> = { loop: false, alternate: false, paused: false, renderer: 'svg', reducedMotion: 'user' };

const bad = (name: string, value: string, wants: string) => new ShapeBlendElementError('bad-attribute', name, `${JSON.stringify(value)} is not ${wants}`);

const positive = (name: string, what: string) => (v: string) => {
  const n = Number(v);
  if (v.trim() === '' || !(n > 0) || n === Infinity) throw bad(name, v, what);
  return n;
};

const oneOf = <T extends string>(name: string, values: readonly T[]) => (v: string): T => {
  if (!(values as readonly string[]).includes(v)) throw bad(name, v, `one of ${values.join(', ')}`);
  return v as T;
};

/** Reads one attribute's value (present: a string; absent: null) into its part of the settings. */
type Reader = (value: string | null) => Partial<ElementSettings>;

/** Every observed attribute that sets something, and how. */
export const READERS: Readonly<Record<string, Reader>> = {
  src: (v) => ({ src: v ?? undefined }),
  duration: (v) => ({ duration: v === null ? undefined : positive('duration', 'a positive number of milliseconds')(v) }),
  'step-durations': (v) => {
    if (v === null) return { stepDurations: undefined };
    const what = 'comma-separated positive numbers of milliseconds, one per step of the sequence';
    const list = v.split(',');
    // As many as a sequence may have steps (decodeSequence's MAX_SEQUENCE_STEPS).
    if (list.length > 64) throw bad('step-durations', v, what);
    return { stepDurations: list.map((x) => positive('step-durations', what)(x)) };
  },
  easing: (v) => ({ easing: v === null ? undefined : oneOf('easing', Object.keys(easings) as Array<keyof typeof easings>)(v) }),
  loop: (v) => {
    if (v === null || v === 'false') return { loop: false };
    if (v === '' || v === 'true' || v === 'loop') return { loop: true };
    const n = Number(v);
    if (!(Number.isInteger(n) && n >= 1)) throw bad('loop', v, 'empty (forever), true, false or a whole number of runs (1 or more)');
    return { loop: n };
  },
  // Boolean attributes as in HTML: present (whatever the value) is true.
  alternate: (v) => ({ alternate: v !== null }),
  paused: (v) => ({ paused: v !== null }),
  progress: (v) => {
    if (v === null) return { progress: undefined };
    const n = Number(v);
    if (v.trim() === '' || !Number.isFinite(n)) throw bad('progress', v, 'a number from 0 to 1');
    return { progress: n };
  },
  renderer: (v) => ({ renderer: v === null ? 'svg' : oneOf('renderer', ['svg', 'canvas'] as const)(v) }),
  path: (v) => ({ path: v === null ? undefined : oneOf('path', ['linear', 'intrinsic'] as const)(v) }),
  'reduced-motion': (v) => {
    if (v === null) return { reducedMotion: 'user' };
    const m = oneOf('reduced-motion', ['user', 'always', 'never', 'true', 'false'] as const)(v);
    return { reducedMotion: m === 'true' ? 'user' : m === 'false' ? 'never' : m };
  },
  width: (v) => ({ width: v === null ? undefined : positive('width', 'a positive number of CSS pixels')(v) }),
  height: (v) => ({ height: v === null ? undefined : positive('height', 'a positive number of CSS pixels')(v) }),
  'view-box': (v) => {
    if (v === null) return { viewBox: undefined };
    const a = v.trim().split(/[\s,]+/).map(Number);
    if (!(a.length === 4 && a.every(Number.isFinite) && a[2] > 0 && a[3] > 0)) throw bad('view-box', v, '"min-x min-y width height" with a positive width and height');
    return { viewBox: v };
  },
  fill: (v) => ({ fill: v ?? undefined }),
  stroke: (v) => ({ stroke: v ?? undefined }),
  'stroke-width': (v) => ({ strokeWidth: v === null ? undefined : positive('stroke-width', 'a positive number')(v) }),
};

/** Attributes the element reads only for accessibility. */
export const A11Y_ATTRIBUTES = ['aria-label', 'aria-labelledby', 'aria-hidden', 'role', 'title'] as const;
