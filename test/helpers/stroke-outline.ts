// The filled outline of stroked lines, drawn by Clipper's offsetting (clipper-lib): what an icon
// set ships when it outlines its strokes. An oracle for reading centre lines back.
import ClipperLib from 'clipper-lib';
import type { InkStroke } from '../../src/analyze/ink-raster.js';
import type { CubicContour } from '../../src/shape/types.js';
import { parsePath } from '../../src/svg/parse-path.js';

/**
 * The outline of polylines stroked at `width` with `style`'s caps and joins (miter limit 4, as
 * SVG's default), as filled contours; coordinates are kept to a thousandth of a unit.
 */
export function outlineOfStroke(lines: readonly (readonly (readonly [number, number])[])[], width: number, style: InkStroke): CubicContour[] {
  const S = 1000;
  const end = style.cap === 'butt' ? ClipperLib.EndType.etOpenButt : style.cap === 'round' ? ClipperLib.EndType.etOpenRound : ClipperLib.EndType.etOpenSquare;
  const join = style.join === 'miter' ? ClipperLib.JoinType.jtMiter : ClipperLib.JoinType.jtRound;
  // Round joins and caps to within a 400th of the width (a 60-wide line: 0.15).
  const off = new ClipperLib.ClipperOffset(4, (width / 400) * S);
  off.AddPaths(lines.map((l) => l.map(([x, y]) => ({ X: Math.round(x * S), Y: Math.round(y * S) }))), join, end);
  const out: ClipperLib.Paths = [];
  off.Execute(out, (width / 2) * S);
  return out.map((path) => parsePath(`M${path.map((q) => `${q.X / S} ${q.Y / S}`).join('L')}Z`, { closeSubpaths: true })[0]);
}
