// The byte writer (src/player/path-at-fast.ts) against pathAt's string writer, the
// oracle: the same text for every document and t, on real blends and on numbers chosen where
// String() is hardest to imitate (signed zero, exponent notation, the integer limits).
import { readFileSync, readdirSync } from 'node:fs';
import { createRequire } from 'node:module';
import { resolve } from 'node:path';
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { blend } from '../../src/blend/blend.js';
import type { BlendDocumentV1, ContourPairV1 } from '../../src/format/types.js';
import { pathAt } from '../../src/player/index.js';
import { intrinsic } from '../../src/player/intrinsic.js';
import { pathAtFast } from '../../src/player/path-at-fast.js';
import { prepare } from '../../src/player/prepare.js';
import type { VertexPathOptions } from '../../src/player/vertex-path.js';
import { courier, glyph, tinos } from '../helpers/fixtures.js';

/** The oracle: the player's own pathAt (string concatenation of Math.round(x·f)/f). */
const oracle = pathAt;

/** An icon of @mdi/svg (a devDependency) as its joined path data. */
const mdi = (name: string) => [...readFileSync(createRequire(import.meta.url).resolve(`@mdi/svg/svg/${name}.svg`), 'utf8').matchAll(/ d="([^"]+)"/g)].map((m) => m[1]).join(' ');

/** t = 0 and 1, 64 steps between, and times that are no short binary fraction. */
const TIMES = [...Array.from({ length: 65 }, (_, k) => k / 64), 0.1, 1 / 3, 0.7071, Math.PI / 4, 0.999999, 1e-9, -0.5, 1.5, Number.NaN];

/** Asserts the byte writer and the oracle agree on `doc` at every t in `times`; returns the frames compared. */
function agree(doc: BlendDocumentV1, times: readonly number[], o?: VertexPathOptions, label = ''): number {
  for (const t of times) {
    const want = oracle(doc, t, o);
    expect(pathAtFast(doc, t, o), `${label} t=${t}`).toBe(want);
  }
  return times.length;
}

describe('pathAtFast writes exactly what pathAt writes', () => {
  test('glyph blends, Courier Prime → Tinos, at 75 t each', () => {
    for (const ch of 'ABgkoQRSWz28') agree(blend(glyph(courier, ch), glyph(tinos, ch)), TIMES, undefined, ch);
  });

  test('mdi icon blends (24-unit icons: 5 decimals), linear and along the intrinsic path', () => {
    for (const [a, b] of [['heart', 'star'], ['lock', 'lock-open'], ['play', 'pause'], ['bell', 'bell-off'], ['weather-sunny', 'weather-night']]) {
      const doc = blend(mdi(a), mdi(b));
      expect(doc.options.precision).toBeGreaterThan(3);
      agree(doc, TIMES, { intrinsic }, `${a}→${b}`);
      agree(doc, TIMES.filter((_, k) => k % 4 === 0), { path: 'intrinsic', intrinsic }, `${a}→${b} intrinsic`);
    }
  });

  test('the format fixtures (fill, stroke, open contours, parts that vanish), after a JSON round trip', () => {
    const dir = resolve(import.meta.dirname, '../fixtures/format/v1');
    for (const f of readdirSync(dir).filter((f) => f.endsWith('.json') && f !== 'cases.json')) {
      const doc = JSON.parse(readFileSync(resolve(dir, f), 'utf8')) as BlendDocumentV1;
      agree(doc, TIMES, { intrinsic }, f);
    }
  });

  test('a frame far longer than the buffer so far comes out whole (the buffer grows)', () => {
    // 10 000 contours of 15-decimal numbers (written by String()): about half a megabyte.
    const doc = documentOf(Array.from({ length: 20_000 }, (_, k) => (k * 7919.123456789) % 1000), 15);
    const want = oracle(doc, 0);
    expect(want.length).toBeGreaterThan(400_000);
    expect(pathAtFast(doc, 0)).toBe(want);
    expect(pathAtFast(doc, 0)).toBe(want);
  });
});

