// @vitest-environment happy-dom
// <ShapeBlend> wiring: props reach the player (progress, playing, data, timing), unmount and data
// changes destroy it, server rendering emits the static frame, the canvas renderer draws.
import { act, cleanup, render } from '@testing-library/react';
import { StrictMode, useState } from 'react';
import { hydrateRoot } from 'react-dom/client';
import { renderToString } from 'react-dom/server';
import { afterEach, describe, expect, test, vi } from 'vitest';
import { easings, pathAt } from '../../src/player/index.js';
import { intrinsic } from '../../src/player/intrinsic.js';
import { ShapeBlend, useShapeBlend } from '../../src/react/index.js';
import { FADE_MS, viewBoxOf } from '../../src/player/attach-blend.js';
import { clock, load, mockCanvas } from '../helpers/player-doubles.js';

// Tell React that act() is in use (testing-library does this on import too).
(globalThis as { IS_REACT_ACT_ENVIRONMENT?: boolean }).IS_REACT_ACT_ENVIRONMENT = true;

const doc = load('glyph-B-to-D.json');
const other = load('glyph-o.json');
const ring = load('square-to-circle.json');
const wave = load('open-wave.json');
const xCheck = load('stroke-x-to-check.json');

const pathOf = (c: HTMLElement) => c.querySelector('path')!;
const dOf = (c: HTMLElement) => pathOf(c).getAttribute('d');

afterEach(() => {
  cleanup();
  vi.restoreAllMocks();
});

/** The box of the control points, computed here independently of the component. */
function box(d: typeof doc): number[] {
  const xs: number[] = [], ys: number[] = [];
  for (const c of d.contours) for (const p of [c.from.points, c.to.points]) p.forEach((v, i) => (i % 2 ? ys : xs).push(v));
  const x0 = Math.min(...xs), y0 = Math.min(...ys);
  return [x0, y0, Math.max(...xs) - x0, Math.max(...ys) - y0];
}

