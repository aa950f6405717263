// Export to Android: a VectorDrawable of the first frame, and an AnimatedVectorDrawable that
// morphs the path data through the sampled keyframes, in one file with inline resources.
//
// References (Android developer documentation):
// - VectorDrawable, https://developer.android.com/reference/android/graphics/drawable/VectorDrawable
//   (<vector> android:width/height as dimensions, viewportWidth/Height; <group> translateX/Y;
//   <path> name, pathData, fillColor, fillType "nonZero"/"evenOdd" (API 24), strokeColor,
//   strokeWidth, strokeAlpha, strokeLineCap butt/round/square, strokeLineJoin miter/round/bevel,
//   strokeMiterLimit, default 4 as in SVG).
// - AnimatedVectorDrawable, https://developer.android.com/reference/android/graphics/drawable/AnimatedVectorDrawable
//   (<animated-vector>, <target android:name android:animation>, and the one-file form: the
//   xmlns:aapt="http://schemas.android.com/aapt" namespace and <aapt:attr name="android:drawable">
//   / <aapt:attr name="android:animation">, which the build tools (24+) split into resources of
//   their own, so the file also works on API 21).
// - Animation resources, https://developer.android.com/guide/topics/resources/animation-resource
//   (<set android:ordering="together|sequentially">, <objectAnimator> propertyName, duration as
//   an integer of milliseconds, valueFrom/valueTo, valueType pathType/floatType, repeatCount
//   (-1 infinite), repeatMode restart/reverse, interpolator).
// - ObjectAnimator, https://developer.android.com/reference/android/animation/ObjectAnimator
//   ("Starting from API 23, it is possible to use PropertyValuesHolder and Keyframe in resource
//   files"): keyframes would need API 23, and the RenderThread animator of API 25+
//   (AnimatedVectorDrawable.VectorDrawableAnimatorRT.createRTAnimatorForPath) takes only the
//   start and end value of a pathData holder, dropping the keyframes between. So the morph is a
//   sequential <set> of one objectAnimator per keyframe interval (API 21+, and what the
//   RenderThread plays as is), each linear: the easing is already sampled into the keyframes.
// - Path morphing: android.util.PathParser.canMorph (two path data morph only when they have the
//   same commands with the same number of numbers each) and interpolatePathDataNodes (number by
//   number, linearly). Every keyframe of the sampling has one structure: "M x y", then "C" and six
//   numbers per segment (one command per segment, so one node each), "Z" when closed.
//
// Repetition: an AnimatorSet has no repeat count (the <set> element has only android:ordering);
// a child's repeatCount repeats that child alone. So the runs are written out one after the other
// (every other one backwards with `alternate`), except when every sequence is a single animator
// (two keyframes and no visibility switch): then each animator repeats itself (repeatCount,
// repeatMode reverse or restart), which is exact. An infinite animation of more keyframes cannot
// be expressed in the file: it holds one cycle (there and back with `alternate`) and the app
// restarts it when it ends (Animatable2.registerAnimationCallback, or
// AnimatedVectorDrawableCompat's), which the result says (restartOnEnd).

import type { BlendDocumentJson, BlendDocumentV1 } from '../player/index.js';
import { escapeXml } from './escape.js';
import { ExportError } from './export-error.js';
import { resolveOptions, type ExportOptions, type ResolvedOptions } from './options.js';
import { partsOf, strokeStyle } from './paint.js';
import { type Keyframe, type Sampling } from './sample.js';
import { sampleResolved } from './sample-sequence.js';
import type { BlendSequenceV1 } from '../format/types.js';
import { finite, hiddenIntervals } from './timeline.js';

/** What toVectorDrawable makes. */
export interface VectorDrawableExport {
  /** The VectorDrawable resource (res/drawable/NAME.xml). */
  readonly xml: string;
  /** Lowest Android API level that draws it as the player does: 24 with fillType evenOdd, else 21. */
  readonly minSdk: 21 | 24;
  /** Keyframes and what they were measured to achieve. */
  readonly sampling: Sampling;
}

/** What toAnimatedVectorDrawable makes. */
export interface AnimatedVectorDrawableExport extends VectorDrawableExport {
  /** Milliseconds the file plays, to its end (one cycle when restartOnEnd). */
  readonly totalMs: number;
  /**
   * The animation is infinite but has more keyframes than an animator can repeat on its own
   * (see the file's header): the file holds one cycle, to be restarted by the app when it ends.
   */
  readonly restartOnEnd: boolean;
}

const ANDROID = 'http://schemas.android.com/apk/res/android';
const AAPT = 'http://schemas.android.com/aapt';

