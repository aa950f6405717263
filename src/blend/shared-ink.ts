// The ink both ends paint, kept still: where one shape is nearly the other plus or minus a part
// (wifi-off → wifi, bell → bell with a badge, mute → volume), a designer leaves what both draw
// where it is and animates only what differs. Here that common ink, A ∩ B under the nonzero
// rule, becomes contours of its own that do not move (from = to), drawn with the blend: under
// the nonzero fill outlines of one orientation paint their union, so every frame paints the
// common ink, whatever the moving parts do over it, and the ends paint exactly A and B
// (A ∩ B lies inside each). docs/design.md §6.8.
// Reference: polygon-clipping 0.15.7 (Martinez–Rueda–Feito sweep, robust predicates):
// intersection and union of polygons with holes; clipper-lib 6.4.2 (Angus Johnson's Clipper):
// polygon offsetting.

import ClipperLib from 'clipper-lib';
import polygonClipping from 'polygon-clipping';
import type { PairCorrespondence } from '../correspond/correspond-pair.js';
import { zeroWork } from '../work/work-breakdown.js';
import type { ContourPairing } from '../pair/pair-contours.js';
import { sharedLineRuns } from '../pair/shared-boundary.js';
import { prepareContour, type PreparedContour } from '../prepare/prepare-contour.js';
import { buildShape } from '../shape/build-shape.js';
import { boundsExtent, controlBounds } from '../shape/control-bounds.js';
import { flattenContour } from '../shape/flatten-contour.js';
import { paintedDepths } from '../shape/painted-depths.js';
import type { Contour, CubicContour, Shape } from '../shape/types.js';
import { lineToCubic } from '../svg/line-to-cubic.js';
import { encodePairs } from './encode-blend.js';
import type { BlendDocumentV1 } from '../format/types.js';
import { withPairs, type BlendPlan } from './plan-blend.js';

/** A contour of the common ink smaller than this share of the ends' smaller ink is dropped (boolean noise). */
const SLIVER = 1e-4;

/**
 * Flattening tolerance of the common ink, a fraction of the shapes' extent: its outline lies
 * within this of the ends' curves (a ten-thousandth: 0.0024 units of a 24-unit icon), and the
 * document's knot removal (§5.6) thins out the segments again.
 */
const FLATNESS = 2.5e-4;

type Ring = Array<[number, number]>;

/**
 * The common ink's rings are thinned to this fraction of the extent (Douglas–Peucker) before
 * they become contours: half the document's default knot-removal tolerance (DEFAULT_LEAN), which
 * thins them about as much afterwards anyway, at a fraction of the cost (every vertex is a span
 * to prepare, encode, remove knots from and test for crossings in every judged frame). The
 * common ink lies under the moving ink and inside both ends; an edge off by half a thousandth
 * of the extent is a fiftieth of a pixel of a 48-pixel icon.
 */
const SIMPLIFY = 5e-4;

/**
 * A closed ring (first point repeated last) with every vertex dropped that lies within `tol`
 * of the chord that replaces it and on the side of it away from the ring's region (Douglas–
 * Peucker, iterative; split at the vertex farthest from the first, so that both halves have two
 * fixed ends): the ring only ever gives up region, so the common ink it outlines stays inside
 * both ends and t = 0 and t = 1 paint no more than the inputs. `hole`: the region is outside
 * the ring. Rings of four points or fewer are kept.
 */
