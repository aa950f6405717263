// A shape from its cubic contours: signed areas and nesting (depth, parent) by containment.
// Reference: the containment nesting that FontForge's "Correct Direction" command also computes.

import type { Contour, CubicContour, FillRule, Shape } from './types.js';
import type { Polyline } from './polyline.js';
import { signedArea } from './signed-area.js';
import { flattenContour } from './flatten-contour.js';
import { windingNumber } from './winding-number.js';
import { DEFAULT_FLATNESS_FRACTION } from './contains-point.js';
import { boundsExtent, controlBounds, type Bounds } from './control-bounds.js';
import { BlendInputError } from './blend-input-error.js';

/** Count limits of {@link buildShape}: contours, and cubic segments over all of them. */
export interface ShapeLimits {
  readonly contours?: number;
  readonly segments?: number;
}

/**
 * The limits of shapes read from untrusted input before blend() sees them (shapeFromPathData's
 * default, the CLI's readers): twice blend()'s default limits (200 contours, 10,000 segments,
 * src/blend/blend-options.ts), which leaves room for overlapping parts that uniting merges. The
 * nesting below is quadratic in contours: at these limits its worst case (400 nested circles)
 * takes about a second, where 80,000 tiny squares took 30 s.
 */
export const READ_LIMITS: Required<ShapeLimits> = { contours: 400, segments: 20_000 };

/**
 * How many points of a contour vote on whether another contour contains it. Sixteen points
 * spread along the contour outvote the few that may touch the other contour (icons often have
 * parts that share an edge or a vertex with their neighbours).
 */
const SAMPLE_COUNT = 16;

/**
 * Build a {@link Shape}: each contour with its signed area, nesting depth and parent.
 *
 *   area(i)   = signedArea(i)                        (exact, Green's theorem)
 *   j ⊃ i     ⇔ |area(j)| > |area(i)| and most sample points of i are inside j
 *   depth(i)  = #{ j ≠ i : j ⊃ i }
 *   parent(i) = the container of i with the smallest |area|, or −1
 *
 * Containment of contour i in contour j is decided on points of i itself (up to 16 vertices
 * of its flattening, spread along it), each tested against j by winding number (nonzero: a
 * contour that crosses itself contains the points it winds around). Contours of well-formed
 * glyphs and icons do not cross, so every such point answers the same. Points within twice
 * the flattening tolerance of j are ambiguous and do not vote, which makes contours that touch
 * (share an edge or a vertex) come out right; a majority of the remaining votes decides, and no
 * votes mean "not contained". Requiring j to be strictly larger in |area| makes containment
 * antisymmetric even for duplicated contours.
 *
 * Holes are the contours of odd depth (`isHole`). Under 'evenodd' that is exactly what
 * the renderer does. Under 'nonzero' an odd-depth contour cuts a hole only when it winds
 * opposite to its parent (the TrueType and CFF conventions, and most icon sets, do this);
 * the shape records the geometry and does not reorient anything.
 *
 * Open contours enclose nothing: they get area 0, depth 0 and parent −1, and never contain
 * another contour. (SVG rendering closes open subpaths when filling; close them first, with
 * `Z`, if that is the intent.)
 *
 * Cost: O(k² · (16 · v)) for k contours of v flattened vertices, with a bounding-box filter
 * that skips most pairs; flattening is O(v) per contour. With `limits`, k and the segments are
 * counted before anything else (see READ_LIMITS).
 *
 * @param contours - cubic contours, e.g. from `parsePath`; not modified (the returned contours
 *   share their readonly `points` arrays)
 * @param fillRule - the fill rule the shape is drawn with, stored on the result; 'nonzero' by default
 * @param limits - the most contours and cubic segments accepted [no limit]
 * @returns a new shape, contours in input order
 * @throws BlendInputError 'too-large' (path `contours` or `segments`) past a limit
 * @see Apple, TrueType Reference Manual, ch. 1 "Digitizing letterform designs" (contour
 *   direction: filled regions lie to the right of a contour, y up, so outlines run clockwise
 *   and holes counter-clockwise); W3C SVG 2, §13.4.2 (the fill-rule property).
 */
