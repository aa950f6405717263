// blend(from, to): the whole pipeline from two outlines to a blend document.

import type { BSpline } from '../bspline/bspline.js';
import { type WorkBreakdown, zeroWork } from '../correspond/edge-cost.js';
import { solveAssignment } from '../correspond/solve-assignment.js';
import { encodeSplinePair } from '../format/encode-spline.js';
import { GENERATOR } from '../format/generator.js';
import type { BlendDocumentV1, ContourPairV1, WorkV1 } from '../format/types.js';
import { FORMAT_NAME, FORMAT_VERSION } from '../format/version.js';
import { paintedDepths } from '../shape/painted-depths.js';
import { shapeFromPathData } from '../shape/shape-from-path-data.js';
import { boundsExtent, controlBounds, type Bounds } from '../shape/control-bounds.js';
import type { Shape } from '../shape/types.js';
import { resolveBlendOptions, type BlendOptions, type ResolvedBlendOptions } from './blend-options.js';
import {
  collapsedSpline, collapseWork, correspondPair, equalizePair, type PairCorrespondence, type PairSearchSettings,
} from './blend-contour-pair.js';
import { locatePoint } from './locate-point.js';
import { vanishingPoint } from './vanishing-point.js';
import { prepareContour, type PreparedContour } from './prepare-contour.js';
import { guardBlend } from './quality-guard.js';

/**
 * Blends two outlines: finds the least-work correspondence of every pair of contours and
 * returns the blend document (format "shapeblend", version 1) that the player draws.
 *
 * Steps (Sederberg & Greenwood 1995, with the corrections of algorithm.md):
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
  const opts = resolveBlendOptions(options);
  const shapeA = toShape(from, opts, 'from');
  const shapeB = toShape(to, opts, 'to');
  const doc = blendShapes(shapeA, shapeB, opts);
  return opts.guard ? guardBlend(doc, opts, (o) => blendShapes(shapeA, shapeB, o)) : doc;
}

/** One least-work blend of two parsed shapes with resolved options (no quality guard). */
function blendShapes(shapeA: Shape, shapeB: Shape, opts: ResolvedBlendOptions): BlendDocumentV1 {
  const boxA = shapeBounds(shapeA);
  const boxB = shapeBounds(shapeB);
  const extent = Math.max(boundsExtent(boxA), boundsExtent(boxB));
  const diag = (b: Bounds) => Math.hypot(b.maxX - b.minX, b.maxY - b.minY);
  // The unit of length of the work model: 1/20 of the mean bounding-box diagonal (see
  // WIRE_UNIT_FRACTION).
  const scale = ((diag(boxA) + diag(boxB)) / 2 || 1) * WIRE_UNIT_FRACTION;
  const softLength = opts.softKnots * extent;
  let prepA = shapeA.contours.map((c, i) => prepareContour(c, i, softLength));
  let prepB = shapeB.contours.map((c, i) => prepareContour(c, i, softLength));
  const settings: PairSearchSettings = { work: opts.work, scale, maxRun: opts.maxRun, band: opts.band };
  const decimals = opts.precision ?? defaultPrecision(extent);

  // Anchors: each pins a point of the first shape to a point of the second; their contours
  // must pair, and the anchor points become knots the correspondence passes through.
  const forced = locateAnchors(prepA, prepB, opts);
  if (forced.size > 0) {
    const knotsA = new Map<number, number[]>();
    const knotsB = new Map<number, number[]>();
    for (const [ia, f] of forced) {
      knotsA.set(ia, f.anchors.map((x) => x.a));
      knotsB.set(f.b, f.anchors.map((x) => x.b));
    }
    prepA = shapeA.contours.map((c, i) => (knotsA.has(i) ? prepareContour(c, i, softLength, knotsA.get(i)) : prepA[i]));
    prepB = shapeB.contours.map((c, i) => (knotsB.has(i) ? prepareContour(c, i, softLength, knotsB.get(i)) : prepB[i]));
  }

  const pairs = pairContours(prepA, prepB, settings, boxA, boxB, (diag(boxA) + diag(boxB)) / 2 || 1, forced);
  const contours: ContourPairV1[] = [];
  const total = zeroWork();
  for (const p of pairs) {
    let sa: BSpline;
    let sb: BSpline;
    if (p.a && p.b && p.corr) {
      [sa, sb] = equalizePair(p.a, p.b, p.corr);
    } else if (p.a) {
      sa = p.a.spline;
      sb = collapsedSpline(sa, p.point!);
    } else {
      sb = p.b!.spline;
      sa = collapsedSpline(sb, p.point!);
    }
    const live = [p.a, p.b].filter((x): x is PreparedContour => x !== undefined);
    const range = live.reduce((s, c) => s + c.length, 0) / live.length;
    const [ea, eb] = encodeSplinePair(sa, sb, range, decimals);
    addWork(total, p.work);
    contours.push({
      closed: (p.a ?? p.b)!.closed,
      depth: (p.a ?? p.b)!.depth,
      path: opts.path,
      from: ea,
      to: eb,
      source: { from: p.a ? p.a.index : null, to: p.b ? p.b.index : null },
      work: roundWork(p.work),
    });
  }
  return {
    format: FORMAT_NAME,
    version: FORMAT_VERSION,
    generator: GENERATOR,
    options: {
      ...opts.work,
      softKnots: opts.softKnots,
      maxRun: opts.maxRun,
      band: opts.band,
      path: opts.path,
      precision: decimals,
      anchors: opts.anchors.map((a) => ({ from: [a.from[0], a.from[1]], to: [a.to[0], a.to[1]] })),
      guard: opts.guard,
    },
    fillRule: 'nonzero',
    work: roundWork(total),
    contours,
  };
}

