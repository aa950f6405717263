// Which contours of a shape the renderer leaves unpainted: its holes, as blend() treats them.

import type { Shape } from './types.js';

/**
 * The shape with each contour's depth counted so that exactly the holes have odd depth.
 *
 * Under 'evenodd' nesting alone decides (buildShape's depth). Under 'nonzero' what matters is
 * the winding number just inside each contour, W_in(i) = W_in(parent) + sign(area_i) (0 outside
 * everything): the region inside i is painted iff W_in(i) ≠ 0. A contour's depth is its
 * parent's, plus one when painting changes across it (painted parent, unpainted inside: a hole;
 * unpainted parent, painted inside: an island), unchanged when it does not (a filled square
 * inside a filled square, winding the same way, is painted over and is no hole). Outermost and
 * open contours keep depth 0 / their depth.
 *
 * @returns `shape` itself when nothing changes, else a copy with new depths (parents unchanged)
 */
export function paintedDepths(shape: Shape): Shape {
  if (shape.fillRule !== 'nonzero') return shape;
  const n = shape.contours.length;
  const depth = new Array<number>(n).fill(-1);
  const windIn = new Array<number>(n).fill(0);
  const visit = (i: number): number => {
    if (depth[i] >= 0) return depth[i];
    const c = shape.contours[i];
    const own = c.closed ? Math.sign(c.area) : 0;
    if (c.parent < 0) {
      windIn[i] = own;
      return (depth[i] = c.closed ? 0 : c.depth);
    }
    const d = visit(c.parent);
    windIn[i] = windIn[c.parent] + own;
    return (depth[i] = d + ((windIn[i] !== 0) !== (windIn[c.parent] !== 0) ? 1 : 0));
  };
  const contours = shape.contours.map((c, i) => ({ ...c, depth: visit(i) }));
  return contours.every((c, i) => c.depth === shape.contours[i].depth) ? shape : { ...shape, contours };
}
