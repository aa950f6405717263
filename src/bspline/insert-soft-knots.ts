// Soft knots (paper §5): knots of multiplicity 1 inserted so that no span is longer than L_max,
// giving the correspondence search enough rows and columns.
// Reference: T. W. Sederberg & E. Greenwood, "Shape blending of 2-D piecewise curves", 1995, §5.

import { cubicArcLength, cubicParamAtLength } from '../geom/cubic-arc-length.js';
import { cubicInflections } from '../geom/cubic-turning.js';
import { DEFAULT_ACCURACY, DEFAULT_SOFT_KNOT_FRACTION } from '../geom/tolerance.js';
import type { BSpline } from './bspline.js';
import { insertKnots } from './insert-knot.js';
import { spanIndices, spanToCubic } from './spline-to-cubics.js';

/** Options of `insertSoftKnots`. */
export interface SoftKnotOptions {
  /** Where the ⌊L/L_max⌋ knots of a long span go: at equal arc-length fractions ('arc-length',
   * default, docs/design.md §2.7 [ours]) or uniformly in parameter ('parameter', the paper's rule). */
  readonly placement?: 'arc-length' | 'parameter';
  /** Also insert a soft knot at every inflection inside a span, before the length rule (so each
   * piece has one sign of curvature; docs/design.md §2.8). Default false. */
  readonly inflections?: boolean;
  /** Absolute accuracy (curve units) of the span lengths and of the arc-length placement.
   * Default DEFAULT_ACCURACY. */
  readonly accuracy?: number;
}

/** Relative slack of the ratio L/L_max before ⌊·⌋ (see insertSoftKnots). */
const RATIO_SLACK = 1e-12;

/**
 * Parameter margin (of a span's [0, 1]) inside which an inflection is not made a soft knot: an
 * inflection that close to an existing knot would only create a sliver span.
 */
const INFLECTION_END_MARGIN = 1e-6;

/**
 * Insert soft knots (multiplicity 1) so that no span is longer than lMax, leaving the curve
 * unchanged.
 *
 *   for every span k_i < k_{i+1} (optionally first split at its inflections) with arc length
 *   L > lMax: insert m = ⌊L / lMax⌋ knots at the arc-length fractions 1/(m+1), …, m/(m+1)
 *   (or at k_i + (k_{i+1} − k_i)·q/(m+1) with placement 'parameter')
 *
 * With arc-length placement the pieces are L/(m+1) < lMax long; with the paper's parameter
 * placement they can be longer where the speed varies along the span. The ratio L/lMax is rounded down by 1e-12
 * relative first, so a span of exactly k·lMax gets k − 1 knots (k pieces of exactly lMax) rather
 * than a count that depends on the last bit of its measured length. Insertion is Boehm's (eqs.
 * 6–8), so the curve is unchanged; existing knots keep their multiplicities.
 *
 * @param spline - the B-spline; not modified
 * @param lMax - the longest allowed span, > 0 (see defaultSoftKnotLength)
 * @param options - placement, inflection knots, accuracy
 * @returns a new spline (a copy when nothing is inserted)
 * @throws RangeError if lMax is not a positive finite number
 * @see T. W. Sederberg & E. Greenwood, "Shape blending of 2-D piecewise curves", Mathematical
 *      Methods in CAGD III, 1995, §5 ("inserting ⌊L_i/L_max⌋ soft knots uniformly between k_i and
 *      k_{i+1}").
 */
export function insertSoftKnots(spline: BSpline, lMax: number, options: SoftKnotOptions = {}): BSpline {
  if (!(lMax > 0 && Number.isFinite(lMax))) throw new RangeError(`insertSoftKnots: lMax must be a positive finite length, got ${lMax}`);
  const accuracy = options.accuracy ?? DEFAULT_ACCURACY;
  const byLength = (options.placement ?? 'arc-length') === 'arc-length';
  const K = spline.knots;
  const us: number[] = [];
  for (const j of spanIndices(spline)) {
    const cubic = spanToCubic(spline, j);
    const a = K[j];
    const w = K[j + 1] - a;
    const cuts = [0];
    if (options.inflections) {
      for (const t of cubicInflections(cubic)) {
        if (t > INFLECTION_END_MARGIN && t < 1 - INFLECTION_END_MARGIN) {
          cuts.push(t);
          us.push(a + t * w);
        }
      }
    }
    cuts.push(1);
    for (let c = 0; c + 1 < cuts.length; c++) {
      const t0 = cuts[c], t1 = cuts[c + 1];
      const len = cubicArcLength(cubic, t0, t1, accuracy);
      // ratio rounded down by 1e-12 relative: an exact multiple k·lMax gives k − 1 knots (k pieces
      // of exactly lMax) instead of depending on the last bit of the measured length
      const m = Math.floor((len / lMax) * (1 - RATIO_SLACK));
      if (m < 1) continue;
      const s0 = byLength ? cubicArcLength(cubic, 0, t0, accuracy) : 0;
      for (let q = 1; q <= m; q++) {
        const t = byLength ? cubicParamAtLength(cubic, s0 + (len * q) / (m + 1), accuracy) : t0 + ((t1 - t0) * q) / (m + 1);
        const u = a + t * w;
        if (u > a && u < K[j + 1]) us.push(u);
      }
    }
  }
  return insertKnots(spline, us);
}
