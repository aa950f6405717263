// The pairing of contours: least-cost assignment per kind, the next-best pairings the guard tries,
// and where unpaired parts collapse (in place at the top; one point per vanishing subtree).
import fc from 'fast-check';
import { analyzeFrame } from '../../src/analyze/analyze-frame.js';
import { describe, expect, test } from 'vitest';
import { frameContours } from '../../src/frame/frame-contours.js';
import { analyzeBlend } from '../../src/analyze/analyze-blend.js';
import { blend, blendWithPlan } from '../../src/blend/blend.js';
import { resolveBlendOptions } from '../../src/blend/blend-options.js';
import { planBlend } from '../../src/blend/plan-blend.js';
import { alternativePairings, eitherWay, mixedPair, mixedPairBound, pairContours, pairWorkBound } from '../../src/pair/pair-contours.js';
import { correspondPair } from '../../src/correspond/correspond-pair.js';
import type { CubicContour } from '../../src/shape/types.js';
import { courier, glyph, tinos } from '../helpers/fixtures.js';
import { flattenContour } from '../../src/shape/flatten-contour.js';
import { paintedDepths } from '../../src/shape/painted-depths.js';
import { windingNumber } from '../../src/shape/winding-number.js';
import { splineToCubics } from '../../src/bspline/spline-to-cubics.js';
import type { SplineV1 } from '../../src/format/types.js';
import { shapeFromPathData } from '../../src/svg/shape-from-path-data.js';

const sq = (x: number, y: number, s: number) => `M${x} ${y}h${s}v${s}h${-s}Z`;
const circle = (cx: number, cy: number, r: number, ccw = false) =>
  ccw ? `M${cx + r} ${cy}A${r} ${r} 0 1 0 ${cx - r} ${cy}A${r} ${r} 0 1 0 ${cx + r} ${cy}Z`
    : `M${cx + r} ${cy}A${r} ${r} 0 1 1 ${cx - r} ${cy}A${r} ${r} 0 1 1 ${cx + r} ${cy}Z`;
const plan = (a: string, b: string) =>
  planBlend(paintedDepths(shapeFromPathData(a, 'nonzero', { closeSubpaths: true })), paintedDepths(shapeFromPathData(b, 'nonzero', { closeSubpaths: true })), resolveBlendOptions({}));
const inside = (s: SplineV1, p: readonly number[]) => windingNumber(flattenContour(splineToCubics(s, true), 1e-3), p[0], p[1]) !== 0;
const collapsedPoint = (s: SplineV1) => {
  expect(new Set(s.points.map((v, i) => `${i % 2}:${v}`)).size).toBe(2); // every control point the same
  return [s.points[0], s.points[1]];
};
/**
 * A straight band's collapsed end (band-axis.ts): every control point on one line, across the
 * band. Returns that segment's middle and its direction (unit), and its length.
 */
const collapsedLine = (s: SplineV1) => {
  const xs = s.points.filter((_, i) => i % 2 === 0), ys = s.points.filter((_, i) => i % 2 === 1);
  const mx = xs.reduce((a, b) => a + b, 0) / xs.length, my = ys.reduce((a, b) => a + b, 0) / ys.length;
  let far = 0, dx = 1, dy = 0;
  xs.forEach((x, i) => { const d = Math.hypot(x - mx, ys[i] - my); if (d > far) { far = d; dx = (x - mx) / d; dy = (ys[i] - my) / d; } });
  // Every point within a rounding error of the line through the middle along (dx, dy).
  xs.forEach((x, i) => expect(Math.abs((x - mx) * dy - (ys[i] - my) * dx)).toBeLessThan(1e-6));
  const along = xs.map((x, i) => (x - mx) * dx + (ys[i] - my) * dy);
  const lo = Math.min(...along), hi = Math.max(...along);
  return { middle: [mx + ((lo + hi) / 2) * dx, my + ((lo + hi) / 2) * dy], direction: [dx, dy], length: hi - lo };
};

