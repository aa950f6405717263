// blend(from, to): the whole pipeline from two outlines to a blend document:
// plan (plan-blend.ts) → encode (encode-blend.ts) → the quality guard (quality-guard.ts).

import type { BlendDocumentV1, ContourPairV1 } from '../format/types.js';
import { buildShape } from '../shape/build-shape.js';
import { paintedDepths } from '../shape/painted-depths.js';
import type { CubicContour, FillRule, Shape } from '../shape/types.js';
import { closeSubpaths } from '../svg/close-subpaths.js';
import { parsePath } from '../svg/parse-path.js';
import { DEFAULT_DOCUMENT_LIMITS, documentNumbers } from '../format/check-size.js';
import { BlendInputError } from '../shape/blend-input-error.js';
import { PARSE_SLACK, readError, resolveBlendOptions, type BlendOptions, type ResolvedBlendOptions } from './blend-options.js';
import { SvgPathError } from '../svg/svg-path-error.js';
import { canonicalFrame, fromCanonical, toCanonical, type CanonicalFrame } from './canonical-frame.js';
import type { CentreLines } from '../analyze/centre-lines.js';
import { encodeBlend, encodePairs } from './encode-blend.js';
import { planBlend, withPairs, type BlendPlan } from './plan-blend.js';
import { endsNearlyAlike, GUARD_BUDGET, guardBlend, type GuardExtras, type PlannedBlend } from './quality-guard.js';
import { inkPieces, openLine, sharedInkShape, sharedLineShape } from './shared-ink.js';
import { linePieces, sharedOutlineShares } from '../pair/shared-boundary.js';
import { bandBlend, bandInputs, wantsBands } from './band-blend.js';
import { partedByNearest, partedLines, type PartedShape } from '../pair/part-lines.js';
import { pairingCost } from '../pair/pair-contours.js';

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
 * A document the decoder would refuse (DEFAULT_DOCUMENT_LIMITS: inputs near blend()'s own
 * limits can make one) is refused when it is made, by the same count, rather than written.
 * @throws BlendInputError 'too-large'
 */
function withinDocumentLimits(b: PlannedBlend): PlannedBlend {
  refuseOversized(b.doc);
  return b;
}

/** @throws BlendInputError 'too-large' for a document over the decoder's default limits */
export function refuseOversized(doc: BlendDocumentV1): void {
  const numbers = documentNumbers(doc);
  if (doc.contours.length > DEFAULT_DOCUMENT_LIMITS.contours || numbers > DEFAULT_DOCUMENT_LIMITS.numbers) {
    throw new BlendInputError('too-large', 'document', `the blend would hold ${doc.contours.length} contours and ${numbers} knots and coordinates, more than a document may (${DEFAULT_DOCUMENT_LIMITS.contours} and ${DEFAULT_DOCUMENT_LIMITS.numbers}, so that a frame draws in well under 100 ms): simplify the inputs, or raise options.lean`);
  }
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
  const wholeA = toShape(toCanonical(inA.contours, frame), inA.fillRule, opts);
  const wholeB = toShape(toCanonical(inB.contours, frame), inB.fillRule, opts);
  const leastWork = planBlend(wholeA, wholeB, opts, frame);
  // Stroked lines where one drawing has lines the other does not: the least-work pairing of
  // lines parted at their corners, where it costs less (part-lines.ts). The guard then blends
  // the parted drawings, and its alternatives plan them again.
  const parting = opts.paint === 'stroke' && opts.anchors.length === 0 ? partedPlan(leastWork, wholeA, wholeB, opts, frame) : null;
  const [shapeA, shapeB] = parting ? [parting.a.shape, parting.b.shape] : [wholeA, wholeB];
  const once = (o: ResolvedBlendOptions): PlannedBlend => {
    const plan: BlendPlan = planBlend(shapeA, shapeB, o, frame);
    return { plan, doc: encodeBlend(plan) };
  };
  const firstPlan = parting ? parting.plan : leastWork;
  const first: PlannedBlend = { plan: firstPlan, doc: encodeBlend(firstPlan) };
  // The caller's anchors say what must correspond: the ink steps, which pin and cut by
  // themselves, are not tried then.
  const extras = opts.anchors.length > 0 ? {} : inkSteps(shapeA, shapeB, opts, frame, first);
  let kept = opts.guard ? guardBlend(first, once, guardBudget, extras) : first;
  // A part of a parted line names the input line it is part of (a piece of the guard's ink
  // decomposition keeps its own numbering, as it says with `ink`).
  if (parting) kept = { ...kept, doc: { ...kept.doc, contours: kept.doc.contours.map((c) => (c.ink ? c : { ...c, source: { from: originOf(parting.a, c.source.from), to: originOf(parting.b, c.source.to) } })) } };
  // Line icons whose filled blend lets the weight drift or crosses: their centre lines, as one
  // stroke document at the bands' width (band-blend.ts), where both ends are such bands.
  let nearlyAlike: boolean | undefined;
  const alike = () => (nearlyAlike ??= endsNearlyAlike(first, extras));
  if (opts.guard && opts.centreLines && opts.paint === 'fill' && opts.anchors.length === 0 && wantsBands(kept.doc, alike)) {
    // Read in the canonical frame (the tolerances mean the same at any scale or offset), then
    // written back in the inputs' coordinates.
    const canonical = bandInputs(toCanonical(inA.contours, frame), inA.fillRule, toCanonical(inB.contours, frame), inB.fillRule);
    const back = (c: CentreLines): CentreLines => ({ ...c, width: c.width / frame.scale, lines: c.lines.map((l) => ({ closed: l.closed, points: fromCanonical(l.points, frame) })) });
    const lines = canonical ? { a: back(canonical.a), b: back(canonical.b) } : null;
    // The stroke blend's guard has half the budget (the filled guard had its whole one).
    if (lines) kept = bandBlend(kept, lines, (a, b, o, budget = guardBudget / 2) => blendWithPlan(a, b, { ...options, ...o }, budget), alike(),
      { a: inA.contours, b: inB.contours, fillRule: inA.fillRule });
  }
  // The box the inputs are drawn in, for players and exports (it changes no frame).
  const framed = opts.viewBox ? { ...kept, doc: { ...kept.doc, viewBox: [...opts.viewBox] as [number, number, number, number] } } : kept;
  return withinDocumentLimits(framed);
}

