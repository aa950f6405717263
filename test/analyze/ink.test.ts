// judgeInk: the ink a blend paints. Oracles: closed forms (a square moved by d keeps 1 − d/s of
// its ink; an annulus is R − r thick, a w × L bar w however short and cut, a disc its diameter;
// by 2·area/perimeter R − r and w·L/(L + w)), invariants (a blend of a
// shape with itself keeps everything; t = 0 and 1 keep everything), the two fill rules on
// overlapping squares, stroked lines of known area, point sampling by winding number
// (containsPoint, an independent algorithm) on real icons, and property tests biased toward
// degenerate input.
import { readFileSync } from 'node:fs';
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { judgeInk, maxWeightDriftOf, paintSharedInk, SHARED_INK_MIN_FRACTION, weighJudgement, type InkJudgeOptions } from '../../src/analyze/ink.js';
import { blend } from '../../src/blend/blend.js';
import { frameContours } from '../../src/frame/frame-contours.js';
import { containsPoint } from '../../src/shape/contains-point.js';
import { flattenContour } from '../../src/shape/flatten-contour.js';
import type { CubicContour } from '../../src/shape/types.js';
import { circleContour, polygonContour, rectContour, reverseContour, translateContour } from '../shape/contour-builders.js';

const NZ: InkJudgeOptions = { fillRule: 'nonzero' };
const still = (c: readonly CubicContour[]) => () => c;

/** The lattice spacing judgeInk uses for these ends at this resolution. */
function cell(j: { cell: number }): number {
  return j.cell;
}

