// analyzeBlend: options and sampling, the ends, area ratios, holes keeping their winding, and
// crossings in hand-twisted documents; on real glyph and icon blends, a well-formed, internally
// consistent report whose ends agree with an analysis of the input outlines themselves.
import { beforeAll, describe, expect, test } from 'vitest';
import { analyzeBlend } from '../../src/analyze/analyze-blend.js';
import { analyzeFrame } from '../../src/analyze/analyze-frame.js';
import type { BlendAnalysis } from '../../src/analyze/types.js';
import { blend } from '../../src/blend/blend.js';
import { FormatError } from '../../src/format/format-error.js';
import type { BlendDocumentV1 } from '../../src/format/types.js';
import { shapeFromPathData } from '../../src/svg/shape-from-path-data.js';
import { courier, glyph, iconPathData, tinos } from '../helpers/fixtures.js';

const CIRCLE = 'M 100 0 A 100 100 0 1 1 -100 0 A 100 100 0 1 1 100 0 Z';
const RING = `${CIRCLE} M 50 0 A 50 50 0 1 0 -50 0 A 50 50 0 1 0 50 0 Z`;

/** Swaps control points i and j of one end of one contour, in place. */
function swapPoints(doc: BlendDocumentV1, contour: number, end: 'from' | 'to', i: number, j: number): void {
  const p = doc.contours[contour][end].points;
  [p[2 * i], p[2 * j]] = [p[2 * j], p[2 * i]];
  [p[2 * i + 1], p[2 * j + 1]] = [p[2 * j + 1], p[2 * i + 1]];
}

/** The consistency every analysis must have, whatever the blend. */
function expectWellFormed(a: BlendAnalysis, doc: BlendDocumentV1): void {
  const n = doc.contours.length;
  expect(a.frames.map((f) => f.t)).toEqual(Array.from({ length: 19 }, (_, k) => (k + 1) / 20));
  let self = 0, mutual = 0, selfFrames = 0, mutualFrames = 0, minRatio = Infinity, flips = 0;
  const reference = Math.min(Math.abs(a.areaFrom), Math.abs(a.areaTo));
  let overlaps = 0, overlapFrames = 0;
  for (const f of a.frames) {
    expect(f.fillRule).toBe(a.fillRule);
    expect(f.overlaps).toBe(f.overlapCrossings.length);
    if (a.fillRule === 'evenodd') expect(f.overlaps).toBe(0);
    overlaps += f.overlaps;
    if (f.overlaps) overlapFrames++;
    expect(f.clean).toBe(f.crossings.length === 0);
    expect(f.selfCrossings + f.mutualCrossings).toBe(f.crossings.length);
    expect(f.selfCrossings).toBe(f.crossings.filter((c) => c.contours[0] === c.contours[1]).length);
    for (const c of f.crossings) {
      expect(c.contours[0]).toBeGreaterThanOrEqual(0);
      expect(c.contours[0]).toBeLessThanOrEqual(c.contours[1]);
      expect(c.contours[1]).toBeLessThan(n);
      expect(c.point.every(Number.isFinite)).toBe(true);
    }
    expect(f.areas.length).toBe(n);
    expect(f.areaRatio).toBeCloseTo(Math.abs(f.area) / reference, 12);
    expect(f.edges).toBeGreaterThan(0);
    for (const i of [...f.flipped, ...f.collapsed]) expect(doc.contours[i].closed).toBe(true);
    self += f.selfCrossings;
    mutual += f.mutualCrossings;
    if (f.selfCrossings) selfFrames++;
    if (f.mutualCrossings) mutualFrames++;
    minRatio = Math.min(minRatio, f.areaRatio);
    flips += f.flipped.length;
  }
  expect([a.selfCrossings, a.mutualCrossings, a.selfCrossingFrames, a.mutualCrossingFrames]).toEqual([self, mutual, selfFrames, mutualFrames]);
  expect(a.clean).toBe(self + mutual === 0);
  expect([a.overlaps, a.overlapFrames]).toEqual([overlaps, overlapFrames]);
  expect(a.fillRule).toBe(doc.stroke ? 'evenodd' : doc.fillRule);
  if (a.ink) {
    expect(a.ink.frames.map((f) => f.t)).toEqual(a.frames.map((f) => f.t));
    expect(a.ink.minSharedKept).toBeGreaterThanOrEqual(0);
    expect(a.ink.minSharedKept).toBeLessThanOrEqual(1);
  }
  expect(a.minAreaRatio).toBe(minRatio);
  expect(a.frames.find((f) => f.t === a.minAreaRatioAt)!.areaRatio).toBe(minRatio);
  expect(a.flips).toBe(flips);
  expect(a.holesKeepWinding).toBe(a.frames.every((f) => f.flipped.every((i) => doc.contours[i].depth % 2 === 0)));
  const first = a.frames.find((f) => !f.clean);
  if (first) {
    expect(a.firstCrossing).toEqual({ t: first.t, ...first.crossings[0], kind: first.crossings[0].contours[0] === first.crossings[0].contours[1] ? 'self' : 'mutual' });
  } else {
    expect(a.firstCrossing).toBeNull();
  }
  expect(a.endsClean).toBe(a.ends.from.clean && a.ends.to.clean);
  expect(a.areaFrom).toBe(a.ends.from.area);
  expect(a.areaTo).toBe(a.ends.to.area);
  expect(a.orientation).toBe(1); // blend() orients outlines positive
  expect(a.ends.from.flipped).toEqual([]);
  expect(a.ends.to.flipped).toEqual([]);
  expect(a.tolerance).toBeCloseTo(1e-4 * a.extent, 12);
}