export function buildShape(contours: readonly CubicContour[], fillRule: FillRule = 'nonzero', limits: ShapeLimits = {}): Shape {
  const k = contours.length;
  checkLimits(contours, limits);
  const all: number[] = [];
  for (const c of contours) for (const v of c.points) all.push(v);
  const extent = boundsExtent(controlBounds(all));
  const tolerance = extent > 0 ? DEFAULT_FLATNESS_FRACTION * extent : 1;
  const ambiguous = 2 * tolerance;

  const area: number[] = [];
  const polylines: Polyline[] = [];
  const bounds: Bounds[] = [];
  const absArea: number[] = [];
  for (const c of contours) {
    const a = signedArea(c);
    const pl = flattenContour(c, tolerance);
    area.push(a);
    absArea.push(Math.abs(a));
    polylines.push(pl);
    bounds.push(controlBounds(pl.vertices));
  }

  const depth = new Array<number>(k).fill(0);
  const parent = new Array<number>(k).fill(-1);
  // Each possible container's edges by height, made when it is first tested (EdgeStrips).
  const strips: Array<EdgeStrips | undefined> = new Array(k);
  for (let i = 0; i < k; i++) {
    if (!contours[i].closed) continue;
    const samples = samplePoints(polylines[i]);
    for (let j = 0; j < k; j++) {
      if (j === i || !contours[j].closed || !(absArea[j] > absArea[i])) continue;
      if (!boxContains(bounds[j], bounds[i], ambiguous)) continue;
      if (!isContainedIn(samples, (strips[j] ??= new EdgeStrips(polylines[j], bounds[j])), ambiguous)) continue;
      depth[i]++;
      if (parent[i] < 0 || absArea[j] < absArea[parent[i]]) parent[i] = j;
    }
  }

  const out: Contour[] = contours.map((c, i) => ({
    closed: c.closed,
    points: c.points,
    area: area[i],
    depth: depth[i],
    parent: parent[i],
  }));
  return { contours: out, fillRule };
}

/** Throws 'too-large' if the contours pass a limit (counted before any other work). */
function checkLimits(contours: readonly CubicContour[], limits: ShapeLimits): void {
  const maxContours = limits.contours ?? Infinity, maxSegments = limits.segments ?? Infinity;
  if (contours.length > maxContours) {
    throw new BlendInputError('too-large', 'contours', `${contours.length} contours, more than the limit of ${maxContours}`);
  }
  if (maxSegments === Infinity) return;
  let segments = 0;
  for (const c of contours) segments += (c.points.length - 2) / 6;
  if (segments > maxSegments) throw new BlendInputError('too-large', 'segments', `${segments} cubic segments, more than the limit of ${maxSegments}`);
}

/** Up to SAMPLE_COUNT vertices spread evenly along the polyline (closing repeat excluded). */
function samplePoints(pl: Polyline): number[] {
  const v = pl.vertices;
  let n = v.length / 2;
  if (pl.closed && n > 1 && v[0] === v[2 * n - 2] && v[1] === v[2 * n - 1]) n--;
  const m = Math.min(n, SAMPLE_COUNT);
  const out: number[] = [];
  for (let s = 0; s < m; s++) {
    const i = Math.floor((s * n) / m);
    out.push(v[2 * i], v[2 * i + 1]);
  }
  return out;
}

/**
 * Majority vote of the unambiguous samples; ties and no votes give false. The vote stops once the
 * samples left cannot change it (the same answer, in about half the work for nested contours).
 */
function isContainedIn(samples: readonly number[], container: EdgeStrips, ambiguous: number): boolean {
  let inside = 0, outside = 0;
  for (let s = 0; s + 1 < samples.length; s += 2) {
    const left = (samples.length - s) / 2;
    if (inside > outside + left) return true;
    if (outside >= inside + left) return false;
    const x = samples[s], y = samples[s + 1];
    if (container.isNear(x, y, ambiguous)) continue;
    if (container.winding(x, y) !== 0) inside++;
    else outside++;
  }
  return inside > outside;
}

/** Polylines with fewer vertices are tested edge by edge, without strips. */
const STRIP_MIN_VERTICES = 64;

/**
 * A closed polyline's edges sorted into horizontal strips by the heights they span, so that a
 * point's winding number and its nearness to the polyline test only the edges near its height:
 * about √n edges instead of n for a round contour of n vertices (nested circles, the slowest
 * case of the nesting, were quadratic in their vertices as well as in their number). Each answer
 * is exactly the plain loop's: every edge that can count is in the strips searched (strip
 * numbers grow with height, so an edge spanning a height is in that height's strip), and each
 * edge is tested with the same expression.
 */
class EdgeStrips {
  private readonly pl: Polyline;
  private readonly minY: number;
  private readonly height: number;
  /** Edge (start vertex) indices per strip, or null: test every edge. */
  private readonly strips: Int32Array[] | null;

  constructor(pl: Polyline, box: Bounds) {
    this.pl = pl;
    this.minY = box.minY;
    const n = pl.vertices.length / 2;
    const count = Math.ceil(Math.sqrt(n));
    this.height = (box.maxY - box.minY) / count;
    this.strips = n >= STRIP_MIN_VERTICES && this.height > 0 && Number.isFinite(this.height) ? this.fill(count) : null;
  }

