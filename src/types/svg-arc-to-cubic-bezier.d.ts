// Local type declaration for svg-arc-to-cubic-bezier 3.2.0, which ships no types.
// Reference: https://github.com/colinmeinke/svg-arc-to-cubic-bezier (src/index.js).
//
// The package is CommonJS (`main: cjs/index.js`, babel `add-module-exports`: `module.exports` is
// the function itself), so it is declared with `export =` and imported with a default import.

declare module 'svg-arc-to-cubic-bezier' {
  /** One SVG elliptical arc, in absolute coordinates, as the library expects it. */
  interface ArcToBezierInput {
    /** Start point. */
    px: number;
    py: number;
    /** End point. */
    cx: number;
    cy: number;
    rx: number;
    ry: number;
    /** Degrees. */
    xAxisRotation?: number;
    /** Must be the number 0 or 1: booleans silently break the sweep-direction correction. */
    largeArcFlag?: 0 | 1;
    /** Must be the number 0 or 1 (compared with `=== 0` / `=== 1` inside the library). */
    sweepFlag?: 0 | 1;
  }

  /** One cubic Bézier piece: control points and end point (the start is the previous end). */
  interface CubicPiece {
    x1: number;
    y1: number;
    x2: number;
    y2: number;
    x: number;
    y: number;
  }

  /** Approximates an SVG arc by cubic pieces of at most 90° each; `[]` for rx/ry = 0 or equal end points. */
  function arcToBezier(arc: ArcToBezierInput): CubicPiece[];

  export = arcToBezier;
}
