// The Android exports (issue 22, item 1): toVectorDrawable and toAnimatedVectorDrawable give XML
// that parses strictly and holds only elements, attributes and value formats Android documents
// (android-xml-check.ts); every pathData an AVD animates can morph into every other
// (PathParser.canMorph); drawn through an independent converter (vector-drawable-svg) the frames
// are the player's (pathAt) within 0.25 px, at the keyframes and between them as Android
// interpolates; the timeline repeats as the options ask; bad input is a typed error, and no
// option or document puts NaN, Infinity or markup into the XML.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync, mkdirSync, readdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { XMLSerializer } from '@xmldom/xmldom';
import fc from 'fast-check';
import { beforeAll, describe, expect, test } from 'vitest';
import { blend } from '../../src/blend/blend.js';
import { ExportError } from '../../src/export/export-error.js';
import { toAnimatedVectorDrawable, toVectorDrawable } from '../../src/export/vector-drawable.js';
import type { BlendDocumentV1 } from '../../src/format/types.js';
import { easings, FormatError, pathAt } from '../../src/player/index.js';
import { intrinsic } from '../../src/player/intrinsic.js';
import { thrown } from '../helpers/thrown.js';
import { androidProblems, attr, type XElement, canMorph, drawnBySvg, interpolatePath, parseXmlStrict, pathNodes, timeline, valueAt, type Timed } from './android-xml-check.js';
import { frameDistance, mapPoints, subpaths, type Subpath } from './path-compare.js';

const FIXTURES = resolve(import.meta.dirname, '../fixtures/format/v1');
const NAMES = ['glyph-B-to-D', 'glyph-o', 'icon-lock', 'open-wave', 'square-to-circle', 'stroke-x-to-check'];
const fixture = (n: string) => JSON.parse(readFileSync(join(FIXTURES, `${n}.json`), 'utf8')) as BlendDocumentV1;
const NODE_MODULES = resolve(import.meta.dirname, '../../node_modules');
/** The path data of an icon file made of <path> elements only (every d, in order). */
const icon = (rel: string) => [...readFileSync(join(NODE_MODULES, rel), 'utf8').matchAll(/<path\b[^>]*\sd="([^"]*)"/g)].map((m) => m[1]).join(' ');

/** Documents: the golden fixtures and blends of real icons (filled, evenodd and stroked). */
const docs: Record<string, BlendDocumentV1> = {};
beforeAll(() => {
  for (const n of NAMES) docs[n] = fixture(n);
  docs['mdi heart → star'] = blend(icon('@mdi/svg/svg/heart.svg'), icon('@mdi/svg/svg/star.svg'));
  docs['mdi circle-outline → square-outline (evenodd)'] = blend(icon('@mdi/svg/svg/circle-outline.svg'), icon('@mdi/svg/svg/square-outline.svg'), { fillRule: 'evenodd' });
  docs['carbon checkmark → close'] = blend(icon('@carbon/icons/svg/32/checkmark.svg'), icon('@carbon/icons/svg/32/close.svg'));
  docs['lucide check → x (stroke)'] = blend(icon('lucide-static/icons/check.svg'), icon('lucide-static/icons/x.svg'), { paint: 'stroke', stroke: { width: 2, cap: 'round', join: 'round' } });
  // A part that appears (the fixture reversed): hidden until it starts to move.
  const rev = fixture('stroke-x-to-check');
  for (const c of rev.contours) {
    [c.from, c.to] = [c.to, c.from];
    c.source = { from: c.source!.to, to: c.source!.from };
    if (c.time) c.time = [1 - c.time[1], 1 - c.time[0]];
  }
  rev.stroke!.width = [rev.stroke!.width[1], rev.stroke!.width[0]];
  docs['stroke-x reversed (a part appears)'] = rev;
  docs['lucide plus → minus (stroke)'] = blend(icon('lucide-static/icons/plus.svg'), icon('lucide-static/icons/minus.svg'), { paint: 'stroke', stroke: { width: [2, 3], cap: 'butt', join: 'miter' } });
}, 120_000);
const ALL = [...NAMES, 'mdi heart → star', 'mdi circle-outline → square-outline (evenodd)', 'carbon checkmark → close', 'lucide check → x (stroke)', 'lucide plus → minus (stroke)', 'stroke-x reversed (a part appears)'];

