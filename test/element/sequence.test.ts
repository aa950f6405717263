// @vitest-environment happy-dom
// Sequences in <shape-blend> (issue 22 item 3), under happy-dom with a manual clock: a
// blendSequence document (by `data` or `src`) plays as one animation; d = sequencePathAt(seq, s,
// timing) at the s the element shows (progress, player.progress), either side of a step boundary
// too; `step-durations` and the `steps` property move the boundaries; reverse ends on step 0's
// start; reduced motion shows the end; bad data and bad timing are error events naming the place.
import { afterEach, beforeAll, describe, expect, test, vi } from 'vitest';
import { defineShapeBlend, FormatError, ShapeBlendElementError, type ShapeBlendElement } from '../../src/element/index.js';
import type { BlendSequenceV1 } from '../../src/format/types.js';
import { easings, pathAt } from '../../src/player/index.js';
import { intrinsic } from '../../src/player/intrinsic.js';
import { sequencePathAt, sequencePlace } from '../../src/player/sequence.js';
import { clock } from '../helpers/player-doubles.js';
import { brokenStep, iconLoop, intrinsicSequence } from '../react/sequence-fixtures.js';

let seq: BlendSequenceV1;
beforeAll(() => {
  defineShapeBlend();
  seq = iconLoop();
});
afterEach(() => {
  document.body.replaceChildren();
  vi.unstubAllGlobals();
  vi.restoreAllMocks();
});

const next = <E extends Event>(el: EventTarget, type: string) => new Promise<E>((ok) => el.addEventListener(type, (e) => ok(e as E), { once: true }));
/** A <shape-blend> with these attributes and its clock, showing `data` once its chunk has loaded. */
async function make(attrs: Record<string, string>, data: unknown = seq) {
  const c = clock();
  const el = document.createElement('shape-blend') as ShapeBlendElement;
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, v);
  el.scheduler = c.sch;
  document.body.append(el);
  const loaded = next(el, 'shapeblend-load');
  el.data = data as BlendSequenceV1;
  await loaded;
  return { el, c };
}
const paths = (el: Element) => [...el.shadowRoot!.querySelectorAll('path')];
const dOf = (el: Element) => paths(el).at(-1)!.getAttribute('d');

