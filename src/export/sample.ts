// Keyframes of a blend document for engines that interpolate path data number by number (CSS
// `d`, SMIL `<animate>`, Lottie shape keyframes): frames with one command structure at every
// time, sampled densely enough that linear interpolation between them stays near the true frames.
//
// pathAt's frames do not all have one structure: a contour that appears or vanishes is not drawn
// at its collapsed end (for appearing parts at t ≤ t₀ of their `time`, for vanishing ones at
// t ≥ t₁), and a knot span of zero width at one end only is skipped there. Here every frame has
// every contour and every span that has width anywhere: a contour the player leaves out is a
// point (all its segments at the collapsed end's point; a stroked document hides it with a
// visibility track), and a span of zero width is a segment of zero length at the current point.
// Apart from those, a keyframe is pathAt's frame number for number.

import type { ContourPairV1 } from '../format/types.js';
import { checkFields } from '../format/check-fields.js';
import { finite } from './timeline.js';
import { drawAt, pathAt, type BlendDocumentJson, type BlendDocumentV1, type PathSink } from '../player/index.js';
import { intrinsic } from '../player/intrinsic.js';
import { ExportError } from './export-error.js';
import type { ResolvedOptions } from './options.js';

/**
 * The sampling budget: control points drawn over all the frames an export samples (every
 * keyframe, the 65 frames of the preliminary box, 7 probes per interval). A sampled frame costs
 * about 1 µs per control point, so an export samples for at most a few seconds whatever the
 * document (a 20,000-point document, the decoder's largest, gets 200 frames: 17 keyframes; an
 * icon of 500 points 20,000, past the default 2,000 keyframes). The output is bounded with it:
 * keyframes × control points ≤ BUDGET / 8.
 */
export const SAMPLING_BUDGET = 2_000_000;

/** Frames sampled besides the keyframes and their probes: the preliminary box's (k/64). */
const PRELIMINARY = 65;

/**
 * One contour of a keyframe: its start point, then six numbers per cubic segment (first and
 * second control point, end point), every number rounded to the document's precision.
 */
export type ContourData = number[];

/** A sampled frame. */
export interface Keyframe {
  /** Progress of a run, 0 … 1 (the keyframe's time over the duration). */
  readonly s: number;
  /** Document time drawn (the easing of s). */
  readonly t: number;
  /** Every contour, with the same number of segments in every keyframe. */
  readonly contours: ContourData[];
  /** Whether the player draws each contour at t. */
  readonly visible: boolean[];
  /** A stroke document's width at t (rounded like the coordinates). */
  readonly strokeWidth: number | undefined;
}

/**
 * Where a contour is hidden, in progress s: for s ≤ `until` (a part that appears; null: never)
 * and for s ≥ `from` (a part that vanishes; null: never). Closed at the switch: at `until`
 * and at `from` the player draws nothing.
 *
 * A sequence's slot can be hidden in the middle of the run too (a step that does not use it, a
 * step's own part appearing or vanishing): `intervals` then lists every hidden stretch, closed,
 * sorted and disjoint, and is what counts (see hiddenIntervals in timeline.ts); `until` and
 * `from` still say how the run starts and ends. A document's sampling has no `intervals`.
 */
export interface Hidden {
  readonly until: number | null;
  readonly from: number | null;
  readonly intervals?: ReadonlyArray<readonly [number, number]>;
}

/** Keyframes of a document and what they were measured to achieve. */
export interface Sampling {
  readonly doc: BlendDocumentV1;
  /** Decimal places of every number (the document's precision, as pathAt rounds). */
  readonly digits: number;
  readonly keyframes: Keyframe[];
  /** Whether each contour is closed. */
  readonly closed: boolean[];
  /** Where each contour is hidden (see Hidden). */
  readonly hidden: Hidden[];
  /** Largest deviation found between linear interpolation of neighbouring keyframes and the true frame, in document units (probed at 1/8, 2/8, …, 7/8 of every interval). */
  readonly maxDeviation: number;
  /** The same in output pixels. */
  readonly maxDeviationPx: number;
  /** The view box [x, y, width, height] in document units. */
  readonly viewBox: [number, number, number, number];
  /** Output pixels per document unit. */
  readonly scale: number;
  /** Output size in pixels. */
  readonly width: number;
  readonly height: number;
}

/** Records one contour's segments as drawAt emits them. */
class Recorder implements PathSink {
  pts: number[] = [];
  moves = 0;
  moveTo(x: number, y: number): void {
    this.moves++;
    this.pts.push(x, y);
  }
  bezierCurveTo(a: number, b: number, c: number, d: number, x: number, y: number): void {
    this.pts.push(a, b, c, d, x, y);
  }
  closePath(): void { /* closed is a property of the contour */ }
}

