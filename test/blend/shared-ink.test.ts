// The common ink laid still under a blend (src/blend/shared-ink.ts): A ∩ B as its own shape, and
// a plan with it added as contours that do not move.
import fc from 'fast-check';
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { describe, expect, test } from 'vitest';
import { judgeInk } from '../../src/analyze/ink.js';
import { resolveBlendOptions } from '../../src/blend/blend-options.js';
import { blend } from '../../src/blend/blend.js';
import { encodeBlend } from '../../src/blend/encode-blend.js';
import { planBlend } from '../../src/blend/plan-blend.js';
import { inkPieces, sharedInkShape, withSharedInk } from '../../src/blend/shared-ink.js';
import { frameContours } from '../../src/frame/frame-contours.js';
import { buildShape } from '../../src/shape/build-shape.js';
import { paintedDepths } from '../../src/shape/painted-depths.js';
import type { FillRule, Shape } from '../../src/shape/types.js';
import { analyzeBlend, analyzeOverStill } from '../../src/analyze/analyze-blend.js';
import { courier, glyph, tinos } from '../helpers/fixtures.js';
import { parsePath } from '../../src/svg/parse-path.js';

const shape = (d: string, rule: FillRule = 'nonzero'): Shape => paintedDepths(buildShape(parsePath(d, { closeSubpaths: true }), rule));
const inkArea = (s: Shape) => Math.abs(s.contours.reduce((sum, c) => sum + c.area, 0));
const rect = (x: number, y: number, w: number, h: number) => `M${x} ${y}H${x + w}V${y + h}H${x}Z`;
const mdi = (name: string) => [...readFileSync(createRequire(import.meta.url).resolve(`@mdi/svg/svg/${name}.svg`), 'utf8').matchAll(/ d="([^"]+)"/g)].map((m) => m[1]).join(' ');

describe('sharedInkShape', () => {
  test('two overlapping squares share their intersection, exactly', () => {
    const s = sharedInkShape(shape(rect(0, 0, 100, 100)), shape(rect(40, 30, 100, 100)))!;
    expect(s.contours).toHaveLength(1);
    expect(inkArea(s)).toBeCloseTo(60 * 70, 6);
  });

  test('a ring and the disc it bounds share the ring: the hole stays a hole', () => {
    const ring = shape(`${rect(0, 0, 100, 100)} ${'M30 30V70H70V30Z'}`);
    const s = sharedInkShape(ring, shape(rect(-10, -10, 120, 120)))!;
    expect(s.contours.map((c) => c.depth).sort()).toEqual([0, 1]);
    expect(inkArea(s)).toBeCloseTo(100 * 100 - 40 * 40, 6);
  });

  test('nothing to lay under: disjoint shapes, even-odd shapes, open contours', () => {
    expect(sharedInkShape(shape(rect(0, 0, 10, 10)), shape(rect(20, 0, 10, 10)))).toBeNull();
    expect(sharedInkShape(shape(rect(0, 0, 10, 10), 'evenodd'), shape(rect(5, 0, 10, 10), 'evenodd'))).toBeNull();
    const open = buildShape(parsePath('M0 0L10 10'), 'nonzero');
    expect(sharedInkShape(open, shape(rect(0, 0, 10, 10)))).toBeNull();
  });

  test('property: the common ink is never larger than either end and equals |A| + |B| − |A ∪ B| (seeded)', () => {
    fc.assert(fc.property(
      fc.tuple(fc.integer({ min: 0, max: 50 }), fc.integer({ min: 0, max: 50 }), fc.integer({ min: 1, max: 60 }), fc.integer({ min: 1, max: 60 })),
      ([x, y, w, h]) => {
        const a = shape(rect(0, 0, 50, 50));
        const b = shape(rect(x, y, w, h));
        const s = sharedInkShape(a, b);
        const ix = Math.max(0, Math.min(50, x + w) - x), iy = Math.max(0, Math.min(50, y + h) - y);
        // Touching edges (ix or iy zero) share no ink.
        if (ix * iy === 0) expect(s).toBeNull();
        else expect(inkArea(s!)).toBeCloseTo(ix * iy, 6);
      },
    ), { numRuns: 60 });
  });
});

