// The player's frames against the core's independent evaluation, exact ends, the drawing seam.
import { readFileSync, readdirSync } from 'node:fs';
import { resolve } from 'node:path';
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { blend } from '../../src/blend/blend.js';
import { frameContours, localTime } from '../../src/frame/frame-contours.js';
import type { BlendDocumentV1 } from '../../src/format/types.js';
import { drawAt, pathAt, FormatError } from '../../src/player/index.js';
import { decodeDrawable } from '../../src/player/decode.js';
import { parsePath } from '../../src/svg/parse-path.js';
import { courier, glyph, tinos } from '../helpers/fixtures.js';

const dir = resolve(import.meta.dirname, '../fixtures/format/v1');
const goldens: Array<[string, BlendDocumentV1]> = readdirSync(dir)
  .filter((f) => f.endsWith('.json') && f !== 'cases.json')
  .map((f) => [f, JSON.parse(readFileSync(resolve(dir, f), 'utf8'))]);
const linearGoldens = goldens.filter(([, d]) => d.contours.every((c) => c.path === 'linear'));

/** Records every call made on a sink. */
function recorder() {
  const calls: Array<[string, ...number[]]> = [];
  return {
    calls,
    moveTo: (x: number, y: number) => calls.push(['M', x, y]),
    bezierCurveTo: (a: number, b: number, c: number, d: number, x: number, y: number) => calls.push(['C', a, b, c, d, x, y]),
    closePath: () => calls.push(['Z']),
  };
}

