// The blend of one contour at time t: knots always linearly, control points linearly (the
// paper's path) or along another vertex path.

import type { PreparedPair } from './prepare.js';
import type { VertexPathFn } from './vertex-path.js';

/**
 * Writes the knots and control points of contour `q` at t ∈ [0, 1] into `q.k` and `q.p`:
 * k(t) = (1 − t)·k⁰ + t·k¹; P(t) the same, or by `path` for 0 < t < 1. At t = 0 and t = 1 this
 * is the stored end exactly (1·x + 0·y = x in floating point).
 */
export function evaluate(q: PreparedPair, t: number, path?: VertexPathFn): void {
  const { c, k, p } = q;
  lerp(k, c.from.knots, c.to.knots, t);
  if (path && t > 0 && t < 1) path(p, c.from.points, c.to.points, t, c.closed);
  else lerp(p, c.from.points, c.to.points, t);
}

function lerp(out: Float64Array, a: readonly number[], b: readonly number[], t: number): void {
  for (let i = 0; i < out.length; i++) out[i] = (1 - t) * a[i] + t * b[i];
}
