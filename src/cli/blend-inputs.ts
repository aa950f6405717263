// One blend from two loaded inputs, and the meta sidecar that records where they came from.
// Reference: src/blend/blend.ts (blend), schema/blend-v1.schema.json (the document has no room for
// a viewBox: the sidecar carries it).

import { blend } from '../blend/blend.js';
import type { BlendOptions } from '../blend/blend-options.js';
import type { BlendDocumentV1, BlendSequenceV1 } from '../format/types.js';
import { SEQUENCE_FORMAT_NAME, SEQUENCE_FORMAT_VERSION } from '../format/version.js';
import { InputError } from './cli-error.js';
import type { LoadedInput } from './input/load-input.js';
import { transformContours, type Matrix } from './input/parse-transform.js';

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
 * (Font Awesome's 512 units, Heroicons' 24) blend at the size they are shown.
 * @throws InputError `blend` for what the core refuses about the shapes (anchors joining contours
 *   that cannot correspond, …); a bad option is the caller's to check first
 */
export function blendInputs(from: LoadedInput, to: LoadedInput, options: BlendOptions, rawCoordinates = false): BlendDocumentV1 {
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
 * the next begins.
 * @throws InputError as blendInputs does, naming the step's two inputs
 */
export function blendInputSequence(inputs: readonly LoadedInput[], options: BlendOptions, loop: boolean, rawCoordinates = false): BlendSequenceV1 {
  const first = inputs[0];
  const framed = inputs.map((x, i) => {
    const map = i === 0 || rawCoordinates ? null : viewBoxMap(first, x);
    if (!map) return x;
    const moved = mapped(x, map);
    return { ...moved, viewBox: first.viewBox, stroke: x.stroke ? { ...x.stroke, width: x.stroke.width * map[0] } : null };
  });
  const n = framed.length;
  const steps = Array.from({ length: loop ? n : n - 1 }, (_, i) => blendInputs(framed[i], framed[(i + 1) % n], options, true));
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
