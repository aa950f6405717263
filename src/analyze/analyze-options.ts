// The options of the blend analysis, their defaults and their validation.
// The sampled frames and the measures follow docs/design.md §9.1.

/**
 * Default resolution of the analysis, as a fraction of the extent (the larger side of the
 * bounding box of the control points): 1e-4, i.e. 0.1 unit on a 1000-unit glyph, 0.1 unit on an
 * icon scaled to 1000 units, a tenth of a pixel on a 1000-pixel drawing. Curves are flattened to
 * within τ = tolerance × extent, and crossings are decided at 2τ (see `findCrossings`): a
 * crossing shallower than that (as deep as two flattening errors) may be a touching.
 * The same fraction as the containment tests of `buildShape` (DEFAULT_FLATNESS_FRACTION).
 */
export const DEFAULT_ANALYSIS_TOLERANCE = 1e-4;

/** Default number of sampled frames: 19, at t = 0.05, 0.10, …, 0.95 (docs/design.md §9.1). */
export const DEFAULT_ANALYSIS_FRAMES = 19;

/** Options of {@link analyzeFrame}. Every field is optional; defaults in brackets. */
export interface AnalyzeFrameOptions {
  /** Resolution τ as a fraction of `extent` [DEFAULT_ANALYSIS_TOLERANCE = 1e-4]; > 0. */
  readonly tolerance?: number;
  /**
   * The length `tolerance` is a fraction of, user units [the larger side of the bounding box of
   * the contours' control points; 1 if that is 0]; > 0. Pass the whole animation's extent so
   * every frame is judged at the same resolution.
   */
  readonly extent?: number;
  /**
   * Sign of the area of outlines (depth 0): +1 (counter-clockwise in y-up axes) or −1 [the sign
   * of the summed area of the closed depth-0 contours, +1 when that is 0].
   */
  readonly orientation?: 1 | -1;
  /**
   * The fill rule the contours are painted with [strict: every crossing between two contours is
   * a defect, as under 'evenodd']. Under 'nonzero', two different closed contours that both wind
   * like the outlines may cross: what is painted is their union (an X drawn as two bars), so
   * their crossings are `overlaps`, not defects. See {@link analyzeFrame}.
   */
  readonly fillRule?: 'nonzero' | 'evenodd';
}

/** Options of {@link analyzeBlend}. Every field is optional; defaults in brackets. */
export interface AnalyzeBlendOptions {
  /** Number n of evenly spaced frames t = k/(n + 1), k = 1 … n [19: t = 0.05 … 0.95]. */
  readonly frames?: number;
  /** Explicit frame times in [0, 1], analysed in the order given [none]. Not with `frames`. */
  readonly times?: readonly number[];
  /** Resolution τ as a fraction of the document's extent [DEFAULT_ANALYSIS_TOLERANCE = 1e-4]; > 0. */
  readonly tolerance?: number;
  /**
   * Judge the ink too (`judgeInk` on the same frames) [true]; false skips it (`ink` is then
   * null) for callers that only want crossings, area and winding; an object sets the lattice's
   * resolution (see InkJudgeOptions).
   */
  readonly ink?: boolean | { readonly resolution?: number };
}

/**
 * Checks a fill rule option.
 *
 * @param rule - the option's value
 * @returns the rule, or undefined when none was given
 * @throws RangeError unless it is undefined, 'nonzero' or 'evenodd'
 */
export function resolveFillRule(rule: unknown): 'nonzero' | 'evenodd' | undefined {
  if (rule === undefined || rule === 'nonzero' || rule === 'evenodd') return rule;
  throw new RangeError(`option "fillRule" must be "nonzero" or "evenodd", got ${String(rule)}`);
}

/**
 * Checks a relative tolerance option.
 *
 * @param tolerance - the option's value, or undefined for the default
 * @returns the tolerance to use
 * @throws RangeError unless it is a positive finite number
 */
export function resolveTolerance(tolerance: number | undefined): number {
  const t = tolerance ?? DEFAULT_ANALYSIS_TOLERANCE;
  if (typeof t !== 'number' || !(t > 0) || !Number.isFinite(t)) {
    throw new RangeError(`option "tolerance" must be a positive finite number, got ${String(tolerance)}`);
  }
  return t;
}

/**
 * The frame times of {@link analyzeBlend}: `times` as given, or `frames` evenly spaced ones.
 *
 * @param o - the options
 * @returns a new array of times in [0, 1]
 * @throws RangeError for both options at once, a `frames` that is not an integer from 1 to
 *   10000, or a time that is not a number in [0, 1]
 */
export function resolveTimes(o: AnalyzeBlendOptions): number[] {
  if (o.times !== undefined && o.frames !== undefined) {
    throw new RangeError('give either option "frames" or option "times", not both');
  }
  if (o.times !== undefined) {
    if (!Array.isArray(o.times)) throw new RangeError('option "times" must be an array of numbers in [0, 1]');
    o.times.forEach((t, i) => {
      if (typeof t !== 'number' || !(t >= 0 && t <= 1)) {
        throw new RangeError(`option "times[${i}]" must be a number in [0, 1], got ${String(t)}`);
      }
    });
    return [...o.times];
  }
  const n = o.frames ?? DEFAULT_ANALYSIS_FRAMES;
  if (!Number.isInteger(n) || n < 1 || n > 10000) {
    throw new RangeError(`option "frames" must be an integer from 1 to 10000, got ${String(o.frames)}`);
  }
  return Array.from({ length: n }, (_, k) => (k + 1) / (n + 1));
}
