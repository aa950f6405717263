// Centre lines parted at their corners: where one stroked drawing has fewer lines than the
// other (a check → the two strokes of an X, a play triangle → two pause bars), a designer lets
// one line part where it turns sharply, each part becoming one of the other drawing's lines.
// The parts paint what the whole line painted (a stroke has no inside: cut at a corner it draws
// the same ink, its caps meeting there), so the ends stay the inputs' ink.

import { cubicPoint } from '../geom/cubic.js';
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

/** Samples per cubic along a closed line when it is parted by the lines nearest to it. */
const NEAREST_SAMPLES = 16;
/** Runs of one nearest line shorter than this share of a closed line's samples join their neighbours. */
const MIN_RUN = 0.1;
/** Most sample-to-sample distances partedByNearest computes (an icon's lines need some 10⁴–10⁵); past it, none is offered. */
export const MAX_NEAREST_WORK = 4e6;

/**
 * Closed lines of `shape` parted where the line of `other` nearest to them changes (a play
 * triangle over two pause bars: its left half lies nearest the left bar, its tip nearest the
 * right one, and it parts where its sides cross between them). A designer splits such a line
 * down the middle, each half becoming the line it lies over; parting at corners (partedLines)
 * gives a side and the two others instead. One parted shape per closed line whose samples fall
 * into exactly two runs of two different nearest lines (runs under MIN_RUN of the line merged
 * into their neighbours), cut at the two changes (to within a sixteenth of a cubic, the cuts
 * splitting cubics by de Casteljau): two open lines that together trace the whole line. At
 * most MAX_PARTINGS; deterministic.
 */
export function partedByNearest(shape: Shape, other: Shape): PartedShape[] {
  if (other.contours.length < 2) return [];
  // Bounded work: every sample of the closed lines is compared with every sample of the other drawing.
  const samples = (s: Shape, closedOnly: boolean) => s.contours.reduce((n, c) => n + (closedOnly && !c.closed ? 0 : ((c.points.length - 2) / 6) * NEAREST_SAMPLES), 0);
  if (samples(shape, true) * samples(other, false) > MAX_NEAREST_WORK) return [];
  const targets = other.contours.map((c) => sampleContour(c, NEAREST_SAMPLES));
  const out: PartedShape[] = [];
  for (let i = 0; i < shape.contours.length && out.length < MAX_PARTINGS; i++) {
    const c = shape.contours[i];
    if (!c.closed) continue;
    const segs = (c.points.length - 2) / 6;
    const n = segs * NEAREST_SAMPLES;
    const labels: number[] = [];
    for (let seg = 0; seg < segs; seg++) {
      const cubic = c.points.slice(6 * seg, 6 * seg + 8);
      for (let k = 0; k < NEAREST_SAMPLES; k++) {
        const [x, y] = cubicPoint(cubic, (k + 0.5) / NEAREST_SAMPLES);
        let best = -1, bestD = Infinity;
        targets.forEach((pts, j) => {
          for (let m = 0; m < pts.length; m += 2) {
            const d = (pts[m] - x) ** 2 + (pts[m + 1] - y) ** 2;
            if (d < bestD) [bestD, best] = [d, j];
          }
        });
        labels.push(best);
      }
    }
    const cuts = twoRunCuts(labels, Math.ceil(MIN_RUN * n));
    if (!cuts) continue;
    // The change between samples k − 1 and k lies at sample k's start: parameter k / NEAREST_SAMPLES.
    const [u0, u1] = cuts.map((k) => k / NEAREST_SAMPLES);
    const contours: Contour[] = [], origin: number[] = [];
    shape.contours.forEach((d, j) => {
      if (j !== i) {
        contours.push(d);
        origin.push(j);
        return;
      }
      for (const [from, to] of [[u0, u1], [u1, u0 + segs]]) {
        contours.push({ closed: false, points: closedRun(d.points, segs, from, to), area: 0, depth: d.depth, parent: d.parent });
        origin.push(j);
      }
    });
    out.push({ shape: { ...shape, contours }, origin });
  }
  return out;
}

/**
 * The two places (sample indices, where a run starts) a circular sequence of labels changes,
 * when after merging every run shorter than `minRun` into the run before it exactly two runs
 * of two different labels remain; else null.
 */
