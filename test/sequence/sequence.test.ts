// Sequences A → B → C (→ A): blendSequence's steps are the pair blends themselves, each step ends
// on the shape the next one starts from (same ink), the player of sequences maps progress to a
// step by the step durations (closed forms, and monotone on random timings), the decoder names
// what is wrong and where, and the exports' keyframes share one command structure across every
// step and are the steps' own frames.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { blend } from '../../src/blend/blend.js';
import { blendSequence } from '../../src/blend/blend-sequence.js';
import { judgeInk } from '../../src/analyze/ink.js';
import { decodeSequence, MAX_SEQUENCE_STEPS } from '../../src/format/decode-sequence.js';
import { FormatError } from '../../src/format/format-error.js';
import { frameContours } from '../../src/frame/frame-contours.js';
import { JUNCTION, sampleSequence } from '../../src/export/sample-sequence.js';
import { resolveOptions, toCssKeyframes, toLottie, toSmil, ExportError } from '../../src/export/index.js';
import { pathData } from '../../src/export/sample.js';
import { easings, pathAt as playerPathAt } from '../../src/player/index.js';
import { intrinsic } from '../../src/player/intrinsic.js';
import { sequencePathAt, sequencePlace } from '../../src/player/sequence.js';
import { BlendInputError } from '../../src/shape/blend-input-error.js';
import { parsePath } from '../../src/svg/parse-path.js';

/** pathAt with the intrinsic path at hand (some glyph blends need it). */
const pathAt = (doc: Parameters<typeof playerPathAt>[0], t: number) => playerPathAt(doc, t, { intrinsic });
const glyphs = (f: string) => JSON.parse(readFileSync(resolve(import.meta.dirname, '../fixtures/glyphs', f), 'utf8')) as { glyphs: { char: string; d: string }[] };
const tinos = glyphs('tinos.json').glyphs;
const glyph = (c: string) => tinos.find((g) => g.char === c)!.d;
const mdi = (name: string) => /\sd="([^"]+)"/.exec(readFileSync(resolve(import.meta.dirname, `../../node_modules/@mdi/svg/svg/${name}.svg`), 'utf8'))![1];

/** Whether two frames paint the same ink (shared area equal to both areas, on a 512-line lattice). */
function sameInk(a: string, b: string): { shared: number; from: number; to: number } {
  const j = judgeInk(parsePath(a, { closeSubpaths: true }), parsePath(b, { closeSubpaths: true }), () => [], { fillRule: 'nonzero', times: [] });
  return { shared: j.sharedArea, from: j.areaFrom, to: j.areaTo };
}

describe('blendSequence', () => {
  const shapes = [glyph('A'), glyph('B'), glyph('C')];
  const seq = blendSequence(shapes, { loop: true });

  test('A → B → C → A: three steps, each the blend of its pair with the same options', () => {
    expect(seq.format).toBe('shapeblend-sequence');
    expect(seq.loop).toBe(true);
    expect(seq.steps).toHaveLength(3);
    expect(JSON.stringify(seq.steps[1])).toBe(JSON.stringify(blend(shapes[1], shapes[2])));
    expect(JSON.stringify(seq.steps[2])).toBe(JSON.stringify(blend(shapes[2], shapes[0])));
    expect(blendSequence(shapes).steps).toHaveLength(2);
  });

  test('each step ends on the ink the next one starts from (and the loop on the first shape)', () => {
    for (let i = 0; i < 3; i++) {
      const end = pathAt(seq.steps[i], 1), start = pathAt(seq.steps[(i + 1) % 3], 0);
      const ink = sameInk(end, start);
      expect(ink.shared / ink.from).toBeGreaterThan(0.999);
      expect(ink.shared / ink.to).toBeGreaterThan(0.999);
    }
  });

  test('the same pair is solved once: a loop of two shapes reuses nothing but each direction is its own blend', () => {
    const two = blendSequence([mdi('wifi-off'), mdi('wifi')], { loop: true });
    expect(two.steps).toHaveLength(2);
    expect(JSON.stringify(two.steps[1])).toBe(JSON.stringify(blend(mdi('wifi'), mdi('wifi-off'))));
    const back = blendSequence([mdi('wifi-off'), mdi('wifi'), mdi('wifi-off'), mdi('wifi')]);
    expect(back.steps[2]).toBe(back.steps[0]);
  });

  test('bad input names the shape: fewer than two, too many, bad path data, a bad loop', () => {
    expect(() => blendSequence([glyph('A')])).toThrow(BlendInputError);
    expect(() => blendSequence([glyph('A')])).toThrow(/at least 2 shapes/);
    expect(() => blendSequence(Array(MAX_SEQUENCE_STEPS + 2).fill(glyph('A')))).toThrow(/more than a sequence may hold/);
    const e = (() => { try { blendSequence([glyph('A'), glyph('B'), 'M0 0 L']); } catch (x) { return x as BlendInputError; } })();
    expect(e).toBeInstanceOf(BlendInputError);
    expect(e!.path).toBe('shapes[2]');
    expect(() => blendSequence([glyph('A'), glyph('B')], { loop: 'yes' as unknown as boolean })).toThrow(/options\.loop/);
  });
});

