// findCrossings: crossings and touchings of polylines with known answers, the tolerance policy,
// and oracles on random polylines: the brute-force count of proper edge crossings (generic
// coordinates, τ = 0) and the Jordan-curve parity of two closed curves' crossings.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { findCrossings } from '../../src/analyze/find-crossings.js';
import type { Polyline } from '../../src/shape/polyline.js';
import { arbUniform } from '../helpers/arbitraries.js';
import { exactOrientSign, exactProperCrossing, exactSegmentsMeet } from './exact.js';

const closed = (...v: number[]): Polyline => ({ closed: true, vertices: v });
const open = (...v: number[]): Polyline => ({ closed: false, vertices: v });
const square = (x: number, y: number, s: number, ccw = true): Polyline =>
  ccw ? closed(x, y, x + s, y, x + s, y + s, x, y + s) : closed(x, y, x, y + s, x + s, y + s, x + s, y);
const count = (p: Polyline[], tol = 0) => findCrossings(p, tol).length;

describe('findCrossings: known configurations', () => {
  test('a figure-eight crosses itself once, at its middle', () => {
    const c = findCrossings([closed(0, 0, 2, 2, 2, 0, 0, 2)], 0);
    expect(c).toEqual([{ contours: [0, 0], point: [1, 1] }]);
    expect(count([closed(0, 0, 2, 2, 2, 0, 0, 2)], 0.01)).toBe(1);
  });

  test('two disjoint squares do not cross; overlapping ones cross twice', () => {
    expect(count([square(0, 0, 1), square(2, 0, 1)])).toBe(0);
    const c = findCrossings([square(0, 0, 2), square(1, 1, 2)], 0);
    expect(c.map((x) => x.contours)).toEqual([[0, 1], [0, 1]]);
    expect(c.map((x) => x.point).sort()).toEqual([[1, 2], [2, 1]]);
  });

  test('touching squares do not cross: shared edge, partly shared edge, shared vertex, any orientation', () => {
    for (const tol of [0, 1e-9, 0.01]) {
      for (const ccw of [true, false]) {
        expect(count([square(0, 0, 1), square(1, 0, 1, ccw)], tol)).toBe(0); // shared edge
        expect(count([square(0, 0, 2), square(2, 1, 2, ccw)], tol)).toBe(0); // partly shared edge
        expect(count([square(0, 0, 1), square(1, 1, 1, ccw)], tol)).toBe(0); // shared vertex
        expect(count([square(0, 0, 2), square(2, 0.5, 1, ccw)], tol)).toBe(0); // edge inside an edge
        expect(count([square(0, 0, 4), square(0, 1, 1, !ccw)], tol)).toBe(0); // hole touching its outline from inside
      }
    }
  });

  test('a square with a hole is clean; a hole that pokes out of its outline crosses it twice', () => {
    expect(count([square(0, 0, 10), square(3, 3, 4, false)])).toBe(0);
    const c = findCrossings([square(0, 0, 10), square(7, 3, 4, false)], 0);
    expect(c.length).toBe(2);
    expect(c.every((x) => x.contours[0] === 0 && x.contours[1] === 1)).toBe(true);
  });

  test('a crossing exactly through a vertex counts once; passing by a vertex does not count', () => {
    // Enters the square [0,2]² through its corner (2, 2), leaves across its right edge.
    expect(findCrossings([square(0, 0, 2), closed(3, 3, 1, 1, 3, 0)], 0).length).toBe(2);
    expect(findCrossings([square(0, 0, 2), closed(3, 3, 1, 1, 3, 0)], 0.01).length).toBe(2);
    // A vertex on the bottom edge, coming from below and going inside.
    expect(findCrossings([square(0, 0, 2), closed(0.5, -1, 1, 0, 1.5, 1, 3, -1)], 0).length).toBe(2);
    // Touches the corner from outside only.
    expect(count([square(0, 0, 2), closed(3, 3, 2, 2, 3, 1.5)])).toBe(0);
    // A vertex touching the bottom edge from below.
    expect(count([square(0, 0, 2), closed(0.5, -1, 1, 0, 1.5, -1)])).toBe(0);
  });

  test('a contour through one point twice: crossing there when its arms alternate, touching otherwise', () => {
    expect(findCrossings([closed(0, 0, 1, 1, 2, 2, 2, 0, 1, 1, 0, 2)], 0)).toEqual([{ contours: [0, 0], point: [1, 1] }]);
    expect(count([closed(0, 0, 1, 1, 2, 0, 2, 2, 1, 1, 0, 2)])).toBe(0);
  });

  test('tolerance: overlaps and gaps shallower than τ are contacts, deeper ones cross', () => {
    const gap = (d: number) => [square(0, 0, 1), square(1 + d, 0.2, 1)];
    expect(count(gap(1e-9), 1e-6)).toBe(0);
    expect(count(gap(-1e-9), 1e-6)).toBe(0);
    expect(count(gap(-1e-9), 0)).toBe(2); // exact topology: they do overlap
    expect(count(gap(-1e-3), 1e-6)).toBe(2);
    // A tiny curl (smaller than τ) in a contour is not a self-crossing (its edges cross 3 times).
    const loop = closed(0, 0, 5, 0, 5.001, 0.001, 5.001, -0.001, 5, 0.0005, 10, 0, 10, 10, 0, 10);
    expect(count([loop], 0)).toBe(3);
    expect(count([loop], 0.01)).toBe(0);
  });

  test('open polylines: an open path crossing a closed one, and itself', () => {
    expect(count([square(0, 0, 2), open(-1, 1, 3, 1)])).toBe(2);
    expect(count([open(0, 0, 2, 2, 2, 0, 0, 2)])).toBe(1);
    expect(count([open(0, 0, 2, 0, 2, 2, 0, 2)])).toBe(0); // not closed: no closing edge
  });

  test('repeated vertices and a contour collapsed to a point are harmless', () => {
    expect(count([closed(0, 0, 0, 0, 2, 0, 2, 0, 2, 2, 0, 2, 0, 0)])).toBe(0);
    expect(count([square(0, 0, 2), closed(1, 0, 1, 0, 1, 0)])).toBe(0);
    expect(count([square(0, 0, 2), closed(1, 1, 1, 1)])).toBe(0);
  });

  test('rejects a negative or non-finite tolerance', () => {
    expect(() => findCrossings([], -1)).toThrow(RangeError);
    expect(() => findCrossings([], Number.NaN)).toThrow(RangeError);
  });
});