describe('<ShapeBlend progress>', () => {
  test('renders an <svg> whose <path d> is pathAt(doc, progress), with the document fill rule and its control-point box as view box', () => {
    const { container } = render(<ShapeBlend data={doc} progress={0.5} />);
    const svg = container.querySelector('svg')!;
    expect(svg).not.toBeNull();
    expect(dOf(container)).toBe(pathAt(doc, 0.5));
    expect(pathOf(container).getAttribute('fill-rule')).toBe(doc.fillRule);
    expect(pathOf(container).getAttribute('fill')).toBe('currentColor');
    expect(svg.getAttribute('viewBox')!.split(' ').map(Number)).toEqual(box(doc));
    expect(viewBoxOf(doc)).toEqual(box(doc));
  });

  test('changing progress updates d (linear, no easing); out-of-range and NaN progress are clamped', () => {
    const { container, rerender } = render(<ShapeBlend data={doc} progress={0.2} easing="easeIn" />);
    expect(dOf(container)).toBe(pathAt(doc, 0.2));
    for (const p of [0.37, 0.9, 1, 0]) {
      rerender(<ShapeBlend data={doc} progress={p} easing="easeIn" />);
      expect(dOf(container)).toBe(pathAt(doc, p));
    }
    rerender(<ShapeBlend data={doc} progress={7} />);
    expect(dOf(container)).toBe(pathAt(doc, 1));
    rerender(<ShapeBlend data={doc} progress={NaN} />);
    expect(dOf(container)).toBe(pathAt(doc, 0));
  });

  test('a viewBox prop wins; a stroke pads the computed box by half its width', () => {
    const { container, rerender } = render(<ShapeBlend data={doc} progress={0} viewBox="0 0 10 20" />);
    expect(container.querySelector('svg')!.getAttribute('viewBox')).toBe('0 0 10 20');
    rerender(<ShapeBlend data={doc} progress={0} viewBox={[1, 2, 3, 4]} />);
    expect(container.querySelector('svg')!.getAttribute('viewBox')).toBe('1 2 3 4');
    rerender(<ShapeBlend data={doc} progress={0} stroke="red" strokeWidth={8} />);
    const [x, y, w, h] = box(doc);
    expect(container.querySelector('svg')!.getAttribute('viewBox')).toBe([x - 4, y - 4, w + 8, h + 8].join(' '));
    expect(pathOf(container).getAttribute('stroke')).toBe('red');
    expect(pathOf(container).getAttribute('stroke-width')).toBe('8');
  });

  test('fill, stroke, className, style, id, role, aria-* and data-* pass through', () => {
    const { container } = render(
      <ShapeBlend data={doc} progress={0.5} fill="#123456" stroke="blue" className="morph" style={{ color: 'red' }} id="m1" role="img" aria-label="B into D" data-testid="sb" width={120} height={80} />,
    );
    const svg = container.querySelector('svg')!;
    expect(svg.getAttribute('class')).toBe('morph');
    expect(svg.getAttribute('style')).toContain('color: red');
    expect(svg.getAttribute('id')).toBe('m1');
    expect(svg.getAttribute('role')).toBe('img');
    expect(svg.getAttribute('aria-label')).toBe('B into D');
    expect(svg.getAttribute('data-testid')).toBe('sb');
    expect(svg.getAttribute('width')).toBe('120');
    expect(svg.getAttribute('height')).toBe('80');
    expect(pathOf(container).getAttribute('fill')).toBe('#123456');
    expect(pathOf(container).getAttribute('stroke')).toBe('blue');
  });

  test('path and intrinsic reach the player: d is pathAt(doc, p, { path, intrinsic })', () => {
    const { container, rerender } = render(<ShapeBlend data={wave} progress={0.4} intrinsic={intrinsic} />);
    expect(dOf(container)).toBe(pathAt(wave, 0.4, { intrinsic }));
    rerender(<ShapeBlend data={wave} progress={0.4} path="linear" intrinsic={intrinsic} />);
    expect(dOf(container)).toBe(pathAt(wave, 0.4, { path: 'linear' }));
    expect(pathAt(wave, 0.4, { path: 'linear' })).not.toBe(pathAt(wave, 0.4, { intrinsic }));
  });

  test('a list of documents is one timeline: progress 0.75 of A→B, B→C is the middle of B→C', () => {
    const { container } = render(<ShapeBlend data={[doc, other]} progress={0.75} />);
    expect(dOf(container)).toBe(pathAt(other, 0.5));
  });

  test('a document that cannot be drawn throws a FormatError while rendering', () => {
    vi.spyOn(console, 'error').mockImplementation(() => {});
    expect(() => render(<ShapeBlend data={{ ...wave, version: 2 }} progress={0.5} />)).toThrow(/\$\.version: unsupported-version/);
    expect(() => render(<ShapeBlend data={{ ...wave, fillRule: 'even-odd' }} progress={0.5} />)).toThrow(/\$\.fillRule: bad-value/);
  });
});