/** Android's colour formats: #RGB, #ARGB, #RRGGBB, #AARRGGBB. */
const ANDROID_COLOR = /^#(?:[0-9a-fA-F]{3,4}|[0-9a-fA-F]{6}|[0-9a-fA-F]{8})$/;

/** Names of targets (and usable as resource names and Java identifiers): no '-' as CSS allows. */
const ANDROID_NAME = /^[A-Za-z_][A-Za-z0-9_]{0,63}$/;

/** Largest 32-bit float: Android parses every number of the file as one; past it a value is Infinity there. */
const FLOAT_MAX = 3.4028234663852886e38;

/** Largest android:duration (an int). */
const INT_MAX = 2 ** 31 - 1;

/** Most numbers the written-out runs may hold in all (about 8 characters each: some 30 MB). */
const NUMBER_BUDGET = 4_000_000;

const CAPS = ['butt', 'round', 'square'] as const;
const JOINS = ['miter', 'round', 'bevel'] as const;
const LINEAR = '@android:anim/linear_interpolator';

/**
 * `x` with at most `d` decimals, without trailing zeros, a negative zero or an exponent (Android's
 * path parser and attribute parser read plain decimals; JavaScript writes 1e-7 and 1e21 with one).
 * @throws ExportError 'not-finite' at `path` for Infinity, NaN or a value past a 32-bit float
 */
function num(x: number, d: number, path: string): string {
  finite(x, path);
  if (Math.abs(x) > FLOAT_MAX) {
    throw new ExportError('not-finite', path, `the export would hold ${x}, past the largest 32-bit float Android reads (${FLOAT_MAX}): Infinity on the device`);
  }
  let s = Math.abs(x) < 1e21 ? x.toFixed(d) : BigInt(Math.round(x)).toString();
  if (s.includes('.')) s = s.replace(/0+$/, '').replace(/\.$/, '');
  return s === '-0' ? '0' : s;
}

/** Android path data of some contours of a keyframe: "M x y", then "C" and six numbers per segment, "Z" when closed. */
function androidPath(k: Keyframe, closed: readonly boolean[], which: readonly number[], digits: number): string {
  const out: string[] = [];
  for (const i of which) {
    const c = k.contours[i];
    const n = (x: number) => num(x, digits, `$.contours[${i}]`);
    let d = `M${n(c[0])} ${n(c[1])}`;
    for (let j = 2; j < c.length; j += 6) d += `C${n(c[j])} ${n(c[j + 1])} ${n(c[j + 2])} ${n(c[j + 3])} ${n(c[j + 4])} ${n(c[j + 5])}`;
    if (closed[i]) d += 'Z';
    out.push(d);
  }
  return out.join('');
}

/** Options with the colour and name checked as Android needs them. */
interface AndroidOptions {
  readonly o: ResolvedOptions;
  /** #AARRGGBB or one of Android's shorter forms. */
  readonly color: string;
}

/**
 * Checks the options: the shared ones (resolveOptions) and Android's colour and name.
 * @throws ExportError 'bad-option'
 */
function androidOptions(options: ExportOptions | undefined): AndroidOptions {
  if (options !== undefined && (typeof options !== 'object' || options === null)) resolveOptions(options); // throws its own error
  // The colour is read once and checked against Android's formats only (the CSS check would
  // pass names and rgb() that Android does not read, and name the wrong formats).
  const color: unknown = options?.color;
  const o = resolveOptions({ ...options, color: undefined });
  if (color !== undefined && !(typeof color === 'string' && ANDROID_COLOR.test(color))) {
    throw new ExportError('bad-option', 'options.color', `expected an Android colour: #RGB, #ARGB, #RRGGBB or #AARRGGBB, got ${shown(color)}`);
  }
  if (!ANDROID_NAME.test(o.name)) {
    throw new ExportError('bad-option', 'options.name', `expected an Android name: a letter or _, then letters, digits or _ (at most 64), got ${shown(o.name)}`);
  }
  return { o: { ...o, color: undefined }, color: (color as string | undefined) ?? '#FF000000' };
}

function shown(v: unknown): string {
  try {
    return typeof v === 'function' ? 'a function' : JSON.stringify(v) ?? String(v);
  } catch {
    return String(v);
  }
}

/** A path element: its name and the contours it draws. */
interface PathPart {
  readonly name: string;
  readonly contours: number[];
}

function pathParts(doc: BlendDocumentV1, name: string): PathPart[] {
  // Fills: one path with every contour (holes and the fill rule); strokes: one per contour, so
  // that a part the player leaves out can be hidden on its own (paint.ts).
  return partsOf(doc).map((p) => ({ name: doc.stroke ? `${name}_${p.contours[0]}` : name, contours: p.contours }));
}

