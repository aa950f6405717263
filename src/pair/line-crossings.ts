// Where two drawings' lines cross, both paint the same spot: a hollow chevron turned the other
// way crosses its old self at a few points, a check crosses the X it becomes. Pinning each such
// point to itself (anchors, docs/design.md §4.7) keeps it still while the lines turn about it,
// as a designer flips a chevron through a flat bar instead of spinning it (docs/design.md §6.9).

import type { AnchorPoints } from './anchored-pairs.js';
import { flattenContour } from '../shape/flatten-contour.js';
import type { CubicContour } from '../shape/types.js';

/** Flattening tolerance, as a fraction of the drawings' extent. */
const FLATNESS = 1e-3;
/** Crossings of one pair of lines closer than this (fraction of the extent) count once (a tangency, a crossing at a joint). */
const MERGE = 0.02;
/** Most segment pairs tested (beyond it no crossings are looked for: lines of icon size have a few thousand). */
const MAX_TESTS = 4e5;

/**
 * Anchors pinning the crossings of A's lines with B's lines to themselves. Each line of A is
 * given at most one line of B (anchors pair their contours): the pairs of lines of the same kind
 * (open or closed) that cross most often are taken first (ties by index), and every crossing of
 * a taken pair becomes an anchor from the point to itself. Empty when nothing crosses, when
 * there are more than `limit` such points, or the lines are too many to test (MAX_TESTS).
 *
 * Cost: O(segments of A × segments of B) segment tests, bounded by MAX_TESTS.
 *
 * @param extent - the drawings' extent (their box's larger side), for the tolerances
 * @param limit - most anchors (the blend's `limits.anchors`)
 */
export function crossingAnchors(A: readonly CubicContour[], B: readonly CubicContour[], extent: number, limit: number): AnchorPoints[] {
  if (!(extent > 0)) return [];
  const flat = (c: CubicContour) => flattenContour(c, extent * FLATNESS).vertices;
  const fa = A.map(flat), fb = B.map(flat);
  const segs = (v: ArrayLike<number>) => Math.max(0, v.length / 2 - 1);
  let tests = 0;
  for (const u of fa) for (const v of fb) tests += segs(u) * segs(v);
  if (tests > MAX_TESTS) return [];
  const merge = (extent * MERGE) ** 2;
  /** Crossings per pair of lines, keyed i·|B| + j. */
  const found = new Map<number, Array<[number, number]>>();
  for (let i = 0; i < A.length; i++) {
    for (let j = 0; j < B.length; j++) {
      if (A[i].closed !== B[j].closed) continue;
      const points: Array<[number, number]> = [];
      const P = fa[i], Q = fb[j];
      for (let m = 0; m + 3 < P.length; m += 2) {
        const x1 = P[m], y1 = P[m + 1], x2 = P[m + 2], y2 = P[m + 3];
        for (let n = 0; n + 3 < Q.length; n += 2) {
          const x3 = Q[n], y3 = Q[n + 1], x4 = Q[n + 2], y4 = Q[n + 3];
          const d = (x2 - x1) * (y4 - y3) - (y2 - y1) * (x4 - x3);
          if (d === 0) continue;
          const s = ((x3 - x1) * (y4 - y3) - (y3 - y1) * (x4 - x3)) / d;
          const r = ((x3 - x1) * (y2 - y1) - (y3 - y1) * (x2 - x1)) / d;
          // Half-open on both segments, so a crossing at a shared vertex counts once.
          if (!(s >= 0 && s < 1 && r >= 0 && r < 1)) continue;
          const x = x1 + s * (x2 - x1), y = y1 + s * (y2 - y1);
          if (points.some(([px, py]) => (px - x) ** 2 + (py - y) ** 2 < merge)) continue;
          points.push([x, y]);
        }
      }
      if (points.length > 0) found.set(i * B.length + j, points);
    }
  }
  const order = [...found].sort((x, y) => y[1].length - x[1].length || x[0] - y[0]);
  const usedA = new Set<number>(), usedB = new Set<number>();
  const out: AnchorPoints[] = [];
  for (const [key, points] of order) {
    const i = Math.floor(key / B.length), j = key - i * B.length;
    if (usedA.has(i) || usedB.has(j)) continue;
    usedA.add(i);
    usedB.add(j);
    for (const p of points) out.push({ from: p, to: p });
  }
  return out.length <= limit ? out : [];
}