/**
 * The work model's unit of length as a fraction of the mean bounding-box diagonal.
 *
 * W_s grows with length and W_b shrinks with it, so the unit decides which dominates: it plays
 * the part of the wire's thickness (c_b/c_s ∝ r², paper §4). With the whole diagonal as unit
 * (a wire as thick as the shape) bending a short rounded terminal costs hundreds of times more
 * than stretching, and the search scrambles glyphs to keep every small arc's turning; at 1/20
 * (the soft-knot spacing, paper §5: 3–10 % of the width) a span of typical length costs about
 * as much to stretch as to bend, and the paper's coefficients (c_s = c_b = 1, c_k = 4) give
 * natural correspondences on the bundled glyphs and icons. Measured visually on contact sheets;
 * see the issue notes.
 */
const WIRE_UNIT_FRACTION = 1 / 20;

/** A pair of the blend: both contours, or one and the point it collapses to. */
interface PlannedPair {
  a?: PreparedContour;
  b?: PreparedContour;
  corr?: PairCorrespondence;
  point?: readonly [number, number];
  work: WorkBreakdown;
}

/**
 * Pairs contours of equal depth and closedness by least total cost (Hungarian method). The cost
 * of a pair is its least work plus the work of carrying it from one place to the other
 * (W_move = c_s·d·L̄, the distance d between centroids times the mean length L̄, both
 * normalised by the scale: a rigid move has no shape work, but pairing must prefer near
 * partners); a contour left unpaired collapses to (or grows from) a point at the cost of
 * collapsing it.
 */