describe('sequencePlace (shapeblend/player/sequence)', () => {
  const steps = { steps: [0, 1, 2].map(() => blend('M0 0H10V10H0Z', 'M0 0H20V20H0Z')) };

  test('closed forms: equal steps, given durations, easings, the ends', () => {
    expect(sequencePlace(steps, 0)).toEqual({ step: 0, t: 0 });
    expect(sequencePlace(steps, 0.5)).toEqual({ step: 1, t: 0.5 });
    expect(sequencePlace(steps, 1)).toEqual({ step: 2, t: 1 });
    expect(sequencePlace(steps, 2 / 3).step).toBe(2);
    const d = { durations: [1, 3, 4] };
    expect(sequencePlace(steps, 0.0625, d)).toEqual({ step: 0, t: 0.5 });
    expect(sequencePlace(steps, 0.125, d)).toEqual({ step: 1, t: 0 });
    expect(sequencePlace(steps, 0.75, d)).toEqual({ step: 2, t: 0.5 });
    expect(sequencePlace(steps, 0.75, { ...d, easings: [easings.linear, easings.linear, easings.easeIn] }).t).toBeCloseTo(0.125, 12);
    expect(sequencePlace(steps, Number.NaN)).toEqual({ step: 0, t: 0 });
    expect(sequencePlace(steps, 7)).toEqual({ step: 2, t: 1 });
    expect(() => sequencePlace(steps, 0.5, { durations: [1, 2] })).toThrow(/timing\.durations/);
    expect(() => sequencePlace(steps, 0.5, { durations: [1, 0, 2] })).toThrow(RangeError);
    expect(() => sequencePlace(steps, 0.5, { easings: [easings.linear] })).toThrow(/timing\.easings/);
  });

  test('sequencePathAt draws the step at its time', () => {
    const seq = blendSequence([glyph('A'), glyph('B'), glyph('C')]);
    expect(sequencePathAt(seq, 0.25, undefined, { intrinsic })).toBe(pathAt(seq.steps[0], 0.5));
    expect(sequencePathAt(seq, 0.75, undefined, { intrinsic })).toBe(pathAt(seq.steps[1], 0.5));
    expect(sequencePathAt(seq, 1, undefined, { intrinsic })).toBe(pathAt(seq.steps[1], 1));
  });

  test('property: progress maps monotonically onto (step, t), t within [0, 1]', () => {
    fc.assert(fc.property(
      fc.array(fc.double({ min: 1e-3, max: 1e3, noNaN: true }), { minLength: 3, maxLength: 3 }),
      fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: 0, max: 1, noNaN: true }),
      (durations, a, b) => {
        const [lo, hi] = a <= b ? [a, b] : [b, a];
        const p = sequencePlace(steps, lo, { durations }), q = sequencePlace(steps, hi, { durations });
        expect(p.t).toBeGreaterThanOrEqual(0);
        expect(q.t).toBeLessThanOrEqual(1);
        expect(p.step < q.step || (p.step === q.step && p.t <= q.t)).toBe(true);
      },
    ), { numRuns: 300 });
  });
});

