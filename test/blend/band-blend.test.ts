// Line icons blended by their centre lines (src/blend/band-blend.ts, docs/design.md §6.9): the
// guard's stroke document for filled bands keeps the line weight, its ends repaint the inputs,
// it is tried only where the filled blend drifts or crosses, and it can be turned off.
import fc from 'fast-check';
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { describe, expect, test } from 'vitest';
import { fillEdges, inkPolylines, overlapArea, scanEdges, strokeEdges } from '../../src/analyze/ink-raster.js';
import { judgeInk } from '../../src/analyze/ink.js';
import { resolveBlendOptions } from '../../src/blend/blend-options.js';
import { blendSequence } from '../../src/blend/blend-sequence.js';
import { blend } from '../../src/blend/blend.js';
import { BAND_CHANGE, MAX_WEIGHT_DRIFT, optionsAfterChange } from '../../src/blend/quality-guard.js';
import { bandInputs, wantsBands } from '../../src/blend/band-blend.js';
import { stagedCentreLines } from '../../src/analyze/centre-lines.js';
import { readSvg } from '../../src/cli/input/read-svg.js';
import { decodeDocument } from '../../src/format/decode.js';
import type { BlendDocumentV1 } from '../../src/format/types.js';
import { frameContours } from '../../src/frame/frame-contours.js';
import { pathAt } from '../../src/player/index.js';
import type { Shape } from '../../src/shape/types.js';
import type { InkStroke } from '../../src/analyze/ink-raster.js';
import { intrinsic } from '../../src/player/intrinsic.js';
import { outlineOfStroke } from '../helpers/stroke-outline.js';
import { pathPaint } from '../../src/player/attach-blend.js';
import { parsePath } from '../../src/svg/parse-path.js';
import { crossingAnchors } from '../../src/pair/line-crossings.js';
import { flattenContour } from '../../src/shape/flatten-contour.js';

const nodeRequire = createRequire(import.meta.url);
/** An icon file as a Shape (its filled contours, read as the command line reads them). */
function icon(file: string): Shape {
  const read = readSvg(readFileSync(nodeRequire.resolve(file), 'utf8'), file).contours;
  return {
    fillRule: read.some((c) => c.fillRule === 'evenodd') ? 'evenodd' : 'nonzero',
    contours: read.map((c) => ({ ...c.contour, area: 0, depth: 0, parent: -1 })),
  };
}

const TIMES = Array.from({ length: 19 }, (_, i) => (i + 1) / 20);

/** The ink a viewer sees: the inputs filled, every frame stroked as the document says. */
function viewedInk(doc: BlendDocumentV1, a: Shape, b: Shape) {
  const s = doc.stroke!;
  return judgeInk(a.contours, b.contours, (t) => frameContours(doc, t), { fillRule: a.fillRule, times: TIMES, stroke: { width: s.width, cap: s.cap, join: s.join }, filledEnds: true });
}

/**
 * |S ∩ F| / |S ∪ F| of a stroke document's frame at t and a filled shape, on 1,024 lines. Both
 * are moved to the box's corner first: a shape a thousandth of a unit wide a billion units out
 * would be flattened and scanned at steps near the coordinates' own rounding.
 */
function repaints(doc: BlendDocumentV1, t: number, shape: Shape): number {
  const s = doc.stroke!;
  const width = (1 - t) * s.width[0] + t * s.width[1];
  const pts = shape.contours.flatMap((c) => c.points.filter((_, i) => i % 2 === 0));
  const ys = shape.contours.flatMap((c) => c.points.filter((_, i) => i % 2 === 1));
  const x0 = Math.min(...pts), y0 = Math.min(...ys);
  const moved = <C extends { points: readonly number[] }>(c: C): C => ({ ...c, points: c.points.map((v, i) => v - (i % 2 === 0 ? x0 : y0)) });
  const size = Math.max(Math.max(...pts) - x0, Math.max(...ys) - y0) + 2 * width;
  const h = size / 1024;
  const lattice = { ox: -width, oy: -width, h };
  const f = scanEdges(fillEdges(inkPolylines(shape.contours.map(moved), h / 8)), lattice, 0, 1026, shape.fillRule, false, 1e-12);
  const lines = frameContours(doc, t).map(moved);
  const k = scanEdges(strokeEdges(inkPolylines(lines, h / 8), width / 2, s, true), lattice, 0, 1026, 'nonzero', false, 1e-12);
  const both = overlapArea(f, k, h);
  return both / (f.area + k.area - both);
}