export function twoRunCuts(labels: readonly number[], minRun: number): [number, number] | null {
  const n = labels.length;
  // Runs of the circular sequence, starting at a change (none: one label only).
  const start = labels.findIndex((l, k) => l !== labels[(k - 1 + n) % n]);
  if (start < 0) return null;
  let runs: Array<{ at: number; len: number; label: number }> = [];
  for (let k = 0; k < n; k++) {
    const at = (start + k) % n;
    const last = runs[runs.length - 1];
    if (last && last.label === labels[at]) last.len++;
    else runs.push({ at, len: 1, label: labels[at] });
  }
  // Merge the shortest short run into its predecessor, joining equal neighbours, until none is short.
  while (runs.length > 2) {
    let s = -1;
    for (let k = 0; k < runs.length; k++) if (runs[k].len < minRun && (s < 0 || runs[k].len < runs[s].len)) s = k;
    if (s < 0) break;
    const prev = (s - 1 + runs.length) % runs.length;
    runs[prev] = { ...runs[prev], len: runs[prev].len + runs[s].len };
    runs.splice(s, 1);
    const joined: typeof runs = [];
    for (const r of runs) {
      const last = joined[joined.length - 1];
      if (last && last.label === r.label) joined[joined.length - 1] = { ...last, len: last.len + r.len };
      else joined.push(r);
    }
    if (joined.length > 1 && joined[0].label === joined[joined.length - 1].label) {
      const tail = joined.pop()!;
      joined[0] = { at: tail.at, len: tail.len + joined[0].len, label: tail.label };
    }
    runs = joined;
  }
  if (runs.length !== 2 || runs[0].label === runs[1].label || runs.some((r) => r.len < minRun)) return null;
  const [a, b] = [runs[0].at, runs[1].at].sort((x, y) => x - y);
  return [a, b];
}

/** Points along a contour, `per` per cubic (its ends and interior), interleaved x, y. */
function sampleContour(c: Contour, per: number): number[] {
  const segs = (c.points.length - 2) / 6;
  const out: number[] = [];
  for (let s = 0; s < segs; s++) {
    const cubic = c.points.slice(6 * s, 6 * s + 8);
    for (let k = 0; k < per; k++) out.push(...cubicPoint(cubic, k / per));
  }
  out.push(c.points[c.points.length - 2], c.points[c.points.length - 1]);
  return out;
}

/**
 * The run of a closed contour's cubics from parameter `from` to `to` (segment index plus the
 * parameter within it; `to` may pass the seam, up to `from` + segs), as the points of an open
 * contour: cubics cut at the two ends by de Casteljau, whole ones between.
 */
export function closedRun(points: readonly number[], segs: number, from: number, to: number): number[] {
  const out: number[] = [];
  let u = from;
  while (u < to - 1e-12) {
    const s = Math.floor(u + 1e-12);
    const t0 = Math.max(0, u - s), t1 = Math.min(1, to - s);
    const o = 6 * (s % segs);
    const piece = subCubic(points.slice(o, o + 8), t0, t1);
    if (out.length === 0) out.push(piece[0], piece[1]);
    out.push(...piece.slice(2));
    u = s + t1;
  }
  return out;
}

/** The part of a cubic between parameters t0 < t1, as a cubic of its own (de Casteljau twice). */
export function subCubic(c: readonly number[], t0: number, t1: number): number[] {
  const right = t0 > 0 ? splitAt(c, t0)[1] : [...c];
  if (t1 >= 1) return right;
  return splitAt(right, (t1 - t0) / (1 - t0))[0];
}

/** A cubic split at t into the two cubics that trace it (de Casteljau). */
function splitAt(c: readonly number[], t: number): [number[], number[]] {
  const s = 1 - t, lerp = (i: number, j: number, a: readonly number[]) => [s * a[i] + t * a[j], s * a[i + 1] + t * a[j + 1]];
  const p01 = lerp(0, 2, c), p12 = lerp(2, 4, c), p23 = lerp(4, 6, c);
  const m = [...p01, ...p12, ...p23];
  const a = lerp(0, 2, m), b = lerp(2, 4, m);
  const mid = [s * a[0] + t * b[0], s * a[1] + t * b[1]];
  return [[c[0], c[1], ...p01, ...a, ...mid], [...mid, ...b, ...p23, c[6], c[7]]];
}
