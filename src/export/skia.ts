// Export to React Native Skia (@shopify/react-native-skia): keyframe paths as SVG path strings
// that share one command structure, so that Skia interpolates them point by point
// (SkPath::interpolate, which usePathInterpolation calls between neighbouring keyframes), and a
// small ES module holding them with their times and paint.
// Reference: Skia's SkPath::isInterpolatable (same verbs, same point count) and
// SkPath::interpolate(ending, weight, out) (out = weight·this + (1 − weight)·ending);
// React Native Skia's usePathInterpolation(progress, input, outputRange) (between input[i] and
// input[i + 1] it draws outputRange[i + 1].interpolate(outputRange[i], f), f the share of the
// way: the linear interpolation of the two keyframes).

import type { BlendDocumentJson, BlendDocumentV1 } from '../player/index.js';
import { ExportError } from './export-error.js';
import { resolveOptions, type ExportOptions } from './options.js';
import { partsOf, strokeStyle } from './paint.js';
import { pathData, type Sampling } from './sample.js';
import { sampleInput } from './sample-sequence.js';
import type { BlendSequenceV1 } from '../format/types.js';
import { finite, fixed } from './timeline.js';

/** What toSkia makes. */
export interface SkiaExport {
  /**
   * The text of an ES module (plain JavaScript, also valid TypeScript: save it as morph.ts or
   * morph.js) exporting times, paths and the paint; see toSkia.
   */
  readonly module: string;
  /** Keyframes and what they were measured to achieve. */
  readonly sampling: Sampling;
  /** Progress s ∈ [0, 1] of each keyframe, increasing: the input range of usePathInterpolation. */
  readonly times: number[];
  /**
   * SVG path data per part and keyframe: paths[part][keyframe]. One part holding every contour
   * for a fill document, one per contour for a stroke document. Within a part every string has
   * the same commands (M, C…, Z), so Skia can interpolate any two of them.
   */
  readonly paths: string[][];
  /**
   * Per part [a, b]: drawn for a < s < b (see toSkia). A stroke sequence's part may be drawn in
   * several stretches: pairs one after another, [a₀, b₀, a₁, b₁, …], drawn for aₖ < s < bₖ.
   */
  readonly visible: number[][];
  /** Stroke width per keyframe in document units (zeros for a fill document). */
  readonly strokeWidths: number[];
}

/** Skia's names of the caps and joins, in paint.ts's order (strokeStyle's indices). */
const SKIA_CAPS = ['butt', 'round', 'square'] as const;
const SKIA_JOINS = ['miter', 'round', 'bevel'] as const;

/**
 * Colour words that mean something in CSS but not in Skia's colour parser (it knows hex,
 * rgb()/rgba()/hsl()/hsla() and the CSS colour names): there is no current colour or inherited
 * value on a Skia canvas.
 */
const NOT_SKIA = /^(?:currentcolor|inherit|initial|unset|revert|none)$/i;

/**
 * The keyframes of a blend for React Native Skia, and a module that exports them:
 *
 * - `times`: progress of each keyframe (0 … 1); `paths`: per part, one SVG string per keyframe.
 *   `usePathInterpolation(progress, times, paths[i].map((d) => Skia.Path.MakeFromSVGString(d)!))`
 *   draws part i at `progress`; `times` are where the easing was sampled (linear between them).
 * - `style` ("fill" or "stroke"), `color`, `fillType` ("winding" or "evenOdd", Skia's names of
 *   the fill rules), `strokeWidths` (per keyframe, document units; zeros for a fill document),
 *   `strokeCap`, `strokeJoin` (Skia's names; "butt" and "miter" for a fill document).
 * - `visible`: per part [a, b], drawn for a < progress < b. A stroked contour the player leaves
 *   out is a point in the keyframes (so the structure stays the same), which Skia would stroke as
 *   a dot with round or square caps: draw it with opacity 0 outside (a, b). −1 and 2 stand for
 *   "never hidden". A fill document's point draws nothing; its one part is always [−1, 2].
 *   A stroke sequence's part can be hidden in the middle of the run (a step that does not use
 *   it): its entry lists the stretches one after another, [a₀, b₀, a₁, b₁, …], drawn for
 *   aₖ < progress < bₖ.
 * - `viewBox` {x, y, width, height} in document units (the paths' coordinates) and `size`
 *   {width, height} in pixels (options.width): FitBox src=viewBox dst=size.
 * - `duration` (options.duration), `iterations` (−1 for "infinite") and `alternate`, written as
 *   suggestions only: timing belongs to the app's Reanimated code, e.g. withRepeat(withTiming(1,
 *   { duration, easing: Easing.linear }), iterations, alternate). Easing.linear matters:
 *   withTiming's default easing would ease a second time over the sampled one. Reanimated
 *   repeats whole runs (a count of 2.5 runs 3 times).
 * - `name` (options.name), `keyframes`, `maxDeviationPx` (how far linear interpolation of the
 *   keyframes strays from the true frames, measured).
 *
 * Options that matter here: frames, tolerance (pixels of `size`), easing, maxFrames, viewBox,
 * width, color (any colour Skia parses, default #000000), name; duration, iterations, alternate
 * as above; frameRate is ignored (Reanimated draws at the display's rate).
 * @throws FormatError for a document that cannot be drawn; ExportError for bad options (a colour Skia has no meaning for) or an empty document
 */
