// The player's frames against the core's independent evaluation, exact ends, the drawing seam.
import { readFileSync, readdirSync } from 'node:fs';
import { resolve } from 'node:path';
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { blend } from '../../src/blend/blend.js';
import { frameContours } from '../../src/frame/frame-contours.js';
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
        const want = frameContours(doc, t).filter((_, k) => t % 1 || doc.contours[k].source[t ? 'to' : 'from'] !== null);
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
    const r = recorder();
    drawAt(r, doc, 0.5);
    const moves = r.calls.filter((c) => c[0] === 'M').length;
    const closes = r.calls.filter((c) => c[0] === 'Z').length;
    expect(moves).toBe(doc.contours.length);
    expect(closes).toBe(doc.contours.filter((c) => c.closed).length);
    const spans = doc.contours.reduce((s, c) => {
      const k = c.from.knots.map((x, i) => 0.5 * x + 0.5 * c.to.knots[i]);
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