describe('next-best pairings', () => {
  // Small and big squares swap sides: same-size pairs have least shape work but travel through
  // each other; the pairing by place is clean.
  const A = sq(0, 0, 10) + sq(60, 0, 40);
  const B = sq(0, 0, 40) + sq(60, 0, 10);

  test('are distinct from the least-cost pairing and from each other, cheapest first, each honouring its constraint', () => {
    const p = plan(A + sq(0, 80, 20), B + sq(60, 80, 25));
    const alts = alternativePairings(p.from, p.to, p.pairing, p.pairs, 10);
    const sig = (pairs: typeof p.pairs) => pairs.map((x) => `${x.a?.index}:${x.b?.index}`).join(',');
    const sigs = alts.map((a) => sig(a.pairs));
    expect(new Set([sig(p.pairs), ...sigs]).size).toBe(alts.length + 1);
    const costs = alts.map((a) => a.pairs.reduce((s, x) => s + x.work.total, 0));
    expect([...costs].sort((x, y) => x - y)).toEqual(costs);
    expect(costs[0]).toBeGreaterThanOrEqual(p.pairs.reduce((s, x) => s + x.work.total, 0));
    for (const alt of alts) {
      for (const [fa, fb] of alt.constraint.forbid ?? []) expect(alt.pairs.some((x) => x.a?.index === fa && x.b?.index === fb)).toBe(false);
    }
  });

  test('reuse the correspondences already searched, and search a pair only when an assignment wants it', () => {
    const p = plan(A, B);
    // The least-cost pairing searched what it matched (and any pair whose bound undercut it), at most all four.
    const searched = p.pairing.searched!.size;
    expect(searched).toBeGreaterThanOrEqual(p.pairs.filter((x) => x.a && x.b).length);
    expect(searched).toBeLessThanOrEqual(4);
    const alts = alternativePairings(p.from, p.to, p.pairing, p.pairs, 6);
    const after = p.pairing.searched!.size;
    expect(after).toBeLessThanOrEqual(4);
    for (const alt of alts) for (const x of alt.pairs) if (x.a && x.b) expect(p.pairing.searched!.get(`${x.a.index}:${x.b.index}`)).toBe(x.corr);
    // Asked again, nothing is searched again.
    alternativePairings(p.from, p.to, p.pairing, p.pairs, 6);
    expect(p.pairing.searched!.size).toBe(after);
  });

  test('the bound of a pair\'s work is at most its least work, on every pair of contours of real glyphs and icons, under the guard\'s presets too', () => {
    const shapes = [
      [glyph(courier, 'B'), glyph(tinos, 'B')], [glyph(courier, 'g'), glyph(tinos, '8')], [glyph(courier, 'a'), glyph(tinos, 'e')],
      [sq(0, 0, 40) + circle(100, 20, 20) + sq(150, 0, 10), circle(20, 20, 20) + sq(80, 0, 40) + circle(160, 10, 6)],
    ];
    let pairs = 0;
    for (const [x, y] of shapes) {
      for (const work of [{}, { travel: 2 }, { kink: 1 }, { stretch: 4 }, { kinkExponent: 2 }]) {
        const p = planBlend(paintedDepths(shapeFromPathData(x, 'nonzero', { closeSubpaths: true })), paintedDepths(shapeFromPathData(y, 'nonzero', { closeSubpaths: true })), resolveBlendOptions(work));
        for (const a of p.from) for (const b of p.to) {
          if (a.closed !== b.closed) continue;
          const bound = pairWorkBound(a, b, p.settings), least = correspondPair(a, b, p.settings).work.total;
          expect(bound).toBeGreaterThanOrEqual(0);
          expect(bound, `${a.index}:${b.index}`).toBeLessThanOrEqual(least);
          pairs++;
        }
      }
    }
    expect(pairs).toBeGreaterThan(40);
  });

  test('pairs searched on demand give the pairing that searching every pair first gives (seeded property: squares and rings, several per shape)', () => {
    const part = fc.record({ x: fc.integer({ min: 0, max: 200 }), y: fc.integer({ min: 0, max: 200 }), s: fc.integer({ min: 4, max: 60 }), ring: fc.boolean() });
    const shape = fc.array(part, { minLength: 1, maxLength: 4 }).map((ps) => ps.map((q) => (q.ring ? circle(q.x + q.s, q.y + q.s, q.s) : sq(q.x, q.y, q.s))).join(''));
    fc.assert(fc.property(shape, shape, (a, b) => {
      const p = plan(a, b);
      // Every pair the pairing may match searched up front: nothing is left to a bound.
      const eager = { ...p.pairing, searched: new Map(p.pairing.searched) };
      for (const x of p.from) for (const y of p.to) {
        if (x.depth !== y.depth || x.closed !== y.closed || eager.searched.has(`${x.index}:${y.index}`)) continue;
        eager.searched.set(`${x.index}:${y.index}`, correspondPair(x, y, p.settings));
      }
      const sig = (pairs: typeof p.pairs) => pairs.map((x) => `${x.a?.index}:${x.b?.index}:${x.work.total}`).join(',');
      expect(sig(p.pairs)).toBe(sig(pairContours(p.from, p.to, eager)));
      const lazyAlts = alternativePairings(p.from, p.to, p.pairing, p.pairs, 6), eagerAlts = alternativePairings(p.from, p.to, eager, p.pairs, 6);
      expect(lazyAlts.map((x) => sig(x.pairs))).toEqual(eagerAlts.map((x) => sig(x.pairs)));
    }), { seed: 20261224, numRuns: 40 });
  });

  test('strokes: pairs searched on demand (both ways, a bound that holds either way; a closed line with an open one, the least bound of its cuts) give the pairing that searching every pair first gives (seeded property: open and closed polylines)', () => {
    const pt = fc.tuple(fc.integer({ min: 0, max: 40 }), fc.integer({ min: 0, max: 40 }));
    const line = fc.record({ closed: fc.boolean(), pts: fc.uniqueArray(pt, { minLength: 3, maxLength: 5, selector: String }) })
      .map(({ closed, pts }) => `M${pts.map(([x, y]) => `${x} ${y}`).join('L')}${closed ? 'Z' : ''}`);
    const drawing = fc.array(line, { minLength: 1, maxLength: 4 }).map((ls) => ls.join(''));
    const strokes = (d: string) => { const sh = shapeFromPathData(d, 'nonzero'); return { ...sh, contours: sh.contours.map((c) => ({ ...c, depth: 0, parent: -1 })) }; };
    let lazySearches = 0, eagerSearches = 0, forwardOnlyFails = 0;
    fc.assert(fc.property(drawing, drawing, (a, b) => {
      let p;
      try {
        p = planBlend(strokes(a), strokes(b), resolveBlendOptions({ paint: 'stroke' }));
      } catch (e) {
        expect(e).toBeInstanceOf(RangeError); // a line of zero length
        return;
      }
      lazySearches += p.pairing.searched!.size;
      // Every pair searched up front: both ways, and a closed line with an open one at every cut.
      const eager = { ...p.pairing, searched: new Map(p.pairing.searched) };
      for (const x of p.from) for (const y of p.to) {
        if (x.closed !== y.closed) {
          const m = mixedPair(x, y, p.settings, eager.searched);
          expect(mixedPairBound(x, y, p.settings)).toBeLessThanOrEqual(m.corr.work.total);
          continue;
        }
        const m = eitherWay(x, y, p.settings, eager.searched);
        // The bound holds for the direction kept; as drawn alone it may not (a chevron flipped).
        expect(Math.min(pairWorkBound(x, y, p.settings), pairWorkBound(x, m.b, p.settings))).toBeLessThanOrEqual(m.corr.work.total);
        if (pairWorkBound(x, y, p.settings) > m.corr.work.total) forwardOnlyFails++;
      }
      eagerSearches += eager.searched.size;
      const sig = (pairs: typeof p.pairs) => pairs.map((x) => `${x.a?.index}:${x.b?.index}:${x.work.total}`).join(',');
      expect(sig(p.pairs)).toBe(sig(pairContours(p.from, p.to, eager)));
    }), { seed: 20261224, numRuns: 60 });
    // Not vacuous: the bound spared some searches, and the bound of the pair as drawn alone
    // would have been too high for some pairs kept reversed.
    expect(lazySearches).toBeLessThan(eagerSearches);
    expect(forwardOnlyFails).toBeGreaterThan(0);
  });

  test('collapse points kept in the context are the points a fresh context finds, for every next-best pairing', () => {
    // Parts that vanish at the top and holes that vanish inside a paired outline, paired several ways.
    const sun = circle(50, 50, 40) + circle(50, 50, 25, true) + circle(50, 50, 15) + sq(100, 0, 10) + sq(100, 40, 6);
    const p = plan(sun, circle(60, 50, 35) + sq(100, 20, 8));
    const alts = alternativePairings(p.from, p.to, p.pairing, p.pairs, 6);
    expect(alts.length).toBeGreaterThan(1);
    expect(p.pairing.collapsePoints!.size).toBeGreaterThan(0);
    const points = (pairs: typeof p.pairs) => pairs.filter((x) => !x.a || !x.b).map((x) => [x.a?.index, x.b?.index, x.point]);
    for (const alt of [{ pairs: p.pairs, constraint: {} }, ...alts]) {
      const fresh = pairContours(p.from, p.to, { ...p.pairing, searched: new Map(), collapsePoints: undefined }, alt.constraint);
      expect(points(alt.pairs)).toEqual(points(fresh));
    }
  });

  test('two squares that swap places pass over each other: a crossing when judged strictly, an overlap under nonzero, which the guard keeps', () => {
    // The least-work pairing sends each square to the other's place. Judged strictly (even-odd:
    // where they overlap nothing is painted) the frames cross, and the next-best pairing (each
    // square grows or shrinks where it is) is clean. Blend documents are drawn with nonzero,
    // where two outlines of one orientation paint their union (docs/design.md §9.1): their
    // overlap is no crossing, so the guard keeps the least-work pairing. Each small square lies
    // inside the big one it trades places with, so that ink is painted at both ends: the guard
    // lays it still under the moving squares (the ink rules, §9.1), and keeps their pairing.
    const unguarded = blend(A, B, { guard: false });
    expect(unguarded.contours.map((c) => [c.source.from, c.source.to])).toEqual([[0, 1], [1, 0]]);
    const depths = unguarded.contours.map((c) => c.depth);
    const frames = Array.from({ length: 19 }, (_, k) => frameContours(unguarded, (k + 1) / 20));
    expect(frames.some((f) => !analyzeFrame(f, depths, { fillRule: 'evenodd' }).clean)).toBe(true);
    expect(frames.every((f) => analyzeFrame(f, depths, { fillRule: 'nonzero' }).clean)).toBe(true);
    const strict = analyzeBlend(unguarded);
    expect(strict.clean).toBe(true);
    expect(strict.overlaps).toBeGreaterThan(0);
    const p = plan(A, B);
    const next = alternativePairings(p.from, p.to, p.pairing, p.pairs, 6).find((x) => x.pairs.some((q) => q.a?.index === 0 && q.b?.index === 0));
    expect(next).toBeDefined();
    const doc = blend(A, B);
    expect(doc.quality?.chosen).toBe('shared ink kept still');
    expect(doc.quality?.fillRule).toBe('nonzero');
    const moving = doc.contours.filter((c) => c.ink !== 'shared');
    expect(moving.map((c) => [c.source.from, c.source.to])).toEqual([[0, 1], [1, 0]]);
    const still = doc.contours.filter((c) => c.ink === 'shared');
    expect(still).toHaveLength(2);
    for (const c of still) expect(c.from).toEqual(c.to);
    expect(doc.quality?.ink?.sharedKept).toBeGreaterThan(0.99);
  });

  test('equal counts do not become vanish + appear where pairing is clean (the guard prefers the pairing)', () => {
    // A 24-unit square and a 512-unit one, raw: collapsing both costs less work than stretching.
    const small = 'M0 0H24V24H0Z';
    const big = 'M0 0H512V512H0Z';
    const unguarded = blend(small, big, { guard: false });
    expect(unguarded.contours).toHaveLength(2); // one vanishes, one appears
    const doc = blend(small, big);
    expect(doc.contours).toHaveLength(1);
    expect(doc.contours[0].source).toEqual({ from: 0, to: 0 });
    expect(doc.quality?.chosen).toBe('pairing: pair every contour that can pair');
    expect(analyzeBlend(doc).clean).toBe(true);
  });

  test('pairAll pairs every contour it can, even where vanishing and appearing costs less', () => {
    // A tiny square far from a huge one: collapsing both is cheaper than stretching one into the other.
    const p = plan(sq(0, 0, 1), sq(500, 500, 400));
    const all = pairContours(p.from, p.to, p.pairing, { pairAll: true });
    expect(all).toHaveLength(1);
    expect(all[0].a && all[0].b).toBeTruthy();
  });
});

