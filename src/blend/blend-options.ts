// The options of `blend()`, their defaults and their validation.

import { DEFAULT_SOFT_KNOT_FRACTION } from '../geom/tolerance.js';
import type { AnchorPoints } from '../pair/anchored-pairs.js';
import type { FillRule } from '../shape/types.js';
import { DEFAULT_WORK_PARAMS, resolveWorkParams, type WorkParams } from '../work/work-params.js';
import type { PaintModeV1, StrokeV1, VertexPathV1 } from '../format/types.js';
import { BlendInputError } from '../shape/blend-input-error.js';

/** An anchor: a point of the first shape that must correspond to a point of the second (the pairing's type). */
export type Anchor = AnchorPoints;

/** Options of {@link blend}. Every field is optional; defaults in brackets. */
export interface BlendOptions extends Partial<WorkParams> {
  /**
   * Soft-knot spacing L_max as a fraction of the larger bounding-box extent of the two shapes
   * (paper §5: 3–10 % of the width) [0.1]. 0 disables soft knots.
   */
  readonly softKnots?: number;
  /** Longest run K of the multi-span moves (1,k), (k,1); 1 = the paper's unit moves [3]. */
  readonly maxRun?: number;
  /** Band (paper §7.1) as a fraction of arc length: faster, not exact [none]. */
  readonly band?: number | null;
  /** Vertex path recorded for the player: 'linear' (the paper's) or 'intrinsic' (SG93) ['linear']. */
  readonly path?: VertexPathV1;
  /**
   * Decimal places kept in the document's coordinates [chosen from the shapes' size: 6 minus
   * the digits of the extent, so a 1000-unit shape keeps 3 decimals, an error under 1/2000 of
   * a unit].
   */
  readonly precision?: number;
  /** Points of the first shape pinned to points of the second [none; at most `limits.anchors`, 64]. */
  readonly anchors?: readonly Anchor[];
  /** Fill rule of path-data inputs ['nonzero']. */
  readonly fillRule?: FillRule;
  /**
   * How the outlines are painted ['fill']. 'fill': as a renderer fills them, every subpath
   * closed (an open subpath gets its implicit closing line as a real segment, so `M3 3V21H21V3`
   * is the square it paints); 'stroke': centre lines, open subpaths stay open.
   */
  readonly paint?: PaintModeV1;
  /**
   * With paint 'stroke': the stroke the document records for drawing. `width` (one number for
   * both ends, or [from, to]) [1], `cap` ['round'], `join` ['round'] (the conventions of the
   * line icon sets).
   */
  readonly stroke?: { readonly width?: number | readonly [number, number]; readonly cap?: StrokeV1['cap']; readonly join?: StrokeV1['join'] };
  /**
   * The share of the timeline over which a part with no partner vanishes (from t = 0) or
   * appears (until t = 1), in (0, 1] [0.3]. 1: over the whole blend. A shorter
   * span keeps such a part out of the way of the others' motion: a sun's rays are gone before
   * the growing moon reaches them. Recorded per contour as `time`.
   */
  readonly vanishSpan?: number;
  /**
   * Lean documents: once the correspondence is fixed, every knot is removed (the same one from
   * both ends) that moves neither end nor the frames at t = 1/4, 1/2, 3/4 by more than this
   * fraction of the larger bounding-box extent of the two shapes, in [0, 0.01] [0.001: a pixel
   * on a 1000 px drawing]. 0 keeps every knot the search placed.
   */
  readonly lean?: number;
  /**
   * The quality guard: if the least-work blend's frames cross or collapse while both ends are
   * clean, try the alternatives of quality-guard.ts and keep the first clean one [true].
   */
  readonly guard?: boolean;
  /**
   * With the guard, filled line icons (outlines drawn in bands of one width, as icon sets outline
   * their strokes) whose filled blend lets the line weight drift or crosses may be blended by
   * their centre lines instead: a stroke document at the bands' width, whose ends repaint the
   * inputs' ink to within 5 % (docs/design.md §6.9) [true]. false keeps every document a fill,
   * for documents that must be painted alike (a sequence's steps, a text's letters).
   */
  readonly centreLines?: boolean;
  /**
   * Size limits of the work blend() takes on: `contours` and `segments` (cubics, after arcs and
   * quadratics are converted) per input [200, 10000], `lattice`, the nodes (R + 1)(C + 1) of
   * one pair's correspondence lattice, R and C its contours' spans after soft knots [4,000,000],
   * and `anchors`, the length of option `anchors` [64]. Every count is checked before the work
   * it bounds: path data stops being parsed at twice the contour or segment limit.
   * An input over a limit is a BlendInputError ('too-large') that names it. Raise them for
   * larger inputs, knowing the cost: pairing searches every two contours of a kind (300 small
   * contours against 300 take about 8 s), and one pair's search grows with its lattice (2000
   * against 2000 spans, the lattice limit, about 1.5 s).
   */
  readonly limits?: { readonly contours?: number; readonly segments?: number; readonly lattice?: number; readonly anchors?: number };
  /**
   * The box the inputs are drawn in, [x, y, width, height] in their coordinates (an SVG's
   * viewBox): recorded as the document's `viewBox`, which the components, the element and the
   * exports show by default [none: they fit the control points]. The CLI and the Vite plugin
   * pass the inputs' own.
   */
  readonly viewBox?: readonly [number, number, number, number];
}

