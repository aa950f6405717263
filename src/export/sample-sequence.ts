// Keyframes of a blend sequence (blendSequence) for engines that interpolate path data number
// by number: every keyframe of every step in one command structure, so that CSS, SMIL, Lottie,
// vector drawables and Skia can play the whole sequence as one animation.
//
// Each step is sampled as a document of its own (sampleBlend, its keyframes of one structure).
// Steps differ in their contours, so the structure of the sequence is a set of slots: closed
// contours fill the closed slots in order, open contours the open slots; a slot has as many
// segments as its longest contour, a shorter one is padded with segments of zero length at its
// end point (the same curve), and a slot a step does not use is a point (a fill paints nothing
// there). At the junction of two steps, shape Kᵢ is drawn twice: as step i − 1 ends, in its
// contours, and JUNCTION later in the run as step i starts, in step i's. The two paint the same
// shape, so what an engine interpolates in that instant (a few microseconds of the run) is never
// seen; every other interval is a step's own.

import type { BlendDocumentV1, BlendSequenceV1 } from '../format/types.js';
import { decodeSequence } from '../format/decode-sequence.js';
import { SEQUENCE_FORMAT_NAME } from '../format/version.js';
import type { BlendDocumentJson } from '../player/index.js';
import { ExportError } from './export-error.js';
import { resolveOptions, type ExportOptions, type ResolvedOptions } from './options.js';
import { sampleBlend, type ContourData, type Keyframe, type Sampling } from './sample.js';

/**
 * The share of a sequence's run between the last keyframe of a step and the first of the next
 * (the same shape listed two ways): 1e-6 of a 3-second run is 3 µs, well inside one display
 * frame, and CSS percentages (6 decimals) and SMIL key times (9) still tell the two apart.
 */
export const JUNCTION = 1e-6;

/** Whether an export's input is a blend sequence (by its format field). */
export function isSequence(input: unknown): boolean {
  return typeof input === 'object' && input !== null && (input as { format?: unknown }).format === SEQUENCE_FORMAT_NAME;
}

/**
 * What an exporter samples: a document (sampleBlend) or a sequence (sampleSequence), with the
 * options resolved; for a sequence `o.duration` is the whole run (the sum of the steps').
 * @throws FormatError for a document or sequence that cannot be drawn; ExportError for bad options
 */
export function sampleInput(input: unknown, options: ExportOptions | undefined): { sampling: Sampling; o: ResolvedOptions } {
  return sampleResolved(input, resolveOptions(options));
}

/** {@link sampleInput} with the options already resolved (an exporter that checks its own first). */
export function sampleResolved(input: unknown, o: ResolvedOptions): { sampling: Sampling; o: ResolvedOptions } {
  if (!isSequence(input)) {
    if (o.steps !== undefined) throw new ExportError('bad-option', 'options.steps', 'per-step timing is for a blend sequence; this is one blend document (use duration and easing)');
    return { sampling: sampleBlend(input as BlendDocumentV1 | BlendDocumentJson, o), o };
  }
  const seq = decodeSequence(input);
  const sampling = sampleSequence(seq, o);
  const total = stepTiming(seq, o).reduce((a, s) => a + s.duration, 0);
  return { sampling, o: { ...o, duration: total } };
}

/** The duration and easing of every step: options.steps, or each as duration and easing. */
function stepTiming(seq: BlendSequenceV1, o: ResolvedOptions): ResolvedOptions['steps'] & object {
  const n = seq.steps.length;
  if (o.steps !== undefined && o.steps.length !== n) {
    throw new ExportError('bad-option', 'options.steps', `expected ${n} entries, one per step of the sequence, got ${o.steps.length}`);
  }
  return o.steps ?? seq.steps.map(() => ({ duration: o.duration, easing: o.easing }));
}

/**
 * Samples a sequence into keyframes of one command structure (see the file's header). The
 * tolerance holds within every step; the view box holds every step's frames.
 * @throws ExportError for a stroke sequence (not yet: its hidden parts need a visibility per
 *   step), steps of different fill rules, or bad options
 */
