// Contacts between polylines resolved into crossings or touchings: does the one polyline pass
// through the other where they come within the tolerance, or only touch it?
// Reference: the entry/exit side test for overlapping or touching boundary runs used by polygon
// clippers, e.g. G. Greiner & K. Hormann, "Efficient clipping of arbitrary polygons", ACM TOG
// 17(2), 1998, and its degenerate-case extension by E. L. Foster, K. Hormann & R. T. Popa,
// "Clipping simple polygons with degenerate intersections", Computers & Graphics: X 2, 2019.

import type { Point } from '../shape/types.js';
import { pointSegmentDistanceSquared } from './point-segment-distance-squared.js';
import { edgeWindingNumber, edgeWindingRows, rowsWindingNumber, type EdgeWindingRows } from './edge-winding-number.js';
import { sideOfChain } from './side-of-chain.js';
import type { CloseSegmentPairs } from './close-segment-pairs.js';
import type { SegmentSoup } from './segment-soup.js';
import type { Crossing } from './types.js';

/**
 * The walk away from a contact: the first step is τ plus this fraction of the edge's length
 * (so that at τ = 0 the point moves off the contact in floating point), and every further
 * step doubles, at most MAX_STEPS times, until the point is clearly on one side.
 */
const STEP_FRACTION = 1e-9;
const MAX_STEPS = 48;

/**
 * Relative size (times the polyline's length) of the gap under which two contact intervals of
 * a polyline count as touching each other, on top of τ: absorbs the rounding of arc lengths.
 */
const GAP_FRACTION = 1e-12;

/** An arc-length interval [lo, hi] of a polyline (hi may exceed the length of a closed one: it wraps). */
export type Interval = [number, number];

/**
 * All crossings of two polylines (or of one with itself) from the close edge pairs that
 * `closeSegmentPairs` found: the robust crossings, and the crossings hidden in contacts — edge
 * pairs that come within τ of each other without crossing robustly (shared vertices, collinear
 * overlaps, touching curves, crossings within τ of a vertex).
 *
 * Per close pair (e, f), the stretches of e within τ of f and of f within τ of e are intervals
 * (the distance to a segment is convex along a line). Contacts whose stretches meet (within τ)
 * are grouped into runs, and a robust crossing whose stretch meets a run joins it. A run is a
 * crossing when one polyline arrives on one side of the other and leaves on the other side:
 *
 * - two polylines, one of them closed (the partner): the walker is the other one, and the side
 *   is the partner's exact winding number around points of the walker just outside the run
 *   (half way to the neighbouring events along the walker, where the winding number cannot
 *   change). A run counts |Δ winding number| crossings (0 or 1 for a simple partner). Robust
 *   crossings count one each. So two closed polylines always cross an even number of times;
 * - a polyline meeting itself, or two open ones: the side relative to the partner's stretch
 *   ({@link sideOfChain}) at points just outside the run, at τ (plus 1e-9 of the edge's length)
 *   and then doubling distances while still within τ; the run must not overlap its partner
 *   stretch, and a walk that leaves an open polyline or reaches the partner stretch makes it a
 *   touching.
 *
 * Cost: O(k log k) for the k close pairs of two polylines, plus the pairs of them whose
 * stretches overlap (runs are found by a sweep, {@link unite}: few pairs, since contacts are
 * where outlines touch); plus per winding number O(edges) of the partner for its first
 * WINDING_ROWS_AFTER ones, then O(edges of the partner crossing a row) (its edges binned by
 * height once, {@link edgeWindingRows}). Neither changes a result: the same links are tested,
 * and every winding number is the same integer. The sweep is bounded ({@link uniteBudget}): a
 * group of close pairs piled so deep that it would look at more candidates is reported as one
 * crossing at its first contact (a frame that lies on itself that much is not clean), and
 * counted in `work.undecided`.
 *
 * @param soup - the edges
 * @param pairs - the robust crossings and contacts from `closeSegmentPairs`
 * @param tolerance - τ ≥ 0, user units (the same as for `closeSegmentPairs`)
 * @param search - how runs and winding numbers are found (for tests: Infinity for both is the
 *   reference, every pair linked by testing it, every winding number over all edges); the
 *   result is the same
 * @param work - if given, the work done is added to it
 * @returns the crossings, grouped by pair of polylines: the robust ones in edge order, then
 *   those found at runs
 */
