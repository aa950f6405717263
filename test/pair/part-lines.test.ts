// Stroked centre lines: a stroke has no direction, so pairs are searched both ways
// (pair-contours.ts eitherWay), and where one drawing has more lines than the other, lines may
// part at their corners (src/pair/part-lines.ts) when that costs less work.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { judgeInk } from '../../src/analyze/ink.js';
import { blend } from '../../src/blend/blend.js';
import { frameContours } from '../../src/frame/frame-contours.js';
import { closedRun, MAX_NEAREST_WORK, partedByNearest, partedLines, PART_CORNER, subCubic, twoRunCuts } from '../../src/pair/part-lines.js';

/** Samples per cubic of partedByNearest. */
const NEAREST = 16;
import { cubicPoint } from '../../src/geom/cubic.js';
import type { Contour, CubicContour, Shape } from '../../src/shape/types.js';
import { parsePath } from '../../src/svg/parse-path.js';

const lines = (d: string): Shape => ({ fillRule: 'nonzero', contours: parsePath(d).map((c) => ({ ...c, area: 0, depth: 0, parent: -1 })) });
const stroke = { paint: 'stroke' as const, stroke: { width: 2, cap: 'round' as const, join: 'round' as const } };
const TIMES = Array.from({ length: 19 }, (_, i) => (i + 1) / 20);

/** The segments' end points of a contour, as [x, y] pairs. */
const joints = (c: Pick<Contour, 'points'>) => {
  const out: Array<[number, number]> = [];
  for (let i = 0; i < c.points.length; i += 6) out.push([c.points[i], c.points[i + 1]]);
  return out;
};

describe('a stroke is searched both ways', () => {
  // Heroicons' chevron-left and chevron-right (24 × 24, drawn from opposite ends).
  const left = 'M15.75 19.5 8.25 12l7.5-7.5', right = 'm8.25 4.5 7.5 7.5-7.5 7.5';

  test('a chevron turned the other way flips through a straight line: half-way every point is on x = 12', () => {
    const doc = blend(left, right, { ...stroke, guard: false });
    // Flipped, each point moves straight across (x → 24 − x): the linear path halves it onto x = 12.
    for (const c of frameContours(doc, 0.5)) for (let i = 0; i < c.points.length; i += 2) expect(c.points[i]).toBeCloseTo(12, 6);
    // The ends are still the inputs' lines (the second one traversed the other way).
    const [at1] = frameContours(doc, 1);
    expect(joints(at1).map(([x, y]) => `${x},${y}`).sort()).toEqual(['15.75,12', '8.25,19.5', '8.25,4.5'].sort());
  });

  test('so the ink both chevrons paint where they cross stays painted (a half turn swept it away)', () => {
    const doc = blend(left, right, stroke);
    const ink = judgeInk(parsePath(left), parsePath(right), (t) => frameContours(doc, t), { fillRule: 'nonzero', times: TIMES, stroke: { width: [2, 2], cap: 'round', join: 'round' } });
    expect(ink.sharedApplies).toBe(true);
    expect(ink.minSharedKept).toBeGreaterThanOrEqual(0.9);
  });

  test('a line drawn the other way at the same place does not move at all', () => {
    const doc = blend('M2 2L20 5L22 18', 'M22 18L20 5L2 2', { ...stroke, guard: false });
    const [a, b] = [frameContours(doc, 0)[0], frameContours(doc, 1)[0]];
    for (let i = 0; i < a.points.length; i++) expect(b.points[i]).toBeCloseTo(a.points[i], 9);
  });
});

