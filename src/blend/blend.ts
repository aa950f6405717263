// blend(from, to): the whole pipeline from two outlines to a blend document:
// plan (plan-blend.ts) → encode (encode-blend.ts) → the quality guard (quality-guard.ts).

import type { BlendDocumentV1 } from '../format/types.js';
import { buildShape } from '../shape/build-shape.js';
import { paintedDepths } from '../shape/painted-depths.js';
import type { CubicContour, FillRule, Shape } from '../shape/types.js';
import { closeSubpaths } from '../svg/close-subpaths.js';
import { parsePath } from '../svg/parse-path.js';
import { BlendInputError } from '../shape/blend-input-error.js';
import { resolveBlendOptions, type BlendOptions, type ResolvedBlendOptions } from './blend-options.js';
import { canonicalFrame, toCanonical, type CanonicalFrame } from './canonical-frame.js';
import { encodeBlend } from './encode-blend.js';
import { planBlend, withPairs, type BlendPlan } from './plan-blend.js';
import { GUARD_BUDGET, guardBlend, type GuardExtras, type PlannedBlend } from './quality-guard.js';
import { inkPieces, sharedInkShape, sharedLineShape } from './shared-ink.js';
import { sharedOutlineShares } from '../pair/shared-boundary.js';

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
  const inA = inputContours(from, opts, 'from');
  const inB = inputContours(to, opts, 'to');
  // The core works in one canonical frame of both shapes; the document is written back in theirs.
  const frame = canonicalFrame(inA.contours, inB.contours);
  const shapeA = toShape(toCanonical(inA.contours, frame), inA.fillRule, opts);
  const shapeB = toShape(toCanonical(inB.contours, frame), inB.fillRule, opts);
  const once = (o: ResolvedBlendOptions): PlannedBlend => {
    const plan: BlendPlan = planBlend(shapeA, shapeB, o, frame);
    return { plan, doc: encodeBlend(plan) };
  };
  const first = once(opts);
  if (!opts.guard) return first;
  // The caller's anchors say what must correspond: the ink steps, which pin and cut by
  // themselves, are not tried then.
  return guardBlend(first, once, guardBudget, opts.anchors.length > 0 ? {} : inkSteps(shapeA, shapeB, opts, frame, first));
}

/**
 * What the guard's ink-keeping steps need (quality-guard.ts GuardExtras, docs/design.md §6.8),
 * each made only when asked and at most once: the common ink (of filled shapes, or the shared
 * runs of stroked centre lines), the plan with the shared outline pinned, the ends cut into
 * pieces of ink (filled shapes only), and the shares of outline the ends have in common.
 */
function inkSteps(shapeA: Shape, shapeB: Shape, opts: ResolvedBlendOptions, frame: CanonicalFrame, first: PlannedBlend): GuardExtras {
  const once = <T>(f: () => T): (() => T) => {
    let done = false, value: T;
    return () => (done ? value! : ((done = true), (value = f())));
  };
  const fill = opts.paint === 'fill';
  const encoded = (plan: BlendPlan): PlannedBlend => ({ plan, doc: encodeBlend(plan) });
  return {
    sharedInk: once(() => (fill ? sharedInkShape(shapeA, shapeB) : sharedLineShape(first.plan.from, first.plan.to, first.plan.extent))),
    pinned: () => encoded(planBlend(shapeA, shapeB, opts, frame, { sharedRuns: true })),
    pieces: () => {
      const p = fill ? inkPieces(shapeA, shapeB) : null;
      if (!p) return null;
      // Only the shared pieces pair, each with its twin; every own piece vanishes or appears in place.
      const only = Array.from({ length: p.shared }, (_, k) => [k, k] as [number, number]);
      const planned = planBlend(p.a, p.b, opts, frame, { only });
      return encoded(withPairs(planned, planned.pairs.map((q) => ({ ...q, ink: q.a && q.b ? 'shared' as const : q.a ? 'from' as const : 'to' as const }))));
    },
    outlineShares: once(() => sharedOutlineShares(first.plan.from, first.plan.to, first.plan.extent)),
  };
}