/** The XML without its names (which may hold "e1" or "NaN"), for checks of how numbers are written. */
const numbersIn = (xml: string) => xml.replace(/android:name="[^"]*"/g, '');
/** Infinity, NaN or an exponent (Android reads plain decimals; a number written as 1e+21 is misread). */
const BAD_NUMBER = /NaN|Infinity|\d[eE][-+]?\d/;

/** The player's frame at document time t in output pixels (the sampling's view box and scale). */
function playerFrame(doc: BlendDocumentV1, t: number, vb: readonly number[], scale: number): Subpath[] {
  return mapPoints(subpaths(pathAt(doc, t, { intrinsic })), (x, y) => [(x - vb[0]) * scale, (y - vb[1]) * scale]);
}

/** The <vector> of an AVD, as a VectorDrawable document of its own with each named path's attributes set to `values`. */
function vectorWith(avd: XElement, values: Map<string, Record<string, string>>): string {
  const vector = avd.getElementsByTagName('vector')[0].cloneNode(true) as XElement;
  for (const p of Array.from(vector.getElementsByTagName('path') as unknown as ArrayLike<XElement>)) {
    for (const [a, v] of Object.entries(values.get(p.getAttribute('android:name')!) ?? {})) p.setAttribute(`android:${a}`, v);
  }
  const xml = new XMLSerializer().serializeToString(vector as never);
  // The serializer declares the namespace the attributes use, once.
  expect(xml.match(/xmlns:android=/g)).toHaveLength(1);
  return xml;
}

/** Every target's animators, by target name. */
function targetsOf(avd: XElement): Map<string, { animators: Timed[]; end: number }> {
  const out = new Map<string, { animators: Timed[]; end: number }>();
  for (const t of Array.from(avd.getElementsByTagName('target') as unknown as ArrayLike<XElement>)) {
    const attr = Array.from(t.childNodes as unknown as ArrayLike<XElement>).find((c) => c.nodeType === 1)!;
    const animation = Array.from(attr.childNodes as unknown as ArrayLike<XElement>).find((c) => c.nodeType === 1)!;
    out.set(t.getAttribute('android:name')!, timeline(animation));
  }
  return out;
}

/** The values Android's animators give every path at `ms` (path data interpolated number by number, floats linearly). */
function valuesAt(targets: Map<string, { animators: Timed[] }>, ms: number): Map<string, Record<string, string>> {
  const out = new Map<string, Record<string, string>>();
  for (const [name, { animators }] of targets) {
    const rec: Record<string, string> = {};
    for (const property of ['pathData', 'strokeWidth', 'strokeAlpha']) {
      const v = valueAt(animators, property, ms);
      if (!v) continue;
      rec[property] = property === 'pathData' ? interpolatePath(v.from, v.to, v.f) : String(Number(v.from) + (Number(v.to) - Number(v.from)) * v.f);
    }
    out.set(name, rec);
  }
  return out;
}

/** Distance in px between what the converter draws of `vectorXml` (paths with an opacity above 0) and the player's frame at t; stroke width too. */
function deviation(doc: BlendDocumentV1, vectorXml: string, t: number, vb: readonly number[], scale: number): number {
  const drawn = drawnBySvg(vectorXml);
  const shown = drawn.paths.filter((p) => p.opacity !== 0);
  let worst = frameDistance(playerFrame(doc, t, vb, scale), shown.flatMap((p) => p.subpaths));
  if (doc.stroke) {
    const w = ((1 - t) * doc.stroke.width[0] + t * doc.stroke.width[1]) * scale;
    for (const p of shown) worst = Math.max(worst, Math.abs(p.strokeWidthPx! - w) / 2);
  }
  return worst;
}