describe('lines part at their corners', () => {
  test('partedLines: an open line at its sharpest corner, a closed one at pairs of corners; a curve without corners not at all', () => {
    const check = lines('M20 6L9 17L4 12');
    const [one] = partedLines(check, 1);
    expect(one.shape.contours.map(joints)).toEqual([[[20, 6], [9, 17]], [[9, 17], [4, 12]]]);
    expect(one.origin).toEqual([0, 0]);
    // A triangle: three corners, three pairs of them, each two open lines that run round it once.
    const tri = lines('M5 3L19 12L5 21Z');
    const parts = partedLines(tri, 1);
    expect(parts).toHaveLength(3);
    for (const p of parts) {
      expect(p.shape.contours.every((c) => !c.closed)).toBe(true);
      expect(p.shape.contours.reduce((n, c) => n + (c.points.length - 2) / 6, 0)).toBe((tri.contours[0].points.length - 2) / 6);
    }
    // A shallow bend (30°) and a circle have no corner to part at.
    expect(partedLines(lines('M0 0L10 0L20 5.77'), 1)).toEqual([]);
    expect(partedLines(lines('M0 5A5 5 0 1 0 10 5A5 5 0 1 0 0 5Z'), 1)).toEqual([]);
    expect(partedLines(check, 0)).toEqual([]);
  });

  test('property: the parts of random polylines are the line\'s own segments, each once, cut only at corners of at least 60°', () => {
    const pt = fc.tuple(fc.integer({ min: 0, max: 8 }), fc.integer({ min: 0, max: 8 }));
    const poly = fc.record({ closed: fc.boolean(), pts: fc.array(pt, { minLength: 2, maxLength: 7 }) })
      .filter(({ pts }) => pts.every((p, i) => i === 0 || String(p) !== String(pts[i - 1])))
      .map(({ closed, pts }) => `M${pts.map(([x, y]) => `${x} ${y}`).join('L')}${closed ? 'Z' : ''}`);
    let parted = 0;
    fc.assert(fc.property(fc.array(poly, { minLength: 1, maxLength: 3 }), fc.integer({ min: 1, max: 2 }), (ds, cuts) => {
      const shape = lines(ds.join(''));
      for (const p of partedLines(shape, cuts)) {
        parted++;
        expect(p.origin).toHaveLength(p.shape.contours.length);
        // Every segment of every input line is in exactly one part, as it was.
        const seg = (c: Pick<CubicContour, 'points'>) => Array.from({ length: (c.points.length - 2) / 6 }, (_, s) => c.points.slice(6 * s, 6 * s + 8).join(','));
        expect(p.shape.contours.flatMap(seg).sort()).toEqual(shape.contours.flatMap(seg).sort());
        // Each part starts at its line's start or at a corner of at least PART_CORNER.
        for (const [k, c] of p.shape.contours.entries()) {
          const line = shape.contours[p.origin[k]];
          if (c === line) continue;
          expect(c.closed).toBe(false);
          const segs = (line.points.length - 2) / 6;
          const j = seg(line).indexOf(seg(c)[0]);
          if (!line.closed && j === 0) continue;
          const prev = line.points.slice(6 * ((j - 1 + segs) % segs), 6 * ((j - 1 + segs) % segs) + 8);
          const into = [prev[6] - prev[4], prev[7] - prev[5]], out = [c.points[2] - c.points[0], c.points[3] - c.points[1]];
          const turn = Math.abs(Math.atan2(into[0] * out[1] - into[1] * out[0], into[0] * out[0] + into[1] * out[1]));
          expect(turn).toBeGreaterThanOrEqual(PART_CORNER - 1e-12);
        }
      }
    }), { numRuns: 200 });
    expect(parted).toBeGreaterThan(20);
  });

  test('a check becomes the two strokes of an X: it parts at its corner, both parts pair, nothing grows from a point', () => {
    // Lucide's check and x (24 × 24).
    const doc = blend('M20 6 9 17l-5-5', 'M18 6 6 18M6 6l12 12', stroke);
    const paired = doc.contours.filter((c) => c.source.from !== null && c.source.to !== null);
    expect(paired).toHaveLength(2);
    expect(doc.contours).toHaveLength(2);
    // Both parts are of the check's one line (the document names the input line).
    expect(paired.map((c) => c.source.from)).toEqual([0, 0]);
    expect(paired.map((c) => c.source.to).sort()).toEqual([0, 1]);
    // The ends paint the inputs: at t = 0 the two parts run on the check and meet at its corner.
    const at0 = frameContours(doc, 0).flatMap(joints);
    const key = ([x, y]: [number, number]) => `${Math.round(x * 1e6) / 1e6},${Math.round(y * 1e6) / 1e6}`;
    for (const p of ['20,6', '9,17', '4,12']) expect(at0.map(key)).toContain(p);
    // (Knots inserted on the way lie on the check's two arms: y = 26 − x, and y = x + 8.)
    for (const [x, y] of at0) expect(Math.min(Math.abs(y - (26 - x)), Math.abs(y - (x + 8)))).toBeLessThan(1e-6);
  });

  test('bounded: drawings of more than 16 lines are not parted (each parting costs a plan)', () => {
    const bars = (n: number) => Array.from({ length: n }, (_, k) => `M${40 + 3 * k} 0L${40 + 3 * k} 10`).join('');
    const v = 'M0 10L5 0L10 10', arms = 'M0 10L5 0M5 0L10 10';
    const parted = (n: number) => blend(v + bars(n), arms + bars(n), { ...stroke, guard: false }).contours.every((c) => c.source.from !== null && c.source.to !== null);
    // With 14 bars (the arms' drawing has 16 lines) the V parts into the two arms; with 15 (17
    // lines) one arm grows from a point.
    expect(parted(14)).toBe(true);
    expect(parted(15)).toBe(false);
  });
});

