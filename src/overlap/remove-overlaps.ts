// Overlapping contours united before blending: a glyph cut from variable-font masters (most .woff2
// files of Fontsource) draws its stems and bowls as separate contours that cross each other, which
// the blend would move apart and the quality guard cannot judge. Here they become the outline they
// paint, curves kept.
// Reference: docs/design.md §2.1 (overlaps); paper.js 0.12.20, PathItem#resolveCrossings and
// PathItem#reorient (the first step of every boolean operation of paper.js).

import './paper-environment.js'; // first: paper.js must not load jsdom in Node (see there)
import paper from 'paper/dist/paper-core.js'; // CJS/UMD: default import only (docs/design.md §10.6)
import './paper-environment-end.js';
import { analyzeFrame } from '../analyze/analyze-frame.js';
import type { Crossing } from '../analyze/types.js';
import { buildShape } from '../shape/build-shape.js';
import { boundsExtent, controlBounds } from '../shape/control-bounds.js';
import type { Contour, CubicContour, FillRule, Shape } from '../shape/types.js';
import { paintsAlike } from './painted-difference.js';
import { dropDegenerateSegments } from '../svg/drop-degenerate-segments.js';
import { shapeFromPathData } from '../svg/shape-from-path-data.js';

/** What {@link uniteOverlaps} did to a shape. */
export interface UnitedShape {
  /** The shape painting what the input painted under its fill rule; the input itself when no
   * two of its closed contours cross (nor one itself). */
  readonly shape: Shape;
  /** Whether paper.js united the closed contours (false: they did not cross). */
  readonly united: boolean;
  /** Crossings of the closed contours of `shape` that remain (indices into `shape.contours`):
   * empty unless the union failed to remove some. */
  readonly crossings: readonly Crossing[];
}

let scope: paper.PaperScope | null = null;

/** paper.js's own scope, created once: items are never inserted into its project. */
function paperScope(): paper.PaperScope {
  if (scope === null) {
    scope = new paper.PaperScope();
    scope.setup(new scope.Size(1, 1));
    scope.settings.insertItems = false;
  }
  return scope;
}

/**
 * Removes overlaps: contours of one shape that cross each other (or themselves) are replaced by
 * the outlines of the region they paint under the shape's fill rule, so that the result paints
 * exactly what the input painted, with no contour crossing another.
 *
 * * Under 'nonzero' overlapping parts are united (a stem drawn over a bowl becomes one outline);
 *   under 'evenodd' the even-odd region is traced (two overlapping squares become the two
 *   L-shaped pieces around the square they cut out). Either way the result's contours do not
 *   cross, outlines wind one way and the holes in them the other (the orientation of the input's
 *   largest contour is kept for its outlines), so both fill rules paint it alike.
 * * Curves stay curves: paper.js splits the cubic segments where they cross (at the parameters
 *   it solves for) and traces the pieces; no flattening. Segments that no crossing touches come
 *   out as they went in (up to the rounding of paper.js's relative handles).
 * * A shape whose closed contours do not cross is returned as it is (the same object), so
 *   inputs without overlaps keep every coordinate bit for bit. Contours that merely touch (share
 *   an edge or a vertex, within 2·10⁻⁴ of the extent, as the frame analysis judges contact)
 *   do not count as crossing.
 * * Open contours (stroked centre lines) enclose nothing and are kept as they are, after the
 *   closed ones.
 *
 * The work is done at a power-of-two scale that brings the larger extent into [512, 1024)
 * (exact), where paper.js's absolute tolerances (10⁻⁷ geometric, 10⁻⁸ in curve parameter) are
 * meant to apply.
 *
 * @param input - a shape, or SVG path data (read as a fill paints it: every subpath closed)
 * @param fillRule - the fill rule of path data ('nonzero' by default); a shape's own rule is used
 *   for a shape
 * @returns a new shape (or `input` itself when nothing crosses), same fill rule
 * @throws SvgPathError for path data that does not parse
 * @see W3C SVG 2 §13.4.2 (fill-rule); paper.js PathItem#resolveCrossings, #reorient.
 */
export function removeOverlaps(input: Shape | string, fillRule: FillRule = 'nonzero'): Shape {
  return uniteOverlaps(typeof input === 'string' ? shapeFromPathData(input, fillRule, { closeSubpaths: true }) : input).shape;
}