describe('pathAt / drawAt', () => {
  test('every frame equals the core evaluation (independent Bézier extraction) to rounding', () => {
    for (const [name, doc] of linearGoldens) {
      for (const t of [0, 0.1, 0.37, 0.5, 0.9, 1]) {
        // Contours drawn from the path data, split at each M. A contour that appears or vanishes
        // is drawn in between, and not at its collapsed end (the input has nothing there).
        const got = pathAt(doc, t).split('M').slice(1).map((s) => s.replace(/Z$/, '').split(/[ C]+/).filter(Boolean).map(Number));
        // With its own time (a vanishing part is gone, u = 1, once t passes its window).
        const want = frameContours(doc, t).filter((_, k) => {
          const u = localTime(doc.contours[k], t);
          return u % 1 || doc.contours[k].source[u ? 'to' : 'from'] !== null;
        });
        expect(got.length, name).toBe(want.length);
        const q = 10 ** -doc.options.precision;
        got.forEach((c, k) => {
          expect(c.length, `${name} t=${t} contour ${k}`).toBe(want[k].points.length);
          c.forEach((x, i) => expect(Math.abs(x - want[k].points[i]), `${name} t=${t}`).toBeLessThanOrEqual(q));
        });
      }
    }
  });

  test('t = 0 and t = 1 draw the stored ends exactly (full precision through the sink)', () => {
    const [, doc] = goldens.find(([n]) => n === 'glyph-o.json')!;
    for (const t of [0, 1]) {
      const r = recorder();
      drawAt(r, doc, t);
      const want = frameContours(doc, t);
      const flat = r.calls.filter((c) => c[0] !== 'Z').flatMap((c) => c.slice(1) as number[]);
      const wantFlat = want.flatMap((c) => c.points);
      expect(flat.length).toBe(wantFlat.length);
      flat.forEach((x, i) => expect(Math.abs(x - wantFlat[i])).toBeLessThan(1e-9));
    }
  });

  test('the sink gets one moveTo, one bezierCurveTo per span of positive width, and closePath per closed contour', () => {
    const [, doc] = goldens.find(([n]) => n === 'glyph-B-to-D.json')!;
    // t = 0.2: the vanishing hole (time [0, 0.3]) is still drawn, at its own u = 2/3.
    expect(doc.contours.some((c) => c.time && localTime(c, 0.2) > 0 && localTime(c, 0.2) < 1)).toBe(true);
    const r = recorder();
    drawAt(r, doc, 0.2);
    const moves = r.calls.filter((c) => c[0] === 'M').length;
    const closes = r.calls.filter((c) => c[0] === 'Z').length;
    expect(moves).toBe(doc.contours.length);
    expect(closes).toBe(doc.contours.filter((c) => c.closed).length);
    const spans = doc.contours.reduce((s, c) => {
      const u = localTime(c, 0.2);
      const k = c.from.knots.map((x, i) => (1 - u) * x + u * c.to.knots[i]);
      let n = 0;
      for (let j = 3; j < k.length - 4; j++) if (k[j + 1] > k[j]) n++;
      return s + n;
    }, 0);
    expect(r.calls.filter((c) => c[0] === 'C').length).toBe(spans);
  });

  test('t is clamped and NaN counts as 0; output never holds NaN (random t, JSON round trip)', () => {
    const [, doc] = goldens.find(([n]) => n === 'glyph-B-to-D.json')!;
    const copy = JSON.parse(JSON.stringify(doc));
    expect(pathAt(copy, -3)).toBe(pathAt(doc, 0));
    expect(pathAt(copy, 7)).toBe(pathAt(doc, 1));
    expect(pathAt(copy, Number.NaN)).toBe(pathAt(doc, 0));
    fc.assert(fc.property(fc.double({ noNaN: false }), (t) => {
      expect(pathAt(copy, t)).not.toMatch(/NaN|Infinity/);
    }), { numRuns: 200 });
  });

  test('each contour moves within its time window, as the core draws it (random windows)', () => {
    const [, base] = goldens.find(([n]) => n === 'glyph-B-to-D.json')!;
    const window = fc.tuple(fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: 0, max: 1, noNaN: true })).filter(([a, b]) => b - a > 1e-3);
    fc.assert(fc.property(fc.array(fc.option(window, { nil: undefined }), { minLength: base.contours.length, maxLength: base.contours.length }), fc.double({ min: -0.5, max: 1.5, noNaN: true }), (windows, t) => {
      const doc = { ...base, contours: base.contours.map((c, k) => (windows[k] ? { ...c, time: windows[k] } : { ...c, time: undefined })) } as BlendDocumentV1;
      const got = pathAt(doc, t).split('M').slice(1);
      const want = frameContours(doc, t).filter((_, k) => {
        const u = localTime(doc.contours[k], t);
        return u % 1 || doc.contours[k].source[u ? 'to' : 'from'] !== null;
      });
      expect(got).toHaveLength(want.length);
      const q = 10 ** -doc.options.precision;
      got.forEach((s, k) => {
        const xs = s.replace(/Z$/, '').split(/[ C]+/).filter(Boolean).map(Number);
        xs.forEach((x, i) => expect(Math.abs(x - want[k].points[i])).toBeLessThanOrEqual(q));
      });
      // Before its window a contour is its start, after it its end, exactly.
      for (const c of doc.contours) {
        if (!c.time) continue;
        if (t <= c.time[0]) expect(localTime(c, t)).toBe(0);
        if (t >= c.time[1]) expect(localTime(c, t)).toBe(1);
        expect(localTime(c, (c.time[0] + c.time[1]) / 2)).toBeCloseTo(0.5, 12);
      }
    }), { numRuns: 100 });
  });

  test('a malformed time window never throws in a frame and never draws NaN', () => {
    const [, base] = goldens.find(([n]) => n === 'glyph-B-to-D.json')!;
    for (const time of [5, 'ab', [0.5, 0.5], [1, 0], null, {}, [0.2], [Number.NaN, 1]]) {
      const doc = { ...base, contours: base.contours.map((c) => ({ ...c, time })) } as unknown as BlendDocumentV1;
      for (const t of [0, 0.3, 0.5, 1]) expect(pathAt(doc, t), JSON.stringify(time)).not.toMatch(/NaN|Infinity/);
    }
  });

  test('a fresh blend of real glyphs draws the inputs at the ends', () => {
    const from = glyph(courier, 'R');
    const to = glyph(tinos, 'R');
    const doc = blend(from, to);
    const a = parsePath(pathAt(doc, 0));
    expect(a.length).toBe(parsePath(from).length);
    const b = parsePath(pathAt(doc, 1));
    expect(b.length).toBe(parsePath(to).length);
  });

  test('a document that cannot be drawn is a FormatError on first use, never a crash in a frame', () => {
    const [, doc] = goldens.find(([n]) => n === 'glyph-o.json')!;
    const bad = JSON.parse(JSON.stringify(doc));
    bad.contours[1].to.knots[6] = -1;
    expect(() => pathAt(bad, 0.5)).toThrow(FormatError);
    expect(() => decodeDrawable(JSON.stringify(bad))).toThrow(/contours\[1\]\.to\.knots\[6\]/);
    expect(() => decodeDrawable('{')).toThrow(FormatError);
    expect(decodeDrawable(JSON.stringify(doc))).toEqual(doc);
  });
});
