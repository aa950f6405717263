// Contacts between polylines resolved into crossings or touchings: does the one polyline pass
// through the other where they come within the tolerance, or only touch it?
// Reference: the entry/exit side test for overlapping or touching boundary runs used by polygon
// clippers, e.g. G. Greiner & K. Hormann, "Efficient clipping of arbitrary polygons", ACM TOG
// 17(2), 1998, and its degenerate-case extension by E. L. Foster, K. Hormann & R. T. Popa,
// "Clipping simple polygons with degenerate intersections", Computers & Graphics: X 2, 2019.

import type { Point } from '../shape/types.js';
import { sideOfChain } from './side-of-chain.js';
import type { SegmentSoup } from './segment-soup.js';
import type { Crossing } from './types.js';

/**
 * Vertices walked away from a contact run to find one that is clearly on one side of the other
 * polyline. Contacts are runs of at most a few edges, so a few steps always suffice when the
 * polylines do part; past this the contact counts as a touching.
 */
const MAX_WALK = 16;

/**
 * The crossings hidden in contacts: edge pairs that come within τ of each other without
 * crossing robustly (shared vertices, collinear overlaps, touching curves, crossings within τ
 * of a vertex).
 *
 * Contacts are grouped into runs: two contact pairs (e, f) and (e′, f′) of the same two
 * polylines belong together when e, e′ and f, f′ are equal or consecutive edges. A run covers
 * a stretch A of the first polyline and a stretch B of the second (for a polyline meeting itself:
 * its two stretches, which must not overlap). The polyline passes through the other at the run
 * iff it arrives on one side of B and leaves on the other:
 *
 *   crossing ⇔ side(entry of A) · side(exit of A) < 0,   side = {@link sideOfChain} relative to B
 *
 * where entry and exit are the vertices just before and after A, walked further away (up to 16
 * vertices) while they are within τ of B. A run that never parts from B on one end (the whole
 * contour touches, or the walk meets B itself) is a touching. B is extended by one edge on each
 * side when the polylines differ, so a vertex just past the contact is judged by the edges it
 * faces.
 *
 * Cost: O(contacts) with a hash map, plus O(|B| · walk) per run.
 *
 * @param soup - the edges
 * @param contacts - contact pairs [e, f, …] (e < f) from `closeSegmentPairs`
 * @param tolerance - τ ≥ 0, user units (the same as for `closeSegmentPairs`)
 * @returns one crossing per run that is crossed, in the order of the runs' first pairs
 */
export function resolveContacts(soup: SegmentSoup, contacts: readonly number[], tolerance: number): Crossing[] {
  const out: Crossing[] = [];
  if (contacts.length === 0) return out;
  const { owner, first, closed } = soup;
  // Group the pairs by the pair of polylines.
  const groups = new Map<string, number[]>();
  for (let k = 0; k < contacts.length; k += 2) {
    const key = `${owner[contacts[k]]},${owner[contacts[k + 1]]}`;
    const g = groups.get(key);
    if (g) g.push(k);
    else groups.set(key, [k]);
  }
  for (const g of groups.values()) {
    const pa = owner[contacts[g[0]]], pb = owner[contacts[g[0] + 1]];
    const fa = first[pa], fb = first[pb];
    const ma = first[pa + 1] - fa, mb = first[pb + 1] - fb;
    const ca = closed[pa] === 1, cb = closed[pb] === 1;
    // Union-find over the pairs, neighbours looked up by their local indices.
    const index = new Map<number, number>();
    g.forEach((k, n) => index.set((contacts[k] - fa) * mb + (contacts[k + 1] - fb), n));
    const parent = g.map((_, n) => n);
    const find = (n: number): number => {
      while (parent[n] !== n) n = parent[n] = parent[parent[n]];
      return n;
    };
    g.forEach((k, n) => {
      const i = contacts[k] - fa, j = contacts[k + 1] - fb;
      for (let di = -1; di <= 1; di++) {
        const i2 = wrap(i + di, ma, ca);
        if (i2 < 0) continue;
        for (let dj = -1; dj <= 1; dj++) {
          const j2 = wrap(j + dj, mb, cb);
          if (j2 < 0) continue;
          const other = index.get(i2 * mb + j2);
          if (other !== undefined) parent[find(other)] = find(n);
        }
      }
    });
    const runs = new Map<number, number[]>();
    g.forEach((_, n) => {
      const r = find(n);
      const list = runs.get(r);
      if (list) list.push(n);
      else runs.set(r, [n]);
    });
    for (const members of runs.values()) {
      const is = members.map((n) => contacts[g[n]] - fa);
      const js = members.map((n) => contacts[g[n] + 1] - fb);
      const [sa, na] = coverRange(is, ma, ca);
      const [sb, nb] = coverRange(js, mb, cb);
      const self = pa === pb;
      if (self && rangesOverlap(sa, na, sb, nb, ma)) continue;
      // B, extended by one edge each side for two different polylines.
      let s = sb, c = nb;
      if (!self) {
        if (cb) {
          if (c + 2 >= mb) { s = 0; c = mb; } else { s = (sb - 1 + mb) % mb; c = nb + 2; }
        } else {
          s = Math.max(0, sb - 1);
          c = Math.min(mb - 1, sb + nb) - s + 1;
        }
      }
      const side = (v: number) => {
        const [x, y] = vertexOf(soup, pa, v);
        return sideOfChain(soup, pb, s, c, x, y, tolerance, !self);
      };
      const walk = (v0: number, dir: 1 | -1): number => {
        for (let step = 0; step <= MAX_WALK; step++) {
          let v = v0 + dir * step;
          if (ca) v = ((v % ma) + ma) % ma;
          else if (v < 0 || v > ma) return 0;
          if (self && inRange(v, sb, nb + 1, ma)) return 0; // reached B itself
          const sd = side(v);
          if (sd !== 0) return sd;
        }
        return 0;
      };
      if (na >= ma) continue; // the whole polyline is in contact: a touching
      const entry = walk(sa, -1);
      if (entry === 0) continue;
      const exit = walk(sa + na, 1);
      if (exit === 0 || exit === entry) continue;
      const k = g[members[0]];
      out.push({ contours: [pa, pb], point: closestPoint(soup, contacts[k], contacts[k + 1]) });
    }
  }
  return out;
}

/** Local index i wrapped around a closed polyline of m edges, or −1 outside an open one. */
function wrap(i: number, m: number, closed: boolean): number {
  if (closed) return ((i % m) + m) % m;
  return i >= 0 && i < m ? i : -1;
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

/** Whether local index v is in the cyclic stretch [start, start + count) of a ring of m. */
function inRange(v: number, start: number, count: number, m: number): boolean {
  return (((v - start) % m) + m) % m < count;
}

function rangesOverlap(sa: number, na: number, sb: number, nb: number, m: number): boolean {
  for (let k = 0; k < na; k++) if (inRange((sa + k) % m, sb, nb, m)) return true;
  return false;
}

/** Local vertex v of polyline p: the start of edge v, or the end of the last edge for v = m. */
function vertexOf(soup: SegmentSoup, p: number, v: number): [number, number] {
  const f = soup.first[p], m = soup.first[p + 1] - f;
  if (v < m) return [soup.x0[f + v], soup.y0[f + v]];
  return [soup.x1[f + m - 1], soup.y1[f + m - 1]];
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
