import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { ClearanceField, clearance } from '../../src/pair/grid-search.js';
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