/** Random generic closed polylines: uniform coordinates, so no contacts occur (almost surely). */
const genericPolygon = fc.array(fc.tuple(arbUniform(0, 10), arbUniform(0, 10)), { minLength: 3, maxLength: 14 })
  .map((pts) => closed(...pts.flat()));

/** Exact: a polygon whose edges meet only at shared vertices of consecutive edges (no repeats, no spikes). */
function isSimplePolygon(p: Polyline): boolean {
  const v = p.vertices, n = v.length / 2;
  if (n < 3) return false;
  const edge = (i: number) => [v[2 * i], v[2 * i + 1], v[(2 * i + 2) % (2 * n)], v[(2 * i + 3) % (2 * n)]];
  for (let i = 0; i < n; i++) {
    const [ax, ay, bx, by] = edge(i);
    if (ax === bx && ay === by) return false;
    const [, , cx, cy] = edge((i + 1) % n);
    // Consecutive edges must not double back over each other.
    if (exactOrientSign(ax, ay, bx, by, cx, cy) === 0 && (bx - ax) * (cx - bx) + (by - ay) * (cy - by) < 0) return false;
    for (let j = i + 2; j < n; j++) {
      if (i === 0 && j === n - 1) continue;
      if (exactSegmentsMeet([...edge(i), ...edge(j)])) return false;
    }
  }
  return true;
}

function properCrossingsBrute(polylines: Polyline[]): Map<string, number> {
  const edges: Array<{ p: number; i: number; n: number; s: number[] }> = [];
  polylines.forEach((pl, p) => {
    const v = pl.vertices, n = v.length / 2;
    for (let i = 0; i < n; i++) edges.push({ p, i, n, s: [v[2 * i], v[2 * i + 1], v[(2 * i + 2) % (2 * n)], v[(2 * i + 3) % (2 * n)]] });
  });
  const out = new Map<string, number>();
  for (let a = 0; a < edges.length; a++) {
    for (let b = a + 1; b < edges.length; b++) {
      const e = edges[a], f = edges[b];
      if (e.p === f.p && (Math.abs(e.i - f.i) === 1 || Math.abs(e.i - f.i) === e.n - 1)) continue;
      if (exactProperCrossing([...e.s, ...f.s])) {
        const key = `${e.p},${f.p}`;
        out.set(key, (out.get(key) ?? 0) + 1);
      }
    }
  }
  return out;
}

