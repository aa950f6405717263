// drawAt's frames, number for number, against the drawing code as it was before its per-frame
// work was cut (kept below as the oracle): the same calls with the same doubles (Object.is, so
// −0 and NaN count too) on real blends, the format fixtures and random times and windows.
import { readFileSync, readdirSync } from 'node:fs';
import { resolve } from 'node:path';
import fc from 'fast-check';
import { beforeAll, describe, expect, test } from 'vitest';
import { blend } from '../../src/blend/blend.js';
import type { BlendDocumentV1 } from '../../src/format/types.js';
import { drawAt, type PathSink } from '../../src/player/index.js';
import { intrinsic } from '../../src/player/intrinsic.js';
import type { VertexPathOptions } from '../../src/player/vertex-path.js';
import { courier, glyph, tinos } from '../helpers/fixtures.js';
import { recorder } from '../helpers/player-doubles.js';

// ---- The oracle: src/player/draw-at.ts and emit-spline.ts at 04d2ebd, unchanged in arithmetic.

function oracleDrawAt(sink: PathSink, doc: BlendDocumentV1, t: number, o: VertexPathOptions = {}): void {
  doc.contours.forEach((c, i) => {
    const fn = (o.path ?? c.path) == 'intrinsic' && (o.intrinsic ?? fail(i));
    const w = c.time || [0, 1];
    let u = (t - w[0]) / (w[1] - w[0]);
    u = u > 0 ? (u < 1 ? u : 1) : 0;
    if (c.source?.[(['from', 'to'] as const)[u]] !== null) {
      const k = new Float64Array(c.from.knots.length);
      const p = new Float64Array(c.from.points.length);
      lerp(k, c.from.knots, c.to.knots, u);
      (fn && u % 1 ? fn : lerp)(p, c.from.points, c.to.points, u, c.closed);
      oracleEmit(sink, k, p, c.closed);
    }
  });
}

function fail(i: number): never {
  throw new Error(`contour ${i} needs intrinsic`);
}

function lerp(out: Float64Array, a: readonly number[], b: readonly number[], t: number): void {
  for (let i = 0; i < out.length; i++) out[i] = (1 - t) * a[i] + t * b[i];
}

function oracleEmit(sink: PathSink, k: Float64Array, p: Float64Array, closed: boolean): void {
  const n = p.length / 2;
  const q = new Float64Array(6);
  const bezier = (j: number, o: number, at: number) => {
    const u1 = k[j - 1], u2 = k[j], u3 = k[j + 1], u4 = k[j + 2], u5 = k[j + 3];
    const d1 = p[o + 2], d2 = p[o + 4], d3 = p[o + 6];
    const w = u4 - u1;
    const q2 = ((u4 - u3) * d1 + (u3 - u1) * d2) / w;
    q[at] = ((u4 - u2) * d1 + (u2 - u1) * d2) / w;
    q[at + 2] = q2;
    q[at + 4] = ((u4 - u3) * q2 + ((u3 - u2) * ((u5 - u3) * d2 + (u3 - u2) * d3)) / (u5 - u2)) / (u4 - u2);
  };
  let first = true;
  for (let j = 3; j < n; j++) {
    if (!(k[j + 1] > k[j])) continue;
    const o = 2 * (j - 3);
    if (first) sink.moveTo(p[o], p[o + 1]);
    bezier(j, o, 0);
    bezier(j, o + 1, 1);
    sink.bezierCurveTo(q[0], q[1], q[2], q[3], q[4], q[5]);
    first = false;
  }
  if (closed) sink.closePath();
}

// ---- Comparing.

/** Asserts drawAt and the oracle make the same calls with the same doubles at t. */
function same(doc: BlendDocumentV1, t: number, o: VertexPathOptions | undefined, label: string): void {
  const got = recorder(), want = recorder();
  drawAt(got, doc, t, o);
  oracleDrawAt(want, doc, t, o);
  expect(got.calls.length, `${label} t=${t}: calls`).toBe(want.calls.length);
  got.calls.forEach((c, i) => {
    const w = want.calls[i];
    if (c.length !== w.length || c.some((x, j) => !Object.is(x, w[j]))) expect(c, `${label} t=${t}: call ${i}`).toEqual(w);
  });
}

const TIMES = [...Array.from({ length: 33 }, (_, k) => k / 32), 0.1, 1 / 3, 0.7, 0.3, Math.PI / 4, 1e-9, 1 - 1e-12, -0, -0.5, 1.5, Number.NaN, Infinity];

