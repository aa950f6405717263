// blend(from, to): the whole pipeline from two outlines to a blend document:
// plan (plan-blend.ts) → encode (encode-blend.ts) → the quality guard (quality-guard.ts).

import type { BlendDocumentV1 } from '../format/types.js';
import { buildShape } from '../shape/build-shape.js';
import { paintedDepths } from '../shape/painted-depths.js';
import type { Shape } from '../shape/types.js';
import { closeSubpaths } from '../svg/close-subpaths.js';
import { shapeFromPathData } from '../svg/shape-from-path-data.js';
import { resolveBlendOptions, type BlendOptions, type ResolvedBlendOptions } from './blend-options.js';
import { encodeBlend } from './encode-blend.js';
import { planBlend, type BlendPlan } from './plan-blend.js';
import { GUARD_BUDGET, guardBlend, type PlannedBlend } from './quality-guard.js';

/**
 * Blends two outlines: finds the least-work correspondence of every pair of contours and
 * returns the blend document (format "shapeblend", version 1) that the player draws.
 *
 * Steps (Sederberg & Greenwood 1995, with the corrections of docs/design.md):
 * 1. parse path data into shapes (outlines, holes and their nesting); orient outlines one way
 *    and holes the other;
 * 2. convert each contour to one cubic B-spline (§3.4) and add soft knots (§5);
 * 3. pair contours of equal depth (outlines with outlines, holes with holes) by least total
 *    cost, an assignment problem whose entries are the least work of each candidate pair plus
 *    the work of moving it, and where a contour may also vanish into (or grow from) a point at
 *    the cost of collapsing it;
 * 4. per pair, the exact least-work search (closed contours: over every start), then knot
 *    insertion by the block rule, so both ends have identical knot structure;
 * 5. encode: knots mapped to a common range, numbers rounded to `precision` decimals;
 * 6. the quality guard (option `guard`, on by default): when sampled frames cross or collapse
 *    while both ends are clean, alternatives are tried (see quality-guard.ts) and the document
 *    records what was tried and the final check.
 *
 * Deterministic: the same input and options give byte-identical JSON.
 *
 * @param from SVG path data (any commands, any number of subpaths) or a parsed Shape
 * @param to the other outline
 * @throws SvgPathError for malformed path data (with the character offset)
 * @throws RangeError for bad options, or a shape without any contour
 */
export function blend(from: string | Shape, to: string | Shape, options: BlendOptions = {}): BlendDocumentV1 {
  return blendWithPlan(from, to, options).doc;
}

/**
 * {@link blend}, returning the plan of the document it kept as well: the prepared contours,
 * the pairing and every pair's correspondence (what the demo's inspector draws).
 * @param guardBudget the quality guard's work budget (tests and tools; see GUARD_BUDGET)
 */
export function blendWithPlan(from: string | Shape, to: string | Shape, options: BlendOptions = {}, guardBudget = GUARD_BUDGET): PlannedBlend {
  const opts = resolveBlendOptions(options);
  const shapeA = toShape(from, opts, 'from');
  const shapeB = toShape(to, opts, 'to');
  const once = (o: ResolvedBlendOptions): PlannedBlend => {
    const plan: BlendPlan = planBlend(shapeA, shapeB, o);
    return { plan, doc: encodeBlend(plan) };
  };
  const first = once(opts);
  return opts.guard ? guardBlend(first, once, guardBudget) : first;
}

/**
 * The input as the shape blend() works on: parsed, every subpath closed when filled (what the
 * renderer paints), depths as painted; stroked, every centre line at depth 0.
 */
function toShape(x: string | Shape, opts: ResolvedBlendOptions, which: 'from' | 'to'): Shape {
  const fill = opts.paint === 'fill';
  let shape = typeof x === 'string' ? shapeFromPathData(x, opts.fillRule, { closeSubpaths: fill }) : x;
  if (!shape || !Array.isArray(shape.contours)) throw new TypeError(`blend: "${which}" must be SVG path data or a Shape`);
  if (shape.contours.length === 0) throw new RangeError(`blend: "${which}" has no contour to blend (empty path data?)`);
  if (fill && shape.contours.some((c) => !c.closed)) shape = buildShape(closeSubpaths(shape.contours), shape.fillRule);
  // Centre lines have no inside: a stroked circle in a stroked square is no hole.
  if (!fill) return { ...shape, contours: shape.contours.map((c) => ({ ...c, depth: 0, parent: -1 })) };
  return paintedDepths(shape);
}