function pairContours(
  A: readonly PreparedContour[], B: readonly PreparedContour[], s: PairSearchSettings, boxA: Bounds, boxB: Bounds, diag: number,
  forced: ReadonlyMap<number, ForcedPair>,
): PlannedPair[] {
  const forcedB = new Set([...forced.values()].map((f) => f.b));
  const groups = new Map<string, { a: PreparedContour[]; b: PreparedContour[] }>();
  const key = (c: PreparedContour) => `${c.depth}:${c.closed ? 'c' : 'o'}`;
  for (const c of A) (groups.get(key(c)) ?? groups.set(key(c), { a: [], b: [] }).get(key(c))!).a.push(c);
  for (const c of B) (groups.get(key(c)) ?? groups.set(key(c), { a: [], b: [] }).get(key(c))!).b.push(c);
  const planned: PlannedPair[] = [];
  const partnerOfA = new Map<number, PreparedContour>();
  const partnerOfB = new Map<number, PreparedContour>();
  const vanishing: PlannedPair[] = [];
  // Shallow groups first, so a hole's vanishing point can follow its parent's partner.
  const ordered = [...groups.entries()].sort((x, y) => (x[0] < y[0] ? -1 : x[0] > y[0] ? 1 : 0));
  for (const [, g] of ordered) {
    const na = g.a.length;
    const nb = g.b.length;
    const n = na + nb;
    const corr: (PairCorrespondence | undefined)[][] = g.a.map(() => g.b.map(() => undefined));
    const cost: number[][] = Array.from({ length: n }, () => new Array<number>(n).fill(Infinity));
    for (let i = 0; i < na; i++) {
      const f = forced.get(g.a[i].index);
      for (let j = 0; j < nb; j++) {
        // An anchored contour pairs only with its anchor's partner.
        if (f ? f.b !== g.b[j].index : forcedB.has(g.b[j].index)) continue;
        const c = correspondPair(g.a[i], g.b[j], f ? { ...s, anchors: f.anchors } : s);
        corr[i][j] = c;
        cost[i][j] = c.work.total + carryWork(g.a[i], g.b[j], s, diag);
      }
      if (!f) cost[i][nb + i] = collapseWork(g.a[i], s.work, s.scale).total;
    }
    for (let j = 0; j < nb; j++) {
      if (!forcedB.has(g.b[j].index)) cost[na + j][j] = collapseWork(g.b[j], s.work, s.scale).total;
      for (let i = 0; i < na; i++) cost[na + j][nb + i] = 0;
    }
    const p = solveAssignment(cost);
    for (let i = 0; i < na; i++) {
      if (p[i] < nb) {
        const b = g.b[p[i]];
        planned.push({ a: g.a[i], b, corr: corr[i][p[i]], work: corr[i][p[i]]!.work });
        partnerOfA.set(g.a[i].index, b);
        partnerOfB.set(b.index, g.a[i]);
      } else {
        vanishing.push({ a: g.a[i], work: collapseWork(g.a[i], s.work, s.scale) });
      }
    }
    for (let j = 0; j < nb; j++) {
      if (p[na + j] < nb) vanishing.push({ b: g.b[j], work: collapseWork(g.b[j], s.work, s.scale) });
    }
  }
  // Where a contour vanishes to: its centroid carried along by its parent's pairing (a hole
  // shrinks inside the partner of its outline), else by the map between the shapes' boxes.
  const byIndexA = new Map(A.map((c) => [c.index, c]));
  const byIndexB = new Map(B.map((c) => [c.index, c]));
  for (const v of vanishing) {
    const c = (v.a ?? v.b)!;
    const fromA = v.a !== undefined;
    const parent = c.parent >= 0 ? (fromA ? byIndexA : byIndexB).get(c.parent) : undefined;
    const partner = parent ? (fromA ? partnerOfA : partnerOfB).get(parent.index) : undefined;
    const other = fromA ? B : A;
    if (parent && partner) {
      // Inside the parent's partner, clear of that partner's own holes (the shrinking hole must
      // not sink into another hole).
      const candidate = mapPoint(c.centroid, parent.bounds, partner.bounds);
      v.point = vanishingPoint(candidate, partner, other.filter((h) => h.parent === partner.index));
    } else {
      v.point = mapPoint(c.centroid, fromA ? boxA : boxB, fromA ? boxB : boxA);
    }
  }
  const all = [...planned, ...vanishing];
  // Deterministic order: by depth, then by the first shape's index, then the second's.
  all.sort((x, y) => {
    const cx = (x.a ?? x.b)!;
    const cy = (y.a ?? y.b)!;
    return cx.depth - cy.depth || (x.a?.index ?? Infinity) - (y.a?.index ?? Infinity) || (x.b?.index ?? Infinity) - (y.b?.index ?? Infinity);
  });
  return all;
}

/** An anchored pair: contour `b` of the second shape, and the anchors' parameters on both. */
interface ForcedPair {
  readonly b: number;
  readonly anchors: Array<{ a: number; b: number }>;
}

/**
 * Finds each anchor's contour and parameter on both shapes (nearest point) and groups them by
 * contour pair, keyed by the first shape's contour index.
 * @throws RangeError if an anchor joins contours that cannot pair (outline with hole, open with
 *   closed) or one contour with two different partners
 */