export function resolveContacts(
  soup: SegmentSoup, pairs: CloseSegmentPairs, tolerance: number,
  search: ContactSearch = DEFAULT_CONTACT_SEARCH, work?: ContactWork,
): Crossing[] {
  const out: Crossing[] = [];
  const { owner, closed } = soup;
  const done: ContactWork = { links: 0, windingEdges: 0, undecided: 0 };
  const ctx: Context = { uniteAllPairsUpTo: search.uniteAllPairsUpTo, winding: windingNumbers(soup, search.windingRowsAfter, done), work: done };
  // Group the pairs by the pair of polylines: [e, f, isContact] per member.
  const groups = new Map<string, Member[]>();
  const add = (list: readonly number[], contact: boolean) => {
    for (let k = 0; k < list.length; k += 2) {
      const key = `${owner[list[k]]},${owner[list[k + 1]]}`;
      const g = groups.get(key);
      if (g) g.push([list[k], list[k + 1], contact]);
      else groups.set(key, [[list[k], list[k + 1], contact]]);
    }
  };
  add(pairs.crossings, false);
  add(pairs.contacts, true);
  for (const g of groups.values()) {
    g.sort((x, y) => x[0] - y[0] || x[1] - y[1]);
    if (!g.some((m) => m[2])) {
      for (const [e, f] of g) out.push({ contours: [owner[e], owner[f]], point: intersection(soup, e, f) });
      continue;
    }
    const pa = owner[g[0][0]], pb = owner[g[0][1]];
    if (pa !== pb && (closed[pb] === 1 || closed[pa] === 1)) {
      // Walk the polyline whose partner is closed: the first one unless only it is closed.
      const swap = closed[pb] !== 1;
      for (const x of ringCrossings(soup, swap ? g.map(([e, f, c]): Member => [f, e, c]) : g, tolerance, pa, pb, ctx)) out.push(x);
    } else {
      for (const x of chainCrossings(soup, g, tolerance, ctx)) out.push(x);
    }
  }
  if (work) {
    work.links += ctx.work.links;
    work.windingEdges += ctx.work.windingEdges;
    work.undecided = (work.undecided ?? 0) + ctx.work.undecided!;
  }
  return out;
}

/** How {@link resolveContacts} finds runs and winding numbers; the result is the same. */
export interface ContactSearch {
  /** Groups of up to this many close pairs have every pair tested for a link ({@link unite}). */
  readonly uniteAllPairsUpTo: number;
  /** Winding numbers around one polyline over all its edges for this many, then from its rows. */
  readonly windingRowsAfter: number;
}

/** Up to 24 close pairs (a few touchings) testing every pair is cheaper than a sweep. */
export const DEFAULT_CONTACT_SEARCH: ContactSearch = { uniteAllPairsUpTo: 24, windingRowsAfter: 8 };

/** The work done by {@link resolveContacts}, for tests of its cost: added to by each call given it. */
export interface ContactWork {
  /** Pairs of close pairs considered for a link (in a group of at least one contact). */
  links: number;
  /** Edges tested for winding numbers. */
  windingEdges: number;
  /**
   * Groups of close pairs whose runs were too costly to find ({@link uniteBudget}): each is
   * reported as one crossing at its first contact, so such a frame is never clean.
   */
  undecided?: number;
}

/** What the walks share within one call. */
interface Context {
  readonly uniteAllPairsUpTo: number;
  /** The winding number of polyline p around (x, y): edgeWindingNumber's. */
  readonly winding: (p: number, x: number, y: number) => number;
  readonly work: ContactWork;
}

/**
 * Winding numbers around the polylines of a soup, each {@link edgeWindingNumber}'s integer:
 * over all edges of the polyline for its first `rowsAfter` points, then from its edges binned
 * by height ({@link edgeWindingRows}, built once; over all edges if its coordinates do not allow
 * rows).
 */