export function simplifyRing(ring: Ring, tol: number, hole = false): Ring {
  const n = ring.length - 1;
  if (n <= 4 || !(tol > 0)) return ring;
  // The region lies to the left of each edge when this is 1 (a counter-clockwise outline, a
  // clockwise hole), to the right when −1.
  let area2 = 0;
  for (let i = 0; i < n; i++) area2 += ring[i][0] * ring[i + 1][1] - ring[i + 1][0] * ring[i][1];
  const left = (area2 > 0) !== hole ? 1 : -1;
  const keep = new Uint8Array(n + 1);
  let far = 0, best = -1;
  for (let i = 1; i < n; i++) {
    const d = (ring[i][0] - ring[0][0]) ** 2 + (ring[i][1] - ring[0][1]) ** 2;
    if (d > best) { best = d; far = i; }
  }
  keep[0] = keep[far] = keep[n] = 1;
  const stack: Array<[number, number]> = [[0, far], [far, n]];
  while (stack.length > 0) {
    const [i, j] = stack.pop()!;
    const [ax, ay] = ring[i], [bx, by] = ring[j];
    const dx = bx - ax, dy = by - ay, len = Math.hypot(dx, dy);
    let worst = -1, at = -1;
    for (let k = i + 1; k < j; k++) {
      const px = ring[k][0] - ax, py = ring[k][1] - ay;
      // Signed: positive where the vertex lies on the region's side of the chord (dropping it
      // would add ink outside the region): such a vertex is never dropped.
      const side = left * (dx * py - dy * px);
      const d = len > 0 ? (side > 0 ? Infinity : -side / len) : Math.hypot(px, py);
      if (d > worst) { worst = d; at = k; }
    }
    if (at >= 0 && worst > tol) {
      keep[at] = 1;
      stack.push([i, at], [at, j]);
    }
  }
  const out: Ring = [];
  for (let i = 0; i <= n; i++) if (keep[i]) out.push(ring[i]);
  return out.length >= 4 ? out : ring;
}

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
  return failSoft(() => commonInk(A, B));
}

function commonInk(A: Shape, B: Shape): Shape | null {
  const r = regionsOf(A, B);
  if (!r) return null;
  const inkOf = (s: Shape) => Math.abs(s.contours.reduce((sum, c) => sum + c.area, 0));
  // Slivers where the two outlines nearly coincide paint nothing visible.
  const rings = polygonClipping.intersection(r.pa, r.pb).flatMap((polygon) => polygon.map((ring, k) => simplifyRing(ring, SIMPLIFY * r.extent, k > 0)));
  const shape = shapeOfRings(rings, SLIVER * Math.min(inkOf(A), inkOf(B)));
  return shape.contours.length > 0 ? shape : null;
}

/** Both shapes' painted regions as united polygons, with the extent and flattening tolerance they were made at. */
interface Regions {
  readonly extent: number;
  readonly tol: number;
  readonly pa: MultiPolygon;
  readonly pb: MultiPolygon;
}

/** regionsOf's results, per pair of shapes: the common ink and the pieces start from the same regions. */
const regionsCache = new WeakMap<Shape, WeakMap<Shape, Regions | null>>();

/**
 * The painted regions of two filled shapes (each painted contour with the holes just inside it,
 * flattened to FLATNESS × extent, united), or null when either is not filled under the nonzero
 * rule with closed contours only, or paints nothing. Made once per pair of shapes.
 */
function regionsOf(A: Shape, B: Shape): Regions | null {
  let byB = regionsCache.get(A);
  if (!byB) regionsCache.set(A, (byB = new WeakMap()));
  if (byB.has(B)) return byB.get(B)!;
  let r: Regions | null = null;
  if (A.fillRule === 'nonzero' && B.fillRule === 'nonzero' && A.contours.every((c) => c.closed) && B.contours.every((c) => c.closed)) {
    const all: number[] = [];
    for (const c of [...A.contours, ...B.contours]) for (const v of c.points) all.push(v);
    const extent = boundsExtent(controlBounds(all)) || 1;
    const tol = FLATNESS * extent;
    const pa = unite(polygonsOf(A, tol)), pb = unite(polygonsOf(B, tol));
    if (pa.length > 0 && pb.length > 0) r = { extent, tol, pa, pb };
  }
  byB.set(B, r);
  return r;
}