/**
 * The plan of stroked drawings with lines parted at corners (partedLines), when it costs less
 * than `plan` (pairingCost): where `plan` leaves lines of one drawing without a partner, the
 * other's lines are parted into that many more. Null when no parting costs less.
 */
function partedPlan(plan: BlendPlan, a: Shape, b: Shape, opts: ResolvedBlendOptions, frame: CanonicalFrame): { plan: BlendPlan; a: PartedShape; b: PartedShape } | null {
  const lonelyA = plan.pairs.filter((p) => p.a && !p.b).length;
  const lonelyB = plan.pairs.filter((p) => !p.a && p.b).length;
  // Bounded: at most MAX_PARTINGS plans, and only for drawings of icon size (a plan of two
  // drawings of hundreds of lines each is no small price to pay eight times).
  if (a.contours.length > PARTING_LINES || b.contours.length > PARTING_LINES || lonelyA + lonelyB > PARTING_LINES / 4) return null;
  const whole = (s: Shape): PartedShape => ({ shape: s, origin: s.contours.map((_, i) => i) });
  let best: { plan: BlendPlan; a: PartedShape; b: PartedShape } | null = null;
  let cost = pairingCost(plan.pairs, plan.pairing);
  const offer = (x: PartedShape, y: PartedShape) => {
    const p = planBlend(x.shape, y.shape, opts, frame);
    const c = pairingCost(p.pairs, p.pairing);
    if (c < cost) [best, cost] = [{ plan: p, a: x, b: y }, c];
  };
  if (lonelyB > 0) for (const s of partedLines(a, lonelyB)) offer(s, whole(b));
  if (lonelyA > 0) for (const s of partedLines(b, lonelyA)) offer(whole(a), s);
  // One line more: a closed line may also part where the other drawing's line nearest to it
  // changes (a play triangle over two pause bars splits down the middle).
  if (lonelyB === 1) for (const s of partedByNearest(a, b)) offer(s, whole(b));
  if (lonelyA === 1) for (const s of partedByNearest(b, a)) offer(whole(a), s);
  return best;
}

/** Lines parted at corners are tried only where each drawing has at most this many lines. */
const PARTING_LINES = 16;

/** The input line a contour of a parted shape is (part of), or null for none. */
const originOf = (p: PartedShape, k: number | null): number | null => (k === null ? null : p.origin[k]);

