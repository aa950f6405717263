// @vitest-environment happy-dom
// Sequences in <ShapeBlend> (issue 22 item 3): a blendSequence document plays as one animation.
// The oracle is shapeblend/player/sequence: the <path d> is sequencePathAt(seq, s, timing) at the
// run progress s the component reports (onFrame, player.progress) or is given (progress),
// including just either side of a step boundary; per-step durations move the boundaries, easings
// apply per step; reverse plays C → B → A and ends on step 0's start; reduced motion shows the end.
import { act, cleanup, render, waitFor } from '@testing-library/react';
import { hydrateRoot } from 'react-dom/client';
import { renderToString } from 'react-dom/server';
import { afterEach, beforeAll, describe, expect, test, vi } from 'vitest';
import { FormatError } from '../../src/format/format-error.js';
import type { BlendSequenceV1 } from '../../src/format/types.js';
import { easings, pathAt } from '../../src/player/index.js';
import { intrinsic } from '../../src/player/intrinsic.js';
import { loadSequence } from '../../src/player/load-sequence.js';
import { drawSequenceAt, sequencePathAt, sequencePlace } from '../../src/player/sequence.js';
import { ShapeBlend, useShapeBlend } from '../../src/react/index.js';
import { clock, mockCanvas } from '../helpers/player-doubles.js';
import { brokenStep, iconLoop, intrinsicSequence } from './sequence-fixtures.js';

(globalThis as { IS_REACT_ACT_ENVIRONMENT?: boolean }).IS_REACT_ACT_ENVIRONMENT = true;

let seq: BlendSequenceV1;
beforeAll(() => {
  seq = iconLoop();
});

const pathsOf = (c: HTMLElement) => [...c.querySelectorAll('path')];
const dOf = (c: HTMLElement) => c.querySelector('path')!.getAttribute('d');
const last = () => seq.steps[seq.steps.length - 1];
/** Waits until the sequence chunk has loaded and the component drew with it. */
const loaded = async () => {
  await act(async () => {
    await loadSequence();
  });
};

afterEach(() => {
  cleanup();
  vi.restoreAllMocks();
});

describe('<ShapeBlend data={sequence} progress>', () => {
  test('the fixture is a real three-step sequence whose steps differ', () => {
    expect(seq.steps).toHaveLength(3);
    expect(new Set([0, 1, 2].map((i) => pathAt(seq.steps[i], 0.5))).size).toBe(3);
  });

  test('progress is over the whole run: d = sequencePathAt(seq, s), either side of each boundary too', async () => {
    const { container, rerender } = render(<ShapeBlend data={seq} progress={0} />);
    await loaded();
    const eps = 1e-9;
    for (const s of [0, 0.2, 1 / 3 - eps, 1 / 3, 1 / 3 + eps, 0.5, 2 / 3 - eps, 2 / 3, 0.9, 1 - eps, 1]) {
      rerender(<ShapeBlend data={seq} progress={s} />);
      expect(dOf(container), `s = ${s}`).toBe(sequencePathAt(seq, s));
    }
    // Just before a boundary is the previous step at its end, just after the next at its start.
    expect(sequencePlace(seq, 1 / 3 - eps).step).toBe(0);
    expect(sequencePlace(seq, 1 / 3 + eps).step).toBe(1);
  });

  test('per-step durations move the boundaries: steps 400, 800, 400 ms put step 1 on [0.25, 0.75]', async () => {
    const steps = [{ duration: 400 }, { duration: 800 }, { duration: 400 }];
    const timing = { durations: [400, 800, 400] };
    const { container, rerender } = render(<ShapeBlend data={seq} progress={0.3} steps={steps} />);
    await loaded();
    expect(dOf(container)).toBe(sequencePathAt(seq, 0.3, timing));
    expect(dOf(container)).toBe(pathAt(seq.steps[1], 0.05 / 0.5));
    // Equal shares would put 0.3 in step 0: the durations changed where the boundary falls.
    expect(sequencePlace(seq, 0.3).step).toBe(0);
    for (const s of [0.25 - 1e-9, 0.25, 0.25 + 1e-9, 0.75 - 1e-9, 0.75, 0.8]) {
      rerender(<ShapeBlend data={seq} progress={s} steps={steps} />);
      expect(dOf(container), `s = ${s}`).toBe(sequencePathAt(seq, s, timing));
    }
    // New durations with the same progress redraw the frame.
    rerender(<ShapeBlend data={seq} progress={0.8} steps={[{ duration: 100 }, { duration: 100 }, { duration: 1400 }]} />);
    expect(dOf(container)).toBe(sequencePathAt(seq, 0.8, { durations: [100, 100, 1400] }));
  });

  test('the view box holds every step', () => {
    const { container } = render(<ShapeBlend data={seq} progress={0} />);
    const [x, y, w, h] = container.querySelector('svg')!.getAttribute('viewBox')!.split(' ').map(Number);
    for (const d of seq.steps) for (const c of d.contours) for (const p of [c.from.points, c.to.points]) {
      p.forEach((v, i) => (i % 2 ? expect(v >= y && v <= y + h).toBe(true) : expect(v >= x && v <= x + w).toBe(true)));
    }
  });

  test('a JSON round trip (a JSON import) plays the same', async () => {
    const json = JSON.parse(JSON.stringify(seq));
    const { container } = render(<ShapeBlend data={json} progress={0.6} />);
    await loaded();
    expect(dOf(container)).toBe(sequencePathAt(seq, 0.6));
  });
});

