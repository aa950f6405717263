// simplifyRing: the common ink's rings thinned (Douglas–Peucker) only where that gives up ink,
// so that the ink laid still stays inside both ends (docs/design.md §6.8).
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { simplifyRing } from '../../src/blend/shared-ink.js';
import { windingNumber } from '../../src/shape/winding-number.js';

type Ring = Array<[number, number]>;
const area = (r: Ring) => { let a = 0; for (let i = 1; i < r.length; i++) a += r[i - 1][0] * r[i][1] - r[i][0] * r[i - 1][1]; return a / 2; };
const flat = (r: Ring) => ({ closed: true, vertices: r.flat() });
/** Distance from p to the polyline r. */
const distance = (r: Ring, p: readonly [number, number]) => {
  let best = Infinity;
  for (let i = 1; i < r.length; i++) {
    const [ax, ay] = r[i - 1], [bx, by] = r[i];
    const dx = bx - ax, dy = by - ay, L = dx * dx + dy * dy;
    const t = L > 0 ? Math.max(0, Math.min(1, ((p[0] - ax) * dx + (p[1] - ay) * dy) / L)) : 0;
    best = Math.min(best, Math.hypot(p[0] - ax - t * dx, p[1] - ay - t * dy));
  }
  return best;
};
/** A star-shaped ring about the origin: radii 5 … 10 at increasing angles, closed, counter-clockwise. */
const starRing = fc.array(fc.double({ min: 5, max: 10, noNaN: true }), { minLength: 5, maxLength: 80 }).map((rs): Ring => {
  const ring: Ring = rs.map((r, i) => [r * Math.cos((2 * Math.PI * i) / rs.length), r * Math.sin((2 * Math.PI * i) / rs.length)]);
  ring.push([ring[0][0], ring[0][1]]);
  return ring;
});

describe('simplifyRing', () => {
  test('an outline only loses area, every dropped vertex within tol of the result, every kept one its own (property)', () => {
    fc.assert(fc.property(starRing, fc.double({ min: 0.01, max: 1, noNaN: true }), (ring, tol) => {
      const out = simplifyRing(ring, tol);
      expect(out[0]).toEqual(ring[0]);
      expect(out.at(-1)).toEqual(ring.at(-1));
      for (const p of out) expect(ring).toContainEqual(p);
      for (const p of ring) expect(distance(out, p)).toBeLessThanOrEqual(tol + 1e-9);
      // Inside: every vertex of the result lies in (or on) the original; the area does not grow.
      expect(area(out)).toBeLessThanOrEqual(area(ring) + 1e-9);
      for (let i = 0; i + 1 < out.length; i++) {
        const m: [number, number] = [(out[i][0] + out[i + 1][0]) / 2, (out[i][1] + out[i + 1][1]) / 2];
        // A chord's middle lies inside the original ring, or on its boundary.
        expect(windingNumber(flat(ring), m[0], m[1]) !== 0 || distance(ring, m) < 1e-9).toBe(true);
      }
    }), { numRuns: 200, seed: 8 });
  });

  test('a hole only grows (the region around it loses ink); rings of four points or fewer, and tol 0, stay as they are', () => {
    fc.assert(fc.property(starRing, fc.double({ min: 0.01, max: 1, noNaN: true }), (ring, tol) => {
      const hole = [...ring].reverse();
      expect(Math.abs(area(simplifyRing(hole, tol, true)))).toBeGreaterThanOrEqual(Math.abs(area(hole)) - 1e-9);
    }), { numRuns: 100, seed: 9 });
    const square: Ring = [[0, 0], [1, 0], [1, 1], [0, 1], [0, 0]];
    expect(simplifyRing(square, 10)).toBe(square);
    const ring: Ring = [[0, 0], [1, 0.001], [2, 0], [2, 2], [0, 2], [0, 0]];
    expect(simplifyRing(ring, 0)).toBe(ring);
    // A near-straight vertex that dents the outline inward is kept (dropping it would add ink
    // outside the ring); one that bulges outward goes (dropping it gives ink up).
    expect(simplifyRing(ring, 0.01)).toHaveLength(6);
    expect(simplifyRing([[0, 0], [1, -0.001], [2, 0], [2, 2], [0, 2], [0, 0]], 0.01)).toHaveLength(5);
  });
});