describe('<ShapeBlend> playing', () => {
  test('without progress it plays via the scheduler with duration and easing; onEnd fires once at the end', () => {
    const c = clock();
    const onEnd = vi.fn();
    const { container } = render(<ShapeBlend data={doc} duration={400} easing="easeOut" scheduler={c.sch} onEnd={onEnd} />);
    expect(dOf(container)).toBe(pathAt(doc, 0));
    expect(c.pending.size).toBe(1);
    act(() => c.advance(100));
    expect(dOf(container)).toBe(pathAt(doc, easings.easeOut(0.25)));
    act(() => c.advance(400));
    expect(dOf(container)).toBe(pathAt(doc, 1));
    expect(onEnd).toHaveBeenCalledTimes(1);
    expect(c.pending.size).toBe(0);
  });

  test('loop and alternate: the second repetition runs backwards and keeps going', () => {
    const c = clock();
    const { container } = render(<ShapeBlend data={doc} duration={100} easing="linear" loop alternate scheduler={c.sch} />);
    act(() => c.advance(125));
    expect(dOf(container)).toBe(pathAt(doc, 0.75));
    act(() => c.advance(1000, 10));
    expect(c.pending.size).toBe(1);
  });

  test('playing={false} pauses (no frames, no pending request); playing={true} resumes where it was', () => {
    const c = clock();
    const onFrame = vi.fn();
    const el = (playing: boolean) => <ShapeBlend data={doc} duration={1000} easing="linear" playing={playing} scheduler={c.sch} onFrame={onFrame} />;
    const { container, rerender } = render(el(true));
    act(() => c.advance(300));
    rerender(el(false));
    expect(c.pending.size).toBe(0);
    const calls = onFrame.mock.calls.length;
    act(() => c.advance(500));
    expect(onFrame.mock.calls.length).toBe(calls);
    expect(dOf(container)).toBe(pathAt(doc, 0.3));
    rerender(el(true));
    act(() => c.advance(200));
    expect(dOf(container)).toBe(pathAt(doc, 0.5));
  });

  test('playing={false} from the start shows the first frame and requests nothing', () => {
    const c = clock();
    const { container } = render(<ShapeBlend data={doc} playing={false} scheduler={c.sch} />);
    expect(c.stats.requests).toBe(0);
    expect(dOf(container)).toBe(pathAt(doc, 0));
  });

  test('duration and callbacks are read live: a new duration changes the speed without restarting', () => {
    const c = clock();
    const el = (duration: number) => <ShapeBlend data={doc} duration={duration} easing="linear" scheduler={c.sch} />;
    const { container, rerender } = render(el(1000));
    act(() => c.advance(250));
    rerender(el(500));
    expect(dOf(container)).toBe(pathAt(doc, 0.25));
    act(() => c.advance(100));
    expect(dOf(container)).toBe(pathAt(doc, 0.45));
  });

  test('new data destroys the old player (its pending frame is cancelled) and starts a new one', () => {
    const c = clock();
    const { container, rerender } = render(<ShapeBlend data={doc} duration={1000} easing="linear" scheduler={c.sch} />);
    act(() => c.advance(500));
    expect(dOf(container)).toBe(pathAt(doc, 0.5));
    rerender(<ShapeBlend data={other} duration={1000} easing="linear" scheduler={c.sch} />);
    expect(c.pending.size).toBe(1);
    expect(dOf(container)).toBe(pathAt(other, 0));
    act(() => c.advance(250));
    expect(dOf(container)).toBe(pathAt(other, 0.25));
  });

  test('unmount destroys the player: nothing pending, no further frames', () => {
    const c = clock();
    const onFrame = vi.fn();
    const { unmount } = render(<ShapeBlend data={doc} scheduler={c.sch} onFrame={onFrame} />);
    act(() => c.advance(100));
    const n = onFrame.mock.calls.length;
    unmount();
    expect(c.pending.size).toBe(0);
    c.advance(100);
    expect(onFrame.mock.calls.length).toBe(n);
  });

  test('StrictMode (effects mounted twice) leaves one running player', () => {
    const c = clock();
    const onFrame = vi.fn();
    render(
      <StrictMode>
        <ShapeBlend data={doc} scheduler={c.sch} onFrame={onFrame} />
      </StrictMode>,
    );
    expect(c.pending.size).toBe(1);
    onFrame.mockClear();
    act(() => c.advance(16));
    expect(onFrame).toHaveBeenCalledTimes(1);
  });

  test('without a scheduler it runs on requestAnimationFrame', () => {
    const frames: Array<(t: number) => void> = [];
    vi.spyOn(window, 'requestAnimationFrame').mockImplementation((cb) => frames.push(cb));
    vi.spyOn(window, 'cancelAnimationFrame').mockImplementation(() => {});
    vi.spyOn(performance, 'now').mockReturnValue(0);
    const { container } = render(<ShapeBlend data={doc} duration={1000} easing="linear" />);
    expect(frames.length).toBe(1);
    act(() => frames.shift()!(600));
    expect(dOf(container)).toBe(pathAt(doc, 0.6));
  });
});

describe('<ShapeBlend> on the real frame clock', () => {
  test('a first frame stamped before play() does not stop a looping player (Chromium stamps frames with their start)', () => {
    const frames: Array<(t: number) => void> = [];
    vi.spyOn(window, 'requestAnimationFrame').mockImplementation((cb) => frames.push(cb));
    vi.spyOn(window, 'cancelAnimationFrame').mockImplementation(() => {});
    vi.spyOn(performance, 'now').mockReturnValue(1000);
    const onEnd = vi.fn();
    const { container } = render(<ShapeBlend data={doc} duration={1000} easing="linear" loop onEnd={onEnd} />);
    act(() => frames.shift()!(995));
    expect(onEnd).not.toHaveBeenCalled();
    expect(frames.length).toBe(1);
    act(() => frames.shift()!(1250));
    expect(dOf(container)).toBe(pathAt(doc, 0.25));
  });
});