function windingNumbers(soup: SegmentSoup, rowsAfter: number, work: ContactWork): (p: number, x: number, y: number) => number {
  const asked = new Map<number, number>();
  const rowsOf = new Map<number, EdgeWindingRows | null>();
  return function winding(this: void, p: number, x: number, y: number): number {
    let rows = rowsOf.get(p);
    if (rows === undefined) {
      const n = (asked.get(p) ?? 0) + 1;
      asked.set(p, n);
      if (n > rowsAfter) rowsOf.set(p, (rows = edgeWindingRows(soup, p)));
    }
    if (!rows) {
      work.windingEdges += soup.first[p + 1] - soup.first[p];
      return edgeWindingNumber(soup, p, x, y);
    }
    if (y >= rows.low && y < rows.high) {
      const r = Math.min(Math.floor((y - rows.low) * rows.scale), rows.rows - 1);
      work.windingEdges += rows.start[r + 1] - rows.start[r];
    }
    return rowsWindingNumber(soup, rows, x, y);
  };
}

/** A close pair: edge of the walker, edge of the partner, whether it is a contact (else a robust crossing). */
export type Member = [number, number, boolean];

/** An event along the walker: a run of contacts (with the robust crossings it absorbed) or one robust crossing. */
interface WalkEvent {
  hull: Interval;
  members: number[];
  run: boolean;
}

/** Crossings of a walker with a closed partner, decided by the partner's winding number. */
function ringCrossings(soup: SegmentSoup, g: readonly Member[], tolerance: number, pa: number, pb: number, ctx: Context): Crossing[] {
  const { owner, first, closed, arcEnd } = soup;
  const w = owner[g[0][0]], p = owner[g[0][1]];
  const fw = first[w], mw = first[w + 1] - fw;
  const cw = closed[w] === 1;
  const length = arcEnd[fw + mw - 1];
  const onW: Interval[] = g.map(([e, f]) => stretch(soup, e, f, tolerance));
  // Runs: contacts whose stretches on the walker meet; robust crossings join through contacts.
  const gap = tolerance + GAP_FRACTION * length;
  const groups = unite(g, (n, q) => meet(onW[n], onW[q], gap, length, cw), onW, gap, length, cw, ctx.uniteAllPairsUpTo, ctx.work);
  if (!groups) return [undecided(soup, g, pa, pb)];
  const events: WalkEvent[] = [];
  for (const members of groups) {
    const run = members.some((n) => g[n][2]);
    if (!run) {
      for (const n of members) events.push({ hull: normal(onW[n], length, cw), members: [n], run: false });
      continue;
    }
    const h = hull(members.map((n) => onW[n]), length, cw);
    if (h === null) return []; // the whole walker touches the partner: no side to tell
    events.push({ hull: normal(h, length, cw), members, run: true });
  }
  events.sort((x, y) => x.hull[0] - y.hull[0]);
  // Clusters of overlapping events; robust crossings that overlap a run are absorbed by it.
  const clusters: WalkEvent[] = [];
  for (const ev of events) {
    const last = clusters[clusters.length - 1];
    if (last && ev.hull[0] <= last.hull[1]) {
      last.hull[1] = Math.max(last.hull[1], ev.hull[1]);
      for (const n of ev.members) last.members.push(n);
      last.run = last.run || ev.run;
    } else {
      clusters.push({ hull: [ev.hull[0], ev.hull[1]], members: [...ev.members], run: ev.run });
    }
  }
  if (cw && clusters.length > 1) {
    const last = clusters[clusters.length - 1], head = clusters[0];
    if (last.hull[1] >= head.hull[0] + length) {
      head.hull = [last.hull[0] - length, Math.max(head.hull[1], last.hull[1] - length)];
      for (const n of last.members) head.members.push(n);
      head.run = head.run || last.run;
      clusters.pop();
    }
  }
  const out: Crossing[] = [];
  const crossingAt = (n: number): Crossing => {
    const [e, f] = g[n];
    const point = g[n][2] ? closestPoint(soup, e, f) : intersection(soup, e, f);
    return { contours: [pa, pb], point };
  };
  // The partner's winding number at arc length a of the walker (null: no such point).
  const windingAt = (a: number): number | null => {
    if (!cw && !(a > 0 && a < length)) return null;
    const [x, y] = pointAtArc(soup, w, cw ? ((a % length) + length) % length : a);
    return ctx.winding(p, x, y);
  };
  const k = clusters.length;
  for (let i = 0; i < k; i++) {
    const c = clusters[i];
    if (!c.run) {
      for (const n of c.members.sort((x, y) => x - y)) out.push(crossingAt(n));
      continue;
    }
    if (cw && k === 1) continue; // one event on a closed walker: it leaves where it came from
    const before = i > 0 ? clusters[i - 1].hull[1] : cw ? clusters[k - 1].hull[1] - length : 0;
    const after = i < k - 1 ? clusters[i + 1].hull[0] : cw ? clusters[0].hull[0] + length : length;
    const wBefore = windingAt((before + c.hull[0]) / 2);
    const wAfter = windingAt((c.hull[1] + after) / 2);
    if (wBefore === null || wAfter === null) continue;
    const runMember = c.members.find((n) => g[n][2])!;
    for (let j = Math.abs(wAfter - wBefore); j > 0; j--) out.push(crossingAt(runMember));
  }
  return out;
}

