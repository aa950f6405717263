// One blend from two loaded inputs, and the meta sidecar that records where they came from.
// Reference: src/blend/blend.ts (blend), schema/blend-v1.schema.json (the document has no room for
// a viewBox: the sidecar carries it).

import { blend } from '../blend/blend.js';
import type { BlendOptions } from '../blend/blend-options.js';
import type { BlendDocumentV1, BlendSequenceV1 } from '../format/types.js';
import { SEQUENCE_FORMAT_NAME, SEQUENCE_FORMAT_VERSION } from '../format/version.js';
import { blendText, blendTextSequence, blendTextSolved, letterJobs, type LetterJob, type SolvedLetter } from '../text/blend-text.js';
import { TextError } from '../text/text-error.js';
import { InputError, UsageError } from './cli-error.js';
import type { LoadedInput } from './input/load-input.js';
import { transformContours, type Matrix } from './input/parse-transform.js';

/** How the letters of two texts pair and line up (`--pairing`, `--align`): blendText's options. */
export interface TextChoices {
  readonly pairing?: 'position' | 'lcs';
  readonly align?: 'start' | 'center' | 'end';
}

/** Both inputs are texts (FONT:"TEXT"): they blend letter by letter. */
export function bothTexts(from: LoadedInput, to: LoadedInput): boolean {
  return from.text !== undefined && to.text !== undefined;
}

/**
 * A text blend's error as the command line says it: an option blendText refuses for text
 * (`--paint stroke`, `--anchor`) is a usage error naming the flag; what the core refuses about
 * the letters is an InputError `blend`, naming both inputs (also for a letter pair that failed in
 * a worker thread: letter-pool.ts rebuilds its error).
 */
export function textBlendError(e: unknown, from: string, to: string): unknown {
  if (e instanceof TextError && e.code === 'bad-option') {
    const msg = e.message.replace('option "paint"', '--paint stroke').replace('option "anchors"', '--anchor').replace('option "pairing"', '--pairing').replace('option "align"', '--align');
    return new UsageError(`${from} → ${to}: ${msg}`, { cause: e });
  }
  if (e instanceof TextError) return new InputError(e.code, `${from} → ${to}: ${e.message}`, { cause: e });
  if (e instanceof RangeError) return new InputError('blend', `${from} → ${to}: ${e.message}`, { cause: e });
  return e;
}

/**
 * Two texts blended letter by letter (blendText), with letter pairs already solved elsewhere
 * (`solved`, e.g. by worker threads: blendTextSolved) or here.
 * @throws UsageError, InputError as textBlendError says
 */
export function blendTextInputs(from: LoadedInput, to: LoadedInput, options: BlendOptions, text: TextChoices = {}, solved?: ReadonlyMap<string, SolvedLetter>): BlendDocumentV1 {
  try {
    const o = { ...options, ...text };
    return solved ? blendTextSolved(from.text!, to.text!, o, solved) : blendText(from.text!, to.text!, o);
  } catch (e) {
    throw textBlendError(e, from.label, to.label);
  }
}

/** How messages name a sequence through the inputs: its first and its last. */
export function sequenceNames(inputs: readonly LoadedInput[]): [string, string] {
  return [`the sequence ${inputs[0].label}`, inputs.length > 2 ? `… → ${inputs[inputs.length - 1].label}` : inputs[1].label];
}

/** The steps of a blend (one pair) or of a sequence through the inputs (`loop`: back to the first). */
function stepsOf(inputs: readonly LoadedInput[], loop: boolean): Array<readonly [LoadedInput, LoadedInput]> {
  const n = inputs.length;
  return Array.from({ length: loop ? n : n - 1 }, (_, i) => [inputs[i], inputs[(i + 1) % n]] as const);
}

/**
 * The distinct letter pairs that blending the texts (two, or a sequence through them) solves,
 * each once, in the order the blend meets them: what worker threads can solve first.
 * @param inputs texts only
 * @throws UsageError, InputError as textBlendError says
 */
export function textLetterJobs(inputs: readonly LoadedInput[], options: BlendOptions, loop: boolean, text: TextChoices = {}): LetterJob[] {
  const seen = new Map<string, LetterJob>();
  for (const [a, b] of stepsOf(inputs, loop)) {
    let jobs: LetterJob[];
    try {
      jobs = letterJobs(a.text!, b.text!, { ...options, ...text });
    } catch (e) {
      throw textBlendError(e, a.label, b.label);
    }
    for (const j of jobs) if (!seen.has(j.key)) seen.set(j.key, j);
  }
  return [...seen.values()];
}

/**
 * A sequence through texts (every input a text) with its letter pairs solved elsewhere
 * (`solved`, from textLetterJobs): the document blendTextSequence writes.
 * @throws UsageError, InputError as textBlendError says, naming the step's two inputs
 */