/**
 * {@link removeOverlaps} with what it did: whether it united anything, and the crossings that are
 * left (none unless paper.js could not resolve one: the caller may warn, naming the contour).
 */
export function uniteOverlaps(shape: Shape): UnitedShape {
  const index = shape.contours.flatMap((c, i) => (c.closed ? [i] : []));
  const closed = index.map((i) => shape.contours[i]);
  const open = shape.contours.filter((c) => !c.closed);
  if (closed.length === 0) return { shape, united: false, crossings: [] };
  const before = crossingsOf(closed, index);
  if (before.length === 0) return { shape, united: false, crossings: [] };
  const united = uniteContours(closed, shape.fillRule);
  if (united === null) return { shape, united: false, crossings: before };
  const result = buildShape([...united, ...open], shape.fillRule);
  const left = crossingsOf(result.contours.slice(0, united.length), united.map((_, i) => i));
  return { shape: result, united: true, crossings: left };
}

/**
 * Where closed contours cross each other or themselves, as the frame analysis judges it (contact
 * within 2·10⁻⁴ of the extent is not crossing): what {@link removeOverlaps} removes. Indices are
 * into `contours`; open contours are not looked at.
 */
export function closedCrossings(contours: readonly CubicContour[]): readonly Crossing[] {
  const index = contours.flatMap((c, i) => (c.closed ? [i] : []));
  return crossingsOf(index.map((i) => contours[i]), index);
}

/** Crossings of the closed contours, as the frame analysis finds them, each contour named by
 * `index` (its place in the shape). */
function crossingsOf(contours: readonly CubicContour[], index: readonly number[]): readonly Crossing[] {
  return analyzeFrame(contours, contours.map(() => 0)).crossings.map((c) => ({ ...c, contours: [index[c.contours[0]], index[c.contours[1]]] as const }));
}

/** The closed contours traced by paper.js, in the input's frame: the first of the two ways below
 * whose result has no crossing and paints what the input painted, else the first that paints
 * it, else null. */
function uniteContours(contours: readonly Contour[], fillRule: FillRule): CubicContour[] | null {
  const all: number[] = [];
  for (const c of contours) for (const v of c.points) all.push(v);
  const extent = boundsExtent(controlBounds(all));
  // A power of two, so that scaling there and back is exact.
  const scale = extent > 0 ? 2 ** (9 - Math.floor(Math.log2(extent))) : 1;
  let largest = contours[0];
  for (const c of contours) if (Math.abs(c.area) > Math.abs(largest.area)) largest = c;
  // paper's "clockwise" is on its screen, y down: positive area in y-up terms (signedArea).
  const clockwise = largest.area > 0;
  let fallback: CubicContour[] | null = null;
  for (const way of [byBooleans, byResolvingCrossings]) {
    let traced: CubicContour[];
    try {
      traced = cleanUp(way(contours, fillRule, scale, clockwise), fillRule, clockwise, 1 / scale);
    } catch {
      continue; // paper.js failed on this input: try the other way
    }
    if (!paintsAlike(contours, fillRule, traced, 'nonzero')) continue;
    if (crossingsOf(traced, []).length === 0) return traced;
    fallback ??= traced;
  }
  return fallback;
}

type Way = (contours: readonly Contour[], fillRule: FillRule, scale: number, clockwise: boolean) => paper.PathItem;

/**
 * Each contour on its own first (a contour crossing itself split into the loops it paints, kept
 * in its own direction), then regions combined by paper.js's boolean operations between two
 * paths: under 'nonzero' each outline with the holes inside it is one part, and the parts are
 * united; under 'evenodd' the contours' regions are combined by exclusive or. Booleans between
 * two paths trace crossings and shared edges in one pass, the path paper.js is built around.
 */