/** Crossings of a polyline with itself, or of two open polylines, decided by local sides. */
function chainCrossings(soup: SegmentSoup, g: readonly Member[], tolerance: number, ctx: Context): Crossing[] {
  const { owner, first, closed, arcStart, arcEnd } = soup;
  const out: Crossing[] = [];
  const pa = owner[g[0][0]], pb = owner[g[0][1]];
  const fa = first[pa], fb = first[pb];
  const ma = first[pa + 1] - fa, mb = first[pb + 1] - fb;
  const ca = closed[pa] === 1, cb = closed[pb] === 1;
  const lengthA = arcEnd[fa + ma - 1], lengthB = arcEnd[fb + mb - 1];
  const self = pa === pb;
  const onA: Interval[] = g.map(([e, f]) => stretch(soup, e, f, tolerance));
  const onB: Interval[] = g.map(([e, f]) => stretch(soup, f, e, tolerance));
  // Runs: contacts whose stretches meet on both polylines; robust crossings join through contacts.
  const gapA = tolerance + GAP_FRACTION * lengthA, gapB = tolerance + GAP_FRACTION * lengthB;
  const groups = unite(g, (n, q) => meet(onA[n], onA[q], gapA, lengthA, ca) && meet(onB[n], onB[q], gapB, lengthB, cb), onA, gapA, lengthA, ca, ctx.uniteAllPairsUpTo, ctx.work);
  if (!groups) return [undecided(soup, g, pa, pb)];
  const runs: number[][] = [];
  for (const members of groups) {
    if (members.some((n) => g[n][2])) runs.push(members);
    else for (const n of members) out.push({ contours: [pa, pb], point: intersection(soup, g[n][0], g[n][1]) });
  }
  for (const members of runs) {
    const hullA = hull(members.map((n) => onA[n]), lengthA, ca);
    if (hullA === null) continue; // the whole polyline is in contact: a touching
    const hullB = self ? hull(members.map((n) => onB[n]), lengthB, cb) : null;
    if (self && (hullB === null || overlaps(hullA, hullB, lengthA, ca))) continue;
    // B's edges, extended by one edge each side for two different polylines.
    const [sb, nb] = coverRange(members.map((n) => g[n][1] - fb), mb, cb);
    let s = sb, c = nb;
    if (!self) {
      s = Math.max(0, sb - 1);
      c = Math.min(mb - 1, sb + nb) - s + 1;
    }
    const side = (arc: number): number | null => {
      // null: the walk left the polyline or reached B itself; 0: still within τ of B.
      let a = arc;
      if (ca) a = ((a % lengthA) + lengthA) % lengthA;
      else if (a < 0 || a > lengthA) return null;
      if (hullB && overlaps([a, a], hullB, lengthA, ca)) return null;
      const [x, y] = pointAtArc(soup, pa, a);
      return sideOfChain(soup, pb, s, c, x, y, tolerance, !self);
    };
    const walk = (from: number, dir: 1 | -1): number => {
      const e = fa + edgeAtArc(soup, pa, ca ? ((from % lengthA) + lengthA) % lengthA : Math.min(Math.max(from, 0), lengthA));
      let step = tolerance + STEP_FRACTION * (arcEnd[e] - arcStart[e]);
      for (let k = 0; k < MAX_STEPS && step <= lengthA; k++, step *= 2) {
        const sd = side(from + dir * step);
        if (sd === null) return 0;
        if (sd !== 0) return sd;
      }
      return 0;
    };
    const entry = walk(hullA[0], -1);
    if (entry === 0) continue;
    const exit = walk(hullA[1], 1);
    if (exit === 0 || exit === entry) continue;
    const [e, f] = g[members.find((n) => g[n][2])!];
    out.push({ contours: [pa, pb], point: closestPoint(soup, e, f) });
  }
  return out;
}

