// One cubic Bézier segment: evaluation, derivative and hodograph of eight interleaved numbers.
// Reference: G. Farin, Curves and Surfaces for CAGD, 5th ed., 2002, ch. 4–5.
//
// Convention: a cubic is `c = [x0, y0, x1, y1, x2, y2, x3, y3]` (control points Q0..Q3, point i
// at [2i, 2i+1]) on the parameter t ∈ [0, 1].

/** Eight numbers: the control points Q0..Q3 of one cubic Bézier segment, interleaved x,y. */
export type CubicPoints = readonly number[];

/**
 * Point of the cubic at t (de Casteljau).
 *
 *   B(t) = (1−t)³Q0 + 3t(1−t)²Q1 + 3t²(1−t)Q2 + t³Q3
 *
 * @param c - the cubic (8 numbers)
 * @param t - parameter, normally in [0, 1] (other values extrapolate)
 * @returns a new [x, y]; exactly Q0 at t = 0 and Q3 at t = 1
 * @see G. Farin, Curves and Surfaces for CAGD, 5th ed., Morgan Kaufmann 2002, §4.1.
 */
export function cubicPoint(c: CubicPoints, t: number): [number, number] {
  const s = 1 - t;
  const x01 = s * c[0] + t * c[2], y01 = s * c[1] + t * c[3];
  const x12 = s * c[2] + t * c[4], y12 = s * c[3] + t * c[5];
  const x23 = s * c[4] + t * c[6], y23 = s * c[5] + t * c[7];
  const xa = s * x01 + t * x12, ya = s * y01 + t * y12;
  const xb = s * x12 + t * x23, yb = s * y12 + t * y23;
  return [s * xa + t * xb, s * ya + t * yb];
}

/**
 * The reduced hodograph of the cubic: the quadratic H(t) = B′(t)/3 in power form,
 *
 *   H(t) = a·t² + b·t + h0,  h0 = Q1−Q0,  h1 = Q2−Q1,  h2 = Q3−Q2,  a = h0 − 2h1 + h2,  b = 2(h1 − h0),
 *
 * plus M = max(|h0|, |h1|, |h2|), the scale every "is it zero" test is relative to.
 *
 * @param c - the cubic (8 numbers)
 * @returns a new plain object
 * @see G. Farin, Curves and Surfaces for CAGD, 5th ed., 2002, §4.3.
 */
export function cubicHodograph(c: CubicPoints): Hodograph {
  const h0x = c[2] - c[0], h0y = c[3] - c[1];
  const h1x = c[4] - c[2], h1y = c[5] - c[3];
  const h2x = c[6] - c[4], h2y = c[7] - c[5];
  return {
    ax: h0x - 2 * h1x + h2x,
    ay: h0y - 2 * h1y + h2y,
    bx: 2 * (h1x - h0x),
    by: 2 * (h1y - h0y),
    cx: h0x,
    cy: h0y,
    scale: Math.max(Math.hypot(h0x, h0y), Math.hypot(h1x, h1y), Math.hypot(h2x, h2y)),
  };
}

/** A quadratic H(t) = (ax, ay)·t² + (bx, by)·t + (cx, cy) with its size M (`scale`). */
export interface Hodograph {
  readonly ax: number;
  readonly ay: number;
  readonly bx: number;
  readonly by: number;
  readonly cx: number;
  readonly cy: number;
  /** max(|h0|, |h1|, |h2|) of the Bernstein coefficients: 0 iff the cubic is a single point. */
  readonly scale: number;
}
