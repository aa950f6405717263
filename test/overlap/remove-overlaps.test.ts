// removeOverlaps on the fonts that need it: Fontsource .woff2 files cut from variable masters
// (Roboto, Work Sans, Inter) overlap contours in most letters. Oracles: resvg's anti-aliased
// raster of the input against the result's (test/helpers/raster.ts), the package's scanline
// check, and the frame analysis (no contour crosses). Random overlapping shapes on a small grid
// (shared edges, shared corners, tangent circles) under both fill rules.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { analyzeBlend } from '../../src/analyze/analyze-blend.js';
import { blend } from '../../src/blend/blend.js';
import { parseFont, readGlyph } from '../../src/cli/input/read-glyph.js';
import { closedCrossings, removeOverlaps, uniteOverlaps } from '../../src/overlap/remove-overlaps.js';
import { paintedDifference } from '../../src/overlap/painted-difference.js';
import { paintedDepths } from '../../src/shape/painted-depths.js';
import type { FillRule, Shape } from '../../src/shape/types.js';
import { shapeFromPathData } from '../../src/svg/shape-from-path-data.js';
import { rasterDifference } from '../helpers/raster.js';

const LETTERS = [...'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz'];
const fontsource = (family: string) => resolve(process.cwd(), `node_modules/@fontsource/${family}/files/${family}-latin-400-normal.woff2`);
const glyphs = (family: string): Map<string, Shape> => {
  const file = fontsource(family);
  const font = parseFont(readFileSync(file), file);
  return new Map(LETTERS.map((ch) => [ch, shapeFromPathData(readGlyph(font, ch, file).d)]));
};
const fixture = (name: string) =>
  new Map((JSON.parse(readFileSync(resolve(process.cwd(), 'test/fixtures/glyphs', name), 'utf8')).glyphs as Array<{ char: string; d: string }>).map((g) => [g.char, g.d]));

/** The same paint: at 256 × 256 pixels, anti-aliased, no pixel's coverage off by more than half
 * and at most 4 pixels' worth of ink (plus 0.2 % of the ink) painted by one only. Where an inner
 * edge of the input crosses a pixel, or curves touch, resvg's coverage of two overlapping contours
 * is not quite that of one; a lost counter or a stray sliver is hundreds of pixels off. The
 * package's scanline check is applied too (at most 10⁻⁴ of the area). */
function expectSamePaint(a: Shape, ruleA: FillRule, b: Shape, what: string): void {
  const r = rasterDifference(a.contours, ruleA, b.contours, 'nonzero');
  expect(r.max, `${what}: largest pixel difference`).toBeLessThanOrEqual(128);
  expect(r.total, `${what}: ink painted by one only (pixels)`).toBeLessThanOrEqual(4 + 2e-3 * r.inked);
  const s = paintedDifference(a.contours, ruleA, b.contours, 'nonzero', { rows: 600 });
  expect(s.area, `${what}: area painted by one only`).toBeLessThanOrEqual(1e-4 * s.painted);
}

describe.each(['roboto', 'work-sans', 'inter'])('Fontsource %s 400 .woff2', (family) => {
  const shapes = glyphs(family);

  test('the file overlaps contours (the reason for removeOverlaps)', () => {
    const crossing = LETTERS.filter((ch) => closedCrossings(shapes.get(ch)!.contours).length > 0);
    expect(crossing.length).toBeGreaterThanOrEqual(18);
  });

  test('every letter, united, paints what it painted and no contour crosses', () => {
    for (const ch of LETTERS) {
      const s = shapes.get(ch)!;
      const u = uniteOverlaps(s);
      expect(u.crossings, `${family} ${ch}`).toEqual([]);
      expect(closedCrossings(u.shape.contours), `${family} ${ch}`).toEqual([]);
      if (!u.united) {
        expect(u.shape, `${family} ${ch}: nothing crossed, so nothing changed`).toBe(s);
        continue;
      }
      expectSamePaint(s, 'nonzero', u.shape, `${family} ${ch}`);
      // Curves stay curves: no more segments than the input had plus a few per crossing cut.
      const segments = (sh: Shape) => sh.contours.reduce((n, c) => n + (c.points.length - 2) / 6, 0);
      expect(segments(u.shape)).toBeLessThanOrEqual(2 * segments(s));
      // Holes wind against their outlines, as buildShape / paintedDepths expect.
      const painted = paintedDepths(u.shape);
      for (const c of painted.contours) expect(Math.sign(c.area) * (c.depth % 2 ? -1 : 1)).toBe(Math.sign(painted.contours[0].area) * (painted.contours[0].depth % 2 ? -1 : 1));
    }
  });
});