/**
 * A whole shape that vanishes (side 'from') or appears (side 'to') in place, as the contour
 * pairs of a document: every contour collapsed to one point, `centre` (in the shape's
 * coordinates), over the same part of the timeline (options.vanishSpan). With the linear vertex
 * path every frame is then the shape scaled about that point, so it stays as clean as the shape
 * is. A surplus letter of a text blend (src/text/blend-text.ts) is one.
 * @returns the pairs, encoded as blend() encodes its own, and the decimals they keep
 * @throws BlendInputError or RangeError as blend() does for the shape and the options
 */
export function vanishInPlace(shape: Shape, side: 'from' | 'to', centre: readonly [number, number], options: BlendOptions = {}): { contours: ContourPairV1[]; decimals: number } {
  const opts = resolveBlendOptions({ ...options, guard: false, anchors: [], path: 'linear' });
  const input = inputContours(shape, opts, side);
  const frame = canonicalFrame(input.contours, input.contours);
  const s = toShape(toCanonical(input.contours, frame), input.fillRule, opts);
  const plan = planBlend(s, s, opts, frame, { only: [] });
  const point: [number, number] = [(centre[0] - frame.offset[0]) * frame.scale, (centre[1] - frame.offset[1]) * frame.scale];
  const pairs = plan.pairs.filter((p) => (side === 'from' ? p.a && !p.b : p.b && !p.a)).map((p) => ({ ...p, point, keep: undefined }));
  return { contours: encodePairs(plan, pairs), decimals: plan.decimals };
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
      const p = fill ? inkPieces(shapeA, shapeB) : strokePieces(first.plan.from, first.plan.to, first.plan.extent);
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
 * Stroked centre lines cut into pieces (linePieces: the runs both draw, and each one's own), as
 * the shapes the pieces step blends: the shared runs first, in the same order in both, each an
 * open line of straight segments through its samples (knot removal thins them out, §5.6).
 */
function strokePieces(A: Parameters<typeof linePieces>[0], B: Parameters<typeof linePieces>[1], extent: number): { a: Shape; b: Shape; shared: number } | null {
  const p = linePieces(A, B, extent);
  if (!p) return null;
  const shape = (runs: ReadonlyArray<ReadonlyArray<readonly [number, number]>>): Shape => ({ fillRule: 'nonzero', contours: runs.map(openLine) });
  return { a: shape([...p.shared, ...p.ownA]), b: shape([...p.shared, ...p.ownB]), shared: p.shared.length };
}

/**
 * The contours of an input as a fill paints them (every subpath closed) or as centre lines,
 * checked: path data, or a Shape whose every contour has `closed` and cubic `points`
 * (2 + 6n finite numbers); at most `limits.contours` contours and `limits.segments` cubics.
 * Counts come before the work they bound: path data stops being parsed at PARSE_SLACK times a
 * limit, a Shape's contours and numbers are counted before any is read. The caller's objects are
 * read once, into copies; a getter or Proxy trap that throws is a 'not-a-shape' error naming the
 * field being read (the thrown value its cause).
 * @throws SvgPathError for malformed path data; BlendInputError for anything else
 */
function inputContours(x: unknown, opts: ResolvedBlendOptions, which: 'from' | 'to'): { contours: CubicContour[]; fillRule: FillRule } {
  const fill = opts.paint === 'fill';
  const { contours: maxContours, segments: maxSegments } = opts.limits;
  let contours: CubicContour[];
  let fillRule: FillRule = opts.fillRule;
  if (typeof x === 'string') {
    contours = parsePathWithin(x, fill, opts, which);
  } else {
    const read = shapeContours(x, opts, which);
    contours = read.contours;
    fillRule = read.fillRule ?? fillRule;
    if (fill && contours.some((c) => !c.closed)) contours = closeSubpaths(contours);
  }
  if (contours.length === 0) throw new BlendInputError('not-a-shape', which, 'has no contour to blend (empty path data?)');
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
 * Path data parsed until it has PARSE_SLACK times the contour or segment limit (counted as
 * written): past that it cannot fit, and the rest is not read.
 */
function parsePathWithin(d: string, fill: boolean, opts: ResolvedBlendOptions, which: 'from' | 'to'): CubicContour[] {
  const { contours: maxContours, segments: maxSegments } = opts.limits;
  try {
    return parsePath(d, { closeSubpaths: fill, limits: { subpaths: PARSE_SLACK * maxContours, segments: PARSE_SLACK * maxSegments } });
  } catch (e) {
    if (!(e instanceof SvgPathError) || e.code !== 'too-large') throw e;
    const [what, limit, option] = e.limit === 'subpaths' ? ['contours', maxContours, 'contours'] : ['cubic segments', maxSegments, 'segments'];
    throw new BlendInputError('too-large', which, `has more than ${PARSE_SLACK * limit} ${what} (parsing stopped at offset ${e.offset}), more than the limit of ${limit} (option limits.${option} raises it)`, { cause: e });
  }
}

/**
 * A Shape's contours, read once into copies and checked as they are read: the number of
 * contours before any contour, each contour's number of coordinates before any coordinate.
 */
function shapeContours(x: unknown, opts: ResolvedBlendOptions, which: 'from' | 'to'): { contours: CubicContour[]; fillRule: FillRule | undefined } {
  const { contours: maxContours, segments: maxSegments } = opts.limits;
  // The field being read, for the error of a getter or trap that throws.
  let where: string = which;
  try {
    const list = x !== null && typeof x === 'object' ? (where = `${which}.contours`, (x as Shape).contours as unknown) : undefined;
    where = which;
    if (list === undefined || !Array.isArray(list)) {
      throw new BlendInputError('not-a-shape', which, `expected SVG path data (a string) or a Shape ({ contours, fillRule }), got ${describe(x)}`);
    }
    where = `${which}.fillRule`;
    const fillRule = (x as Shape).fillRule as unknown;
    if (fillRule !== undefined && fillRule !== 'nonzero' && fillRule !== 'evenodd') throw new BlendInputError('not-a-shape', where, `expected "nonzero" or "evenodd", got ${describe(fillRule)}`);
    where = `${which}.contours.length`;
    const k: unknown = list.length;
    if (typeof k !== 'number' || !Number.isInteger(k) || k < 0) throw new BlendInputError('not-a-shape', where, `expected an array's length, got ${describe(k)}`);
    if (k > maxContours) throw new BlendInputError('too-large', which, `has ${k} contours, more than the limit of ${maxContours} (option limits.contours raises it)`);
    const contours: CubicContour[] = [];
    let segments = 0;
    for (let i = 0; i < k; i++) {
      const at = `${which}.contours[${i}]`;
      where = at;
      const c = list[i] as unknown;
      if (c === null || typeof c !== 'object') throw new BlendInputError('not-a-shape', at, `expected a contour { closed, points }, got ${describe(c)}`);
      where = `${at}.closed`;
      const closed = (c as CubicContour).closed as unknown;
      if (typeof closed !== 'boolean') throw new BlendInputError('not-a-shape', where, `expected true or false, got ${describe(closed)}`);
      where = `${at}.points`;
      const p = (c as CubicContour).points as unknown;
      if (!Array.isArray(p) && !ArrayBuffer.isView(p)) throw new BlendInputError('not-a-shape', where, `expected an array of numbers, got ${describe(p)}`);
      where = `${at}.points.length`;
      const n: unknown = (p as ArrayLike<unknown>).length;
      if (typeof n !== 'number' || n < 2 || (n - 2) % 6 !== 0) throw new BlendInputError('not-a-shape', `${at}.points`, `expected 2 + 6n numbers (a start point, then three points per cubic), got ${typeof n === 'number' ? n : describe(n)}`);
      segments += (n - 2) / 6;
      if (segments > maxSegments) throw new BlendInputError('too-large', which, `has more than ${maxSegments} cubic segments (${segments} in its first ${i + 1} contours), more than the limit of ${maxSegments} (option limits.segments raises it)`);
      const points = new Array<number>(n);
      for (let j = 0; j < n; j++) {
        where = `${at}.points[${j}]`;
        const v = (p as ArrayLike<unknown>)[j];
        if (typeof v !== 'number' || !Number.isFinite(v)) throw new BlendInputError('not-finite', where, `expected a finite number, got ${describe(v)}`);
        points[j] = v;
      }
      contours.push({ closed, points });
    }
    return { contours, fillRule };
  } catch (e) {
    if (e instanceof BlendInputError) throw e;
    throw readError(where, e, 'not-a-shape');
  }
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

/** A value for an error message: its type, and the value itself when short (an array's length is read: a trap that throws is caught by the caller). */
function describe(v: unknown): string {
  if (v === null) return 'null';
  if (Array.isArray(v)) return `an array of ${String(v.length)}`;
  if (typeof v === 'function') return 'a function';
  if (typeof v === 'object') return 'an object';
  if (typeof v === 'string') return v.length > 40 ? `a string of ${v.length} characters` : JSON.stringify(v);
  return `${typeof v} ${String(v)}`;
}