function tally(polylines: Polyline[], tol: number): Map<string, number> {
  const out = new Map<string, number>();
  for (const c of findCrossings(polylines, tol)) {
    const key = `${c.contours[0]},${c.contours[1]}`;
    out.set(key, (out.get(key) ?? 0) + 1);
  }
  return out;
}

describe('findCrossings: oracles on random polylines', () => {
  test('generic polygons at τ = 0 (and a tiny τ): exactly the brute-force proper edge crossings', () => {
    fc.assert(fc.property(fc.array(genericPolygon, { minLength: 1, maxLength: 4 }), (polys) => {
      const brute = properCrossingsBrute(polys);
      expect(tally(polys, 0)).toEqual(brute);
      expect(tally(polys, 1e-12)).toEqual(brute);
    }), { numRuns: 300 });
  });

  test('two simple closed curves cross an even number of times (Jordan), at any τ, also when they touch', () => {
    // Integer grid points: shared vertices, shared and overlapping edges, vertices on edges.
    const gridPolygon = fc.array(fc.tuple(fc.integer({ min: 0, max: 6 }), fc.integer({ min: 0, max: 6 })), { minLength: 3, maxLength: 10 })
      .map((pts) => closed(...pts.flat()))
      .filter(isSimplePolygon);
    fc.assert(fc.property(fc.oneof(gridPolygon, genericPolygon), gridPolygon, fc.constantFrom(0, 1e-9, 0.01, 0.2), (a, b, tol) => {
      const found = findCrossings([a, b], tol);
      const mutual = found.filter((c) => c.contours[0] !== c.contours[1]).length;
      expect(mutual % 2).toBe(0);
      if (tol === 0 && isSimplePolygon(a)) expect(found.length).toBe(mutual); // simple: no self-crossing
    }), { numRuns: 1500 });
  });

  test('an open path whose ends are outside a simple polygon crosses it an even number of times', () => {
    const gridPolygon = fc.array(fc.tuple(fc.integer({ min: 0, max: 6 }), fc.integer({ min: 0, max: 6 })), { minLength: 3, maxLength: 10 })
      .map((pts) => closed(...pts.flat()))
      .filter(isSimplePolygon);
    const path = fc.array(fc.tuple(fc.integer({ min: 0, max: 6 }), fc.integer({ min: 0, max: 6 })), { minLength: 0, maxLength: 8 })
      .map((pts) => open(-3, -2, ...pts.flat(), 9, 10));
    fc.assert(fc.property(gridPolygon, path, fc.constantFrom(0, 1e-9, 0.01), (poly, p, tol) => {
      for (const order of [[poly, p], [p, poly]]) {
        const mutual = findCrossings(order, tol).filter((c) => c.contours[0] !== c.contours[1]).length;
        expect(mutual % 2).toBe(0);
      }
    }), { numRuns: 800 });
  });

  test('metamorphic: translating, reversing, rotating the start and reordering change nothing (generic input)', () => {
    fc.assert(fc.property(fc.array(genericPolygon, { minLength: 2, maxLength: 3 }), fc.integer({ min: 1, max: 5 }), (polys, shift) => {
      const total = count(polys, 1e-9);
      const self = (p: Polyline[]) => findCrossings(p, 1e-9).filter((c) => c.contours[0] === c.contours[1]).length;
      const moved = polys.map((p) => closed(...p.vertices.map((x, i) => x + (i % 2 ? 3 : -7))));
      const reversed = polys.map((p) => {
        const v = p.vertices, out: number[] = [];
        for (let i = v.length - 2; i >= 0; i -= 2) out.push(v[i], v[i + 1]);
        return closed(...out);
      });
      const rotated = polys.map((p) => {
        const n = p.vertices.length / 2, k = shift % n;
        return closed(...p.vertices.slice(2 * k), ...p.vertices.slice(0, 2 * k));
      });
      expect(count(moved, 1e-9)).toBe(total);
      expect(count(reversed, 1e-9)).toBe(total);
      expect(count(rotated, 1e-9)).toBe(total);
      expect(count([...polys].reverse(), 1e-9)).toBe(total);
      expect(self(reversed)).toBe(self(polys));
    }), { numRuns: 200 });
  });
});