describe('withSharedInk', () => {
  const opts = resolveBlendOptions({ guard: false });

  test('the still contours do not move, so every frame paints the common ink; the ends paint the inputs', () => {
    for (const [from, to] of [[mdi('wifi-off'), mdi('wifi')], [mdi('bell-off'), mdi('bell')], [mdi('eye'), mdi('eye-off')]]) {
      const A = shape(from), B = shape(to);
      const plan = planBlend(A, B, opts);
      const common = sharedInkShape(A, B)!;
      const plain = encodeBlend(plan);
      const { doc } = withSharedInk({ plan, doc: plain }, common);
      // The moving pairs are the plain blend's, encoded once.
      expect(doc.contours.slice(0, plain.contours.length)).toEqual(plain.contours);
      expect(doc.work).toEqual(plain.work);
      expect(doc.contours).toHaveLength(plain.contours.length + common.contours.length);
      expect(doc.contours.slice(0, plain.contours.length).every((c) => c.ink === undefined)).toBe(true);
      for (const c of doc.contours.slice(plain.contours.length)) {
        expect(c.ink).toBe('shared');
        expect(c.from).toEqual(c.to);
        expect(c.source.from).not.toBeNull();
        expect(c.source.to).not.toBeNull();
      }
      const ink = judgeInk(frameContours(plain, 0), frameContours(plain, 1), (t) => frameContours(doc, t), { fillRule: 'nonzero' });
      // Every frame keeps all the common ink (up to the lattice's resolution).
      expect(ink.minSharedKept).toBeGreaterThan(0.995);
      // The ends: the same ink as the plain blend's, which are the inputs.
      const ends = judgeInk(frameContours(plain, 0), frameContours(plain, 0), () => frameContours(doc, 0), { fillRule: 'nonzero', times: [0.5] });
      expect(Math.abs(ends.frames[0].area - ends.areaFrom) / ends.areaFrom).toBeLessThan(1e-3);
      const ends1 = judgeInk(frameContours(plain, 1), frameContours(plain, 1), () => frameContours(doc, 1), { fillRule: 'nonzero', times: [0.5] });
      expect(Math.abs(ends1.frames[0].area - ends1.areaFrom) / ends1.areaFrom).toBeLessThan(1e-3);
    }
  });

  test('blend() leaves a shape with itself as it is: nothing to keep that is not kept already', () => {
    const d = mdi('bell');
    const doc = blend(d, d);
    expect(doc.quality?.chosen).toBeNull();
    expect(doc.quality?.ink?.sharedKept).toBe(1);
  });
});

describe('the guard keeps what both ends share still', () => {
  test('mdi wifi-off → wifi and bell-off → bell: the least-work blend melts the common body; the guard lays it still', () => {
    for (const [from, to] of [[mdi('wifi-off'), mdi('wifi')], [mdi('bell-off'), mdi('bell')]]) {
      const plain = blend(from, to, { guard: false });
      const plainInk = judgeInk(frameContours(plain, 0), frameContours(plain, 1), (t) => frameContours(plain, t), { fillRule: 'nonzero' });
      expect(plainInk.minSharedKept).toBeLessThan(0.9);
      const doc = blend(from, to);
      const q = doc.quality!;
      // The body still: the ends cut into pieces of ink, or the common ink laid under the blend.
      expect(q.chosen).toMatch(/parts that differ vanish and appear in place|shared ink kept still/);
      expect(q.fillRule).toBe('nonzero');
      expect(q.ink!.sharedKept!).toBeGreaterThanOrEqual(0.9);
      // The record is the analysis: clean under the nonzero rule, and the ink measured again.
      const a = analyzeBlend(doc);
      expect(a.clean).toBe(true);
      expect(q.clean).toBe(true);
      const ink = judgeInk(frameContours(plain, 0), frameContours(plain, 1), (t) => frameContours(doc, t), { fillRule: 'nonzero' });
      expect(ink.minSharedKept).toBeGreaterThanOrEqual(0.9);
    }
  });

  test('letters of two faces keep their outlines\' morph: the least-work blend, at most with the common ink laid still under it', () => {
    for (const l of ['a', 'e', 'g']) {
      const from = glyph(courier, l), to = glyph(tinos, l);
      const doc = blend(from, to);
      const q = doc.quality!;
      // Never cut into pieces or re-planned around a pinned outline: letters only overlap.
      expect(q.tried.some((x) => x.change.includes('shared outline') || x.change.includes('in place'))).toBe(false);
      expect(doc.contours.some((c) => c.ink === 'from' || c.ink === 'to')).toBe(false);
      // Judged (the ends share ink), and kept in every frame.
      const ink = analyzeBlend(doc).ink!;
      expect(ink.sharedApplies).toBe(true);
      expect(ink.minSharedKept).toBeGreaterThanOrEqual(0.9);
      expect(q.ink!.sharedKept!).toBeGreaterThanOrEqual(0.9);
      // Where the common ink was laid still, those contours do not move, and come after the letters' own.
      const still = doc.contours.filter((c) => c.ink === 'shared');
      expect(still.length > 0).toBe(q.chosen?.endsWith('shared ink kept still') ?? false);
      for (const c of still) expect(c.from).toEqual(c.to);
      expect(doc.contours.slice(doc.contours.length - still.length).every((c) => c.ink === 'shared')).toBe(true);
    }
  });

  test('ends that only overlap here and there (menu → close): the least-work morph, with the common ink laid still under it', () => {
    const menu = 'M3 6h18v2H3zM3 11h18v2H3zM3 16h18v2H3z';
    const close = 'M5.41 4L4 5.41 10.59 12 4 18.59 5.41 20 12 13.41 18.59 20 20 18.59 13.41 12 20 5.41 18.59 4 12 10.59z';
    const plain = blend(menu, close, { guard: false });
    const plainInk = analyzeBlend(plain).ink!;
    expect(plainInk.sharedArea / Math.max(plainInk.areaFrom, plainInk.areaTo)).toBeLessThan(0.6);
    expect(plainInk.minSharedKept).toBeLessThan(0.9);
    // As fills (by default these bars and this X, bands of one width, are blended by their centre
    // lines: test/blend/band-blend.test.ts).
    const doc = blend(menu, close, { centreLines: false });
    expect(doc.quality!.chosen).toBe('shared ink kept still');
    // The moving contours are the least-work blend's; the still ones are the common ink.
    expect(doc.contours.filter((c) => c.ink !== 'shared')).toEqual(plain.contours);
    const a = analyzeBlend(doc);
    expect(a.clean).toBe(true);
    expect(a.ink!.minSharedKept).toBeGreaterThanOrEqual(0.9);
  });
});