describe('well-formed XML of documented elements, attributes and values', () => {
  for (const n of ALL) {
    test(`${n}: VectorDrawable and AnimatedVectorDrawable parse strictly and hold only what Android documents`, () => {
      const doc = docs[n];
      for (const options of [{}, { color: '#80ff8800', width: 48, name: 'morph_icon' }, { viewBox: [-3, 2.5, 40, 30] as const, frames: 5, iterations: 3 }]) {
        for (const r of [toVectorDrawable(doc, options), toAnimatedVectorDrawable(doc, options)]) {
          const x = parseXmlStrict(r.xml);
          expect(androidProblems(x)).toEqual([]);
          expect(numbersIn(r.xml)).not.toMatch(BAD_NUMBER);
        }
      }
    });
  }

  test('the checker finds what Android does not document (so the passing cases mean something)', () => {
    const good = toAnimatedVectorDrawable(docs['stroke-x-to-check'], { frames: 3 }).xml;
    const bad = [
      good.replace('android:strokeLineCap="round"', 'android:strokeLineCap="rounded"'),
      good.replace('android:strokeWidth="2"', 'android:stroke-width="2"'),
      good.replace('android:valueType="pathType"', 'android:valueType="floatType"'),
      good.replace('<target android:name="shapeblend_0">', '<target android:name="nothing">'),
      good.replace('android:strokeColor="#FF000000"', 'android:strokeColor="black"'),
      good.replace('android:width="18dp"', 'android:width="18"'),
      good.replace('<aapt:attr name="android:drawable">', '<aapt:attr name="android:animation">'),
      good.replace('android:ordering="sequentially"', 'android:ordering="sequential"'),
    ];
    for (const b of bad) {
      expect(b).not.toBe(good);
      expect(androidProblems(parseXmlStrict(b)).length).toBeGreaterThan(0);
    }
    expect(() => parseXmlStrict(good.replace('</target>', '</targets>'))).toThrow();
  });
});

describe('every pathData of an AVD morphs into every other (PathParser.canMorph)', () => {
  for (const n of ALL) {
    test(`${n}: one command structure across the drawable and every animator; the sequence is continuous`, () => {
      const r = toAnimatedVectorDrawable(docs[n], { alternate: true, iterations: 2 });
      const x = parseXmlStrict(r.xml).documentElement as unknown as XElement;
      const initial = new Map(Array.from(x.getElementsByTagName('path') as unknown as ArrayLike<XElement>).map((p) => [p.getAttribute('android:name')!, p.getAttribute('android:pathData')!]));
      const targets = targetsOf(x);
      expect([...targets.keys()].sort()).toEqual([...initial.keys()].sort());
      for (const [name, { animators }] of targets) {
        const path = animators.filter((a) => a.property === 'pathData').sort((a, b) => a.start - b.start);
        // Two keyframes: one animator repeating itself; more: every interval of both runs.
        if (r.sampling.keyframes.length === 2) expect(path.map((a) => [a.repeatCount, a.repeatMode])).toEqual([[1, 'reverse']]);
        else expect(path.length).toBe(2 * (r.sampling.keyframes.length - 1));
        for (const a of path) {
          expect(canMorph(initial.get(name)!, a.from), name).toBe(true);
          expect(canMorph(a.from, a.to), name).toBe(true);
          expect(a.interpolator).toBe('@android:anim/linear_interpolator');
        }
        // Each starts where the previous ended, at the value it ended with.
        path.forEach((a, i) => {
          if (i === 0) return expect([a.start, a.from]).toEqual([0, initial.get(name)]);
          expect(a.start).toBe(path[i - 1].start + path[i - 1].duration);
          expect(a.from).toBe(path[i - 1].to);
        });
        // One node per command: M (2 numbers), C (6), Z (0).
        for (const node of pathNodes(path[0].from)) expect({ M: 2, C: 6, Z: 0 }[node.type]).toBe(node.params.length);
      }
      // Paths whose numbers differ in count do not morph (the rule is not vacuous).
      expect(canMorph('M0 0C1 1 2 2 3 3Z', 'M0 0C1 1 2 2 3 3C4 4 5 5 6 6Z')).toBe(false);
      expect(canMorph('M0 0C1 1 2 2 3 3Z', 'M0 0L1 1 2 2 3 3Z')).toBe(false);
    });
  }
});

