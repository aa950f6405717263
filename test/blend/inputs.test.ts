// blend()'s inputs: any magnitude the document can hold works the same in a canonical frame;
// anything else, unknown options, malformed shapes and oversized inputs are typed errors that
// say where and what was expected. Each test is named after the bug it guards against.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { blend, blendWithPlan } from '../../src/blend/blend.js';
import { canonicalFrame, fromCanonical, pointsToCanonical } from '../../src/blend/canonical-frame.js';
import { frameContours } from '../../src/frame/frame-contours.js';
import { decodeDocument } from '../../src/format/decode.js';
import { pathAt } from '../../src/player/index.js';
import { BlendInputError } from '../../src/shape/blend-input-error.js';
import { courier, glyph, tinos } from '../helpers/fixtures.js';

const sq = (x: number, y: number, s: number) => `M${x} ${y}L${x + s} ${y}L${x + s} ${y + s}L${x} ${y + s}Z`;
const circle = (x: number, y: number, r: number) => `M${x + r} ${y}A${r} ${r} 0 1 1 ${x - r} ${y}A${r} ${r} 0 1 1 ${x + r} ${y}Z`;

/** The error blend() throws, which must be a BlendInputError. */
function inputError(f: () => unknown): BlendInputError {
  try {
    f();
  } catch (e) {
    expect(e).toBeInstanceOf(BlendInputError);
    expect(e).toBeInstanceOf(RangeError);
    return e as BlendInputError;
  }
  throw new Error('no error thrown');
}

/** Largest distance between the control points of two documents' frames at t, over their size. */
function frameGap(a: ReturnType<typeof blend>, b: ReturnType<typeof blend>, t: number, map: (v: number, i: number) => number = (v) => v): number {
  const fa = frameContours(a, t), fb = frameContours(b, t);
  expect(fa.length).toBe(fb.length);
  let gap = 0;
  fa.forEach((c, k) => {
    expect(c.points.length).toBe(fb[k].points.length);
    c.points.forEach((v, i) => (gap = Math.max(gap, Math.abs(map(v, i) - fb[k].points[i]))));
  });
  return gap;
}

