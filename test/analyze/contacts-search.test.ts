// The fast parts of resolveContacts against their references: the sweep that joins contacts into
// runs (unite) against testing every pair, the winding rows against edgeWindingNumber over all
// edges, and the whole of findCrossings against the all-pairs pipeline (every pair of edges,
// every pair of close pairs, every edge for every winding number): the same crossings in the same
// order. Inputs are biased toward degeneracy: arcs that meet exactly at the gap, across the start
// of a closed polyline, of zero length, at tiny and huge lengths; polylines on a small integer
// grid (shared vertices, collinear overlaps, horizontal edges, points on edges), duplicated and
// reversed.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { closeSegmentPairs, closeSegmentPairsAllPairs } from '../../src/analyze/close-segment-pairs.js';
import { edgeWindingNumber, edgeWindingRows, rowsWindingNumber } from '../../src/analyze/edge-winding-number.js';
import { findCrossings } from '../../src/analyze/find-crossings.js';
import { meet, resolveContacts, unite, uniteBudget, type ContactWork, type Interval, type Member } from '../../src/analyze/resolve-contacts.js';
import type { CrossingWork } from '../../src/analyze/find-crossings.js';
import { buildSegmentSoup } from '../../src/analyze/segment-soup.js';
import type { Crossing } from '../../src/analyze/types.js';
import type { Polyline } from '../../src/shape/polyline.js';

/** Every pair tested: the reference of resolveContacts. */
const REFERENCE = { uniteAllPairsUpTo: Infinity, windingRowsAfter: Infinity };
/** The fast paths always, however small the input. */
const FAST = { uniteAllPairsUpTo: 0, windingRowsAfter: 0 };

/** findCrossings with every fast path replaced by its reference. */
function referenceCrossings(polylines: readonly Polyline[], tol: number): Crossing[] {
  const soup = buildSegmentSoup(polylines);
  const found = resolveContacts(soup, closeSegmentPairsAllPairs(soup, tol), tol, REFERENCE);
  const rank = (x: Crossing) => x.contours[0] * polylines.length + x.contours[1];
  return found.sort((x, y) => rank(x) - rank(y));
}

function fastCrossings(polylines: readonly Polyline[], tol: number): Crossing[] {
  const soup = buildSegmentSoup(polylines);
  const found = resolveContacts(soup, closeSegmentPairs(soup, tol), tol, FAST);
  const rank = (x: Crossing) => x.contours[0] * polylines.length + x.contours[1];
  return found.sort((x, y) => rank(x) - rank(y));
}

/** An arc end: a small integer (exact ties), a generic fraction, the start or the end of the polyline. */
const arbEnd = fc.oneof(
  { weight: 3, arbitrary: fc.integer({ min: 0, max: 12 }).map((k) => k / 12) },
  { weight: 2, arbitrary: fc.double({ min: 0, max: 1, noNaN: true }) },
  { weight: 1, arbitrary: fc.constantFrom(0, 1, 1 - 2 ** -53, 1 + 2 ** -52) },
);

/** Members with arcs on a polyline of length `length` (fractions scaled), some meeting exactly at the gap. */
const arbGroup = fc.record({
  arcs: fc.array(fc.record({
    a: arbEnd,
    len: fc.oneof(fc.constant(0), fc.integer({ min: 0, max: 4 }).map((k) => k / 12), fc.double({ min: 0, max: 0.3, noNaN: true })),
    contact: fc.oneof({ weight: 3, arbitrary: fc.constant(true) }, { weight: 1, arbitrary: fc.constant(false) }),
    after: fc.constantFrom('free', 'free', 'gap', 'touch'),
  }), { minLength: 1, maxLength: 60 }),
  length: fc.constantFrom(1, 12, 1e-300, 3e-320, 1e150, 1e300),
  gapFraction: fc.constantFrom(0, 1 / 12, 1e-12, 0.01),
  closed: fc.boolean(),
});