describe('<ShapeBlend data={sequence}> playing', () => {
  test('the run lasts the steps together, each eased by its own easing; d = sequencePathAt at the s onFrame reports, across the boundaries', async () => {
    const c = clock();
    const seen: number[] = [];
    let frames = 0;
    let bad = '';
    const steps = [{ duration: 400, easing: 'linear' as const }, { duration: 800, easing: 'easeIn' as const }, { duration: 400 }];
    const timing = { durations: [400, 800, 400], easings: [easings.linear, easings.easeIn, easings.easeOut] };
    const onEnd = vi.fn();
    let container!: HTMLElement;
    const onFrame = (s: number) => {
      seen.push(s);
      frames++;
      // Checked after the frame is drawn (the component calls onFrame then).
      queueMicrotask(() => {
        const want = sequencePathAt(seq, s, timing);
        if (dOf(container) !== want && !bad) bad = `s = ${s}`;
      });
    };
    ({ container } = render(<ShapeBlend data={seq} steps={steps} easing="easeOut" scheduler={c.sch} onFrame={onFrame} onEnd={onEnd} />));
    await loaded();
    for (const ms of [100, 299, 1, 1, 98, 300, 400, 1, 1, 397, 1, 1, 100]) {
      await act(async () => c.advance(ms));
      const s = seen.at(-1)!;
      expect(dOf(container), `s = ${s}`).toBe(sequencePathAt(seq, s, timing));
    }
    expect(bad).toBe('');
    // The clock's times over the 1600 ms run: 399 ms is step 0, 401 ms step 1, 1201 ms step 2.
    expect(seen).toContain(399 / 1600);
    expect(seen).toContain(401 / 1600);
    expect(sequencePlace(seq, 399 / 1600, timing).step).toBe(0);
    expect(sequencePlace(seq, 401 / 1600, timing).step).toBe(1);
    expect(sequencePlace(seq, 1201 / 1600, timing).step).toBe(2);
    expect(seen).toContain(1201 / 1600);
    // 1600 ms in all: the run has ended on the last step's end.
    expect(seen.at(-1)).toBe(1);
    expect(dOf(container)).toBe(pathAt(last(), 1));
    expect(onEnd).toHaveBeenCalledTimes(1);
    expect(c.pending.size).toBe(0);
    expect(frames).toBeGreaterThan(10);
  });

  test('without steps each step lasts `duration`: three steps of 500 ms make a 1500 ms run', async () => {
    const c = clock();
    const onEnd = vi.fn();
    const { container } = render(<ShapeBlend data={seq} duration={500} easing="linear" scheduler={c.sch} onEnd={onEnd} />);
    await loaded();
    await act(async () => c.advance(750));
    expect(dOf(container)).toBe(pathAt(seq.steps[1], 0.5));
    await act(async () => c.advance(749));
    expect(onEnd).not.toHaveBeenCalled();
    await act(async () => c.advance(1));
    expect(onEnd).toHaveBeenCalledTimes(1);
    expect(dOf(container)).toBe(pathAt(last(), 1));
  });

  test('a toggle: playing to the end goes A → B → C, reverse() + play() goes C → B → A and ends on step 0 at t = 0', async () => {
    const c = clock();
    let api: ReturnType<typeof useShapeBlend> | undefined;
    const steps: number[] = [];
    const timing = { easings: easings.linear };
    function Toggle() {
      api = useShapeBlend(seq, { duration: 300, easing: 'linear', scheduler: c.sch, onFrame: (s) => steps.push(sequencePlace(seq, s, timing).step) });
      return (
        <svg viewBox={api.viewBox.join(' ')}>
          <path ref={api.ref} d={api.d} />
        </svg>
      );
    }
    const { container } = render(<Toggle />);
    await loaded();
    for (let i = 0; i < 10; i++) await act(async () => c.advance(100));
    expect(api!.player.playing).toBe(false);
    expect(api!.player.progress).toBe(1);
    expect(dOf(container)).toBe(pathAt(last(), 1));
    const forward = [...new Set(steps)];
    expect(forward).toEqual([0, 1, 2]);
    steps.length = 0;
    act(() => {
      api!.player.reverse();
      api!.player.play();
    });
    for (const ms of [150, 300, 1]) {
      await act(async () => c.advance(ms));
      expect(dOf(container)).toBe(sequencePathAt(seq, api!.player.progress, timing));
    }
    for (let i = 0; i < 10; i++) await act(async () => c.advance(100));
    expect([...new Set(steps)]).toEqual([2, 1, 0]);
    expect(api!.player.progress).toBe(0);
    expect(dOf(container)).toBe(pathAt(seq.steps[0], 0));
  });

  test("reduced motion ('always') shows the end state at once (a fade from the start), onEnd fires", async () => {
    const c = clock();
    const onEnd = vi.fn();
    const { container } = render(<ShapeBlend data={seq} duration={400} reducedMotion="always" scheduler={c.sch} onEnd={onEnd} />);
    await loaded();
    // The ghost under the path shows the run's start, fading out; the path shows the end.
    expect(pathsOf(container)).toHaveLength(2);
    expect(pathsOf(container)[1].getAttribute('d')).toBe(pathAt(last(), 1));
    expect(pathsOf(container)[0].getAttribute('d')).toBe(pathAt(seq.steps[0], 0));
    expect(onEnd).toHaveBeenCalledTimes(1);
    await act(async () => c.advance(250));
    expect(pathsOf(container)).toHaveLength(1);
    expect(dOf(container)).toBe(pathAt(last(), 1));
  });

  test('steps that need the intrinsic path get it: frames are sequencePathAt(…, { intrinsic })', async () => {
    const iseq = intrinsicSequence();
    const { container, rerender } = render(<ShapeBlend data={iseq} progress={0.7} />);
    await waitFor(() => expect(dOf(container)).toBe(sequencePathAt(iseq, 0.7, {}, { intrinsic })));
    expect(sequencePathAt(iseq, 0.7, {}, { intrinsic })).not.toBe(sequencePathAt(iseq, 0.7, {}, { path: 'linear' }));
    rerender(<ShapeBlend data={iseq} progress={0.9} />);
    expect(dOf(container)).toBe(sequencePathAt(iseq, 0.9, {}, { intrinsic }));
  });
});

