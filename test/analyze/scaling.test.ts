// The cost of the frame analysis grows about linearly: 20,000-segment frames of several kinds are
// analysed with a bounded amount of work per edge, counted (no clocks): pairs of edges whose
// boxes are compared, pairs of tree nodes, pairs of close pairs considered for a run, edges
// tested for winding numbers. Testing every pair of edges would be edges² / 2, about 10⁸ here.
import { describe, expect, test } from 'vitest';
import { analyzeFrame } from '../../src/analyze/analyze-frame.js';
import { DEFAULT_ANALYSIS_TOLERANCE } from '../../src/analyze/analyze-options.js';
import { findCrossings, type CrossingWork } from '../../src/analyze/find-crossings.js';
import { boundsExtent, controlBounds } from '../../src/shape/control-bounds.js';
import { flattenContour } from '../../src/shape/flatten-contour.js';
import type { CubicContour } from '../../src/shape/types.js';

/** A deterministic pseudo-random sequence in [0, 1). */
function random(seed: number): () => number {
  let s = seed >>> 0;
  return () => {
    s = (Math.imul(s, 1103515245) + 12345) >>> 0;
    return s / 4294967296;
  };
}

/** Straight segments through the points, as cubics (closed). */
function polygon(v: readonly number[]): CubicContour {
  const n = v.length / 2;
  const points: number[] = [v[0], v[1]];
  for (let i = 1; i <= n; i++) {
    const ax = v[2 * (i - 1)], ay = v[2 * (i - 1) + 1], bx = v[2 * (i % n)], by = v[2 * (i % n) + 1];
    points.push(ax + (bx - ax) / 3, ay + (by - ay) / 3, ax + (2 * (bx - ax)) / 3, ay + (2 * (by - ay)) / 3, bx, by);
  }
  return { closed: true, points };
}

/** A smooth closed curve through the points: one Catmull-Rom cubic per point. */
function smoothClosed(v: readonly number[]): CubicContour {
  const n = v.length / 2;
  const at = (i: number): [number, number] => {
    const k = ((i % n) + n) % n;
    return [v[2 * k], v[2 * k + 1]];
  };
  const points: number[] = [v[0], v[1]];
  for (let i = 0; i < n; i++) {
    const [ax, ay] = at(i - 1), [bx, by] = at(i), [cx, cy] = at(i + 1), [dx, dy] = at(i + 2);
    points.push(bx + (cx - ax) / 6, by + (cy - ay) / 6, cx - (dx - bx) / 6, cy - (dy - by) / 6, cx, cy);
  }
  points[points.length - 2] = v[0];
  points[points.length - 1] = v[1];
  return { closed: true, points };
}

/** The closed Moore curve of the given order (vertices on a 2^order lattice). */
function moore(order: number): number[] {
  let s = 'LFL+F+LFL';
  for (let i = 1; i < order; i++) s = s.replace(/[LR]/g, (c) => (c === 'L' ? '-RF+LFL+FR-' : '+LF-RFR-FL+'));
  const v: number[] = [];
  let x = (1 << (order - 1)) - 1, y = 0, dx = 0, dy = 1;
  v.push(x, y);
  for (const c of s) {
    if (c === 'F') {
      x += dx;
      y += dy;
      v.push(x, y);
    } else if (c === '+') {
      [dx, dy] = [dy, -dx];
    } else if (c === '-') {
      [dx, dy] = [-dy, dx];
    }
  }
  return v.slice(0, -2);
}

/** Many small closed contours (ellipses of 4 cubics) scattered at constant density; some overlap. */
function smallContours(segments: number): CubicContour[] {
  const rnd = random(7);
  const count = segments / 4;
  const side = Math.sqrt(count) * 6;
  const k = 0.5522847498;
  const out: CubicContour[] = [];
  for (let c = 0; c < count; c++) {
    const x = rnd() * side, y = rnd() * side, rx = 0.5 + 1.5 * rnd(), ry = 0.5 + 1.5 * rnd();
    out.push({
      closed: true,
      points: [
        x + rx, y, x + rx, y + k * ry, x + k * rx, y + ry, x, y + ry, x - k * rx, y + ry, x - rx, y + k * ry, x - rx, y,
        x - rx, y - k * ry, x - k * rx, y - ry, x, y - ry, x + k * rx, y - ry, x + rx, y - k * ry, x + rx, y,
      ],
    });
  }
  return out;
}

/** One long wiggly closed contour of `segments` cubics: a Moore curve resampled and smoothed. */
function wiggly(segments: number, order: number): CubicContour {
  const v = moore(order);
  const m = v.length / 2;
  const pts: number[] = [];
  for (let i = 0; i < segments; i++) {
    const s = (i * m) / segments, e = Math.floor(s), u = s - e;
    const ax = v[2 * e], ay = v[2 * e + 1], bx = v[2 * ((e + 1) % m)], by = v[2 * ((e + 1) % m) + 1];
    pts.push(ax + u * (bx - ax), ay + u * (by - ay));
  }
  return smoothClosed(pts);
}