/** The input outline analysed on its own: clean or not, and its filled area. */
function inputFacts(d: string): { clean: boolean; area: number } {
  const s = shapeFromPathData(d);
  const a = analyzeFrame(s.contours, s.contours.map((c) => c.depth));
  return { clean: a.clean, area: s.contours.reduce((sum, c) => sum + (c.depth % 2 === 0 ? Math.abs(c.area) : -Math.abs(c.area)), 0) };
}

describe('analyzeBlend: sampling and options', () => {
  let doc: BlendDocumentV1;
  beforeAll(() => {
    doc = blend(RING, CIRCLE);
  });

  test('defaults to 19 frames, t = 0.05 … 0.95; `frames` and `times` choose others', () => {
    expect(analyzeBlend(doc).frames.map((f) => f.t)).toEqual(Array.from({ length: 19 }, (_, k) => (k + 1) / 20));
    expect(analyzeBlend(doc, { frames: 4 }).frames.map((f) => f.t)).toEqual([0.2, 0.4, 0.6, 0.8]);
    expect(analyzeBlend(doc, { times: [0.5, 0, 1] }).frames.map((f) => f.t)).toEqual([0.5, 0, 1]);
    expect(analyzeBlend(doc, { times: [] }).minAreaRatio).toBeNaN();
  });

  test('rejects bad options and documents with typed errors', () => {
    expect(() => analyzeBlend(doc, { frames: 0 })).toThrow(RangeError);
    expect(() => analyzeBlend(doc, { frames: 2.5 })).toThrow(RangeError);
    expect(() => analyzeBlend(doc, { times: [1.5] })).toThrow(RangeError);
    expect(() => analyzeBlend(doc, { times: [Number.NaN] })).toThrow(RangeError);
    expect(() => analyzeBlend(doc, { frames: 3, times: [0.5] })).toThrow(RangeError);
    expect(() => analyzeBlend(doc, { tolerance: -1 })).toThrow(RangeError);
    expect(() => analyzeBlend({ ...doc, version: 2 } as unknown as BlendDocumentV1)).toThrow(FormatError);
    const broken = structuredClone(doc);
    broken.contours[0].to.points.pop();
    expect(() => analyzeBlend(broken)).toThrow(FormatError);
  });

  test('a hole that vanishes is collapsed at its degenerate end, not flipped', () => {
    const a = analyzeBlend(doc);
    const hole = doc.contours.findIndex((c) => c.depth === 1);
    expect(doc.contours[hole].source.to).toBeNull();
    expect(a.ends.to.collapsed).toEqual([hole]);
    expect(a.ends.from.collapsed).toEqual([]);
    expect(a.holesKeepWinding).toBe(true);
    expect(a.flips).toBe(0);
    expect(a.endsClean).toBe(true);
    expect(a.clean).toBe(true);
    expectWellFormed(a, doc);
  });

  test('the document is not modified', () => {
    const copy = structuredClone(doc);
    analyzeBlend(doc);
    expect(doc).toEqual(copy);
  });
});