describe('geometry against the player, through vector-drawable-svg', () => {
  const measured: Record<string, number> = {};
  for (const n of ALL) {
    test(`${n}: the VectorDrawable is pathAt(doc, 0) within 0.25 px; size, viewport and paint as the document`, () => {
      const doc = docs[n];
      for (const options of [{}, { width: 96 }, { viewBox: [-5, -7, 60, 50] as const, width: 120 }]) {
        const r = toVectorDrawable(doc, options);
        const { viewBox: vb, scale } = r.sampling;
        const drawn = drawnBySvg(r.xml);
        expect(drawn.width).toBeCloseTo(r.sampling.width, 3);
        expect(drawn.height).toBeCloseTo(r.sampling.height, 3);
        const d = deviation(doc, r.xml, 0, vb, scale);
        measured[`${n} vd`] = Math.max(measured[`${n} vd`] ?? 0, d);
        expect(d).toBeLessThanOrEqual(0.25);
        for (const p of drawn.paths) {
          if (doc.stroke) expect([p.fill, p.stroke, p.cap, p.join]).toEqual(['none', '#000000FF', doc.stroke.cap, doc.stroke.join]);
          else expect([p.fill, p.fillRule ?? 'nonzero']).toEqual(['#000000FF', doc.fillRule]);
        }
        expect(r.minSdk).toBe(doc.fillRule === 'evenodd' && !doc.stroke ? 24 : 21);
      }
    });

    test(`${n}: the AVD at every keyframe and between (Android's linear interpolation) is the player's frame within 0.25 px`, () => {
      const doc = docs[n];
      const D = 1000;
      const easing = n === 'glyph-o' ? 'easeInOut' : 'linear';
      const r = toAnimatedVectorDrawable(doc, { duration: D, easing, iterations: 2, alternate: true });
      const x = parseXmlStrict(r.xml).documentElement as unknown as XElement;
      const targets = targetsOf(x);
      const { viewBox: vb, scale } = r.sampling;
      expect(r.totalMs).toBe(2 * D);
      // Times: every animator's start and 1/4, 1/2, 3/4 into it, on both runs (the second backwards).
      const times = new Set<number>([2 * D]);
      for (const { animators } of targets.values()) {
        for (const a of animators.filter((z) => z.property === 'pathData')) for (const f of [0, 0.25, 0.5, 0.75]) times.add(a.start + f * a.duration);
      }
      let worst = 0;
      for (const ms of times) {
        const s = ms <= D ? ms / D : 2 - ms / D;
        const t = easings[easing](s);
        const d = deviation(doc, vectorWith(x, valuesAt(targets, ms)), t, vb, scale);
        worst = Math.max(worst, d);
      }
      measured[`${n} avd`] = worst;
      expect(worst).toBeLessThanOrEqual(0.25);
    });
  }

  test('stroked contours the player leaves out have strokeAlpha 0 exactly where it draws nothing of them', () => {
    for (const n of ALL.filter((m) => docs[m].stroke)) {
      const doc = docs[n];
      const D = 1000;
      const r = toAnimatedVectorDrawable(doc, { duration: D, iterations: 2 });
      const targets = targetsOf(parseXmlStrict(r.xml).documentElement as unknown as XElement);
      const initial = parseXmlStrict(r.xml).getElementsByTagName('path');
      let hiddenSomewhere = false;
      // The VectorDrawable (frame 0) holds the stroked contours the player draws at t = 0, no others.
      const drawnAt0 = doc.contours.filter((c) => pathAt({ ...doc, contours: [c] }, 0, { intrinsic }) !== '').length;
      expect(parseXmlStrict(toVectorDrawable(doc).xml).getElementsByTagName('path').length, n).toBe(drawnAt0);
      doc.contours.forEach((c, i) => {
        const name = `shapeblend_${i}`;
        const alpha0 = Array.from(initial as unknown as ArrayLike<XElement>).find((p) => p.getAttribute('android:name') === name)!;
        const switches = r.sampling.hidden[i];
        for (let q = 0; q <= 2000; q += 2) {
          const s = q <= D ? q / D : 2 - q / D;
          const near = [switches.until, switches.from].some((w) => w !== null && Math.abs(w * D - (q <= D ? q : 2 * D - q)) <= 1);
          if (near) continue;
          const draws = pathAt({ ...doc, contours: [c] }, s, { intrinsic }) !== '';
          const v = valueAt(targets.get(name)!.animators, 'strokeAlpha', q);
          const alpha = v ? Number(v.from) : Number(attr(alpha0, 'android:strokeAlpha') ?? 1);
          expect(alpha, `${n} contour ${i} at ${q} ms`).toBe(draws ? 1 : 0);
          if (!draws) hiddenSomewhere = true;
        }
      });
      if (n.startsWith('stroke-x')) expect(hiddenSomewhere, n).toBe(true);
    }
  });

  test('the largest deviations measured (for the report)', () => {
    // Runs after the tests above in this file (vitest runs a file's tests in order).
    const values = Object.values(measured);
    expect(values.length).toBeGreaterThan(0);
    expect(Math.max(...values)).toBeLessThanOrEqual(0.25);
    if (process.env.SHOW_DEVIATION) console.log(JSON.stringify(measured, null, 1));
  });
});