describe('judgeInk: closed forms', () => {
  test.each([0, 1, 2.5, 5, 9])('a square moved by d keeps 1 − d/s of the shared ink (d = %s)', (d) => {
    const s = 10, sq = rectContour(0, 0, s, s);
    // Moved along x the intervals are exact; along y the rows are off by at most one.
    const jx = judgeInk([sq], [sq], () => [translateContour(sq, d, 0)], { ...NZ, times: [0.5] });
    expect(jx.sharedArea).toBeCloseTo(s * s, 9);
    expect(jx.minSharedKept).toBeCloseTo(1 - d / s, 9);
    expect(jx.minSharedKeptAt).toBe(0.5);
    const jy = judgeInk([sq], [sq], () => [translateContour(sq, 0.3, d)], { ...NZ, times: [0.5] });
    expect(Math.abs(jy.minSharedKept - (1 - 0.03) * (1 - d / s))).toBeLessThanOrEqual(cell(jy) / s + 1e-9);
  });

  test('ends moved apart: the shared ink is their overlap, and a straight move keeps it all', () => {
    const a = rectContour(0, 0, 10, 10), b = translateContour(a, 4, 0);
    const j = judgeInk([a], [b], (t) => [translateContour(a, 4 * t, 0)], NZ);
    // Exact along each row; across rows a horizontal edge is off by at most half a row.
    expect(Math.abs(j.sharedArea - 60)).toBeLessThanOrEqual(6 * j.cell);
    expect(j.sharedApplies).toBe(true);
    expect(j.minSharedKept).toBeCloseTo(1, 12);
    expect(j.frames).toHaveLength(19);
  });

  test('an annulus is R − r thick, within a cell of the thickness measure and the cubic circles\' error', () => {
    for (const [R, r] of [[10, 8], [12, 11], [5, 1]]) {
      const ring = [circleContour(0, 0, R), reverseContour(circleContour(0, 0, r))];
      const j = judgeInk(ring, ring, still(ring), { ...NZ, times: [0.5] });
      // Cells of two lattice spacings; a band k cells wide reads k or k − 1.
      expect(Math.abs(j.weightFrom - (R - r))).toBeLessThanOrEqual(2 * 2 * j.cell + 0.01 * (R - r));
      expect(j.areaFrom / (Math.PI * (R * R - r * r))).toBeCloseTo(1, 2);
      // 2·area/perimeter is exact for an annulus too.
      const p = judgeInk(ring, ring, still(ring), { ...NZ, times: [0.5], lineWeight: 'perimeter' });
      expect(p.weightFrom / (R - r)).toBeGreaterThan(0.99);
      expect(p.weightFrom / (R - r)).toBeLessThan(1.01);
    }
    const thin = [circleContour(0, 0, 10), reverseContour(circleContour(0, 0, 8))];
    expect(judgeInk(thin, thin, still(thin), NZ).lineLike).toBe(true);
  });

  test('a w × L bar is w thick however short, and cut into pieces it stays w (2·area/perimeter reads w·L/(L + w))', () => {
    for (const [L, w] of [[40, 2], [30, 1.5], [24, 2]]) {
      const bar = [rectContour(0, 0, L, w)];
      const j = judgeInk(bar, bar, still(bar), { ...NZ, times: [0.5] });
      const h = cell(j);
      expect(Math.abs(j.areaFrom - L * w)).toBeLessThanOrEqual(L * h + 1e-9);
      expect(Math.abs(j.weightFrom - w)).toBeLessThanOrEqual(2 * 2 * h);
      expect(j.lineLike).toBe(true);
      expect(j.maxWeightDrift).toBeCloseTo(0, 12);
      expect(j.frames[0].weightDrift).toBeCloseTo(0, 12);
      const p = judgeInk(bar, bar, still(bar), { ...NZ, times: [0.5], lineWeight: 'perimeter' });
      expect(Math.abs(p.weightFrom / ((w * L) / (L + w)) - 1)).toBeLessThanOrEqual(h / w + 0.01);
    }
    // The bar as it is, and cut into four pieces 1.2 widths long with gaps between (the same
    // lattice: a third contour fixes the box): the thickness stays, the perimeter measure drops.
    const w = 2, whole = [rectContour(0, 0, 40, w)];
    const pieces = [0, 10, 20, 30].map((x) => rectContour(x, 0, x + 2.4, w));
    const j = judgeInk(whole, whole, () => pieces, { ...NZ, times: [0.5] });
    expect(j.frames[0].weightDrift!).toBeLessThan(0.06);
    const p = judgeInk(whole, whole, () => pieces, { ...NZ, times: [0.5], lineWeight: 'perimeter' });
    expect(p.frames[0].weightDrift!).toBeGreaterThan(0.4);
    expect(j.maxPerimeterWeightDrift).toBeCloseTo(p.maxWeightDrift, 12);
    // A slanted bar (a parallelogram 30 long, 9·30/√(30² + 9²) ≈ 8.62 wide across): the perimeter
    // count is exact on average for any slope.
    const q = polygonContour([0, 0, 30, 9, 27, 18, -3, 9]);
    const k = judgeInk([q], [q], still([q]), { ...NZ, times: [], lineWeight: 'perimeter' });
    const P = 2 * (Math.hypot(30, 9) + Math.hypot(3, 9));
    expect(k.areaFrom).toBeCloseTo(297, 0);
    expect(k.weightFrom / ((2 * 297) / P)).toBeCloseTo(1, 2);
  });

  test('a disc and a square read their diameter and side: every cell climbs to the centre', () => {
    for (const d of [4, 10, 25]) {
      const disc = [circleContour(0, 0, d / 2)], sq = [rectContour(0, 0, d, d)];
      const jd = judgeInk(disc, disc, still(disc), { ...NZ, times: [] });
      expect(Math.abs(jd.weightFrom - d)).toBeLessThanOrEqual(2 * 2 * jd.cell + 0.01 * d);
      const js = judgeInk(sq, sq, still(sq), { ...NZ, times: [] });
      expect(Math.abs(js.weightFrom - d)).toBeLessThanOrEqual(2 * 2 * js.cell);
    }
  });

  test('line weight drift: a bar that fattens past both ends, or thins below both, measured from the nearer end', () => {
    const thin = [rectContour(0, 0, 40, 2)], thick = [rectContour(0, 0, 40, 4)];
    // Ends 2 and 4 wide. At 0.25 the bar is 2.5 wide (between the ends: no drift, though the
    // weight interpolated at t is 2.5 too); at 0.5 it is 6 wide (past the thicker end: 6 / 4 − 1);
    // at 0.75 it is 2 wide, the thin end's width (no drift; against the interpolated 3.5 the
    // earlier rule read 1 − 2 / 3.5); at 0.9 it is 1.5 wide (below the thinner end: 1 − 1.5 / 2).
    const width = (t: number) => (t === 0.5 ? 6 : t === 0.75 ? 2 : t === 0.9 ? 1.5 : 2 + 2 * t);
    const j = judgeInk(thin, thick, (t) => [rectContour(0, 0, 40, width(t))], { ...NZ, times: [0.25, 0.5, 0.75, 0.9] });
    expect(j.lineLike).toBe(true);
    // Within half a cell of each band (16 cells wide).
    const cell = (3 * 0.5 * 2 * j.cell) / 2;
    expect(j.frames[0].weightDrift).toBeLessThan(cell / 2);
    expect(Math.abs(j.frames[1].weight! - 6)).toBeLessThanOrEqual(4 * j.cell);
    expect(j.frames[1].weightDrift).toBeCloseTo(j.frames[1].weight! / j.weightTo - 1, 12);
    expect(j.frames[1].weightDrift!).toBeGreaterThan(0.4);
    expect(j.frames[2].weightDrift).toBeLessThan(cell / 2);
    expect(j.frames[3].weightDrift).toBeCloseTo(1 - j.frames[3].weight! / j.weightFrom, 12);
    expect(j.frames[3].weightDrift!).toBeGreaterThan(0.15);
    expect(j.maxWeightDrift).toBe(j.frames[1].weightDrift);
    expect(j.maxWeightDriftAt).toBe(0.5);
    // The earlier rule, against (1 − t)·w₀ + t·w₁: 6 / 3 − 1 at 0.5.
    const at = (t: number) => (1 - t) * j.weightFrom + t * j.weightTo;
    expect(j.maxInterpolatedWeightDrift).toBeCloseTo(j.frames[1].weight! / at(0.5) - 1, 12);
    expect(j.maxInterpolatedWeightDrift).toBeGreaterThan(0.9);
    // A band that swells into a blob: a 2-wide ring whose middle frame is a disc of its size.
    const ring = [circleContour(0, 0, 10), reverseContour(circleContour(0, 0, 8))];
    const blob = judgeInk(ring, ring, (t) => (t === 0.5 ? [circleContour(0, 0, 10)] : ring), { ...NZ, times: [0.25, 0.5] });
    expect(blob.frames[0].weightDrift).toBeCloseTo(0, 12);
    expect(blob.frames[1].weight! / blob.weightFrom).toBeGreaterThan(8);
  });

  test('filled shapes are not band-like: no weight measured, drift 0', () => {
    const disc = [circleContour(0, 0, 10)], sq = [rectContour(0, 0, 10, 10)];
    const j = judgeInk(disc, sq, (t) => (t < 0.5 ? disc : sq), { ...NZ, lineWeight: 'perimeter' });
    expect(j.lineLike).toBe(false);
    expect(j.weightFrom / 10).toBeCloseTo(1, 2);
    expect(j.weightTo / 5).toBeCloseTo(1, 2);
    expect(j.maxWeightDrift).toBe(0);
    expect(Number.isNaN(j.maxWeightDriftAt)).toBe(true);
    expect(j.frames.every((f) => f.weight === null && f.weightDrift === null)).toBe(true);
  });
});