describe('analyzeBlend: oracles', () => {
  test('a shape blended with itself: every frame is the shape, area ratio 1, clean', () => {
    for (const d of [RING, glyph(tinos, 'B'), iconPathData('mdi/cog')]) {
      const doc = blend(d, d);
      const a = analyzeBlend(doc);
      expect(a.clean).toBe(true);
      expect(a.endsClean).toBe(true);
      expect(Math.abs(a.minAreaRatio - 1)).toBeLessThan(1e-9);
      for (const f of a.frames) expect(Math.abs(f.areaRatio - 1)).toBeLessThan(1e-9);
      expectWellFormed(a, doc);
    }
  });

  test('a twisted contour (two control points swapped mid-contour) crosses itself in every frame', () => {
    const doc = blend(CIRCLE, CIRCLE);
    const n = doc.contours[0].from.points.length / 2;
    const twisted = structuredClone(doc);
    for (const end of ['from', 'to'] as const) swapPoints(twisted, 0, end, Math.floor(n / 4), Math.floor(n / 4) + 1);
    const a = analyzeBlend(twisted);
    expect(a.clean).toBe(false);
    expect(a.endsClean).toBe(false);
    expect(a.selfCrossingFrames).toBe(19);
    expect(a.mutualCrossingFrames).toBe(0);
    expect(a.firstCrossing).toMatchObject({ t: 0.05, contours: [0, 0], kind: 'self' });
    expectWellFormed(a, twisted);
    // Twisted at one end only: that end is unclean, the other clean; the frames near it cross.
    const half = structuredClone(doc);
    swapPoints(half, 0, 'to', Math.floor(n / 4), Math.floor(n / 4) + 1);
    const b = analyzeBlend(half);
    expect(b.ends.from.clean).toBe(true);
    expect(b.ends.to.selfCrossings).toBeGreaterThan(0);
    expect(b.endsClean).toBe(false);
    expect(b.frames[18].selfCrossings).toBeGreaterThan(0);
    expect(analyzeBlend(doc).clean).toBe(true);
  });

  test('a hole whose far end runs the other way flips after the middle: holes do not keep their winding', () => {
    const doc = blend(RING, RING);
    const h = doc.contours.findIndex((c) => c.depth === 1);
    const to = doc.contours[h].to;
    const n = to.points.length / 2;
    const reversed: number[] = [];
    for (let i = n - 1; i >= 0; i--) reversed.push(to.points[2 * i], to.points[2 * i + 1]);
    const lo = to.knots[0], hi = to.knots[to.knots.length - 1];
    doc.contours[h].to = { points: reversed, knots: to.knots.map((k) => lo + hi - k).reverse() };
    const a = analyzeBlend(doc);
    expect(a.holesKeepWinding).toBe(false);
    expect(a.ends.to.flipped).toEqual([h]);
    expect(a.firstFlip).toEqual({ t: 0.55, contour: h });
    expect(a.frames.filter((f) => f.flipped.includes(h)).map((f) => f.t)).toEqual(a.frames.filter((f) => f.t > 0.5).map((f) => f.t));
    expect(a.frames[9].collapsed).toEqual([h]); // at t = 0.5 the hole is flat
  });
});