/**
 * The <vector> element: viewport = the view box (a group moves its origin to 0, 0), size in dp
 * from the output size, one <path> per part with the keyframe's data. `alpha(part)` gives a
 * stroked path's strokeAlpha (0: hidden) or null to leave the part out.
 */
function vectorElement(s: Sampling, parts: PathPart[], k: Keyframe, color: string, indent: string, named: boolean, alpha: (p: PathPart) => number | null): { lines: string[]; minSdk: 21 | 24 } {
  const doc = s.doc;
  const [x, y, w, h] = s.viewBox;
  const size = (v: number, what: string) => {
    const t = num(v, 3, 'options.width');
    if (Number(t) <= 0) throw new ExportError('bad-option', 'options.width', `the ${what} would be ${v} dp, which Android cannot size: expected a larger width`);
    return `${t}dp`;
  };
  const vb = (v: number) => num(v, 6, 'options.viewBox');
  const lines: string[] = [];
  const a = `${indent}  `;
  lines.push(`${indent}<vector xmlns:android="${ANDROID}" android:width="${size(s.width, 'width')}" android:height="${size(s.height, 'height')}" android:viewportWidth="${vb(w)}" android:viewportHeight="${vb(h)}">`);
  const moved = x !== 0 || y !== 0;
  if (moved) lines.push(`${a}<group android:translateX="${vb(-x)}" android:translateY="${vb(-y)}">`);
  const p = moved ? `${a}  ` : a;
  const c = escapeXml(color);
  let minSdk: 21 | 24 = 21;
  for (const part of parts) {
    const shown = alpha(part);
    if (shown === null) continue;
    const attrs = [`android:pathData="${androidPath(k, s.closed, part.contours, s.digits)}"`];
    if (named) attrs.unshift(`android:name="${escapeXml(part.name)}"`);
    if (!doc.stroke) {
      attrs.push(`android:fillColor="${c}"`);
      // evenOdd is API 24 (VectorDrawable's fillType); nonZero is the default everywhere.
      if (doc.fillRule === 'evenodd') {
        attrs.push('android:fillType="evenOdd"');
        minSdk = 24;
      }
    } else {
      // Only the exporters' own constants are written, never the document's strings (paint.ts).
      const style = strokeStyle(doc.stroke);
      attrs.push(
        `android:strokeColor="${c}"`, `android:strokeWidth="${num(k.strokeWidth!, s.digits, '$.stroke.width')}"`,
        `android:strokeLineCap="${CAPS[style.cap]}"`, `android:strokeLineJoin="${JOINS[style.join]}"`, 'android:strokeMiterLimit="4"',
      );
      if (shown !== 1) attrs.push(`android:strokeAlpha="${shown}"`);
    }
    lines.push(`${p}<path ${attrs.join(' ')}/>`);
  }
  if (moved) lines.push(`${a}</group>`);
  lines.push(`${indent}</vector>`);
  return { lines, minSdk };
}

/** A note on what the file is (constant text and numbers only: nothing can end the comment). */
function note(s: Sampling, what: string): string {
  return `<!-- shapeblend ${what}: ${s.keyframes.length} keyframes, linear between them (at most ${num(s.maxDeviationPx, 3, 'options')} px from the true frames) -->`;
}

/**
 * A VectorDrawable of the blend's frame at t = 0: viewport = the sampling's view box (translated
 * by a <group> when it does not start at 0, 0), width and height in dp from the output size
 * (options.width; 1 unit = 1 dp by default). A fill document is one path with every contour and
 * fillColor (fillType evenOdd for an evenodd document: API 24); a stroke document one stroked path
 * per contour the player draws at t = 0 (strokeColor, strokeWidth, caps and joins, no fill).
 * `options.color`: #RGB, #ARGB, #RRGGBB or #AARRGGBB [#FF000000].
 * @throws FormatError for a document that cannot be drawn; ExportError for bad options or an empty document
 */
export function toVectorDrawable(input: BlendDocumentV1 | BlendDocumentJson | BlendSequenceV1, options?: ExportOptions): VectorDrawableExport {
  const { o: checked, color } = androidOptions(options);
  // A document, or a sequence (its steps' keyframes in one structure; o.duration the whole run).
  const { sampling, o } = sampleResolved(input, checked);
  const doc = sampling.doc; // checked by the sampling (a sequence's layout of slots)
  const first = sampling.keyframes[0];
  const parts = pathParts(doc, o.name);
  const { lines, minSdk } = vectorElement(sampling, parts, first, color, '', false, (p) => (!doc.stroke || first.visible[p.contours[0]] ? 1 : null));
  return { xml: `<?xml version="1.0" encoding="utf-8"?>\n${note(sampling, 'VectorDrawable, frame 0')}\n${lines.join('\n')}\n`, minSdk, sampling };
}

