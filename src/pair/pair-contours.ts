// Which contour of one shape becomes which of the other: an assignment problem per kind of
// contour (depth and closedness), with the option of vanishing into (or growing from) a point.

import { solveAssignment } from '../correspond/solve-assignment.js';
import { correspondPair, type PairCorrespondence, type PairSearchSettings } from '../correspond/correspond-pair.js';
import type { PreparedContour } from '../prepare/prepare-contour.js';
import type { Bounds } from '../shape/control-bounds.js';
import { collapseWork } from '../work/collapse-work.js';
import type { WorkBreakdown } from '../work/work-breakdown.js';
import type { ForcedPair } from './anchored-pairs.js';
import { vanishingPoint } from './vanishing-point.js';

/** A pair of the blend: both contours with their correspondence, or one and the point it collapses to. */
export interface ContourPairing {
  readonly a?: PreparedContour;
  readonly b?: PreparedContour;
  readonly corr?: PairCorrespondence;
  /** Where a contour without a partner shrinks to (or grows from). */
  point?: readonly [number, number];
  readonly work: WorkBreakdown;
}

/** What pairing needs besides the contours. */
export interface PairingContext {
  readonly settings: PairSearchSettings;
  /** Control boxes of the two whole shapes. */
  readonly boxA: Bounds;
  readonly boxB: Bounds;
  /** Mean bounding-box diagonal of the two shapes (the carry distance's unit). */
  readonly diag: number;
  /** Anchored pairs, keyed by the first shape's contour index. */
  readonly forced: ReadonlyMap<number, ForcedPair>;
}

/**
 * Pairs contours of equal depth and closedness by least total cost (Hungarian method). The cost
 * of a pair is its least work plus the work of carrying it from one place to the other
 * (W_carry = c_s·d·L̄, the distance d between centroids over the mean diagonal times the mean
 * length L̄ in units of the scale: a rigid move has no shape work, but pairing must prefer near
 * partners); a contour left unpaired collapses to (or grows from) a point at the cost of
 * collapsing it. Returned in a deterministic order: by depth, then by the first shape's contour
 * index, then the second's.
 */
export function pairContours(A: readonly PreparedContour[], B: readonly PreparedContour[], ctx: PairingContext): ContourPairing[] {
  const matched: ContourPairing[] = [];
  const vanishing: ContourPairing[] = [];
  const partnerOfA = new Map<number, PreparedContour>();
  const partnerOfB = new Map<number, PreparedContour>();
  // Shallow groups first, so a hole's vanishing point can follow its parent's partner.
  for (const g of groupsByKind(A, B)) {
    const r = assignGroup(g.a, g.b, ctx);
    for (const p of r.matched) {
      partnerOfA.set(p.a!.index, p.b!);
      partnerOfB.set(p.b!.index, p.a!);
    }
    matched.push(...r.matched);
    vanishing.push(...r.unmatched);
  }
  for (const v of vanishing) v.point = vanishingTarget(v, A, B, partnerOfA, partnerOfB, ctx);
  return [...matched, ...vanishing].sort(byDepthThenIndex);
}

/** Contours of both shapes grouped by depth and closedness, groups in key order. */
function groupsByKind(A: readonly PreparedContour[], B: readonly PreparedContour[]) {
  const groups = new Map<string, { a: PreparedContour[]; b: PreparedContour[] }>();
  const group = (c: PreparedContour) => {
    const key = `${c.depth}:${c.closed ? 'c' : 'o'}`;
    return groups.get(key) ?? groups.set(key, { a: [], b: [] }).get(key)!;
  };
  for (const c of A) group(c).a.push(c);
  for (const c of B) group(c).b.push(c);
  return [...groups.entries()].sort((x, y) => (x[0] < y[0] ? -1 : x[0] > y[0] ? 1 : 0)).map(([, g]) => g);
}

/**
 * The least-cost assignment within one group. The (na + nb)² cost matrix: the na × nb block
 * holds pair costs, the diagonal of the na × na block to its right the cost of a's contour i
 * vanishing, the diagonal of the nb × nb block below the cost of b's contour j appearing, and
 * the block in the corner zeros (nothing is paired with nothing).
 */