// Each number x of `xs` becomes the first point of a contour of its own, its other three
// points 0, on the knots 0 0 0 0 1 1 1 1 (one Bézier segment whose points are the control
// points): at t = 0 the frame's moveTo gets x itself (1·x + 0·0), so each x is written as
// Math.round(x·f)/f.
function documentOf(xs: readonly number[], precision: number): BlendDocumentV1 {
  const contours: ContourPairV1[] = [];
  for (let k = 0; k < xs.length; k += 2) {
    const end = () => ({ knots: [0, 0, 0, 0, 1, 1, 1, 1], points: [xs[k], xs[k + 1] ?? 0, 0, 0, 0, 0, 0, 0] });
    contours.push({ closed: true, depth: 0, path: 'linear', from: end(), to: end(), source: { from: 0, to: 0 }, work: 0 } as unknown as ContourPairV1);
  }
  return { format: 'shapeblend', version: 1, options: { precision }, fillRule: 'nonzero', contours } as unknown as BlendDocumentV1;
}

/**
 * The same numbers where a document cannot hold them (|x| > 1e15, NaN, ±∞: a frame never does,
 * but the writer must not crash on them): the document is checked with zeros, then its first
 * points are set, which the player's cache (prepare) does not see again.
 */
function uncheckedDocumentOf(xs: readonly number[], precision: number): BlendDocumentV1 {
  const doc = documentOf(xs.map(() => 0), precision);
  prepare(doc);
  doc.contours.forEach((c, j) => {
    c.from.points[0] = xs[2 * j];
    c.from.points[1] = xs[2 * j + 1] ?? 0;
  });
  return doc;
}

/** Where Math.round(x·f)/f and String() meet their edge cases, at d decimals. */
const edgeNumber = (d: number): fc.Arbitrary<number> => {
  const f = 10 ** d;
  return fc.oneof(
    // Signed zero, and values that round to −0 or to ±(one unit in the last place).
    { weight: 2, arbitrary: fc.constantFrom(0, -0, -0.4 / f, 0.4 / f, -0.5 / f, 0.5 / f, -0.6 / f, 1 / f, -1 / f, 1.5 / f, -1.5 / f, 2.5 / f, -2.5 / f) },
    // Exact grid values k/f (n = k): integers, trailing zeros, leading zeros after the point.
    { weight: 4, arbitrary: fc.integer({ min: -(2 ** 40), max: 2 ** 40 }).map((k) => k / f) },
    { weight: 2, arbitrary: fc.tuple(fc.integer({ min: -9999, max: 9999 }), fc.integer({ min: 0, max: 18 })).map(([k, e]) => k * 10 ** e) },
    { weight: 2, arbitrary: fc.tuple(fc.integer({ min: -9999, max: 9999 }), fc.integer({ min: 0, max: 18 })).map(([k, e]) => k / 10 ** e) },
    // Halfway points between grid values (Math.round's ties go toward +∞).
    { weight: 2, arbitrary: fc.integer({ min: -(10 ** 6), max: 10 ** 6 }).map((k) => (k + 0.5) / f) },
    // Around 10⁻⁶, where String() switches to exponent notation ("1e-7"), and tiny values.
    { weight: 2, arbitrary: fc.tuple(fc.constantFrom(1e-6, -1e-6, 1e-7, 9.99e-7, 1.0001e-6, 5e-7, -5e-7, 1e-300, 5e-324), fc.constantFrom(1, 1 - 1e-12, 1 + 1e-12, 10, 0.1)).map(([a, b]) => a * b) },
    // Around 2³¹ and 1e15 in units of 10⁻ᵈ (the writer's integer limits), and huge values
    // (≥ 1e21 String() writes in exponent notation).
    { weight: 2, arbitrary: fc.tuple(fc.constantFrom(2 ** 31, 2 ** 32, 1e9, 1e10, 1e15, 2 ** 53, 1e16), fc.integer({ min: -3, max: 3 }), fc.boolean()).map(([a, k, neg]) => ((neg ? -1 : 1) * (a + k)) / f) },
    { weight: 1, arbitrary: fc.constantFrom(1e15, -1e15, 999999999999999.9, 1e21, -1e21, 1.5e21, 1e22, 1e300, Number.MAX_VALUE, -Number.MAX_VALUE, Number.MAX_SAFE_INTEGER) },
    { weight: 1, arbitrary: fc.constantFrom(Number.NaN, Infinity, -Infinity) },
    // Anything at all.
    { weight: 3, arbitrary: fc.double() },
    { weight: 3, arbitrary: fc.double({ min: -2000, max: 2000, noNaN: true }) },
  );
};