/** The one crossing reported for a group whose runs {@link unite} could not afford: at its first contact. */
function undecided(soup: SegmentSoup, g: readonly Member[], pa: number, pb: number): Crossing {
  const m = g.find((x) => x[2])!;
  return { contours: [Math.min(pa, pb), Math.max(pa, pb)], point: closestPoint(soup, m[0], m[1]) };
}

/**
 * Relative size (times the polyline's length) by which the candidates of `unite` on a closed
 * polyline are searched beyond the gap: far above the rounding of `meet`'s modular arithmetic
 * (a few units in the last place of the length).
 */
const UNITE_SLACK = 1e-9;

/**
 * Groups of members joined by `linked` (transitively), robust crossings never linked directly
 * to each other. Each group lists member indices in increasing order; groups in order of their
 * first member.
 *
 * `linked(n, q)` must imply `meet(arcs[n], arcs[q], gap, length, closed)`: only pairs whose arcs
 * come within the gap are tested. They are found by a sweep over the arcs in increasing start
 * order (on a closed polyline each arc also shifted by the length, so that arcs meeting across
 * the start are found too), keeping the arcs that may still meet a later one: about linear in
 * the members where few arcs overlap, instead of testing every pair. On an open polyline the
 * sweep's test is `meet`'s own (a later arc j meets an earlier i iff j₀ ≤ i₁ + gap); on a
 * closed one it searches UNITE_SLACK × length further, which holds `meet`'s rounding. Arcs that
 * are not finite numbers, and groups of up to `allPairsUpTo` members, are tested pair by pair.
 * The groups are those of testing every pair: union–find over the same links. Bounded: null
 * (and `work.undecided` counted) when the sweep would look at more than {@link uniteBudget}(k)
 * candidates, or the pair-by-pair test of non-finite arcs at more pairs than that.
 */
export function unite(
  g: readonly Member[], linked: (n: number, q: number) => boolean,
  arcs: readonly Interval[], gap: number, length: number, closed: boolean,
  allPairsUpTo: number, work?: ContactWork,
): number[][] | null {
  const k = g.length;
  const budget = uniteBudget(k);
  let scans = 0;
  const parent = g.map((_, n) => n);
  const find = (n: number): number => {
    while (parent[n] !== n) n = parent[n] = parent[parent[n]];
    return n;
  };
  let links = 0;
  /** Links n < q if they may be linked and are not joined yet. */
  const join = (n: number, q: number) => {
    if (!g[n][2] && !g[q][2]) return;
    links++;
    if (find(n) !== find(q) && linked(n, q)) parent[find(q)] = find(n);
  };
  let finite = true;
  for (const [a, b] of arcs) if (!(Number.isFinite(a) && Number.isFinite(b))) finite = false;
  if (k <= allPairsUpTo || !finite) {
    // Arcs that are not finite force this path whatever k is: bounded too. (Groups of up to
    // allPairsUpTo are not: the default is 24, and the tests' reference, Infinity, must be exact.)
    if (k > allPairsUpTo && (k * (k - 1)) / 2 > budget) return over(work, links);
    for (let n = 0; n < k; n++) for (let q = n + 1; q < k; q++) join(n, q);
  } else {
    const pad = closed ? gap + UNITE_SLACK * length + 64 * Number.MIN_VALUE : gap;
    const m = closed ? 2 * k : k;
    const lo = new Float64Array(m), hi = new Float64Array(m);
    const entries: number[] = [];
    for (let n = 0; n < k; n++) {
      lo[n] = arcs[n][0];
      hi[n] = arcs[n][1];
      entries.push(n);
    }
    for (let n = 0; closed && n < k; n++) {
      lo[k + n] = arcs[n][0] + length;
      hi[k + n] = arcs[n][1] + length;
      entries.push(k + n);
    }
    // (Members come in edge order, so their arcs are nearly sorted: runs for the merge sort.)
    entries.sort((a, b) => lo[a] - lo[b]);
    // The entries seen whose arc may still meet a later one (end + pad ≥ the later start).
    const active: number[] = [];
    for (const a of entries) {
      const start = lo[a], n = a % k;
      let kept = 0;
      if ((scans += active.length) > budget) return over(work, links);
      for (let r = 0; r < active.length; r++) {
        const b = active[r];
        if (hi[b] + pad < start) continue;
        active[kept++] = b;
        const q = b % k;
        if (q < n) join(q, n);
        else if (q > n) join(n, q);
      }
      active.length = kept;
      active.push(a);
    }
  }
  if (work) work.links += links;
  const byRoot = new Map<number, number[]>();
  for (let n = 0; n < k; n++) {
    const r = find(n);
    const list = byRoot.get(r);
    if (list) list.push(n);
    else byRoot.set(r, [n]);
  }
  return [...byRoot.values()];
}

