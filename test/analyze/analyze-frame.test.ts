// analyzeFrame: crossings of cubic contours (self and mutual), filled area, orientation of
// outlines and holes, collapse, and the relative tolerance; oracles are shapes with known
// answers (areas in closed form, tangent circles, touching squares).
import { describe, expect, test } from 'vitest';
import { analyzeFrame } from '../../src/analyze/analyze-frame.js';
import type { CubicContour } from '../../src/shape/types.js';
import { shapeFromPathData } from '../../src/svg/shape-from-path-data.js';
import { courier, iconPathData, icons, tinos } from '../helpers/fixtures.js';
import { circleContour, polygonContour, rectContour, reverseContour } from '../shape/contour-builders.js';

/** A circle of n cubic arcs starting at angle φ, counter-clockwise in y-up axes. */
function circleAt(cx: number, cy: number, r: number, phi: number, n = 8): CubicContour {
  const h = (2 * Math.PI) / n;
  const k = (4 / 3) * Math.tan(h / 4);
  const pt = (a: number) => [cx + r * Math.cos(a), cy + r * Math.sin(a)];
  const points = pt(phi);
  for (let i = 0; i < n; i++) {
    const a0 = phi + i * h, a1 = a0 + h;
    points.push(cx + r * (Math.cos(a0) - k * Math.sin(a0)), cy + r * (Math.sin(a0) + k * Math.cos(a0)));
    points.push(cx + r * (Math.cos(a1) + k * Math.sin(a1)), cy + r * (Math.sin(a1) - k * Math.cos(a1)));
    points.push(...(i === n - 1 ? points.slice(0, 2) : pt(a1)));
  }
  return { closed: true, points };
}