describe('analyzeBlend: fill rules and ink', () => {
  // Two bars crossing as an X (one subpath each, both counter-clockwise), and a plus of two bars.
  const bars = (phi: number) => [phi, phi + Math.PI / 2].map((a) => {
    const c = Math.cos(a), s = Math.sin(a);
    const p = [[-10, -1], [10, -1], [10, 1], [-10, 1]].map(([x, y]) => `${(x * c - y * s).toFixed(6)} ${(x * s + y * c).toFixed(6)}`);
    return `M ${p.join(' L ')} Z`;
  }).join(' ');
  const X = bars(Math.PI / 4), PLUS = bars(0);

  test('an X of two overlapping bars into a plus: clean under nonzero (overlaps, not crossings), unclean under evenodd', () => {
    const doc = blend(X, PLUS, { guard: false });
    expect(doc.fillRule).toBe('nonzero');
    const a = analyzeBlend(doc);
    expect(a.fillRule).toBe('nonzero');
    expect(a.endsClean).toBe(true);
    expect(a.clean).toBe(true);
    expect(a.overlapFrames).toBe(19);
    expect(a.overlaps).toBeGreaterThanOrEqual(19 * 4);
    expectWellFormed(a, doc);
    // The same document drawn with evenodd: the bars' overlap is a hole, every crossing counts.
    const eo = analyzeBlend({ ...doc, fillRule: 'evenodd' });
    expect(eo).toMatchObject({ fillRule: 'evenodd', endsClean: false, clean: false, overlaps: 0 });
    expect(eo.ink!.fillRule).toBe('evenodd');
    expect(eo.ink!.areaFrom).toBeLessThan(a.ink!.areaFrom);
  });

  test('ink: on the same frames, under the document\'s rule; a shape with itself keeps all its ink; ink: false skips it', () => {
    const doc = blend(RING, RING);
    const a = analyzeBlend(doc, { frames: 5 });
    expect(a.ink).not.toBeNull();
    expect(a.ink!.fillRule).toBe('nonzero');
    expect(a.ink!.frames.map((f) => f.t)).toEqual(a.frames.map((f) => f.t));
    expect(a.ink!.minSharedKept).toBeCloseTo(1, 9);
    expect(a.ink!.sharedApplies).toBe(true);
    expect(a.ink!.sharedArea / (Math.PI * (100 ** 2 - 50 ** 2))).toBeCloseTo(1, 2);
    expect(analyzeBlend(doc, { ink: false }).ink).toBeNull();
    expect(analyzeBlend(doc, { ink: { resolution: 64 } }).ink!.resolution).toBe(64);
    expect(() => analyzeBlend(doc, { ink: { resolution: 3 } })).toThrow(/option "resolution"/);
    expect(() => analyzeBlend(doc, { ink: 'yes' as unknown as boolean })).toThrow(/option "ink"/);
  });

  test('stroke documents: lines crossing each other overlap (the strokes\' union is painted), a line crossing itself crosses; ink is the stroked area at each frame\'s width', () => {
    const x = blend('M 0 0 L 100 100 M 0 100 L 100 0', 'M 0 0 L 100 100 M 0 100 L 100 0', { paint: 'stroke' });
    const ax = analyzeBlend(x);
    expect(ax.endsClean).toBe(true);
    expect(ax.clean).toBe(true);
    expect(ax.overlaps).toBeGreaterThan(0);
    const loop = blend('M 0 0 L 100 100 L 100 0 L 0 100', 'M 0 0 L 100 100 L 100 0 L 0 100', { paint: 'stroke' });
    expect(analyzeBlend(loop).endsClean).toBe(false);
    const doc = blend('M 0 0 L 100 0', 'M 0 0 L 100 0', { paint: 'stroke', stroke: { width: [4, 8], cap: 'butt' } });
    expect(doc.stroke).toBeDefined();
    const a = analyzeBlend(doc, { times: [0.5] });
    expect(a.fillRule).toBe('nonzero');
    expect(a.ink!.areaFrom / 400).toBeCloseTo(1, 1);
    expect(a.ink!.areaTo / 800).toBeCloseTo(1, 1);
    expect(a.ink!.frames[0].area / 600).toBeCloseTo(1, 1);
    expect(a.ink!.minSharedKept).toBeCloseTo(1, 9);
  });
});