describe('<shape-blend> with a sequence', () => {
  test('progress over the whole run, either side of the boundaries; step-durations move them', async () => {
    const { el } = await make({ progress: '0' });
    expect(el.data).toEqual(seq);
    for (const s of [0, 0.2, 1 / 3 - 1e-9, 1 / 3, 1 / 3 + 1e-9, 0.7, 1]) {
      el.progress = s;
      expect(dOf(el), `s = ${s}`).toBe(sequencePathAt(seq, s));
    }
    el.setAttribute('step-durations', '400, 800, 400');
    el.progress = 0.3;
    const timing = { durations: [400, 800, 400] };
    expect(dOf(el)).toBe(sequencePathAt(seq, 0.3, timing));
    expect(sequencePlace(seq, 0.3, timing).step).toBe(1);
    expect(sequencePlace(seq, 0.3).step).toBe(0);
    for (const s of [0.25 - 1e-9, 0.25, 0.75 - 1e-9, 0.75]) {
      el.progress = s;
      expect(dOf(el), `s = ${s}`).toBe(sequencePathAt(seq, s, timing));
    }
    // The steps property wins over the attribute, and redraws the shown frame.
    el.steps = [{ duration: 100 }, { duration: 100 }, { duration: 1400 }];
    expect(dOf(el)).toBe(sequencePathAt(seq, 0.75, { durations: [100, 100, 1400] }));
    // The view box holds every step.
    const [x, y, w, h] = el.viewBox!.split(' ').map(Number);
    for (const d of seq.steps) for (const c of d.contours) c.from.points.forEach((v, i) => expect(i % 2 ? v >= y && v <= y + h : v >= x && v <= x + w).toBe(true));
  });

  test('playing: d = sequencePathAt at player.progress, the step durations summed into the run, per-step easings from the steps property', async () => {
    const { el, c } = await make({ 'step-durations': '400,800,400', easing: 'easeOut', paused: '' });
    el.steps = [{ duration: 400, easing: 'linear' }, { duration: 800, easing: 'easeIn' }, { duration: 400 }];
    const timing = { durations: [400, 800, 400], easings: [easings.linear, easings.easeIn, easings.easeOut] };
    const ended = vi.fn();
    el.addEventListener('shapeblend-end', ended);
    el.play();
    for (const ms of [100, 299, 1, 1, 798, 1, 1, 398]) {
      c.advance(ms);
      expect(dOf(el), `s = ${el.player!.progress}`).toBe(sequencePathAt(seq, el.player!.progress, timing));
    }
    expect(el.player!.progress).toBe(1599 / 1600);
    expect(ended).not.toHaveBeenCalled();
    c.advance(1);
    expect(ended).toHaveBeenCalledTimes(1);
    expect(dOf(el)).toBe(pathAt(seq.steps[2], 1));
  });

  test('toggle: reverse() + play() runs C → B → A and ends on step 0 at t = 0', async () => {
    const { el, c } = await make({ duration: '200', easing: 'linear' });
    c.advance(600);
    expect(dOf(el)).toBe(pathAt(seq.steps[2], 1));
    el.reverse();
    el.play();
    const steps = new Set<number>();
    for (let i = 0; i < 7; i++) {
      c.advance(100);
      steps.add(sequencePlace(seq, el.player!.progress).step);
      expect(dOf(el)).toBe(sequencePathAt(seq, el.player!.progress, { easings: easings.linear }));
    }
    expect([...steps]).toEqual([2, 1, 0]);
    expect(el.player!.progress).toBe(0);
    expect(dOf(el)).toBe(pathAt(seq.steps[0], 0));
  });

  test("reduced-motion='always' shows the end state; a sequence by src plays the same", async () => {
    const { el, c } = await make({ 'reduced-motion': 'always' });
    c.advance(300);
    expect(paths(el)).toHaveLength(1);
    expect(dOf(el)).toBe(pathAt(seq.steps[2], 1));
    vi.stubGlobal('fetch', vi.fn(async () => new Response(JSON.stringify(seq))));
    const byUrl = document.createElement('shape-blend') as ShapeBlendElement;
    byUrl.setAttribute('progress', '0.5');
    const loaded = next(byUrl, 'shapeblend-load');
    byUrl.setAttribute('src', '/seq.json');
    document.body.append(byUrl);
    await loaded;
    expect(dOf(byUrl)).toBe(sequencePathAt(seq, 0.5));
  });

  test('steps that need the intrinsic path get it', async () => {
    const iseq = intrinsicSequence();
    const { el } = await make({ progress: '0.7' }, iseq);
    for (let i = 0; i < 20 && dOf(el) !== sequencePathAt(iseq, 0.7, {}, { intrinsic }); i++) await new Promise((r) => setTimeout(r, 5));
    expect(dOf(el)).toBe(sequencePathAt(iseq, 0.7, {}, { intrinsic }));
  });

  test('bad data is an error event with a FormatError inside its step; bad step-durations a ShapeBlendElementError', async () => {
    const el = document.createElement('shape-blend') as ShapeBlendElement;
    document.body.append(el);
    const err = next<ErrorEvent>(el, 'error');
    el.data = brokenStep(seq, 1);
    const e = (await err).error;
    expect(e).toBeInstanceOf(FormatError);
    expect((e as FormatError).path).toMatch(/^\$\.steps\[1\]\.contours\[0\]\.from\.knots/);
    // A JSON string too.
    const err2 = next<ErrorEvent>(el, 'error');
    el.data = JSON.stringify({ ...seq, steps: [seq.steps[0], { ...seq.steps[1], version: 2 }] });
    expect(((await err2).error as FormatError).path).toBe('$.steps[1].version');
    // Durations that are not numbers, and the wrong number of them.
    const err3 = next<ErrorEvent>(el, 'error');
    el.setAttribute('step-durations', '400,x');
    expect((await err3).error).toBeInstanceOf(ShapeBlendElementError);
    const { el: shown } = await make({ progress: '0.5' });
    const err4 = next<ErrorEvent>(shown, 'error');
    shown.setAttribute('step-durations', '400,800');
    const e4 = (await err4).error as ShapeBlendElementError;
    expect(e4.source).toBe('step-durations');
    expect(e4.message).toMatch(/2 durations for a sequence of 3 steps/);
    // Equal steps meanwhile.
    expect(dOf(shown)).toBe(sequencePathAt(seq, 0.5));
  });
});
