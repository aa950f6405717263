// Which contour of one shape becomes which of the other: an assignment problem per kind of
// contour (depth and closedness), with the option of vanishing into (or growing from) a point.

import { solveAssignment } from '../correspond/solve-assignment.js';
import { correspondPair, type PairCorrespondence, type PairSearchSettings } from '../correspond/correspond-pair.js';
import { normalizedKnotPositions, prepareContour, reverseContour, type PreparedContour } from '../prepare/prepare-contour.js';
import { buildSpanTable } from '../bspline/build-span-table.js';
import { rotateClosedSpline } from '../bspline/rotate-closed-spline.js';
import { splineToCubics } from '../bspline/spline-to-cubics.js';
import type { Bounds } from '../shape/control-bounds.js';
import { flattenContour } from '../shape/flatten-contour.js';
import { collapseWork } from '../work/collapse-work.js';
import type { WorkBreakdown } from '../work/work-breakdown.js';
import type { ForcedPair } from './anchored-pairs.js';
import { nearestPoint } from './grid-search.js';
import { bandAxis } from './band-axis.js';
import { inPlacePoint } from './in-place-point.js';
import { vanishingPoint } from './vanishing-point.js';

/** A pair of the blend: both contours with their correspondence, or one and the point it collapses to. */
export interface ContourPairing {
  readonly a?: PreparedContour;
  readonly b?: PreparedContour;
  readonly corr?: PairCorrespondence;
  /** Where a contour without a partner shrinks to (or grows from). */
  point?: readonly [number, number];
  /**
   * For a straight band without a partner (bandAxis), the unit direction across it: it collapses
   * onto the line through `point` along this direction, keeping its width, instead of to the point.
   */
  keep?: readonly [number, number];
  readonly work: WorkBreakdown;
  /** A piece of the guard's ink decomposition (its indices number those pieces, not the inputs' contours). */
  readonly ink?: 'shared' | 'from' | 'to';
}

/** What pairing needs besides the contours. */
export interface PairingContext {
  readonly settings: PairSearchSettings;
  /** Mean bounding-box diagonal of the two shapes (the carry distance's unit). */
  readonly diag: number;
  /** Anchored pairs, keyed by the first shape's contour index. */
  readonly forced: ReadonlyMap<number, ForcedPair>;
  /**
   * Correspondences already searched, keyed "a:b" by contour indices: pairing again under other
   * constraints (the guard's next-best pairings) reuses them instead of searching again.
   */
  readonly searched?: Map<string, PairCorrespondence>;
  /**
   * Collapse points already found (see `rootPoint`), keyed by the subtree's root and its parent's
   * partner: like `searched`, valid for the one pair of shapes the context belongs to, so that
   * pairing again does not repeat the grid searches.
   */
  readonly collapsePoints?: Map<string, [number, number]>;
  /**
   * 'stroke': the contours are centre lines, with no inside to grow in; a line with no partner
   * grows from (or shrinks to) the nearest point of the other shape's lines. ['fill']
   */
  readonly paint?: 'fill' | 'stroke';
}