/**
 * The most candidate pairs {@link unite}'s sweep looks at for k members: 16 per member, at
 * least 2²⁰ (a few milliseconds). Outlines never come near it (an edge is close to a few others: no frame of the bench
 * corpus has a group of more than 24 close pairs, which are tested pair by pair); it is reached
 * where a contour lies on itself in a pile of overlapping edges, e.g. a zigzag of a thousand
 * teeth a unit apart at the τ of a shape a million units wide (128,000 close pairs, whose runs
 * took minutes per frame to find). 400 seeded random walks of 40–200 unit steps, piled on
 * themselves at τ up to 1.5 steps (test/analyze/contacts-search.test.ts), never reach it.
 */
export function uniteBudget(k: number): number {
  return Math.max(2 ** 20, 16 * k);
}

/** unite's result when its budget is spent: the work done so far is recorded, and no groups. */
function over(work: ContactWork | undefined, links: number): null {
  if (work) {
    work.links += links;
    work.undecided = (work.undecided ?? 0) + 1;
  }
  return null;
}

/** The arc-length interval of edge e within τ of edge f. */
function stretch(soup: SegmentSoup, e: number, f: number, tolerance: number): Interval {
  const [u0, u1] = contactInterval(soup, e, f, tolerance);
  const len = soup.arcEnd[e] - soup.arcStart[e];
  return [soup.arcStart[e] + u0 * len, soup.arcStart[e] + u1 * len];
}

/** The interval with its start in [0, L) on a closed polyline (unchanged on an open one). */
function normal(i: Interval, length: number, closed: boolean): Interval {
  if (!closed) return [i[0], i[1]];
  const s = ((i[0] % length) + length) % length;
  return [s, s + (i[1] - i[0])];
}

/**
 * The parameters u ∈ [u₀, u₁] ⊂ [0, 1] of edge e where it is within τ of edge f: the line of e
 * cut by the capsule of radius τ around f (the union of a slab and two disks: convex, so the
 * cut is one interval), each piece solved in closed form. τ is taken at least 1e-12 of the
 * edges' lengths, which absorbs rounding (and makes τ = 0 usable). Should the cut miss [0, 1]
 * (a contact decided within rounding of τ), the nearest parameter is returned as [u, u].
 */