describe('judgeInk: counters', () => {
  // A 20 × 20 square with a 10 × 10 hole (an "o" of straight sides), nonzero (the hole reversed).
  const o = [rectContour(0, 0, 20, 20), rectContour(5, 5, 15, 15, false)];
  const hole = 10 * 10;
  test('a shape with itself keeps its counter open in every frame; a frame that fills it keeps none', () => {
    const j = judgeInk(o, o, still(o), NZ);
    expect(j.countersApply).toBe(true);
    expect(Math.abs(j.countersArea - hole)).toBeLessThanOrEqual(2 * 10 * cell(j) + 1e-9);
    expect(j.minCountersKept).toBe(1);
    expect(j.frames.every((f) => f.countersKept === 1)).toBe(true);
    const filled = judgeInk(o, o, () => [rectContour(0, 0, 20, 20)], { ...NZ, times: [0.5] });
    expect(filled.minCountersKept).toBe(0);
    expect(filled.minCountersKeptAt).toBe(0.5);
    // The ink all kept: the shared-ink measure alone does not see a counter that closes.
    expect(filled.minSharedKept).toBe(1);
  });

  test('a hole shrunk to half its side leaves a quarter of the counter open (closed form, to a lattice row)', () => {
    const j = judgeInk(o, o, () => [rectContour(0, 0, 20, 20), rectContour(7.5, 7.5, 12.5, 12.5, false)], { ...NZ, times: [0.5] });
    expect(Math.abs(j.minCountersKept - 0.25)).toBeLessThanOrEqual((4 * 10 * cell(j)) / hole);
  });

  test('ends whose counters do not meet, or that have none, are not judged by them', () => {
    const c = [polygonContour([0, 0, 20, 0, 20, 20, 0, 20, 0, 15, 15, 15, 15, 5, 0, 5])];
    const j = judgeInk(c, c, still(c), NZ);
    expect(j.countersArea).toBe(0);
    expect(j.countersApply).toBe(false);
    expect(j.minCountersKept).toBe(1);
    expect(Number.isNaN(j.minCountersKeptAt)).toBe(true);
    // An "o" and the same "o" moved clear of its own counter: their counters do not overlap.
    const far = o.map((k) => translateContour(k, 40, 0));
    expect(judgeInk(o, far, still(o), NZ).countersApply).toBe(false);
  });

  test('under evenodd a nested square is a counter whichever way it winds', () => {
    const eo = [rectContour(0, 0, 20, 20), rectContour(5, 5, 15, 15)];
    const j = judgeInk(eo, eo, still(eo), { fillRule: 'evenodd' });
    expect(Math.abs(j.countersArea - hole)).toBeLessThanOrEqual(2 * 10 * cell(j) + 1e-9);
    // Under nonzero the same contours paint it: no counter.
    expect(judgeInk(eo, eo, still(eo), NZ).countersArea).toBe(0);
  });
});

