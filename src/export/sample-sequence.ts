// Keyframes of a blend sequence (blendSequence) for engines that interpolate path data number
// by number: every keyframe of every step in one command structure, so that CSS, SMIL, Lottie,
// vector drawables and Skia can play the whole sequence as one animation.
//
// Each step is sampled as a document of its own (sampleBlend, its keyframes of one structure).
// Steps differ in their contours, so the structure of the sequence is a set of slots: closed
// contours fill the closed slots in order, open contours the open slots; a slot has as many
// segments as its longest contour, a shorter one is padded with segments of zero length at its
// end point (the same curve), and a slot a step does not use is a point (a fill paints nothing
// there; a stroke sequence hides it, see Hidden.intervals, as it hides a step's own parts where
// the player leaves them out). At the junction of two steps, shape Kᵢ is drawn twice: as step i − 1 ends, in its
// contours, and JUNCTION later in the run as step i starts, in step i's. The two paint the same
// shape, so what an engine interpolates in that instant (a few microseconds of the run) is never
// seen; every other interval is a step's own.

import type { BlendDocumentV1, BlendSequenceV1 } from '../format/types.js';
import { decodeSequence } from '../format/decode-sequence.js';
import { SEQUENCE_FORMAT_NAME } from '../format/version.js';
import type { BlendDocumentJson } from '../player/index.js';
import { ExportError } from './export-error.js';
import { resolveOptions, type ExportOptions, type ResolvedOptions } from './options.js';
import { sampleBlend, type ContourData, type Hidden, type Keyframe, type Sampling } from './sample.js';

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
 * A stroke sequence's slots are hidden wherever the player draws nothing of them: for the whole
 * of a step that does not use the slot, and where a step's own part is hidden (appearing or
 * vanishing), each step's stretches mapped onto the run (Hidden.intervals).
 * @throws ExportError for steps of different fill rules, or bad options
 */
export function sampleSequence(seq: BlendSequenceV1, o: ResolvedOptions): Sampling {
  const steps = seq.steps;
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
  // A stroked slot's hidden stretches over the run, step by step (closed intervals of s).
  const hiddenRuns: Array<Array<[number, number]>> = closed.map(() => []);
  let start = 0;
  each.forEach((s, i) => {
    const span = timing[i].duration / total;
    // The step's share of the run, as the player of sequences divides it: its own progress x
    // at start + x·span, its end the next step's start (the same sum) or 1.
    const end = i === each.length - 1 ? 1 : start + span;
    const lead = i > 0 ? JUNCTION : 0;
    const runAt = (x: number) => (x <= 0 ? start : x >= 1 ? end : start + x * span);
    const used = closed.map(() => false);
    // At the junction itself an engine draws the previous step's last keyframe, so a slot is
    // shown there as the previous step shows it. A stretch this step hides from its start
    // begins at the junction where the previous step hides the slot too (the two are one
    // stretch), else with this step's first keyframe, JUNCTION later. Begun at the junction
    // regardless, a slot that carries the shape there in the previous step but is unused in
    // this one was hidden at that instant, as was the slot this step carries it in (the
    // previous step hid it): nothing was drawn.
    const from = (at: number) => (lead > 0 && !hiddenRuns[at].some(([a, b]) => a <= start && start <= b) ? start + lead : start);
    s.hidden.forEach((h, j) => {
      const at = slot(per[i][j]);
      used[at] = true;
      if (h.until !== null) hiddenRuns[at].push([from(at), Math.max(from(at), runAt(h.until))]);
      if (h.from !== null) hiddenRuns[at].push([runAt(h.from), end]);
    });
    used.forEach((u, at) => {
      if (!u) hiddenRuns[at].push([from(at), end]);
    });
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
      let sRun = runAt(k.s);
      if (m === 0) sRun = start + lead;
      if (m === s.keyframes.length - 1) sRun = end;
      // Strictly increasing. Keyframes of one step can fall on one instant of the run, or
      // before the step's first (JUNCTION in): a contour that starts moving 1e-16 into the
      // step has its break as a keyframe of its own, and an eased step is refined down to 1e-6
      // of itself. The later replaces the earlier at its time, as the frame the player draws
      // from that instant on (within a few microseconds of the run).
      const prev = keyframes.length ? keyframes[keyframes.length - 1].s : -1;
      if (!(sRun > prev)) {
        if (m === 0) throw new ExportError('too-large', '$.steps', `step ${i} is too short a share of the run for its keyframes (${timing[i].duration} ms of ${total}): lengthen it in options.steps`);
        keyframes.pop();
        sRun = m === s.keyframes.length - 1 ? end : prev;
      }
      keyframes.push({ s: sRun, t: k.t, contours, visible, strokeWidth: k.strokeWidth });
    });
    start += span;
  });
  // The layout the exporters read: the slots as contours (their paint is the steps').
  const representative = (closedSlot: boolean) => steps.flatMap((d) => d.contours).find((c) => c.closed === closedSlot) ?? steps[0].contours[0];
  const doc: BlendDocumentV1 = { ...steps[0], contours: closed.map((c) => representative(c)) };
  const stroked = steps[0].stroke !== undefined;
  const maxDeviation = Math.max(...each.map((s) => s.maxDeviation));
  const scale = each[0].scale;
  return {
    doc, digits: Math.max(...each.map((s) => s.digits)), keyframes, closed,
    hidden: stroked ? hiddenRuns.map(hiddenOfRun) : closed.map(() => ({ until: null, from: null })),
    maxDeviation, maxDeviationPx: maxDeviation * scale,
    viewBox: [viewBox[0], viewBox[1], viewBox[2], viewBox[3]], scale, width: viewBox[2] * scale, height: viewBox[3] * scale,
  };
}

/**
 * A slot's hidden stretches (closed intervals of the run's progress, step by step) sorted and
 * merged, where they touch too: a stretch that ends at a junction and one that starts there are
 * one. The ends of the run as a document's until/from say them.
 */
function hiddenOfRun(run: Array<[number, number]>): Hidden {
  const sorted = run.slice().sort((x, y) => x[0] - y[0]);
  const merged: Array<[number, number]> = [];
  for (const [a, b] of sorted) {
    const last = merged[merged.length - 1];
    if (last && a <= last[1]) last[1] = Math.max(last[1], b);
    else merged.push([a, b]);
  }
  const first = merged[0], final = merged[merged.length - 1];
  return {
    until: first && first[0] <= 0 ? first[1] : null,
    from: final && final[1] >= 1 ? final[0] : null,
    intervals: merged,
  };
}