test('the problem, reproduced: Roboto .woff2 "e" blends into Tinos with crossing ends and no guard, "a" without its counter; united, both clean, counters paired', () => {
  const roboto = glyphs('roboto');
  const tinos = fixture('tinos.json');
  const e = roboto.get('e')!;
  const before = blend(e, tinos.get('e')!);
  expect(analyzeBlend(before, { times: [] }).endsClean, '"e" as the font draws it').toBe(false);
  expect(before.quality, 'the guard does not run when the ends cross').toBeUndefined();
  // The "a" draws its counter by overlapping its bowl with its stem: no contour is a hole.
  expect(paintedDepths(roboto.get('a')!).contours.some((c) => c.depth % 2 === 1)).toBe(false);
  for (const ch of ['a', 'e']) {
    const united = removeOverlaps(roboto.get(ch)!);
    expect(paintedDepths(united).contours.filter((c) => c.depth % 2 === 1), `${ch}: its counter is a hole`).toHaveLength(1);
    const after = blend(united, tinos.get(ch)!);
    const q = analyzeBlend(after);
    expect(q.endsClean).toBe(true);
    expect(q.clean, `${ch}: frames`).toBe(true);
    expect(q.holesKeepWinding).toBe(true);
    expect(after.quality?.clean).toBe(true);
    // Each counter became the other's: none vanishes while another appears.
    const hole = after.contours.filter((c) => c.depth === 1);
    expect(hole).toHaveLength(1);
    expect(hole[0].source.from !== null && hole[0].source.to !== null, `${ch}: counter paired`).toBe(true);
  }
});

test('shapes whose contours do not cross come back as they are (Courier Prime and Tinos, every glyph)', () => {
  for (const name of ['courier-prime.json', 'tinos.json']) {
    for (const [ch, d] of fixture(name)) {
      const s = shapeFromPathData(d);
      expect(removeOverlaps(s), `${name} ${ch}`).toBe(s);
    }
  }
});

test('path data and fill rules: overlapping squares united under nonzero, cut under evenodd; open contours kept', () => {
  const two = 'M0 0H10V10H0ZM5 5H15V15H5Z';
  const nz = removeOverlaps(two);
  expect(nz.contours).toHaveLength(1);
  expect(Math.abs(nz.contours[0].area)).toBeCloseTo(175, 9);
  const eo = removeOverlaps(two, 'evenodd');
  expect(eo.fillRule).toBe('evenodd');
  expect(eo.contours.map((c) => Math.abs(c.area)).sort((a, b) => a - b)).toEqual([75, 75].map((v) => expect.closeTo(v, 9)));
  expect(closedCrossings(eo.contours)).toEqual([]);
  // A figure eight crossing itself: two loops, the paint unchanged.
  const eight = shapeFromPathData('M0 0L10 10L10 0L0 10Z');
  const loops = removeOverlaps(eight);
  expect(loops.contours).toHaveLength(2);
  expectSamePaint(eight, 'nonzero', loops, 'figure eight');
  // Open centre lines are not fills: kept as they are, after the united closed contours.
  const mixed: Shape = { ...nz, contours: [...shapeFromPathData(two).contours, { closed: false, points: [0, 20, 3, 20, 6, 20, 9, 20], area: 0, depth: 0, parent: -1 }] };
  const out = removeOverlaps(mixed);
  expect(out.contours.map((c) => c.closed)).toEqual([true, false]);
  expect(out.contours[1].points).toEqual([0, 20, 3, 20, 6, 20, 9, 20]);
});

