// The ink both ends paint, kept still: where one shape is nearly the other plus or minus a part
// (wifi-off → wifi, bell → bell with a badge, mute → volume), a designer leaves what both draw
// where it is and animates only what differs. Here that common ink, A ∩ B under the nonzero
// rule, becomes contours of its own that do not move (from = to), drawn with the blend: under
// the nonzero fill outlines of one orientation paint their union, so every frame paints the
// common ink, whatever the moving parts do over it, and the ends paint exactly A and B
// (A ∩ B lies inside each). docs/design.md §6.8.
// Reference: polygon-clipping 0.15.7 (Martinez–Rueda–Feito sweep, robust predicates):
// intersection and union of polygons with holes.

import polygonClipping from 'polygon-clipping';
import { correspondPair } from '../correspond/correspond-pair.js';
import type { ContourPairing } from '../pair/pair-contours.js';
import { sharedLineRuns } from '../pair/shared-boundary.js';
import { prepareContour, type PreparedContour } from '../prepare/prepare-contour.js';
import { buildShape } from '../shape/build-shape.js';
import { boundsExtent, controlBounds } from '../shape/control-bounds.js';
import { flattenContour } from '../shape/flatten-contour.js';
import { paintedDepths } from '../shape/painted-depths.js';
import type { CubicContour, Shape } from '../shape/types.js';
import { lineToCubic } from '../svg/line-to-cubic.js';
import { encodeBlend } from './encode-blend.js';
import { withPairs, type BlendPlan } from './plan-blend.js';

/** A contour of the common ink smaller than this share of the ends' smaller ink is dropped (boolean noise). */
const SLIVER = 1e-4;

/**
 * Flattening tolerance of the common ink, a fraction of the shapes' extent: its outline lies
 * within this of the ends' curves (a ten-thousandth: 0.0024 units of a 24-unit icon), and the
 * document's knot removal (§5.6) thins out the segments again.
 */
const FLATNESS = 1e-4;

type Ring = Array<[number, number]>;

/**
 * The common ink of two filled shapes, A ∩ B, as a shape of its own (its outlines and holes,
 * nested among themselves): null when either shape is not filled under the nonzero rule with
 * closed contours only (under even-odd, parts that overlap cut holes, so ink cannot be laid
 * over ink), or the two share no ink.
 *
 * Each shape's painted region is its outlines (even depth, as painted: paintedDepths) with the
 * holes just inside them, flattened to FLATNESS × extent; polygon-clipping unites each shape's
 * polygons and intersects the two. Polygons, not curves: the common ink is drawn under the
 * blend and inside both ends, where a ten-thousandth of the extent is far below a pixel.
 */
export function sharedInkShape(A: Shape, B: Shape): Shape | null {
  if (A.fillRule !== 'nonzero' || B.fillRule !== 'nonzero') return null;
  if (!A.contours.every((c) => c.closed) || !B.contours.every((c) => c.closed)) return null;
  const all: number[] = [];
  for (const c of [...A.contours, ...B.contours]) for (const v of c.points) all.push(v);
  const tol = FLATNESS * (boundsExtent(controlBounds(all)) || 1);
  const pa = polygonsOf(A, tol), pb = polygonsOf(B, tol);
  if (pa.length === 0 || pb.length === 0) return null;
  const common = polygonClipping.intersection(polygonClipping.union(pa[0], ...pa.slice(1)), polygonClipping.union(pb[0], ...pb.slice(1)));
  const inkOf = (s: Shape) => Math.abs(s.contours.reduce((sum, c) => sum + c.area, 0));
  const floor = SLIVER * Math.min(inkOf(A), inkOf(B));
  const contours: CubicContour[] = [];
  for (const polygon of common) for (const ring of polygon) if (ring.length >= 4) contours.push(ringContour(ring as Ring));
  if (contours.length === 0) return null;
  const shape = paintedDepths(buildShape(contours, 'nonzero'));
  // Slivers where the two outlines nearly coincide paint nothing visible.
  const kept = shape.contours.filter((c) => Math.abs(c.area) > floor);
  if (kept.length === 0) return null;
  return kept.length === shape.contours.length ? shape : paintedDepths(buildShape(kept, 'nonzero'));
}

/** A shape's painted region as polygons: each painted contour (even depth) with the holes just inside it. */
function polygonsOf(s: Shape, tol: number): Ring[][] {
  const ring = (i: number): Ring => {
    const v = flattenContour(s.contours[i], tol).vertices;
    const out: Ring = [];
    for (let k = 0; k + 1 < v.length; k += 2) out.push([v[k], v[k + 1]]);
    return out;
  };
  const polygons: Ring[][] = [];
  s.contours.forEach((c, i) => {
    if (c.depth % 2 !== 0) return;
    const outer = ring(i);
    if (outer.length < 4) return;
    const holes = s.contours.flatMap((h, j) => (h.parent === i && h.depth === c.depth + 1 ? [ring(j)] : [])).filter((r) => r.length >= 4);
    polygons.push([outer, ...holes]);
  });
  return polygons;
}

/** A closed ring (first point repeated last) as a closed contour of straight segments. */
function ringContour(ring: Ring): CubicContour {
  const points: number[] = [ring[0][0], ring[0][1]];
  for (let k = 1; k < ring.length; k++) lineToCubic(points, ring[k - 1][0], ring[k - 1][1], ring[k][0], ring[k][1]);
  const n = points.length;
  if (points[n - 2] !== points[0] || points[n - 1] !== points[1]) lineToCubic(points, points[n - 2], points[n - 1], points[0], points[1]);
  return { closed: true, points };
}

/**
 * The common ink of two stroked shapes (centre lines, at depth 0) as still lines of their own:
 * the runs of centre line both shapes draw (sharedLineRuns), each an open contour of straight
 * segments through samples every 0.5 % of the extent (knot removal, §5.6, thins them out when
 * the document is encoded). Null when nothing is shared.
 */
export function sharedLineShape(A: readonly PreparedContour[], B: readonly PreparedContour[], extent: number): Shape | null {
  const runs = sharedLineRuns(A, B, extent);
  if (runs.length === 0) return null;
  const contours = runs.map((pts) => {
    const points: number[] = [pts[0][0], pts[0][1]];
    for (let k = 1; k < pts.length; k++) lineToCubic(points, pts[k - 1][0], pts[k - 1][1], pts[k][0], pts[k][1]);
    return { closed: false, points, area: 0, depth: 0, parent: -1 };
  });
  return { contours, fillRule: 'nonzero' };
}

/**
 * The plan with the common ink laid under it: every contour of `common` paired with itself
 * (a still contour, marked `shared` in the document, its `source` its index in `common`), after
 * the plan's own pairs. An encoding and one search per contour of the common ink (a contour against itself:
 * zero work, found at the first start).
 */
export function withSharedInk(plan: BlendPlan, common: Shape): { plan: BlendPlan; doc: ReturnType<typeof encodeBlend> } {
  const still: ContourPairing[] = common.contours.map((c, k) => {
    const a: PreparedContour = prepareContour(c, k, 0);
    const b: PreparedContour = prepareContour(c, k, 0);
    const corr = correspondPair(a, b, plan.settings);
    return { a, b, corr, work: corr.work, shared: true };
  });
  const next = withPairs(plan, [...plan.pairs, ...still]);
  return { plan: next, doc: encodeBlend(next) };
}