describe('analyzeFrame', () => {
  test('a square with a hole: clean, area = outer − inner, orientation as expected', () => {
    const a = analyzeFrame([rectContour(0, 0, 10, 10), rectContour(3, 3, 7, 7, false)], [0, 1]);
    expect(a.clean).toBe(true);
    expect(a.selfCrossings + a.mutualCrossings).toBe(0);
    expect(a.area).toBeCloseTo(84, 12);
    expect(a.areas[0]).toBeCloseTo(100, 12);
    expect(a.areas[1]).toBeCloseTo(-16, 12);
    expect(a.flipped).toEqual([]);
    expect(a.collapsed).toEqual([]);
    expect(a.edges).toBe(8);
  });

  test('orientation: a hole winding like its outline is flipped; the outline sign is inferred or given', () => {
    expect(analyzeFrame([rectContour(0, 0, 10, 10), rectContour(3, 3, 7, 7)], [0, 1]).flipped).toEqual([1]);
    // Everything reversed: outlines negative, inferred, nothing flipped, area still positive.
    const r = analyzeFrame([rectContour(0, 0, 10, 10, false), rectContour(3, 3, 7, 7)], [0, 1]);
    expect(r.flipped).toEqual([]);
    expect(r.area).toBeCloseTo(84, 12);
    // Told that outlines are negative: both contours of the usual convention are flipped.
    expect(analyzeFrame([rectContour(0, 0, 10, 10), rectContour(3, 3, 7, 7, false)], [0, 1], { orientation: -1 }).flipped).toEqual([0, 1]);
    // An island in the hole (depth 2) winds like the outline.
    const island = analyzeFrame([rectContour(0, 0, 10, 10), rectContour(2, 2, 8, 8, false), rectContour(4, 4, 6, 6)], [0, 1, 2]);
    expect(island.flipped).toEqual([]);
    expect(island.area).toBeCloseTo(100 - 36 + 4, 12);
  });

  test('a contour collapsed to a point is collapsed, not flipped; open contours have no orientation', () => {
    const point: CubicContour = { closed: true, points: new Array(14).fill(0).map((_, i) => (i % 2 ? 5 : 4)) };
    const a = analyzeFrame([rectContour(0, 0, 10, 10), point], [0, 1]);
    expect(a.collapsed).toEqual([1]);
    expect(a.flipped).toEqual([]);
    expect(a.clean).toBe(true);
    expect(a.area).toBeCloseTo(100, 12);
    const open: CubicContour = { closed: false, points: [-1, 5, 3, 5, 7, 5, 11, 5] };
    const b = analyzeFrame([rectContour(0, 0, 10, 10), open], [0, 0]);
    expect(b.areas[1]).toBe(0);
    expect(b.collapsed).toEqual([]);
    expect(b.flipped).toEqual([]);
    expect(b.mutualCrossings).toBe(2); // the open stroke crosses the square's left and right edges
  });

  test('self-crossing: a figure-eight cubic contour; a twisted square', () => {
    const eight = polygonContour([0, 0, 2, 2, 2, 0, 0, 2]);
    const a = analyzeFrame([eight], [0]);
    expect(a.selfCrossings).toBe(1);
    expect(a.crossings[0].contours).toEqual([0, 0]);
    expect(a.crossings[0].point[0]).toBeCloseTo(1, 9);
    expect(a.clean).toBe(false);
  });

  test('mutual crossings: a hole poking out of its outline, two overlapping outlines; touching squares are clean', () => {
    const poke = analyzeFrame([rectContour(0, 0, 10, 10), rectContour(7, 3, 12, 7, false)], [0, 1]);
    expect(poke.mutualCrossings).toBe(2);
    expect(poke.crossings.every((c) => c.contours[0] === 0 && c.contours[1] === 1)).toBe(true);
    expect(analyzeFrame([rectContour(0, 0, 10, 10), rectContour(5, 5, 15, 15)], [0, 0]).mutualCrossings).toBe(2);
    expect(analyzeFrame([rectContour(0, 0, 10, 10), rectContour(10, 0, 20, 10)], [0, 0]).clean).toBe(true);
    expect(analyzeFrame([rectContour(0, 0, 10, 10), rectContour(10, 10, 20, 20)], [0, 0]).clean).toBe(true);
  });

  test('fill rules: under nonzero, outlines of one orientation may overlap (their union is painted); evenodd and the default stay strict', () => {
    const two = [rectContour(0, 0, 10, 10), rectContour(5, 5, 15, 15)];
    const nz = analyzeFrame(two, [0, 0], { fillRule: 'nonzero' });
    expect(nz).toMatchObject({ clean: true, fillRule: 'nonzero', overlaps: 2, mutualCrossings: 0, selfCrossings: 0 });
    expect(nz.crossings).toEqual([]);
    expect(nz.overlapCrossings.map((c) => c.contours)).toEqual([[0, 1], [0, 1]]);
    for (const strict of [analyzeFrame(two, [0, 0], { fillRule: 'evenodd' }), analyzeFrame(two, [0, 0])]) {
      expect(strict).toMatchObject({ clean: false, fillRule: 'evenodd', overlaps: 0, mutualCrossings: 2 });
      expect(strict.overlapCrossings).toEqual([]);
    }
    // An X built from two bars, as designers draw it: clean under nonzero.
    const bar = (phi: number) => {
      const c = Math.cos(phi), s = Math.sin(phi);
      return polygonContour([[-10, -1], [10, -1], [10, 1], [-10, 1]].flatMap(([x, y]) => [x * c - y * s, x * s + y * c]));
    };
    expect(analyzeFrame([bar(Math.PI / 4), bar(-Math.PI / 4)], [0, 0], { fillRule: 'nonzero' }).clean).toBe(true);
    // Reversed outlines (orientation −1) overlapping: the same, by the outline orientation.
    expect(analyzeFrame(two.map(reverseContour), [0, 0], { fillRule: 'nonzero' }).overlaps).toBe(2);
  });

  test('fill rules: opposite orientations crossing, holes crossing, self-crossings and flipped holes stay defects under nonzero', () => {
    const nz = { fillRule: 'nonzero' } as const;
    // A hole poking out of its outline (the overlap would be unpainted).
    const poke = analyzeFrame([rectContour(0, 0, 10, 10), rectContour(7, 3, 12, 7, false)], [0, 1], nz);
    expect(poke).toMatchObject({ clean: false, mutualCrossings: 2, overlaps: 0 });
    // An outline crossing a reversed outline: both depth 0, but they cancel where they overlap.
    const reversed = analyzeFrame([rectContour(0, 0, 10, 10), rectContour(5, 5, 15, 15, false)], [0, 0], nz);
    expect(reversed).toMatchObject({ clean: false, mutualCrossings: 2, overlaps: 0 });
    expect(reversed.flipped).toEqual([1]);
    // Two holes of one outline crossing: where both are, the winding is −1 (painted again).
    const holes = analyzeFrame([rectContour(0, 0, 20, 20), rectContour(2, 2, 10, 10, false), rectContour(6, 6, 14, 14, false)], [0, 1, 1], nz);
    expect(holes).toMatchObject({ clean: false, mutualCrossings: 2, overlaps: 0 });
    // A figure-eight, and a hole that winds like its outline.
    expect(analyzeFrame([polygonContour([0, 0, 2, 2, 2, 0, 0, 2])], [0], nz)).toMatchObject({ clean: false, selfCrossings: 1 });
    expect(analyzeFrame([rectContour(0, 0, 10, 10), rectContour(3, 3, 7, 7)], [0, 1], nz).flipped).toEqual([1]);
    // An open contour crossing an outline encloses nothing: a defect under either rule.
    const open: CubicContour = { closed: false, points: [-1, 5, 3, 5, 7, 5, 11, 5] };
    expect(analyzeFrame([rectContour(0, 0, 10, 10), open], [0, 0], nz).mutualCrossings).toBe(2);
    expect(() => analyzeFrame([rectContour(0, 0, 1, 1)], [0], { fillRule: 'winding' as 'nonzero' })).toThrow(/option "fillRule"/);
  });

  test('tangent circles (externally, and a hole internally tangent) are clean at any start angle; overlapping ones cross', () => {
    for (const phi of [0, 0.1, 0.5, 1, 2, 3]) {
      const outer = circleAt(0, 0, 100, phi);
      expect(analyzeFrame([outer, circleAt(200, 0, 100, 2 * phi)], [0, 0]).clean).toBe(true);
      expect(analyzeFrame([outer, reverseContour(circleAt(50, 0, 50, phi + 0.3))], [0, 1]).clean).toBe(true);
      expect(analyzeFrame([outer, circleAt(199, 0, 100, 2 * phi)], [0, 0]).mutualCrossings).toBe(2);
      expect(analyzeFrame([outer, reverseContour(circleAt(51, 0, 50, phi + 0.3))], [0, 1]).mutualCrossings).toBe(2);
    }
    expect(analyzeFrame([circleContour(0, 0, 1)], [0]).area).toBeCloseTo(Math.PI, 2);
  });

  test('tolerance is relative to the extent: an overlap of 1e-7 of the size is a contact by default, a crossing at 1e-9', () => {
    const pair = [rectContour(0, 0, 1000, 1000), rectContour(1000 - 1e-4, 200, 2000, 800)];
    expect(analyzeFrame(pair, [0, 0]).clean).toBe(true);
    expect(analyzeFrame(pair, [0, 0], { tolerance: 1e-9 }).mutualCrossings).toBe(2);
    // The same with the extent given: τ = 1e-4 × 1e-3.
    expect(analyzeFrame(pair, [0, 0], { extent: 1e-3 }).mutualCrossings).toBe(2);
  });

  test('rejects bad depths and options', () => {
    const c = [rectContour(0, 0, 1, 1)];
    expect(() => analyzeFrame(c, [])).toThrow(RangeError);
    expect(() => analyzeFrame(c, [-1])).toThrow(RangeError);
    expect(() => analyzeFrame(c, [0.5])).toThrow(RangeError);
    expect(() => analyzeFrame(c, [0], { tolerance: 0 })).toThrow(RangeError);
    expect(() => analyzeFrame(c, [0], { tolerance: Number.NaN })).toThrow(RangeError);
    expect(() => analyzeFrame(c, [0], { extent: -1 })).toThrow(RangeError);
    expect(() => analyzeFrame(c, [0], { orientation: 0 as 1 })).toThrow(RangeError);
    expect(analyzeFrame([], []).clean).toBe(true);
  });

  test('real outlines are clean: every bundled glyph (2 × 62) and icon (32), with holes keeping their winding', () => {
    const inputs = [...courier.map((g) => g.d), ...tinos.map((g) => g.d), ...icons.map((i) => iconPathData(i.name))];
    expect(inputs.length).toBe(156);
    for (const d of inputs) {
      const shape = shapeFromPathData(d);
      // buildShape does not reorient: give each contour the orientation it has, so only crossings are judged here.
      const a = analyzeFrame(shape.contours, shape.contours.map((c) => c.depth));
      expect(a.clean).toBe(true);
      expect(a.area).toBeGreaterThan(0);
    }
  });
});
