// blend() sees what the renderer paints: every subpath of a filled outline is closed, the
// implicit closing line a real span. Material Design Icons write many shapes without `Z`
// (mdi square is `M3,3V21H21V3`, @mdi/svg 7.4.47).
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { analyzeBlend } from '../../src/analyze/analyze-blend.js';
import { blend } from '../../src/blend/blend.js';
import { splineToCubics } from '../../src/bspline/spline-to-cubics.js';
import { signedArea } from '../../src/shape/signed-area.js';
import { decodeDocument } from '../../src/format/decode.js';
import { pathAt } from '../../src/player/path-at.js';
import { parsePath } from '../../src/svg/parse-path.js';

const require = createRequire(import.meta.url);
const mdi = (name: string) => {
  const text = readFileSync(require.resolve(`@mdi/svg/svg/${name}.svg`), 'utf8');
  return /<path d="([^"]+)"/.exec(text)![1];
};

describe('filled outlines are closed as they are painted', () => {
  test('mdi square (no Z) → mdi circle: one pair, no vanishing, clean frames, area never collapses', () => {
    const square = mdi('square');
    expect(square).toBe('M3,3V21H21V3');
    const doc = blend(square, mdi('circle'));
    expect(doc.contours).toHaveLength(1);
    const [c] = doc.contours;
    expect(c.closed).toBe(true);
    expect(c.source).toEqual({ from: 0, to: 0 });
    // t = 0 is the painted square: area 18 × 18.
    expect(Math.abs(signedArea(splineToCubics(c.from, true)))).toBeCloseTo(324, 6);
    const q = analyzeBlend(doc);
    expect(q.endsClean).toBe(true);
    expect(q.clean).toBe(true);
    expect(Number.isFinite(q.minAreaRatio)).toBe(true);
    expect(q.minAreaRatio).toBeGreaterThan(0.5);
  });

  test('a subpath without Z blends exactly as the same subpath with Z', () => {
    const arbPolygon = fc.array(fc.tuple(fc.integer({ min: 0, max: 40 }), fc.integer({ min: 0, max: 40 })), { minLength: 3, maxLength: 6 })
      .map((ps) => `M${ps.map(([x, y]) => `${x} ${y}`).join('L')}`);
    fc.assert(
      fc.property(arbPolygon, arbPolygon, (a, b) => {
        const withZ = JSON.stringify(blend(`${a}Z`, `${b}Z`, { guard: false }));
        expect(JSON.stringify(blend(a, b, { guard: false }))).toBe(withZ);
      }),
      { numRuns: 25 },
    );
  });

  test('nested open subpaths nest as the closed ones do (outline and hole)', () => {
    // (As fills: two square rings are bands, which the guard may blend by their centre lines.)
    const doc = blend('M0 0H10V10H0M2 2V8H8V2', 'M0 0H20V20H0ZM5 5V15H15V5Z', { centreLines: false });
    // (The guard may lay the ink both rings paint still under them: those contours are its own.)
    const own = doc.contours.filter((c) => c.ink !== 'shared');
    expect(own.map((c) => [c.closed, c.depth])).toEqual([[true, 0], [true, 1]]);
    expect(own.every((c) => c.source.from !== null && c.source.to !== null)).toBe(true);
  });

  test('paint "stroke" keeps centre lines open and records the paint', () => {
    const doc = blend('M0 0L10 0L10 10', 'M0 0Q10 0 10 10', { paint: 'stroke' });
    expect(doc.contours[0].closed).toBe(false);
    expect(doc.options.paint).toBe('stroke');
    expect(blend('M0 0L10 0L10 10', 'M0 0Q10 0 10 10').options.paint).toBeUndefined();
  });

  test('an unknown paint is a RangeError naming the option', () => {
    expect(() => blend('M0 0H1V1Z', 'M0 0H1V1Z', { paint: 'outline' as never })).toThrow(/option "paint" must be "fill" or "stroke"/);
  });
});