describe('pathAtFast on numbers (seeded property tests, test/setup-fast-check.ts)', () => {
  const digitsAndNumbers = fc.integer({ min: 0, max: 15 }).chain((d) => fc.tuple(fc.constant(d), fc.array(edgeNumber(d), { minLength: 1, maxLength: 40 })));

  test('any number a document can hold, at every precision 0…15', () => {
    fc.assert(
      fc.property(digitsAndNumbers, ([d, xs]) => {
        const doc = documentOf(xs.map((x) => (x * x <= 1e30 ? x : 0)), d);
        expect(pathAtFast(doc, 0)).toBe(oracle(doc, 0));
      }),
      { numRuns: 1500 },
    );
  });

  test('numbers no frame holds (beyond 1e15, exponent notation, NaN, ±∞) fall back to String()', () => {
    fc.assert(
      fc.property(digitsAndNumbers, ([d, xs]) => {
        const doc = uncheckedDocumentOf(xs, d);
        expect(pathAtFast(doc, 0)).toBe(oracle(doc, 0));
      }),
      { numRuns: 1500 },
    );
    const doc = uncheckedDocumentOf([Number.NaN, Infinity, -Infinity, 1e21, 1e-7, -0], 9);
    expect(pathAtFast(doc, 0)).toBe('MNaN InfinityC0 0 0 0 0 0ZM-Infinity 1e+21C0 0 0 0 0 0ZM1e-7 0C0 0 0 0 0 0Z');
  });

  test('the edge cases themselves, each at every precision', () => {
    const xs = [0, -0, -0.0004, -0.0005, 0.0005, 1.0005, -1.0005, 2.5, -2.5, 0.1, 0.2 + 0.1, 1e-6, -1e-6, 1e-7, 9.99e-7, 123456.789, -98765.4321, 1e9, 2 ** 31, 1e14 + 0.5, 999999999999999, 1e15, -1e15];
    for (let d = 0; d <= 15; d++) {
      const doc = documentOf(xs, d);
      expect(pathAtFast(doc, 0), `precision ${d}`).toBe(oracle(doc, 0));
    }
    // −0.0004 and −0.0005 round to −0 at 3 decimals, written "0" as String(−0) is.
    expect(pathAtFast(documentOf([-0.0004, 0.0004, -0.0005, 1e-6, 0.0000015, 12.3400001, -7.25, 1e6 + 0.0006], 3), 0)).toBe('M0 0C0 0 0 0 0 0ZM0 0C0 0 0 0 0 0ZM0 12.34C0 0 0 0 0 0ZM-7.25 1000000.001C0 0 0 0 0 0Z');
  });

  test('random drawable documents: random knots (repeated, zero-width spans), points, precision and t', () => {
    const contour = fc.integer({ min: 4, max: 9 }).chain((n) =>
      fc.record({
        closed: fc.boolean(),
        steps: fc.array(fc.constantFrom(0, 0, 1, 0.5, 3.25, 1e-9), { minLength: n - 3, maxLength: n - 3 }).filter((s) => s.some((x) => x > 0)),
        from: fc.array(edgeNumber(3).filter((x) => Number.isFinite(x) && Math.abs(x) <= 1e6), { minLength: 2 * n, maxLength: 2 * n }),
        to: fc.array(fc.double({ min: -1e4, max: 1e4, noNaN: true }), { minLength: 2 * n, maxLength: 2 * n }),
        time: fc.option(fc.constantFrom([0, 0.3], [0.7, 1], [0.2, 0.6]), { nil: undefined }),
        source: fc.constantFrom({ from: 0, to: 0 }, { from: null, to: 0 }, { from: 0, to: null }),
      }),
    );
    fc.assert(
      fc.property(fc.array(contour, { minLength: 1, maxLength: 4 }), fc.integer({ min: 0, max: 15 }), fc.oneof(fc.constantFrom(0, 1, 0.5), fc.double({ min: -0.1, max: 1.1, noNaN: true })), (cs, d, t) => {
        const contours = cs.map((c) => {
          // Clamped start (k₀ … k₃ equal), non-decreasing after; the end need not be clamped.
          const knots = [0, 0, 0, 0];
          for (const s of c.steps) knots.push(knots[knots.length - 1] + s);
          knots.push(...Array(3).fill(knots[knots.length - 1]));
          return { closed: c.closed, depth: 0, path: 'linear', from: { knots, points: c.from }, to: { knots: knots.map((k) => k * 2), points: c.to }, source: c.source, work: 0, ...(c.time ? { time: c.time } : {}) };
        });
        const doc = { format: 'shapeblend', version: 1, options: { precision: d }, fillRule: 'nonzero', contours } as unknown as BlendDocumentV1;
        expect(pathAtFast(doc, t)).toBe(oracle(doc, t));
      }),
      { numRuns: 500 },
    );
  });
});