describe('useShapeBlend', () => {
  test('exposes the player: seek, pause, play, reverse, playing, progress', () => {
    const c = clock();
    let api: ReturnType<typeof useShapeBlend> | undefined;
    function Custom() {
      api = useShapeBlend(doc, { duration: 1000, easing: 'linear', scheduler: c.sch });
      return (
        <svg viewBox={api.viewBox.join(' ')}>
          <path ref={api.ref} d={api.d} fillRule={api.fillRule} />
        </svg>
      );
    }
    const { container } = render(<Custom />);
    expect(api!.player.playing).toBe(true);
    act(() => c.advance(200));
    expect(api!.player.progress).toBeCloseTo(0.2, 12);
    act(() => api!.player.pause());
    expect(api!.player.playing).toBe(false);
    act(() => api!.player.seek(0.6));
    expect(dOf(container)).toBe(pathAt(doc, 0.6));
    act(() => {
      api!.player.reverse();
      api!.player.play();
    });
    act(() => c.advance(100));
    expect(dOf(container)).toBe(pathAt(doc, 0.5));
  });

  test('before mount the player object is inert', () => {
    let api: ReturnType<typeof useShapeBlend> | undefined;
    function NoElement() {
      api = useShapeBlend(doc, { progress: 0.5 });
      return null;
    }
    render(<NoElement />);
    expect(() => api!.player.seek(0.3)).not.toThrow();
    expect(api!.player.playing).toBe(false);
    expect(api!.d).toBe(pathAt(doc, 0.5));
  });
});

describe('<ShapeBlend> with a stroke document', () => {
  test('the <path> is stroked (currentColor, the frame\'s width, the caps and joins), not filled; the width follows progress', () => {
    expect(xCheck.stroke).toEqual({ width: [2, 1.5], cap: 'round', join: 'round' });
    const { container, rerender } = render(<ShapeBlend data={xCheck} progress={0} />);
    const p = pathOf(container);
    expect(p.getAttribute('d')).toBe(pathAt(xCheck, 0));
    expect(p.getAttribute('fill')).toBe('none');
    expect(p.getAttribute('stroke')).toBe('currentColor');
    expect(p.getAttribute('stroke-width')).toBe('2');
    expect(p.getAttribute('stroke-linecap')).toBe('round');
    expect(p.getAttribute('stroke-linejoin')).toBe('round');
    expect(p.hasAttribute('fill-rule')).toBe(false);
    rerender(<ShapeBlend data={xCheck} progress={0.5} />);
    expect(p.getAttribute('d')).toBe(pathAt(xCheck, 0.5));
    expect(Number(p.getAttribute('stroke-width'))).toBeCloseTo(1.75, 12);
    rerender(<ShapeBlend data={xCheck} progress={1} stroke="#0a0" fill="red" />);
    expect(p.getAttribute('stroke')).toBe('#0a0');
    expect(p.getAttribute('fill')).toBe('none');
    // The vanishing stroke leaves no dot at its collapsed end.
    expect(p.getAttribute('d')!.match(/M/g)).toHaveLength(1);
  });

  test('the default view box is padded by half the widest stroke; the server renders the same paint', () => {
    const { container } = render(<ShapeBlend data={xCheck} progress={0.25} />);
    const [x, y, w, h] = box(xCheck);
    expect(container.querySelector('svg')!.getAttribute('viewBox')).toBe([x - 1, y - 1, w + 2, h + 2].join(' '));
    const html = renderToString(<ShapeBlend data={xCheck} progress={0.25} />);
    expect(html).toContain('fill="none"');
    expect(html).toContain('stroke-width="1.875"');
    expect(html).toContain('stroke-linecap="round"');
  });

  test('on a canvas it strokes with the document\'s width, caps and joins and never fills', () => {
    const m = mockCanvas(HTMLCanvasElement.prototype);
    try {
      render(<ShapeBlend data={xCheck} renderer="canvas" progress={0.5} width={100} stroke="#123456" />);
      const { calls } = m.made.at(-1)!;
      const frame = calls.slice(calls.map((c) => c[0]).lastIndexOf('clearRect'));
      expect(frame.map((c) => c[0])).not.toContain('fill');
      expect(frame).toContainEqual(['set lineWidth', 1.75]);
      expect(frame).toContainEqual(['set lineCap', 'round']);
      expect(frame).toContainEqual(['set lineJoin', 'round']);
      expect(frame).toContainEqual(['set strokeStyle', '#123456']);
      expect(frame.at(-1)).toEqual(['stroke']);
    } finally {
      m.restore();
    }
  });
});

