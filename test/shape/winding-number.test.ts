// Tests of windingNumber: orientation sign, multiple windings, rays through vertices.
import { describe, expect, test } from 'vitest';
import fc from 'fast-check';
import { WindingRows, windingNumber } from '../../src/shape/winding-number.js';
import type { Polyline } from '../../src/shape/polyline.js';

const square: Polyline = { closed: true, vertices: [0, 0, 10, 0, 10, 10, 0, 10, 0, 0] };
const cwSquare: Polyline = { closed: true, vertices: [0, 0, 0, 10, 10, 10, 10, 0] };

describe('windingNumber', () => {
  test('windingNumber is +1 inside a counter-clockwise (y-up) square, −1 inside a clockwise one, 0 outside', () => {
    expect(windingNumber(square, 5, 5)).toBe(1);
    expect(windingNumber(cwSquare, 5, 5)).toBe(-1);
    expect(windingNumber(square, 15, 5)).toBe(0);
    expect(windingNumber(square, -1, 5)).toBe(0);
    expect(windingNumber(square, 5, 11)).toBe(0);
  });

  test('windingNumber counts a polygon wound twice as 2', () => {
    const twice: Polyline = { closed: true, vertices: [0, 0, 10, 0, 10, 10, 0, 10, 0, 0, 10, 0, 10, 10, 0, 10] };
    expect(windingNumber(twice, 5, 5)).toBe(2);
  });

  test('windingNumber counts a ray through a vertex once (half-open edges)', () => {
    const diamond: Polyline = { closed: true, vertices: [5, 0, 10, 5, 5, 10, 0, 5] };
    expect(windingNumber(diamond, 5, 5)).toBe(1);
    expect(windingNumber(diamond, 2, 5)).toBe(1);
    expect(windingNumber(diamond, -2, 5)).toBe(0);
    expect(windingNumber(diamond, 12, 5)).toBe(0);
  });

  test('windingNumber of the pentagram is 2 at the centre and 1 in the points', () => {
    const v: number[] = [];
    for (let i = 0; i < 5; i++) {
      const a = Math.PI / 2 + (i * 4 * Math.PI) / 5;
      v.push(Math.cos(a), Math.sin(a));
    }
    const star: Polyline = { closed: true, vertices: v };
    expect(windingNumber(star, 0, 0)).toBe(2);
    expect(windingNumber(star, 0, 0.8)).toBe(1);
  });

  test('windingNumber of an open polyline is 0', () => {
    expect(windingNumber({ closed: false, vertices: square.vertices }, 5, 5)).toBe(0);
  });
});

describe('WindingRows', () => {
  // Vertices on a coarse lattice half the time, so that the queries run through vertices and
  // along horizontal edges (the half-open rule's cases), anywhere otherwise.
  const coord = fc.oneof(fc.integer({ min: -3, max: 3 }).map((k) => k * 10), fc.double({ min: -40, max: 40, noNaN: true }));
  test('gives exactly windingNumber()\'s answer at every query, heights repeated as on a grid (seeded property)', () => {
    fc.assert(fc.property(
      fc.array(coord, { minLength: 2, maxLength: 30 }), fc.boolean(),
      fc.array(fc.tuple(coord, fc.integer({ min: 0, max: 4 })), { minLength: 1, maxLength: 40 }),
      fc.array(coord, { minLength: 5, maxLength: 5 }),
      (xs, closed, queries, heights) => {
        const vertices = xs.length % 2 ? xs.slice(1) : xs;
        const p = { closed, vertices };
        const rows = new WindingRows(p);
        for (const [x, h] of queries) expect(rows.at(x, heights[h])).toBe(windingNumber(p, x, heights[h]));
      },
    ), { numRuns: 500 });
  });
});
