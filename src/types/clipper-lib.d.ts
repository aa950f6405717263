// Local type declaration for the part of clipper-lib 6.4.2 (Angus Johnson's Clipper, ported to
// JavaScript) that src/blend/shared-ink.ts uses: offsetting closed polygons and intersecting them
// under the nonzero rule, on integer coordinates (and that test/analyze/centre-lines.test.ts uses to
// outline stroked lines). The package ships no declarations.
// Reference: clipper-lib 6.4.2, clipper.js (ClipperOffset, Clipper.Execute).

declare module 'clipper-lib' {
  namespace ClipperLib {
    interface IntPoint { X: number; Y: number }
    type Path = IntPoint[];
    type Paths = Path[];
    const JoinType: { jtSquare: number; jtRound: number; jtMiter: number };
    const EndType: { etClosedPolygon: number; etClosedLine: number; etOpenButt: number; etOpenSquare: number; etOpenRound: number };
    const ClipType: { ctIntersection: number; ctUnion: number; ctDifference: number };
    const PolyType: { ptSubject: number; ptClip: number };
    const PolyFillType: { pftEvenOdd: number; pftNonZero: number };
    class ClipperOffset {
      constructor(miterLimit?: number, arcTolerance?: number);
      AddPaths(paths: Paths, joinType: number, endType: number): void;
      Execute(solution: Paths, delta: number): void;
    }
    class Clipper {
      constructor();
      AddPaths(paths: Paths, polyType: number, closed: boolean): boolean;
      Execute(clipType: number, solution: Paths, subjFillType: number, clipFillType: number): boolean;
      static Orientation(path: Path): boolean;
    }
  }
  export = ClipperLib;
}
