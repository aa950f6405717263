// The fast pair searches (closeSegmentPairs and its grid and tree) against the all-pairs
// reference closeSegmentPairsAllPairs: exactly the same pairs, each once, on random soups biased
// toward degenerate input — shared vertices and touching edges (small integer grid), collinear
// and overlapping runs, repeated vertices (zero-length edges, dropped by the soup), duplicate and
// reversed polylines, everything on one line — at any scale: tiny (subnormal) and huge
// coordinates, far offsets that round every sum, clusters of very different sizes far apart.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import {
  closeSegmentPairs, closeSegmentPairsAllPairs, closeSegmentPairsByGrid, closeSegmentPairsByTree,
  type CloseSegmentPairs, type PairSearchWork,
} from '../../src/analyze/close-segment-pairs.js';
import { buildSegmentSoup, type SegmentSoup } from '../../src/analyze/segment-soup.js';
import type { Polyline } from '../../src/shape/polyline.js';

/** Pairs as sorted "e,f" strings (a duplicate would show as a repeated entry). */
function listed(p: CloseSegmentPairs): { crossings: string[]; contacts: string[] } {
  const list = (a: readonly number[]) => {
    const pairs: Array<[number, number]> = [];
    for (let k = 0; k < a.length; k += 2) pairs.push([a[k], a[k + 1]]);
    return pairs.sort((x, y) => x[0] - y[0] || x[1] - y[1]).map(([e, f]) => `${e},${f}`);
  };
  return { crossings: list(p.crossings), contacts: list(p.contacts) };
}

const newWork = (): PairSearchWork => ({ grid: 0, tree: 0, nodeTests: 0, boxTests: 0, classified: 0 });

/** Every search, against the reference; the grid only where it can be laid. */
function expectSameAsReference(soup: SegmentSoup, tol: number): void {
  const reference = listed(closeSegmentPairsAllPairs(soup, tol));
  for (let k = 0; k < reference.crossings.length; k++) {
    const [e, f] = reference.crossings[k].split(',').map(Number);
    expect(e).toBeLessThan(f);
  }
  expect(listed(closeSegmentPairs(soup, tol))).toEqual(reference);
  expect(listed(closeSegmentPairsByTree(soup, tol))).toEqual(reference);
  const grid = closeSegmentPairsByGrid(soup, tol, Infinity, Infinity);
  if (grid) expect(listed(grid)).toEqual(reference);
}

/** A vertex: a small integer grid point (ties everywhere), a generic double, a repeat, or a collinear step. */
const vertexStep = fc.oneof(
  { weight: 4, arbitrary: fc.tuple(fc.integer({ min: 0, max: 6 }), fc.integer({ min: 0, max: 6 })).map(([x, y]) => ({ kind: 'at' as const, x, y })) },
  { weight: 2, arbitrary: fc.tuple(fc.double({ min: 0, max: 6, noNaN: true }), fc.double({ min: 0, max: 6, noNaN: true })).map(([x, y]) => ({ kind: 'at' as const, x, y })) },
  { weight: 1, arbitrary: fc.constant({ kind: 'repeat' as const, x: 0, y: 0 }) },
  { weight: 2, arbitrary: fc.integer({ min: -2, max: 3 }).map((k) => ({ kind: 'collinear' as const, x: k, y: 0 })) },
);

/** Vertices of one polyline in unit-ish coordinates. */
const arbShape = fc
  .record({ steps: fc.array(vertexStep, { minLength: 1, maxLength: 24 }), closed: fc.boolean(), flat: fc.boolean() })
  .map(({ steps, closed, flat }) => {
    const v: number[] = [];
    for (const s of steps) {
      const n = v.length;
      if (s.kind === 'at') v.push(s.x, flat ? 3 : s.y);
      else if (s.kind === 'repeat' && n >= 2) v.push(v[n - 2], v[n - 1]);
      else if (s.kind === 'collinear' && n >= 4) v.push(v[n - 2] + s.x * (v[n - 2] - v[n - 4]), v[n - 1] + s.x * (v[n - 1] - v[n - 3]));
      else v.push(1, 1);
    }
    return { closed, v };
  });