/** The ends cut into pieces of ink: what both paint, and what each paints alone. */
export interface InkPieces {
  /** The first end as pieces: the shared ink's contours first, then its own ink's. */
  readonly a: Shape;
  /** The second end: the shared ink's contours first (the same ones, in the same order), then its own. */
  readonly b: Shape;
  /** How many contours of each lead both shapes: the shared ink's. */
  readonly shared: number;
}

/**
 * Overlap of each end's own pieces onto the shared ink, a fraction of the extent: a piece that
 * only abutted the shared ink would leave a seam where antialiased edges meet; overlapping by a
 * fiftieth of the extent (half a pixel of a 24-pixel icon) the shared ink covers it.
 */
const SEAM_OVERLAP = 0.02;

/**
 * The ends as pieces of ink (docs/design.md §6.8): S = A ∩ B, and A's own ink A − B and B's own
 * B − A, each own piece grown into the shared ink by SEAM_OVERLAP × extent (Clipper's offset,
 * then cut back to its end's ink, so that the pieces still paint exactly the end; pieces thinner
 * than MIN_PIECE_WIDTH, where the outlines nearly coincide, dropped). Blended with every shared contour paired with its twin and every own
 * piece without partner, the shared ink stays still and what differs vanishes and appears in
 * place: a slash shrinks away where it is, a badge grows, a ring that opens into a C loses the
 * piece it opens at, with no line swelling on the way. Null where sharedInkShape is, or when
 * neither end has ink of its own.
 */
export function inkPieces(A: Shape, B: Shape): InkPieces | null {
  return failSoft(() => piecesOf(A, B));
}

function piecesOf(A: Shape, B: Shape): InkPieces | null {
  const common = commonInk(A, B);
  const r = regionsOf(A, B);
  if (!common || !r) return null;
  const { extent, tol, pa, pb } = r;
  const own = (p: MultiPolygon, q: MultiPolygon) => {
    // Pieces thinner than MIN_PIECE_WIDTH are where the two outlines nearly coincide: dropped before growing.
    const alone = polygonClipping.difference(p, q).filter((polygon) => widthOf(polygon[0]) >= extent * MIN_PIECE_WIDTH);
    const d = SEAM_OVERLAP * extent;
    const rings = d > 0 ? grownWithin(alone, p, d, tol) : alone.flatMap((polygon) => polygon);
    return shapeOfRings(rings, SLIVER * Math.abs(areaOf(q)));
  };
  const fa = own(pa, pb), fb = own(pb, pa);
  if (fa.contours.length + fb.contours.length === 0) return null;
  return { a: concatShapes(common, fa), b: concatShapes(common, fb), shared: common.contours.length };
}

type MultiPolygon = Ring[][];

/**
 * The result of a boolean step, or null where the polygon library gives up: polygon-clipping
 * 0.15.7 throws ("Unable to complete output ring …") on some near-coincident edges (Bootstrap
 * wifi-off → wifi). The step is an alternative of the guard; without it the guard keeps what it
 * has, and no library's error reaches the caller.
 */
function failSoft<T>(f: () => T | null): T | null {
  try {
    return f();
  } catch {
    return null;
  }
}

/** Own pieces thinner than this (2·area/perimeter, a fraction of the extent) are where the two outlines nearly coincide: dropped. */
const MIN_PIECE_WIDTH = 0.004;

/**
 * `pieces` grown by `d` (Clipper's polygon offset, round joins) and cut back to `within`
 * (Clipper's intersection under the nonzero rule), as rings: outer rings and holes by their
 * orientation. Coordinates are scaled to integers 1/tol per unit (Clipper works on integers).
 */