describe('<ShapeBlend data={sequence} renderer="canvas">', () => {
  test('the canvas gets drawSequenceAt(seq, s, timing) (to 1e-9: the step time goes through the timeline), filled with the fill rule', async () => {
    const m = mockCanvas(HTMLCanvasElement.prototype);
    try {
      const steps = [{ duration: 400 }, { duration: 800 }, { duration: 400 }];
      const { rerender } = render(<ShapeBlend data={seq} renderer="canvas" width={100} progress={0.3} steps={steps} />);
      await loaded();
      for (const s of [0.3, 0.25 - 1e-9, 0.9]) {
        rerender(<ShapeBlend data={seq} renderer="canvas" width={100} progress={s} steps={steps} />);
        const { calls } = m.made.at(-1)!;
        const frame = calls.slice(calls.map((c) => c[0]).lastIndexOf('beginPath') + 1);
        const want: Array<[string, ...number[]]> = [];
        drawSequenceAt({ moveTo: (...a) => want.push(['moveTo', ...a]), bezierCurveTo: (...a) => want.push(['bezierCurveTo', ...a]), closePath: () => want.push(['closePath']) }, seq, s, { durations: [400, 800, 400] });
        const drawn = frame.filter((c) => c[0] !== 'set fillStyle' && c[0] !== 'fill');
        expect(drawn.map((c) => c[0]), `s = ${s}`).toEqual(want.map((c) => c[0]));
        drawn.forEach((c, i) => c.slice(1).forEach((v, j) => expect(v as number).toBeCloseTo(want[i][j + 1] as number, 9)));
        expect(frame.at(-1)).toEqual(['fill', 'nonzero']);
      }
    } finally {
      m.restore();
    }
  });
});