describe('blend() works the same at any magnitude the document can hold', () => {
  // Shapes related by a power of two (and an exact move) have the same canonical frame, so their
  // documents are the same up to that map and the rounding of what is written.
  const scaled = (d: string, s: number, dx = 0) => d.replace(/-?\d+(\.\d+)?(e[-+]?\d+)?/g, (m) => String(Number(m) * s + dx));
  // A circle of four cubics (no arc flags for `scaled` to scale).
  const k = 200 * 0.5523;
  const A = sq(0, 0, 512), B = `M456 256C456 ${256 + k} ${256 + k} 456 256 456C${256 - k} 456 56 ${256 + k} 56 256C56 ${256 - k} ${256 - k} 56 256 56C${256 + k} 56 456 ${256 - k} 456 256Z`;
  const unit = () => blend(A, B);

  test('coordinates near 1e14 blend, decode and draw (was: internal error, knots bad-value)', () => {
    const s = 2 ** 37;
    const doc = blend(scaled(A, s), scaled(B, s));
    expect(decodeDocument(JSON.stringify(doc))).toEqual(doc);
    expect(pathAt(doc, 0.5)).toMatch(/^M\d/);
    // The unit-size document keeps 4 decimals: 1e-7 of its size.
    expect(frameGap(unit(), doc, 0.5, (v) => v * s) / (512 * s)).toBeLessThan(1e-6);
  });

  test('a shape 5e13 away from the origin blends as it does at the origin (was: 17 s and noise at 1e14)', () => {
    // Integer corners, exact at 5e13 too (an arc's cubics would be computed there with less precision).
    const diamond = (c: number) => `M${c} ${c - 4}L${c + 4} ${c}L${c} ${c + 4}L${c - 4} ${c}Z`;
    // Its ends are where the inputs are (coordinates near 5e13 are multiples of 1/128; the lines'
    // inner control points are computed there with that precision too), and its frames are clean,
    // judged in the canonical frame.
    const far = blend(sq(5e13 - 5, 5e13 - 5, 10), diamond(5e13));
    expect(decodeDocument(JSON.stringify(far))).toEqual(far);
    expect(far.quality?.clean).toBe(true);
    const box = (t: number) => {
      const p = frameContours(far, t).flatMap((c) => c.points).map((v) => v - 5e13);
      const xs = p.filter((_, i) => i % 2 === 0), ys = p.filter((_, i) => i % 2 === 1);
      return [Math.min(...xs), Math.min(...ys), Math.max(...xs), Math.max(...ys)];
    };
    box(0).forEach((v, i) => expect(Math.abs(v - [-5, -5, 5, 5][i])).toBeLessThan(0.05));
    box(1).forEach((v, i) => expect(Math.abs(v - [-4, -4, 4, 4][i])).toBeLessThan(0.05));
  });

  test('a shape 2e-9 in size keeps six significant digits (was: 1e-12 written as all zeros)', () => {
    const s = 2 ** -38;
    const doc = blend(scaled(A, s), scaled(B, s));
    expect(doc.options.precision).toBe(15);
    expect(frameGap(unit(), doc, 0.5, (v) => v * s) / (512 * s)).toBeLessThan(1e-5);
    expect(doc.contours[0].from.points.some((v) => v !== 0)).toBe(true);
  });

  test('scaling both inputs by a power of two scales the frames and nothing else (canonical frame)', () => {
    const [a, b] = [glyph(courier, 'a'), glyph(tinos, 'a')];
    const scaled = (d: string, s: number) => d.replace(/-?\d+(\.\d+)?(e-?\d+)?/g, (m) => String(Number(m) * s));
    const base = blend(a, b, { precision: 6 });
    for (const s of [2 ** -7, 2 ** 5, 2 ** 20]) {
      const doc = blend(scaled(a, s), scaled(b, s), { precision: Math.max(0, 6 - Math.round(Math.log10(s))) });
      expect(doc.contours.map((c) => c.source)).toEqual(base.contours.map((c) => c.source));
      expect(frameGap(base, doc, 0.37, (v) => v * s) / s).toBeLessThan(1e-4);
    }
  });

  test('coordinates of 1e155 are a typed error at once (was: a hang in cubic arc length)', () => {
    const e = inputError(() => blend(sq(0, 0, 1e155), circle(5e154, 5e154, 4e154)));
    expect(e.code).toBe('out-of-range');
    expect(e.path).toMatch(/^from\.contours\[0\]\.points\[\d+\]$/);
    expect(e.message).toMatch(/1e\+14/);
  });

  test('shapes below 1e-9 are a typed error that says to scale up (was: exit 0 with all zeros; 1e-300 an internal error)', () => {
    for (const s of [1e-12, 1e-300]) {
      const e = inputError(() => blend(sq(0, 0, s), circle(s / 2, s / 2, s / 3)));
      expect(e.code).toBe('too-small');
      expect(e.message).toMatch(/scale the input up/);
    }
  });

  test('control points that would reach beyond what a document holds are a typed error (was: a document the decoder refused)', () => {
    // S reflects its control point: 2 · 0.9e14 − (−0.9e14) is beyond 1e14, and the B-spline's beyond.
    const e = inputError(() => blend('M0 0C0 0 1 -9e13 1 9e13S2 -9e13 2 0Z', 'M0 0h10v10h-10z', { guard: false }));
    expect(e.code).toBe('out-of-range');
  });

  test('a sliver 1e-12 long beside ordinary parts keeps a proper knot domain (was: its knots all 0, a document the decoder refused)', () => {
    const doc = blend('M0 0L1e-12 0L0 0Z', 'M0 0h2v2h-2zM3 0h2v2h-2zM6 0h2v2h-2zM9 0h2v2h-2z', { bend: 0, kink: 0, travel: 0 });
    expect(decodeDocument(JSON.stringify(doc))).toEqual(doc);
    for (const c of doc.contours) expect(c.from.knots[3]).toBeLessThan(c.from.knots[c.from.knots.length - 4]);
  });

  test('the frame maps there and back (seeded property)', () => {
    fc.assert(fc.property(fc.array(fc.double({ min: -1e14, max: 1e14, noNaN: true }), { minLength: 8, maxLength: 8 }), (p) => {
      const contours = [{ closed: false, points: p }];
      let f;
      try {
        f = canonicalFrame(contours, contours);
      } catch (e) {
        // Only a shape too small for a document is refused.
        expect((e as BlendInputError).code).toBe('too-small');
        return;
      }
      const back = fromCanonical(pointsToCanonical(p, f), f);
      const extent = Math.max(Math.abs(p[0] - p[2]), Math.abs(p[4] - p[6]), Math.abs(p[1] - p[3]), Math.abs(p[5] - p[7]), 1e-300);
      back.forEach((v, i) => expect(Math.abs(v - p[i])).toBeLessThanOrEqual(1e-12 * Math.max(extent, Math.abs(p[i]))));
      // Scaling by a power of two alone is exact (short of subnormal numbers).
      if (f.offset[0] === 0 && f.offset[1] === 0 && p.every((v) => v === 0 || Math.abs(v) > 1e-290)) expect(back.map((v) => v + 0)).toEqual(p.map((v) => v + 0));
    }), { numRuns: 200 });
  });
});