describe('unite: the sweep joins exactly the runs of testing every pair', () => {
  test('random arcs: touching, at exactly the gap, across the start, zero-length, tiny and huge lengths', () => {
    fc.assert(fc.property(arbGroup, ({ arcs, length, gapFraction, closed }) => {
      const gap = gapFraction * length;
      const onA: Interval[] = [];
      for (const [n, x] of arcs.entries()) {
        // 'gap' starts exactly the gap after the previous arc, 'touch' where it ends.
        const prev = onA[n - 1];
        let lo = Math.min(x.a * length, length);
        if (prev && x.after === 'gap') lo = prev[1] + gap;
        if (prev && x.after === 'touch') lo = prev[1];
        if (lo > length) lo = lo - length;
        onA.push([lo, lo + x.len * length]);
      }
      const g: Member[] = arcs.map((x, n) => [n, n, x.contact]);
      const linked = (n: number, q: number) => meet(onA[n], onA[q], gap, length, closed);
      const sweep = unite(g, linked, onA, gap, length, closed, 0);
      const every = unite(g, linked, onA, gap, length, closed, Infinity);
      expect(sweep).toEqual(every);
    }), { numRuns: 1500 });
  });

  test('two conditions (a polyline meeting itself): runs must meet on both stretches', () => {
    fc.assert(fc.property(arbGroup, fc.array(arbEnd, { minLength: 60, maxLength: 60 }), ({ arcs, length, gapFraction, closed }, other) => {
      const gap = gapFraction * length;
      const onA: Interval[] = arcs.map((x) => [x.a * length, (x.a + x.len) * length]);
      const onB: Interval[] = arcs.map((x, n) => [other[n] * length, (other[n] + x.len / 2) * length]);
      const g: Member[] = arcs.map((x, n) => [n, n, x.contact]);
      const linked = (n: number, q: number) => meet(onA[n], onA[q], gap, length, closed) && meet(onB[n], onB[q], gap, length, !closed);
      expect(unite(g, linked, onA, gap, length, closed, 0)).toEqual(unite(g, linked, onA, gap, length, closed, Infinity));
    }), { numRuns: 500 });
  });
});

/** A closed polyline on a small integer grid (horizontal edges, repeated vertices, spikes), scaled and offset. */
const arbRing = fc.record({
  v: fc.array(fc.tuple(fc.integer({ min: 0, max: 5 }), fc.integer({ min: 0, max: 5 })), { minLength: 2, maxLength: 40 }),
  scale: fc.constantFrom(1, 1, 0.1, 1e-300, 1e150, 1e300),
  offset: fc.constantFrom(0, 0, 0.5, 1e15),
});

describe('winding rows: edgeWindingNumber from the edges of one row', () => {
  test('same integer at vertices, on edges, at vertex heights, outside, anywhere', () => {
    fc.assert(fc.property(arbRing, fc.array(fc.tuple(fc.integer({ min: -2, max: 14 }), fc.integer({ min: -2, max: 14 })), { minLength: 1, maxLength: 30 }), ({ v, scale, offset }, points) => {
      const polylines: Polyline[] = [{ closed: true, vertices: v.flat().map((c) => c * scale + offset) }];
      const soup = buildSegmentSoup(polylines);
      const rows = edgeWindingRows(soup, 0);
      expect(rows).not.toBeNull();
      // Query points at half-units: vertices, edge midpoints and heights of vertices.
      for (const [i, j] of points) {
        const x = (i / 2) * scale + offset, y = (j / 2) * scale + offset;
        expect(rowsWindingNumber(soup, rows!, x, y)).toBe(edgeWindingNumber(soup, 0, x, y));
      }
    }), { numRuns: 600 });
  });

  test('rows are declined for non-finite coordinates; NaN queries give 0 as edgeWindingNumber does', () => {
    const soup = buildSegmentSoup([{ closed: true, vertices: [0, 0, 2, 0, 1, Infinity] }, { closed: true, vertices: [0, 0, 2, 0, 2, 2] }]);
    expect(edgeWindingRows(soup, 0)).toBeNull();
    const rows = edgeWindingRows(soup, 1)!;
    expect(rowsWindingNumber(soup, rows, NaN, 1)).toBe(edgeWindingNumber(soup, 1, NaN, 1));
    expect(rowsWindingNumber(soup, rows, 1.5, NaN)).toBe(edgeWindingNumber(soup, 1, 1.5, NaN));
    const flat = buildSegmentSoup([{ closed: true, vertices: [0, 0, 2, 0] }]);
    expect(rowsWindingNumber(flat, edgeWindingRows(flat, 0)!, 1, 0)).toBe(0);
  });
});

/** A polyline on a small integer grid: shared vertices, collinear overlaps, touching corners. */
const arbGridPolyline = fc.record({
  v: fc.array(fc.tuple(fc.integer({ min: 0, max: 6 }), fc.integer({ min: 0, max: 6 })), { minLength: 2, maxLength: 24 }),
  closed: fc.boolean(),
  copy: fc.constantFrom('none', 'none', 'same', 'reversed', 'shifted'),
});