function grownWithin(pieces: MultiPolygon, within: MultiPolygon, d: number, tol: number): Ring[] {
  const k = 1 / tol;
  const toPaths = (mp: MultiPolygon): ClipperLib.Paths => mp.flatMap((polygon) => polygon.map((ring, i) => {
    const path = ring.map(([x, y]) => ({ X: Math.round(x * k), Y: Math.round(y * k) }));
    // Outer rings one way, holes the other, as Clipper reads orientation.
    if (ClipperLib.Clipper.Orientation(path) !== (i === 0)) path.reverse();
    return path;
  }));
  const grown: ClipperLib.Paths = [];
  const offset = new ClipperLib.ClipperOffset(2, 0.25 * d * k);
  offset.AddPaths(toPaths(pieces), ClipperLib.JoinType.jtRound, ClipperLib.EndType.etClosedPolygon);
  offset.Execute(grown, d * k);
  const clip = new ClipperLib.Clipper();
  clip.AddPaths(grown, ClipperLib.PolyType.ptSubject, true);
  clip.AddPaths(toPaths(within), ClipperLib.PolyType.ptClip, true);
  const out: ClipperLib.Paths = [];
  clip.Execute(ClipperLib.ClipType.ctIntersection, out, ClipperLib.PolyFillType.pftNonZero, ClipperLib.PolyFillType.pftNonZero);
  return out.map((path) => {
    const ring: Ring = path.map((pt) => [pt.X / k, pt.Y / k]);
    if (ring.length > 0) ring.push([ring[0][0], ring[0][1]]);
    return ring;
  });
}

function unite(polygons: Ring[][]): MultiPolygon {
  if (polygons.length === 0) return [];
  // One polygon (a glyph's outline and its counters, a ring) has nothing to unite with, and
  // the union was half the common ink's cost of a glyph pair. The boolean steps after this give
  // the same rings from it as from its union where its rings are simple (their output is made
  // from the region's boundary, not from the input's start points or turning: a seeded property
  // test in test/blend/shared-ink.test.ts), and the same region where a ring crosses itself.
  // Rings closed as the library's output is. The 461 benchmark documents are the same byte for
  // byte either way.
  if (polygons.length === 1) return [polygons[0].map((r) => [...r, r[0]])];
  return polygonClipping.union(polygons[0], ...polygons.slice(1));
}

/** Painted area of a multipolygon (outer rings minus holes, by the shoelace formula). */
function areaOf(mp: MultiPolygon): number {
  let sum = 0;
  for (const polygon of mp) {
    polygon.forEach((ring, k) => {
      let a = 0;
      for (let i = 1; i < ring.length; i++) a += ring[i - 1][0] * ring[i][1] - ring[i][0] * ring[i - 1][1];
      sum += (k === 0 ? 1 : -1) * Math.abs(a / 2);
    });
  }
  return sum;
}

/** 2·area/perimeter of a closed ring: the width of a band, the radius of a disc. */
function widthOf(r: Ring): number {
  let a = 0, per = 0;
  for (let i = 1; i < r.length; i++) {
    a += r[i - 1][0] * r[i][1] - r[i][0] * r[i - 1][1];
    per += Math.hypot(r[i][0] - r[i - 1][0], r[i][1] - r[i - 1][1]);
  }
  return per > 0 ? Math.abs(a) / per : 0;
}

/** Rings as a shape of closed contours, nested among themselves; contours under `floor` in area dropped. */
function shapeOfRings(rings: Ring[], floor: number): Shape {
  const contours = rings.filter((r) => r.length >= 4).map(ringContour);
  if (contours.length === 0) return { contours: [], fillRule: 'nonzero' };
  const shape = paintedDepths(buildShape(contours, 'nonzero'));
  const kept = shape.contours.filter((c) => Math.abs(c.area) > floor);
  return kept.length === shape.contours.length ? shape : paintedDepths(buildShape(kept, 'nonzero'));
}

/** Two shapes' contours as one shape, each keeping its own nesting (parents renumbered). */
function concatShapes(x: Shape, y: Shape): Shape {
  const n = x.contours.length;
  return { fillRule: 'nonzero', contours: [...x.contours, ...y.contours.map((c) => ({ ...c, parent: c.parent < 0 ? -1 : c.parent + n }))] };
}

