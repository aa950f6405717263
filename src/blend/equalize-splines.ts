// Knot insertion from a least-work path: two splines with identical knot structure
// (docs/design.md §5.2, the block rule).

import type { BSpline } from '../bspline/bspline.js';
import { insertKnots } from '../bspline/insert-knot.js';
import type { KnotBlock } from './path-to-blocks.js';

/**
 * Inserts knots into both splines so that their knot vectors become
 * [noise, u₁×m₁, u₂×m₂, …, noise] and [noise, v₁×m₁, …, noise] for the given blocks.
 *
 * For every value, the copies required are Σ m over the blocks with that value; the spline
 * already holds some (the clamped ends count 3, their fourth copy being the noise knot), and the
 * difference is inserted by Boehm's rule, so each curve is exactly unchanged.
 *
 * @returns the two equalised splines (equal numbers of knots and control points)
 * @throws Error if the result does not have the block structure (a broken invariant: a bug)
 */
export function equalizeSplines(a: BSpline, b: BSpline, blocks: readonly KnotBlock[]): [BSpline, BSpline] {
  const ea = insertForBlocks(a, blocks.map((x) => x.u), blocks);
  const eb = insertForBlocks(b, blocks.map((x) => x.v), blocks);
  if (ea.knots.length !== eb.knots.length || ea.points.length !== eb.points.length) {
    throw new Error(`equalizeSplines: knot counts differ (${ea.knots.length} vs ${eb.knots.length})`);
  }
  return [ea, eb];
}

function insertForBlocks(s: BSpline, values: readonly number[], blocks: readonly KnotBlock[]): BSpline {
  const required = new Map<number, number>();
  values.forEach((v, i) => required.set(v, (required.get(v) ?? 0) + blocks[i].m));
  const present = new Map<number, number>();
  const K = s.knots;
  for (let i = 1; i < K.length - 1; i++) present.set(K[i], (present.get(K[i]) ?? 0) + 1);
  const inserts: number[] = [];
  for (const [v, need] of required) {
    const have = present.get(v) ?? 0;
    if (have > need) throw new Error(`equalizeSplines: knot ${v} has ${have} copies but the path needs only ${need}`);
    for (let c = have; c < need; c++) inserts.push(v);
  }
  for (const [v] of present) {
    if (!required.has(v)) throw new Error(`equalizeSplines: knot ${v} is not on the path`);
  }
  const out = insertKnots(s, inserts);
  // The interior of the knot vector must now be the blocks expanded, in order.
  let k = 1;
  for (let i = 0; i < values.length; i++) {
    for (let c = 0; c < blocks[i].m; c++, k++) {
      if (out.knots[k] !== values[i]) throw new Error(`equalizeSplines: knot ${k} is ${out.knots[k]}, expected ${values[i]}`);
    }
  }
  if (k !== out.knots.length - 1) throw new Error('equalizeSplines: knot vector longer than its blocks');
  return out;
}
