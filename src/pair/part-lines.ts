// Centre lines parted at their corners: where one stroked drawing has fewer lines than the
// other (a check → the two strokes of an X, a play triangle → two pause bars), a designer lets
// one line part where it turns sharply, each part becoming one of the other drawing's lines.
// The parts paint what the whole line painted (a stroke has no inside: cut at a corner it draws
// the same ink, its caps meeting there), so the ends stay the inputs' ink.

import { cubicTangent } from '../geom/cubic-turning.js';
import type { Contour, Shape } from '../shape/types.js';

/** A corner sharp enough to part a line at: its tangents turn by at least this (radians, 60°). */
export const PART_CORNER = Math.PI / 3;
/** At most this many sharpest corners of a closed line are tried as its two cuts (pairs of them). */
const CLOSED_CORNERS = 4;
/** At most this many parted shapes are offered (each costs the caller a plan). */
export const MAX_PARTINGS = 8;

/** A shape of parted lines, and for each of its contours the index of the line of the original it is (part of). */
export interface PartedShape {
  readonly shape: Shape;
  readonly origin: readonly number[];
}

/** A joint of a contour's cubics where the tangent turns by at least PART_CORNER. */
interface Corner {
  readonly contour: number;
  /** Index of the joint: between cubic segment `joint − 1` and `joint` (closed: 0 is the seam). */
  readonly joint: number;
  readonly turn: number;
}

/**
 * Shapes of centre lines with `cuts` lines more, each made by parting lines of `shape` at
 * corners: an open line cut at one corner gives two lines; a closed line cut at two corners
 * gives two open lines. At most MAX_PARTINGS of them, sharpest corners first; none where
 * no line has a sharp enough corner. Deterministic.
 */
export function partedLines(shape: Shape, cuts: number): PartedShape[] {
  if (cuts < 1) return [];
  const corners = shape.contours.flatMap((c, i) => cornersOf(c, i));
  const out: PartedShape[] = [];
  // Open lines: the `cuts` sharpest corners of open lines at once (one parting).
  const open = corners.filter((k) => !shape.contours[k.contour].closed).sort(bySharpness);
  if (open.length >= cuts) out.push(parted(shape, open.slice(0, cuts)));
  // One closed line cut at two of its sharpest corners (one more line), for each such pair.
  if (cuts === 1) {
    for (let i = 0; i < shape.contours.length && out.length < MAX_PARTINGS; i++) {
      if (!shape.contours[i].closed) continue;
      const own = corners.filter((k) => k.contour === i).sort(bySharpness).slice(0, CLOSED_CORNERS).sort((x, y) => x.joint - y.joint);
      for (let p = 0; p < own.length && out.length < MAX_PARTINGS; p++) {
        for (let q = p + 1; q < own.length && out.length < MAX_PARTINGS; q++) out.push(parted(shape, [own[p], own[q]]));
      }
    }
  }
  return out;
}

const bySharpness = (x: Corner, y: Corner) => y.turn - x.turn || x.contour - y.contour || x.joint - y.joint;

/** The sharp corners of a contour (interior joints of an open one; every joint of a closed one). */
function cornersOf(c: Contour, index: number): Corner[] {
  const p = c.points;
  const segs = (p.length - 2) / 6;
  const cubic = (s: number) => p.slice(6 * s, 6 * s + 8);
  const out: Corner[] = [];
  for (let j = c.closed ? 0 : 1; j < segs; j++) {
    // Joint j: the end of segment j − 1 (the last one for a closed contour's seam) and the start of segment j.
    const into = cubicTangent(cubic(j === 0 ? segs - 1 : j - 1), 1, 'left'), from = cubicTangent(cubic(j), 0, 'right');
    if (!into || !from) continue;
    const turn = Math.abs(Math.atan2(into[0] * from[1] - into[1] * from[0], into[0] * from[0] + into[1] * from[1]));
    if (turn >= PART_CORNER) out.push({ contour: index, joint: j, turn });
  }
  return out;
}

/** `shape` with its lines cut at these corners (an open line's at one or more, a closed line's at two or more). */
function parted(shape: Shape, at: readonly Corner[]): PartedShape {
  const contours: Contour[] = [];
  const origin: number[] = [];
  shape.contours.forEach((c, i) => {
    const joints = at.filter((k) => k.contour === i).map((k) => k.joint).sort((x, y) => x - y);
    if (joints.length === 0) {
      contours.push(c);
      origin.push(i);
      return;
    }
    const segs = (c.points.length - 2) / 6;
    // Runs of segments between cuts: [from, to) joint indices; a closed line's last run wraps round the seam.
    const runs: Array<[number, number]> = [];
    if (c.closed) {
      for (let k = 0; k < joints.length; k++) runs.push([joints[k], k + 1 < joints.length ? joints[k + 1] : joints[0] + segs]);
    } else {
      const bounds = [0, ...joints, segs];
      for (let k = 0; k + 1 < bounds.length; k++) runs.push([bounds[k], bounds[k + 1]]);
    }
    for (const [from, to] of runs) {
      const points: number[] = [];
      for (let s = from; s < to; s++) {
        const o = 6 * (s % segs);
        if (s === from) points.push(c.points[o], c.points[o + 1]);
        for (let k = 2; k < 8; k++) points.push(c.points[o + k]);
      }
      contours.push({ closed: false, points, area: 0, depth: c.depth, parent: c.parent });
      origin.push(i);
    }
  });
  return { shape: { ...shape, contours }, origin };
}
