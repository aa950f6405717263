// The crossings of two drawings' lines pinned to themselves (src/pair/line-crossings.ts):
// closed forms on straight lines and squares, the pairing of lines by how often they cross,
// and a seeded property test of polylines against a brute-force count of their crossings.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { crossingAnchors } from '../../src/pair/line-crossings.js';
import type { CubicContour } from '../../src/shape/types.js';

/** A polyline as cubic segments (each straight, its inner points at thirds). */
function polyline(pts: ReadonlyArray<readonly [number, number]>, closed = false): CubicContour {
  const all = closed ? [...pts, pts[0]] : pts;
  const points: number[] = [all[0][0], all[0][1]];
  for (let i = 1; i < all.length; i++) {
    const [ax, ay] = all[i - 1], [bx, by] = all[i];
    points.push(ax + (bx - ax) / 3, ay + (by - ay) / 3, ax + (2 * (bx - ax)) / 3, ay + (2 * (by - ay)) / 3, bx, by);
  }
  return { points, closed };
}

const square = (cx: number, cy: number, r: number, turn: number) =>
  polyline(Array.from({ length: 4 }, (_, k) => [cx + r * Math.cos(turn + (k * Math.PI) / 2), cy + r * Math.sin(turn + (k * Math.PI) / 2)] as const), true);

describe('crossingAnchors', () => {
  it('pins the one crossing of two straight lines to itself (closed form)', () => {
    const a = polyline([[0, 0], [100, 100]]), b = polyline([[0, 60], [100, 20]]);
    const anchors = crossingAnchors([a], [b], 100, 64);
    // y = x meets y = 60 − 0.4x at x = 60 / 1.4.
    expect(anchors).toHaveLength(1);
    expect(anchors[0].from[0]).toBeCloseTo(60 / 1.4, 9);
    expect(anchors[0].from[1]).toBeCloseTo(60 / 1.4, 9);
    expect(anchors[0].to).toEqual(anchors[0].from);
  });

  it('pins the eight crossings of a square and the same square turned by 45°', () => {
    const anchors = crossingAnchors([square(50, 50, 40, 0)], [square(50, 50, 40, Math.PI / 4)], 80, 64);
    expect(anchors).toHaveLength(8);
    // Every crossing lies on both squares: at the distance of an octagon's vertex from the centre.
    const r = 40 * Math.cos(Math.PI / 4) / Math.cos(Math.PI / 8);
    for (const an of anchors) expect(Math.hypot(an.from[0] - 50, an.from[1] - 50)).toBeCloseTo(r, 6);
  });

  it('never pins an open line to a closed one, nor a line to two', () => {
    const open = polyline([[0, 50], [100, 50]]);
    const ring = square(50, 50, 30, Math.PI / 4);
    expect(crossingAnchors([open], [ring], 100, 64)).toEqual([]);
    // A's line crosses B's first line twice and its second once: only the first is its partner.
    const zig = polyline([[0, 0], [50, 100], [100, 0]]);
    const bar = polyline([[0, 50], [100, 50]]), post = polyline([[10, 0], [10, 100]]);
    const anchors = crossingAnchors([zig], [post, bar], 100, 64);
    expect(anchors).toHaveLength(2);
    for (const an of anchors) expect(an.from[1]).toBeCloseTo(50, 9);
  });

  it('counts a crossing at a shared vertex once, and gives up past the limit', () => {
    // The bar passes through the zig-zag's apex vertex.
    const tent = polyline([[0, 0], [50, 50], [100, 0]]);
    const stem = polyline([[50, 0], [50, 100]]);
    expect(crossingAnchors([stem], [tent], 100, 64)).toHaveLength(1);
    expect(crossingAnchors([square(50, 50, 40, 0)], [square(50, 50, 40, Math.PI / 4)], 80, 7)).toEqual([]);
  });

  it('agrees with a brute-force search on random polylines (seeded)', () => {
    const pt = fc.tuple(fc.integer({ min: 0, max: 100 }), fc.integer({ min: 0, max: 100 }));
    const nearSegment = (px: number, py: number, [x1, y1]: readonly number[], [x2, y2]: readonly number[]) => {
      const dx = x2 - x1, dy = y2 - y1, L = dx * dx + dy * dy;
      const u = L > 0 ? Math.max(0, Math.min(1, ((px - x1) * dx + (py - y1) * dy) / L)) : 0;
      return Math.hypot(x1 + u * dx - px, y1 + u * dy - py) < 1e-6;
    };
    fc.assert(fc.property(fc.array(pt, { minLength: 2, maxLength: 6 }), fc.array(pt, { minLength: 2, maxLength: 6 }), (p, q) => {
      // A off the integer grid, B on it; draws where a vertex of one lies on the other are left out.
      const P = p.map(([x, y]) => [x + 0.37, y + 0.11] as const);
      const touches = (V: ReadonlyArray<readonly number[]>, W: ReadonlyArray<readonly number[]>) =>
        V.some(([x, y]) => W.some((w, j) => j + 1 < W.length && nearSegment(x, y, w, W[j + 1])));
      fc.pre(!touches(P, q) && !touches(q, P));
      const anchors = crossingAnchors([polyline(P)], [polyline(q)], 100, 64);
      // Proper crossings in the same order (A's segments, then B's), those within the merge distance (2 % of 100) once.
      const pts: Array<[number, number]> = [];
      const side = (ax: number, ay: number, bx: number, by: number, cx: number, cy: number) => Math.sign((bx - ax) * (cy - ay) - (by - ay) * (cx - ax));
      for (let i = 0; i + 1 < P.length; i++) for (let j = 0; j + 1 < q.length; j++) {
        const [x1, y1] = P[i], [x2, y2] = P[i + 1], [x3, y3] = q[j], [x4, y4] = q[j + 1];
        if (side(x1, y1, x2, y2, x3, y3) * side(x1, y1, x2, y2, x4, y4) >= 0 || side(x3, y3, x4, y4, x1, y1) * side(x3, y3, x4, y4, x2, y2) >= 0) continue;
        const d = (x2 - x1) * (y4 - y3) - (y2 - y1) * (x4 - x3);
        const s = ((x3 - x1) * (y4 - y3) - (y3 - y1) * (x4 - x3)) / d;
        const x = x1 + s * (x2 - x1), y = y1 + s * (y2 - y1);
        if (!pts.some(([u, v]) => Math.hypot(u - x, v - y) < 2)) pts.push([x, y]);
      }
      expect(anchors).toHaveLength(pts.length);
      anchors.forEach((an, k) => {
        expect(an.from[0]).toBeCloseTo(pts[k][0], 6);
        expect(an.from[1]).toBeCloseTo(pts[k][1], 6);
      });
    }), { numRuns: 300 });
  });
});
