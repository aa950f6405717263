// Where keyframes and visibility switches fall on an engine's timeline: one run (CSS, which
// alternates by itself) or a run there and back in one cycle (SMIL and Lottie, which have no
// alternate direction), and text helpers shared by the exporters.

import { ExportError } from './export-error.js';
import type { Hidden, Sampling } from './sample.js';

/** A keyframe on a cycle: its time k ∈ [0, 1] over the cycle and the index of its frame. */
export interface CycleKey {
  readonly k: number;
  readonly frame: number;
}

/**
 * The keyframes over one cycle: the run itself, or (`there and back`) the run at half speed
 * followed by its mirror image, the middle frame not repeated.
 */
export function cycleKeys(sampling: Sampling, thereAndBack: boolean): CycleKey[] {
  const ks = sampling.keyframes;
  if (!thereAndBack) return ks.map((f, frame) => ({ k: f.s, frame }));
  const out = ks.map((f, frame) => ({ k: f.s / 2, frame }));
  for (let frame = ks.length - 2; frame >= 0; frame--) out.push({ k: 1 - ks[frame].s / 2, frame });
  return out;
}

/**
 * Closed intervals [a, b] of one run (progress s) where a contour is hidden, in order: a
 * sequence's list, or a document's two ends.
 */
export function hiddenIntervals(h: Hidden): Array<[number, number]> {
  if (h.intervals) return h.intervals.map(([a, b]) => [a, b]);
  const run: Array<[number, number]> = [];
  if (h.until !== null) run.push([0, h.until]);
  if (h.from !== null) run.push([h.from, 1]);
  return run;
}

/** Closed intervals [a, b] of a cycle where a contour is hidden, sorted and merged. */
export function hiddenOnCycle(h: Hidden, thereAndBack: boolean): Array<[number, number]> {
  const run = hiddenIntervals(h);
  const all = thereAndBack ? [...run.map(([a, b]) => [a / 2, b / 2] as [number, number]), ...run.map(([a, b]) => [1 - b / 2, 1 - a / 2] as [number, number])] : run;
  all.sort((x, y) => x[0] - y[0]);
  const merged: Array<[number, number]> = [];
  for (const [a, b] of all) {
    const last = merged[merged.length - 1];
    if (last && a <= last[1]) last[1] = Math.max(last[1], b);
    else merged.push([a, b]);
  }
  return merged;
}

/**
 * Visibility keys for an engine that interpolates visibility as CSS does (between a visible and
 * a hidden key it is visible strictly inside the interval): a hidden key at both ends of every
 * hidden interval, a visible key inside every visible stretch and at 0 and 1 when visible there.
 */
export function interpolatedVisibility(hidden: Array<[number, number]>): Array<{ k: number; visible: boolean }> {
  const keys: Array<{ k: number; visible: boolean }> = [];
  if (hidden.length === 0 || hidden[0][0] > 0) keys.push({ k: 0, visible: true });
  let prev: number | undefined; // end of the previous hidden interval
  for (const [a, b] of hidden) {
    // Between two hidden keys the value stays hidden: mark the visible stretch between them.
    if (prev !== undefined && a > prev) keys.push({ k: (prev + a) / 2, visible: true });
    keys.push({ k: a, visible: false });
    if (b > a) keys.push({ k: b, visible: false });
    prev = b;
  }
  if (prev === undefined || prev < 1) keys.push({ k: 1, visible: true });
  return keys;
}

/**
 * Visibility keys for an engine that holds each key's value until the next (SMIL discrete, Lottie
 * hold keyframes): hidden from the start of every hidden interval, visible again just after its
 * end (`after` later: the end itself is hidden).
 */
export function heldVisibility(hidden: Array<[number, number]>, after: number): Array<{ k: number; visible: boolean }> {
  const keys: Array<{ k: number; visible: boolean }> = [];
  if (hidden.length === 0 || hidden[0][0] > 0) keys.push({ k: 0, visible: true });
  for (const [a, b] of hidden) {
    keys.push({ k: a, visible: false });
    if (b + after < 1) keys.push({ k: b + after, visible: true });
  }
  return keys;
}

/**
 * A number with at most `d` decimals, without trailing zeros or a negative zero.
 * @throws ExportError 'not-finite' at `path` for Infinity or NaN (no export writes either)
 */
export function fixed(x: number, d: number, path = 'options'): string {
  finite(x, path);
  const s = String(Number(x.toFixed(d)));
  return s === '-0' ? '0' : s;
}

/**
 * `x`, unless it is not a finite number.
 * @throws ExportError 'not-finite' at `path`
 */
export function finite(x: number, path: string): number {
  if (typeof x !== 'number' || !Number.isFinite(x)) {
    throw new ExportError('not-finite', path, `the export would hold ${String(x)} (the options or the document's numbers are too large for it)`);
  }
  return x;
}
