// The cubic B-spline type and the index conventions every module of the package follows.
//
// Conventions (docs/design.md §2.2, after Sederberg & Greenwood 1995, §2):
//   * degree 3 always; n control points P_1..P_n and n+4 knots k_{-2}..k_{n+1}, non-decreasing;
//   * 0-based storage: point P_j at points[2(j-1)], points[2(j-1)+1]; knot k_m at knots[m+2];
//     this `knots` array is the standard one, so any de Boor routine evaluates the same curve;
//   * the domain is [knots[3], knots[n]]; Bézier segment i (1 ≤ i ≤ n-3) is the span
//     [knots[i+2], knots[i+3]] and uses P_i..P_{i+3};
//   * knots[0] and knots[n+3] never affect the curve (the paper's "noise knots");
//   * interior multiplicity 1 → C2, 2 → C1, 3 → C0, ≥ 4 → a duplicated control point;
//     clamped ends carry 4 copies (one is the noise knot) and count as multiplicity 3.

/** A clamped cubic B-spline curve in the plane. */
export interface BSpline {
  /** n + 4 non-decreasing knots. */
  readonly knots: readonly number[];
  /** n control points, interleaved x,y (length 2n). */
  readonly points: readonly number[];
}

/** Number of control points of `s`. */
export function controlPointCount(s: BSpline): number {
  return s.points.length / 2;
}
