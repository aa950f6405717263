// Angle wrapping to the principal range used by kinks and exterior angles (docs/design.md §2.8).

/**
 * The angle `a` (radians) wrapped into (−π, π]: a − 2π·k for the integer k that lands there.
 *
 * Used for kinks θ = wrap(φ(u⁺) − φ(u⁻)); a turn of exactly π (a hairpin) maps to +π.
 *
 * @param a - any finite angle in radians
 * @returns the wrapped angle; NaN stays NaN
 * @see T. W. Sederberg & E. Greenwood, "Shape blending of 2-D piecewise curves", in Mathematical
 *      Methods in CAGD III, 1995, §4 (kink angle θ of eq. 20).
 */
export function wrapAngle(a: number): number {
  const twoPi = 2 * Math.PI;
  let r = a - twoPi * Math.floor(a / twoPi); // [0, 2π)
  if (r > Math.PI) r -= twoPi;
  return r;
}
