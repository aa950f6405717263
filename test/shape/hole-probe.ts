// Test-only: find a point inside a hole of a shape but outside the hole's own children.
import { containsPoint } from '../../src/shape/contains-point.js';
import { controlBounds } from '../../src/shape/control-bounds.js';
import { flattenContour } from '../../src/shape/flatten-contour.js';
import type { Shape } from '../../src/shape/types.js';

/**
 * A point strictly inside contour `i` and outside every contour nested in it, found by scanning
 * a 64 × 64 grid over its bounding box (offset by an irrational-looking fraction to avoid hitting
 * vertices) and taking the cell farthest (in grid steps, by breadth-first search) from any cell
 * outside that region.
 */
export function pointInsideHole(shape: Shape, i: number): [number, number] {
  const c = shape.contours[i];
  const b = controlBounds(c.points);
  const tol = 1e-4 * Math.max(b.maxX - b.minX, b.maxY - b.minY);
  const outline = flattenContour(c, tol);
  const children = shape.contours.filter((x) => x.parent === i).map((x) => flattenContour(x, tol));
  const N = 64;
  const at = (gx: number, gy: number): [number, number] => [
    b.minX + ((gx + 0.6234567) / N) * (b.maxX - b.minX),
    b.minY + ((gy + 0.7345671) / N) * (b.maxY - b.minY),
  ];
  const dist = new Array<number>(N * N).fill(-1);
  const queue: number[] = [];
  for (let gy = 0; gy < N; gy++) {
    for (let gx = 0; gx < N; gx++) {
      const [x, y] = at(gx, gy);
      const inside = containsPoint(outline, x, y) && !children.some((ch) => containsPoint(ch, x, y));
      const edge = gx === 0 || gy === 0 || gx === N - 1 || gy === N - 1;
      if (!inside || edge) {
        dist[gy * N + gx] = inside ? 1 : 0;
        queue.push(gy * N + gx);
      }
    }
  }
  for (let q = 0; q < queue.length; q++) {
    const k = queue[q], kx = k % N, ky = (k - kx) / N;
    for (const [dx, dy] of [[1, 0], [-1, 0], [0, 1], [0, -1]]) {
      const nx = kx + dx, ny = ky + dy;
      if (nx < 0 || ny < 0 || nx >= N || ny >= N || dist[ny * N + nx] >= 0) continue;
      dist[ny * N + nx] = dist[k] + 1;
      queue.push(ny * N + nx);
    }
  }
  let best = 0, bestCell = -1;
  for (let k = 0; k < N * N; k++) {
    if (dist[k] > best) {
      const [x, y] = at(k % N, (k - (k % N)) / N);
      if (containsPoint(outline, x, y)) { best = dist[k]; bestCell = k; }
    }
  }
  if (bestCell < 0) throw new Error(`no grid point inside contour ${i}`);
  return at(bestCell % N, (bestCell - (bestCell % N)) / N);
}