/**
 * A comb: a closed contour of `segments` straight segments whose top is a zigzag of narrow
 * teeth, 10 segments up and 10 down, each step 1/2 τ wide, so that the flanks of every tooth
 * (and of the gaps between teeth) are in contact: thousands of contacts along one contour.
 */
function comb(segments: number): CubicContour {
  const v: number[] = [];
  for (let i = 0; i < segments - 2; i++) {
    const k = i % 20;
    v.push((1000 * i) / segments, 10 * (k < 10 ? k : 20 - k));
  }
  v.push(1000, -100, 0, -100);
  return polygon(v);
}

/** Work and crossings of findCrossings on the frame as analyzeFrame flattens it; also checks analyzeFrame. */
function measure(contours: readonly CubicContour[]): { edges: number; work: CrossingWork; crossings: number } {
  const all: number[] = [];
  for (const c of contours) for (const v of c.points) all.push(v);
  const tau = DEFAULT_ANALYSIS_TOLERANCE * (boundsExtent(controlBounds(all)) || 1);
  const polylines = contours.map((c) => flattenContour(c, tau));
  const work: CrossingWork = { grid: 0, tree: 0, nodeTests: 0, boxTests: 0, classified: 0, links: 0, windingEdges: 0 };
  const crossings = findCrossings(polylines, 2 * tau, work);
  const a = analyzeFrame(contours, contours.map(() => 0));
  expect(a.crossings).toEqual(crossings);
  return { edges: a.edges, work, crossings: crossings.length };
}

/** Work bounds per edge, far below the edges / 2 per edge of testing every pair. */
function expectLinear({ edges, work }: { edges: number; work: CrossingWork }): void {
  expect(work.boxTests + work.nodeTests).toBeLessThan(40 * edges);
  expect(work.classified).toBeLessThan(20 * edges);
  expect(work.links).toBeLessThan(20 * edges);
  expect(work.windingEdges).toBeLessThan(20 * edges);
}

describe('frame analysis at 20,000 segments: bounded work per edge', () => {
  test('5,000 small closed contours scattered, some overlapping (grid)', () => {
    const m = measure(smallContours(20_000));
    expect(m.edges).toBeGreaterThan(20_000);
    expect(m.work).toMatchObject({ grid: 1, tree: 0 });
    expect(m.crossings).toBeGreaterThan(0);
    expectLinear(m);
  });

  test('one long wiggly contour (a smoothed Moore curve, 20,000 cubics)', () => {
    const m = measure([wiggly(20_000, 6)]);
    expect(m.edges).toBeGreaterThanOrEqual(20_000);
    expectLinear(m);
  });

  test('a comb of 20,000 segments: thousands of contacts along one contour, joined into runs by the sweep', () => {
    const m = measure([comb(20_000)]);
    expect(m.edges).toBe(20_000);
    expect(m.crossings).toBe(0);
    // Testing every pair of its close pairs for a run would be (close pairs)² / 2.
    expect(m.work.classified).toBeGreaterThan(10_000);
    expectLinear(m);
  });

  test('a dense contour in one corner and a speck far away: uneven, so the tree instead of the grid', () => {
    const c = wiggly(20_000, 6);
    const speck: CubicContour = { closed: true, points: smallContours(4)[0].points.map((x) => x * 0.1 + 1280) };
    const m = measure([c, speck]);
    expect(m.work).toMatchObject({ grid: 0, tree: 1 });
    expectLinear(m);
  });

  test('1,000 open strokes touching a 20,000-edge outline from inside: winding numbers from rows', () => {
    // The outline: a square of side 1000, 5,000 edges a side. Each stroke is a V whose tip
    // touches the outline's base (a contact run); the outline's winding number on either side of
    // the run says it stays inside. Over all edges that would be 20,000 edges per winding number.
    const side: number[] = [];
    const per = 5000;
    for (let i = 0; i < per; i++) side.push((1000 * i) / per, 0);
    for (let i = 0; i < per; i++) side.push(1000, (1000 * i) / per);
    for (let i = 0; i < per; i++) side.push(1000 - (1000 * i) / per, 1000);
    for (let i = 0; i < per; i++) side.push(0, 1000 - (1000 * i) / per);
    const strokes: CubicContour[] = [];
    for (let k = 0; k < 1000; k++) {
      const x = k + 0.5;
      strokes.push({ closed: false, points: [x - 0.3, 1, x - 0.3, 1, x, 0, x, 0, x, 0, x + 0.3, 1, x + 0.3, 1] });
    }
    const m = measure([...strokes, polygon(side)]);
    expect(m.crossings).toBe(0);
    expect(m.work.windingEdges).toBeGreaterThan(0);
    expectLinear(m);
  });
});