const byBooleans: Way = (contours, fillRule, scale, clockwise) => {
  const P = paperScope();
  const regions = contours.map((c) => {
    const own = new P.Path({ segments: toSegments(c.points, scale), closed: true, insert: false });
    const loops = own.resolveCrossings();
    return loops.reorient(fillRule === 'nonzero', fillRule === 'nonzero' ? c.area > 0 : clockwise);
  });
  let parts: paper.PathItem[];
  if (fillRule === 'evenodd') parts = regions;
  else {
    const outline = contours.map((c) => (c.area > 0) === clockwise);
    const holes = new Map<number, paper.PathItem[]>();
    const area = contours.map((c) => Math.abs(c.area));
    parts = [];
    contours.forEach((_, i) => {
      if (outline[i]) return;
      const inside = regions[i].interiorPoint;
      let best = -1;
      contours.forEach((__, j) => {
        if (outline[j] && area[j] > area[i] && (best < 0 || area[j] < area[best]) && regions[j].contains(inside)) best = j;
      });
      // A hole inside no outline paints its inside under 'nonzero' (winding −1): an outline.
      if (best < 0) parts.push(regions[i].reorient(true, clockwise));
      else holes.set(best, [...(holes.get(best) ?? []), regions[i]]);
    });
    contours.forEach((_, j) => {
      if (!outline[j]) return;
      const h = holes.get(j);
      parts.push(h ? new P.CompoundPath({ children: [regions[j], ...h].flatMap(pathsOf), fillRule: 'nonzero', insert: false }) : regions[j]);
    });
  }
  let acc = parts[0];
  for (let k = 1; k < parts.length; k++) {
    acc = fillRule === 'evenodd' ? acc.exclude(parts[k], { insert: false }) : acc.unite(parts[k], { insert: false });
  }
  return acc;
};

/** All contours as one compound path, its crossings resolved and the loops oriented by the fill
 * rule (what each boolean operation of paper.js does first to each of its operands). */
const byResolvingCrossings: Way = (contours, fillRule, scale, clockwise) => {
  const P = paperScope();
  const paths = contours.map((c) => new P.Path({ segments: toSegments(c.points, scale), closed: true, insert: false }));
  const compound = new P.CompoundPath({ children: paths, fillRule, insert: false });
  return compound.resolveCrossings().reorient(fillRule === 'nonzero', clockwise);
};

/**
 * Where contours overlap along an edge as well as cross (the legs of a sans-serif "A" share the
 * top of their stems), paper.js can trace a loop that runs along the shared edge twice, through
 * the same vertices: the paint is right, but the loop touches itself and holds a redundant sliver.
 * Such loops are cut at their repeated vertices and the pieces oriented again (reorient alone:
 * the pieces no longer cross), which drops the pieces painted over. Then back to cubic contours
 * in the input's frame.
 */
function cleanUp(item: paper.PathItem, fillRule: FillRule, clockwise: boolean, unscale: number): CubicContour[] {
  const P = paperScope();
  const loops = pathsOf(item).flatMap(splitAtRepeatedVertices);
  const again = new P.CompoundPath({
    children: loops.map((l) => new P.Path({ segments: l, closed: true, insert: false })), fillRule: 'nonzero', insert: false,
  }).reorient(true, clockwise);
  const segments = pathsOf(again).map((p) => p.segments!.map(segmentLike));
  const raw = segments.map((l) => ({ closed: true, points: fromSegments(l, unscale), startCommand: 0, segmentCommands: [] }));
  return dropDegenerateSegments(raw);
}

/** Vertices of one traced loop this close (in the working frame, extent 512…1024) are one point:
 * paper.js splits a curve at a parameter within 10⁻⁸ of its end, leaving a vertex 10⁻¹³ from
 * the one it meets again. */
const SAME_POINT = 1e-6;

function pathsOf(item: paper.PathItem): paper.PathItem[] {
  return (item.children ?? [item]).filter((p) => (p.segments?.length ?? 0) > 0);
}

function segmentLike(s: paper.Segment): paper.SegmentLike {
  return { point: [s.point.x, s.point.y], handleIn: [s.handleIn.x, s.handleIn.y], handleOut: [s.handleOut.x, s.handleOut.y] };
}