/** Resolved size limits (BlendOptions.limits). */
export interface BlendLimits {
  readonly contours: number;
  readonly segments: number;
  readonly lattice: number;
  readonly anchors: number;
}

/**
 * Default size limits (BlendOptions.limits). Anchors are placed by hand, a few per pair of
 * contours (the demo and the CLI's --anchor take them one by one): 64 is more than any use, and
 * each costs a nearest-point search over both shapes and splits a pair's search, so 64 at the
 * segment limit stay in milliseconds (100,000 took 19 s before this limit).
 */
export const DEFAULT_LIMITS: BlendLimits = { contours: 200, segments: 10_000, lattice: 4_000_000, anchors: 64 };

/**
 * How far past the contour and segment limits path data is still parsed: its subpaths and
 * drawing commands are counted as written, before empty subpaths and zero-length segments are
 * dropped, so the exact count (and message) comes from the parsed contours for inputs up to
 * twice a limit, and parsing stops there for anything larger.
 */
export const PARSE_SLACK = 2;

/**
 * Least soft-knot spacing, a fraction of the extent (besides 0, no soft knots): closer knots
 * make lattices of millions of nodes on ordinary shapes. The guard's "soft knots at half the
 * spacing" is not tried below twice this.
 */
export const MIN_SOFT_KNOTS = 0.002;

/** The options blend() knows (any other key is an 'unknown-option' error). */
const KNOWN_OPTIONS = [
  'stretch', 'bend', 'kink', 'kinkExponent', 'travel', 'softKnots', 'maxRun', 'band', 'path', 'precision', 'anchors',
  'fillRule', 'paint', 'stroke', 'vanishSpan', 'lean', 'guard', 'centreLines', 'limits', 'viewBox',
] as const;

/** Options with every default filled in (precision still possibly undefined = automatic). */
export interface ResolvedBlendOptions {
  readonly work: WorkParams;
  readonly softKnots: number;
  readonly maxRun: number;
  readonly band: number | null;
  readonly path: VertexPathV1;
  readonly precision: number | undefined;
  readonly anchors: readonly Anchor[];
  readonly fillRule: FillRule;
  readonly paint: PaintModeV1;
  /** The stroke recorded when paint is 'stroke' (null for fills). */
  readonly stroke: StrokeV1 | null;
  readonly vanishSpan: number;
  readonly lean: number;
  readonly guard: boolean;
  /** Whether the guard may blend filled bands by their centre lines (BlendOptions.centreLines). */
  readonly centreLines: boolean;
  readonly limits: BlendLimits;
  /** The box the inputs are drawn in, recorded as the document's viewBox, or null. */
  readonly viewBox: readonly [number, number, number, number] | null;
}