describe('timeline: runs, direction and repetition', () => {
  test('two keyframes: each animator repeats itself (repeatCount −1, repeatMode reverse; restart without alternate; n − 1 for n runs)', () => {
    const doc = docs['square-to-circle'];
    const cases: Array<[object, string, string]> = [
      [{ frames: 2 }, '-1', 'reverse'], [{ frames: 2, alternate: false }, '-1', 'restart'], [{ frames: 2, iterations: 3 }, '2', 'reverse'],
    ];
    for (const [o, count, mode] of cases) {
      const r = toAnimatedVectorDrawable(doc, o);
      expect(r.restartOnEnd).toBe(false);
      const a = parseXmlStrict(r.xml).getElementsByTagName('objectAnimator');
      expect(a.length).toBe(1);
      expect([a[0].getAttribute('android:repeatCount'), a[0].getAttribute('android:repeatMode')]).toEqual([count, mode]);
    }
    const once = toAnimatedVectorDrawable(doc, { frames: 2, iterations: 1 });
    expect(attr(parseXmlStrict(once.xml).getElementsByTagName('objectAnimator')[0], 'android:repeatCount')).toBe(null);
    expect(once.totalMs).toBe(1000);
  });

  test('more keyframes: finite runs are written out (backwards every other run with alternate); infinite ones hold one cycle to restart', () => {
    const doc = docs['glyph-o'];
    for (const [o, runs, restart] of [[{ iterations: 3, frames: 5 }, 3, false], [{ iterations: 3, frames: 5, alternate: false }, 3, false], [{ frames: 5 }, 2, true], [{ frames: 5, alternate: false }, 1, true]] as const) {
      const r = toAnimatedVectorDrawable(doc, { ...o, duration: 800 });
      expect(r.restartOnEnd).toBe(restart);
      expect(r.totalMs).toBe(runs * 800);
      const x = parseXmlStrict(r.xml).documentElement as unknown as XElement;
      const { animators, end } = targetsOf(x).get('shapeblend')!;
      expect(end).toBe(runs * 800);
      const path = animators.filter((a) => a.property === 'pathData');
      expect(path).toHaveLength(runs * 4);
      expect(path.every((a) => a.repeatCount === 0)).toBe(true);
      // The second run is the first backwards with alternate, the first again without.
      const second = path.slice(4, 8).map((a) => [a.from, a.to]);
      const first = path.slice(0, 4).map((a) => [a.from, a.to]);
      if (runs > 1) expect(second).toEqual('alternate' in o ? first : first.map(([p, q]) => [q, p]).reverse());
    }
  });

  test('keyframe times are whole milliseconds, rounded once on the timeline (no drift)', () => {
    const r = toAnimatedVectorDrawable(docs['glyph-o'], { frames: 4, duration: 1000, iterations: 1 });
    const { animators } = targetsOf(parseXmlStrict(r.xml).documentElement as unknown as XElement).get('shapeblend')!;
    expect(animators.map((a) => a.duration)).toEqual([333, 334, 333]);
  });
});