describe('<ShapeBlend data={sequence}> bad input', () => {
  test('a step that cannot be drawn: a FormatError whose JSON path is inside the step', () => {
    vi.spyOn(console, 'error').mockImplementation(() => {});
    let err: unknown;
    try {
      render(<ShapeBlend data={brokenStep(seq, 1)} progress={0.5} />);
    } catch (e) {
      err = e;
    }
    expect(err).toBeInstanceOf(FormatError);
    expect((err as FormatError).path).toMatch(/^\$\.steps\[1\]\.contours\[0\]\.from\.knots/);
  });

  test('what only decodeSequence checks (a step of another version) fails once the chunk is there, rooted in its step', async () => {
    vi.spyOn(console, 'error').mockImplementation(() => {});
    const bad = { ...seq, steps: [seq.steps[0], { ...seq.steps[1], generator: 7 }, seq.steps[2]] } as unknown as BlendSequenceV1;
    await loadSequence();
    let err: unknown;
    try {
      render(<ShapeBlend data={bad} progress={0.5} />);
      await loaded();
    } catch (e) {
      err = e;
    }
    expect(err).toBeInstanceOf(FormatError);
    expect((err as FormatError).path).toBe('$.steps[1].generator');
  });

  test('`steps` with the wrong number of entries is a RangeError naming both counts', () => {
    vi.spyOn(console, 'error').mockImplementation(() => {});
    expect(() => render(<ShapeBlend data={seq} steps={[{ duration: 100 }, { duration: 100 }]} />)).toThrow(/steps: expected 3 entries .* got 2/);
  });
});

describe('<ShapeBlend data={sequence}> server render and hydration', () => {
  test('renderToString draws step 0 at t = 0, and hydrates without a mismatch', async () => {
    const html = renderToString(<ShapeBlend data={seq} duration={300} />);
    expect(html).toContain(`d="${pathAt(seq.steps[0], 0)}"`);
    const host = document.createElement('div');
    host.innerHTML = html;
    document.body.append(host);
    const errors = vi.spyOn(console, 'error').mockImplementation(() => {});
    const c = clock();
    let root!: ReturnType<typeof hydrateRoot>;
    await act(async () => {
      root = hydrateRoot(host, <ShapeBlend data={seq} duration={300} easing="linear" scheduler={c.sch} />, { onRecoverableError: (e) => errors(e) });
    });
    await loaded();
    await act(async () => c.advance(450));
    expect(host.querySelector('path')!.getAttribute('d')).toBe(pathAt(seq.steps[1], 0.5));
    expect(errors).not.toHaveBeenCalled();
    act(() => root.unmount());
    host.remove();
  });
});