describe('the stroke a stroked blend records', () => {
  test('paint "stroke" writes doc.stroke (defaults: width 1, round caps and joins; one width or one per end), checked by the decoder and the schema', () => {
    const d0 = blend('M0 0L10 0', 'M0 0L0 10', { paint: 'stroke' });
    expect(d0.stroke).toEqual({ width: [1, 1], cap: 'round', join: 'round' });
    const d1 = blend('M0 0L10 0', 'M0 0L0 10', { paint: 'stroke', stroke: { width: [2, 1.5], cap: 'butt', join: 'miter' } });
    expect(d1.stroke).toEqual({ width: [2, 1.5], cap: 'butt', join: 'miter' });
    expect(decodeDocument(JSON.stringify(d1))).toEqual(d1);
    expect(blend('M0 0H1V1Z', 'M0 0H2V2Z').stroke).toBeUndefined();
    for (const [bad, path] of [[{ width: [1] }, /\$\.stroke\.width/], [{ width: [1, -1] }, /\$\.stroke\.width\[1\]/], [{ width: [1, 1], cap: 'flat', join: 'round' }, /\$\.stroke\.cap/]] as const) {
      expect(() => decodeDocument(JSON.stringify({ ...d1, stroke: { cap: 'round', join: 'round', ...bad } }))).toThrow(path);
    }
  });

  test('bad stroke options are RangeErrors naming the field; a stroke without paint "stroke" too', () => {
    expect(() => blend('M0 0L1 0', 'M0 0L1 1', { paint: 'stroke', stroke: { width: -1 } })).toThrow(/stroke\.width/);
    expect(() => blend('M0 0L1 0', 'M0 0L1 1', { paint: 'stroke', stroke: { cap: 'flat' as never } })).toThrow(/stroke\.cap/);
    expect(() => blend('M0 0H1V1Z', 'M0 0H1V1Z', { stroke: { width: 2 } })).toThrow(/option "stroke" needs paint "stroke"/);
  });

  test('a part with no partner vanishes within the vanish span and appears within it at the end; the ends stay exact', () => {
    // Two bars → one: the second bar vanishes (mdi pause → a single bar).
    const two = 'M6 5H10V19H6ZM14 5H18V19H14Z', one = 'M6 5H10V19H6Z';
    const doc = blend(two, one);
    expect(doc.options.vanishSpan).toBe(0.3);
    const gone = doc.contours.find((c) => c.source.to === null)!;
    expect(gone.time).toEqual([0, 0.3]);
    expect(doc.contours.filter((c) => c.time)).toHaveLength(1);
    const back = blend(one, two, { vanishSpan: 0.6 });
    expect(back.contours.find((c) => c.source.from === null)!.time).toEqual([0.4, 1]);
    expect(back.options.vanishSpan).toBe(0.6);
    // The whole blend: no windows, nothing recorded (the format's default).
    const whole = blend(two, one, { vanishSpan: 1 });
    expect(whole.contours.every((c) => c.time === undefined)).toBe(true);
    expect(whole.options.vanishSpan).toBeUndefined();
    // Whatever the span, t = 0 and t = 1 are the inputs; the vanished bar is gone after 0.3.
    for (const d of [doc, whole]) {
      expect(parsePath(pathAt(d, 0))).toHaveLength(2);
      expect(parsePath(pathAt(d, 1))).toHaveLength(1);
    }
    expect(parsePath(pathAt(doc, 0.35))).toHaveLength(1);
    expect(parsePath(pathAt(whole, 0.35))).toHaveLength(2);
    expect(decodeDocument(JSON.stringify(doc)).contours).toHaveLength(2);
  });

  test('a bad vanish span is a RangeError naming the option', () => {
    for (const v of [0, -0.1, 1.5, Number.NaN, '0.5']) expect(() => blend('M0 0H1V1H0Z', 'M0 0H2V2H0Z', { vanishSpan: v as number })).toThrow(/option "vanishSpan" must be a number in \(0, 1\]/);
  });
});