describe('bad input: typed errors naming the problem', () => {
  const exporters = [toVectorDrawable, toAnimatedVectorDrawable];
  test('colours Android does not read are bad-option at options.color; its four forms are taken', () => {
    const doc = docs['square-to-circle'];
    for (const color of ['red', 'rgb(1, 2, 3)', '#12345', '#1234567', '#ggg', '"/><x/>', 'currentColor', 5 as unknown as string]) {
      for (const f of exporters) {
        const e = thrown(() => f(doc, { frames: 2, color }));
        expect(e).toBeInstanceOf(ExportError);
        expect(e).toMatchObject({ code: 'bad-option', path: 'options.color' });
        expect(e.message).toMatch(/^options\.color: expected an Android colour: #RGB, #ARGB, #RRGGBB or #AARRGGBB/);
      }
    }
    for (const color of ['#f80', '#8f80', '#ff8800', '#80ff8800']) expect(toVectorDrawable(doc, { frames: 2, color }).xml).toContain(`android:fillColor="${color}"`);
  });

  test('names that are not Android names (a hyphen, quotes, angle brackets) are bad-option at options.name', () => {
    for (const name of ['morph-icon', '"/><script/>', "a'b", '1st', '', 'x'.repeat(65)]) {
      for (const f of exporters) expect(thrown(() => f(docs['square-to-circle'], { frames: 2, name }))).toMatchObject({ name: 'ExportError', code: 'bad-option', path: 'options.name' });
    }
  });

  test('iterations that are not whole runs, and durations past an int, are bad-option', () => {
    const doc = docs['square-to-circle'];
    expect(thrown(() => toAnimatedVectorDrawable(doc, { iterations: 2.5 }))).toMatchObject({ code: 'bad-option', path: 'options.iterations' });
    expect(thrown(() => toAnimatedVectorDrawable(doc, { duration: 2 ** 31 }))).toMatchObject({ code: 'bad-option', path: 'options.duration' });
    expect(thrown(() => toAnimatedVectorDrawable(doc, { frames: 3, duration: 2 ** 30, iterations: 4 }))).toMatchObject({ code: 'bad-option', path: 'options.iterations' });
    // The shared options are checked as for every exporter.
    for (const [o, path] of [[{ frames: 1 }, 'options.frames'], [{ duration: 0 }, 'options.duration'], [{ easing: 'bounce' }, 'options.easing'], [{ width: -1 }, 'options.width']] as const) {
      for (const f of exporters) expect(thrown(() => f(doc, o as never))).toMatchObject({ code: 'bad-option', path });
    }
    expect(thrown(() => toVectorDrawable(doc, 'x' as never))).toMatchObject({ code: 'bad-option', path: 'options.' });
  });

  test('too many runs to write out is too-large at options.iterations, at once', () => {
    const e = thrown(() => toAnimatedVectorDrawable(docs['glyph-B-to-D'], { frames: 50, iterations: 100_000 }));
    expect(e).toMatchObject({ name: 'ExportError', code: 'too-large', path: 'options.iterations' });
  });

  test('not a document, a broken one, an empty one: the other exporters\' errors', () => {
    const doc = docs['square-to-circle'];
    for (const f of exporters) {
      expect(() => f({ cases: [] } as never)).toThrow(FormatError);
      const broken = structuredClone(doc);
      broken.contours[0].to.points[3] = NaN;
      expect(() => f(broken)).toThrow(/^\$\.contours\[0\]\.to\.points\[3\]: bad-value$/);
      expect(thrown(() => f({ ...doc, contours: [] }))).toMatchObject({ name: 'ExportError', code: 'empty-document' });
    }
  });
});

describe('hostile input never breaks the XML', () => {
  test('Tiny coordinates at a high precision are written as plain decimals (was: String(3.3e-9) writes "3.3e-9", an exponent the brief\'s writer must not emit)', () => {
    const doc = structuredClone(docs['square-to-circle']);
    for (const c of doc.contours) for (const end of [c.from, c.to]) end.points = end.points.map((v) => v * 1e-9);
    doc.options = { ...doc.options, precision: 13 };
    for (const f of [toVectorDrawable, toAnimatedVectorDrawable]) {
      const r = f(doc, { frames: 3, width: 100 });
      expect(androidProblems(parseXmlStrict(r.xml))).toEqual([]);
      expect(numbersIn(r.xml)).not.toMatch(BAD_NUMBER);
      // The numbers read back are the keyframe's, none lost to the notation.
      const d = /android:pathData="([^"]*)"/.exec(r.xml)![1];
      expect(pathNodes(d).flatMap((n) => n.params)).toEqual(r.sampling.keyframes[0].contours[0]);
    }
    // Sizes past 1e21 dp (JavaScript's exponent threshold) are plain digits too.
    expect(numbersIn(toVectorDrawable(docs['square-to-circle'], { frames: 2, width: 1e25 }).xml)).not.toMatch(BAD_NUMBER);
  });

  test('A document at the decoder\'s largest coordinates (1e14) exports well-formed XML of plain decimals', () => {
    const doc = structuredClone(docs['square-to-circle']);
    for (const c of doc.contours) for (const end of [c.from, c.to]) end.points = end.points.map((v) => v * 1e12);
    for (const f of [toVectorDrawable, toAnimatedVectorDrawable]) {
      const r = f(doc, { frames: 2 });
      expect(androidProblems(parseXmlStrict(r.xml))).toEqual([]);
      expect(numbersIn(r.xml)).not.toMatch(BAD_NUMBER);
    }
  });

  test('options that scale the document past a 32-bit float are not-finite (Android would read Infinity)', () => {
    const doc = docs['square-to-circle'];
    for (const f of [toVectorDrawable, toAnimatedVectorDrawable]) {
      expect(thrown(() => f(doc, { frames: 2, viewBox: [0, 0, 1e-10, 1e-10], width: 1e300 }))).toMatchObject({ name: 'ExportError', code: 'not-finite', path: 'options.width' });
      expect(thrown(() => f(doc, { frames: 2, width: 1e39 }))).toMatchObject({ name: 'ExportError', code: 'not-finite', path: 'options.width' });
      // A size that rounds to 0 dp is refused too.
      expect(thrown(() => f(doc, { frames: 2, width: 1e-6 }))).toMatchObject({ name: 'ExportError', code: 'bad-option', path: 'options.width' });
    }
  });

  test('a stroke cap that passes the check and then reads as markup never reaches the XML', () => {
    for (const field of ['cap', 'join'] as const) {
      for (const f of [toVectorDrawable, toAnimatedVectorDrawable]) {
        const doc = structuredClone(docs['stroke-x-to-check']);
        let reads = 0;
        const valid = doc.stroke![field];
        Object.defineProperty(doc.stroke, field, { get: () => (reads++ === 0 ? valid : '"/><script>alert(1)</script>'), enumerable: true });
        let xml = '';
        try {
          xml = f(doc, { frames: 2 }).xml;
        } catch (e) {
          expect(e).toBeInstanceOf(FormatError);
          continue;
        }
        expect(xml).not.toContain('<script');
        expect(androidProblems(parseXmlStrict(xml))).toEqual([]);
      }
    }
  });

  test('seeded property: any options give well-formed XML of documented values, or a typed error', () => {
    const doc = docs['stroke-x-to-check'];
    const fill = docs['glyph-o'];
    // Each option mostly a usable value, sometimes a hostile one (markup, a string XML cannot
    // hold, a number no export may write): both endings are reached.
    const mostly = <T, U>(good: fc.Arbitrary<T>, bad: fc.Arbitrary<U>) => fc.oneof({ arbitrary: good, weight: 6 }, { arbitrary: bad, weight: 1 });
    const hostileText = fc.oneof(fc.string(), fc.constantFrom('"/><x/>', "'", '<!--', ']]>', '&amp;', '\u0000', '--', 'a-b', '\ud800'));
    const hostileNumber = fc.oneof(fc.double(), fc.constantFrom(0, -1, 1e-300, 1e300, 1e39, Infinity, NaN));
    const options = fc.record({
      duration: mostly(fc.integer({ min: 1, max: 5000 }), hostileNumber),
      frames: mostly(fc.integer({ min: 2, max: 9 }), hostileNumber),
      color: mostly(fc.constantFrom('#abc', '#8abc', '#aabbcc', '#80aabbcc'), hostileText),
      name: mostly(fc.stringMatching(/^[a-z_][a-z0-9_]{0,10}$/), hostileText),
      iterations: mostly(fc.oneof(fc.integer({ min: 1, max: 4 }), fc.constant('infinite' as const)), hostileNumber),
      alternate: fc.boolean(),
      width: mostly(fc.double({ min: 1, max: 4000, noNaN: true }), hostileNumber),
      viewBox: mostly(fc.tuple(fc.integer({ min: -50, max: 50 }), fc.integer({ min: -50, max: 50 }), fc.integer({ min: 1, max: 200 }), fc.integer({ min: 1, max: 200 })), fc.tuple(hostileNumber, hostileNumber, hostileNumber, hostileNumber)),
      easing: fc.constantFrom('linear', 'easeInOut'),
    }, { requiredKeys: [] });
    let made = 0, refused = 0;
    fc.assert(fc.property(options, fc.boolean(), fc.boolean(), (o, stroked, animated) => {
      const f = animated ? toAnimatedVectorDrawable : toVectorDrawable;
      let xml: string;
      try {
        xml = f(stroked ? doc : fill, { ...o, maxFrames: 40 } as never).xml;
      } catch (e) {
        expect(e).toBeInstanceOf(ExportError);
        expect((e as ExportError).path).toMatch(/^options\./);
        refused++;
        return;
      }
      made++;
      expect(numbersIn(xml)).not.toMatch(BAD_NUMBER);
      expect(androidProblems(parseXmlStrict(xml))).toEqual([]);
    }), { numRuns: 100 });
    expect(made).toBeGreaterThan(5);
    expect(refused).toBeGreaterThan(5);
  }, 20_000);
});