const dir = resolve(import.meta.dirname, '../fixtures/format/v1');
const goldens: Array<[string, BlendDocumentV1]> = readdirSync(dir)
  .filter((f) => f.endsWith('.json') && f !== 'cases.json')
  .map((f) => [f, JSON.parse(readFileSync(resolve(dir, f), 'utf8'))]);

// Glyph pairs with contours that appear and vanish (time windows, null sources) and intrinsic ones.
let glyphs: Array<[string, BlendDocumentV1]> = [];
beforeAll(() => {
  glyphs = [
    ...['AB', 'GH', 'ab', 'eo', 'gs', 'YZ'].map(([a, b]) => [`tinos ${a}→${b}`, blend(glyph(tinos, a), glyph(tinos, b))] as [string, BlendDocumentV1]),
    ...'Bgk8'.split('').map((ch) => [`courier→tinos ${ch}`, blend(glyph(courier, ch), glyph(tinos, ch))] as [string, BlendDocumentV1]),
  ];
  // The fixtures must hold what the cuts touch: a contour with a time window, one with a null end.
  expect(glyphs.some(([, d]) => d.contours.some((c) => c.time))).toBe(true);
  expect(glyphs.some(([, d]) => d.contours.some((c) => c.source?.from === null || c.source?.to === null))).toBe(true);
  expect(glyphs.some(([, d]) => d.contours.some((c) => c.path === 'intrinsic'))).toBe(true);
});

describe('drawAt draws the numbers it drew before its per-frame cuts', () => {
  test('drawAt per-frame cuts (no array per contour, knots read once per span): glyph blends, every t, both vertex paths', () => {
    for (const [name, doc] of glyphs) {
      for (const t of TIMES) same(doc, t, { intrinsic }, name);
      for (const t of TIMES.filter((_, k) => k % 3 === 0)) {
        same(doc, t, { path: 'linear' }, `${name} linear`);
        same(doc, t, { path: 'intrinsic', intrinsic }, `${name} intrinsic`);
      }
    }
  });

  test('drawAt per-frame cuts: the format fixtures (fill, stroke, open contours, vanishing parts), after a JSON round trip', () => {
    for (const [name, doc] of goldens) {
      const copy = JSON.parse(JSON.stringify(doc)) as BlendDocumentV1;
      for (const t of TIMES) same(copy, t, { intrinsic }, name);
    }
  });

  test('drawAt per-frame cuts: random times and random contour windows (property)', () => {
    const window = fc.tuple(fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: 0, max: 1, noNaN: true })).filter(([a, b]) => b - a > 1e-3);
    fc.assert(
      fc.property(fc.integer({ min: 0, max: glyphs.length - 1 }), fc.array(fc.option(window, { nil: undefined }), { minLength: 8, maxLength: 8 }), fc.double({ min: -0.25, max: 1.25, noNaN: false }), (g, windows, t) => {
        const [name, base] = glyphs[g];
        // A new document object each run: the player caches its buffers per document.
        const doc = { ...base, contours: base.contours.map((c, k) => ({ ...c, time: windows[k % 8] ?? c.time })) } as BlendDocumentV1;
        same(doc, t, { intrinsic }, name);
      }),
      { numRuns: 150 },
    );
  });

  test("drawAt per-frame cuts: in between the ends a contour's `source` is not read (a fractional index made a string every frame)", () => {
    const [, base] = goldens.find(([n]) => n === 'glyph-B-to-D.json')!;
    const keys: PropertyKey[] = [];
    const doc = {
      ...base,
      // No time windows: at t = 0.5 every contour is in between its ends.
      contours: base.contours.map((c) => ({ ...c, time: undefined, source: new Proxy({ ...c.source }, { get: (s, key) => (keys.push(key), Reflect.get(s, key)) }) })),
    } as BlendDocumentV1;
    drawAt(recorder(), doc, 0); // checks the document (which reads its sources) and prepares it
    keys.length = 0;
    drawAt(recorder(), doc, 0.5);
    expect(keys).toEqual([]);
    // At the ends the collapsed side is still looked up (and not drawn).
    drawAt(recorder(), doc, 1);
    expect(keys.every((k) => k === 'to')).toBe(true);
    expect(keys.length).toBe(doc.contours.length);
  });
});