describe('judgeInk: fill rules and sharing', () => {
  test('two overlapping squares of one orientation: nonzero paints the union, evenodd leaves the overlap out', () => {
    const two = [rectContour(0, 0, 10, 10), rectContour(5, 0, 15, 10)];
    const nz = judgeInk(two, two, still(two), NZ);
    expect(Math.abs(nz.areaFrom - 150)).toBeLessThanOrEqual(15 * nz.cell);
    const eo = judgeInk(two, two, still(two), { fillRule: 'evenodd' });
    expect(eo.areaFrom / nz.areaFrom).toBeCloseTo(100 / 150, 9);
    expect(eo.fillRule).toBe('evenodd');
    // Opposite orientations cancel under nonzero too.
    const cancel = [rectContour(0, 0, 10, 10), reverseContour(rectContour(5, 0, 15, 10))];
    expect(judgeInk(cancel, cancel, still(cancel), NZ).areaFrom).toBeCloseTo(eo.areaFrom, 9);
  });

  test('coincident contours: a square drawn twice paints once (nonzero) or not at all (evenodd)', () => {
    const sq = rectContour(0, 0, 10, 10);
    expect(judgeInk([sq, sq], [sq], still([sq]), NZ).areaFrom).toBeCloseTo(judgeInk([sq], [sq], still([sq]), NZ).areaFrom, 9);
    expect(judgeInk([sq, sq], [sq], still([sq]), { fillRule: 'evenodd' }).areaFrom).toBe(0);
    // Two squares sharing an edge paint one rectangle; the shared edge is no boundary.
    const halves = [rectContour(0, 0, 10, 10), rectContour(10, 0, 20, 10)];
    const j = judgeInk(halves, halves, still(halves), { ...NZ, lineWeight: 'perimeter' });
    expect(Math.abs(j.areaFrom - 200)).toBeLessThanOrEqual(20 * j.cell);
    expect(j.weightFrom).toBeCloseTo((2 * 200) / 60, 2);
    // The thickness of the 20 × 10 rectangle they paint: 10 (its inscribed discs), not two 10-squares' seam.
    const k = judgeInk(halves, halves, still(halves), NZ);
    expect(Math.abs(k.weightFrom - 10)).toBeLessThanOrEqual(4 * k.cell);
  });

  test('ends that share too little ink: the measure does not apply', () => {
    const a = rectContour(0, 0, 10, 10);
    const corner = translateContour(a, 9.9, 9.9); // shares 0.01 of 100
    const j = judgeInk([a], [corner], () => [], NZ);
    expect(j.sharedArea).toBeLessThan(SHARED_INK_MIN_FRACTION * 100);
    expect(j.sharedApplies).toBe(false);
    expect(j.minSharedKept).toBe(1);
    expect(Number.isNaN(j.minSharedKeptAt)).toBe(true);
    expect(j.frames.every((f) => f.sharedKept === 1)).toBe(true);
    // Disjoint ends, and ends that paint nothing.
    expect(judgeInk([a], [translateContour(a, 20, 0)], () => [], NZ).sharedApplies).toBe(false);
    const none = judgeInk([], [], () => [], NZ);
    expect(none).toMatchObject({ sharedArea: 0, sharedApplies: false, minSharedKept: 1, lineLike: false, maxWeightDrift: 0 });
    expect(Number.isNaN(none.weightFrom)).toBe(true);
  });

  test('a frame that paints nothing keeps nothing', () => {
    const a = [rectContour(0, 0, 10, 10)];
    const j = judgeInk(a, a, () => [], { ...NZ, times: [0.3] });
    expect(j.minSharedKept).toBe(0);
    expect(j.frames[0].area).toBe(0);
  });
});

