// The one surface the player draws on.

/**
 * Anything with these methods: a CanvasRenderingContext2D and a Path2D satisfy it as they are;
 * `pathAt` uses an SVG path-data writer. Coordinates are the document's user units.
 */
export interface PathSink {
  moveTo(x: number, y: number): void;
  bezierCurveTo(c1x: number, c1y: number, c2x: number, c2y: number, x: number, y: number): void;
  closePath(): void;
}
