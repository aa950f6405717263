// @vitest-environment happy-dom
// Sequences in the Vue ShapeBlend (issue 22 item 3): a blendSequence document plays as one
// animation. The oracle is shapeblend/player/sequence: the <path d> is sequencePathAt(seq, s,
// timing) at the run progress s the component reports (the `frame` event, player.progress) or is
// given (progress), either side of a step boundary too; per-step durations move the boundaries;
// reverse ends on step 0's start; reduced motion shows the end; errors name their step.
import { mount } from '@vue/test-utils';
import { nextTick } from 'vue';
import { afterEach, beforeAll, describe, expect, test, vi } from 'vitest';
import { FormatError } from '../../src/format/format-error.js';
import type { BlendSequenceV1 } from '../../src/format/types.js';
import { easings, pathAt, type Player } from '../../src/player/index.js';
import { intrinsic } from '../../src/player/intrinsic.js';
import { loadSequence } from '../../src/player/load-sequence.js';
import { sequencePathAt, sequencePlace } from '../../src/player/sequence.js';
import { ShapeBlend } from '../../src/vue/index.js';
import { clock } from '../helpers/player-doubles.js';
import { brokenStep, iconLoop, intrinsicSequence } from '../react/sequence-fixtures.js';

let seq: BlendSequenceV1;
beforeAll(async () => {
  seq = iconLoop();
  await loadSequence();
});

const mounted: Array<{ unmount(): void }> = [];
function mountSB(props: Record<string, unknown>) {
  const w = mount(ShapeBlend, { props: props as never, attachTo: document.body });
  mounted.push(w);
  return w;
}
afterEach(() => {
  for (const w of mounted.splice(0)) w.unmount();
});
const dOf = (w: ReturnType<typeof mountSB>) => w.find('path').attributes('d');
/** Lets the component take the (already loaded) chunk and redraw. */
const settle = async () => {
  await loadSequence();
  await nextTick();
  await nextTick();
};

describe('Vue <ShapeBlend :data="sequence">', () => {
  test('progress over the whole run, either side of the boundaries; `steps` durations move them', async () => {
    const w = mountSB({ data: seq, progress: 0 });
    await settle();
    for (const s of [0, 0.25, 1 / 3 - 1e-9, 1 / 3, 1 / 3 + 1e-9, 0.8, 1]) {
      await w.setProps({ progress: s });
      expect(dOf(w), `s = ${s}`).toBe(sequencePathAt(seq, s));
    }
    const steps = [{ duration: 400 }, { duration: 800 }, { duration: 400 }];
    const timing = { durations: [400, 800, 400] };
    await w.setProps({ steps, progress: 0.3 });
    expect(dOf(w)).toBe(sequencePathAt(seq, 0.3, timing));
    expect(sequencePlace(seq, 0.3, timing).step).toBe(1);
    expect(sequencePlace(seq, 0.3).step).toBe(0);
    for (const s of [0.25 - 1e-9, 0.25, 0.75 - 1e-9, 0.75]) {
      await w.setProps({ progress: s });
      expect(dOf(w), `s = ${s}`).toBe(sequencePathAt(seq, s, timing));
    }
  });

  test('playing: d = sequencePathAt at the s the frame event reports, per-step easings, the steps summed into the run', async () => {
    const c = clock();
    const steps = [{ duration: 400, easing: 'linear' }, { duration: 800, easing: 'easeIn' }, { duration: 400 }];
    const timing = { durations: [400, 800, 400], easings: [easings.linear, easings.easeIn, easings.easeOut] };
    const w = mountSB({ data: seq, steps, easing: 'easeOut', scheduler: c.sch });
    await settle();
    for (const ms of [100, 299, 1, 1, 798, 1, 1, 398, 1]) {
      c.advance(ms);
      const s = (w.emitted('frame')!.at(-1) as [number])[0];
      expect(dOf(w), `s = ${s}`).toBe(sequencePathAt(seq, s, timing));
    }
    const seen = w.emitted('frame')!.map((a) => (a as [number])[0]);
    for (const ms of [399, 401, 1199, 1201]) expect(seen).toContain(ms / 1600);
    expect(seen.at(-1)).toBe(1);
    expect(w.emitted('end')).toHaveLength(1);
    expect(dOf(w)).toBe(pathAt(seq.steps[2], 1));
  });

  test('toggle: to the end, then reverse() + play() runs C → B → A and ends on step 0 at t = 0', async () => {
    const c = clock();
    const w = mountSB({ data: seq, duration: 200, easing: 'linear', scheduler: c.sch });
    await settle();
    c.advance(600);
    expect(dOf(w)).toBe(pathAt(seq.steps[2], 1));
    const player = (w.vm as unknown as { player: Player }).player;
    player.reverse();
    player.play();
    const timing = { easings: easings.linear };
    c.advance(100);
    expect(player.progress).toBeCloseTo(5 / 6, 12);
    expect(dOf(w)).toBe(sequencePathAt(seq, player.progress, timing));
    c.advance(300);
    expect(dOf(w)).toBe(sequencePathAt(seq, player.progress, timing));
    c.advance(300);
    expect(player.progress).toBe(0);
    expect(dOf(w)).toBe(pathAt(seq.steps[0], 0));
    expect(w.emitted('end')).toHaveLength(2);
  });

  test("reduced motion ('always'): the end state at once", async () => {
    const c = clock();
    const w = mountSB({ data: seq, reducedMotion: 'always', scheduler: c.sch });
    await settle();
    c.advance(300);
    expect(w.findAll('path')).toHaveLength(1);
    expect(dOf(w)).toBe(pathAt(seq.steps[2], 1));
    expect(w.emitted('end')).toHaveLength(1);
  });

  test('steps that need the intrinsic path get it', async () => {
    const iseq = intrinsicSequence();
    const w = mountSB({ data: iseq, progress: 0.7 });
    for (let i = 0; i < 20 && dOf(w) !== sequencePathAt(iseq, 0.7, {}, { intrinsic }); i++) await new Promise((r) => setTimeout(r, 5));
    expect(dOf(w)).toBe(sequencePathAt(iseq, 0.7, {}, { intrinsic }));
  });

  test('a step that cannot be drawn is a FormatError naming the step; `steps` of the wrong length a RangeError', async () => {
    vi.spyOn(console, 'warn').mockImplementation(() => {});
    const thrown = (props: Record<string, unknown>) => {
      try {
        mount(ShapeBlend, { props: props as never });
      } catch (e) {
        return e;
      }
    };
    const e = thrown({ data: brokenStep(seq, 1), progress: 0.5 });
    expect(e).toBeInstanceOf(FormatError);
    expect((e as FormatError).path).toMatch(/^\$\.steps\[1\]\.contours\[0\]\.from\.knots/);
    const r = thrown({ data: seq, steps: [{ duration: 1 }] });
    expect(r).toBeInstanceOf(RangeError);
    expect(String(r)).toMatch(/expected 3 entries .* got 1/);
    vi.restoreAllMocks();
  });
});