describe('closed lines part where the nearest line of the other drawing changes', () => {
  // Feather's play and pause (24 × 24): a triangle over two bars.
  const tri = 'M5 3L19 12L5 21Z', bars = 'M6 4H10V20H6ZM14 4H18V20H14Z';

  test('subCubic traces the cubic between its parameters (the closed form at every parameter)', () => {
    const num = fc.double({ min: -10, max: 10, noNaN: true });
    fc.assert(fc.property(fc.array(num, { minLength: 8, maxLength: 8 }), fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: 0, max: 1, noNaN: true }), (c, x, y) => {
      const [t0, t1] = x < y ? [x, y] : [y, x];
      if (t1 - t0 < 1e-6) return;
      const part = subCubic(c, t0, t1);
      for (const s of [0, 0.25, 0.5, 0.8, 1]) {
        const [px, py] = cubicPoint(part, s), [qx, qy] = cubicPoint(c, t0 + s * (t1 - t0));
        expect(Math.hypot(px - qx, py - qy)).toBeLessThan(1e-9 * (1 + Math.hypot(qx, qy)));
      }
    }), { numRuns: 300, seed: 21 });
  });

  test('closedRun: once round from the seam is the contour itself; two runs that meet trace it all', () => {
    const c = parsePath(tri)[0];
    const segs = (c.points.length - 2) / 6;
    const whole = closedRun(c.points, segs, 0, segs);
    for (let i = 0; i < c.points.length; i++) expect(whole[i]).toBeCloseTo(c.points[i], 12);
    const a = closedRun(c.points, segs, 0.5, 2.25), b = closedRun(c.points, segs, 2.25, 3.5);
    // Each run ends where the other starts, and their cubics are 2 + 1 and 1 + 1 pieces.
    expect(a.slice(-2)).toEqual(b.slice(0, 2));
    expect(b.slice(-2).map((v, i) => v - a[i])).toEqual([0, 0]);
    expect([(a.length - 2) / 6, (b.length - 2) / 6]).toEqual([3, 2]);
  });

  test('twoRunCuts: two long runs give their two starts; short runs merge away; one label or three long runs give none', () => {
    const seq = (...runs: Array<[number, number]>) => runs.flatMap(([label, n]) => Array.from({ length: n }, () => label));
    expect(twoRunCuts(seq([0, 10], [1, 10]), 3)).toEqual([0, 10]);
    expect(twoRunCuts(seq([1, 4], [0, 10], [1, 6]), 3)).toEqual([4, 14]);
    // A blip of two samples of label 2 joins the run before it.
    expect(twoRunCuts(seq([0, 10], [2, 2], [0, 3], [1, 10]), 3)).toEqual([0, 15]);
    expect(twoRunCuts(seq([0, 20]), 3)).toBeNull();
    expect(twoRunCuts(seq([0, 10], [1, 10], [2, 10]), 3)).toBeNull();
    expect(twoRunCuts(seq([0, 10], [1, 10], [0, 10], [1, 10]), 3)).toBeNull();
  });

  test('property: whenever twoRunCuts answers, the labels just after each cut differ and each long stretch between cuts is mostly one label', () => {
    fc.assert(fc.property(fc.array(fc.integer({ min: 0, max: 2 }), { minLength: 2, maxLength: 40 }), fc.integer({ min: 1, max: 6 }), (labels, minRun) => {
      const cuts = twoRunCuts(labels, minRun);
      if (!cuts) return;
      const [a, b] = cuts;
      expect(a).toBeLessThan(b);
      expect(labels[a]).not.toBe(labels[b]);
      expect(labels[a]).not.toBe(labels[(a - 1 + labels.length) % labels.length]);
      expect(labels[b]).not.toBe(labels[b - 1]);
      expect(b - a).toBeGreaterThanOrEqual(minRun);
      expect(labels.length - (b - a)).toBeGreaterThanOrEqual(minRun);
    }), { numRuns: 500, seed: 7 });
  });

  test('a triangle over two bars parts across its slanted sides, half-way between the bars (x = 12)', () => {
    const parted = partedByNearest(lines(tri), lines(bars));
    expect(parted).toHaveLength(1);
    const [p] = parted;
    expect(p.origin).toEqual([0, 0]);
    expect(p.shape.contours.every((c) => !c.closed)).toBe(true);
    const [a, b] = p.shape.contours;
    // The two parts meet at both ends, and the meeting points lie on the slanted sides at x ≈ 12
    // (to within the sampling: a sixteenth of a side).
    expect(a.points.slice(-2)).toEqual(b.points.slice(0, 2));
    expect(b.points.slice(-2)).toEqual(a.points.slice(0, 2));
    for (const [x, y] of [a.points.slice(0, 2), b.points.slice(0, 2)]) {
      expect(Math.abs(x - 12)).toBeLessThan(1);
      expect(Math.min(Math.abs(y - (3 + ((x - 5) * 9) / 14)), Math.abs(y - (21 - ((x - 5) * 9) / 14)))).toBeLessThan(1e-9);
    }
    // Bounded: samples of the closed lines times samples of the other drawing, (3n·16)·(8m·16),
    // at most MAX_NEAREST_WORK: n = 21, m = 31 make 3,999,744 and part; m = 32 makes 4,128,768 and does not.
    const fine = (d: string, n: number) => lines(d).contours.map((c) => {
      const pts = [c.points[0], c.points[1]];
      for (let s = 0; s < (c.points.length - 2) / 6; s++) {
        const q = c.points.slice(6 * s, 6 * s + 8);
        for (let k = 1; k <= n; k++) {
          const [x0, y0] = cubicPoint(q, (k - 1) / n), [x1, y1] = cubicPoint(q, k / n);
          pts.push(x0 + (x1 - x0) / 3, y0 + (y1 - y0) / 3, x0 + (2 * (x1 - x0)) / 3, y0 + (2 * (y1 - y0)) / 3, x1, y1);
        }
      }
      return { ...c, points: pts };
    });
    const big = (d: string, n: number): Shape => ({ fillRule: 'nonzero', contours: fine(d, n) });
    expect(3 * 21 * NEAREST * 8 * 31 * NEAREST).toBeLessThanOrEqual(MAX_NEAREST_WORK);
    expect(3 * 21 * NEAREST * 8 * 32 * NEAREST).toBeGreaterThan(MAX_NEAREST_WORK);
    expect(partedByNearest(big(tri, 21), big(bars, 31))).toHaveLength(1);
    expect(partedByNearest(big(tri, 21), big(bars, 32))).toEqual([]);
    // Lines with one nearest line, or a drawing of one line, part nowhere.
    expect(partedByNearest(lines(tri), lines('M6 4H18V20H6Z'))).toEqual([]);
    expect(partedByNearest(lines('M6 4H18V20H6Z'), lines(bars)).length).toBeLessThanOrEqual(1);
  });

  test('play → pause splits the triangle: each half becomes a bar, nothing grows from a point, and more of the ink both paint stays', () => {
    const doc = blend(tri, bars, stroke);
    expect(doc.contours).toHaveLength(2);
    expect(doc.contours.map((c) => c.source.from)).toEqual([0, 0]);
    expect(doc.contours.map((c) => c.source.to).sort()).toEqual([0, 1]);
    // t = 0 runs on the triangle, t = 1 on the bars' outlines.
    const onTri = ([x, y]: [number, number]) => Math.min(Math.abs(x - 5), Math.abs(y - (3 + ((x - 5) * 9) / 14)), Math.abs(y - (21 - ((x - 5) * 9) / 14)));
    for (const c of frameContours(doc, 0)) for (const p of joints(c)) expect(onTri(p)).toBeLessThan(1e-4);
    const onBars = ([x, y]: [number, number]) => Math.min(...[6, 10, 14, 18].map((v) => Math.abs(x - v)), ...[4, 20].map((v) => Math.abs(y - v)));
    for (const c of frameContours(doc, 1)) for (const p of joints(c)) expect(onBars(p)).toBeLessThan(1e-4);
    const judge = (d: typeof doc) => judgeInk(parsePath(tri), parsePath(bars), (t) => frameContours(d, t), { fillRule: 'nonzero', times: TIMES, stroke: { width: [2, 2], cap: 'round', join: 'round' } });
    const ink = judge(doc);
    expect(ink.sharedApplies).toBe(true);
    expect(ink.minSharedKept).toBeGreaterThanOrEqual(0.8);
  });
});