const locked = icon('@carbon/icons/svg/32/locked.svg'), unlocked = icon('@carbon/icons/svg/32/unlocked.svg');
const a0 = locked;

describe('a lock that opens (Carbon, outlined strokes): its shackle as a line', () => {
  const doc = blend(locked, unlocked);

  test('the guard kept the centre lines: a stroke document at the bands\' width that holds the weight and keeps the body', () => {
    expect(doc.stroke).toBeDefined();
    expect(doc.quality!.chosen!.startsWith(BAND_CHANGE)).toBe(true);
    expect(doc.quality!.tried.some((t) => t.change === BAND_CHANGE)).toBe(true);
    // Carbon's 32-unit icons draw 2-unit lines.
    expect(doc.stroke!.width[0]).toBeCloseTo(2, 1);
    expect(doc.stroke!.width[1]).toBeCloseTo(2, 1);
    const ink = viewedInk(doc, locked, unlocked);
    expect(ink.lineLike).toBe(true);
    expect(ink.maxWeightDrift).toBeLessThanOrEqual(MAX_WEIGHT_DRIFT);
    expect(ink.minSharedKept).toBeGreaterThanOrEqual(0.9);
    // The filled blend of the same pair swells the shackle (the reason it was replaced).
    const filled = blend(locked, unlocked, { centreLines: false });
    expect(filled.stroke).toBeUndefined();
    expect(filled.quality!.ink!.weightDrift!).toBeGreaterThan(MAX_WEIGHT_DRIFT);
  });

  test('its ends repaint the inputs, as its record says', () => {
    const [fa, fb] = doc.quality!.centreLines!.fidelity;
    expect(Math.min(fa, fb)).toBeGreaterThanOrEqual(0.95);
    expect(repaints(doc, 0, locked)).toBeGreaterThanOrEqual(0.95);
    expect(repaints(doc, 1, unlocked)).toBeGreaterThanOrEqual(0.95);
    expect(Math.abs(repaints(doc, 0, locked) - fa)).toBeLessThan(0.02);
  });

  test('the components paint its lines in the fill colour asked for the icons; other stroke documents keep currentColor', () => {
    expect(pathPaint(doc, { fill: 'red' }, 2)).toMatchObject({ fill: 'none', stroke: 'red', 'stroke-width': 2, 'stroke-linecap': doc.stroke!.cap });
    expect(pathPaint(doc, { fill: 'red', stroke: 'blue' }, 2).stroke).toBe('blue');
    expect(pathPaint(doc, {}, 2).stroke).toBe('currentColor');
    const { quality: _q, ...plain } = doc;
    expect(pathPaint(plain, { fill: 'red' }, 2).stroke).toBe('currentColor');
  });

  test('a valid document, the same every time, drawn without a NaN', () => {
    const json = JSON.stringify(doc);
    expect(() => decodeDocument(json)).not.toThrow();
    expect(JSON.stringify(blend(locked, unlocked))).toBe(json);
    for (const t of [0, ...TIMES, 1]) expect(pathAt(doc, t)).not.toMatch(/NaN|Infinity/);
  });
});

describe('a hollow chevron turned over (CoreUI): the lines turn about their crossings', () => {
  const a = icon('@coreui/icons/svg/free/cil-chevron-bottom.svg'), b = icon('@coreui/icons/svg/free/cil-chevron-top.svg');
  const doc = blend(a, b);

  test('the crossings of the two rings are pinned, and the ink both ends paint there stays painted', () => {
    expect(doc.quality!.chosen).toBe(`${BAND_CHANGE}, crossings kept still`);
    expect(doc.quality!.tried.some((t) => t.change === BAND_CHANGE)).toBe(true);
    // The blend the crossings replace spun the ring and kept 0.27 of the common ink; this one
    // flattens it to a bar and back, keeping most of it, at the lines' own weight.
    const ink = viewedInk(doc, a, b);
    expect(ink.minSharedKept).toBeGreaterThanOrEqual(0.7);
    expect(ink.maxWeightDrift).toBeLessThanOrEqual(MAX_WEIGHT_DRIFT);
  });

  test('every crossing stays painted: within a quarter of the line width of its line (which paints half the width either side), in every frame', () => {
    const ends = [...frameContours(doc, 0), ...frameContours(doc, 1)];
    const xs = ends.flatMap((c) => c.points.filter((_, i) => i % 2 === 0)), ys = ends.flatMap((c) => c.points.filter((_, i) => i % 2 === 1));
    const extent = Math.max(Math.max(...xs) - Math.min(...xs), Math.max(...ys) - Math.min(...ys));
    const anchors = crossingAnchors(frameContours(doc, 0), frameContours(doc, 1), extent, 64);
    // The two rings cross at six points.
    expect(anchors).toHaveLength(6);
    const w = doc.stroke!.width[0];
    for (const t of TIMES) {
      const lines = frameContours(doc, t).map((c) => flattenContour(c, w / 100).vertices);
      for (const { from: [x, y] } of anchors) {
        let d = Infinity;
        for (const v of lines) for (let k = 0; k + 3 < v.length; k += 2) d = Math.min(d, segmentDistance(x, y, v[k], v[k + 1], v[k + 2], v[k + 3]));
        expect(d).toBeLessThan(w / 4);
      }
    }
  });

  test('its ends repaint the inputs', () => {
    expect(repaints(doc, 0, a)).toBeGreaterThanOrEqual(0.95);
    expect(repaints(doc, 1, b)).toBeGreaterThanOrEqual(0.95);
  });
});

