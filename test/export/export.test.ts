// The exporters in Node: keyframes are the player's frames (pathAt) with one command structure,
// their interpolation stays within the tolerance, and the CSS, SMIL and Lottie texts hold what
// the engines need (keyframe counts and times, paint, visibility, valid JSON); bad input is a
// typed error naming the problem.
import { readFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { describe, expect, test } from 'vitest';
import { ExportError, resolveOptions, sampleBlend, toCssKeyframes, toLottie, toSmil, type Keyframe, type LottieShape } from '../../src/export/index.js';
import { heldVisibility, hiddenOnCycle, interpolatedVisibility } from '../../src/export/timeline.js';
import { pathData } from '../../src/export/sample.js';
import type { BlendDocumentV1 } from '../../src/format/types.js';
import { easings, FormatError, pathAt } from '../../src/player/index.js';
import { intrinsic } from '../../src/player/intrinsic.js';
import { isPoint, subpaths } from './path-compare.js';

const dir = resolve(import.meta.dirname, '../fixtures/format/v1');
const NAMES = ['glyph-B-to-D', 'glyph-o', 'icon-lock', 'open-wave', 'square-to-circle', 'stroke-x-to-check'];
const load = (n: string) => JSON.parse(readFileSync(join(dir, `${n}.json`), 'utf8')) as BlendDocumentV1;
const docs = Object.fromEntries(NAMES.map((n) => [n, load(n)]));

/** The command letters of path data, runs of C counted: "MC31ZMC16Z". */
const structure = (d: string) => d.replace(/[^MCZ]/g, '').replace(/C+/g, (m) => `C${m.length}`);
/** Structure of a keyframe: segment counts per contour. */
const shape = (k: Keyframe) => k.contours.map((c) => (c.length - 2) / 6).join(',');
/** The frame at document time t as the sampler makes it (a constant easing puts it at both keyframes). */
const frameAt = (doc: BlendDocumentV1, t: number) => sampleBlend(doc, resolveOptions({ frames: 2, easing: () => t })).keyframes[0];
/** Path data of the contours the player draws in a keyframe. */
const drawn = (k: Keyframe, doc: BlendDocumentV1) => pathData(k, doc.contours.map((c) => c.closed), k.visible.flatMap((v, i) => (v ? [i] : [])));

describe('one command structure in every frame', () => {
  test('pathAt itself changes structure where a part vanishes (so the exporter must pad), and only there', () => {
    const changes: Record<string, string[]> = {};
    for (const n of NAMES) {
      const seen = new Set<string>();
      for (let k = 0; k <= 200; k++) seen.add(structure(pathAt(docs[n], k / 200, { intrinsic })));
      changes[n] = [...seen];
    }
    // The documents with a part that vanishes over [0, 0.3] lose it from t = 0.3 on.
    for (const n of ['glyph-B-to-D', 'icon-lock', 'stroke-x-to-check']) {
      expect(changes[n], n).toHaveLength(2);
      expect(structure(pathAt(docs[n], 0.29, { intrinsic }))).not.toBe(structure(pathAt(docs[n], 0.3, { intrinsic })));
    }
    for (const n of ['glyph-o', 'open-wave', 'square-to-circle']) expect(changes[n], n).toHaveLength(1);
  });

  for (const n of NAMES) {
    test(`${n}: 201 keyframes share one structure, and each is pathAt's frame number for number`, () => {
      const doc = docs[n];
      const s = sampleBlend(doc, resolveOptions({ frames: 201 }));
      expect(s.keyframes).toHaveLength(201);
      expect(new Set(s.keyframes.map(shape)).size).toBe(1);
      for (const k of s.keyframes) {
        expect(k.t).toBe(k.s);
        expect(drawn(k, doc)).toBe(pathAt(doc, k.t, { intrinsic }));
        // The contours not drawn are points (at their collapsed end).
        k.visible.forEach((v, i) => {
          if (!v) expect(isPoint({ pts: k.contours[i], closed: false })).toBe(true);
        });
      }
    });
  }

  test('a knot span of zero width at one end only becomes a segment of zero length there', () => {
    const doc = structuredClone(docs['square-to-circle']);
    const k = doc.contours[0].to.knots;
    const j = k.findIndex((x, i) => i >= 3 && i < k.length - 5 && k[i + 1] === x && k[i + 2] > x);
    expect(j).toBeGreaterThan(0);
    k[j + 1] = (k[j] + k[j + 2]) / 2; // the span [k_j, k_j+1] now has width at t = 1 only
    expect(structure(pathAt(doc, 0))).not.toBe(structure(pathAt(doc, 0.5)));
    const s = sampleBlend(doc, resolveOptions({ frames: 11 }));
    expect(new Set(s.keyframes.map(shape)).size).toBe(1);
    for (const f of s.keyframes.slice(1)) expect(drawn(f, doc)).toBe(pathAt(doc, f.t));
    // At t = 0 the padded frame is pathAt's once its zero-length segment is dropped.
    const first = subpaths(drawn(s.keyframes[0], doc))[0];
    const seg: number[][] = [];
    for (let i = 2; i < first.pts.length; i += 6) seg.push(first.pts.slice(i, i + 6));
    const zero = seg.filter((q, i) => { const [x, y] = i === 0 ? first.pts : seg[i - 1].slice(4); return q.every((v, m) => v === (m % 2 ? y : x)); });
    expect(zero).toHaveLength(1);
    const kept = [first.pts.slice(0, 2), ...seg.filter((q) => !zero.includes(q))].flat();
    expect(subpaths(pathAt(doc, 0))[0].pts).toEqual(kept);
  });
});

describe('default keyframes: within the tolerance, where they are needed', () => {
  for (const n of NAMES) {
    for (const easing of ['linear', 'easeInOut'] as const) {
      test(`${n}, ${easing}: between keyframes linear interpolation stays within 0.25 px of the true frame (16 probes per interval)`, () => {
        const doc = docs[n];
        const s = sampleBlend(doc, resolveOptions({ easing }));
        expect(s.maxDeviationPx).toBeLessThanOrEqual(0.25);
        let worst = 0;
        const ks = s.keyframes;
        for (let i = 0; i + 1 < ks.length; i++) {
          for (let q = 1; q < 16; q++) {
            const f = q / 16;
            const truth = frameAt(doc, easings[easing](ks[i].s + (ks[i + 1].s - ks[i].s) * f));
            truth.contours.forEach((r, c) => {
              if (doc.stroke && !truth.visible[c]) return;
              const a = ks[i].contours[c], b = ks[i + 1].contours[c];
              for (let m = 0; m < r.length; m += 2) worst = Math.max(worst, Math.hypot(a[m] + (b[m] - a[m]) * f - r[m], a[m + 1] + (b[m + 1] - a[m + 1]) * f - r[m + 1]));
            });
          }
        }
        expect(worst * s.scale).toBeLessThanOrEqual(0.25 * 1.05);
      });
    }
  }

  test('a part that stops moving at t = 0.3 gets a keyframe there; evenly spaced keyframes would need hundreds', () => {
    const doc = docs['glyph-B-to-D'];
    expect(doc.contours[2].time).toEqual([0, 0.3]);
    const s = sampleBlend(doc, resolveOptions({}));
    expect(s.keyframes.some((k) => Math.abs(k.s - 0.3) < 1e-12)).toBe(true);
    expect(s.keyframes.length).toBeLessThan(20);
    expect(sampleBlend(doc, resolveOptions({ frames: s.keyframes.length })).maxDeviationPx).toBeGreaterThan(1);
    expect(sampleBlend(doc, resolveOptions({ frames: 257 })).maxDeviationPx).toBeGreaterThan(0.25);
  });

  test('the tolerance is in output pixels: a wider output needs more keyframes', () => {
    const doc = docs['square-to-circle'];
    const small = sampleBlend(doc, resolveOptions({ easing: 'easeInOut' }));
    const big = sampleBlend(doc, resolveOptions({ easing: 'easeInOut', width: small.width * 8 }));
    expect(big.scale).toBeCloseTo(8 * small.scale, 9);
    expect(big.keyframes.length).toBeGreaterThan(small.keyframes.length);
    expect(big.maxDeviationPx).toBeLessThanOrEqual(0.25);
  });

  test('the view box holds every keyframe (and half the stroke)', () => {
    for (const n of NAMES) {
      const s = sampleBlend(docs[n], resolveOptions({ frames: 33 }));
      const [x, y, w, h] = s.viewBox;
      const reach = docs[n].stroke ? Math.max(...docs[n].stroke!.width) / 2 : 0;
      for (const k of s.keyframes) {
        for (const c of k.contours) {
          for (let i = 0; i < c.length; i += 2) {
            expect(c[i] - reach).toBeGreaterThanOrEqual(x);
            expect(c[i] + reach).toBeLessThanOrEqual(x + w);
            expect(c[i + 1] - reach).toBeGreaterThanOrEqual(y);
            expect(c[i + 1] + reach).toBeLessThanOrEqual(y + h);
          }
        }
      }
    }
  });
});

describe('visibility of parts the player leaves out', () => {
  /** Whether the player draws contour i at document time t (its subpath count). */
  const drawsAt = (doc: BlendDocumentV1, i: number, t: number) => pathAt({ ...doc, contours: [doc.contours[i]] }, t, { intrinsic }) !== '';
  /** CSS's rule: between a visible and a hidden key, visible strictly inside. */
  const cssAt = (keys: Array<{ k: number; visible: boolean }>, k: number) => {
    const j = keys.findIndex((x) => x.k >= k);
    if (keys[j].k === k) return keys[j].visible;
    return keys[j - 1].visible || keys[j].visible;
  };
  const heldAt = (keys: Array<{ k: number; visible: boolean }>, k: number) => [...keys].reverse().find((x) => x.k <= k)!.visible;

  test('stroke-x-to-check: its second stroke vanishes over [0, 0.3] and is hidden from 0.3 on, in CSS\'s and in held keys, there and back', () => {
    const doc = docs['stroke-x-to-check'];
    const s = sampleBlend(doc, resolveOptions({}));
    expect(s.hidden[1]).toEqual({ until: null, from: expect.closeTo(0.3, 12) });
    expect(s.hidden[0]).toEqual({ until: null, from: null });
    const css = interpolatedVisibility(hiddenOnCycle(s.hidden[1], false));
    const held = heldVisibility(hiddenOnCycle(s.hidden[1], true), 1e-7);
    for (let q = 0; q <= 1000; q++) {
      const t = q / 1000;
      expect(cssAt(css, t), `css at ${t}`).toBe(drawsAt(doc, 1, t));
      // The cycle there and back: s at k = s/2 and at k = 1 − s/2 (the switch back may lag by 1e-7).
      expect(heldAt(held, t / 2), `held at ${t / 2}`).toBe(drawsAt(doc, 1, t));
      if (Math.abs(t - 0.3) > 1e-6) expect(heldAt(held, 1 - t / 2), `held at ${1 - t / 2}`).toBe(drawsAt(doc, 1, t));
    }
  });

  test('a part that appears (the document reversed) is hidden up to where it starts to move', () => {
    const doc = structuredClone(docs['stroke-x-to-check']);
    for (const c of doc.contours) {
      [c.from, c.to] = [c.to, c.from];
      c.source = { from: c.source.to, to: c.source.from };
      if (c.time) c.time = [1 - c.time[1], 1 - c.time[0]];
    }
    const s = sampleBlend(doc, resolveOptions({}));
    expect(s.hidden[1]).toEqual({ until: expect.closeTo(0.7, 12), from: null });
    const css = interpolatedVisibility(hiddenOnCycle(s.hidden[1], false));
    const held = heldVisibility(hiddenOnCycle(s.hidden[1], true), 1e-7);
    for (let q = 0; q <= 1000; q++) {
      const t = q / 1000;
      expect(cssAt(css, t), `css at ${t}`).toBe(drawsAt(doc, 1, t));
      if (Math.abs(t - 0.7) > 1e-6) expect(heldAt(held, t / 2), `held at ${t / 2}`).toBe(drawsAt(doc, 1, t));
      expect(heldAt(held, 1 - t / 2), `held at ${1 - t / 2}`).toBe(drawsAt(doc, 1, t));
    }
  });

  test('hidden both at the start and at the end: visible keys between', () => {
    const keys = interpolatedVisibility([[0, 0.2], [0.6, 1]]);
    expect(keys).toEqual([{ k: 0, visible: false }, { k: 0.2, visible: false }, { k: 0.4, visible: true }, { k: 0.6, visible: false }, { k: 1, visible: false }]);
    expect(heldVisibility([[0, 0.2], [0.6, 1]], 1e-7)).toEqual([{ k: 0, visible: false }, { k: 0.2 + 1e-7, visible: true }, { k: 0.6, visible: false }]);
  });
});

describe('the three texts', () => {
  const keyTimes = (svg: string) => [...svg.matchAll(/attributeName="d"[^>]*keyTimes="([^"]*)"/g)].map((m) => m[1].split(';').map(Number));

  test('CSS: one @keyframes selector per keyframe at its time, pathAt\'s data in each, the class rule and the SVG to apply it to', () => {
    for (const n of NAMES) {
      const doc = docs[n];
      const r = toCssKeyframes(doc, { frames: 7, duration: 1500, name: 'morph' });
      const blocks = [...r.css.matchAll(/@keyframes (morph(?:-\d+)?) \{\n([\s\S]*?)\n\}/g)];
      const parts = doc.stroke ? doc.contours.length : 1;
      expect(blocks).toHaveLength(parts);
      for (const [, name, body] of blocks) {
        const sel = [...body.matchAll(/^ {2}([\d.]+)% \{ d: path\("([^"]*)"\);/gm)];
        expect(sel.map((m) => Number(m[1]))).toEqual([0, 1, 2, 3, 4, 5, 6].map((k) => Number(((k / 6) * 100).toFixed(6))));
        expect(r.css).toContain(`.${name} { animation: ${name} 1500ms linear 0s infinite alternate both`);
        expect(r.markup).toContain(`<path class="${name}"`);
        if (!doc.stroke) sel.forEach((m, k) => expect(subpaths(m[2]).filter((p) => !isPoint(p))).toEqual(subpaths(pathAt(doc, k / 6, { intrinsic }))));
      }
      expect(r.svg).toContain('<style>');
      expect(r.svg.startsWith('<svg xmlns="http://www.w3.org/2000/svg"')).toBe(true);
      expect(r.markup).toContain(doc.stroke ? `stroke-linecap="${doc.stroke.cap}"` : `fill-rule="${doc.fillRule}"`);
    }
  });

  test('CSS: iterations and direction reach the class rule; a stroke document animates its width', () => {
    const r = toCssKeyframes(docs['stroke-x-to-check'], { iterations: 3, alternate: false, frames: 3 });
    expect(r.css).toContain('1000ms linear 0s 3 normal both');
    expect([...r.css.matchAll(/stroke-width: ([\d.]+)px/g)].map((m) => Number(m[1])).slice(0, 3)).toEqual([2, 1.75, 1.5]);
    expect(r.css).toMatch(/@keyframes shapeblend-1-visibility/);
  });

  test('SMIL: values and keyTimes agree, there and back with alternate (2N − 1 values over twice the duration), once each way without', () => {
    for (const n of NAMES) {
      const doc = docs[n];
      const alt = toSmil(doc, { frames: 5 });
      for (const kt of keyTimes(alt.svg)) expect(kt).toEqual([0, 0.125, 0.25, 0.375, 0.5, 0.625, 0.75, 0.875, 1]);
      expect(alt.svg).toContain('dur="2000ms" repeatCount="indefinite"');
      const values = [...alt.svg.matchAll(/attributeName="d"[^>]*values="([^"]*)"/g)].map((m) => m[1].split(';'));
      for (const v of values) {
        expect(v).toHaveLength(9);
        expect(v.slice(5)).toEqual(v.slice(0, 4).reverse());
      }
      if (!doc.stroke) {
        expect(values[0].slice(0, 5).map((d) => subpaths(d).filter((p) => !isPoint(p)))).toEqual([0, 0.25, 0.5, 0.75, 1].map((t) => subpaths(pathAt(doc, t, { intrinsic }))));
        expect(alt.svg).toContain(`fill-rule="${doc.fillRule}"`);
      }
      const once = toSmil(doc, { frames: 5, alternate: false, iterations: 2, duration: 750 });
      for (const kt of keyTimes(once.svg)) expect(kt).toEqual([0, 0.25, 0.5, 0.75, 1]);
      expect(once.svg).toContain('dur="750ms" repeatCount="2"');
    }
    expect(toSmil(docs['glyph-o'], { iterations: 3 }).svg).toContain('repeatCount="1.5"');
  });

  test('Lottie: valid JSON; path keyframes with v, i, o of one length per shape, times over ip … op; fill rule and stroke codes', () => {
    for (const n of NAMES) {
      const doc = docs[n];
      const r = toLottie(doc, { frames: 4, frameRate: 30 });
      const a = JSON.parse(r.json);
      expect(a).toEqual(r.animation);
      expect(a).toMatchObject({ fr: 30, ip: 0, op: 60, w: r.sampling.viewBox[2], h: r.sampling.viewBox[3] });
      const layer = a.layers[0];
      expect(layer).toMatchObject({ ty: 4, ip: 0, op: 61 });
      const shapes = layer.shapes.flatMap((g: { it: Array<{ ty: string }> }) => g.it.filter((x) => x.ty === 'sh'));
      expect(shapes).toHaveLength(doc.contours.length);
      shapes.forEach((sh: { ks: { a: number; k: Array<{ t: number; s: LottieShape[] }> } }, i: number) => {
        expect(sh.ks.a).toBe(1);
        expect(sh.ks.k.map((k) => k.t)).toEqual([0, 10, 20, 30, 40, 50, 60]);
        const lengths = new Set(sh.ks.k.flatMap((k) => [k.s[0].v.length, k.s[0].i.length, k.s[0].o.length]));
        expect(lengths.size).toBe(1);
        for (const k of sh.ks.k) expect(k.s[0].c).toBe(doc.contours[i].closed);
      });
      if (doc.stroke) {
        const st = layer.shapes[0].it.find((x: { ty: string }) => x.ty === 'st');
        expect(st).toMatchObject({ lc: 2, lj: 2 });
        const [w0, w1] = doc.stroke.width;
        const f = 10 ** doc.options.precision;
        const widths = [0, 1, 2, 3, 2, 1, 0].map((k) => Math.round(((1 - k / 3) * w0 + (k / 3) * w1) * f) / f);
        expect(st.w.k.map((k: { s: number[] }) => k.s[0])).toEqual(widths);
        if (n === 'stroke-x-to-check') expect(widths.slice(0, 4)).toEqual([2, 1.83333, 1.66667, 1.5]);
      } else {
        expect(layer.shapes[0].it.find((x: { ty: string }) => x.ty === 'fl').r).toBe(1);
        const odd = toLottie({ ...doc, fillRule: 'evenodd' }, { frames: 2 }).animation as any;
        expect(odd.layers[0].shapes[0].it.find((x: { ty: string }) => x.ty === 'fl').r).toBe(2);
      }
    }
  });

  test('Lottie: vertices are the keyframe\'s segment ends mapped into the canvas (y down), tangents relative to them', () => {
    const doc = docs['glyph-o'];
    const r = toLottie(doc, { frames: 3, alternate: false, width: 249 });
    const { x0, y0, scale } = r.mapping;
    expect(scale).toBeCloseTo(249 / r.sampling.viewBox[2], 12);
    const k1 = r.sampling.keyframes[1];
    const sh = (r.animation as any).layers[0].shapes[0].it[0].ks.k[1].s[0] as LottieShape;
    const c = k1.contours[0];
    const X = (x: number) => (x - x0) * scale, Y = (y: number) => (y - y0) * scale;
    const n = (c.length - 2) / 6;
    expect(sh.v).toHaveLength(n); // closed exactly: the last segment closes onto vertex 0
    for (let s = 0; s < n; s++) {
      const b = 2 + 6 * s, end = (s + 1) % n;
      expect(sh.v[s][0]).toBeCloseTo(X(c[b - 2]), 3);
      expect(sh.v[s][1]).toBeCloseTo(Y(c[b - 1]), 3);
      expect(sh.v[s][0] + sh.o[s][0]).toBeCloseTo(X(c[b]), 3);
      expect(sh.v[s][1] + sh.o[s][1]).toBeCloseTo(Y(c[b + 1]), 3);
      expect(sh.v[end][0] + sh.i[end][0]).toBeCloseTo(X(c[b + 2]), 3);
      expect(sh.v[end][1] + sh.i[end][1]).toBeCloseTo(Y(c[b + 3]), 3);
    }
  });
});

describe('bad input: typed errors naming the problem', () => {
  const doc = docs['square-to-circle'];
  const cases: Array<[object, string]> = [
    [{ frames: 1 }, 'options.frames'], [{ frames: 2.5 }, 'options.frames'], [{ duration: 0 }, 'options.duration'],
    [{ duration: Infinity }, 'options.duration'], [{ tolerance: -1 }, 'options.tolerance'], [{ easing: 'bounce' }, 'options.easing'],
    [{ iterations: 0 }, 'options.iterations'], [{ alternate: 'yes' }, 'options.alternate'], [{ color: 'url(#x)' }, 'options.color'],
    [{ name: '1st' }, 'options.name'], [{ name: 'a b' }, 'options.name'], [{ viewBox: [0, 0, 0, 10] }, 'options.viewBox'],
    [{ width: -5 }, 'options.width'], [{ frameRate: 0 }, 'options.frameRate'],
  ];
  for (const [options, path] of cases) {
    test(`${JSON.stringify(options)} → ExportError bad-option at ${path}`, () => {
      for (const f of [toCssKeyframes, toSmil, toLottie]) {
        const e = (() => { try { f(doc, options as never); } catch (x) { return x; } })() as ExportError;
        expect(e).toBeInstanceOf(ExportError);
        expect(e.code).toBe('bad-option');
        expect(e.path).toBe(path);
        expect(e.message.startsWith(`${path}: expected `)).toBe(true);
      }
    });
  }

  test('Lottie needs a hex colour', () => {
    expect(() => toLottie(doc, { color: 'red' })).toThrow(/options\.color: Lottie needs a colour as #rgb or #rrggbb/);
    expect((toLottie(doc, { color: '#f80' }).animation as any).layers[0].shapes[0].it.find((x: { ty: string }) => x.ty === 'fl').c.k).toEqual([1, 0.5333, 0, 1]);
  });

  test('not a blend document, a broken one, an empty one', () => {
    expect(() => toCssKeyframes({ cases: [] } as never)).toThrow(FormatError);
    expect(() => toSmil({ cases: [] } as never)).toThrow(/^\$: not-a-document$/);
    const broken = structuredClone(doc);
    broken.contours[0].to.points[3] = NaN;
    expect(() => toLottie(broken)).toThrow(/^\$\.contours\[0\]\.to\.points\[3\]: bad-value$/);
    const e = (() => { try { toSmil({ ...doc, contours: [] }); } catch (x) { return x; } })() as ExportError;
    expect(e).toBeInstanceOf(ExportError);
    expect(e.code).toBe('empty-document');
    expect(e.message).toBe('$.contours: the document has no contours: nothing to animate');
  });
});
