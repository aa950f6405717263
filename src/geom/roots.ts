// Real roots of low-degree polynomials, computed in the numerically stable forms.
// Reference: W. H. Press et al., Numerical Recipes, 3rd ed., §5.6 "Quadratic and Cubic Equations".

/**
 * Relative size under which a negative discriminant b² − 4ac counts as zero, i.e. a double root
 * (relative to b² + |4ac|). 1e-12 absorbs the rounding of the two products (a few ulps, amplified
 * by cancellation) so that a tangential double root is not lost; a genuinely complex pair whose
 * roots are that close to the real axis is treated as its real part.
 */
const DOUBLE_ROOT_RELATIVE_TOLERANCE = 1e-12;

/**
 * Real roots of a·x² + b·x + c = 0, ascending, each distinct root once.
 *
 *   q = −(b + sign(b)·√(b² − 4ac)) / 2,   x₁ = q / a,   x₂ = c / q
 *
 * (the cancellation-free form), after scaling the coefficients to a largest magnitude of 1 (so
 * the result does not depend on the overall scale). A discriminant within DOUBLE_ROOT_RELATIVE_TOLERANCE of zero gives
 * the double root −b/(2a). If a = 0 the equation is linear; if a = b = 0 there is no root (also
 * when c = 0: the caller must detect an identically zero polynomial itself).
 *
 * @returns a new array of 0, 1 or 2 roots
 * @see W. H. Press, S. A. Teukolsky, W. T. Vetterling, B. P. Flannery, Numerical Recipes, 3rd ed.,
 *      Cambridge University Press 2007, §5.6, eqs. 5.6.4–5.6.5.
 */
export function solveQuadratic(a0: number, b0: number, c0: number): number[] {
  // scale to max |coefficient| = 1: the discriminant neither underflows nor overflows
  const m = Math.max(Math.abs(a0), Math.abs(b0), Math.abs(c0));
  if (!(m > 0) || !Number.isFinite(m)) return [];
  const a = a0 / m, b = b0 / m, c = c0 / m;
  if (a === 0) {
    if (b === 0) return [];
    return [-c / b];
  }
  const disc = b * b - 4 * a * c;
  const scale = b * b + Math.abs(4 * a * c);
  if (disc < 0) {
    if (disc < -DOUBLE_ROOT_RELATIVE_TOLERANCE * scale) return [];
    return [-b / (2 * a)];
  }
  if (disc === 0) return [-b / (2 * a)];
  const q = -0.5 * (b + (b >= 0 ? 1 : -1) * Math.sqrt(disc));
  const x1 = q / a;
  if (q === 0) return [x1];
  const x2 = c / q;
  if (x1 === x2) return [x1];
  return x1 < x2 ? [x1, x2] : [x2, x1];
}