export function blendTextInputSequence(inputs: readonly LoadedInput[], options: BlendOptions, loop: boolean, text: TextChoices, solved: ReadonlyMap<string, SolvedLetter>): BlendSequenceV1 {
  const steps = stepsOf(inputs, loop).map(([a, b]) => blendTextInputs(a, b, options, text, solved));
  return { format: SEQUENCE_FORMAT_NAME, version: SEQUENCE_FORMAT_VERSION, loop, steps };
}

/**
 * The map that draws `to`'s viewBox onto `from`'s the way SVG fits a viewBox into a viewport by
 * default (preserveAspectRatio "xMidYMid meet": one uniform scale s, centred), as the matrix
 * [s, 0, 0, s, tx, ty]; null unless both are SVG documents with viewBoxes that differ (glyphs
 * share the 1000-unit em already; raw path data has no frame).
 */
export function viewBoxMap(from: LoadedInput, to: LoadedInput): Matrix | null {
  if (from.frame !== 'svg' || to.frame !== 'svg') return null;
  const a = from.viewBox;
  const b = to.viewBox;
  if (!a || !b || (a[0] === b[0] && a[1] === b[1] && a[2] === b[2] && a[3] === b[3])) return null;
  if (!(b[2] > 0 && b[3] > 0 && a[2] > 0 && a[3] > 0)) return null;
  const s = Math.min(a[2] / b[2], a[3] / b[3]);
  return [s, 0, 0, s, a[0] + (a[2] - s * b[2]) / 2 - s * b[0], a[1] + (a[3] - s * b[3]) / 2 - s * b[1]];
}

/** `input` with its shape in the other input's frame (a similarity: areas scale by s², nesting is kept). */
function mapped(input: LoadedInput, m: Matrix): LoadedInput {
  const moved = transformContours(input.shape.contours, m);
  const contours = input.shape.contours.map((c, i) => ({ ...c, area: c.area * m[0] * m[0], points: moved[i].points }));
  return { ...input, shape: { ...input.shape, contours } };
}

/** A box under the map [s, 0, 0, s, tx, ty] (a uniform scale and a move), or null. */
function mappedBox(b: LoadedInput['viewBox'], m: Matrix): [number, number, number, number] | null {
  return b ? [m[0] * b[0] + m[4], m[3] * b[1] + m[5], m[0] * b[2], m[3] * b[3]] : null;
}

/** The box holding both (either alone when the other is null), or null when neither has one. */
function unionBox(a: LoadedInput['viewBox'], b: LoadedInput['viewBox']): [number, number, number, number] | null {
  if (!a || !b) return a ? [a[0], a[1], a[2], a[3]] : b ? [b[0], b[1], b[2], b[3]] : null;
  const x0 = Math.min(a[0], b[0]), y0 = Math.min(a[1], b[1]);
  const x1 = Math.max(a[0] + a[2], b[0] + b[2]), y1 = Math.max(a[1] + a[3], b[1] + b[3]);
  return [x0, y0, x1 - x0, y1 - y0];
}

/**
 * The paint both inputs share: 'stroke' for two stroke icons (Lucide, Tabler outline, …), else
 * 'fill'.
 * @throws InputError `paint-mismatch` for a stroked input with a filled one: a centre line has no
 *   area to blend with a fill (give --paint to choose)
 */
function inputPaint(from: LoadedInput, to: LoadedInput): 'fill' | 'stroke' {
  if (from.paint === to.paint) return from.paint;
  const [s, f] = from.paint === 'stroke' ? [from, to] : [to, from];
  throw new InputError('paint-mismatch', `${s.label} is drawn with strokes (no filled shape) and ${f.label} with fills: they cannot blend as one paint (--paint fill or --paint stroke chooses one for both)`);
}

/**
 * Blends two inputs. Unless `rawCoordinates`, the second is first drawn in the first's frame:
 * its viewBox mapped onto the first's (see viewBoxMap), so icons from sets of different sizes
 * (Font Awesome's 512 units, Heroicons' 24) blend at the size they are shown. Two texts blend
 * letter by letter (blendText, with `text`'s pairing and alignment); a text with any other
 * input blends as one whole shape.
 * @throws InputError `blend` for what the core refuses about the shapes (anchors joining contours
 *   that cannot correspond, …); a bad option is the caller's to check first
 */