function contactInterval(soup: SegmentSoup, e: number, f: number, tolerance: number): [number, number] {
  const { x0, y0, x1, y1 } = soup;
  const ax = x0[e], ay = y0[e], ux = x1[e] - ax, uy = y1[e] - ay;
  const px = x0[f], py = y0[f], vx = x1[f] - px, vy = y1[f] - py;
  const uu = ux * ux + uy * uy, vv = vx * vx + vy * vy;
  const t = Math.max(tolerance, 1e-12 * (Math.sqrt(uu) + Math.sqrt(vv)));
  let lo = Infinity, hi = -Infinity;
  const take = (a: number, b: number) => {
    if (a <= b) {
      lo = Math.min(lo, a);
      hi = Math.max(hi, b);
    }
  };
  // Disks of radius t around both end points of f: |a + u·U − q|² ≤ t².
  const disk = (qx: number, qy: number) => {
    const wx = ax - qx, wy = ay - qy;
    const half = ux * wx + uy * wy, c = wx * wx + wy * wy - t * t;
    const disc = half * half - uu * c;
    if (disc >= 0) {
      const r = Math.sqrt(disc);
      take((-half - r) / uu, (-half + r) / uu);
    }
  };
  disk(px, py);
  disk(px + vx, py + vy);
  // The slab: projection onto f within [0, 1] and distance to f's line at most t.
  if (vv > 0) {
    const wx = ax - px, wy = ay - py;
    const len = Math.sqrt(vv);
    const [s0, s1] = linear((wx * vx + wy * vy) / vv, (ux * vx + uy * vy) / vv, 0, 1);
    const [c0, c1] = linear((wx * vy - wy * vx) / len, (ux * vy - uy * vx) / len, -t, t);
    take(Math.max(s0, c0), Math.min(s1, c1));
  }
  lo = Math.max(lo, 0);
  hi = Math.min(hi, 1);
  if (lo <= hi) return [lo, hi];
  // Missed: the nearest of the candidate parameters (the ends, the feet of f's end points).
  let best = 0, bestD = Infinity;
  for (const [qx, qy] of [[px, py], [px + vx, py + vy]]) {
    const u = Math.min(1, Math.max(0, ((qx - ax) * ux + (qy - ay) * uy) / uu));
    for (const c of [0, 1, u]) {
      const d = pointSegmentDistanceSquared(ax + c * ux, ay + c * uy, px, py, px + vx, py + vy);
      if (d < bestD) {
        bestD = d;
        best = c;
      }
    }
  }
  return [best, best];
}

/** The u with lo ≤ α + β·u ≤ hi, as an interval (empty when its start exceeds its end). */
function linear(alpha: number, beta: number, lo: number, hi: number): [number, number] {
  if (beta === 0) return alpha >= lo && alpha <= hi ? [-Infinity, Infinity] : [Infinity, -Infinity];
  const a = (lo - alpha) / beta, b = (hi - alpha) / beta;
  return a <= b ? [a, b] : [b, a];
}

/** Whether two arc intervals of a polyline of length L overlap or lie within `gap` of each other. */
export function meet(i: Interval, j: Interval, gap: number, length: number, closed: boolean): boolean {
  if (!closed) return i[0] <= j[1] + gap && j[0] <= i[1] + gap;
  const m = (x: number) => ((x % length) + length) % length;
  return m(j[0] - i[0]) <= i[1] - i[0] + gap || m(i[0] - j[0]) <= j[1] - j[0] + gap ||
    m(j[0] - i[1]) <= gap || m(i[0] - j[1]) <= gap;
}

/** Whether two arc intervals of a polyline of length L overlap. */
function overlaps(i: Interval, j: Interval, length: number, closed: boolean): boolean {
  return meet(i, j, 0, length, closed);
}

/**
 * The smallest arc interval holding every interval: their span on an open polyline; on a closed
 * one the complement of the largest gap between them. Null when they cover a closed polyline.
 */
function hull(intervals: readonly Interval[], length: number, closed: boolean): Interval | null {
  if (!closed) {
    // Math.min / Math.max folded (the same values, NaN and −0 included) without spreading a
    // long list into arguments.
    let lo = Infinity, hi = -Infinity;
    for (const x of intervals) {
      lo = Math.min(lo, x[0]);
      hi = Math.max(hi, x[1]);
    }
    return [lo, hi];
  }
  const norm = intervals.map(([a, b]): Interval => {
    const s = ((a % length) + length) % length;
    return [s, s + (b - a)];
  }).sort((x, y) => x[0] - y[0]);
  // Merge overlapping intervals (in increasing start order).
  const merged: Interval[] = [];
  for (const [a, b] of norm) {
    const last = merged[merged.length - 1];
    if (last && a <= last[1]) last[1] = Math.max(last[1], b);
    else merged.push([a, b]);
  }
  // The gap after each merged interval, the last one wrapping to the first.
  let widest = -Infinity, at = 0;
  for (let k = 0; k < merged.length; k++) {
    const next = k + 1 < merged.length ? merged[k + 1][0] : merged[0][0] + length;
    const gap = next - merged[k][1];
    if (gap > widest) {
      widest = gap;
      at = k;
    }
  }
  if (!(widest > 0)) return null;
  const startAt = (at + 1) % merged.length;
  const lo = merged[startAt][0];
  let hi = merged[at][1];
  while (hi < lo) hi += length;
  return [lo, hi];
}