export function sampleSequence(seq: BlendSequenceV1, o: ResolvedOptions): Sampling {
  const steps = seq.steps;
  if (steps.some((d) => d.stroke)) throw new ExportError('bad-option', '$.steps', 'exporting a sequence of stroke documents is not supported yet (only filled shapes): export its steps one by one');
  const rule = steps[0].fillRule;
  steps.forEach((d, i) => {
    if (d.fillRule !== rule) throw new ExportError('bad-option', `$.steps[${i}].fillRule`, `steps of one export share a fill rule; step 0 is ${rule}, step ${i} ${d.fillRule}`);
  });
  const timing = stepTiming(seq, o);
  // One view box for all: given, or around every step's frames (a cheap first sampling of two
  // keyframes gives each step's box), so that the tolerance is in the same pixels everywhere.
  let viewBox = o.viewBox;
  if (!viewBox) {
    let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
    for (const d of steps) {
      const [x, y, w, h] = sampleBlend(d, { ...o, frames: 2, viewBox: undefined }).viewBox;
      x0 = Math.min(x0, x); y0 = Math.min(y0, y); x1 = Math.max(x1, x + w); y1 = Math.max(y1, y + h);
    }
    viewBox = [x0, y0, x1 - x0, y1 - y0];
  }
  const each = steps.map((d, i) => sampleBlend(d, { ...o, easing: timing[i].easing, viewBox }));

  // Slots: closed contours in order into closed slots, open ones into open slots.
  const slotsOf = (s: Sampling) => {
    let c = 0, u = 0;
    return s.closed.map((closed) => (closed ? { closed, k: c++ } : { closed, k: u++ }));
  };
  const per = each.map(slotsOf);
  const nClosed = Math.max(...per.map((p) => p.filter((x) => x.closed).length));
  const nOpen = Math.max(...per.map((p) => p.filter((x) => !x.closed).length));
  const slot = (x: { closed: boolean; k: number }) => (x.closed ? x.k : nClosed + x.k);
  const closed = [...Array<boolean>(nClosed).fill(true), ...Array<boolean>(nOpen).fill(false)];
  const length = closed.map(() => 2);
  each.forEach((s, i) => s.keyframes[0].contours.forEach((c, j) => {
    const at = slot(per[i][j]);
    length[at] = Math.max(length[at], c.length);
  }));

  const total = timing.reduce((a, s) => a + s.duration, 0);
  const keyframes: Keyframe[] = [];
  let start = 0;
  each.forEach((s, i) => {
    const span = timing[i].duration / total;
    // A slot the step does not use: a point where the step's view begins (it paints nothing).
    const px = viewBox![0], py = viewBox![1];
    s.keyframes.forEach((k, m) => {
      const contours: ContourData[] = closed.map(() => []);
      const visible = closed.map(() => false);
      k.contours.forEach((c, j) => {
        const at = slot(per[i][j]);
        const out = c.slice();
        const x = c[c.length - 2], y = c[c.length - 1];
        while (out.length < length[at]) out.push(x, y, x, y, x, y);
        contours[at] = out;
        visible[at] = k.visible[j];
      });
      contours.forEach((c, at) => {
        if (c.length > 0) return;
        const out = [px, py];
        while (out.length < length[at]) out.push(px, py, px, py, px, py);
        contours[at] = out;
      });
      // The run's progress: the step's start, then its own keyframes; a later step's first
      // keyframe JUNCTION after the previous step's last.
      let sRun = start + k.s * span;
      if (m === 0 && i > 0) sRun = start + JUNCTION;
      if (i === each.length - 1 && m === s.keyframes.length - 1) sRun = 1;
      // Strictly increasing, whatever the rounding of the steps' own times.
      const prev = keyframes.length ? keyframes[keyframes.length - 1].s : -1;
      if (!(sRun > prev)) throw new ExportError('too-large', '$.steps', `step ${i} is too short a share of the run for its keyframes (${timing[i].duration} ms of ${total}): lengthen it in options.steps`);
      keyframes.push({ s: sRun, t: k.t, contours, visible, strokeWidth: undefined });
    });
    start += span;
  });
  // The layout the exporters read: the slots as contours (their paint is the steps').
  const representative = (closedSlot: boolean) => steps.flatMap((d) => d.contours).find((c) => c.closed === closedSlot) ?? steps[0].contours[0];
  const doc: BlendDocumentV1 = { ...steps[0], contours: closed.map((c) => representative(c)) };
  const maxDeviation = Math.max(...each.map((s) => s.maxDeviation));
  const scale = each[0].scale;
  return {
    doc, digits: Math.max(...each.map((s) => s.digits)), keyframes, closed,
    hidden: closed.map(() => ({ until: null, from: null })),
    maxDeviation, maxDeviationPx: maxDeviation * scale,
    viewBox: [viewBox[0], viewBox[1], viewBox[2], viewBox[3]], scale, width: viewBox[2] * scale, height: viewBox[3] * scale,
  };
}
