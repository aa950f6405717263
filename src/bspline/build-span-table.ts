// Construction of the per-span data of one B-spline for the work model (docs/design.md §2.8): arc
// lengths, net smooth turning, kinks, cumulative arrays and the dense sample table.
// Reference: T. W. Sederberg & E. Greenwood, "Shape blending of 2-D piecewise curves", 1995, §4–5
// (eqs. 18–20 use L, α and θ per span and per knot).

import { cubicArcLengthProfile } from '../geom/cubic-arc-length.js';
import { cubicHodograph } from '../geom/cubic.js';
import { cubicTangent, cubicTurningProfile } from '../geom/cubic-turning.js';
import { DEFAULT_ACCURACY, DEFAULT_SAMPLES_PER_SPAN, ZERO_LENGTH_RELATIVE_TOLERANCE } from '../geom/tolerance.js';
import { wrapAngle } from '../geom/wrap-angle.js';
import { controlPointCount, type BSpline } from './bspline.js';
import { distinctKnots } from './distinct-knots.js';
import { findSpan } from './find-span.js';
import type { SpanTable } from './span-table.js';
import { spanToCubic } from './spline-to-cubics.js';

/** Options of `buildSpanTable`. */
export interface SpanTableOptions {
  /** Absolute accuracy (curve units) of the total arc length, hence of every L_r and cumulative
   * length. Default DEFAULT_ACCURACY. */
  readonly accuracy?: number;
  /** Samples per span of the dense table (≥ 1). Default DEFAULT_SAMPLES_PER_SPAN (24). */
  readonly samplesPerSpan?: number;
}

/**
 * Build the SpanTable of a spline (normally after soft knots).
 *
 * With the distinct knots u_0 < … < u_R (ends counting multiplicity 3) and each span's Bézier
 * B_r (span r = [u_r, u_{r+1}] is one polynomial piece):
 *
 *   L_r = ∫ |B_r′| dt                     adaptive Gauss–Legendre, summed over the sample steps
 *   α_r = ∫ κ ds over span r              unwrapped tangent-angle change, exact (cubicTurningProfile):
 *                                         a semicircular span has α = π; cusp reversals excluded
 *   θ(u_r) = wrap(φ(u_r⁺) − φ(u_r⁻))      in (−π, π], at knots of multiplicity ≥ 3; 0 elsewhere
 *   θ(u_0) = θ(u_R) = wrap(φ(u_0⁺) − φ(u_R⁻)) for a closed contour (the seam), 0 for an open one
 *   cumLength, cumTurning                 prefix sums of L and α
 *   samples                               u_r + (u_{r+1} − u_r)·k/N, k = 0…N−1, and u_R; with the
 *                                         cumulative length and smooth turning at each
 *
 * φ(u⁺), φ(u⁻) are one-sided tangent angles atan2(dy, dx) from the spans' Béziers; a vanishing
 * derivative (retracted handle) takes the direction of the next non-zero derivative (Q2 − Q0).
 *
 * Zero-length spans (all four Bézier points within ZERO_LENGTH_RELATIVE_TOLERANCE × the control
 * polygon's extent, e.g. from duplicated control points) get L = α = 0 exactly and inherit the
 * incoming tangent (of the previous non-degenerate span, cyclically for a closed contour; the next
 * one at the start of an open contour), so a kink across them is counted once, at the knot where
 * the curve leaves them. If every span is degenerate all angles are 0. Never NaN for finite input.
 *
 * Complexity O(R·N) Bézier evaluations.
 *
 * @param spline - the B-spline (non-empty domain); not modified
 * @param closed - whether the contour is closed (P_1 = P_n): then the seam kink is reported
 * @param options - accuracy and sample density
 * @returns a new SpanTable
 * @throws RangeError if the domain is empty or samplesPerSpan < 1
 * @see T. W. Sederberg & E. Greenwood, "Shape blending of 2-D piecewise curves", Mathematical
 *      Methods in CAGD III, 1995, §4 eqs. 18–20 (L, α, θ) and §5 (distinct knots as graph rows).
 * @see docs/design.md §2.8 (α read as ∫κ ds; θ at C0 knots; the seam; the sample table).
 */