/** A contour prepared for sampling. */
interface Track {
  readonly c: ContourPairV1;
  /** The contour alone as a document, for drawAt (the player's own frame of it). */
  readonly single: BlendDocumentV1;
  /** Knot indices j of the spans [k_j, k_j+1] that have width at either end. */
  readonly spans: number[];
}

/** The contour's own time u at document time t, as the player computes it. */
function ownTime(c: ContourPairV1, t: number): number {
  const w = c.time || [0, 1];
  const u = (t - w[0]) / (w[1] - w[0]);
  return u > 0 ? (u < 1 ? u : 1) : 0;
}

/** The player's decimals for a document (prepare's rule). */
function digitsOf(doc: BlendDocumentV1): number {
  const d = doc.options?.precision;
  return d >= 0 && d < 16 ? d | 0 : 3;
}

function tracksOf(doc: BlendDocumentV1): Track[] {
  return doc.contours.map((c) => {
    const spans: number[] = [];
    const a = c.from.knots, b = c.to.knots;
    for (let j = 3; j < c.from.points.length / 2; j++) if (a[j + 1] > a[j] || b[j + 1] > b[j]) spans.push(j);
    return { c, single: { ...doc, contours: [c] }, spans };
  });
}

/** The frame at document time t with every contour and span (see the file's header). */
function frameAt(tracks: Track[], doc: BlendDocumentV1, s: number, t: number, round: (x: number) => number): Keyframe {
  const contours: ContourData[] = [];
  const visible: boolean[] = [];
  for (const { c, single, spans } of tracks) {
    let rec = new Recorder();
    drawAt(rec, single, t, { intrinsic });
    const out: number[] = [];
    let shown = rec.moves > 0;
    if (!shown && !doc.stroke) {
      // A fill's contour at its collapsed end paints nothing, but that end need not be one point
      // (a band drawn in along its length collapses onto a line): held as that end's own curve,
      // it is where the first drawn frame continues from, so nothing jumps when it appears.
      rec = new Recorder();
      drawAt(rec, { ...single, contours: [{ ...c, source: { from: 0, to: 0 } }] }, t, { intrinsic });
    }
    if (rec.moves === 0) {
      // Not drawn (the collapsed end of a part that appears or vanishes): a point there.
      const end = ownTime(c, t) > 0 ? c.to : c.from;
      const x = round(end.points[0]), y = round(end.points[1]);
      out.push(x, y);
      for (let i = 0; i < spans.length; i++) out.push(x, y, x, y, x, y);
      visible.push(false);
    } else {
      if (rec.moves !== 1) throw new Error(`export: contour drawn as ${rec.moves} subpaths`);
      const u = ownTime(c, t);
      const a = c.from.knots, b = c.to.knots;
      const knot = (j: number) => (1 - u) * a[j] + u * b[j]; // the player's interpolation, same arithmetic
      out.push(round(rec.pts[0]), round(rec.pts[1]));
      let at = 2;
      for (const j of spans) {
        if (knot(j + 1) > knot(j)) {
          for (let i = 0; i < 6; i++) out.push(round(rec.pts[at + i]));
          at += 6;
        } else {
          const x = out[out.length - 2], y = out[out.length - 1];
          out.push(x, y, x, y, x, y);
        }
      }
      if (at !== rec.pts.length) throw new Error('export: the player drew spans of zero width or skipped spans of positive width');
      visible.push(shown);
    }
    contours.push(out);
  }
  const sw = doc.stroke;
  const strokeWidth = sw ? round((1 - t) * sw.width[0] + t * sw.width[1] || 0) : undefined;
  return { s, t, contours, visible, strokeWidth };
}

/** Largest distance between the true frame `m` and the interpolation of `a` and `b` at m's time. */
function deviation(a: Keyframe, b: Keyframe, m: Keyframe, stroked: boolean): number {
  const f = (m.s - a.s) / (b.s - a.s);
  let worst = 0;
  for (let i = 0; i < m.contours.length; i++) {
    if (stroked && !m.visible[i]) continue; // hidden: nothing to see
    const p = a.contours[i], q = b.contours[i], r = m.contours[i];
    for (let k = 0; k < r.length; k += 2) {
      const dx = p[k] + (q[k] - p[k]) * f - r[k];
      const dy = p[k + 1] + (q[k + 1] - p[k + 1]) * f - r[k + 1];
      const d = Math.sqrt(dx * dx + dy * dy);
      if (d > worst) worst = d;
    }
  }
  if (m.strokeWidth !== undefined) {
    const d = Math.abs((a.strokeWidth! + (b.strokeWidth! - a.strokeWidth!) * f - m.strokeWidth) / 2);
    if (d > worst) worst = d;
  }
  return worst;
}

/** The largest s in [0, 1] where `p` holds, for a predicate true up to some s and false after (bisection). */
function lastTrue(p: (s: number) => boolean): number {
  return p(1) ? 1 : bisect(p, true)[0];
}