/**
 * A rectangle or a circle (4 cubics) on a 6 × 6 grid of side 10: shared edges, shared corners,
 * collinear overlaps and coincident circles are common draws. With `tangent`, circles are centred
 * on grid points with radii 5, 10 and 15, so circles touching grid lines and each other, and arc
 * ends lying on other contours' edges, are common too; without, centres are moved by (3, 4) and
 * radii are 8 and 11, which never touch a grid line or another circle without crossing it.
 * `ccw` draws a part the other way round (under 'nonzero' only with `tangent`: a part winding
 * against one it crosses cuts a hole where they overlap, which the union step does not attempt).
 */
const part = (tangent: boolean, ccw: fc.Arbitrary<boolean>) => fc.oneof(
  fc.record({ kind: fc.constant('rect' as const), x: fc.integer({ min: 0, max: 5 }), y: fc.integer({ min: 0, max: 5 }), w: fc.integer({ min: 1, max: 4 }), h: fc.integer({ min: 1, max: 4 }), ccw }),
  fc.record({ kind: fc.constant(tangent ? 'circle' as const : 'moved circle' as const), x: fc.integer({ min: 1, max: 5 }), y: fc.integer({ min: 1, max: 5 }), w: tangent ? fc.constantFrom(5, 10, 15) : fc.constantFrom(8, 11), h: fc.constant(0), ccw }),
);
type Part = { kind: 'rect' | 'circle' | 'moved circle'; x: number; y: number; w: number; h: number; ccw: boolean };
function partD(p: Part): string {
  const s = 10;
  if (p.kind === 'rect') {
    const [x0, y0, x1, y1] = [p.x * s, p.y * s, (p.x + p.w) * s, (p.y + p.h) * s];
    return p.ccw ? `M${x0} ${y0}V${y1}H${x1}V${y0}Z` : `M${x0} ${y0}H${x1}V${y1}H${x0}Z`;
  }
  const moved = p.kind === 'moved circle';
  const [cx, cy, r] = [p.x * s + (moved ? 3 : 0), p.y * s + (moved ? 4 : 0), p.w];
  const f = p.ccw ? 0 : 1;
  return `M${cx + r} ${cy}A${r} ${r} 0 0 ${f} ${cx} ${cy + (f ? r : -r)}A${r} ${r} 0 0 ${f} ${cx - r} ${cy}A${r} ${r} 0 0 ${f} ${cx} ${cy - (f ? r : -r)}A${r} ${r} 0 0 ${f} ${cx + r} ${cy}Z`;
}

test('property: random overlapping rectangles and circles (nonzero), none tangent: the same paint and no contour crossing', () => {
  fc.assert(
    fc.property(fc.array(part(false, fc.constant(false)), { minLength: 2, maxLength: 5 }), (parts: Part[]) => {
      const d = parts.map(partD).join('');
      const s = shapeFromPathData(d, 'nonzero');
      const u = uniteOverlaps(s);
      expect(u.crossings, d).toEqual([]);
      if (u.united) expectSamePaint(s, 'nonzero', u.shape, d);
      else expect(u.shape).toBe(s);
    }),
    { numRuns: 30 },
  );
});

// Under 'evenodd', shared edges with crossings can defeat paper.js's exclusive or as well as its
// crossing resolution; the input then stays as it was and its crossings are reported.
test.each([
  ['nonzero', true], ['evenodd', true], ['evenodd', false],
] as const)('property: random rectangles and circles (%s, tangent circles %s): the same paint, and what still crosses is reported', (rule, tangent) => {
  fc.assert(
    fc.property(fc.array(part(tangent, fc.boolean()), { minLength: 2, maxLength: 5 }), (parts: Part[]) => {
      const d = parts.map(partD).join('');
      const s = shapeFromPathData(d, rule);
      const u = uniteOverlaps(s);
      if (u.united) {
        expectSamePaint(s, rule, u.shape, d);
        expect(u.crossings).toEqual(closedCrossings(u.shape.contours));
      } else {
        expect(u.shape).toBe(s);
        expect(u.crossings).toEqual(closedCrossings(s.contours));
      }
    }),
    { numRuns: 25 },
  );
});
