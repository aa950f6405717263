// A shape from its cubic contours: signed areas and nesting (depth, parent) by containment.
// Reference: the containment nesting that FontForge's "Correct Direction" command also computes.

import type { Contour, CubicContour, FillRule, Shape } from './types.js';
import type { Polyline } from './polyline.js';
import { signedArea } from './signed-area.js';
import { flattenContour } from './flatten-contour.js';
import { windingNumber } from './winding-number.js';
import { DEFAULT_FLATNESS_FRACTION } from './contains-point.js';
import { boundsExtent, controlBounds, type Bounds } from './control-bounds.js';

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
 * that skips most pairs; flattening is O(v) per contour.
 *
 * @param contours - cubic contours, e.g. from `parsePath`; not modified (the returned contours
 *   share their readonly `points` arrays)
 * @param fillRule - the fill rule the shape is drawn with, stored on the result; 'nonzero' by default
 * @returns a new shape, contours in input order
 * @see Apple, TrueType Reference Manual, ch. 1 "Digitizing letterform designs" (contour
 *   direction: filled regions lie to the right of a contour, y up, so outlines run clockwise
 *   and holes counter-clockwise); W3C SVG 2, §13.4.2 (the fill-rule property).
 */
export function buildShape(contours: readonly CubicContour[], fillRule: FillRule = 'nonzero'): Shape {
  const k = contours.length;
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
  for (let i = 0; i < k; i++) {
    if (!contours[i].closed) continue;
    const samples = samplePoints(polylines[i]);
    for (let j = 0; j < k; j++) {
      if (j === i || !contours[j].closed || !(absArea[j] > absArea[i])) continue;
      if (!boxContains(bounds[j], bounds[i], ambiguous)) continue;
      if (!isContainedIn(samples, polylines[j], ambiguous)) continue;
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

/** Majority vote of the unambiguous samples; ties and no votes give false. */
function isContainedIn(samples: readonly number[], pl: Polyline, ambiguous: number): boolean {
  let inside = 0, outside = 0;
  for (let s = 0; s + 1 < samples.length; s += 2) {
    const x = samples[s], y = samples[s + 1];
    if (distanceToPolyline(pl, x, y) <= ambiguous) continue;
    if (windingNumber(pl, x, y) !== 0) inside++;
    else outside++;
  }
  return inside > outside;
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
    const dx = bx - ax, dy = by - ay;
    const len2 = dx * dx + dy * dy;
    let t = len2 > 0 ? ((x - ax) * dx + (y - ay) * dy) / len2 : 0;
    t = t < 0 ? 0 : t > 1 ? 1 : t;
    const ex = ax + t * dx - x, ey = ay + t * dy - y;
    const d2 = ex * ex + ey * ey;
    if (d2 < best) best = d2;
    ax = bx;
    ay = by;
  }
  return Math.sqrt(best);
}