describe('<ShapeBlend renderer="canvas">', () => {
  test('draws on a <canvas> sized by width/height, scaled to the view box and the device pixel ratio, with the fill rule', () => {
    const m = mockCanvas(HTMLCanvasElement.prototype);
    try {
      const ring2 = { ...ring, fillRule: 'evenodd' as const };
      const { container } = render(<ShapeBlend data={ring2} renderer="canvas" progress={0.5} width={200} height={100} pixelRatio={2} fill="#f00" stroke="#00f" strokeWidth={3} role="img" aria-label="ring" />);
      const canvas = container.querySelector('canvas')!;
      expect(container.querySelector('svg')).toBeNull();
      expect(canvas.width).toBe(400);
      expect(canvas.height).toBe(200);
      expect(canvas.style.width).toBe('200px');
      expect(canvas.getAttribute('aria-label')).toBe('ring');
      const { calls } = m.made.at(-1)!;
      const names = calls.map((c) => c[0]);
      expect(names).toContain('clearRect');
      expect(names).toContain('beginPath');
      expect(names).toContain('moveTo');
      expect(names).toContain('bezierCurveTo');
      // The last frame is the one at progress 0.5: its moves are pathAt's.
      const lastClear = names.lastIndexOf('clearRect');
      const frame = calls.slice(lastClear);
      const [vx, vy, vw, vh] = box(ring2).map((v, i) => (i < 2 ? v - 1.5 : v + 3));
      const s = Math.min(400 / vw, 200 / vh);
      const xf = frame.find((c) => c[0] === 'setTransform')!;
      expect(xf.slice(1)).toEqual([s, 0, 0, s, (400 - vw * s) / 2 - vx * s, (200 - vh * s) / 2 - vy * s]);
      const first = frame.find((c) => c[0] === 'moveTo')!;
      const m0 = /^M(\S+) (\S+?)C/.exec(pathAt(ring2, 0.5))!;
      expect(Number(first[1])).toBeCloseTo(Number(m0[1]), 3);
      expect(Number(first[2])).toBeCloseTo(Number(m0[2]), 3);
      expect(frame).toContainEqual(['fill', 'evenodd']);
      expect(frame).toContainEqual(['set fillStyle', '#f00']);
      expect(frame).toContainEqual(['set lineWidth', 3]);
      expect(frame).toContainEqual(['stroke']);
    } finally {
      m.restore();
    }
  });

  test('a missing side follows the view box aspect; new progress redraws; unmount stops drawing', () => {
    const m = mockCanvas(HTMLCanvasElement.prototype);
    try {
      const c = clock();
      const [, , w, h] = box(doc);
      const { container, rerender, unmount } = render(<ShapeBlend data={doc} renderer="canvas" progress={0.1} width={300} pixelRatio={1} scheduler={c.sch} />);
      const canvas = container.querySelector('canvas')!;
      expect(canvas.height).toBe(Math.round((300 * h) / w));
      const rec = m.made.at(-1)!;
      const before = rec.calls.filter((x) => x[0] === 'fill').length;
      rerender(<ShapeBlend data={doc} renderer="canvas" progress={0.6} width={300} pixelRatio={1} scheduler={c.sch} />);
      expect(rec.calls.filter((x) => x[0] === 'fill').length).toBe(before + 1);
      unmount();
      expect(c.pending.size).toBe(0);
    } finally {
      m.restore();
    }
  });

  test('currentColor is the canvas CSS colour; switching renderer moves the player to the new element', () => {
    const m = mockCanvas(HTMLCanvasElement.prototype);
    try {
      const c = clock();
      function Switch() {
        const [r, setR] = useState<'svg' | 'canvas'>('svg');
        return (
          <div>
            <button onClick={() => setR('canvas')}>canvas</button>
            <ShapeBlend data={doc} renderer={r} scheduler={c.sch} style={{ color: 'rgb(1, 2, 3)' }} />
          </div>
        );
      }
      const { container } = render(<Switch />);
      expect(container.querySelector('path')).not.toBeNull();
      act(() => container.querySelector('button')!.click());
      expect(container.querySelector('canvas')).not.toBeNull();
      expect(c.pending.size).toBe(1);
      act(() => c.advance(100));
      const rec = m.made.at(-1)!;
      expect(rec.calls.some((x) => x[0] === 'set fillStyle' && /rgb\(1, 2, 3\)|#010203/i.test(String(x[1])))).toBe(true);
    } finally {
      m.restore();
    }
  });
});

describe('hydration', () => {
  test('hydrating the server markup reports no mismatch and then plays', () => {
    const c = clock();
    const el = <ShapeBlend data={doc} duration={1000} easing="linear" scheduler={c.sch} />;
    const host = document.createElement('div');
    host.innerHTML = renderToString(el);
    document.body.appendChild(host);
    const errors = vi.spyOn(console, 'error');
    let root: ReturnType<typeof hydrateRoot> | undefined;
    act(() => {
      root = hydrateRoot(host, el, { onRecoverableError: (e) => errors(e) });
    });
    expect(errors).not.toHaveBeenCalled();
    act(() => c.advance(500));
    expect(host.querySelector('path')!.getAttribute('d')).toBe(pathAt(doc, 0.5));
    act(() => root!.unmount());
    expect(c.pending.size).toBe(0);
    host.remove();
  });
});

/** matchMedia answering prefers-reduced-motion with `reduce.on`; `fire()` tells its listeners of a change. */
function stubReducedMotion(on: boolean) {
  const state = { on, listeners: new Set<() => void>() };
  vi.spyOn(window, 'matchMedia').mockImplementation(
    (q: string) =>
      ({
        media: q,
        get matches() {
          return state.on && q.replace(/\s/g, '') === '(prefers-reduced-motion:reduce)';
        },
        addEventListener: (_: string, f: () => void) => state.listeners.add(f),
        removeEventListener: (_: string, f: () => void) => state.listeners.delete(f),
      }) as unknown as MediaQueryList,
  );
  return { state, fire: () => state.listeners.forEach((f) => f()) };
}

const pathsOf = (c: HTMLElement) => [...c.querySelectorAll('path')];

describe('<ShapeBlend> under reduced motion', () => {
  test("'user' (default) with prefers-reduced-motion: the end frame at once, cross-faded from the start frame within FADE_MS, never an in-between shape", () => {
    stubReducedMotion(true);
    const c = clock();
    const onEnd = vi.fn();
    const { container } = render(<ShapeBlend data={doc} duration={900} scheduler={c.sch} onEnd={onEnd} />);
    const ends = [pathAt(doc, 0), pathAt(doc, 1)];
    // The component's own path shows the end; a copy under it, hidden from assistive technology, the start.
    let [ghost, main] = pathsOf(container);
    expect(pathsOf(container)).toHaveLength(2);
    expect(main).toBe(container.querySelector('svg > path:last-child'));
    expect(main.getAttribute('d')).toBe(ends[1]);
    expect(ghost.getAttribute('d')).toBe(ends[0]);
    expect(ghost.getAttribute('aria-hidden')).toBe('true');
    expect(ghost.getAttribute('fill-rule')).toBe(main.getAttribute('fill-rule'));
    expect([ghost.style.opacity, main.style.opacity]).toEqual(['1', '0']);
    expect(onEnd).toHaveBeenCalledTimes(1);
    const steps = 10;
    for (let k = 1; k < steps; k++) {
      act(() => c.advance(FADE_MS / steps));
      [ghost, main] = pathsOf(container);
      expect(Number(main.style.opacity)).toBeCloseTo(k / steps, 9);
      expect(Number(ghost.style.opacity)).toBeCloseTo(1 - k / steps, 9);
      expect([ghost.getAttribute('d'), main.getAttribute('d')]).toEqual(ends);
    }
    act(() => c.advance(FADE_MS / steps));
    expect(pathsOf(container)).toHaveLength(1);
    expect(dOf(container)).toBe(ends[1]);
    expect(pathOf(container).style.opacity).toBe('');
    expect(c.pending.size).toBe(0);
    expect(onEnd).toHaveBeenCalledTimes(1);
  });

  test("a timeline shorter than FADE_MS fades over its duration; 'always' needs no media query; 'never' and false animate", () => {
    const c = clock();
    const a = render(<ShapeBlend data={doc} duration={100} reducedMotion="always" scheduler={c.sch} />);
    act(() => c.advance(50));
    expect(Number(pathsOf(a.container)[1].style.opacity)).toBeCloseTo(0.5, 9);
    act(() => c.advance(50));
    expect(pathsOf(a.container)).toHaveLength(1);
    stubReducedMotion(true);
    for (const reducedMotion of ['never', false] as const) {
      const c2 = clock();
      const b = render(<ShapeBlend data={doc} duration={1000} easing="linear" reducedMotion={reducedMotion} scheduler={c2.sch} />);
      act(() => c2.advance(400));
      expect(dOf(b.container), String(reducedMotion)).toBe(pathAt(doc, 0.4));
      expect(pathsOf(b.container)).toHaveLength(1);
      b.unmount();
    }
  });

  test('an icon toggle (playing, then reverse + play) fades between its two ends each time', () => {
    stubReducedMotion(true);
    const c = clock();
    let player: ReturnType<typeof useShapeBlend>['player'] | undefined;
    function Toggle({ playing }: { playing: boolean }) {
      const r = useShapeBlend(doc, { playing, duration: 300, scheduler: c.sch });
      player = r.player;
      return (
        <svg viewBox={r.viewBox.join(' ')}>
          <path ref={r.ref} d={r.d} />
        </svg>
      );
    }
    const { container, rerender } = render(<Toggle playing={false} />);
    expect(dOf(container)).toBe(pathAt(doc, 0));
    expect(pathsOf(container)).toHaveLength(1);
    rerender(<Toggle playing />);
    expect(pathsOf(container).map((p) => p.getAttribute('d'))).toEqual([pathAt(doc, 0), pathAt(doc, 1)]);
    act(() => c.advance(FADE_MS));
    expect(pathsOf(container).map((p) => p.getAttribute('d'))).toEqual([pathAt(doc, 1)]);
    act(() => {
      player!.reverse();
      player!.play();
    });
    expect(pathsOf(container).map((p) => p.getAttribute('d'))).toEqual([pathAt(doc, 1), pathAt(doc, 0)]);
    // A seek in the middle of a fade ends it: the frame asked for, alone.
    act(() => c.advance(FADE_MS / 2));
    act(() => player!.seek(0.5));
    expect(pathsOf(container).map((p) => p.getAttribute('d'))).toEqual([pathAt(doc, easings.easeInOut(0.5))]);
    expect(pathOf(container).style.opacity).toBe('');
  });

  test('a morph looping forever shows one still frame; turning reduced motion on mid-run stops it on a real shape', () => {
    const mm = stubReducedMotion(true);
    const c = clock();
    const a = render(<ShapeBlend data={doc} duration={500} loop alternate scheduler={c.sch} />);
    act(() => c.advance(2000, 8));
    expect(pathsOf(a.container).map((p) => p.getAttribute('d'))).toEqual([pathAt(doc, 0)]);
    expect(c.pending.size).toBe(0);
    a.unmount();

    mm.state.on = false;
    const onEnd = vi.fn();
    const b = render(<ShapeBlend data={doc} duration={1000} easing="linear" scheduler={c.sch} onEnd={onEnd} />);
    const f = render(<ShapeBlend data={doc} duration={1000} easing="linear" loop scheduler={c.sch} />);
    act(() => c.advance(300));
    expect(dOf(b.container)).toBe(pathAt(doc, 0.3));
    mm.state.on = true;
    act(() => mm.fire());
    expect(dOf(b.container)).toBe(pathAt(doc, 1));
    expect(onEnd).toHaveBeenCalledTimes(1);
    expect(dOf(f.container)).toBe(pathAt(doc, 0));
    expect(c.pending.size).toBe(0);
    b.unmount();
    f.unmount();
    expect(mm.state.listeners.size).toBe(0);
  });

  test('a progress prop is shown as given under reduced motion (the page drives it)', () => {
    stubReducedMotion(true);
    const { container } = render(<ShapeBlend data={doc} progress={0.4} />);
    expect(pathsOf(container).map((p) => p.getAttribute('d'))).toEqual([pathAt(doc, 0.4)]);
  });

  test('on a canvas both frames are drawn each fade frame at complementary alpha, then the end frame alone', () => {
    stubReducedMotion(true);
    const m = mockCanvas(HTMLCanvasElement.prototype);
    try {
      const c = clock();
      render(<ShapeBlend data={doc} renderer="canvas" width={100} duration={800} scheduler={c.sch} />);
      const { calls } = m.made.at(-1)!;
      /** The fills of the last frame (since its last clearRect), each with the alpha set before it and the points it moved to. */
      const lastFrame = () => {
        const from = calls.map((x) => x[0]).lastIndexOf('clearRect');
        const fills: number[] = [];
        const moves: string[][] = [[]];
        let alpha = NaN;
        for (const [name, ...v] of calls.slice(from)) {
          if (name === 'set globalAlpha') alpha = v[0] as number;
          if (name === 'moveTo') moves.at(-1)!.push(`M${(v as number[]).map((x) => Math.round(x * 1e4) / 1e4).join(' ')}`);
          if (name === 'fill') fills.push(alpha), moves.push([]);
        }
        return { fills, clears: calls.slice(from).filter((x) => x[0] === 'clearRect').length, moves: moves.slice(0, -1) };
      };
      /** The subpath starts of pathAt(doc, t). */
      const starts = (t: number) => pathAt(doc, t).match(/M[-\d.]+ [-\d.]+/g);
      expect(lastFrame()).toEqual({ fills: [1, 0], clears: 1, moves: [starts(0), starts(1)] });
      act(() => c.advance(FADE_MS / 4));
      const f = lastFrame();
      expect(f.fills[0]).toBeCloseTo(0.75, 9);
      expect(f.fills[1]).toBeCloseTo(0.25, 9);
      // The two layers are the two ends, nothing in between.
      expect(f.moves).toEqual([starts(0), starts(1)]);
      act(() => c.advance(FADE_MS));
      expect(lastFrame()).toEqual({ fills: [1], clears: 1, moves: [starts(1)] });
      expect(c.pending.size).toBe(0);
    } finally {
      m.restore();
    }
  });
});

describe('<ShapeBlend> accessibility', () => {
  test('unlabelled it is decorative: aria-hidden="true" and focusable="false" on the <svg>, no role', () => {
    const { container } = render(<ShapeBlend data={doc} progress={0.5} />);
    const svg = container.querySelector('svg')!;
    expect(svg.getAttribute('aria-hidden')).toBe('true');
    expect(svg.getAttribute('focusable')).toBe('false');
    expect(svg.hasAttribute('role')).toBe(false);
  });

  test('aria-label, aria-labelledby or title make it a picture (role="img", not hidden); a given role or aria-hidden wins', () => {
    for (const props of [{ 'aria-label': 'B into D' }, { 'aria-labelledby': 'cap' }, { title: 'B into D' }]) {
      const { container, unmount } = render(<ShapeBlend data={doc} progress={0.5} {...props} />);
      const svg = container.querySelector('svg')!;
      expect(svg.getAttribute('role'), JSON.stringify(props)).toBe('img');
      expect(svg.hasAttribute('aria-hidden')).toBe(false);
      expect(svg.hasAttribute('focusable')).toBe(false);
      unmount();
    }
    const t = render(<ShapeBlend data={doc} progress={0.5} title="B into D" />);
    expect(t.container.querySelector('svg > title')!.textContent).toBe('B into D');
    expect(t.container.querySelector('svg')!.firstElementChild!.tagName.toLowerCase()).toBe('title');
    const r = render(<ShapeBlend data={doc} progress={0.5} role="presentation" />);
    expect(r.container.querySelector('svg')!.getAttribute('role')).toBe('presentation');
    expect(r.container.querySelector('svg')!.hasAttribute('aria-hidden')).toBe(false);
    const l = render(<ShapeBlend data={doc} progress={0.5} role="button" aria-label="morph" />);
    expect(l.container.querySelector('svg')!.getAttribute('role')).toBe('button');
    const h = render(<ShapeBlend data={doc} progress={0.5} aria-hidden={false} />);
    expect(h.container.querySelector('svg')!.getAttribute('aria-hidden')).toBe('false');
    const blank = render(<ShapeBlend data={doc} progress={0.5} aria-label="  " />);
    expect(blank.container.querySelector('svg')!.getAttribute('aria-hidden')).toBe('true');
  });

  test('a canvas: aria-hidden when unlabelled (no focusable); a title is its title attribute and makes it role="img"', () => {
    const m = mockCanvas(HTMLCanvasElement.prototype);
    try {
      const a = render(<ShapeBlend data={doc} renderer="canvas" progress={0.5} width={50} />);
      const c1 = a.container.querySelector('canvas')!;
      expect(c1.getAttribute('aria-hidden')).toBe('true');
      expect(c1.hasAttribute('focusable')).toBe(false);
      const b = render(<ShapeBlend data={doc} renderer="canvas" progress={0.5} width={50} title="B into D" />);
      const c2 = b.container.querySelector('canvas')!;
      expect([c2.getAttribute('title'), c2.getAttribute('role'), c2.hasAttribute('aria-hidden')]).toEqual(['B into D', 'img', false]);
    } finally {
      m.restore();
    }
  });
});
