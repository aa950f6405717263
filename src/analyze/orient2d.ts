// Orientation of three points with an exact sign: a floating-point filter, then exact
// expansion arithmetic when the filter cannot decide.
// Reference: J. R. Shewchuk, "Adaptive Precision Floating-Point Arithmetic and Fast Robust
// Geometric Predicates", Discrete & Computational Geometry 18(3), 1997 (orient2d, two-sum,
// two-product, grow-expansion).

/** Machine epsilon as Shewchuk defines it: half an ulp of 1, 2⁻⁵³. */
const EPSILON = 2 ** -53;

/**
 * Static error bound of the filter (Shewchuk's `ccwerrboundA` = (3 + 16ε)·ε): when
 * |det| > bound·(|detleft| + |detright|), the floating-point determinant has the exact sign.
 */
const CCW_ERROR_BOUND = (3 + 16 * EPSILON) * EPSILON;

/** Veltkamp's splitter 2²⁷ + 1: splits a double into two 26-bit halves for exact products. */
const SPLITTER = 134217729;

/**
 * Twice the signed area of the triangle (a, b, c): (a − c) × (b − c), with an exact sign.
 *
 *   orient2d(a, b, c) > 0  ⇔  a, b, c turn counter-clockwise (in y-up axes; c is left of a→b)
 *   orient2d(a, b, c) = 0  ⇔  the three points are exactly collinear
 *   orient2d(a, b, c) < 0  ⇔  clockwise (c is right of a→b)
 *
 * The value is the ordinary floating-point determinant whenever Shewchuk's static filter
 * certifies its sign (almost always). Otherwise the determinant is recomputed exactly as a sum of
 * six products, ax·by − ax·cy − cx·by − ay·bx + ay·cx + bx·cy, each split into two doubles by
 * Dekker's two-product and summed without rounding by grow-expansion; the returned number is then
 * the expansion's most significant component, which has the sign of the exact determinant
 * (and is close to its value). The inputs are the doubles as given: points computed by
 * interpolation are judged as they are, not as the values they approximate.
 *
 * Valid for finite coordinates whose products neither overflow nor underflow (|x| between about
 * 1e-140 and 1e140, or 0), which covers every outline.
 *
 * Cost: a few flops on the fast path; about 150 flops on the rare exact path; no allocation on
 * the fast path.
 *
 * @param ax - first point, x
 * @param ay - first point, y
 * @param bx - second point, x
 * @param by - second point, y
 * @param cx - third point, x
 * @param cy - third point, y
 * @returns a number with the exact sign of the orientation determinant
 * @see J. R. Shewchuk, "Adaptive Precision Floating-Point Arithmetic and Fast Robust Geometric
 *   Predicates", Discrete & Computational Geometry 18(3):305–363, 1997, §4 (orient2d) and §2
 *   (Two-Sum, Two-Product, Grow-Expansion).
 */
export function orient2d(ax: number, ay: number, bx: number, by: number, cx: number, cy: number): number {
  const detLeft = (ax - cx) * (by - cy);
  const detRight = (ay - cy) * (bx - cx);
  const det = detLeft - detRight;
  // Products of opposite signs (or a zero one, which means an exactly zero difference) cannot
  // cancel: the rounded determinant has the exact sign (Shewchuk's first shortcut).
  if (detLeft > 0) {
    if (detRight <= 0) return det;
  } else if (detLeft < 0) {
    if (detRight >= 0) return det;
  } else {
    return det;
  }
  const bound = CCW_ERROR_BOUND * (detLeft > 0 ? detLeft + detRight : -detLeft - detRight);
  if (det > bound || -det > bound) return det;
  return orient2dExact(ax, ay, bx, by, cx, cy);
}

/** The exact path: six exact products summed into a nonoverlapping expansion. */
function orient2dExact(ax: number, ay: number, bx: number, by: number, cx: number, cy: number): number {
  const e: number[] = [];
  addProduct(e, ax, by);
  addProduct(e, -ax, cy);
  addProduct(e, -cx, by);
  addProduct(e, -ay, bx);
  addProduct(e, ay, cx);
  addProduct(e, bx, cy);
  // Zero-eliminated, increasing magnitude: the last component carries the sign.
  for (let i = e.length - 1; i >= 0; i--) if (e[i] !== 0) return e[i];
  return 0;
}

/** Adds a·b exactly (as its rounded product and the rounding error) to the expansion `e`. */
function addProduct(e: number[], a: number, b: number): void {
  const p = a * b;
  let c = SPLITTER * a;
  const aHi = c - (c - a);
  const aLo = a - aHi;
  c = SPLITTER * b;
  const bHi = c - (c - b);
  const bLo = b - bHi;
  const err = aLo * bLo - (p - aHi * bHi - aLo * bHi - aHi * bLo);
  growExpansion(e, err);
  growExpansion(e, p);
}

/**
 * Shewchuk's Grow-Expansion with zero elimination, in place: e (nonoverlapping, increasing
 * magnitude) becomes e + b exactly.
 */
function growExpansion(e: number[], b: number): void {
  if (b === 0) return;
  let q = b;
  let k = 0;
  for (let i = 0; i < e.length; i++) {
    const x = e[i];
    // Two-Sum: q + x = s + err exactly.
    const s = q + x;
    const bv = s - q;
    const av = s - bv;
    const err = (q - av) + (x - bv);
    if (err !== 0) e[k++] = err;
    q = s;
  }
  if (q !== 0) e[k++] = q;
  e.length = k;
}