describe('maxWeightDriftOf (what the guard reads)', () => {
  test('the drift weighJudgement reports, on line-like ends and on ends that are not', () => {
    // A ring blended to a thicker ring (line-like) and a square to a moved square (not).
    const ring = (r: number, w: number) => [circleContour(50, 50, r), reverseContour(circleContour(50, 50, r - w))];
    const cases: Array<[CubicContour[], CubicContour[], CubicContour[]]> = [
      [ring(40, 4), ring(40, 8), ring(38, 12)],
      [[rectContour(0, 0, 10, 10)], [rectContour(3, 0, 13, 10)], [rectContour(1, 2, 11, 12)]],
    ];
    for (const [a, b, mid] of cases) {
      const p = paintSharedInk(a, b, () => mid, { ...NZ, times: [0.3, 0.5, 0.7] })!;
      expect(p).not.toBeNull();
      expect(maxWeightDriftOf(p)).toBe(weighJudgement(p).maxWeightDrift);
    }
    expect(weighJudgement(paintSharedInk(cases[0][0], cases[0][1], () => cases[0][2], { ...NZ, times: [0.5] })!).maxWeightDrift).toBeGreaterThan(0.2);
  });
});

describe('judgeInk: strokes', () => {
  const line: CubicContour = { closed: false, points: [0, 0, 10 / 3, 0, 20 / 3, 0, 10, 0] };
  test('a stroked segment paints L·w (butt), L·w + π(w/2)² (round caps), (L + w)·w (square caps)', () => {
    const w = 2;
    const j = (cap: 'butt' | 'round' | 'square') =>
      judgeInk([line], [line], still([line]), { ...NZ, stroke: { width: [w, w], cap }, times: [0.5] });
    const tol = (x: { cell: number }) => 2 * 12 * x.cell; // one row per horizontal edge, both edges
    const butt = j('butt'), round = j('round'), square = j('square');
    expect(Math.abs(butt.areaFrom - 20)).toBeLessThanOrEqual(tol(butt));
    expect(Math.abs(round.areaFrom - (20 + Math.PI))).toBeLessThanOrEqual(tol(round) + 0.05);
    expect(Math.abs(square.areaFrom - 24)).toBeLessThanOrEqual(tol(square));
    expect(butt.fillRule).toBe('nonzero');
    expect(butt.minSharedKept).toBeCloseTo(1, 12);
  });

  test('the width is interpolated: a line thickening from 1 to 3 keeps its shared ink', () => {
    const j = judgeInk([line], [line], still([line]), { ...NZ, stroke: { width: [1, 3], cap: 'butt' } });
    expect(j.areaTo / j.areaFrom).toBeCloseTo(3, 1);
    expect(j.minSharedKept).toBeCloseTo(1, 9);
    expect(j.frames[9].area / 20).toBeCloseTo(1, 1); // t = 0.5: width 2
  });

  test('a closed stroked square: its ring of ink, corners joined', () => {
    const sq = rectContour(0, 0, 10, 10);
    const round = judgeInk([sq], [sq], still([sq]), { ...NZ, stroke: { width: [2, 2], join: 'round' }, times: [] });
    // The ring between the squares 12 and 8 wide has area 80; round corners take 4·(1 − π/4) off
    // it; each of the 4 horizontal edges 12 long is off by at most half a row.
    expect(Math.abs(round.areaFrom - (80 - 4 + Math.PI))).toBeLessThanOrEqual(24 * round.cell);
    const bevel = judgeInk([sq], [sq], still([sq]), { ...NZ, stroke: { width: [2, 2], join: 'bevel' }, times: [] });
    expect(Math.abs(bevel.areaFrom - (80 - 2))).toBeLessThanOrEqual(24 * bevel.cell);
  });
});

