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
import { viewBoxOf } from '../../src/player/attach-blend.js';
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
    expect(() => render(<ShapeBlend data={wave} progress={0.5} />)).toThrow(/intrinsic/);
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

  test('prefers-reduced-motion shows the last frame unless reducedMotion={false}', () => {
    const mm = vi.spyOn(window, 'matchMedia').mockImplementation((q: string) => ({ matches: q.includes('reduce'), media: q }) as MediaQueryList);
    const c = clock();
    const a = render(<ShapeBlend data={doc} scheduler={c.sch} />);
    expect(dOf(a.container)).toBe(pathAt(doc, 1));
    expect(c.pending.size).toBe(0);
    const b = render(<ShapeBlend data={doc} scheduler={c.sch} reducedMotion={false} />);
    expect(dOf(b.container)).toBe(pathAt(doc, 0));
    expect(c.pending.size).toBe(1);
    mm.mockRestore();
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