/** One animator of a sequence: values at its start and end, and its times (whole ms on the file's timeline). */
interface Step<T> {
  readonly from: T;
  readonly to: T;
  readonly start: number;
  readonly end: number;
}

/**
 * An AnimatedVectorDrawable of the blend, in one file (inline aapt:attr resources, API 21+; 24
 * with evenOdd): the VectorDrawable of toVectorDrawable with every path named (options.name, and
 * NAME_i for stroked contour i), and per path a <target> whose animation is a sequential <set> of
 * pathData objectAnimators (valueType pathType, linear), one per keyframe interval; a stroke
 * document also animates strokeWidth, and holds strokeAlpha at 0 where the player draws nothing
 * of a contour. Keyframe times are rounded to whole milliseconds (android:duration is an integer).
 * Runs and repetition: see the file's header (restartOnEnd). `iterations` must be a whole number.
 * @throws FormatError for a document that cannot be drawn; ExportError for bad options, an empty document or an export too large to write
 */
export function toAnimatedVectorDrawable(input: BlendDocumentV1 | BlendDocumentJson | BlendSequenceV1, options?: ExportOptions): AnimatedVectorDrawableExport {
  const { o: checked, color } = androidOptions(options);
  if (checked.iterations !== Infinity && !Number.isInteger(checked.iterations)) {
    throw new ExportError('bad-option', 'options.iterations', `expected a whole number of runs or "infinite" (an Android animator repeats whole runs), got ${checked.iterations}`);
  }
  // A document, or a sequence (o.duration is then the whole run, the sum of its steps').
  const { sampling, o } = sampleResolved(input, checked);
  if (o.duration > INT_MAX) throw new ExportError('bad-option', 'options.duration', `expected at most ${INT_MAX} ms (android:duration is an int), got ${o.duration}`);
  const doc = sampling.doc; // checked by the sampling (a sequence's layout of slots)
  const { keyframes, digits } = sampling;
  const parts = pathParts(doc, o.name);
  const D = o.duration;
  const stroked = doc.stroke !== undefined;

  // Whether every sequence is one animator, which then repeats itself exactly.
  const hides = parts.map((p) => stroked && hiddenIntervals(sampling.hidden[p.contours[0]]).length > 0);
  const selfRepeating = keyframes.length === 2 && !hides.some(Boolean);
  // Runs written out: all of them, or one (selfRepeating), or one cycle of an infinite animation.
  const runs = selfRepeating ? 1 : o.iterations !== Infinity ? o.iterations : o.alternate ? 2 : 1;
  const numbers = keyframes[0].contours.reduce((n, c) => n + c.length, 0) * keyframes.length;
  if (runs * numbers > NUMBER_BUDGET) {
    throw new ExportError('too-large', 'options.iterations', `${runs} runs of ${keyframes.length} keyframes would write ${runs * numbers} numbers, more than ${NUMBER_BUDGET}: use fewer iterations (or "infinite" and restart the animation when it ends)`);
  }
  const at = (ms: number) => Math.round(finite(ms, 'options.duration'));
  const totalMs = at(runs * D);
  if (totalMs > INT_MAX) throw new ExportError('bad-option', 'options.iterations', `the runs would last ${totalMs} ms, more than Android's ${INT_MAX}`);

  // The file's timeline: run r goes forwards, or backwards (every other one with alternate).
  const backwards = (r: number) => o.alternate && r % 2 === 1;
  const morph: Array<Step<number>> = []; // keyframe indices
  for (let r = 0; r < runs; r++) {
    const ks = keyframes.map((_, i) => i);
    if (backwards(r)) ks.reverse();
    const time = (i: number) => at(r * D + (backwards(r) ? 1 - keyframes[i].s : keyframes[i].s) * D);
    for (let j = 0; j + 1 < ks.length; j++) morph.push({ from: ks[j], to: ks[j + 1], start: time(ks[j]), end: time(ks[j + 1]) });
  }

  /** strokeAlpha held over the timeline: 0 where contour c is hidden (closed intervals of s, mirrored on backward runs). */
  const visibility = (c: number): Array<Step<number>> => {
    const run = hiddenIntervals(sampling.hidden[c]);
    const hidden: Array<[number, number]> = [];
    for (let r = 0; r < runs; r++) {
      const map = (s: number) => at(r * D + (backwards(r) ? 1 - s : s) * D);
      for (const [a, b] of run) hidden.push(backwards(r) ? [map(b), map(a)] : [map(a), map(b)]);
    }
    hidden.sort((p, q) => p[0] - q[0]);
    const steps: Array<Step<number>> = [];
    let t = 0;
    const hold = (v: number, end: number) => {
      if (end <= t) return;
      const last = steps[steps.length - 1];
      if (last && last.to === v) steps[steps.length - 1] = { ...last, end };
      else steps.push({ from: v, to: v, start: t, end });
      t = end;
    };
    for (const [a, b] of hidden) {
      hold(1, a);
      hold(0, b);
      // A hidden interval of zero length (a switch at a whole ms on both sides) still hides.
      if (a === b && t === a && (steps.length === 0 || steps[steps.length - 1].to !== 0)) steps.push({ from: 0, to: 0, start: a, end: a });
    }
    hold(1, totalMs);
    return steps;
  };

  const repeat = selfRepeating && !(o.iterations === 1)
    ? ` android:repeatCount="${o.iterations === Infinity ? -1 : o.iterations - 1}" android:repeatMode="${o.alternate ? 'reverse' : 'restart'}"`
    : '';
  const animator = (property: string, type: string, from: string, to: string, ms: number, i: string) =>
    `${i}<objectAnimator android:propertyName="${property}" android:valueType="${type}" android:valueFrom="${from}" android:valueTo="${to}" android:duration="${ms}" android:interpolator="${LINEAR}"${repeat}/>`;
  const sequence = <T>(steps: Array<Step<T>>, write: (s: Step<T>, i: string) => string, i: string): string[] =>
    steps.length === 1 ? [write(steps[0], i)] : [`${i}<set android:ordering="sequentially">`, ...steps.map((s) => write(s, `${i}  `)), `${i}</set>`];

  const first = keyframes[0];
  const startAlpha = new Map<string, number>();
  const targets: string[] = [];
  parts.forEach((part, n) => {
    const pd = (k: number) => androidPath(keyframes[k], sampling.closed, part.contours, digits);
    const seqs: string[][] = [];
    const inner = '        ';
    seqs.push(sequence(morph, (s, i) => animator('pathData', 'pathType', pd(s.from), pd(s.to), s.end - s.start, i), inner));
    if (stroked) {
      const w = (k: number) => num(keyframes[k].strokeWidth!, digits, '$.stroke.width');
      seqs.push(sequence(morph, (s, i) => animator('strokeWidth', 'floatType', w(s.from), w(s.to), s.end - s.start, i), inner));
    }
    if (hides[n]) {
      const steps = visibility(part.contours[0]);
      startAlpha.set(part.name, steps[0].from);
      seqs.push(sequence(steps, (s, i) => animator('strokeAlpha', 'floatType', String(s.from), String(s.to), s.end - s.start, i), inner));
    }
    const body = seqs.length === 1
      ? seqs[0].map((l) => l.slice(2))
      : ['      <set android:ordering="together">', ...seqs.flat(), '      </set>'];
    targets.push(`  <target android:name="${escapeXml(part.name)}">`, '    <aapt:attr name="android:animation">', ...body, '    </aapt:attr>', '  </target>');
  });
  const { lines, minSdk } = vectorElement(sampling, parts, first, color, '    ', true, (p) => startAlpha.get(p.name) ?? 1);
  lines[0] = lines[0].replace(` xmlns:android="${ANDROID}"`, '');
  const xml = [
    '<?xml version="1.0" encoding="utf-8"?>',
    note(sampling, `AnimatedVectorDrawable, ${runs} run${runs > 1 ? 's' : ''} of ${num(D, 3, 'options.duration')} ms${restartNote(selfRepeating, o)}`),
    `<animated-vector xmlns:android="${ANDROID}" xmlns:aapt="${AAPT}">`,
    '  <aapt:attr name="android:drawable">',
    ...lines,
    '  </aapt:attr>',
    ...targets,
    '</animated-vector>',
    '',
  ].join('\n');
  return { xml, minSdk, sampling, totalMs: selfRepeating ? (o.iterations === Infinity ? Infinity : totalMs * o.iterations) : totalMs, restartOnEnd: !selfRepeating && o.iterations === Infinity };
}

function restartNote(selfRepeating: boolean, o: ResolvedOptions): string {
  if (selfRepeating) return o.iterations === 1 ? '' : `, repeated by each animator (${o.iterations === Infinity ? 'infinitely' : `${o.iterations} runs`})`;
  return o.iterations === Infinity ? ', one cycle of an infinite animation: restart it when it ends (Animatable2.registerAnimationCallback)' : '';
}