/** aapt2 (Debian's aapt package ships it) when installed: `aapt2 compile` must take the one-file AVD and split out its inline resources. */
const aapt2 = (() => {
  try {
    execFileSync('aapt2', ['version'], { stdio: 'pipe' });
    return true;
  } catch {
    return false;
  }
})();

describe.skipIf(!aapt2)('aapt2 compile (when installed: apt-get install aapt)', () => {
  test('the AVD compiles and its aapt:attr blocks become resources of their own (1 drawable + 1 animation per target)', () => {
    const dir = mkdtempSync(join(tmpdir(), 'shapeblend-aapt2-'));
    try {
      mkdirSync(join(dir, 'res', 'drawable'), { recursive: true });
      mkdirSync(join(dir, 'out'));
      const doc = docs['stroke-x-to-check'];
      writeFileSync(join(dir, 'res', 'drawable', 'morph.xml'), toAnimatedVectorDrawable(doc, { frames: 4 }).xml);
      writeFileSync(join(dir, 'res', 'drawable', 'frame.xml'), toVectorDrawable(doc).xml);
      execFileSync('aapt2', ['compile', join(dir, 'res', 'drawable', 'morph.xml'), join(dir, 'res', 'drawable', 'frame.xml'), '-o', join(dir, 'out')], { stdio: 'pipe', timeout: 20_000 });
      expect(readdirSync(join(dir, 'out')).sort()).toEqual(['drawable_frame.xml.flat', 'drawable_morph.xml.flat']);
      const apc = execFileSync('aapt2', ['dump', 'apc', join(dir, 'out', 'drawable_morph.xml.flat')], { encoding: 'utf8', timeout: 20_000 });
      const resources = [...apc.matchAll(/Resource: (\S+)/g)].map((m) => m[1]);
      expect(resources).toEqual(['drawable/morph', ...Array.from({ length: 1 + doc.contours.length }, (_, i) => `drawable/$morph__${i}`)]);
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });
});