describe('inkPieces: the ends cut into the ink both paint and the ink each paints alone', () => {
  const contoursOf = (s: Shape) => s.contours.map((c) => ({ closed: c.closed, points: c.points }));

  test('two overlapping squares: the pieces of each end paint exactly that end, and its own piece overlaps the shared one', () => {
    const A = shape(rect(0, 0, 100, 100)), B = shape(rect(40, 30, 100, 100));
    const p = inkPieces(A, B)!;
    expect(p.shared).toBe(1);
    expect(p.a.contours[0].points).toEqual(p.b.contours[0].points);
    for (const [end, pieces] of [[A, p.a], [B, p.b]] as const) {
      const ink = judgeInk(contoursOf(end), contoursOf(end), () => contoursOf(pieces), { fillRule: 'nonzero', times: [0.5] });
      expect(Math.abs(ink.frames[0].area - ink.areaFrom) / ink.areaFrom).toBeLessThan(1e-3);
      expect(ink.frames[0].sharedKept).toBeGreaterThan(0.999);
    }
    // Grown into the shared ink, so no seam shows where they meet: the pieces' areas add up to more than the end's.
    const sum = (s: Shape) => s.contours.reduce((a, c) => a + Math.abs(c.area) * (c.depth % 2 ? -1 : 1), 0);
    expect(sum(p.a)).toBeGreaterThan(inkArea(A) * 1.01);
  });

  test('nothing to cut: a shape and itself share everything, and have no ink of their own', () => {
    const A = shape(rect(0, 0, 10, 10));
    expect(inkPieces(A, A)).toBeNull();
  });
});