/** A shape's painted region as polygons: each painted contour (even depth) with the holes just inside it. */
function polygonsOf(s: Shape, tol: number): Ring[][] {
  const ring = (i: number): Ring => {
    const v = flattenContour(s.contours[i], tol).vertices;
    const out: Ring = [];
    // On a power-of-two grid under a quarter of the flattening tolerance (integers and other
    // dyadic coordinates stay exact): the polygon library copes worse with vertices a rounding
    // error apart (near-coincident outlines of the two ends) than with shared ones.
    const grid = 2 ** Math.floor(Math.log2(tol / 4));
    const snap = (x: number) => Math.round(x / grid) * grid;
    for (let k = 0; k + 1 < v.length; k += 2) {
      const p: [number, number] = [snap(v[k]), snap(v[k + 1])];
      const q = out[out.length - 1];
      if (!q || q[0] !== p[0] || q[1] !== p[1]) out.push(p);
    }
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
  return { contours: runs.map(openLine), fillRule: 'nonzero' };
}

/** A run of samples as an open centre line of straight segments (a contour at depth 0). */
export function openLine(pts: ReadonlyArray<readonly [number, number]>): Contour {
  const points: number[] = [pts[0][0], pts[0][1]];
  for (let k = 1; k < pts.length; k++) lineToCubic(points, pts[k - 1][0], pts[k - 1][1], pts[k][0], pts[k][1]);
  return { closed: false, points, area: 0, depth: 0, parent: -1 };
}

/**
 * The correspondence of a contour with itself: knot i with knot i from the seam on, unit
 * diagonal moves, zero work (what the least-work search finds at its first start, without the
 * search: a still contour's lattice is its span count squared, the costliest part of laying a
 * common ink of many vertices).
 */
function identity(c: PreparedContour, maxRun: number): PairCorrespondence {
  const R = c.table.spanLength.length;
  const nodes = Array.from({ length: R + 1 }, (_, i) => [i, i] as const);
  const moves = Array.from({ length: R }, () => ({ dr: 1, dc: 1 }));
  return { startA: 0, startB: 0, nodes, moves, work: zeroWork(), stats: { starts: 1, tried: 1, pruned: 0, nodes: R + 1, maxRun } };
}

/**
 * The plan with the common ink laid under it: every contour of `common` paired with itself
 * (a still contour, `ink: 'shared'` in the document, its `source` its index in `common`), after
 * the plan's own pairs. An encoding; no search (identity).
 */
export function withSharedInk(under: { plan: BlendPlan; doc: BlendDocumentV1 }, common: Shape): { plan: BlendPlan; doc: BlendDocumentV1 } {
  const plan = under.plan;
  const still = stillPairs(common, plan.settings.maxRun);
  // The plan's own pairs are encoded already (a still pair adds no work to the document's).
  const next = withPairs(plan, [...plan.pairs, ...still]);
  return { plan: next, doc: { ...under.doc, contours: [...under.doc.contours, ...encodePairs(plan, still)] } };
}

/**
 * The common ink's contours as still pairs (each paired with itself), made once per common ink
 * and run bound: the guard lays the same ink under several candidates, and the same pairs let
 * the encoding of one serve them all (encode-blend.ts).
 */
function stillPairs(common: Shape, maxRun: number): ContourPairing[] {
  const hit = stills.get(common);
  if (hit && hit.maxRun === maxRun) return hit.pairs;
  const pairs: ContourPairing[] = common.contours.map((c, k) => {
    const a: PreparedContour = prepareContour(c, k, 0);
    const corr = identity(a, maxRun);
    return { a, b: a, corr, work: corr.work, ink: 'shared' as const };
  });
  stills.set(common, { maxRun, pairs });
  return pairs;
}

const stills = new WeakMap<Shape, { maxRun: number; pairs: ContourPairing[] }>();