export function buildSpanTable(spline: BSpline, closed: boolean, options: SpanTableOptions = {}): SpanTable {
  const accuracy = options.accuracy ?? DEFAULT_ACCURACY;
  const N = options.samplesPerSpan ?? DEFAULT_SAMPLES_PER_SPAN;
  if (!(Number.isInteger(N) && N >= 1)) throw new RangeError(`buildSpanTable: samplesPerSpan must be an integer ≥ 1, got ${N}`);
  if (!(accuracy > 0)) throw new RangeError(`buildSpanTable: accuracy must be > 0, got ${accuracy}`);
  const n = controlPointCount(spline);
  const K = spline.knots;
  const { u, mult } = distinctKnots(spline);
  const R = u.length - 1;

  let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
  const P = spline.points;
  for (let m = 0; m < P.length; m += 2) {
    minX = Math.min(minX, P[m]);
    maxX = Math.max(maxX, P[m]);
    minY = Math.min(minY, P[m + 1]);
    maxY = Math.max(maxY, P[m + 1]);
  }
  const zeroTol = ZERO_LENGTH_RELATIVE_TOLERANCE * Math.max(maxX - minX, maxY - minY);

  const ts: number[] = [];
  for (let k = 0; k <= N; k++) ts.push(k / N);
  const spanAccuracy = accuracy / R;

  const length: number[] = [];
  const turning: number[] = [];
  const start: (number | null)[] = [];
  const end: (number | null)[] = [];
  const sampleU: number[] = [];
  const sampleS: number[] = [];
  const samplePhi: number[] = [];
  const cumLength: number[] = [0];
  const cumTurning: number[] = [0];

  for (let r = 0; r < R; r++) {
    const j = findSpan(K, n, u[r]);
    const cubic = spanToCubic(spline, j);
    const degenerate = cubicHodograph(cubic).scale <= zeroTol;
    const s0 = cumLength[r];
    const p0 = cumTurning[r];
    let len = 0;
    let alpha = 0;
    if (degenerate) {
      for (let k = 0; k < N; k++) {
        sampleU.push(k === 0 ? u[r] : u[r] + ((u[r + 1] - u[r]) * k) / N); // the knot itself, bit for bit
        sampleS.push(s0);
        samplePhi.push(p0);
      }
      start.push(null);
      end.push(null);
    } else {
      const profile = cubicTurningProfile(cubic, ts);
      const lengths = cubicArcLengthProfile(cubic, ts, spanAccuracy);
      for (let k = 0; k < N; k++) {
        sampleU.push(k === 0 ? u[r] : u[r] + ((u[r + 1] - u[r]) * k) / N); // the knot itself, bit for bit
        sampleS.push(s0 + lengths[k]);
        samplePhi.push(p0 + profile[k]);
      }
      len = lengths[N];
      alpha = profile[N];
      const d0 = cubicTangent(cubic, 0, 'right');
      const d1 = cubicTangent(cubic, 1, 'left');
      start.push(d0 ? Math.atan2(d0[1], d0[0]) : null);
      end.push(d1 ? Math.atan2(d1[1], d1[0]) : null);
    }
    length.push(len);
    turning.push(alpha);
    cumLength.push(s0 + len);
    cumTurning.push(p0 + alpha);
  }
  sampleU.push(u[R]);
  sampleS.push(cumLength[R]);
  samplePhi.push(cumTurning[R]);

  // Degenerate spans inherit the incoming tangent.
  let incoming: number | null = null;
  if (closed) {
    for (let r = R - 1; r >= 0 && incoming === null; r--) incoming = end[r];
  }
  for (let r = 0; r < R; r++) {
    if (start[r] === null) {
      start[r] = incoming;
      end[r] = incoming;
    } else {
      incoming = end[r];
    }
  }
  let firstStart: number | null = null;
  for (let r = 0; r < R && firstStart === null; r++) firstStart = start[r];
  const startAngle = start.map((a) => a ?? firstStart ?? 0);
  const endAngle = end.map((a) => a ?? firstStart ?? 0);

  const kink = new Array<number>(R + 1).fill(0);
  for (let r = 1; r < R; r++) if (mult[r] >= 3) kink[r] = wrapAngle(startAngle[r] - endAngle[r - 1]);
  if (closed) {
    const seam = wrapAngle(startAngle[0] - endAngle[R - 1]);
    kink[0] = seam;
    kink[R] = seam;
  }

  return {
    closed,
    u,
    mult,
    spanLength: length,
    turning,
    kink,
    cumLength,
    cumTurning,
    samples: { u: sampleU, s: sampleS, phi: samplePhi },
  };
}