describe('blend() rejects what it cannot use with a typed error saying where and what', () => {
  test('an unknown option is an error that suggests the near one (was: "strech" silently ignored)', () => {
    const e = inputError(() => blend(sq(0, 0, 1), sq(0, 0, 2), { strech: 2 } as never));
    expect(e.code).toBe('unknown-option');
    expect(e.path).toBe('options.strech');
    expect(e.message).toMatch(/did you mean "stretch"/);
    expect(inputError(() => blend(sq(0, 0, 1), sq(0, 0, 2), { limits: { segmnts: 5 } } as never)).path).toBe('options.limits.segmnts');
  });

  test('a bad option value names the option (code bad-option)', () => {
    const e = inputError(() => blend(sq(0, 0, 1), sq(0, 0, 2), { maxRun: 0 }));
    expect(e.code).toBe('bad-option');
    expect(e.path).toBe('options.maxRun');
    expect(inputError(() => blend(sq(0, 0, 1), sq(0, 0, 2), { stretch: -1 })).path).toBe('options.stretch');
    // Coefficients so large that work overflows (found by fuzzing: "no finite assignment exists").
    expect(inputError(() => blend(sq(0, 0, 1), sq(0, 0, 2), { bend: 1.7e308 })).message).toMatch(/from 0 to 1000000/);
  });

  test('softKnots of 1e-9 or 0.0001 is refused (was: a hang, then 9.9 GB and "Invalid typed array length")', () => {
    for (const v of [1e-9, 0.0001, 1.5, Number.NaN]) {
      const e = inputError(() => blend(sq(0, 0, 1), sq(0, 0, 2), { softKnots: v }));
      expect(e.path).toBe('options.softKnots');
      expect(e.message).toMatch(/0 \(none\) or a number from 0\.002 to 1/);
    }
    expect(blend(sq(0, 0, 1), sq(0, 0, 2), { softKnots: 0.002 }).options.softKnots).toBe(0.002);
  });

  test('a fake shape object is a typed error naming the field (was: TypeError "c.points is not iterable")', () => {
    const cases: Array<[unknown, string]> = [
      [{ contours: [{}] }, 'from.contours[0].closed'],
      [{ contours: [{ closed: true }] }, 'from.contours[0].points'],
      [{ contours: [{ closed: true, points: [0, 0, 1] }] }, 'from.contours[0].points'],
      [{ contours: [{ closed: true, points: [0, 0, 1, 1, 2, 2, 0, Number.NaN] }] }, 'from.contours[0].points[7]'],
      [{ contours: [null] }, 'from.contours[0]'],
      [{ contours: 3 }, 'from'],
      [42, 'from'],
      [null, 'from'],
      [{ contours: [], fillRule: 'even' }, 'from.fillRule'],
    ];
    for (const [shape, path] of cases) {
      const e = inputError(() => blend(shape as never, sq(0, 0, 2)));
      expect(e.path, JSON.stringify(shape)).toBe(path);
      expect(['not-a-shape', 'not-finite']).toContain(e.code);
    }
    expect(inputError(() => blend(sq(0, 0, 1), '')).message).toMatch(/^to: has no contour/);
  });

  test('a real Shape object still blends like its path data', () => {
    const d = glyph(courier, 'B');
    const { plan } = blendWithPlan(d, glyph(tinos, 'B'));
    const shape = { fillRule: 'nonzero' as const, contours: plan.from.map((c) => ({ closed: true, points: [...c.cubics.points], area: 0, depth: 0, parent: -1 })) };
    expect(blend(shape, glyph(tinos, 'B')).contours.length).toBe(blend(d, glyph(tinos, 'B')).contours.length);
  });

  test('inputs over the size limits are refused, naming the limit and how to raise it (was: no output after 550 s)', () => {
    const many = Array.from({ length: 11 }, (_, k) => sq(k * 3, 0, 2)).join('');
    const e = inputError(() => blend(many, sq(0, 0, 2), { limits: { contours: 10 } }));
    expect(e.code).toBe('too-large');
    expect(e.message).toMatch(/11 contours, more than the limit of 10 \(option limits\.contours raises it\)/);
    const long = `M0 0${Array.from({ length: 10_001 }, (_, k) => `L${k + 1} ${k % 2}`).join('')}Z`;
    const s = inputError(() => blend(long, sq(0, 0, 2)));
    expect(s.code).toBe('too-large');
    expect(s.message).toMatch(/10002 cubic segments, more than the limit of 10000 \(option limits\.segments raises it\)/);
    const l = inputError(() => blend(circle(0, 0, 10), circle(0, 0, 12), { limits: { lattice: 20 } }));
    expect(l.path).toBe('limits.lattice');
    expect(l.message).toMatch(/option limits\.lattice raises it/);
    expect(blend(many, sq(0, 0, 2), { limits: { contours: 11 } }).contours.length).toBeGreaterThan(0);
    for (const v of [0, -1, 1.5, '3']) expect(inputError(() => blend(many, sq(0, 0, 2), { limits: { contours: v as number } })).path).toBe('options.limits.contours');
  });
});