/** Scales from subnormal to near the largest double, and offsets that swallow small coordinates. */
const arbScale = fc.constantFrom(1, 1, 1, 0.1, 3e-5, 1e-160, 1e-300, 5e-324 * 64, 1e20, 1e150, 1e300);
const arbOffset = fc.constantFrom(0, 0, 0, 0.5, -7, 1e15, -3e16, 1e290);

/**
 * A set of polylines: each shape with its own scale and offset (so clusters of very different
 * sizes far apart), or all with the same; some duplicated (same direction or reversed).
 */
const arbPolylines: fc.Arbitrary<Polyline[]> = fc
  .record({
    parts: fc.array(fc.record({ shape: arbShape, scale: arbScale, dx: arbOffset, dy: arbOffset, copy: fc.constantFrom('none', 'none', 'none', 'same', 'reversed') }), { minLength: 1, maxLength: 5 }),
    shared: fc.boolean(),
  })
  .map(({ parts, shared }) => {
    const out: Polyline[] = [];
    for (const part of parts) {
      const { scale, dx, dy } = shared ? parts[0] : part;
      const vertices = part.shape.v.map((c, i) => c * scale + (i % 2 ? dy : dx));
      out.push({ closed: part.shape.closed, vertices });
      if (part.copy !== 'none') {
        const copy = part.copy === 'same' ? vertices.slice() : [];
        if (part.copy === 'reversed') for (let i = vertices.length - 2; i >= 0; i -= 2) copy.push(vertices[i], vertices[i + 1]);
        out.push({ closed: part.shape.closed, vertices: copy });
      }
    }
    return out;
  });

/** τ relative to the first coordinate's magnitude (or absolute), including 0. */
const arbTolerance = (polylines: Polyline[]) =>
  fc.constantFrom(0, 1e-12, 0.01, 0.5, 2).chain((rel) => fc.boolean().map((absolute) => {
    if (absolute) return rel;
    let m = 0;
    for (const p of polylines) for (const c of p.vertices) m = Math.max(m, Math.abs(c));
    return rel * (m || 1);
  }));