/** A closed path's segments as loops that visit no vertex twice: cut where a vertex repeats. */
function splitAtRepeatedVertices(path: paper.PathItem): paper.SegmentLike[][] {
  const out: paper.SegmentLike[][] = [];
  const stack = [path.segments!.map(segmentLike)];
  while (stack.length > 0) {
    const loop = stack.pop()!;
    const seen = new Map<string, number[]>();
    let cut = -1, at = -1;
    for (let i = 0; i < loop.length && cut < 0; i++) {
      const [x, y] = loop[i].point;
      const gx = Math.round(x / SAME_POINT), gy = Math.round(y / SAME_POINT);
      for (let dx = -1; dx <= 1 && cut < 0; dx++) for (let dy = -1; dy <= 1 && cut < 0; dy++) {
        for (const j of seen.get(`${gx + dx},${gy + dy}`) ?? []) {
          const q = loop[j].point;
          if (Math.abs(q[0] - x) <= SAME_POINT && Math.abs(q[1] - y) <= SAME_POINT) { cut = j; at = i; break; }
        }
      }
      const key = `${gx},${gy}`;
      seen.set(key, [...(seen.get(key) ?? []), i]);
    }
    if (cut < 0) { out.push(loop); continue; }
    // loop[cut] and loop[at] are the same point: [cut, at) is one loop, [at, cut) the other. The
    // point's handles: the incoming one of the segment where each loop closes.
    const a = loop.slice(cut, at).map((s) => ({ ...s }));
    const b = [...loop.slice(at), ...loop.slice(0, cut)].map((s) => ({ ...s }));
    a[0] = { ...a[0], handleIn: loop[at].handleIn };
    b[0] = { ...b[0], handleIn: loop[cut].handleIn };
    for (const l of [a, b]) if (l.length >= 2 || (l.length === 1 && hasHandles(l[0]))) stack.push(l);
  }
  return out;
}

function hasHandles(s: paper.SegmentLike): boolean {
  return s.handleIn![0] !== 0 || s.handleIn![1] !== 0 || s.handleOut![0] !== 0 || s.handleOut![1] !== 0;
}

function toSegments(p: readonly number[], s: number): paper.SegmentLike[] {
  const n = (p.length - 2) / 6; // segments; the last end point is the first point
  const out: paper.SegmentLike[] = [];
  for (let i = 0; i < n; i++) {
    const o = 6 * i;
    const x = p[o] * s, y = p[o + 1] * s;
    const prev = i === 0 ? 6 * (n - 1) : o - 6; // the segment ending here
    out.push({
      point: [x, y],
      handleIn: isStraight(p, prev) ? [0, 0] : [p[prev + 4] * s - x, p[prev + 5] * s - y],
      handleOut: isStraight(p, o) ? [0, 0] : [p[o + 2] * s - x, p[o + 3] * s - y],
    });
  }
  return out;
}

/**
 * Whether the cubic segment at offset o is a straight line traced forward (its control points on
 * the chord, between its ends), as path data's lines are after degree elevation. paper.js expects
 * a line without handles: its booleans treat a segment with handles as a curve, and where
 * contours overlap along an edge as well as cross, it straightens the pieces of handle-less
 * curves only (a line given as a curve there was traced to a wrong end point).
 */
function isStraight(p: readonly number[], o: number): boolean {
  const x0 = p[o], y0 = p[o + 1], x3 = p[o + 6], y3 = p[o + 7];
  const dx = x3 - x0, dy = y3 - y0;
  const len2 = dx * dx + dy * dy;
  if (!(len2 > 0)) return false;
  for (const k of [2, 4]) {
    const ex = p[o + k] - x0, ey = p[o + k + 1] - y0;
    if (Math.abs(ex * dy - ey * dx) > STRAIGHT * len2) return false;
    const t = (ex * dx + ey * dy) / len2;
    if (t < 0 || t > 1) return false;
  }
  return true;
}

/** Control points within this share of a segment's length of its chord make a straight segment
 * (10⁻¹² of its length: the rounding of a line's control points at thirds). */
const STRAIGHT = 1e-12;

function fromSegments(segs: readonly paper.SegmentLike[], s: number): number[] {
  const m = segs.length;
  const out = [segs[0].point[0] * s, segs[0].point[1] * s];
  for (let k = 0; k < m; k++) {
    const a = segs[k], b = segs[(k + 1) % m];
    const [x0, y0] = a.point, [x3, y3] = b.point;
    const ho = { x: a.handleOut![0], y: a.handleOut![1] }, hi = { x: b.handleIn![0], y: b.handleIn![1] };
    if (ho.x === 0 && ho.y === 0 && hi.x === 0 && hi.y === 0) {
      // A line, degree-elevated as path data's lines are (docs/design.md §2.1).
      out.push((x0 + (x3 - x0) / 3) * s, (y0 + (y3 - y0) / 3) * s, (x0 + (2 * (x3 - x0)) / 3) * s, (y0 + (2 * (y3 - y0)) / 3) * s, x3 * s, y3 * s);
    } else {
      out.push((x0 + ho.x) * s, (y0 + ho.y) * s, (x3 + hi.x) * s, (y3 + hi.y) * s, x3 * s, y3 * s);
    }
  }
  return out;
}