describe('judgeInk: options', () => {
  const a = [rectContour(0, 0, 10, 10)];
  test.each([
    [{ fillRule: 'winding' }, /option "fillRule"/],
    [{ fillRule: 'nonzero', resolution: 4 }, /option "resolution"/],
    [{ fillRule: 'nonzero', resolution: 100.5 }, /option "resolution"/],
    [{ fillRule: 'nonzero', times: [2] }, /option "times\[0\]"/],
    [{ fillRule: 'nonzero', stroke: { width: [1, -1] } }, /option "stroke.width"/],
    [{ fillRule: 'nonzero', stroke: { width: [1, 1], cap: 'flat' } }, /option "stroke.cap"/],
  ])('bad options are RangeErrors naming the option: %j', (o, message) => {
    expect(() => judgeInk(a, a, still(a), o as unknown as InkJudgeOptions)).toThrow(RangeError);
    expect(() => judgeInk(a, a, still(a), o as unknown as InkJudgeOptions)).toThrow(message);
  });
  test('a frame function that returns no array is a TypeError', () => {
    expect(() => judgeInk(a, a, () => null as unknown as CubicContour[], NZ)).toThrow(TypeError);
  });
  test('the resolution is recorded and only refines the figures', () => {
    const ring = [circleContour(0, 0, 10), reverseContour(circleContour(0, 0, 8))];
    const moved = () => ring.map((c) => translateContour(c, 0.7, 0.4));
    const coarse = judgeInk(ring, ring, moved, { ...NZ, resolution: 128 });
    const fine = judgeInk(ring, ring, moved, { ...NZ, resolution: 1024 });
    expect(coarse.resolution).toBe(128);
    expect(Math.abs(coarse.minSharedKept - fine.minSharedKept)).toBeLessThan(0.02);
    // The thickness measure's cells: one lattice spacing at 128 lines (0.16), 1/256 of the box at 1024 (0.08).
    expect(Math.abs(coarse.weightFrom - fine.weightFrom)).toBeLessThan(0.35);
    expect(Math.abs(fine.weightFrom - 2)).toBeLessThan(0.1);
  });
});