describe('pair search: the fast searches find exactly the all-pairs reference pairs', () => {
  test('degenerate polylines at every scale (touching, collinear, repeated, duplicated, tiny, huge, far apart)', () => {
    fc.assert(fc.property(arbPolylines.chain((p) => arbTolerance(p).map((tol) => [p, tol] as const)), ([polylines, tol]) => {
      expectSameAsReference(buildSegmentSoup(polylines), tol);
    }), { numRuns: 600 });
  });

  test('larger soups: random walks with steps of very different lengths, so the tree has many levels', () => {
    fc.assert(fc.property(
      fc.array(fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.constantFrom(1, 1, 1, 1e-3, 1e-9, 30)), { minLength: 30, maxLength: 300 }),
      fc.boolean(), fc.constantFrom(0, 1e-3, 0.05, 0.4), arbScale,
      (steps, closed, tol, scale) => {
        const v: number[] = [0, 0];
        for (const [dx, dy, f] of steps) v.push(v[v.length - 2] + dx * f, v[v.length - 1] + dy * f);
        const w = v.map((x) => x * scale);
        const polylines: Polyline[] = [
          { closed, vertices: w },
          { closed: true, vertices: w.map((x, i) => x + (i % 2 ? 0.5 : 0.25) * scale) },
          { closed: false, vertices: w.slice(0, 20).map((x) => x * 1e-6 + 40 * scale) },
        ];
        expectSameAsReference(buildSegmentSoup(polylines), tol * scale);
      },
    ), { numRuns: 80 });
  });

  test('many small squares on a lattice touching along edges and corners, some overlapping', () => {
    fc.assert(fc.property(
      fc.array(fc.tuple(fc.integer({ min: 0, max: 12 }), fc.integer({ min: 0, max: 12 }), fc.constantFrom(1, 1, 2, 0.5)), { minLength: 10, maxLength: 120 }),
      fc.constantFrom(0, 1e-9, 0.1), arbScale, arbOffset,
      (squares, tol, scale, offset) => {
        const polylines: Polyline[] = squares.map(([x, y, s]) => ({
          closed: true,
          vertices: [x, y, x + s, y, x + s, y + s, x, y + s].map((c) => c * scale + offset),
        }));
        expectSameAsReference(buildSegmentSoup(polylines), tol * scale);
      },
    ), { numRuns: 80 });
  });

  test('non-finite coordinates: the tree and the reference agree; the grid declines', () => {
    for (const bad of [NaN, Infinity, -Infinity]) {
      const polylines: Polyline[] = [
        { closed: true, vertices: [0, 0, 2, 0, 2, 2, 0, 2] },
        { closed: false, vertices: [1, -1, 1, 3, bad, 1, 3, 1] },
        { closed: true, vertices: [1, 1, 3, 1, 3, 3, 1, 3] },
      ];
      const soup = buildSegmentSoup(polylines);
      for (const tol of [0, 0.1]) {
        expect(closeSegmentPairsByGrid(soup, tol, Infinity, Infinity)).toBeNull();
        expect(listed(closeSegmentPairsByTree(soup, tol))).toEqual(listed(closeSegmentPairsAllPairs(soup, tol)));
        expect(listed(closeSegmentPairs(soup, tol))).toEqual(listed(closeSegmentPairsAllPairs(soup, tol)));
      }
    }
  });

  test('spans that overflow: coordinates near ±1.7e308 are searched by the tree, with the same pairs', () => {
    const big = 1.7e308;
    const polylines: Polyline[] = [
      { closed: false, vertices: [-big, -big, big, big] },
      { closed: false, vertices: [-big, big, big, -big] },
      { closed: true, vertices: [0, 0, 1, 0, 1, 1, 0, 1] },
    ];
    const soup = buildSegmentSoup(polylines);
    expect(closeSegmentPairsByGrid(soup, 0, Infinity, Infinity)).toBeNull();
    const work = newWork();
    const found = listed(closeSegmentPairs(soup, 0, work));
    expect(work).toMatchObject({ grid: 0, tree: 1 });
    expect(found).toEqual(listed(closeSegmentPairsAllPairs(soup, 0)));
    expect(found.crossings).toContain('0,1');
  });

  test('the grid is used where the edges are spread evenly, the tree where they are not', () => {
    const ring = (cx: number, cy: number, r: number, m: number): Polyline => {
      const v: number[] = [];
      for (let i = 0; i < m; i++) v.push(cx + r * Math.cos((2 * Math.PI * i) / m), cy + r * Math.sin((2 * Math.PI * i) / m));
      return { closed: true, vertices: v };
    };
    const even = newWork();
    closeSegmentPairs(buildSegmentSoup([ring(0, 0, 10, 400), ring(3, 0, 10, 400)]), 0.01, even);
    expect(even).toMatchObject({ grid: 1, tree: 0 });
    // A dense ring beside a far-away speck: a grid over both would put the ring in a few cells.
    const uneven = newWork();
    const soup = buildSegmentSoup([ring(0, 0, 10, 2000), ring(3, 0, 10, 2000), ring(1e6, 1e6, 1, 8)]);
    const found = closeSegmentPairs(soup, 0.01, uneven);
    expect(uneven).toMatchObject({ grid: 0, tree: 1 });
    expect(listed(found)).toEqual(listed(closeSegmentPairsAllPairs(soup, 0.01)));
    expect(found.crossings.length + found.contacts.length).toBeGreaterThan(0);
    expect(uneven.boxTests).toBeLessThan(20 * soup.count);
  });
});