describe('decodeSequence', () => {
  const seq = blendSequence([glyph('A'), glyph('B')]);

  test('a sequence round-trips through JSON', () => {
    expect(decodeSequence(JSON.stringify(seq))).toEqual(JSON.parse(JSON.stringify(seq)));
  });

  test.each([
    [{ format: 'shapeblend', version: 1, loop: false, steps: [] }, 'not-a-document', '$.format'],
    [{ format: 'shapeblend-sequence', version: 2, loop: false, steps: [] }, 'unsupported-version', '$.version'],
    [{ format: 'shapeblend-sequence', version: 1, loop: 'no', steps: [] }, 'bad-value', '$.loop'],
    [{ format: 'shapeblend-sequence', version: 1, loop: false, steps: [] }, 'bad-structure', '$.steps'],
    [{ format: 'shapeblend-sequence', version: 1, loop: false, steps: Array(MAX_SEQUENCE_STEPS + 1).fill({}) }, 'too-large', '$.steps'],
  ])('%#: %s at %s', (input, code, path) => {
    const e = (() => { try { decodeSequence(input); } catch (x) { return x as FormatError; } })();
    expect(e).toBeInstanceOf(FormatError);
    expect(e!.code).toBe(code);
    expect(e!.path).toBe(path);
  });

  test('a step\'s own error is named inside its step', () => {
    const bad = JSON.parse(JSON.stringify(seq));
    bad.steps.push(JSON.parse(JSON.stringify(seq.steps[0])));
    bad.steps[1].contours[0].to.knots[5] = 'x';
    const e = (() => { try { decodeSequence(bad); } catch (x) { return x as FormatError; } })();
    expect(e).toBeInstanceOf(FormatError);
    expect(e!.path.startsWith('$.steps[1].contours[0].to.knots')).toBe(true);
    expect(e!.message.startsWith(e!.path)).toBe(true);
  });

  test('steps painted differently are refused', () => {
    const stroke = blend('M0 0L10 10', 'M0 10L10 0', { paint: 'stroke', stroke: { width: [1, 1] } });
    const e = (() => { try { decodeSequence({ ...seq, steps: [seq.steps[0], stroke] }); } catch (x) { return x as FormatError; } })();
    expect(e!.path).toBe('$.steps[1]');
  });
});