function locateAnchors(A: readonly PreparedContour[], B: readonly PreparedContour[], opts: ResolvedBlendOptions): Map<number, ForcedPair> {
  const out = new Map<number, ForcedPair>();
  const partnerOfB = new Map<number, number>();
  opts.anchors.forEach((an, k) => {
    const la = locatePoint(A, an.from[0], an.from[1]);
    const lb = locatePoint(B, an.to[0], an.to[1]);
    const ca = A[la.contour];
    const cb = B[lb.contour];
    if (ca.depth !== cb.depth || ca.closed !== cb.closed) {
      const kind = (c: PreparedContour) => `${c.closed ? 'closed' : 'open'} ${c.depth % 2 ? 'hole' : 'outline'} (depth ${c.depth})`;
      throw new RangeError(`anchors[${k}] joins contour ${la.contour} of "from", a ${kind(ca)}, to contour ${lb.contour} of "to", a ${kind(cb)}: they cannot correspond`);
    }
    const prev = out.get(la.contour);
    if ((prev && prev.b !== lb.contour) || (partnerOfB.has(lb.contour) && partnerOfB.get(lb.contour) !== la.contour)) {
      throw new RangeError(`anchors[${k}] pairs contour ${la.contour} of "from" with contour ${lb.contour} of "to", but another anchor pairs one of them differently`);
    }
    partnerOfB.set(lb.contour, la.contour);
    // On a closed contour the domain's end is its start.
    const seam = (c: PreparedContour, u: number) => (c.closed && u === c.table.u[c.table.u.length - 1] ? c.table.u[0] : u);
    const f = prev ?? { b: lb.contour, anchors: [] };
    f.anchors.push({ a: seam(ca, la.u), b: seam(cb, lb.u) });
    out.set(la.contour, f);
  });
  return out;
}

/** Work of carrying a contour from one place to another (for pairing only). */
function carryWork(a: PreparedContour, b: PreparedContour, s: PairSearchSettings, diag: number): number {
  const d = Math.hypot(a.centroid[0] - b.centroid[0], a.centroid[1] - b.centroid[1]) / diag;
  return s.work.stretch * d * ((a.length + b.length) / 2 / s.scale);
}

/** p mapped by the affine map that takes box `from` onto box `to` (per axis). */
function mapPoint(p: readonly [number, number], from: Bounds, to: Bounds): [number, number] {
  const axis = (x: number, a0: number, a1: number, b0: number, b1: number) =>
    a1 > a0 ? b0 + ((x - a0) / (a1 - a0)) * (b1 - b0) : (b0 + b1) / 2;
  return [axis(p[0], from.minX, from.maxX, to.minX, to.maxX), axis(p[1], from.minY, from.maxY, to.minY, to.maxY)];
}

function toShape(x: string | Shape, opts: ResolvedBlendOptions, which: 'from' | 'to'): Shape {
  const shape = typeof x === 'string' ? shapeFromPathData(x, opts.fillRule) : x;
  if (!shape || !Array.isArray(shape.contours)) throw new TypeError(`blend: "${which}" must be SVG path data or a Shape`);
  if (shape.contours.length === 0) throw new RangeError(`blend: "${which}" has no contour to blend (empty path data?)`);
  return paintedDepths(shape);
}

function shapeBounds(s: Shape): Bounds {
  const all: number[] = [];
  for (const c of s.contours) for (const v of c.points) all.push(v);
  return controlBounds(all);
}

/** Decimal places so that rounding stays under a millionth of the extent. */
export function defaultPrecision(extent: number): number {
  if (!(extent > 0)) return 6;
  return Math.min(12, Math.max(0, Math.ceil(6 - Math.log10(extent))));
}

function addWork(acc: WorkBreakdown, w: WorkBreakdown): void {
  acc.stretch += w.stretch;
  acc.bend += w.bend;
  acc.kink += w.kink;
  acc.travel += w.travel;
  acc.total += w.total;
}

/** Work figures with 6 significant digits (they are reported, never computed with). */
function roundWork(w: WorkBreakdown): WorkV1 {
  const r = (x: number) => (x === 0 ? 0 : Number(x.toPrecision(6)));
  return { stretch: r(w.stretch), bend: r(w.bend), kink: r(w.kink), travel: r(w.travel), total: r(w.total) };
}