/** Distance from (px, py) to the segment (ax, ay)–(bx, by). */
function segmentDistance(px: number, py: number, ax: number, ay: number, bx: number, by: number): number {
  const dx = bx - ax, dy = by - ay, L = dx * dx + dy * dy;
  const u = L > 0 ? Math.max(0, Math.min(1, ((px - ax) * dx + (py - ay) * dy) / L)) : 0;
  return Math.hypot(ax + u * dx - px, ay + u * dy - py);
}

describe('when the centre lines are tried, and when not', () => {
  test('bandInputs gives the same lines, or none, whichever end comes first (it screens the end that spreads more first)', () => {
    const pairs: Array<[string, string]> = [
      ['@carbon/icons/svg/32/locked.svg', '@carbon/icons/svg/32/unlocked.svg'],
      // The outlined heart passes its screen, the filled one (spread 1.07 against 1.02) does not.
      ['@mdi/svg/svg/heart-outline.svg', '@mdi/svg/svg/heart.svg'],
      ['@mdi/svg/svg/bell.svg', '@mdi/svg/svg/bell-off.svg'],
    ];
    const read = (f: string) => icon(f);
    const staged = (s: Shape) => stagedCentreLines(s.contours, s.fillRule, 0.95);
    const outline = read(pairs[1][0]), filled = read(pairs[1][1]);
    expect(staged(outline)!.passes()).toBe(true);
    expect(staged(filled)!.passes()).toBe(false);
    expect(staged(filled)!.spread).toBeGreaterThan(staged(outline)!.spread);
    for (const [fa, fb] of pairs) {
      const a = read(fa), b = read(fb);
      const ab = bandInputs(a.contours, a.fillRule, b.contours, b.fillRule);
      const ba = bandInputs(b.contours, b.fillRule, a.contours, a.fillRule);
      expect(ba === null ? null : { a: ba.b, b: ba.a }).toEqual(ab);
    }
    const [la, ul] = pairs[0].map(read);
    expect(bandInputs(la.contours, la.fillRule, ul.contours, ul.fillRule)).not.toBeNull();
  });

  test('plus → x (Material Symbols): no still fragments of the crossing under a turning cross, the bars turn at their width', () => {
    const a = icon('@material-symbols/svg-400/outlined/add.svg'), b = icon('@material-symbols/svg-400/outlined/close.svg');
    const doc = blend(a, b);
    // The filled guard's blend laid the patch where the bars cross still under the turning
    // bars, and did not let the weight drift: that alone no longer keeps the centre lines away.
    const filled = blend(a, b, { centreLines: false });
    expect(filled.quality!.chosen).toBe('shared ink kept still');
    expect(filled.quality!.ink!.weightDrift!).toBeLessThanOrEqual(MAX_WEIGHT_DRIFT);
    expect(doc.stroke).toBeDefined();
    expect(doc.quality!.chosen!.startsWith(BAND_CHANGE)).toBe(true);
    // Two lines, turning: no contour of the document stays still.
    expect(doc.contours).toHaveLength(2);
    for (const c of doc.contours) expect(c.from.points).not.toEqual(c.to.points);
    const ink = viewedInk(doc, a, b);
    expect(ink.maxWeightDrift).toBeLessThanOrEqual(MAX_WEIGHT_DRIFT);
    expect(repaints(doc, 0, a)).toBeGreaterThanOrEqual(0.95);
    expect(repaints(doc, 1, b)).toBeGreaterThanOrEqual(0.95);
  });

  test('wantsBands: a blend that drifts or crosses, or keeps an incidental overlap as still fragments', () => {
    const base = blend(a0, a0);
    const withQ = (chosen: string | null, drift: number, clean = true): BlendDocumentV1 => ({ ...base, quality: { ...base.quality!, chosen, clean, ink: { sharedKept: 1, weightDrift: drift } } });
    const alike = () => true, apart = () => false;
    expect(wantsBands(withQ(null, 0.2), alike)).toBe(true);
    expect(wantsBands(withQ(null, 0.05, false), alike)).toBe(true);
    expect(wantsBands(withQ(null, 0.05), apart)).toBe(false);
    expect(wantsBands(withQ('shared ink kept still', 0.05), alike)).toBe(false);
    expect(wantsBands(withQ('shared ink kept still', 0.05), apart)).toBe(true);
    expect(wantsBands(withQ('pairing: pair every contour that can pair, shared ink kept still', 0.05), apart)).toBe(true);
    expect(wantsBands(withQ('parts that differ vanish and appear in place', 0.05), apart)).toBe(false);
    // Not band-like (no weight measured): never.
    expect(wantsBands({ ...base, quality: { ...base.quality!, chosen: 'shared ink kept still', ink: { sharedKept: 1, weightDrift: null } } }, apart)).toBe(false);
  });

  test('chevrons turned over (Fluent): the line turns at its own width, though the incidental overlap is not kept still', () => {
    const a = icon('@fluentui/svg-icons/icons/chevron_down_24_regular.svg'), b = icon('@fluentui/svg-icons/icons/chevron_up_24_regular.svg');
    const doc = blend(a, b);
    expect(doc.stroke).toBeDefined();
    expect(viewedInk(doc, a, b).maxWeightDrift).toBeLessThanOrEqual(MAX_WEIGHT_DRIFT);
  });

  test('menu → close (three bars, one X outline): two bars become the X\'s strokes at their own width', () => {
    const shape = (d: string): Shape => ({ fillRule: 'nonzero', contours: parsePath(d, { closeSubpaths: true }).map((c) => ({ ...c, area: 0, depth: 0, parent: -1 })) });
    const menu = shape('M3 6h18v2H3zM3 11h18v2H3zM3 16h18v2H3z');
    const close = shape('M5.41 4L4 5.41 10.59 12 4 18.59 5.41 20 12 13.41 18.59 20 20 18.59 13.41 12 20 5.41 18.59 4 12 10.59z');
    const doc = blend(menu, close);
    expect(doc.stroke).toBeDefined();
    expect(doc.stroke!.width[0]).toBeCloseTo(2, 1);
    expect(viewedInk(doc, menu, close).maxWeightDrift).toBeLessThanOrEqual(MAX_WEIGHT_DRIFT);
    // Three lines, one of them with no partner (it shrinks away), and the X's two strokes.
    expect(doc.contours.filter((c) => c.source.from !== null && c.source.to !== null)).toHaveLength(2);
  });

  test('cat → dog (Fluent): the filled blend\'s bands melt into a blob; the centre lines hold the weight though a line crosses itself on the way', () => {
    const a = icon('@fluentui/svg-icons/icons/animal_cat_24_regular.svg'), b = icon('@fluentui/svg-icons/icons/animal_dog_24_regular.svg');
    const filled = blend(a, b, { centreLines: false });
    const fillDrift = judgeInk(a.contours, b.contours, (t) => frameContours(filled, t), { fillRule: a.fillRule, times: TIMES }).maxWeightDrift;
    expect(fillDrift).toBeGreaterThan(2 * MAX_WEIGHT_DRIFT);
    const doc = blend(a, b);
    expect(doc.stroke).toBeDefined();
    expect(viewedInk(doc, a, b).maxWeightDrift).toBeLessThanOrEqual(MAX_WEIGHT_DRIFT);
    // Its ends repaint the inputs.
    expect(repaints(doc, 0, a)).toBeGreaterThan(0.8);
    expect(repaints(doc, 1, b)).toBeGreaterThan(0.8);
  });

  test('a filled blend that holds its weight is not touched: the same document with the option on or off', () => {
    const a = icon('@material-symbols/svg-400/outlined/add.svg'), b = icon('@material-symbols/svg-400/outlined/remove.svg');
    const on = blend(a, b), off = blend(a, b, { centreLines: false });
    expect(on.stroke).toBeUndefined();
    expect(on.quality!.tried.some((t) => t.change.startsWith(BAND_CHANGE))).toBe(false);
    expect(off.options.centreLines).toBe(false);
    const { centreLines: _, ...offOptions } = off.options;
    expect(JSON.stringify({ ...off, options: offOptions })).toBe(JSON.stringify(on));
  });

  test('solid icons and glyph-like fills are no bands: never tried', () => {
    const a = icon('@mdi/svg/svg/bell.svg'), b = icon('@mdi/svg/svg/bell-off.svg');
    const doc = blend(a, b);
    expect(doc.stroke).toBeUndefined();
    expect(doc.quality?.centreLines).toBeUndefined();
  });

  test('off, the option is recorded; anything but a boolean is refused', () => {
    const doc = blend(locked, unlocked, { centreLines: false });
    expect(doc.stroke).toBeUndefined();
    expect(doc.options.centreLines).toBe(false);
    expect(() => blend(locked, unlocked, { centreLines: 'yes' as unknown as boolean })).toThrow(/option "centreLines" must be true or false/);
  });
});