/**
 * Default share of the timeline in which an unpaired part vanishes or appears: 0.3, tuned on
 * the tune half of the icon corpus (bench/icon-sets.ts; docs/design.md §6.7).
 */
export const DEFAULT_VANISH_SPAN = 0.3;

/** Default knot-removal tolerance, a fraction of the larger bounding-box extent (BlendOptions.lean). */
export const DEFAULT_LEAN = 0.001;

/**
 * Checks and completes the options.
 * @throws RangeError naming the option and the bad value
 */
export function resolveBlendOptions(o: BlendOptions = {}): ResolvedBlendOptions {
  if (o === null || typeof o !== 'object' || guarded('options', () => Array.isArray(o))) throw new BlendInputError('bad-option', 'options', `expected an object of options, got ${o === null ? 'null' : typeof o === 'object' ? 'an array' : typeof o}`);
  for (const key of guarded('options', () => Object.keys(o))) {
    if (!(KNOWN_OPTIONS as readonly string[]).includes(key)) {
      const near = KNOWN_OPTIONS.filter((k) => editDistance(k.toLowerCase(), key.toLowerCase()) <= 2);
      throw new BlendInputError('unknown-option', `options.${key}`, `blend() has no option "${key}"${near.length ? ` (did you mean "${near[0]}"?)` : ''}; its options are ${KNOWN_OPTIONS.join(', ')}`);
    }
  }
  return resolveKnown(snapshot(o));
}

/**
 * Runs `read` (a read of the caller's object); what it throws (a getter, a Proxy trap) becomes
 * a BlendInputError naming the field being read, the thrown value its cause.
 */
export function guarded<T>(path: string, read: () => T, code: 'bad-option' | 'not-a-shape' = 'bad-option'): T {
  try {
    return read();
  } catch (e) {
    throw readError(path, e, code);
  }
}

/** The error of a read of the caller's `path` that threw `e`. */
export function readError(path: string, e: unknown, code: 'bad-option' | 'not-a-shape' = 'bad-option'): BlendInputError {
  return new BlendInputError(code, path, `reading it threw ${thrownText(e)}`, { cause: e });
}

/** What was thrown, for a message, without running any more of the caller's code than `String` of a primitive. */
function thrownText(e: unknown): string {
  if (e instanceof Error) {
    const own = Object.getOwnPropertyDescriptor(e, 'message');
    const message = own && 'value' in own && typeof own.value === 'string' ? own.value : '';
    return `an error${message ? `: ${message.length > 200 ? `${message.slice(0, 200)}…` : message}` : ''}`;
  }
  return typeof e === 'object' || typeof e === 'function' ? `a value of type ${typeof e}` : `${typeof e} ${String(e)}`;
}

/**
 * Stands in for an object or a function given where blend() expects a number, string or boolean:
 * it fails the same checks, and its message shows it without calling the caller's toString.
 */
class Opaque {
  constructor(private readonly kind: string) {}
  toString(): string {
    return this.kind;
  }
}

/** Options with structure: read field by field by their resolvers (the rest are read once, here). */
const STRUCTURED = new Set<string>(['anchors', 'limits', 'stroke', 'viewBox']);

/** Every known option read once from the caller's object (getters and traps run once, guarded). */
function snapshot(o: BlendOptions): BlendOptions {
  const out: Record<string, unknown> = {};
  for (const key of KNOWN_OPTIONS) {
    const v = guarded(`options.${key}`, () => (o as Record<string, unknown>)[key]);
    if (v === undefined) continue;
    out[key] = !STRUCTURED.has(key) && ((typeof v === 'object' && v !== null) || typeof v === 'function') ? new Opaque(typeof v === 'function' ? 'a function' : 'an object') : v;
  }
  return out as BlendOptions;
}