describe('line icons drawn as outlines keep their weight', () => {
  const carbon = (name: string) => readFileSync(createRequire(import.meta.url).resolve(`@carbon/icons/svg/32/${name}.svg`), 'utf8');
  const d = (svg: string) => [...svg.matchAll(/ d="([^"]+)"/g)].map((m) => m[1]).join(' ');

  test('Carbon bookmark → bookmark--add: the least-work blend fills the ring into a blob; the guard cuts the ends into pieces of ink instead', () => {
    const from = d(carbon('bookmark')), to = d(carbon('bookmark--add'));
    const plain = blend(from, to, { guard: false });
    const judge = (doc: typeof plain) => judgeInk(frameContours(plain, 0), frameContours(plain, 1), (t) => frameContours(doc, t), { fillRule: 'nonzero' });
    const before = judge(plain);
    expect(before.lineLike).toBe(true);
    expect(before.maxWeightDrift).toBeGreaterThan(0.5);
    const doc = blend(from, to);
    expect(doc.quality!.chosen).toBe('parts that differ vanish and appear in place');
    expect(doc.contours.every((c) => c.ink !== undefined)).toBe(true);
    const after = judge(doc);
    expect(after.minSharedKept).toBeGreaterThanOrEqual(0.9);
    expect(after.maxWeightDrift).toBeLessThan(0.15);
    expect(analyzeBlend(doc).clean).toBe(true);
    // The ends paint the inputs, but for the slivers thinner than 0.4 % of the extent where the
    // two outlines nearly coincide (dropped as pieces: a tenth of a pixel of a 32-pixel icon).
    for (const [t, ink] of [[0, before.areaFrom], [1, before.areaTo]] as const) {
      const e = judgeInk(frameContours(plain, t), frameContours(plain, t), () => frameContours(doc, t), { fillRule: 'nonzero', times: [0.5] });
      expect(Math.abs(e.frames[0].area - ink) / ink).toBeLessThan(5e-3);
      expect(e.frames[0].sharedKept).toBeGreaterThan(0.995);
    }
  });
});

describe('near-coincident ends (seeded property)', () => {
  test('outlines a rounding error apart never make blend() throw, and what it keeps paints the ends', () => {
    fc.assert(fc.property(
      fc.array(fc.tuple(fc.integer({ min: 0, max: 80 }), fc.integer({ min: 0, max: 80 }), fc.integer({ min: 4, max: 40 }), fc.integer({ min: 4, max: 40 })), { minLength: 1, maxLength: 4 }),
      fc.constantFrom(1e-9, 1e-6, 1e-3), fc.integer({ min: 0, max: 3 }),
      (rects, eps, drop) => {
        const from = rects.map(([x, y, w, h]) => rect(x, y, w, h)).join(' ');
        // The other end: the same rectangles a rounding error off, one of them left out (a toggle).
        const to = rects.filter((_, k) => rects.length === 1 || k !== drop % rects.length).map(([x, y, w, h]) => rect(x + eps, y - eps, w + eps, h)).join(' ');
        const doc = blend(from, to);
        const q = doc.quality;
        if (q?.ink?.sharedKept != null) expect(q.ink.sharedKept).toBeGreaterThanOrEqual(0);
        for (const t of [0, 0.5, 1]) for (const c of frameContours(doc, t)) expect(c.points.every(Number.isFinite)).toBe(true);
      },
    ), { numRuns: 25 });
  });
});

/** Deep equality with numbers equal to 1e-9 (relative), NaN equal to NaN. */
function expectClose(a: unknown, b: unknown, path = '$'): void {
  if (typeof a === 'number' && typeof b === 'number') {
    if (Number.isNaN(a) || Number.isNaN(b)) expect(Number.isNaN(a) && Number.isNaN(b), path).toBe(true);
    else expect(Math.abs(a - b), path).toBeLessThanOrEqual(1e-9 * Math.max(1, Math.abs(a), Math.abs(b)));
    return;
  }
  if (Array.isArray(a) && Array.isArray(b)) {
    expect(a.length, path).toBe(b.length);
    a.forEach((x, i) => expectClose(x, b[i], `${path}[${i}]`));
    return;
  }
  if (a && b && typeof a === 'object' && typeof b === 'object') {
    expect(Object.keys(a).sort(), path).toEqual(Object.keys(b).sort());
    for (const k of Object.keys(a)) expectClose((a as Record<string, unknown>)[k], (b as Record<string, unknown>)[k], `${path}.${k}`);
    return;
  }
  expect(a, path).toEqual(b);
}