/** The smallest s in [0, 1] where `p` holds, for a predicate false up to some s and true after. */
function firstTrue(p: (s: number) => boolean): number {
  return p(0) ? 0 : bisect(p, false)[1];
}

/**
 * Bisection of [0, 1] for a predicate that changes once, taken to be `start` at 0 and not at 1
 * (neither end is evaluated): [lo, hi] with p(lo) = start ≠ p(hi), as close as the numbers allow
 * (60 halvings at most).
 */
function bisect(p: (s: number) => boolean, start: boolean): [number, number] {
  let lo = 0, hi = 1;
  for (let i = 0; i < 60 && hi - lo > 0; i++) {
    const m = (lo + hi) / 2;
    if (m === lo || m === hi) break;
    if (p(m) === start) lo = m;
    else hi = m;
  }
  return [lo, hi];
}

/** Probes of an interval, as fractions of it. */
const PROBES = [1, 2, 3, 4, 5, 6, 7].map((k) => k / 8);

/**
 * Samples a document into keyframes (see the file's header and ExportOptions.frames).
 * @throws FormatError if the document cannot be drawn; ExportError if it has no contours or the easing misbehaves
 */
export function sampleBlend(input: BlendDocumentV1 | BlendDocumentJson, o: ResolvedOptions): Sampling {
  // Checks the whole document first, so that an error names its contour by its own index; a
  // JSON document (JSON's types) is then the strict type.
  pathAt(input, 0.5, { intrinsic });
  checkFields(input);
  const doc = input as BlendDocumentV1;
  if (doc.contours.length === 0) throw new ExportError('empty-document', '$.contours', 'the document has no contours: nothing to animate');
  // How many frames the budget allows, and from it how many keyframes (each new one samples
  // itself and 7 probes).
  const points = doc.contours.reduce((n, c) => n + c.from.points.length / 2, 0);
  const affordable = Math.floor(SAMPLING_BUDGET / points);
  const affordableKeyframes = Math.floor((affordable - PRELIMINARY + 7) / 8);
  const maxKeyframes = Math.min(o.maxFrames, affordableKeyframes);
  const digits = digitsOf(doc);
  const f = 10 ** digits;
  const round = (x: number) => Math.round(x * f) / f;
  const tracks = tracksOf(doc);
  const stroked = doc.stroke !== undefined;
  const ease = (s: number) => {
    const t = o.easing(s);
    if (typeof t !== 'number' || Number.isNaN(t)) throw new ExportError('bad-option', 'options.easing', `the easing gave ${String(t)} at ${s}; expected a number`);
    return t < 0 ? 0 : t > 1 ? 1 : t;
  };
  const cache = new Map<number, Keyframe>();
  const frame = (s: number) => {
    let k = cache.get(s);
    if (!k) cache.set(s, (k = frameAt(tracks, doc, s, ease(s), round)));
    return k;
  };

  // Where each contour starts and stops moving, in progress s, and where it is hidden.
  const breaks: number[] = [];
  const hidden: Hidden[] = tracks.map(({ c }) => {
    const still0 = (s: number) => ownTime(c, ease(s)) <= 0;
    const still1 = (s: number) => ownTime(c, ease(s)) >= 1;
    const a = still0(0) ? lastTrue(still0) : null;
    const b = still1(1) ? firstTrue(still1) : null;
    if (a !== null && a > 0 && a < 1) breaks.push(a);
    if (b !== null && b > 0 && b < 1) breaks.push(b);
    return { until: c.source?.from === null ? a : null, from: c.source?.to === null ? b : null };
  });

  // Every contour's start and end of motion is a keyframe of the default sampling.
  const needed = o.frames ?? new Set([0, ...breaks, 1]).size;
  if (affordableKeyframes < needed) {
    throw new ExportError('too-large', o.frames !== undefined ? 'options.frames' : '$.contours', `${needed} keyframes of a document of ${points} control points would sample ${PRELIMINARY + 8 * needed - 7} frames, more than the sampling budget (${SAMPLING_BUDGET} control points drawn) allows: ${affordableKeyframes < 2 ? 'the document is too large to export' : `at most ${affordableKeyframes} keyframes`}`);
  }

  // Preliminary box (every frame's control points hold its curves), for the pixel scale.
  const pre = box(Array.from({ length: 65 }, (_, k) => frame(k / 64)), doc);
  // The box asked for, else the one the document records (the inputs' own), else one around the frames.
  const recorded = doc.viewBox && doc.viewBox.length === 4 && doc.viewBox[2] > 0 && doc.viewBox[3] > 0 ? doc.viewBox : undefined;
  const given = o.viewBox ?? recorded;
  const vb = given ? ([...given] as [number, number, number, number]) : pre;
  const scale = (o.width ?? vb[2]) / vb[2];
  const tol = o.tolerance / scale;

  let times: number[];
  let devs: number[]; // devs[i]: deviation over [times[i], times[i + 1]]
  const measure = (a: number, b: number) => Math.max(...PROBES.map((p) => deviation(frame(a), frame(b), frame(a + (b - a) * p), stroked)));
  if (o.frames !== undefined) {
    const n = o.frames;
    times = Array.from({ length: n }, (_, k) => (k === n - 1 ? 1 : k / (n - 1)));
    devs = times.slice(1).map((b, i) => measure(times[i], b));
  } else {
    times = [...new Set([0, ...breaks, 1])].sort((x, y) => x - y);
    devs = times.slice(1).map((b, i) => measure(times[i], b));
    // Split the intervals that stray too far, worst first, until all are within the tolerance
    // or the keyframe budget is spent.
    for (;;) {
      const over = devs.map((d, i) => [d, i] as const).filter(([d, i]) => d > tol && times[i + 1] - times[i] > 1e-6).sort((x, y) => y[0] - x[0]);
      if (over.length === 0 || times.length >= maxKeyframes) break;
      const split = new Set(over.slice(0, maxKeyframes - times.length).map(([, i]) => i));
      const nt: number[] = [], nd: number[] = [];
      for (let i = 0; i < times.length; i++) {
        nt.push(times[i]);
        if (i === times.length - 1) break;
        if (split.has(i)) {
          const m = (times[i] + times[i + 1]) / 2;
          nt.push(m);
          nd.push(measure(times[i], m), measure(m, times[i + 1]));
        } else nd.push(devs[i]);
      }
      times = nt;
      devs = nd;
    }
  }
  const keyframes = times.map(frame);
  const viewBox = given ? vb : box(keyframes, doc, pre);
  const s2 = (o.width ?? viewBox[2]) / viewBox[2];
  const maxDeviation = Math.max(0, ...devs);
  // Every number the exporters write comes from these: none may be Infinity or NaN (the
  // document's are bounded by its decoder, but the options scale them).
  keyframes.forEach((k) => {
    k.contours.forEach((c, j) => c.forEach((x) => finite(x, `$.contours[${j}]`)));
    if (k.strokeWidth !== undefined) finite(k.strokeWidth, '$.stroke.width');
  });
  viewBox.forEach((x) => finite(x, o.viewBox ? 'options.viewBox' : recorded ? '$.viewBox' : '$.contours'));
  for (const x of [s2, viewBox[2] * s2, viewBox[3] * s2]) finite(x, 'options.width');
  return {
    doc, digits, keyframes, closed: doc.contours.map((c) => c.closed), hidden, maxDeviation, maxDeviationPx: maxDeviation * s2,
    viewBox, scale: s2, width: viewBox[2] * s2, height: viewBox[3] * s2,
  };
}