/** A point [x, y] read from the caller's array once: a copy, or (anything else) a value the point check refuses. */
function readPoint(p: unknown, path: string): unknown {
  if (!guarded(path, () => Array.isArray(p))) return p;
  const arr = p as readonly unknown[];
  const n = guarded(`${path}.length`, () => arr.length);
  if (n !== 2) return new Array<undefined>(typeof n === 'number' && n >= 0 && n < 3 ? Math.floor(n) : 3);
  return [guarded(`${path}[0]`, () => arr[0]), guarded(`${path}[1]`, () => arr[1])];
}

/** A value for a message as String() writes it, but an object or function only by its kind (its toString is the caller's code). */
function text(v: unknown): string {
  return (typeof v === 'object' && v !== null && !(v instanceof Opaque)) || typeof v === 'function' ? shown(v) : String(v);
}

/** A value for a message, without running the caller's code (no toString, no toJSON). */
function shown(v: unknown): string {
  if (Array.isArray(v)) return `[${v.map(shown).join(', ')}]`;
  if (typeof v === 'string') return JSON.stringify(v);
  if (typeof v === 'object' && v !== null) return v instanceof Opaque ? String(v) : 'an object';
  return typeof v === 'function' ? 'a function' : String(v);
}

/** The error of option `name`'s bad value (its message names the option and the value). */
function badOption(name: string, message: string): BlendInputError {
  return new BlendInputError('bad-option', `options.${name}`, message);
}

/** The work coefficients, their range errors (from the work layer) as bad-option errors. */
function resolveWork(o: BlendOptions): WorkParams {
  const p = { stretch: o.stretch, bend: o.bend, kink: o.kink, kinkExponent: o.kinkExponent, travel: o.travel };
  try {
    return resolveWorkParams(p);
  } catch (e) {
    const name = (Object.keys(p) as Array<keyof typeof p>).find((k) => e instanceof RangeError && e.message.includes(`"${k}"`));
    if (!name) throw e;
    throw badOption(name, (e as Error).message);
  }
}

/** Levenshtein distance of two short strings (for "did you mean"). */
function editDistance(a: string, b: string): number {
  let prev = Array.from({ length: b.length + 1 }, (_, j) => j);
  for (let i = 1; i <= a.length; i++) {
    const cur = [i];
    for (let j = 1; j <= b.length; j++) cur[j] = Math.min(prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] === b[j - 1] ? 0 : 1));
    prev = cur;
  }
  return prev[b.length];
}