const arbGridPolylines: fc.Arbitrary<Polyline[]> = fc.array(arbGridPolyline, { minLength: 1, maxLength: 5 }).map((parts) => {
  const out: Polyline[] = [];
  for (const { v, closed, copy } of parts) {
    const vertices = v.flat();
    out.push({ closed, vertices });
    if (copy === 'same') out.push({ closed, vertices: vertices.slice() });
    if (copy === 'reversed') out.push({ closed, vertices: v.slice().reverse().flat() });
    if (copy === 'shifted') out.push({ closed, vertices: vertices.map((c, i) => (i % 2 ? c : c + 1)) });
  }
  return out;
});

describe('findCrossings: the fast search gives the reference crossings, in the same order', () => {
  test('polylines on a small integer grid, duplicated, reversed and shifted (many contacts and runs)', () => {
    fc.assert(fc.property(arbGridPolylines, fc.constantFrom(0, 1e-9, 0.05, 0.3, 1), fc.constantFrom(1, 1e-200, 1e200), (polylines, tol, scale) => {
      const scaled = polylines.map((p) => ({ closed: p.closed, vertices: p.vertices.map((c) => c * scale) }));
      const reference = referenceCrossings(scaled, tol * scale);
      expect(fastCrossings(scaled, tol * scale)).toEqual(reference);
      expect(findCrossings(scaled, tol * scale)).toEqual(reference);
    }), { numRuns: 500 });
  });

  test('long random walks beside a closed copy (runs of many contacts, winding numbers across them)', () => {
    fc.assert(fc.property(
      fc.array(fc.tuple(fc.integer({ min: -2, max: 2 }), fc.integer({ min: -2, max: 2 })), { minLength: 40, maxLength: 200 }),
      fc.boolean(), fc.constantFrom(0, 0.01, 0.5, 1.5),
      (steps, closed, tol) => {
        const v: number[] = [0, 0];
        for (const [dx, dy] of steps) v.push(v[v.length - 2] + dx, v[v.length - 1] + dy);
        const polylines: Polyline[] = [
          { closed, vertices: v },
          { closed: true, vertices: v.map((x, i) => x + (i % 2 ? 1 : 0)) },
          { closed: !closed, vertices: v.slice(10, 60).map((x) => x + 0.5) },
        ];
        const reference = referenceCrossings(polylines, tol);
        expect(fastCrossings(polylines, tol)).toEqual(reference);
        expect(findCrossings(polylines, tol)).toEqual(reference);
      },
    ), { numRuns: 80 });
  });
});

describe('the sweep is bounded: piles of contacts too deep for it are one undecided crossing', () => {
  // k identical arcs that are never linked: the sweep keeps every earlier arc, so it looks at
  // k(k − 1)/2 candidates. Below the budget it gives the reference's groups, above it null.
  const pile = (k: number) => {
    const onA: Interval[] = Array.from({ length: k }, (): Interval => [0, 1]);
    const g: Member[] = onA.map((_, n): Member => [n, n, true]);
    return { onA, g };
  };
  test('at the budget the groups, past it null and counted', () => {
    let small = 2;
    while (((small + 1) * small) / 2 <= uniteBudget(small + 1)) small++;
    const under = pile(small), over = pile(small + 1);
    expect((small * (small - 1)) / 2).toBeLessThanOrEqual(uniteBudget(small));
    const work: ContactWork = { links: 0, windingEdges: 0, undecided: 0 };
    const groups = unite(under.g, () => false, under.onA, 0, 1, false, 0, work);
    expect(groups).toEqual(unite(under.g, () => false, under.onA, 0, 1, false, Infinity));
    expect(groups).toHaveLength(small);
    expect(work.undecided).toBe(0);
    expect(unite(over.g, () => false, over.onA, 0, 1, false, 0, work)).toBeNull();
    expect(work.undecided).toBe(1);
  });

  test('a zigzag of 1000 teeth squashed onto itself (the fuzzing hang): not clean, in bounded work', () => {
    // The teeth a unit apart, at the τ of a shape 10⁶ wide: every edge is within τ of hundreds.
    const v: number[] = [];
    for (let i = 0; i <= 2000; i++) v.push(i, i % 2 ? 7 + (i % 13) : i % 11);
    const work: CrossingWork = { grid: 0, tree: 0, nodeTests: 0, boxTests: 0, classified: 0, links: 0, windingEdges: 0, undecided: 0 };
    const crossings = findCrossings([{ closed: true, vertices: v }], 40, work);
    expect(work.undecided).toBeGreaterThan(0);
    expect(crossings.length).toBeGreaterThan(0);
    expect(crossings.every((c) => c.contours[0] === 0 && c.contours[1] === 0 && c.point.every(Number.isFinite))).toBe(true);
    expect(work.links).toBeLessThanOrEqual(uniteBudget(work.classified) * 4);
  });
});