describe('any scale, any place (seeded)', () => {
  test('random line drawings outlined as icon sets do, blended at scales 1e-3 … 1e6 and far from the origin: valid documents, finite frames, ends that repaint the inputs', () => {
    const style = fc.constantFrom<InkStroke>({ cap: 'butt', join: 'miter' }, { cap: 'round', join: 'round' });
    // A zigzag of two or three legs in a 0 … 1000 box, 60 wide.
    const zigzag = fc.record({
      x: fc.integer({ min: 150, max: 400 }), y: fc.integer({ min: 150, max: 400 }), a: fc.double({ min: 0, max: 6.28, noNaN: true }),
      turn: fc.double({ min: 0.5, max: 1.8, noNaN: true }), legs: fc.integer({ min: 2, max: 3 }),
    }).map(({ x, y, a, turn, legs }) => {
      const pts: [number, number][] = [[x, y]];
      for (let i = 0; i < legs; i++) {
        const [px, py] = pts[pts.length - 1];
        pts.push([px + 400 * Math.cos(a), py + 400 * Math.sin(a)]);
        a += i % 2 ? -turn : turn;
      }
      return pts;
    });
    fc.assert(fc.property(zigzag, zigzag, style, fc.constantFrom(1e-3, 1, 1e6), fc.constantFrom(0, 1e9), (za, zb, st, scale, offset) => {
      const shape = (z: [number, number][]): Shape => ({
        fillRule: 'nonzero',
        contours: outlineOfStroke([z.map(([x, y]) => [x * scale + offset, y * scale + offset] as const)], 60 * scale, st)
          .map((c) => ({ ...c, area: 0, depth: 0, parent: -1 })),
      });
      const a = shape(za), b = shape(zb);
      const doc = blend(a, b);
      expect(() => decodeDocument(JSON.stringify(doc))).not.toThrow();
      for (const t of [0, 0.25, 0.5, 0.75, 1]) expect(pathAt(doc, t, { intrinsic })).not.toMatch(/NaN|Infinity/);
      if (doc.stroke) {
        expect(doc.stroke.width[0] / scale).toBeCloseTo(60, 0);
        expect(Math.min(...doc.quality!.centreLines!.fidelity)).toBeGreaterThanOrEqual(0.95);
        expect(repaints(doc, 0, a)).toBeGreaterThanOrEqual(0.93);
        expect(repaints(doc, 1, b)).toBeGreaterThanOrEqual(0.93);
      }
    }), { numRuns: 12, seed: 20261224 });
  });
});

describe('documents that must be painted alike', () => {
  test('a sequence whose steps would mix strokes and fills is all fills', () => {
    const bell = icon('@mdi/svg/svg/bell.svg');
    const seq = blendSequence([locked, unlocked, bell]);
    expect(seq.steps.every((s) => s.stroke === undefined)).toBe(true);
    expect(seq.steps[0].options.centreLines).toBe(false);
  });

  test('a sequence of line icons only keeps its centre lines', () => {
    const seq = blendSequence([locked, unlocked]);
    expect(seq.steps[0].stroke).toBeDefined();
  });
});

describe('the command line\'s batch reads the change', () => {
  test('optionsAfterChange: the request itself, with the stroke blend\'s own change applied', () => {
    const o = resolveBlendOptions({});
    expect(optionsAfterChange(o, BAND_CHANGE)).toEqual(o);
    expect(optionsAfterChange(o, `${BAND_CHANGE}, travel c_t = 2`)!.work.travel).toBe(2);
    expect(optionsAfterChange(o, `${BAND_CHANGE}, no such change`)).toBeUndefined();
  });
});