function resolveKnown(o: BlendOptions): ResolvedBlendOptions {
  // The limits first: the number of anchors is checked before any of them is read.
  const limits = resolveLimits(o.limits);
  const rawAnchors = o.anchors ?? [];
  const anchorList = guarded('options.anchors', () => Array.isArray(rawAnchors));
  const anchorCount: unknown = anchorList ? guarded('options.anchors.length', () => rawAnchors.length) : 0;
  if (typeof anchorCount !== 'number' || !Number.isInteger(anchorCount) || anchorCount < 0) throw badOption('anchors', `option \"anchors" has a length of ${text(anchorCount)}`);
  if (anchorCount > limits.anchors) {
    throw new BlendInputError('too-large', 'options.anchors', `${anchorCount} anchors, more than the limit of ${limits.anchors} (option limits.anchors raises it)`);
  }
  const work = resolveWork(o);
  const softKnots = o.softKnots ?? DEFAULT_SOFT_KNOT_FRACTION;
  if (typeof softKnots !== 'number' || !(softKnots === 0 || (softKnots >= MIN_SOFT_KNOTS && softKnots <= 1))) {
    throw badOption('softKnots', `option \"softKnots" must be 0 (none) or a number from ${MIN_SOFT_KNOTS} to 1, got ${String(softKnots)}`);
  }
  const maxRun = o.maxRun ?? 3;
  if (!Number.isInteger(maxRun) || maxRun < 1 || maxRun > 8) throw badOption('maxRun', `option \"maxRun" must be an integer from 1 to 8, got ${String(maxRun)}`);
  const band = o.band ?? null;
  if (band !== null && (typeof band !== 'number' || !(band > 0) || !Number.isFinite(band))) {
    throw badOption('band', `option \"band" must be a positive number or null, got ${String(band)}`);
  }
  const path = o.path ?? 'linear';
  if (path !== 'linear' && path !== 'intrinsic') throw badOption('path', `option \"path" must be "linear" or "intrinsic", got ${String(path)}`);
  const precision = o.precision;
  if (precision !== undefined && (!Number.isInteger(precision) || precision < 0 || precision > 15)) {
    throw badOption('precision', `option \"precision" must be an integer from 0 to 15, got ${String(precision)}`);
  }
  if (!anchorList) throw badOption('anchors', 'option \"anchors" must be an array of { from: [x, y], to: [x, y] }');
  // Each anchor read once, into a copy: the caller's arrays are not read again.
  const anchors: Anchor[] = [];
  for (let i = 0; i < anchorCount; i++) {
    const an = guarded(`options.anchors[${i}]`, () => rawAnchors[i]) as unknown;
    const copy: Partial<Record<'from' | 'to', [number, number]>> = {};
    for (const end of ['from', 'to'] as const) {
      const where = `options.anchors[${i}].${end}`;
      const p = readPoint(an !== null && an !== undefined ? guarded(where, () => (an as Record<string, unknown>)[end]) : undefined, where);
      if (!Array.isArray(p) || p.length !== 2 || !p.every((x) => typeof x === 'number' && Number.isFinite(x))) {
        throw badOption('anchors', `option \"anchors[${i}].${end}" must be a point [x, y] of finite numbers`);
      }
      copy[end] = p as [number, number];
    }
    anchors.push(copy as Anchor);
  }
  const fillRule = o.fillRule ?? 'nonzero';
  if (fillRule !== 'nonzero' && fillRule !== 'evenodd') throw badOption('fillRule', `option \"fillRule" must be "nonzero" or "evenodd", got ${String(fillRule)}`);
  const paint = o.paint ?? 'fill';
  if (paint !== 'fill' && paint !== 'stroke') throw badOption('paint', `option \"paint" must be "fill" or "stroke", got ${String(paint)}`);
  const stroke = paint === 'stroke' ? resolveStroke(o.stroke) : null;
  if (paint === 'fill' && o.stroke !== undefined) throw badOption('stroke', 'option \"stroke" needs paint "stroke"');
  const vanishSpan = o.vanishSpan ?? DEFAULT_VANISH_SPAN;
  if (typeof vanishSpan !== 'number' || !(vanishSpan > 0 && vanishSpan <= 1)) throw badOption('vanishSpan', `option \"vanishSpan" must be a number in (0, 1], got ${String(vanishSpan)}`);
  const lean = o.lean ?? DEFAULT_LEAN;
  if (typeof lean !== 'number' || !(lean >= 0 && lean <= 0.01)) throw badOption('lean', `option \"lean" must be a number in [0, 0.01], got ${String(lean)}`);
  const guard = o.guard ?? true;
  if (typeof guard !== 'boolean') throw badOption('guard', `option \"guard" must be true or false, got ${String(guard)}`);
  const centreLines = o.centreLines ?? true;
  if (typeof centreLines !== 'boolean') throw badOption('centreLines', `option \"centreLines" must be true or false, got ${String(centreLines)}`);
  const viewBox = resolveViewBox(o.viewBox);
  return { work, softKnots, maxRun, band, path, precision, anchors, fillRule, paint, stroke, vanishSpan, lean, guard, centreLines, limits, viewBox };
}