export function blendInputs(from: LoadedInput, to: LoadedInput, options: BlendOptions, rawCoordinates = false, text: TextChoices = {}): BlendDocumentV1 {
  if (bothTexts(from, to)) return blendTextInputs(from, to, options, text);
  const map = rawCoordinates ? null : viewBoxMap(from, to);
  const target = map ? mapped(to, map) : to;
  try {
    const paint = options.paint ?? inputPaint(from, to);
    // Two stroke icons: the document records their strokes (TO's width in FROM's frame).
    const stroke = paint === 'stroke' && options.stroke === undefined && from.stroke && to.stroke
      ? { width: [from.stroke.width, to.stroke.width * (map ? map[0] : 1)] as const, cap: from.stroke.cap, join: from.stroke.join }
      : options.stroke;
    // The box both inputs are drawn in (TO's mapped into FROM's frame with it), for players and exports.
    const box = options.viewBox ?? unionBox(from.viewBox, map ? mappedBox(to.viewBox, map) : to.viewBox);
    return blend(from.shape, target.shape, { ...options, paint, ...(stroke ? { stroke } : {}), ...(box ? { viewBox: box } : {}) });
  } catch (e) {
    if (e instanceof RangeError) throw new InputError('blend', `${from.label} → ${to.label}: ${e.message}`, { cause: e });
    throw e;
  }
}

/**
 * A sequence of blends through loaded inputs (blendSequence's document): every input first
 * drawn in the first one's frame (its viewBox mapped onto the first's, its stroke width scaled
 * with it, unless `rawCoordinates`), then step i blended from input i to input i + 1 (and the
 * last back to the first with `loop`), so that every step is in one frame and each ends where
 * the next begins. When every input is a text, the sequence is blendTextSequence's (each distinct
 * letter pair solved once for the whole sequence); a step between two texts is blended letter by
 * letter in any case.
 * @throws InputError as blendInputs does, naming the step's two inputs
 */
export function blendInputSequence(inputs: readonly LoadedInput[], options: BlendOptions, loop: boolean, rawCoordinates = false, text: TextChoices = {}): BlendSequenceV1 {
  if (inputs.every((x) => x.text !== undefined)) {
    try {
      return blendTextSequence(inputs.map((x) => x.text!), { ...options, ...text, loop });
    } catch (e) {
      throw textBlendError(e, ...sequenceNames(inputs));
    }
  }
  const first = inputs[0];
  const framed = inputs.map((x, i) => {
    const map = i === 0 || rawCoordinates ? null : viewBoxMap(first, x);
    if (!map) return x;
    const moved = mapped(x, map);
    return { ...moved, viewBox: first.viewBox, stroke: x.stroke ? { ...x.stroke, width: x.stroke.width * map[0] } : null };
  });
  const n = framed.length;
  const steps = Array.from({ length: loop ? n : n - 1 }, (_, i) => blendInputs(framed[i], framed[(i + 1) % n], options, true, text));
  return { format: SEQUENCE_FORMAT_NAME, version: SEQUENCE_FORMAT_VERSION, loop, steps };
}

/** The sidecar written by `--meta` (and a manifest entry's `meta`). */
export interface BlendMetaV1 {
  format: 'shapeblend-meta';
  version: 1;
  /** The document it describes (as given on the command line or in the manifest), or null for stdout. */
  document: string | null;
  from: { input: string; viewBox: [number, number, number, number] | null };
  to: { input: string; viewBox: [number, number, number, number] | null };
  /**
   * [minX, minY, width, height] of every control point of both ends: a viewBox that contains
   * every frame drawn with the linear vertex path (each frame's control points are convex
   * combinations of the ends').
   */
  bounds: [number, number, number, number];
}

/** The meta sidecar of a blend. */
export function blendMeta(from: Pick<LoadedInput, 'label' | 'viewBox'>, to: Pick<LoadedInput, 'label' | 'viewBox'>, doc: BlendDocumentV1, document: string | null): BlendMetaV1 {
  let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
  for (const c of doc.contours) {
    for (const s of [c.from, c.to]) {
      for (let k = 0; k < s.points.length; k += 2) {
        minX = Math.min(minX, s.points[k]); maxX = Math.max(maxX, s.points[k]);
        minY = Math.min(minY, s.points[k + 1]); maxY = Math.max(maxY, s.points[k + 1]);
      }
    }
  }
  // Outward to the document's precision, so the box still contains every point.
  const q = 10 ** doc.options.precision;
  const lo = (x: number) => Math.floor(x * q) / q;
  const hi = (x: number) => Math.ceil(x * q) / q;
  const vb = (v: LoadedInput['viewBox']) => (v ? [v[0], v[1], v[2], v[3]] as [number, number, number, number] : null);
  return {
    format: 'shapeblend-meta',
    version: 1,
    document,
    from: { input: from.label, viewBox: vb(from.viewBox) },
    to: { input: to.label, viewBox: vb(to.viewBox) },
    bounds: [lo(minX), lo(minY), Number((hi(maxX) - lo(minX)).toFixed(doc.options.precision)), Number((hi(maxY) - lo(minY)).toFixed(doc.options.precision))],
  };
}