/** A restriction of the pairing, for the next-best pairings. */
export interface PairingConstraint {
  /** Contour pairs [index in the first shape, index in the second] that may not pair. */
  readonly forbid?: ReadonlyArray<readonly [number, number]>;
  /** Pair as many contours as the kinds allow: vanishing and appearing only for the surplus. */
  readonly pairAll?: boolean;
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
export function pairContours(
  A: readonly PreparedContour[], B: readonly PreparedContour[], ctx: PairingContext, constraint: PairingConstraint = {},
): ContourPairing[] {
  const matched: ContourPairing[] = [];
  const vanishing: ContourPairing[] = [];
  const partnerOfA = new Map<number, PreparedContour>();
  const partnerOfB = new Map<number, PreparedContour>();
  // Shallow groups first, so a hole's vanishing point can follow its parent's partner.
  for (const g of groupsByKind(A, B, ctx.paint === 'stroke')) {
    const r = assignGroup(g.a, g.b, ctx, constraint);
    for (const p of r.matched) {
      partnerOfA.set(p.a!.index, p.b!);
      partnerOfB.set(p.b!.index, p.a!);
    }
    matched.push(...r.matched);
    vanishing.push(...r.unmatched);
  }
  placeVanishing(vanishing, { A, B, partnerOfA, partnerOfB, ctx });
  return [...matched, ...vanishing].sort(byDepthThenIndex);
}

/**
 * Contours of both shapes grouped by depth and closedness, groups in key order. Stroked centre
 * lines are grouped by depth only (all are at depth 0): an open line may pair with a closed one.
 */
function groupsByKind(A: readonly PreparedContour[], B: readonly PreparedContour[], anyClosedness = false) {
  const groups = new Map<string, { a: PreparedContour[]; b: PreparedContour[] }>();
  const group = (c: PreparedContour) => {
    const key = anyClosedness ? `${c.depth}` : `${c.depth}:${c.closed ? 'c' : 'o'}`;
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
function assignGroup(ga: readonly PreparedContour[], gb: readonly PreparedContour[], ctx: PairingContext, constraint: PairingConstraint) {
  const { settings: s, forced } = ctx;
  // Pairs are searched on demand, except where every collapse is penalised by the sum of all
  // entries (pairAll: a bound there would lower the penalty).
  const lazy = !constraint.pairAll;
  const forcedB = new Set([...forced.values()].map((f) => f.b));
  const forbidden = new Set((constraint.forbid ?? []).map(([a, b]) => `${a}:${b}`));
  const na = ga.length;
  const nb = gb.length;
  const n = na + nb;
  const corr: (PairCorrespondence | undefined)[][] = ga.map(() => gb.map(() => undefined));
  // The contours as paired: themselves, or for an open line with a closed one the closed one cut open.
  const ends: Array<Array<[PreparedContour, PreparedContour]>> = ga.map((a) => gb.map((b) => [a, b]));
  const cost: number[][] = Array.from({ length: n }, () => new Array<number>(n).fill(Infinity));
  // Centre lines not anchored have no direction: searched both ways (eitherWay), bounded by the
  // smaller of the two ways' bounds until then. Anchored contours and fills as drawn.
  const bothWays = (i: number) => ctx.paint === 'stroke' && !forced.has(ga[i].index);
  const search = (i: number, j: number, settings: PairSearchSettings): PairCorrespondence => {
    if (ga[i].closed !== gb[j].closed) {
      const m = mixedPair(ga[i], gb[j], settings, ctx.searched);
      ends[i][j] = [m.a, m.b];
      return m.corr;
    }
    if (!bothWays(i)) return searchedPair(ga[i], gb[j], settings, ctx.searched);
    const m = eitherWay(ga[i], gb[j], settings, ctx.searched);
    ends[i][j] = [m.a, m.b];
    return m.corr;
  };
  const bound = (i: number, j: number) => (bothWays(i)
    ? Math.min(pairWorkBound(ga[i], gb[j], s), pairWorkBound(ga[i], reversedPrepared(gb[j]), s))
    : pairWorkBound(ga[i], gb[j], s));
  for (let i = 0; i < na; i++) {
    const f = forced.get(ga[i].index);
    for (let j = 0; j < nb; j++) {
      // An anchored contour pairs only with its anchor's partner.
      if (f ? f.b !== gb[j].index : forcedB.has(gb[j].index)) continue;
      // A forbidden pair is never searched (it could not be chosen).
      if (forbidden.has(`${ga[i].index}:${gb[j].index}`)) continue;
      const settings = f ? { ...s, anchors: f.anchors } : s;
      if (ga[i].closed !== gb[j].closed) {
        // (Never anchored: locateAnchors refuses an anchor joining an open and a closed contour.)
        // Searched (every cut, both ways) only if the assignment wants the pair: until then the
        // least of the bounds of its cuts and ways.
        if (ctx.searched?.get(`${ga[i].index}:${gb[j].index}`) || !lazy) corr[i][j] = search(i, j, settings);
        else {
          cost[i][j] = mixedPairBound(ga[i], gb[j], s) + carryWork(ga[i], gb[j], s, ctx.diag);
          continue;
        }
      } else {
        // Searched only if the assignment wants the pair (below): until then, a bound of its work.
        // (A pair searched as drawn is no answer for one that goes both ways: only this context's.)
        const known = bothWays(i) ? ctx.searched?.get(`${ga[i].index}:${gb[j].index}`) : knownPair(ga[i], gb[j], settings, ctx.searched);
        if (known || !lazy || f || latticeOf(ga[i], gb[j]) > (s.maxLattice ?? Infinity)) corr[i][j] = search(i, j, settings);
        else {
          cost[i][j] = bound(i, j) + carryWork(ga[i], gb[j], s, ctx.diag);
          continue;
        }
      }
      const c = corr[i][j]!;
      cost[i][j] = c.work.total + carryWork(ga[i], gb[j], s, ctx.diag);
    }
    if (!f) cost[i][nb + i] = collapseWork(ga[i].table, s.work, s.scale).total;
  }
  for (let j = 0; j < nb; j++) {
    if (!forcedB.has(gb[j].index)) cost[na + j][j] = collapseWork(gb[j].table, s.work, s.scale).total;
    for (let i = 0; i < na; i++) cost[na + j][nb + i] = 0;
  }
  if (constraint.pairAll) penaliseCollapse(cost, na, nb);
  // The least-cost assignment with bounds where pairs were not searched; the pairs it matches
  // on a bound are searched and it is solved again, until it matches searched pairs only. Then
  // no assignment can cost less (every bound is at most its pair's cost): the least-cost one
  // whenever it is the only one, without searching the pairs it could never have wanted.
  let p = solveAssignment(cost);
  for (let more = true; more;) {
    more = false;
    for (let i = 0; i < na; i++) {
      const j = p[i];
      if (j >= nb || corr[i][j]) continue;
      const c = (corr[i][j] = search(i, j, s));
      cost[i][j] = c.work.total + carryWork(ga[i], gb[j], s, ctx.diag);
      more = true;
    }
    if (more) p = solveAssignment(cost);
  }
  const matched: ContourPairing[] = [];
  const unmatched: ContourPairing[] = [];
  for (let i = 0; i < na; i++) {
    if (p[i] < nb) matched.push({ a: ends[i][p[i]][0], b: ends[i][p[i]][1], corr: corr[i][p[i]], work: corr[i][p[i]]!.work });
    else unmatched.push({ a: ga[i], work: collapseWork(ga[i].table, s.work, s.scale) });
  }
  for (let j = 0; j < nb; j++) {
    if (p[na + j] < nb) unmatched.push({ b: gb[j], work: collapseWork(gb[j].table, s.work, s.scale) });
  }
  return { matched, unmatched };
}

/**
 * The contour pairs a pairing of A and B may match (same group, anchors respected), whether or
 * not it searched them: the guard estimates a plan's work from these (quality-guard.ts), the
 * same however many of them an assignment needed.
 */
export function candidatePairs(A: readonly PreparedContour[], B: readonly PreparedContour[], ctx: PairingContext): Array<[PreparedContour, PreparedContour]> {
  const forcedB = new Set([...ctx.forced.values()].map((f) => f.b));
  const out: Array<[PreparedContour, PreparedContour]> = [];
  for (const g of groupsByKind(A, B, ctx.paint === 'stroke')) {
    for (const a of g.a) {
      const f = ctx.forced.get(a.index);
      for (const b of g.b) if (!(f ? f.b !== b.index : forcedB.has(b.index))) out.push([a, b]);
    }
  }
  return out;
}

/** Lattice nodes of a pair's search. */
function latticeOf(a: PreparedContour, b: PreparedContour): number {
  return (a.table.spanLength.length + 1) * (b.table.spanLength.length + 1);
}

/**
 * A lower bound of a pair's least work: the whole contours taken as one edge and one kink.
 * Every correspondence maps all of each contour once, each span's length and smooth turning to
 * one or more edges and each knot's kink to one node. Stretching and bending,
 * c·Δ²/(L₁ + L₂) per edge, are jointly convex and of degree one in (Δ, L₁ + L₂), so their sums
 * over the edges are at least c_s·(L_b − L_a)²/(L_a + L_b) and c_b·(Φ_b − Φ_a)²/(L_a + L_b)
 * (Φ the whole smooth turning); with e_k = 1 the kinks' sum is at least c_k·|K_b − K_a| (K the
 * knots' kinks summed, the seam once); travel is never negative. Taken a millionth lower, for
 * rounding. Exported for its test.
 * @internal
 */
export function pairWorkBound(a: PreparedContour, b: PreparedContour, s: PairSearchSettings): number {
  const la = a.length / s.scale, lb = b.length / s.scale;
  const sum = la + lb;
  if (!(sum > 0)) return 0;
  const w = s.work;
  const dPhi = a.table.cumTurning[a.table.cumTurning.length - 1] - b.table.cumTurning[b.table.cumTurning.length - 1];
  const kinks = w.kinkExponent === 1 ? w.kink * Math.abs(kinkSum(a) - kinkSum(b)) : 0;
  return (1 - 1e-6) * ((w.stretch * (lb - la) * (lb - la) + w.bend * dPhi * dPhi) / sum + kinks);
}

/** The kinks of a contour's knots, summed (a closed contour's seam once). */
function kinkSum(c: PreparedContour): number {
  const k = c.table.kink;
  let sum = 0;
  for (let r = 0; r < k.length - (c.closed ? 1 : 0); r++) sum += k[r];
  return sum;
}

/** The correspondence of a pair, searched once per pairing context. */
function searchedPair(a: PreparedContour, b: PreparedContour, s: PairSearchSettings, cache: Map<string, PairCorrespondence> | undefined): PairCorrespondence {
  const hit = knownPair(a, b, s, cache);
  if (hit) return hit;
  const c = correspondPair(a, b, s);
  cache?.set(`${a.index}:${b.index}`, c);
  remember(a, b, s, c);
  return c;
}

/** A pair's correspondence if this context or an earlier plan searched it (then recorded in the context), else undefined. */
function knownPair(a: PreparedContour, b: PreparedContour, s: PairSearchSettings, cache: Map<string, PairCorrespondence> | undefined): PairCorrespondence | undefined {
  const key = `${a.index}:${b.index}`;
  const hit = cache?.get(key) ?? searchedBefore(a, b, s);
  if (hit) cache?.set(key, hit);
  return hit;
}

/**
 * Correspondences searched by earlier plans, per prepared contour: a plan of the same shapes
 * (the quality guard's, with the shared outline pinned) meets the same prepared contours again
 * where nothing was pinned on them (plan-blend.ts prepares a contour once per soft-knot length
 * and extra knots), and the search is a function of the two contours and the settings.
 */
const searches = new WeakMap<PreparedContour, Array<{ b: PreparedContour; s: PairSearchSettings; corr: PairCorrespondence }>>();

/** At most this many searches are kept per contour (a guard meets a few settings per pair). */
const SEARCHES_PER_CONTOUR = 16;

function searchedBefore(a: PreparedContour, b: PreparedContour, s: PairSearchSettings): PairCorrespondence | undefined {
  return searches.get(a)?.find((e) => e.b === b && sameSettings(e.s, s))?.corr;
}

function remember(a: PreparedContour, b: PreparedContour, s: PairSearchSettings, corr: PairCorrespondence): void {
  const list = searches.get(a);
  if (!list) searches.set(a, [{ b, s, corr }]);
  else if (list.length < SEARCHES_PER_CONTOUR) list.push({ b, s, corr });
}

/** Whether two searches are asked alike (work coefficients, scale, runs, band, lattice bound, anchors). */
function sameSettings(x: PairSearchSettings, y: PairSearchSettings): boolean {
  if (x === y) return true;
  if (x.scale !== y.scale || x.maxRun !== y.maxRun || x.band !== y.band || x.maxLattice !== y.maxLattice) return false;
  const wx = x.work as unknown as Record<string, unknown>, wy = y.work as unknown as Record<string, unknown>;
  const keys = Object.keys(wx);
  if (keys.length !== Object.keys(wy).length || keys.some((k) => wx[k] !== wy[k])) return false;
  const ax = x.anchors ?? [], ay = y.anchors ?? [];
  return ax.length === ay.length && ax.every((p, k) => p.a === ay[k].a && p.b === ay[k].b);
}

/**
 * A pair of centre lines (strokes only) searched both ways: `b` as drawn and `b` traversed the
 * other way, the one needing less work (the travel term included) kept. A stroke paints the
 * same ink whichever way it runs, so nothing fixes its direction: a chevron turned the other way
 * is reached by flipping it through a straight line, its arms crossing where the two chevrons
 * cross, rather than by a half turn that sweeps them away. Cached like any pair. Exported for
 * its test.
 * @internal
 */
export function eitherWay(a: PreparedContour, b: PreparedContour, s: PairSearchSettings, cache: Map<string, PairCorrespondence> | undefined) {
  const key = `${a.index}:${b.index}`;
  const hit = cache?.get(key);
  if (hit) return { a, b: wayOf.get(hit) ?? b, corr: hit };
  const forward = searchedPair(a, b, s, undefined);
  const back = reversedPrepared(b);
  const backward = searchedPair(a, back, s, undefined);
  const best = backward.work.total < forward.work.total ? { a, b: back, corr: backward } : { a, b, corr: forward };
  wayOf.set(best.corr, best.b);
  cache?.set(key, best.corr);
  return best;
}

/** The second contour a stroke pair's correspondence was searched with (as drawn or reversed), per correspondence. */
const wayOf = new WeakMap<PairCorrespondence, PreparedContour>();

/**
 * A prepared contour traversed the other way: its spline reversed (knots reflected about the
 * domain, control points in reverse order: the same curve, the same soft knots), its measures
 * and knot positions taken again, made once per contour. Its orientation is not restored (a
 * closed centre line has none to keep).
 */
function reversedPrepared(c: PreparedContour): PreparedContour {
  const hit = reversals.get(c);
  if (hit) return hit;
  const { knots, points } = c.spline;
  const n = knots.length;
  // The domain [knots[3], knots[n − 4]] maps onto itself: u → knots[3] + knots[n − 4] − u.
  const lo = knots[3], hi = knots[n - 4];
  const spline = {
    knots: knots.map((_, k) => lo + hi - knots[n - 1 - k]),
    points: reverseContour({ closed: c.closed, points }).points,
  };
  const table = buildSpanTable(spline, c.closed);
  const r: PreparedContour = {
    ...c, cubics: reverseContour(c.cubics), reversed: !c.reversed, spline, table,
    knotPositions: normalizedKnotPositions(spline, table, c.centroid),
  };
  reversals.set(c, r);
  return r;
}

const reversals = new WeakMap<PreparedContour, PreparedContour>();

/** Most cuts tried when a closed centre line pairs with an open one. */
const CUTS = 8;

/**
 * An open centre line paired with a closed one (strokes only): the closed one is cut open at
 * one of its knots, at most CUTS of them spread evenly by arc length, and the cut and the open
 * line's direction needing the least work are kept. Drawn open, the closed line looks the same
 * at its end (the stroke's caps meet where it was cut); in between its two ends part to become
 * the open line's. Each cut is searched at the closed line's own soft knots, as finely as any
 * other pair (until 2026-12-24 without them: a 100-unit square prepared with 40 spans was
 * searched cut open with 5, and the open line only as drawn). At most 2·CUTS searches, once per pair
 * (the cut and the direction are chosen once, and cached like any pair), and only where the
 * assignment wants the pair (mixedPairBound until then). Exported for its test.
 * @internal
 */
export function mixedPair(a: PreparedContour, b: PreparedContour, s: PairSearchSettings, cache: Map<string, PairCorrespondence> | undefined) {
  const key = `${a.index}:${b.index}`;
  const closed = a.closed ? a : b;
  const hit = cache?.get(key);
  if (hit) {
    const line = a.closed ? b : a;
    const [x, y] = ordered(a, cutOpen(closed, cutOf.get(hit)!), wayOf.get(hit) ?? line);
    return { a: x, b: y, corr: hit };
  }
  let best: { a: PreparedContour; b: PreparedContour; corr: PairCorrespondence } | undefined;
  for (const { u, w, x, y } of mixedWays(a, b)) {
    // One whose bound is no less than the best work found cannot need less (the first kept on a tie).
    if (best && pairWorkBound(x, y, s) >= best.corr.work.total) continue;
    const corr = correspondPair(x, y, s);
    cutOf.set(corr, u);
    wayOf.set(corr, w);
    if (!best || corr.work.total < best.corr.work.total) best = { a: x, b: y, corr };
  }
  cache?.set(key, best!.corr);
  return best!;
}

/**
 * The ways a closed line and an open one may pair: every cut of the closed one (cutCandidates,
 * prepared at its own soft knots), with the open line as drawn and reversed (a stroke has no
 * direction, see eitherWay); `x`, `y` in the pair's order (a's contour first).
 */
function mixedWays(a: PreparedContour, b: PreparedContour): Array<{ u: number; w: PreparedContour; x: PreparedContour; y: PreparedContour }> {
  const closed = a.closed ? a : b, line = a.closed ? b : a;
  return cutCandidates(closed).flatMap((u) => {
    const open = cutOpen(closed, u);
    return [line, reversedPrepared(line)].map((w) => {
      const [x, y] = ordered(a, open, w);
      return { u, w, x, y };
    });
  });
}

/** The cut closed line and the open line in the pair's order (a's contour first). */
const ordered = (a: PreparedContour, open: PreparedContour, line: PreparedContour): [PreparedContour, PreparedContour] => (a.closed ? [open, line] : [line, open]);

/**
 * A lower bound of mixedPair's work: the least pairWorkBound over the cuts it tries and both
 * ways of the open line (each a bound of its own search, so the least is one of the best).
 * Exported for its test.
 * @internal
 */
export function mixedPairBound(a: PreparedContour, b: PreparedContour, s: PairSearchSettings): number {
  let least = Infinity;
  for (const { x, y } of mixedWays(a, b)) least = Math.min(least, pairWorkBound(x, y, s));
  return least;
}

/** The knot a mixed pair's closed line was cut at, per correspondence (for the cache). */
const cutOf = new WeakMap<PairCorrespondence, number>();

/** Knots of a closed contour to cut it at: the domain start and up to CUTS − 1 more, evenly by arc length. */
function cutCandidates(c: PreparedContour): number[] {
  const { u, cumLength } = c.table;
  const total = cumLength[cumLength.length - 1];
  const out = new Set<number>([u[0]]);
  for (let k = 1; k < CUTS; k++) {
    const want = (total * k) / CUTS;
    let best = 0;
    for (let r = 0; r < u.length - 1; r++) if (Math.abs(cumLength[r] - want) < Math.abs(cumLength[best] - want)) best = r;
    out.add(u[best]);
  }
  return [...out];
}

/**
 * A closed prepared contour as an open one starting (and ending) at knot u, prepared again at
 * the closed one's soft-knot length (so that it is searched as finely), made once per contour
 * and knot.
 */
function cutOpen(c: PreparedContour, u: number): PreparedContour {
  let byKnot = cuts.get(c);
  const hit = byKnot?.get(u);
  if (hit) return hit;
  const spline = u === c.table.u[0] ? c.spline : rotateClosedSpline(c.spline, u);
  const cubics = splineToCubics(spline, false);
  const open = prepareContour({ closed: false, points: cubics.points, area: 0, depth: c.depth, parent: c.parent }, c.index, c.softKnotLength);
  if (!byKnot) cuts.set(c, (byKnot = new Map()));
  byKnot.set(u, open);
  return open;
}

/** cutOpen's contours, per closed contour and knot (the guard's plans meet the same pairs again). */
const cuts = new WeakMap<PreparedContour, Map<number, PreparedContour>>();

/**
 * Makes every collapse cost more than any assignment that pairs one more contour: the surplus
 * still vanishes (or appears), but no pair that could be matched is split into vanish + appear.
 */
function penaliseCollapse(cost: number[][], na: number, nb: number): void {
  let sum = 0;
  for (const row of cost) for (const v of row) if (Number.isFinite(v)) sum += v;
  const penalty = 2 * sum + 1;
  for (let i = 0; i < na; i++) if (Number.isFinite(cost[i][nb + i])) cost[i][nb + i] += penalty;
  for (let j = 0; j < nb; j++) if (Number.isFinite(cost[na + j][j])) cost[na + j][j] += penalty;
}

/** A pairing other than the least-cost one, for the guard to try. */
export interface AlternativePairing {
  readonly constraint: PairingConstraint;
  /** What changed, for the document's record ("from contour 2 not with to contour 0"). */
  readonly change: string;
  readonly pairs: ContourPairing[];
}

/**
 * The next-best pairings after `best`, cheapest first, at most `limit`: each matched pair of
 * `best` forbidden in turn (the first level of Murty's ranking of assignments), and, where
 * `best` lets contours vanish and appear that could pair, the pairing that matches all it can.
 * Duplicates of `best` or of each other are dropped. Correspondences come from the context's
 * cache, so an alternative costs an assignment and the vanishing points, not a search.
 */
export function alternativePairings(
  A: readonly PreparedContour[], B: readonly PreparedContour[], ctx: PairingContext, best: readonly ContourPairing[], limit: number,
): AlternativePairing[] {
  const candidates: Array<{ constraint: PairingConstraint; change: string }> = [];
  if (couldPairMore(best)) candidates.push(PAIR_ALL);
  for (const p of best) {
    if (!p.a || !p.b || ctx.forced.has(p.a.index)) continue;
    candidates.push({ constraint: { forbid: [[p.a.index, p.b.index]] }, change: `pairing: "from" contour ${p.a.index} not with "to" contour ${p.b.index}` });
  }
  const seen = new Set([signature(best)]);
  const out: Array<AlternativePairing & { cost: number }> = [];
  for (const c of candidates) {
    const pairs = pairContours(A, B, ctx, c.constraint);
    const sig = signature(pairs);
    if (seen.has(sig)) continue;
    seen.add(sig);
    out.push({ ...c, pairs, cost: pairs.reduce((s, p) => s + p.work.total, 0) });
  }
  return out.sort((x, y) => x.cost - y.cost).slice(0, limit).map(({ constraint, change, pairs }) => ({ constraint, change, pairs }));
}

const PAIR_ALL = { constraint: { pairAll: true }, change: 'pairing: pair every contour that can pair' } as const;

/** Which contour pairs with which, as text ("0:1,1:-,-:0"): equal pairings, equal signatures. */
function signature(pairs: readonly ContourPairing[]): string {
  return pairs.map((p) => `${p.a?.index ?? '-'}:${p.b?.index ?? '-'}`).join(',');
}

/** Whether some contour vanishes while another of the same kind appears: they could pair instead. */
function couldPairMore(pairs: readonly ContourPairing[]): boolean {
  const kinds = (side: 'a' | 'b') => new Set(pairs.filter((p) => !p.a !== !p.b && p[side]).map((p) => `${p[side]!.depth}:${p[side]!.closed}`));
  const kb = kinds('b');
  return [...kinds('a')].some((k) => kb.has(k));
}

/**
 * The pairing that matches every contour it can, if `best` lets a contour vanish while one of
 * the same kind appears; else null. Where both are clean, a blend that pairs contours reads
 * better than one that swaps them through a point, whatever the work says.
 */
export function pairAllAlternative(
  A: readonly PreparedContour[], B: readonly PreparedContour[], ctx: PairingContext, best: readonly ContourPairing[],
): AlternativePairing | null {
  if (!couldPairMore(best)) return null;
  const pairs = pairContours(A, B, ctx, PAIR_ALL.constraint);
  return signature(pairs) === signature(best) ? null : { ...PAIR_ALL, pairs };
}

/** What placing vanishing points needs to know about the pairing. */
interface Placement {
  readonly A: readonly PreparedContour[];
  readonly B: readonly PreparedContour[];
  readonly partnerOfA: ReadonlyMap<number, PreparedContour>;
  readonly partnerOfB: ReadonlyMap<number, PreparedContour>;
  readonly ctx: PairingContext;
}

/**
 * Sets the point every contour without a partner collapses to. A vanishing subtree (an unpaired
 * contour and the unpaired contours nested in it) shares one point, so it shrinks as one, by a
 * uniform scaling, and nothing inside it can cross; the point is chosen for the subtree's root
 * (see `rootPoint`). Appearing contours are the same problem with the shapes' roles swapped.
 */
function placeVanishing(vanishing: readonly ContourPairing[], p: Placement): void {
  const unpaired = { a: new Set<number>(), b: new Set<number>() };
  for (const v of vanishing) (v.a ? unpaired.a : unpaired.b).add((v.a ?? v.b)!.index);
  const points = new Map<string, [number, number]>();
  const axes = new Map<string, [number, number] | null>();
  for (const v of vanishing) {
    const fromA = v.a !== undefined;
    const own = fromA ? p.A : p.B;
    const set = fromA ? unpaired.a : unpaired.b;
    let root = (v.a ?? v.b)!;
    while (root.parent >= 0 && set.has(root.parent)) root = own[root.parent];
    const key = `${fromA ? 'a' : 'b'}${root.index}`;
    if (!points.has(key)) points.set(key, cachedRootPoint(root, fromA, p));
    v.point = points.get(key)!;
    // A straight band at the top of a filled shape (with whatever is nested in it, by the same
    // map) keeps its width: it is drawn in and out along its length.
    if (p.ctx.paint !== 'stroke' && root.parent < 0) {
      if (!axes.has(key)) axes.set(key, bandAxis(root));
      const keep = axes.get(key);
      if (keep) v.keep = keep;
    }
  }
}

/** rootPoint, looked up in (and added to) the context's collapse points when it keeps them. */
function cachedRootPoint(root: PreparedContour, fromA: boolean, p: Placement): [number, number] {
  const cache = p.ctx.collapsePoints;
  if (!cache) return rootPoint(root, fromA, p);
  // The point depends on the root and on its parent's partner (rootPoint's cases).
  const parent = root.parent >= 0 ? (fromA ? p.A : p.B)[root.parent] : undefined;
  const partner = parent ? (fromA ? p.partnerOfA : p.partnerOfB).get(parent.index) : undefined;
  const key = `${fromA ? 'a' : 'b'}${root.index}:${partner?.index ?? '-'}`;
  let point = cache.get(key);
  if (!point) cache.set(key, (point = rootPoint(root, fromA, p)));
  return [point[0], point[1]];
}

/**
 * Where a vanishing subtree's root collapses to.
 * - Nested in a paired contour (a hole, or an island in a hole): its centroid carried along by
 *   the parent's pairing (the same place relative to the parent's partner), moved if need be to
 *   a clear point of what the partner paints, outside the partner's own holes: the part stays
 *   inside what its parent paints while both move, and a shrinking hole does not sink into
 *   another hole.
 * - At the top: in place, the point of the root clearest of its own outline, preferring points
 *   the other shape does not paint at the other end (see inPlacePoint), so a part grows or
 *   shrinks where it is instead of travelling through its neighbours.
 * - A stroked centre line (every line is at the top): the point of the other shape's lines
 *   nearest its middle, so a surplus line grows out of, or shrinks into, its nearest partner.
 */
function rootPoint(root: PreparedContour, fromA: boolean, p: Placement): [number, number] {
  const own = fromA ? p.A : p.B;
  const other = fromA ? p.B : p.A;
  const parent = root.parent >= 0 ? own[root.parent] : undefined;
  const partner = parent ? (fromA ? p.partnerOfA : p.partnerOfB).get(parent.index) : undefined;
  if (parent && partner) {
    const holes = other.filter((h) => h.parent === partner.index);
    return vanishingPoint(mapPoint(root.centroid, parent.bounds, partner.bounds), partner, holes);
  }
  const here = inPlacePoint(root, other.filter((c) => c.depth === 0)) ?? [root.centroid[0], root.centroid[1]];
  if (p.ctx.paint !== 'stroke') return here;
  // A centre line: from its middle to the nearest point of the other shape's lines.
  const size = Math.max(...other.map((c) => Math.max(c.bounds.maxX - c.bounds.minX, c.bounds.maxY - c.bounds.minY)), 0);
  const lines = size > 0 ? other.map((c) => flattenContour(c.cubics, size * 1e-3)) : [];
  return nearestPoint(lines, here[0], here[1]) ?? here;
}

/** Deterministic order of the pairs: by depth, then the first shape's index, then the second's. */
function byDepthThenIndex(x: ContourPairing, y: ContourPairing): number {
  const cx = (x.a ?? x.b)!;
  const cy = (y.a ?? y.b)!;
  return cx.depth - cy.depth || (x.a?.index ?? Infinity) - (y.a?.index ?? Infinity) || (x.b?.index ?? Infinity) - (y.b?.index ?? Infinity);
}

/**
 * What a pairing costs as the assignment counts it: every pair's least work plus the work of
 * carrying it (carryWork), every contour without a partner its collapse. Pairings of different
 * contours of the same drawings (lines parted at corners, part-lines.ts) compare by it.
 */
export function pairingCost(pairs: readonly ContourPairing[], ctx: PairingContext): number {
  let sum = 0;
  for (const p of pairs) sum += p.work.total + (p.a && p.b ? carryWork(p.a, p.b, ctx.settings, ctx.diag) : 0);
  return sum;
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