/** Shared ink kept at t by point sampling: the winding number at every point of a fine grid. */
function sampledKept(from: readonly CubicContour[], to: readonly CubicContour[], frame: readonly CubicContour[], box: number, n: number): number {
  const flat = (cs: readonly CubicContour[]) => cs.map((c) => ({ ...flattenContour(c, box * 1e-4), closed: true }));
  const A = flat(from), B = flat(to), F = flat(frame);
  let shared = 0, kept = 0;
  for (let i = 0; i < n; i++) {
    for (let j = 0; j < n; j++) {
      const x = ((i + 0.37) * box) / n, y = ((j + 0.61) * box) / n;
      if (containsPoint(A, x, y) && containsPoint(B, x, y)) {
        shared++;
        if (containsPoint(F, x, y)) kept++;
      }
    }
  }
  return kept / shared;
}

const mdi = (name: string) => /\sd="([^"]+)"/.exec(readFileSync(`node_modules/@mdi/svg/svg/${name}.svg`, 'utf8'))![1];

describe('judgeInk: real icons', () => {
  test.each([['wifi-off', 'wifi'], ['bell-off', 'bell'], ['menu', 'close']])('%s → %s: agrees with point sampling', (a, b) => {
    // Filled frames (the oracle samples fills; menu → close is otherwise blended by its centre lines).
    const doc = blend(mdi(a), mdi(b), { centreLines: false });
    const from = frameContours(doc, 0), to = frameContours(doc, 1);
    const j = judgeInk(from, to, (t) => frameContours(doc, t), { fillRule: doc.fillRule });
    expect(j.sharedApplies).toBe(true);
    expect(j.frames).toHaveLength(19);
    const t = j.minSharedKeptAt;
    expect(Math.abs(sampledKept(from, to, frameContours(doc, t), 24, 160) - j.minSharedKept)).toBeLessThan(0.02);
    // Ends keep everything.
    const ends = judgeInk(from, to, (u) => frameContours(doc, u), { fillRule: doc.fillRule, times: [0, 1] });
    expect(ends.frames.map((f) => f.sharedKept)).toEqual([1, 1]);
    expect(ends.maxWeightDrift).toBeCloseTo(0, 9);
  });

  test('wifi-off → wifi: both ends band-like (3-unit arcs); the least-work blend loses common ink', () => {
    const doc = blend(mdi('wifi-off'), mdi('wifi'), { guard: false });
    const j = judgeInk(frameContours(doc, 0), frameContours(doc, 1), (t) => frameContours(doc, t), { fillRule: 'nonzero' });
    expect(j.lineLike).toBe(true);
    // mdi draws the arcs between radii 3, 6 and 9 (M12,3 … 12,6): 3 units wide; the dot is a
    // sector 6 deep and the slash 1.8 wide, so the thickness reads about 3 and 2·area/perimeter,
    // which counts every end and corner, less.
    for (const w of [j.weightFrom, j.weightTo]) {
      expect(w).toBeGreaterThan(2.7);
      expect(w).toBeLessThan(3.3);
    }
    const p = judgeInk(frameContours(doc, 0), frameContours(doc, 1), () => [], { fillRule: 'nonzero', times: [], lineWeight: 'perimeter' });
    expect(p.weightFrom).toBeLessThan(j.weightFrom);
    expect(p.weightTo).toBeLessThan(j.weightTo);
    // The least-work blend (no guard) pairs the arcs across each other: common ink is lost mid-way.
    expect(j.minSharedKept).toBeLessThan(0.9);
  });
});