describe('parts that appear and vanish', () => {
  test('mdi play → pause: the second bar grows in place, inside itself and outside the triangle, and frames stay clean', () => {
    const play = 'M8,5.14V19.14L19,12.14L8,5.14Z';
    const pause = 'M14,19H18V5H14M6,19H10V5H6V19Z';
    const doc = blend(play, pause);
    const appearing = doc.contours.filter((c) => c.source.from === null);
    expect(appearing).toHaveLength(1);
    const [c] = appearing;
    // A straight band (4 × 14) grows along its length at its full width: from a line across it.
    const line = collapsedLine(c.from);
    expect(Math.abs(line.direction[1])).toBeLessThan(1e-6);
    expect(line.length).toBeCloseTo(4, 3);
    const p = line.middle;
    expect(inside(c.to, p)).toBe(true);
    const triangle = doc.contours.find((x) => x.source.from === 0)!.from;
    expect(inside(triangle, p)).toBe(false);
    expect(analyzeBlend(doc).clean).toBe(true);
  });

  test('a bar with no partner shrinks to its middle (the centre breaks the ties of its centre line), along its length, within its time window', () => {
    // A 16 × 2 bar under a 10 × 4 one, with nothing of the other end over it: it vanishes.
    const doc = blend('M0 0H10V4H0ZM0 20H16V22H0Z', 'M0 0H10V4H0Z');
    const bar = doc.contours.find((c) => c.source.to === null)!;
    // Onto the line across the bar (x = const, y from 20 to 22) through its middle.
    const line = collapsedLine(bar.to);
    expect(Math.abs(line.direction[0])).toBeLessThan(1e-6);
    expect(line.length).toBeCloseTo(2, 3);
    const [x, y] = line.middle;
    // The grid's cell centre nearest (8, 21), though the whole centre line is as far from the edge.
    expect(Math.abs(x - 8)).toBeLessThan(16 / 41);
    expect(Math.abs(y - 21)).toBeLessThan(1e-3);
    expect(bar.time).toEqual([0, 0.3]);
    // In between it is the bar shortened about x ≈ 8 at its full width: a band's weight stays.
    for (const t of [0.05, 0.1, 0.2]) {
      const pts = frameContours(doc, t)[doc.contours.indexOf(bar)].points;
      const px = pts.filter((_, i) => i % 2 === 0), py = pts.filter((_, i) => i % 2 === 1);
      expect(Math.max(...py) - Math.min(...py)).toBeCloseTo(2, 6);
      expect(Math.max(...px) - Math.min(...px)).toBeCloseTo(16 * (1 - t / 0.3), 6);
    }
    // Not drawn once it has vanished: the frame is a point there, not the line.
    const gone = frameContours(doc, 0.5)[doc.contours.indexOf(bar)].points;
    expect(new Set(gone.map((v, i) => `${i % 2}:${v}`)).size).toBe(2);
  });

  test('parts that are not straight bands (a square, a ring, an L) still shrink to a point', () => {
    const doc = blend('M0 0H10V4H0Z' + 'M0 20H6V26H0Z' + 'M30 0H40V2H32V10H30Z', 'M0 0H10V4H0Z');
    const gone = doc.contours.filter((c) => c.source.to === null);
    expect(gone).toHaveLength(2);
    for (const c of gone) collapsedPoint(c.to);
  });

  test('strokes: a closed centre line pairs with an open one (cut open where the work is least); the ends are the inputs', () => {
    // Lucide circle → Lucide check: one closed line, one open polyline.
    const circle = 'M22 12A10 10 0 1 1 2 12A10 10 0 1 1 22 12Z', check = 'M20 6L9 17L4 12';
    const doc = blend(circle, check, { paint: 'stroke', stroke: { width: 2 } });
    expect(doc.contours).toHaveLength(1);
    const [c] = doc.contours;
    expect(c.source).toEqual({ from: 0, to: 0 });
    expect(c.closed).toBe(false);
    // t = 0 traces the circle (its two ends meet where it was cut), t = 1 is the check.
    const start = splineToCubics(c.from, false).points;
    expect(Math.hypot(start[0] - start.at(-2)!, start[1] - start.at(-1)!)).toBeLessThan(1e-3);
    for (let i = 0; i < start.length; i += 6) expect(Math.abs(Math.hypot(start[i] - 12, start[i + 1] - 12) - 10)).toBeLessThan(1e-2);
    const end = splineToCubics(c.to, false).points;
    for (const [x, y] of [[20, 6], [9, 17], [4, 12]]) {
      expect(Math.min(...end.map((_, i) => (i % 2 ? Infinity : Math.hypot(end[i] - x, end[i + 1] - y))))).toBeLessThan(1e-3);
    }
    // An anchor cannot pin an open line to a closed one (its parameters belong to the uncut line).
    expect(() => blend(circle, check, { paint: 'stroke', anchors: [{ from: [22, 12], to: [20, 6] }] })).toThrow(/anchors\[0\]: joins contour 0 of "from", .* cannot correspond/);
    // Filled, the same inputs cannot pair (a closed outline and an open subpath closed into a triangle do, as two fills).
    expect(blend(circle, check).contours.every((x) => x.closed)).toBe(true);
  });

  test('strokes: the closed line is cut open at its own soft knots, and the open line tried both ways (drawing it backwards changes nothing)', () => {
    const stroke = (d: string) => { const s = shapeFromPathData(d, 'nonzero'); return { ...s, contours: s.contours.map((c) => ({ ...c, depth: 0, parent: -1 })) }; };
    const o = resolveBlendOptions({ paint: 'stroke' });
    const square = sq(0, 0, 100), zig = 'M0 120L40 160L80 120L120 160', gaz = 'M120 160L80 120L40 160L0 120';
    const plan = planBlend(stroke(square), stroke(zig), o);
    const [p] = plan.pairs;
    const closedSpans = plan.from[0].table.spanLength.length;
    // The cut line keeps (about) the closed line's spans: as finely searched as the closed line
    // (it was searched with the five of its corners and seam before).
    expect(closedSpans).toBeGreaterThan(20);
    expect(p.a!.closed).toBe(false);
    expect(p.a!.table.spanLength.length).toBeGreaterThanOrEqual(closedSpans - 2);
    // The open line drawn backwards: the same least work, within rounding (both ways are searched).
    const back = planBlend(stroke(square), stroke(gaz), o).pairs[0];
    expect(back.work.total).toBeCloseTo(p.work.total, 6);
  });

  test('strokes, property: random open and closed centre lines (degenerate ones included) blend with the inputs at the ends', () => {
    // Points on a small integer grid: repeats, collinear runs and zero-length segments are common.
    const pt = fc.tuple(fc.integer({ min: 0, max: 6 }), fc.integer({ min: 0, max: 6 }));
    const line = fc.record({ closed: fc.boolean(), pts: fc.array(pt, { minLength: 2, maxLength: 5 }) })
      .filter(({ pts }) => new Set(pts.map(String)).size >= 2)
      .map(({ closed, pts }) => `M${pts.map(([x, y]) => `${x} ${y}`).join('L')}${closed ? 'Z' : ''}`);
    const icon = fc.array(line, { minLength: 1, maxLength: 3 }).map((ls) => ls.join(''));
    // Distance from (x, y) to the segments of contours (the input's, or a frame's).
    const dist = (d: string | readonly CubicContour[], x: number, y: number) => {
      let best = Infinity;
      for (const c of typeof d === 'string' ? shapeFromPathData(d, 'nonzero').contours : d) {
        const v = flattenContour(c, 1e-3).vertices;
        for (let i = 0; i + 3 < v.length; i += 2) {
          const dx = v[i + 2] - v[i], dy = v[i + 3] - v[i + 1], l2 = dx * dx + dy * dy;
          const t = l2 > 0 ? Math.max(0, Math.min(1, ((x - v[i]) * dx + (y - v[i + 1]) * dy) / l2)) : 0;
          best = Math.min(best, Math.hypot(x - v[i] - t * dx, y - v[i + 1] - t * dy));
        }
      }
      return best;
    };
    let blended = 0, mixed = 0;
    fc.assert(fc.property(icon, icon, (a, b) => {
      let doc;
      try {
        doc = blend(a, b, { paint: 'stroke', guard: false });
      } catch (e) {
        // A subpath whose segments all have zero length is no line: refused with a RangeError.
        expect(e).toBeInstanceOf(RangeError);
        return;
      }
      blended++;
      const closed = (d: string, k: number | null) => k !== null && shapeFromPathData(d, 'nonzero').contours[k].closed;
      if (doc.contours.some((c) => c.source.from !== null && c.source.to !== null && closed(a, c.source.from) !== closed(b, c.source.to))) mixed++;
      for (const [t, d] of [[0, a], [1, b]] as const) {
        const drawn = frameContours(doc, t).filter((_, k) => doc.contours[k].source[t ? 'to' : 'from'] !== null);
        // As many lines as the input, or more where lines were parted at corners (part-lines.ts):
        // either way they run on the input's lines and cover every point of them.
        const input = shapeFromPathData(d, 'nonzero').contours;
        expect(drawn.length).toBeGreaterThanOrEqual(input.length);
        for (const c of drawn) for (let i = 0; i < c.points.length; i += 2) expect(dist(d, c.points[i], c.points[i + 1])).toBeLessThan(1e-2);
        for (const c of input) for (let i = 0; i < c.points.length; i += 6) expect(dist(drawn, c.points[i], c.points[i + 1])).toBeLessThan(1e-2);
      }
    }), { numRuns: 60 });
    // Not vacuous: most draws blend, and some pair an open line with a closed one.
    expect(blended).toBeGreaterThan(30);
    expect(mixed).toBeGreaterThan(0);
  });

  test('strokes: a surplus centre line shrinks to the nearest point of the other shape\'s lines', () => {
    // A minus with a short tick above it → the minus: the tick vanishes onto the minus, not in place.
    const doc = blend('M5 12L19 12M12 2L12 6', 'M5 12L19 12', { paint: 'stroke', stroke: { width: 2 } });
    const gone = doc.contours.filter((c) => c.source.to === null);
    expect(gone).toHaveLength(1);
    expect(gone[0].source.from).toBe(1);
    const [x, y] = collapsedPoint(gone[0].to);
    // On the minus (y = 12), at the point nearest the tick's middle (12, 4).
    expect(Math.abs(y - 12)).toBeLessThan(1e-6);
    expect(Math.abs(x - 12)).toBeLessThan(1e-3);
    expect(gone[0].time).toEqual([0, 0.3]);
  });

  test('a vanishing subtree (a ring-shaped hole and the disc inside it) shrinks to one point, and nothing in it crosses', () => {
    // A disc with a ring-shaped hole and a disc inside the hole (as Font Awesome's sun), into a plain disc.
    const sun = circle(50, 50, 40) + circle(50, 50, 25, true) + circle(50, 50, 15);
    const { doc, plan: pl } = blendWithPlan(sun, circle(60, 50, 35));
    const vanishing = doc.contours.filter((c) => c.source.to === null);
    expect(vanishing.map((c) => c.depth).sort()).toEqual([1, 2]);
    const points = vanishing.map((c) => collapsedPoint(c.to));
    expect(points[1]).toEqual(points[0]);
    // The point is inside what the outline's partner paints.
    const outline = doc.contours.find((c) => c.depth === 0)!;
    expect(inside(outline.to, points[0])).toBe(true);
    const q = analyzeBlend(doc);
    expect(q.clean).toBe(true);
    expect(q.holesKeepWinding).toBe(true);
    expect(pl.pairs.filter((x) => !x.b).every((x) => x.point === pl.pairs.find((y) => !y.b)!.point)).toBe(true);
  });
});