/**
 * The shortest stretch [start, start + count) of edges (cyclic for a closed polyline of m
 * edges) that holds every index.
 */
function coverRange(indices: readonly number[], m: number, closed: boolean): [number, number] {
  const u = [...new Set(indices)].sort((a, b) => a - b);
  if (!closed) return [u[0], u[u.length - 1] - u[0] + 1];
  // The stretch starts after the largest cyclic gap between used indices.
  let gap = u[0] + m - u[u.length - 1], at = 0;
  for (let k = 1; k < u.length; k++) {
    if (u[k] - u[k - 1] > gap) {
      gap = u[k] - u[k - 1];
      at = k;
    }
  }
  return [u[at], m - gap + 1];
}

/** Local index of the edge of polyline p at arc length a (0 ≤ a ≤ its length). */
function edgeAtArc(soup: SegmentSoup, p: number, a: number): number {
  const f = soup.first[p], m = soup.first[p + 1] - f;
  let lo = 0, hi = m - 1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (soup.arcStart[f + mid] <= a) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

/** The point of polyline p at arc length a. */
function pointAtArc(soup: SegmentSoup, p: number, a: number): Point {
  const e = soup.first[p] + edgeAtArc(soup, p, a);
  const len = soup.arcEnd[e] - soup.arcStart[e];
  const u = Math.min(1, Math.max(0, (a - soup.arcStart[e]) / len));
  return [soup.x0[e] + u * (soup.x1[e] - soup.x0[e]), soup.y0[e] + u * (soup.y1[e] - soup.y0[e])];
}

/** The intersection point of the lines of edges e and f (which cross). */
function intersection(soup: SegmentSoup, e: number, f: number): Point {
  const { x0, y0, x1, y1 } = soup;
  const ux = x1[e] - x0[e], uy = y1[e] - y0[e];
  const vx = x1[f] - x0[f], vy = y1[f] - y0[f];
  const den = ux * vy - uy * vx;
  const s = den !== 0 ? ((x0[f] - x0[e]) * vy - (y0[f] - y0[e]) * vx) / den : 0.5;
  const t = s < 0 ? 0 : s > 1 ? 1 : s;
  return [x0[e] + t * ux, y0[e] + t * uy];
}

/** A point where edges e and f come closest: the midpoint between the nearest end point and its foot. */
function closestPoint(soup: SegmentSoup, e: number, f: number): Point {
  const { x0, y0, x1, y1 } = soup;
  const cand: Array<[number, number, number, number, number, number]> = [
    [x0[e], y0[e], x0[f], y0[f], x1[f], y1[f]],
    [x1[e], y1[e], x0[f], y0[f], x1[f], y1[f]],
    [x0[f], y0[f], x0[e], y0[e], x1[e], y1[e]],
    [x1[f], y1[f], x0[e], y0[e], x1[e], y1[e]],
  ];
  let best = Infinity;
  let point: Point = [x0[e], y0[e]];
  for (const [px, py, ax, ay, bx, by] of cand) {
    const ux = bx - ax, uy = by - ay;
    const uu = ux * ux + uy * uy;
    let s = uu > 0 ? ((px - ax) * ux + (py - ay) * uy) / uu : 0;
    s = s < 0 ? 0 : s > 1 ? 1 : s;
    const qx = ax + s * ux, qy = ay + s * uy;
    const d = (px - qx) ** 2 + (py - qy) ** 2;
    if (d < best) {
      best = d;
      point = [(px + qx) / 2, (py + qy) / 2];
    }
  }
  return point;
}