// Contours biased toward degenerate input: points, slivers, repeated contours, tiny shapes.
const coord = fc.oneof(fc.integer({ min: -8, max: 8 }), fc.double({ min: -8, max: 8, noNaN: true }));
const polygon = fc.array(fc.tuple(coord, coord), { minLength: 1, maxLength: 7 }).map((ps) => polygonContour(ps.flat()));
const degenerate = fc.oneof(
  polygon,
  coord.map((x) => polygonContour([x, x, x, x, x, x])), // a point
  fc.tuple(coord, coord).map(([x, y]) => polygonContour([x, y, x + 1e-9, y, x + 2, y])), // a sliver of no area
  fc.tuple(coord, coord, fc.double({ min: 1e-6, max: 0.01, noNaN: true })).map(([x, y, s]) => rectContour(x, y, x + s, y + s)), // tiny
);
const shape = fc.array(degenerate, { minLength: 0, maxLength: 4 }).chain((cs) =>
  fc.boolean().map((dup) => (dup && cs.length > 0 ? [...cs, cs[0]] : cs)));

describe('judgeInk: properties', () => {
  test('figures stay in range, a blend of a shape with itself keeps all its ink, the ends keep theirs', () => {
    fc.assert(fc.property(shape, shape, fc.constantFrom<'nonzero' | 'evenodd'>('nonzero', 'evenodd'), (a, b, fillRule) => {
      const j = judgeInk(a, b, (t) => (t < 0.5 ? a : b), { fillRule, times: [0, 0.25, 0.75, 1], resolution: 64 });
      expect(j.sharedArea).toBeGreaterThanOrEqual(0);
      expect(j.sharedArea).toBeLessThanOrEqual(Math.min(j.areaFrom, j.areaTo) + 1e-9);
      for (const f of j.frames) {
        expect(f.sharedKept).toBeGreaterThanOrEqual(0);
        expect(f.sharedKept).toBeLessThanOrEqual(1);
        expect(Number.isFinite(f.area)).toBe(true);
        if (f.weightDrift !== null) expect(f.weightDrift).toBeGreaterThanOrEqual(0);
      }
      expect(j.frames[0].sharedKept).toBeCloseTo(1, 9);
      expect(j.frames[3].sharedKept).toBeCloseTo(1, 9);
      const self = judgeInk(a, a, () => a, { fillRule, times: [0.5], resolution: 64 });
      expect(self.minSharedKept).toBeCloseTo(1, 9);
      expect(self.maxWeightDrift).toBeCloseTo(0, 9);
      // Even-odd never paints more than nonzero.
      const nz = judgeInk(a, a, () => a, { fillRule: 'nonzero', times: [], resolution: 64 });
      const eo = judgeInk(a, a, () => a, { fillRule: 'evenodd', times: [], resolution: 64 });
      expect(eo.areaFrom).toBeLessThanOrEqual(nz.areaFrom + 1e-9);
    }), { numRuns: 300 });
  });

  test('the painted area of one convex polygon is its area, within a row per unit of width', () => {
    fc.assert(fc.property(fc.double({ min: 0.5, max: 20, noNaN: true }), fc.double({ min: 0.5, max: 20, noNaN: true }), fc.double({ min: 0, max: Math.PI, noNaN: true }), (w, hgt, phi) => {
      const c = Math.cos(phi), s = Math.sin(phi);
      const pts = [[0, 0], [w, 0], [w, hgt], [0, hgt]].flatMap(([x, y]) => [x * c - y * s, x * s + y * c]);
      const j = judgeInk([polygonContour(pts)], [polygonContour(pts)], () => [], { fillRule: 'nonzero', times: [] });
      expect(Math.abs(j.areaFrom - w * hgt)).toBeLessThanOrEqual(2 * (w + hgt) * j.cell + 1e-9);
    }), { numRuns: 200 });
  });
});
