// Stroked centre lines: a stroke has no direction, so pairs are searched both ways
// (pair-contours.ts eitherWay), and where one drawing has more lines than the other, lines may
// part at their corners (src/pair/part-lines.ts) when that costs less work.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { judgeInk } from '../../src/analyze/ink.js';
import { blend } from '../../src/blend/blend.js';
import { frameContours } from '../../src/frame/frame-contours.js';
import { partedLines, PART_CORNER } from '../../src/pair/part-lines.js';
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