  /** Strip of height y, clamped to the strips. */
  private stripOf(y: number, count: number): number {
    const s = Math.floor((y - this.minY) / this.height);
    return s < 0 ? 0 : s >= count ? count - 1 : s;
  }

  /** The strips, or null when tall edges would put more than 8n entries in them. */
  private fill(count: number): Int32Array[] | null {
    const v = this.pl.vertices;
    const n = v.length / 2;
    const lists: number[][] = Array.from({ length: count }, () => []);
    let entries = 0;
    for (let i = 0; i < n; i++) {
      const a = i === 0 ? n - 1 : i - 1; // the edge from vertex a to vertex i, as the loops run
      const y0 = Math.min(v[2 * a + 1], v[2 * i + 1]), y1 = Math.max(v[2 * a + 1], v[2 * i + 1]);
      const s1 = this.stripOf(y1, count);
      for (let s = this.stripOf(y0, count); s <= s1; s++) lists[s].push(i);
      entries += s1 - this.stripOf(y0, count) + 1;
      if (entries > 8 * n) return null;
    }
    return lists.map((l) => Int32Array.from(l));
  }

  /** windingNumber(pl, x, y), from the edges of y's strip. */
  winding(x: number, y: number): number {
    if (!this.strips) return windingNumber(this.pl, x, y);
    const v = this.pl.vertices;
    const n = v.length / 2;
    let wn = 0;
    for (const i of this.strips[this.stripOf(y, this.strips.length)]) {
      const a = i === 0 ? n - 1 : i - 1;
      const ax = v[2 * a], ay = v[2 * a + 1], bx = v[2 * i], by = v[2 * i + 1];
      if (ay <= y) {
        if (by > y && (bx - ax) * (y - ay) - (x - ax) * (by - ay) > 0) wn++;
      } else if (by <= y && (bx - ax) * (y - ay) - (x - ax) * (by - ay) < 0) {
        wn--;
      }
    }
    return wn;
  }

  /**
   * Whether (x, y) is within `d` of an edge: distanceToPolyline(pl, x, y) <= d, from the edges
   * of the strips within 2d of y (an edge farther in height is farther than d, rounding aside).
   */
  isNear(x: number, y: number, d: number): boolean {
    if (!this.strips) return distanceToPolyline(this.pl, x, y) <= d;
    const v = this.pl.vertices;
    const n = v.length / 2;
    const count = this.strips.length;
    let best = Infinity;
    for (let s = this.stripOf(y - 2 * d, count), last = this.stripOf(y + 2 * d, count); s <= last; s++) {
      for (const i of this.strips[s]) {
        const a = i === 0 ? n - 1 : i - 1;
        const d2 = edgeDistanceSquared(v[2 * a], v[2 * a + 1], v[2 * i], v[2 * i + 1], x, y);
        if (d2 < best) best = d2;
      }
    }
    return Math.sqrt(best) <= d;
  }
}

/** Squared distance from (x, y) to the edge (ax, ay)–(bx, by) (distanceToPolyline's expression). */
function edgeDistanceSquared(ax: number, ay: number, bx: number, by: number, x: number, y: number): number {
  const dx = bx - ax, dy = by - ay;
  const len2 = dx * dx + dy * dy;
  let t = len2 > 0 ? ((x - ax) * dx + (y - ay) * dy) / len2 : 0;
  t = t < 0 ? 0 : t > 1 ? 1 : t;
  const ex = ax + t * dx - x, ey = ay + t * dy - y;
  return ex * ex + ey * ey;
}

function boxContains(outer: Bounds, inner: Bounds, slack: number): boolean {
  return (
    inner.minX >= outer.minX - slack &&
    inner.minY >= outer.minY - slack &&
    inner.maxX <= outer.maxX + slack &&
    inner.maxY <= outer.maxY + slack
  );
}

/** Euclidean distance from (x, y) to the nearest edge of a closed polyline. */
function distanceToPolyline(pl: Polyline, x: number, y: number): number {
  const v = pl.vertices;
  const n = v.length / 2;
  let best = Infinity;
  let ax = v[2 * n - 2], ay = v[2 * n - 1];
  for (let i = 0; i < n; i++) {
    const bx = v[2 * i], by = v[2 * i + 1];
    const d2 = edgeDistanceSquared(ax, ay, bx, by, x, y);
    if (d2 < best) best = d2;
    ax = bx;
    ay = by;
  }
  return Math.sqrt(best);
}