export function toSkia(input: BlendDocumentV1 | BlendDocumentJson | BlendSequenceV1, options?: ExportOptions): SkiaExport {
  // The colour is checked before any sampling: a bad option costs nothing.
  const early = resolveOptions(options);
  // The colour passed resolveOptions' check (no quotes, no control characters); it is written
  // through JSON.stringify all the same, like every string of the module.
  const color = early.color ?? '#000000';
  if (NOT_SKIA.test(color)) throw new ExportError('bad-option', 'options.color', `React Native Skia has no ${JSON.stringify(color)}: give a colour such as #1f2937, red or rgb(31, 41, 55)`);
  // A document, or a sequence (its steps' keyframes in one structure; o.duration the whole run).
  const { sampling, o } = sampleInput(input, options);
  // The document the sampling checked (the input, as the strict type; a sequence's layout of slots).
  const { doc, keyframes, closed, viewBox } = sampling;
  const parts = partsOf(doc);
  const times = keyframes.map((k) => k.s);
  const paths = parts.map((part) => keyframes.map((k) => pathData(k, closed, part.contours)));

  const strokeWidths = keyframes.map((k) => k.strokeWidth ?? 0);
  const s = doc.stroke;
  // Only the exporters' own constants reach the text, never the document's strings (see strokeStyle).
  const style = s ? strokeStyle(s) : undefined;
  const visible = parts.map((part) => {
    if (!s) return [-1, 2];
    const h = sampling.hidden[part.contours[0]];
    if (!h.intervals) return [h.until ?? -1, h.from ?? 2];
    // A sequence's slot: the stretches between its hidden intervals, as pairs one after another.
    const out: number[] = [];
    let prev = -1;
    for (const [a, b] of h.intervals) {
      if (a > 0 && a > prev) out.push(prev, a);
      prev = b;
    }
    if (prev < 1) out.push(prev, 2);
    return out;
  });

  // Every number checked finite (an ExportError 'not-finite' rather than NaN or Infinity in the
  // text). Times, widths and visibility bounds are written exactly (the shortest text that reads
  // back as the same double), so the module holds the very arrays toSkia returns; sizes and
  // timing through `fixed`.
  const num = (x: number, d: number, path: string) => fixed(x, d, path);
  const exact = (x: number, path: string) => (Object.is(finite(x, path), -0) ? '0' : String(x));
  const list = (xs: number[], path: string) => `[${xs.map((x) => exact(x, path)).join(', ')}]`;
  const str = (x: string) => JSON.stringify(x);
  const lines = [
    `// shapeblend export for React Native Skia: ${keyframes.length} keyframes of a blend document, linear between them`,
    `// (at most ${num(sampling.maxDeviationPx, 3, 'options.width')} px from the true frames). Made by toSkia; see usePathInterpolation.`,
    '',
    `export const name = ${str(o.name)};`,
    `export const keyframes = ${keyframes.length};`,
    `export const maxDeviationPx = ${num(sampling.maxDeviationPx, 6, 'options.width')};`,
    '/** Progress (0 … 1) of each keyframe: the input range of usePathInterpolation. */',
    `export const times = ${list(times, 'options.easing')};`,
    '/** Per part, SVG path data per keyframe (one command structure per part): Skia.Path.MakeFromSVGString. */',
    `export const paths = [\n${paths.map((p) => `  [\n${p.map((d) => `    ${str(d)},`).join('\n')}\n  ],`).join('\n')}\n];`,
    '/** Per part [a, b]: drawn for a < progress < b (−1, 2: always); a sequence\'s part may list more pairs [a0, b0, a1, b1, …]. */',
    `export const visible = [${visible.map((v) => list(v, 'options.easing')).join(', ')}];`,
    `export const style = ${str(s ? 'stroke' : 'fill')};`,
    `export const color = ${str(color)};`,
    `export const fillType = ${str(doc.fillRule === 'evenodd' ? 'evenOdd' : 'winding')};`,
    '/** Stroke width per keyframe, in document units (zeros: a fill document). */',
    `export const strokeWidths = ${list(strokeWidths, '$.stroke.width')};`,
    `export const strokeCap = ${str(style ? SKIA_CAPS[style.cap] : 'butt')};`,
    `export const strokeJoin = ${str(style ? SKIA_JOINS[style.join] : 'miter')};`,
    '/** The paths\' coordinates shown, in document units, and the output size in pixels. */',
    `export const viewBox = { x: ${num(viewBox[0], 6, 'options.viewBox')}, y: ${num(viewBox[1], 6, 'options.viewBox')}, width: ${num(viewBox[2], 6, 'options.viewBox')}, height: ${num(viewBox[3], 6, 'options.viewBox')} };`,
    `export const size = { width: ${num(sampling.width, 3, 'options.width')}, height: ${num(sampling.height, 3, 'options.width')} };`,
    '/** Suggested timing: withRepeat(withTiming(1, { duration, easing: Easing.linear }), iterations, alternate); −1 repeats forever. */',
    `export const duration = ${num(o.duration, 3, 'options.duration')};`,
    `export const iterations = ${o.iterations === Infinity ? '-1' : num(o.iterations, 6, 'options.iterations')};`,
    `export const alternate = ${o.alternate ? 'true' : 'false'};`,
  ];
  return { module: `${lines.join('\n')}\n`, sampling, times, paths, visible, strokeWidths };
}