/**
 * A box around every control point of `frames` (so around their curves), widened by half the
 * widest stroke and out to whole units; at least one unit wide and high. `also` is a box to include.
 */
function box(frames: Keyframe[], doc: BlendDocumentV1, also?: [number, number, number, number]): [number, number, number, number] {
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (const k of frames) {
    for (const c of k.contours) {
      for (let i = 0; i < c.length; i += 2) {
        if (c[i] < x0) x0 = c[i];
        if (c[i] > x1) x1 = c[i];
        if (c[i + 1] < y0) y0 = c[i + 1];
        if (c[i + 1] > y1) y1 = c[i + 1];
      }
    }
  }
  const reach = doc.stroke ? Math.max(0, ...doc.stroke.width.filter(Number.isFinite)) / 2 : 0;
  x0 = Math.floor(x0 - reach); y0 = Math.floor(y0 - reach);
  x1 = Math.ceil(x1 + reach); y1 = Math.ceil(y1 + reach);
  if (also) {
    x0 = Math.min(x0, also[0]); y0 = Math.min(y0, also[1]);
    x1 = Math.max(x1, also[0] + also[2]); y1 = Math.max(y1, also[1] + also[3]);
  }
  return [x0, y0, Math.max(1, x1 - x0), Math.max(1, y1 - y0)];
}

/** SVG path data of some contours of a keyframe: M, C…, Z for a closed contour. */
export function pathData(k: Keyframe, closed: readonly boolean[], which?: readonly number[]): string {
  let d = '';
  for (const i of which ?? k.contours.map((_, i) => i)) {
    const c = k.contours[i];
    d += 'M' + c[0] + ' ' + c[1];
    for (let j = 2; j < c.length; j += 6) d += 'C' + c[j] + ' ' + c[j + 1] + ' ' + c[j + 2] + ' ' + c[j + 3] + ' ' + c[j + 4] + ' ' + c[j + 5];
    if (closed[i]) d += 'Z';
  }
  return d;
}