describe('exporting a sequence', () => {
  const shapes = [mdi('wifi-off'), mdi('wifi'), mdi('bell'), mdi('bell-off')];
  const seq = blendSequence(shapes, { loop: true });
  const o = resolveOptions({});
  const s = sampleSequence(seq, o);
  const shape = (c: number[][]) => c.map((x) => x.length).join(',');

  test('every keyframe of every step has one command structure, at strictly increasing times 0 … 1', () => {
    expect(new Set(s.keyframes.map((k) => shape(k.contours))).size).toBe(1);
    expect(s.keyframes[0].s).toBe(0);
    expect(s.keyframes[s.keyframes.length - 1].s).toBe(1);
    for (let i = 1; i < s.keyframes.length; i++) expect(s.keyframes[i].s).toBeGreaterThan(s.keyframes[i - 1].s);
    // Each step within what the sampler reaches for it alone, in the same view box.
    const alone = seq.steps.map((d) => sampleSequence({ ...seq, loop: false, steps: [d] }, resolveOptions({ viewBox: s.viewBox })).maxDeviationPx);
    expect(s.maxDeviationPx).toBeCloseTo(Math.max(...alone), 9);
    expect(s.maxDeviationPx).toBeLessThanOrEqual(0.25);
  });

  test('each keyframe paints its step\'s frame, and the junction keyframes (JUNCTION apart) paint the same shape', () => {
    const n = seq.steps.length;
    const junctions: number[] = [];
    for (let i = 1; i < s.keyframes.length; i++) if (Math.abs(s.keyframes[i].s - s.keyframes[i - 1].s - JUNCTION) < 1e-12) junctions.push(i);
    expect(junctions).toHaveLength(n - 1);
    for (const i of junctions) {
      const a = pathData(s.keyframes[i - 1], s.closed), b = pathData(s.keyframes[i], s.closed);
      expect(a).not.toBe(b); // listed differently …
      // … painting the same: within what the guard's ink pieces give up at their ends (their
      // outlines are flattened and simplified: wifi-off → wifi as pieces covers 99.75 % of
      // wifi's own ink at t = 1, and all of it less 0.16 % of its own).
      const ink = sameInk(a, b);
      expect(ink.shared / ink.from).toBeGreaterThan(0.995);
      expect(ink.shared / ink.to).toBeGreaterThan(0.995);
    }
    // Away from the junctions a keyframe is its step's frame (the run is equal steps here).
    for (const k of s.keyframes) {
      // The step whose span holds k.s (a step's last keyframe sits on the boundary, the next one's first just after it).
      const step = Math.max(0, Math.ceil(k.s * n - 1e-12) - 1);
      const ink = sameInk(pathData(k, s.closed), pathAt(seq.steps[step], k.t));
      expect(ink.shared / Math.max(ink.from, ink.to)).toBeGreaterThan(0.999);
    }
  });

  test('CSS, SMIL and Lottie play the sequence: one structure in every keyframe, the run as long as its steps', () => {
    const css = toCssKeyframes(seq, { steps: [{ duration: 400 }, { duration: 800 }, { duration: 400, easing: 'easeInOut' }, { duration: 400 }] });
    expect(css.css).toMatch(/animation: shapeblend 2000ms linear/);
    const ds = [...css.css.matchAll(/d: path\("([^"]*)"\)/g)].map((m) => m[1].replace(/[^MCZ]/g, ''));
    expect(ds.length).toBeGreaterThan(8);
    expect(new Set(ds).size).toBe(1);
    expect(toSmil(seq).svg).toContain('<animate attributeName="d"');
    const lottie = JSON.parse(toLottie(seq).json);
    expect(lottie.layers).toHaveLength(1);
  });

  test('bad timing for a sequence, and per-step timing for a single document, are typed errors', () => {
    expect(() => toCssKeyframes(seq, { steps: [{ duration: 400 }] })).toThrow(ExportError);
    expect(() => toCssKeyframes(seq, { steps: [{ duration: 400 }] })).toThrow(/one per step/);
    expect(() => toCssKeyframes(seq.steps[0], { steps: [{ duration: 400 }] })).toThrow(/options\.steps/);
    expect(() => toCssKeyframes(seq, { steps: [{ duration: -1 }, {}, {}, {}] })).toThrow(/steps\[0\]\.duration/);
  });

  test('a stroke sequence exports, its strokes animated and its slots hidden where the player draws nothing of them', () => {
    const strokes = blendSequence(['M0 0L10 10', 'M0 10L10 0', 'M0 5L10 5'], { paint: 'stroke', stroke: { width: [1, 1] } });
    expect(toSmil(strokes).svg).toContain('attributeName="stroke-width"');
    // The player of sequences draws them all the same (the hidden stretches are checked at 3,001
    // times against it in test/export/sequence-engines.test.ts).
    expect(sequencePathAt(strokes, 0.5)).toBe(playerPathAt(strokes.steps[1], 0));
  });

  test('frames of a sequence are drawable with frameContours at every step (no NaN)', () => {
    for (const d of seq.steps) for (const t of [0, 0.5, 1]) expect(frameContours(d, t).every((c) => c.points.every(Number.isFinite))).toBe(true);
  });
});