describe('analyzeBlend: touching parts', () => {
  test('parts that share an edge or a vertex, or touch along a curve, are clean in every frame', () => {
    // Two squares sharing an edge, a third touching a corner, a circle touching the top edge.
    const touching = 'M 0 0 H 100 V 100 H 0 Z M 100 0 H 200 V 100 H 100 Z M 200 100 H 300 V 200 H 200 Z ' +
      'M 50 100 A 50 50 0 1 1 50 200 A 50 50 0 1 1 50 100 Z';
    const doc = blend(touching, touching);
    const a = analyzeBlend(doc);
    expect(a.endsClean).toBe(true);
    expect(a.clean).toBe(true);
    expect(Math.abs(a.minAreaRatio - 1)).toBeLessThan(1e-9);
    expectWellFormed(a, doc);
  });
});

describe('analyzeBlend: real glyph and icon blends', () => {
  const cases: Array<[string, string, string]> = [
    ...['B', 'O', 'a', 'e', 'g', 'i', 'R', '8'].map((ch): [string, string, string] => [`glyph ${ch}`, glyph(courier, ch), glyph(tinos, ch)]),
    ...([['mdi/heart', 'mdi/star'], ['mdi/lock', 'bi/lock-fill'], ['mdi/email', 'bi/envelope-fill'], ['bi/lightning-fill', 'mdi/pac-man']] as const)
      .map(([x, y]): [string, string, string] => [`${x} → ${y}`, iconPathData(x), iconPathData(y)]),
  ];
  for (const [name, from, to] of cases) {
    test(`${name}: well formed; the ends agree with the inputs`, () => {
      const doc = blend(from, to);
      const a = analyzeBlend(doc);
      expectWellFormed(a, doc);
      const [fa, fb] = [inputFacts(from), inputFacts(to)];
      expect(a.ends.from.clean).toBe(fa.clean);
      expect(a.ends.to.clean).toBe(fb.clean);
      expect(a.endsClean).toBe(true); // these fixtures are clean outlines
      // Exact ends with every knot kept: the ends' filled areas are the inputs' (up to the
      // document's rounding). A lean document's ends move by at most its tolerance (1/1000 of
      // the size): the area by a little more than that share.
      // A document the guard cut into pieces of ink, or laid the common ink still in (docs/
      // design.md §6.8), has contours that overlap: its ends paint the inputs (by the ink, up to
      // the lattice and the slivers it drops), while its contours' summed areas count the
      // overlaps twice.
      const pieces = doc.contours.some((c) => c.ink !== undefined);
      const full = analyzeBlend(blend(from, to, { lean: 0 }));
      const ends = (x: typeof a) => (pieces ? [x.ink!.areaFrom, x.ink!.areaTo] : [x.areaFrom, x.areaTo]);
      const [tight, loose] = pieces ? [5e-3, 5e-3] : [1e-4, 1e-3];
      expect(Math.abs(ends(full)[0] - fa.area) / fa.area).toBeLessThan(tight);
      expect(Math.abs(ends(full)[1] - fb.area) / fb.area).toBeLessThan(tight);
      expect(Math.abs(ends(a)[0] - fa.area) / fa.area).toBeLessThan(loose);
      expect(Math.abs(ends(a)[1] - fb.area) / fb.area).toBeLessThan(loose);
      expect(a.holesKeepWinding).toBe(true);
      expect(a.minAreaRatio).toBeGreaterThan(0);
      expect(Number.isFinite(a.minAreaRatio)).toBe(true);
      expect(a.extent).toBeGreaterThan(0);
    });
  }
});