function assignGroup(ga: readonly PreparedContour[], gb: readonly PreparedContour[], ctx: PairingContext) {
  const { settings: s, forced } = ctx;
  const forcedB = new Set([...forced.values()].map((f) => f.b));
  const na = ga.length;
  const nb = gb.length;
  const n = na + nb;
  const corr: (PairCorrespondence | undefined)[][] = ga.map(() => gb.map(() => undefined));
  const cost: number[][] = Array.from({ length: n }, () => new Array<number>(n).fill(Infinity));
  for (let i = 0; i < na; i++) {
    const f = forced.get(ga[i].index);
    for (let j = 0; j < nb; j++) {
      // An anchored contour pairs only with its anchor's partner.
      if (f ? f.b !== gb[j].index : forcedB.has(gb[j].index)) continue;
      const c = correspondPair(ga[i], gb[j], f ? { ...s, anchors: f.anchors } : s);
      corr[i][j] = c;
      cost[i][j] = c.work.total + carryWork(ga[i], gb[j], s, ctx.diag);
    }
    if (!f) cost[i][nb + i] = collapseWork(ga[i].table, s.work, s.scale).total;
  }
  for (let j = 0; j < nb; j++) {
    if (!forcedB.has(gb[j].index)) cost[na + j][j] = collapseWork(gb[j].table, s.work, s.scale).total;
    for (let i = 0; i < na; i++) cost[na + j][nb + i] = 0;
  }
  const p = solveAssignment(cost);
  const matched: ContourPairing[] = [];
  const unmatched: ContourPairing[] = [];
  for (let i = 0; i < na; i++) {
    if (p[i] < nb) matched.push({ a: ga[i], b: gb[p[i]], corr: corr[i][p[i]], work: corr[i][p[i]]!.work });
    else unmatched.push({ a: ga[i], work: collapseWork(ga[i].table, s.work, s.scale) });
  }
  for (let j = 0; j < nb; j++) {
    if (p[na + j] < nb) unmatched.push({ b: gb[j], work: collapseWork(gb[j].table, s.work, s.scale) });
  }
  return { matched, unmatched };
}

/**
 * Where a contour without a partner vanishes to: its centroid carried along by its parent's
 * pairing, inside the parent's partner and clear of that partner's own holes (a shrinking hole
 * must not sink into another hole); without a paired parent, by the map between the shapes' boxes.
 */
function vanishingTarget(
  v: ContourPairing, A: readonly PreparedContour[], B: readonly PreparedContour[],
  partnerOfA: ReadonlyMap<number, PreparedContour>, partnerOfB: ReadonlyMap<number, PreparedContour>, ctx: PairingContext,
): [number, number] {
  const c = (v.a ?? v.b)!;
  const fromA = v.a !== undefined;
  const own = fromA ? A : B;
  const other = fromA ? B : A;
  const parent = c.parent >= 0 ? own.find((x) => x.index === c.parent) : undefined;
  const partner = parent ? (fromA ? partnerOfA : partnerOfB).get(parent.index) : undefined;
  if (parent && partner) {
    const candidate = mapPoint(c.centroid, parent.bounds, partner.bounds);
    return vanishingPoint(candidate, partner, other.filter((h) => h.parent === partner.index));
  }
  return mapPoint(c.centroid, fromA ? ctx.boxA : ctx.boxB, fromA ? ctx.boxB : ctx.boxA);
}

/** Deterministic order of the pairs: by depth, then the first shape's index, then the second's. */
function byDepthThenIndex(x: ContourPairing, y: ContourPairing): number {
  const cx = (x.a ?? x.b)!;
  const cy = (y.a ?? y.b)!;
  return cx.depth - cy.depth || (x.a?.index ?? Infinity) - (y.a?.index ?? Infinity) || (x.b?.index ?? Infinity) - (y.b?.index ?? Infinity);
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