/** Option viewBox read once, into a copy: four finite numbers, a positive width and height. */
function resolveViewBox(v: unknown): ResolvedBlendOptions['viewBox'] {
  if (v === undefined || v === null) return null;
  const arr = guarded('options.viewBox', () => Array.isArray(v)) ? (v as readonly unknown[]) : null;
  const n = arr ? guarded('options.viewBox.length', () => arr.length) : -1;
  const copy = arr && n === 4 ? [0, 1, 2, 3].map((i) => guarded(`options.viewBox[${i}]`, () => arr[i])) : null;
  if (!copy || !copy.every((x) => typeof x === 'number' && Number.isFinite(x)) || !((copy[2] as number) > 0 && (copy[3] as number) > 0)) {
    throw badOption('viewBox', `option "viewBox" must be [x, y, width, height]: finite numbers, width and height positive, got ${text(copy ?? v)}`);
  }
  return copy as unknown as readonly [number, number, number, number];
}

/** The size limits, each a positive integer (Infinity allowed: no limit). */
function resolveLimits(l: BlendOptions['limits']): BlendLimits {
  if (l === undefined) return DEFAULT_LIMITS;
  if (l === null || typeof l !== 'object') throw new BlendInputError('bad-option', 'options.limits', 'expected { contours?, segments?, lattice?, anchors? }');
  for (const key of guarded('options.limits', () => Object.keys(l))) {
    if (!(key in DEFAULT_LIMITS)) throw new BlendInputError('unknown-option', `options.limits.${key}`, `no limit "${key}"; the limits are contours, segments, lattice, anchors`);
  }
  const out = { ...DEFAULT_LIMITS };
  for (const key of ['contours', 'segments', 'lattice', 'anchors'] as const) {
    const v = guarded(`options.limits.${key}`, () => l[key]) as unknown;
    if (v === undefined) continue;
    if (typeof v !== 'number' || !(v === Infinity || (Number.isInteger(v) && v >= 1))) {
      throw new BlendInputError('bad-option', `options.limits.${key}`, `expected a positive integer or Infinity, got ${shown(v)}`);
    }
    out[key] = v;
  }
  return out;
}

/**
 * The stroke option completed and checked.
 * @throws RangeError naming the field and the bad value
 */
function resolveStroke(s: BlendOptions['stroke']): StrokeV1 {
  if (s !== undefined && (s === null || typeof s !== 'object')) throw badOption('stroke', 'option \"stroke" must be an object { width, cap, join }');
  const field = (key: 'width' | 'cap' | 'join'): unknown => (s === undefined ? undefined : guarded(`options.stroke.${key}`, () => s[key]));
  const rawWidth = field('width') ?? 1;
  // Two widths are read once, into a copy; a number stands for both.
  const w = guarded('options.stroke.width', () => Array.isArray(rawWidth)) ? readPoint(rawWidth, 'options.stroke.width') : rawWidth;
  const width: [number, number] = Array.isArray(w) ? [w[0], w[1]] : [w as number, w as number];
  if (!(Array.isArray(w) ? w.length === 2 : true) || !width.every((x) => typeof x === 'number' && Number.isFinite(x) && x >= 0)) {
    throw badOption('stroke', `option \"stroke.width" must be a finite number ≥ 0 or two of them, got ${shown(w)}`);
  }
  const cap = field('cap') ?? 'round';
  if (cap !== 'butt' && cap !== 'round' && cap !== 'square') throw badOption('stroke', `option \"stroke.cap" must be "butt", "round" or "square", got ${text(cap)}`);
  const join = field('join') ?? 'round';
  if (join !== 'miter' && join !== 'round' && join !== 'bevel') throw badOption('stroke', `option \"stroke.join" must be "miter", "round" or "bevel", got ${text(join)}`);
  return { width, cap, join };
}

export { DEFAULT_WORK_PARAMS };
