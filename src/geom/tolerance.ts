// Named tolerances of the package, in one place, each with its unit and reason.

/**
 * Default absolute accuracy for numerical routines (arc length, parameter at length), in the
 * shape's own units. 1e-6 of a unit is far below any visible difference at typical SVG scales
 * (icons 16–1000 units, font glyphs 1000–2048 units per em). Same default as kurbo.
 */
export const DEFAULT_ACCURACY = 1e-6;

/**
 * Angular tolerance (radians) for deciding that two tangent directions are collinear at a
 * Bézier joint (docs/design.md §2.5, "use an angular tolerance"). 1e-6 rad ≈ 0.00006°: only joints
 * that were written as smooth (S/T commands, font curves with aligned handles) qualify.
 */
export const COLLINEAR_ANGLE_TOLERANCE = 1e-6;

/**
 * Relative tolerance for the C1/C2/C3 tests of the Bézier-append procedure (docs/design.md §2.5),
 * multiplied by the contour's bounding-box extent to give a distance in world units.
 */
export const CONTINUITY_RELATIVE_TOLERANCE = 1e-9;

/**
 * Relative length under which a segment counts as zero-length and is dropped (times the
 * path's bounding-box extent).
 */
export const ZERO_LENGTH_RELATIVE_TOLERANCE = 1e-12;

/**
 * Soft-knot spacing (docs/design.md §2.7): L_max as a fraction of the larger bounding-box extent
 * of the two shapes. The paper suggests 3–10% of the width; we default to 10% (5% until knot
 * removal: the search costs about the square of the knot count, 10% halves a glyph's blend time
 * and, on the glyphs and the icon corpus's tune half, blends as cleanly or more so).
 */
export const DEFAULT_SOFT_KNOT_FRACTION = 0.1;

/**
 * Relative size (times the hodograph scale M = max|Q_{i+1} − Q_i| of one cubic) under which the
 * derivative of a cubic counts as zero when its tangent direction is taken, so the direction comes
 * from the next non-vanishing derivative instead (a retracted handle Q1 = Q0 gives the direction
 * of Q2 − Q0). The same bound, squared, decides that a cubic is straight (B′ × B″ ≡ 0), in which
 * case its smooth turning is exactly 0. 1e-10 is far above the rounding of coordinates (≈1e-16)
 * and far below any handle a designer draws.
 */
export const TANGENT_RELATIVE_TOLERANCE = 1e-10;

/**
 * Relative distance (times the hodograph scale M) within which the hodograph of a cubic must pass
 * the origin for a zero of B′ × B″ to count as a cusp. The tangent reverses there; the reversal
 * (a jump of ±π whose sign is undefined) is excluded from the smooth turning α. 1e-7 ≈ √ε: the
 * precision to which a double root of B′ × B″ is located before refinement.
 */
export const CUSP_RELATIVE_TOLERANCE = 1e-7;

/**
 * Samples per span of the dense table of (parameter, arc length, smooth turning) in a SpanTable
 * (docs/design.md §2.8: "about 24 samples per span"). Linear interpolation between them is accurate
 * to ≈ (1/24)²/8 ≈ 2e-4 of a span's length variation, well inside the soft-knot resolution.
 */
export const DEFAULT_SAMPLES_PER_SPAN = 24;