/**
 * The contours of an input as a fill paints them (every subpath closed) or as centre lines,
 * checked: path data, or a Shape whose every contour has `closed` and cubic `points`
 * (2 + 6n finite numbers); at most `limits.contours` contours and `limits.segments` cubics.
 * @throws SvgPathError for malformed path data; BlendInputError for anything else
 */
function inputContours(x: unknown, opts: ResolvedBlendOptions, which: 'from' | 'to'): { contours: CubicContour[]; fillRule: FillRule } {
  const fill = opts.paint === 'fill';
  let contours: CubicContour[];
  let fillRule: FillRule = opts.fillRule;
  if (typeof x === 'string') {
    contours = parsePath(x, { closeSubpaths: fill });
  } else {
    if (x === null || typeof x !== 'object' || !Array.isArray((x as Shape).contours)) {
      throw new BlendInputError('not-a-shape', which, `expected SVG path data (a string) or a Shape ({ contours, fillRule }), got ${describe(x)}`);
    }
    const shape = x as Shape;
    if (shape.fillRule !== undefined) {
      if (shape.fillRule !== 'nonzero' && shape.fillRule !== 'evenodd') throw new BlendInputError('not-a-shape', `${which}.fillRule`, `expected "nonzero" or "evenodd", got ${describe(shape.fillRule)}`);
      fillRule = shape.fillRule;
    }
    contours = shape.contours.map((c, k) => {
      const where = `${which}.contours[${k}]`;
      if (c === null || typeof c !== 'object') throw new BlendInputError('not-a-shape', where, `expected a contour { closed, points }, got ${describe(c)}`);
      if (typeof c.closed !== 'boolean') throw new BlendInputError('not-a-shape', `${where}.closed`, `expected true or false, got ${describe(c.closed)}`);
      const p = c.points as unknown;
      if (!Array.isArray(p) && !ArrayBuffer.isView(p)) throw new BlendInputError('not-a-shape', `${where}.points`, `expected an array of numbers, got ${describe(p)}`);
      const n = (p as ArrayLike<unknown>).length;
      if (n < 2 || (n - 2) % 6 !== 0) throw new BlendInputError('not-a-shape', `${where}.points`, `expected 2 + 6n numbers (a start point, then three points per cubic), got ${n}`);
      for (let i = 0; i < n; i++) {
        const v = (p as ArrayLike<unknown>)[i];
        if (typeof v !== 'number' || !Number.isFinite(v)) throw new BlendInputError('not-finite', `${where}.points[${i}]`, `expected a finite number, got ${describe(v)}`);
      }
      return { closed: c.closed, points: Array.from(p as ArrayLike<number>) };
    });
    if (fill && contours.some((c) => !c.closed)) contours = closeSubpaths(contours);
  }
  if (contours.length === 0) throw new BlendInputError('not-a-shape', which, 'has no contour to blend (empty path data?)');
  const { contours: maxContours, segments: maxSegments } = opts.limits;
  if (contours.length > maxContours) {
    throw new BlendInputError('too-large', which, `has ${contours.length} contours, more than the limit of ${maxContours} (option limits.contours raises it)`);
  }
  const segments = contours.reduce((n, c) => n + (c.points.length - 2) / 6, 0);
  if (segments > maxSegments) {
    throw new BlendInputError('too-large', which, `has ${segments} cubic segments, more than the limit of ${maxSegments} (option limits.segments raises it)`);
  }
  return { contours, fillRule };
}

/**
 * The shape blend() works on, from canonical contours: nested (depths as painted) when filled;
 * stroked, every centre line at depth 0 (a stroked circle in a stroked square is no hole).
 */
function toShape(contours: CubicContour[], fillRule: FillRule, opts: ResolvedBlendOptions): Shape {
  const shape = buildShape(contours, fillRule);
  if (opts.paint !== 'fill') return { ...shape, contours: shape.contours.map((c) => ({ ...c, depth: 0, parent: -1 })) };
  return paintedDepths(shape);
}

/** A value for an error message: its type, and the value itself when short. */
function describe(v: unknown): string {
  if (v === null) return 'null';
  if (Array.isArray(v)) return `an array of ${v.length}`;
  if (typeof v === 'object') return 'an object';
  if (typeof v === 'string') return v.length > 40 ? `a string of ${v.length} characters` : JSON.stringify(v);
  return `${typeof v} ${String(v)}`;
}