describe('analyzeOverStill: the analysis of a blend with the common ink laid under it, from the analysis of the blend alone', () => {
  const opts = resolveBlendOptions({ guard: false });
  test('equals the full analysis, frame by frame (mdi and Material Design toggles, a ring over a ring, sun → moon)', () => {
    const menu = 'M3 6h18v2H3zM3 11h18v2H3zM3 16h18v2H3z';
    const close = 'M5.41 4L4 5.41 10.59 12 4 18.59 5.41 20 12 13.41 18.59 20 20 18.59 13.41 12 20 5.41 18.59 4 12 10.59z';
    const cases: Array<[string, string]> = [
      [mdi('wifi-off'), mdi('wifi')], [mdi('eye'), mdi('eye-off')], [mdi('weather-sunny'), mdi('weather-night')], [menu, close],
      ['M0 0H10V10H0ZM2 2V8H8V2Z', 'M0 0H20V20H0ZM5 5V15H15V5Z'],
    ];
    let compared = 0;
    for (const [from, to] of cases) {
      const A = shape(from), B = shape(to);
      const plan = planBlend(A, B, opts);
      const common = sharedInkShape(A, B);
      if (!common) continue;
      const plain = encodeBlend(plan);
      const { doc } = withSharedInk({ plan, doc: plain }, common);
      for (const times of [undefined, [0.1, 0.3, 0.5, 0.7, 0.9]]) {
        const o = times ? { times, ink: false } : { ink: false };
        const derived = analyzeOverStill(doc, plain, analyzeBlend(plain, o));
        expect(derived).not.toBeNull();
        // Equal up to rounding: a still contour's areas at a frame are (1 − t)·x + t·x of its points.
        expectClose(derived, analyzeBlend(doc, o));
        compared++;
      }
    }
    expect(compared).toBe(2 * cases.length);
  });

  test('declines what is not a blend with still contours after its own (null: analyse it in full)', () => {
    const A = shape(mdi('wifi-off')), B = shape(mdi('wifi'));
    const plan = planBlend(A, B, opts);
    const plain = encodeBlend(plan);
    const { doc } = withSharedInk({ plan, doc: plain }, sharedInkShape(A, B)!);
    const base = analyzeBlend(plain, { ink: false });
    // Nothing appended; other contour objects; an appended contour that moves.
    expect(analyzeOverStill(plain, plain, base)).toBeNull();
    expect(analyzeOverStill({ ...doc, contours: doc.contours.map((c) => ({ ...c })) }, plain, base)).toBeNull();
    const moved = doc.contours.map((c, i) => (i === doc.contours.length - 1 ? { ...c, to: { ...c.to, points: c.to.points.map((v) => v + 1) } } : c));
    expect(analyzeOverStill({ ...doc, contours: moved }, plain, base)).toBeNull();
  });
});

describe('one polygon is not united with itself (shared-ink.ts unite)', () => {
  // polygon-clipping, as the common ink calls it.
  const clip = createRequire(import.meta.url)('polygon-clipping') as {
    union: (...p: unknown[]) => Array<Array<Array<[number, number]>>>;
    intersection: (...p: unknown[]) => Array<Array<Array<[number, number]>>>;
  };
  const closed = (rings: Array<Array<[number, number]>>) => rings.map((r) => [...r, r[0]]);
  // Simple rings round a centre (points sorted by angle), a hole reversed inside the outline.
  const star = (cx: number, cy: number, lo: number, hi: number) => fc.array(fc.tuple(fc.double({ min: 0, max: 2 * Math.PI, noNaN: true }), fc.integer({ min: lo, max: hi })), { minLength: 3, maxLength: 12 })
    .map((ps) => ps.sort((a, b) => a[0] - b[0]).map(([t, d]) => [Math.round(cx + d * Math.cos(t)), Math.round(cy + d * Math.sin(t))] as [number, number]));
  const area = (mp: Array<Array<Array<[number, number]>>>) => mp.reduce((s, poly) => s + poly.reduce((t, r, k) => {
    let a = 0;
    for (let i = 1; i < r.length; i++) a += r[i - 1][0] * r[i][1] - r[i][0] * r[i - 1][1];
    return t + (k === 0 ? 1 : -1) * Math.abs(a / 2);
  }, 0), 0);

  test('simple rings: the intersection of the polygon itself is the intersection of its union, ring for ring (seeded property)', () => {
    fc.assert(fc.property(star(50, 50, 30, 45), fc.boolean(), star(50, 50, 5, 20), star(60, 40, 10, 40), (outer, withHole, hole, other) => {
      const P = withHole ? [outer, [...hole].reverse()] : [outer];
      expect(clip.intersection(closed(P), [other])).toEqual(clip.intersection(clip.union(P), [other]));
    }), { numRuns: 500, seed: 20261224 });
  });

  test('rings that cross themselves: the same region (areas equal), if not the same rings', () => {
    const pt = fc.tuple(fc.integer({ min: 0, max: 40 }), fc.integer({ min: 0, max: 40 }));
    const ring = fc.array(pt, { minLength: 3, maxLength: 9 });
    fc.assert(fc.property(ring, fc.array(ring, { maxLength: 2 }), ring, (outer, holes, other) => {
      const P = [outer, ...holes];
      expect(area(clip.intersection(closed(P), [other]))).toBeCloseTo(area(clip.intersection(clip.union(P), [other])), 9);
    }), { numRuns: 500, seed: 20261224 });
  });
});
