// Per-span data of one B-spline for the work model (docs/design.md §2.8): the rows or columns of
// the correspondence graph.
//
// INTERFACE CONTRACT (consumed by src/correspond/): the bspline module builds it with
// `buildSpanTable`; the correspondence search only reads it.

/**
 * The distinct knots u_0 < … < u_R of a spline (after soft knots) and what the work model needs
 * to know about the spans between them.
 *
 * Angles are in radians in the spline's own coordinate frame: a tangent direction is
 * atan2(dy, dx). Turning is positive when the tangent rotates from +x towards +y.
 */
export interface SpanTable {
  readonly closed: boolean;
  /** Distinct knot values u_0 < … < u_R (R + 1 entries); u_0 and u_R are the domain ends. */
  readonly u: readonly number[];
  /** Multiplicity of each distinct knot in the spline (R + 1 entries); the ends count as 3. */
  readonly mult: readonly number[];
  /** Arc length L_r of span r = [u_r, u_{r+1}] (R entries, ≥ 0). */
  readonly spanLength: readonly number[];
  /** Net smooth turning α_r of span r (R entries): the change of the tangent angle across the
   * span, kinks excluded (∫κ ds). */
  readonly turning: readonly number[];
  /** Signed kink θ at each distinct knot (R + 1 entries), in (−π, π]: wrap(φ(u⁺) − φ(u⁻)) at a
   * C0 knot, 0 at a smooth one. Open contour: θ_0 = θ_R = 0. Closed contour: θ_0 = θ_R = the seam
   * kink between the end tangent and the start tangent. */
  readonly kink: readonly number[];
  /** Cumulative arc length at each distinct knot (R + 1 entries): 0 … total. */
  readonly cumLength: readonly number[];
  /** Cumulative smooth turning Φ at each distinct knot (R + 1 entries): 0 … Σα. */
  readonly cumTurning: readonly number[];
  /** Dense monotone table (≈24 samples per span, knots included) for sub-interval queries:
   * parameter, cumulative arc length and cumulative smooth turning at each sample. */
  readonly samples: { readonly u: readonly number[]; readonly s: readonly number[]; readonly phi: readonly number[] };
}

/** Number of spans of a table (R). */
export function spanCount(t: SpanTable): number {
  return t.spanLength.length;
}
