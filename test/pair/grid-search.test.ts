import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { bestGridPoint, bestGridPointBounded, clearanceBound, ClearanceField, clearance, GRID } from '../../src/pair/grid-search.js';
import { windingNumber } from '../../src/shape/winding-number.js';
import type { Polyline } from '../../src/shape/polyline.js';

const closed = (vertices: number[]): Polyline => {
  const v = vertices.length >= 2 ? [...vertices, vertices[0], vertices[1]] : vertices;
  return { closed: true, vertices: v };
};

// Coordinates on a coarse lattice half the time, so that edges repeat, touch, run collinear or
// collapse to a point (the degenerate cases), and anywhere in a large range otherwise.
const coord = fc.oneof(fc.integer({ min: -4, max: 4 }).map((k) => k * 25), fc.double({ min: -500, max: 500, noNaN: true }));
const polyline = fc.array(coord, { minLength: 2, maxLength: 40 }).map((xs) => closed(xs.length % 2 ? xs.slice(1) : xs));

describe('ClearanceField', () => {
  it('gives exactly clearance()\'s distance, for points inside and far outside the edges\' box (seeded property)', () => {
    fc.assert(fc.property(fc.array(polyline, { minLength: 1, maxLength: 4 }), fc.array(fc.tuple(fc.double({ min: -2000, max: 2000, noNaN: true }), fc.double({ min: -2000, max: 2000, noNaN: true })), { minLength: 1, maxLength: 30 }), (polys, points) => {
      const field = new ClearanceField(polys);
      for (const [x, y] of points) expect(field.at(x, y)).toBe(clearance(polys, x, y));
    }), { numRuns: 300 });
  });

  it('a unit square: the distance to its boundary in closed form, inside and outside', () => {
    const square = closed([0, 0, 1, 0, 1, 1, 0, 1]);
    const field = new ClearanceField([square]);
    expect(field.at(0.5, 0.5)).toBe(0.5);
    expect(field.at(0.25, 0.5)).toBe(0.25);
    expect(field.at(3, 0.5)).toBe(2);
    expect(field.at(4, 5)).toBe(5);
    expect(field.at(1, 1)).toBe(0);
  });

  it('degenerate input: one point, every vertex the same, and no polyline at all', () => {
    expect(new ClearanceField([{ closed: true, vertices: [2, 3] }]).at(5, 7)).toBe(5);
    expect(new ClearanceField([closed([1, 1, 1, 1, 1, 1])]).at(4, 5)).toBe(5);
    expect(new ClearanceField([]).at(0, 0)).toBe(Infinity);
    expect(clearance([], 0, 0)).toBe(Infinity);
  });

  it('a dense grid of queries over a glyph-sized ring matches clearance() everywhere', () => {
    const ring = (r: number, n: number) => closed(Array.from({ length: n }, (_, i) => [500 + r * Math.cos((2 * Math.PI * i) / n), 500 + r * Math.sin((2 * Math.PI * i) / n)]).flat());
    const polys = [ring(400, 300), ring(150, 97)];
    const field = new ClearanceField(polys);
    for (let x = 0; x <= 1000; x += 37) for (let y = 0; y <= 1000; y += 41) expect(field.at(x, y)).toBe(clearance(polys, x, y));
  });
});

describe('bestGridPointBounded', () => {
  const box = { minX: -3, minY: 2, maxX: 7, maxY: 5 };
  it('finds bestGridPoint\'s point (least score, first in scan order on ties) for any valid bound, ties and skips included (seeded property)', () => {
    // Scores on a coarse set of values half the time (many ties), a bound at or below each (equal to it at times), skips anywhere.
    const n = (GRID + 1) * (GRID + 1);
    const cell = fc.record({
      score: fc.oneof(fc.integer({ min: 0, max: 3 }).map((k) => k / 2), fc.double({ min: -10, max: 10, noNaN: true })),
      slack: fc.oneof(fc.constant(0), fc.double({ min: 0, max: 5, noNaN: true })),
      skip: fc.boolean(),
    });
    fc.assert(fc.property(fc.array(cell, { minLength: n, maxLength: n }), (cells) => {
      let calls = 0;
      const k = (x: number, y: number) => {
        const i = Math.round(((x - box.minX) / (box.maxX - box.minX)) * (GRID + 1) - 0.5);
        const j = Math.round(((y - box.minY) / (box.maxY - box.minY)) * (GRID + 1) - 0.5);
        return i * (GRID + 1) + j;
      };
      const plain = bestGridPoint(box, (x, y) => (cells[k(x, y)].skip ? null : cells[k(x, y)].score));
      const bounded = bestGridPointBounded(box, (_x, _y, q) => (cells[q].skip ? null : cells[q].score - cells[q].slack), (_x, _y, q) => {
        calls++;
        return cells[q].score;
      });
      expect(bounded).toEqual(plain);
      expect(calls).toBeLessThanOrEqual(n);
    }), { numRuns: 60 });
  });

  it('a tight bound scores one point: a cone about (2, 3.5)', () => {
    let calls = 0;
    const score = (x: number, y: number) => Math.hypot(x - 2, y - 3.5);
    const p = bestGridPointBounded(box, (x, y) => score(x, y), (x, y) => (calls++, score(x, y)));
    expect(p).toEqual(bestGridPoint(box, score));
    expect(calls).toBeLessThanOrEqual(2);
  });

  it('clearanceBound is never below the clearance of a point inside a closed polyline (seeded property)', () => {
    fc.assert(fc.property(polyline, fc.array(fc.tuple(fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: 0, max: 1, noNaN: true })), { minLength: 1, maxLength: 20 }), (poly, ts) => {
      const v = poly.vertices;
      const xs = v.filter((_, i) => i % 2 === 0), ys = v.filter((_, i) => i % 2 === 1);
      const b = { minX: Math.min(...xs), maxX: Math.max(...xs), minY: Math.min(...ys), maxY: Math.max(...ys) };
      for (const [u, w] of ts) {
        const x = b.minX + u * (b.maxX - b.minX), y = b.minY + w * (b.maxY - b.minY);
        if (windingNumber(poly, x, y) === 0) continue;
        expect(clearanceBound(b, x, y)).toBeGreaterThanOrEqual(clearance([poly], x, y));
      }
    }), { numRuns: 300 });
  });
});
