// closeSegmentPairs (uniform grid) against the brute-force O(n²) enumeration of every pair with
// the same predicates, on random polylines biased toward degeneracy: repeated vertices,
// collinear and overlapping edges, shared vertices, everything on one line, single points.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { classifySegmentPair } from '../../src/analyze/classify-segment-pair.js';
import { areNeighbourEdges, closeSegmentPairs } from '../../src/analyze/close-segment-pairs.js';
import { buildSegmentSoup, type SegmentSoup } from '../../src/analyze/segment-soup.js';
import type { Polyline } from '../../src/shape/polyline.js';

function bruteForce(soup: SegmentSoup, tol: number): { crossings: string[]; contacts: string[] } {
  const crossings: string[] = [];
  const contacts: string[] = [];
  const { x0, y0, x1, y1, owner } = soup;
  for (let e = 0; e < soup.count; e++) {
    for (let f = e + 1; f < soup.count; f++) {
      if (owner[e] === owner[f] && areNeighbourEdges(soup, e, f, tol)) continue;
      const r = classifySegmentPair(x0[e], y0[e], x1[e], y1[e], x0[f], y0[f], x1[f], y1[f], tol);
      if (r === 'crossing') crossings.push(`${e},${f}`);
      else if (r === 'contact') contacts.push(`${e},${f}`);
    }
  }
  return { crossings, contacts };
}

function gridPairs(soup: SegmentSoup, tol: number): { crossings: string[]; contacts: string[] } {
  const p = closeSegmentPairs(soup, tol);
  const list = (a: number[]) => {
    const out: string[] = [];
    for (let k = 0; k < a.length; k += 2) out.push(`${a[k]},${a[k + 1]}`);
    return out.sort((x, y) => {
      const [a1, b1] = x.split(',').map(Number), [a2, b2] = y.split(',').map(Number);
      return a1 - a2 || b1 - b2;
    });
  };
  return { crossings: list(p.crossings), contacts: list(p.contacts) };
}

/** A vertex: a small integer grid point (ties everywhere), a generic double, or a repeat. */
const vertexStep = fc.oneof(
  { weight: 4, arbitrary: fc.tuple(fc.integer({ min: 0, max: 8 }), fc.integer({ min: 0, max: 8 })).map(([x, y]) => ({ kind: 'at' as const, x, y })) },
  { weight: 2, arbitrary: fc.tuple(fc.double({ min: 0, max: 8, noNaN: true }), fc.double({ min: 0, max: 8, noNaN: true })).map(([x, y]) => ({ kind: 'at' as const, x, y })) },
  { weight: 1, arbitrary: fc.constant({ kind: 'repeat' as const, x: 0, y: 0 }) },
  { weight: 1, arbitrary: fc.integer({ min: -2, max: 3 }).map((k) => ({ kind: 'collinear' as const, x: k, y: 0 })) },
);

const arbPolyline: fc.Arbitrary<Polyline> = fc
  .record({ steps: fc.array(vertexStep, { minLength: 1, maxLength: 30 }), closed: fc.boolean(), flat: fc.boolean() })
  .map(({ steps, closed, flat }) => {
    const v: number[] = [];
    for (const s of steps) {
      const n = v.length;
      if (s.kind === 'at') v.push(s.x, flat ? 3 : s.y);
      else if (s.kind === 'repeat' && n >= 2) v.push(v[n - 2], v[n - 1]);
      else if (s.kind === 'collinear' && n >= 4) v.push(v[n - 2] + s.x * (v[n - 2] - v[n - 4]), v[n - 1] + s.x * (v[n - 1] - v[n - 3]));
      else v.push(1, 1);
    }
    return { closed, vertices: v };
  });

describe('closeSegmentPairs', () => {
  test('finds exactly the pairs that the brute-force enumeration finds (degenerate random polylines)', () => {
    fc.assert(fc.property(fc.array(arbPolyline, { minLength: 1, maxLength: 4 }), fc.constantFrom(0, 1e-9, 0.05, 0.5, 2), (polylines, tol) => {
      const soup = buildSegmentSoup(polylines);
      expect(gridPairs(soup, tol)).toEqual(bruteForce(soup, tol));
    }), { numRuns: 400 });
  });

  test('same on larger random soups with many cells (generic coordinates, random walks)', () => {
    fc.assert(fc.property(
      fc.array(fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true })), { minLength: 50, maxLength: 400 }),
      fc.boolean(), fc.constantFrom(0, 1e-3, 0.05),
      (steps, closed, tol) => {
        const v: number[] = [0, 0];
        for (const [dx, dy] of steps) v.push(v[v.length - 2] + dx, v[v.length - 1] + dy);
        const soup = buildSegmentSoup([{ closed, vertices: v }, { closed: true, vertices: v.map((x, i) => x + (i % 2 ? 0.5 : 0.25)) }]);
        expect(gridPairs(soup, tol)).toEqual(bruteForce(soup, tol));
      },
    ), { numRuns: 60 });
  });

  test('edge cases: no edges, one edge, a single point, all edges on one vertical line', () => {
    expect(closeSegmentPairs(buildSegmentSoup([]), 0)).toEqual({ crossings: [], contacts: [] });
    expect(closeSegmentPairs(buildSegmentSoup([{ closed: false, vertices: [0, 0, 1, 1] }]), 0)).toEqual({ crossings: [], contacts: [] });
    expect(buildSegmentSoup([{ closed: true, vertices: [2, 2, 2, 2, 2, 2] }]).count).toBe(0);
    const vertical: Polyline[] = [{ closed: false, vertices: [0, 0, 0, 2] }, { closed: false, vertices: [0, 1, 0, 3] }, { closed: false, vertices: [0, 5, 0, 6] }];
    const soup = buildSegmentSoup(vertical);
    expect(gridPairs(soup, 0)).toEqual({ crossings: [], contacts: ['0,1'] });
  });

  test('neighbour edges of one polyline are never compared; a closed polyline wraps around', () => {
    // Closed square: edge 0 and edge 3 share the start vertex.
    const soup = buildSegmentSoup([{ closed: true, vertices: [0, 0, 1, 0, 1, 1, 0, 1] }]);
    expect(soup.count).toBe(4);
    expect(areNeighbourEdges(soup, 0, 1, 0)).toBe(true);
    expect(areNeighbourEdges(soup, 0, 3, 0)).toBe(true);
    expect(areNeighbourEdges(soup, 0, 2, 0)).toBe(false);
    expect(areNeighbourEdges(soup, 0, 2, 1)).toBe(true); // joined by one unit of polyline
    expect(closeSegmentPairs(soup, 0)).toEqual({ crossings: [], contacts: [] });
  });
});
