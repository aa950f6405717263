// Signed area of a cubic contour, exact: Green's theorem applied to each cubic Bézier segment.
// Reference: R. Levien, kurbo `CubicBez::signed_area` (kurbo/src/cubicbez.rs), same polynomial.

import type { CubicContour } from './types.js';

/**
 * Signed area enclosed by a closed cubic contour, exact up to floating-point rounding.
 *
 * Green's theorem turns the area into a boundary integral, A = ½ ∮ (x dy − y dx). On one
 * cubic segment B(t) = Σ bᵢ(t)·Pᵢ (Bernstein basis, i = 0…3) the integrand is a polynomial of
 * degree 5 in t, and ∫₀¹ (bᵢ b′ⱼ − bⱼ b′ᵢ) dt gives, with Pᵢ × Pⱼ = xᵢyⱼ − xⱼyᵢ,
 *
 *   20·A_seg = 6 P0×P1 + 3 P0×P2 + 1 P0×P3
 *                      + 3 P1×P2 + 3 P1×P3
 *                                + 6 P2×P3
 *
 * (the weights are 20·∫₀¹ (bᵢ b′ⱼ − bⱼ b′ᵢ) dt / 2). Summing over the segments of a closed
 * contour gives its area. A straight segment (P1, P2 at thirds of the chord) reduces to the
 * shoelace term ½ P0×P3. Coordinates are taken relative to the contour's start point before
 * the sum, which leaves the result unchanged (the contour is closed) but keeps the products
 * small for outlines far from the origin.
 *
 * Sign: positive when the contour runs counter-clockwise in y-up axes, i.e. clockwise on
 * screen (SVG, y down). Reversing the contour negates the area.
 *
 * Cost: O(segments).
 *
 * @param contour - cubic contour (`points` interleaved x,y: start, then c1, c2, end per segment)
 * @returns the signed area in squared user units; 0 for an open contour (it encloses nothing:
 *   we do not close it implicitly) and for a contour without segments
 * @see G. Green, "An Essay on the Application of Mathematical Analysis to the Theories of
 *   Electricity and Magnetism", 1828 (Green's theorem), in the area form A = ½∮(x dy − y dx).
 * @see R. Levien, kurbo, `ParamCurveArea for CubicBez` (src/cubicbez.rs): the same polynomial.
 */
export function signedArea(contour: CubicContour): number {
  if (!contour.closed) return 0;
  const p = contour.points;
  const segments = (p.length - 2) / 6;
  if (!(segments >= 1)) return 0;
  const ox = p[0];
  const oy = p[1];
  let sum = 0;
  for (let s = 0; s < segments; s++) {
    const k = 6 * s;
    const x0 = p[k] - ox, y0 = p[k + 1] - oy;
    const x1 = p[k + 2] - ox, y1 = p[k + 3] - oy;
    const x2 = p[k + 4] - ox, y2 = p[k + 5] - oy;
    const x3 = p[k + 6] - ox, y3 = p[k + 7] - oy;
    sum +=
      6 * (x0 * y1 - x1 * y0) +
      3 * (x0 * y2 - x2 * y0) +
      (x0 * y3 - x3 * y0) +
      3 * (x1 * y2 - x2 * y1) +
      3 * (x1 * y3 - x3 * y1) +
      6 * (x2 * y3 - x3 * y2);
  }
  return sum / 20;
}
