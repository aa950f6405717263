// @vitest-environment happy-dom
// Vue ShapeBlend wiring: props reach the player (progress, playing, data, timing), unmount and
// data changes destroy it, server rendering emits the static frame, the canvas renderer draws.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { mount } from '@vue/test-utils';
import { createSSRApp, defineComponent, h, nextTick, reactive, ref } from 'vue';
import { renderToString } from 'vue/server-renderer';
import { afterEach, describe, expect, test, vi } from 'vitest';
import { easings, pathAt, type Player } from '../../src/player/index.js';
import { FADE_MS } from '../../src/player/attach-blend.js';
import { intrinsic } from '../../src/player/intrinsic.js';
import { ShapeBlend } from '../../src/vue/index.js';
import { clock, load, mockCanvas } from '../helpers/player-doubles.js';

const doc = load('glyph-B-to-D.json');
const other = load('glyph-o.json');
const ring = load('square-to-circle.json');
const wave = load('open-wave.json');
const xCheck = load('stroke-x-to-check.json');

function box(d: typeof doc): number[] {
  const xs: number[] = [], ys: number[] = [];
  for (const c of d.contours) for (const p of [c.from.points, c.to.points]) p.forEach((v, i) => (i % 2 ? ys : xs).push(v));
  const x0 = Math.min(...xs), y0 = Math.min(...ys);
  return [x0, y0, Math.max(...xs) - x0, Math.max(...ys) - y0];
}

const mounted: Array<{ unmount(): void }> = [];
function mountSB(props: Record<string, unknown>, attrs: Record<string, unknown> = {}) {
  const w = mount(ShapeBlend, { props: props as never, attrs, attachTo: document.body });
  mounted.push(w);
  return w;
}
afterEach(() => {
  for (const w of mounted.splice(0)) {
    try {
      w.unmount();
    } catch {
      // already unmounted by the test
    }
  }
  vi.restoreAllMocks();
});

const dOf = (w: ReturnType<typeof mountSB>) => w.find('path').attributes('d');


describe('ShapeBlend (Vue) with progress', () => {
  test('renders an <svg> whose <path d> is pathAt(doc, progress), with the fill rule and the control-point box', async () => {
    const w = mountSB({ data: doc, progress: 0.5 });
    await nextTick();
    expect(w.element.tagName.toLowerCase()).toBe('svg');
    expect(dOf(w)).toBe(pathAt(doc, 0.5));
    expect(w.find('path').attributes('fill-rule')).toBe(doc.fillRule);
    expect(w.find('path').attributes('fill')).toBe('currentColor');
    expect(w.attributes('viewBox')!.split(' ').map(Number)).toEqual(box(doc));
  });

  test('changing progress updates d (linear, no easing), clamped', async () => {
    const w = mountSB({ data: doc, progress: 0.2, easing: 'easeIn' });
    await nextTick();
    for (const p of [0.37, 0.9, 1, 0]) {
      await w.setProps({ progress: p });
      expect(dOf(w)).toBe(pathAt(doc, p));
    }
    await w.setProps({ progress: 3 });
    expect(dOf(w)).toBe(pathAt(doc, 1));
  });

  test('view-box prop wins; fill, stroke, class, style, role and aria-* pass through', async () => {
    const w = mountSB({ data: doc, progress: 0.5, viewBox: '0 0 10 20', fill: '#123456', stroke: 'blue', strokeWidth: 2, width: 120 }, { class: 'morph', style: 'color: red', role: 'img', 'aria-label': 'B into D' });
    await nextTick();
    expect(w.attributes('viewBox')).toBe('0 0 10 20');
    expect(w.attributes('class')).toBe('morph');
    expect(w.attributes('style')).toContain('color: red');
    expect(w.attributes('role')).toBe('img');
    expect(w.attributes('aria-label')).toBe('B into D');
    expect(w.attributes('width')).toBe('120');
    expect(w.find('path').attributes('fill')).toBe('#123456');
    expect(w.find('path').attributes('stroke')).toBe('blue');
    expect(w.find('path').attributes('stroke-width')).toBe('2');
  });

  test('path and intrinsic reach the player', async () => {
    const w = mountSB({ data: wave, progress: 0.4, intrinsic });
    await nextTick();
    expect(dOf(w)).toBe(pathAt(wave, 0.4, { intrinsic }));
    await w.setProps({ path: 'linear' });
    await nextTick();
    expect(dOf(w)).toBe(pathAt(wave, 0.4, { path: 'linear' }));
  });

  test('a reactive (deeply proxied) document is drawn from its raw object', async () => {
    const state = reactive({ doc: JSON.parse(JSON.stringify(doc)) as typeof doc });
    const Parent = defineComponent({ setup: () => () => h(ShapeBlend, { data: state.doc, progress: 0.3 }) });
    const w = mount(Parent, { attachTo: document.body });
    mounted.push(w);
    await nextTick();
    expect(w.find('path').attributes('d')).toBe(pathAt(doc, 0.3));
  });
});

describe('ShapeBlend (Vue) playing', () => {
  test('plays via the scheduler with duration and easing; emits end once', async () => {
    const c = clock();
    const w = mountSB({ data: doc, duration: 400, easing: 'easeOut', scheduler: c.sch });
    await nextTick();
    expect(dOf(w)).toBe(pathAt(doc, 0));
    expect(c.pending.size).toBe(1);
    c.advance(100);
    expect(dOf(w)).toBe(pathAt(doc, easings.easeOut(0.25)));
    c.advance(400);
    expect(dOf(w)).toBe(pathAt(doc, 1));
    expect(w.emitted('end')).toHaveLength(1);
    expect(w.emitted('frame')!.length).toBeGreaterThan(1);
  });

  test('playing=false pauses; playing=true resumes where it was', async () => {
    const c = clock();
    const w = mountSB({ data: doc, duration: 1000, easing: 'linear', scheduler: c.sch });
    await nextTick();
    c.advance(300);
    await w.setProps({ playing: false });
    expect(c.pending.size).toBe(0);
    c.advance(500);
    expect(dOf(w)).toBe(pathAt(doc, 0.3));
    await w.setProps({ playing: true });
    c.advance(200);
    expect(dOf(w)).toBe(pathAt(doc, 0.5));
  });

  test('playing=false from the start requests nothing', async () => {
    const c = clock();
    mountSB({ data: doc, playing: false, scheduler: c.sch });
    await nextTick();
    expect(c.stats.requests).toBe(0);
  });

  test('a new duration changes the speed without restarting', async () => {
    const c = clock();
    const w = mountSB({ data: doc, duration: 1000, easing: 'linear', scheduler: c.sch });
    await nextTick();
    c.advance(250);
    await w.setProps({ duration: 500 });
    c.advance(100);
    expect(dOf(w)).toBe(pathAt(doc, 0.45));
  });

  test('new data destroys the old player and starts a new one', async () => {
    const c = clock();
    const w = mountSB({ data: doc, duration: 1000, easing: 'linear', scheduler: c.sch });
    await nextTick();
    c.advance(500);
    await w.setProps({ data: other });
    expect(c.pending.size).toBe(1);
    expect(dOf(w)).toBe(pathAt(other, 0));
    c.advance(250);
    expect(dOf(w)).toBe(pathAt(other, 0.25));
  });

  test('unmount destroys the player: nothing pending, no further frames', async () => {
    const c = clock();
    const onFrame = vi.fn();
    const w = mountSB({ data: doc, scheduler: c.sch, onFrame });
    await nextTick();
    c.advance(100);
    const n = onFrame.mock.calls.length;
    expect(n).toBeGreaterThan(1);
    w.unmount();
    expect(c.pending.size).toBe(0);
    c.advance(100);
    expect(onFrame.mock.calls.length).toBe(n);
  });

  test('the exposed player seeks, pauses and reports progress', async () => {
    const c = clock();
    const sb = ref<{ player: Player } | null>(null);
    const Parent = defineComponent({ setup: () => () => h(ShapeBlend, { ref: sb, data: doc, duration: 1000, easing: 'linear', scheduler: c.sch }) });
    const w = mount(Parent, { attachTo: document.body });
    mounted.push(w);
    await nextTick();
    c.advance(200);
    expect(sb.value!.player.progress).toBeCloseTo(0.2, 12);
    sb.value!.player.pause();
    expect(sb.value!.player.playing).toBe(false);
    sb.value!.player.seek(0.6);
    expect(w.find('path').attributes('d')).toBe(pathAt(doc, 0.6));
  });
});

describe('ShapeBlend (Vue) with a stroke document', () => {
  test('the <path> is stroked at the frame\'s width with the caps and joins, not filled; the width follows progress', async () => {
    const w = mountSB({ data: xCheck, progress: 0 });
    await nextTick();
    const p = w.find('path').element;
    expect(p.getAttribute('d')).toBe(pathAt(xCheck, 0));
    expect(p.getAttribute('fill')).toBe('none');
    expect(p.getAttribute('stroke')).toBe('currentColor');
    expect(p.getAttribute('stroke-width')).toBe('2');
    expect(p.getAttribute('stroke-linecap')).toBe('round');
    expect(p.getAttribute('stroke-linejoin')).toBe('round');
    await w.setProps({ progress: 0.5 });
    expect(p.getAttribute('d')).toBe(pathAt(xCheck, 0.5));
    expect(Number(p.getAttribute('stroke-width'))).toBeCloseTo(1.75, 12);
    const [x, y, bw, bh] = box(xCheck);
    expect(w.find('svg').attributes('viewBox')).toBe([x - 1, y - 1, bw + 2, bh + 2].join(' '));
    const html = await renderToString(createSSRApp({ render: () => h(ShapeBlend, { data: xCheck, progress: 1, stroke: '#0a0' }) }));
    expect(html).toContain('fill="none"');
    expect(html).toContain('stroke="#0a0"');
    expect(html).toContain('stroke-width="1.5"');
    expect(html.match(/M/g)).toHaveLength(1); // no dot where the vanishing stroke ends
  });

  test('on a canvas it strokes with the document\'s width, caps and joins and never fills', async () => {
    const m = mockCanvas(HTMLCanvasElement.prototype);
    try {
      mountSB({ data: xCheck, renderer: 'canvas', progress: 0.5, width: 100, stroke: '#123456' });
      await nextTick();
      const { calls } = m.made.at(-1)!;
      const frame = calls.slice(calls.map((c) => c[0]).lastIndexOf('clearRect'));
      expect(frame.map((c) => c[0])).not.toContain('fill');
      expect(frame).toContainEqual(['set lineWidth', 1.75]);
      expect(frame).toContainEqual(['set lineCap', 'round']);
      expect(frame).toContainEqual(['set strokeStyle', '#123456']);
      expect(frame.at(-1)).toEqual(['stroke']);
    } finally {
      m.restore();
    }
  });
});

describe('ShapeBlend (Vue) renderer="canvas"', () => {
  test('draws on a <canvas> sized by width/height and the pixel ratio, with the fill rule', async () => {
    const m = mockCanvas(HTMLCanvasElement.prototype);
    try {
      const ring2 = { ...ring, fillRule: 'evenodd' as const };
      const w = mountSB({ data: ring2, renderer: 'canvas', progress: 0.5, width: 200, height: 100, pixelRatio: 2, fill: '#f00' }, { role: 'img', 'aria-label': 'ring' });
      await nextTick();
      const canvas = w.element as HTMLCanvasElement;
      expect(canvas.tagName.toLowerCase()).toBe('canvas');
      expect(canvas.width).toBe(400);
      expect(canvas.height).toBe(200);
      expect(canvas.style.width).toBe('200px');
      expect(canvas.getAttribute('aria-label')).toBe('ring');
      const { calls } = m.made.at(-1)!;
      const frame = calls.slice(calls.map((x) => x[0]).lastIndexOf('clearRect'));
      const [vx, vy, vw, vh] = box(ring2);
      const s = Math.min(400 / vw, 200 / vh);
      expect(frame.find((x) => x[0] === 'setTransform')!.slice(1)).toEqual([s, 0, 0, s, (400 - vw * s) / 2 - vx * s, (200 - vh * s) / 2 - vy * s]);
      expect(frame.filter((x) => x[0] === 'bezierCurveTo').length).toBeGreaterThan(0);
      expect(frame).toContainEqual(['fill', 'evenodd']);
      expect(frame).toContainEqual(['set fillStyle', '#f00']);
      const fills = calls.filter((x) => x[0] === 'fill').length;
      await w.setProps({ progress: 0.7 });
      expect(calls.filter((x) => x[0] === 'fill').length).toBe(fills + 1);
    } finally {
      m.restore();
    }
  });

  test('switching renderer moves the player to the new element', async () => {
    const m = mockCanvas(HTMLCanvasElement.prototype);
    try {
      const c = clock();
      const w = mountSB({ data: doc, scheduler: c.sch });
      await nextTick();
      await w.setProps({ renderer: 'canvas' });
      await nextTick();
      expect(w.element.tagName.toLowerCase()).toBe('canvas');
      expect(c.pending.size).toBe(1);
      c.advance(100);
      expect(m.made.at(-1)!.calls.some((x) => x[0] === 'bezierCurveTo')).toBe(true);
    } finally {
      m.restore();
    }
  });
});

describe('hydration', () => {
  test('hydrating the server markup warns of no mismatch and then plays', async () => {
    const c = clock();
    const app = () => createSSRApp({ render: () => h(ShapeBlend, { data: doc, duration: 1000, easing: 'linear', scheduler: c.sch }) });
    const host = document.createElement('div');
    host.innerHTML = await renderToString(app());
    document.body.appendChild(host);
    const warn = vi.spyOn(console, 'warn');
    const errors = vi.spyOn(console, 'error');
    const a = app();
    a.mount(host);
    await nextTick();
    expect(warn).not.toHaveBeenCalled();
    expect(errors).not.toHaveBeenCalled();
    c.advance(500);
    expect(host.querySelector('path')!.getAttribute('d')).toBe(pathAt(doc, 0.5));
    a.unmount();
    expect(c.pending.size).toBe(0);
    host.remove();
  });
});

/** matchMedia answering prefers-reduced-motion with `state.on`; `fire()` tells its listeners of a change. */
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

const ds = (w: ReturnType<typeof mountSB>) => w.findAll('path').map((p) => p.attributes('d'));

describe('ShapeBlend (Vue) under reduced motion', () => {
  test("default 'user' with prefers-reduced-motion: the end frame at once, cross-faded from the start within FADE_MS; end emitted", async () => {
    stubReducedMotion(true);
    const c = clock();
    const w = mountSB({ data: doc, duration: 700, scheduler: c.sch });
    await nextTick();
    expect(ds(w)).toEqual([pathAt(doc, 0), pathAt(doc, 1)]);
    const [ghost, main] = w.findAll('path').map((p) => p.element as SVGPathElement);
    expect(ghost.getAttribute('aria-hidden')).toBe('true');
    expect(w.emitted('end')).toHaveLength(1);
    c.advance(FADE_MS / 2);
    expect(Number(main.style.opacity)).toBeCloseTo(0.5, 9);
    expect(Number(ghost.style.opacity)).toBeCloseTo(0.5, 9);
    expect(ds(w)).toEqual([pathAt(doc, 0), pathAt(doc, 1)]);
    c.advance(FADE_MS / 2);
    expect(ds(w)).toEqual([pathAt(doc, 1)]);
    expect(main.style.opacity).toBe('');
    expect(c.pending.size).toBe(0);
    // A re-render (new paint) leaves the one path in place.
    await w.setProps({ fill: '#345' });
    expect(ds(w)).toEqual([pathAt(doc, 1)]);
  });

  test("reduced-motion 'never' (or false) animates; 'always' reduces without a media query; looping forever stands still", async () => {
    const c = clock();
    const a = mountSB({ data: doc, duration: 1000, easing: 'linear', reducedMotion: 'always', scheduler: c.sch });
    await nextTick();
    expect(ds(a)).toEqual([pathAt(doc, 0), pathAt(doc, 1)]);
    stubReducedMotion(true);
    for (const reducedMotion of ['never', false]) {
      const c2 = clock();
      const b = mountSB({ data: doc, duration: 1000, easing: 'linear', reducedMotion, scheduler: c2.sch });
      await nextTick();
      c2.advance(250);
      expect(ds(b), String(reducedMotion)).toEqual([pathAt(doc, 0.25)]);
    }
    const c3 = clock();
    const f = mountSB({ data: doc, duration: 300, loop: true, alternate: true, scheduler: c3.sch });
    await nextTick();
    c3.advance(1000, 4);
    expect(ds(f)).toEqual([pathAt(doc, 0)]);
    expect(c3.pending.size).toBe(0);
  });

  test('playing turning true fades; reverse + play fades back; turning reduced motion on mid-run stops on the end', async () => {
    const mm = stubReducedMotion(true);
    const c = clock();
    const w = mountSB({ data: doc, duration: 300, playing: false, scheduler: c.sch });
    await nextTick();
    expect(ds(w)).toEqual([pathAt(doc, 0)]);
    await w.setProps({ playing: true });
    expect(ds(w)).toEqual([pathAt(doc, 0), pathAt(doc, 1)]);
    c.advance(FADE_MS);
    const player = (w.vm as unknown as { player: Player }).player;
    player.reverse();
    player.play();
    expect(ds(w)).toEqual([pathAt(doc, 1), pathAt(doc, 0)]);
    c.advance(FADE_MS);
    expect(ds(w)).toEqual([pathAt(doc, 0)]);

    mm.state.on = false;
    const c2 = clock();
    const r = mountSB({ data: doc, duration: 1000, easing: 'linear', scheduler: c2.sch });
    await nextTick();
    c2.advance(400);
    expect(ds(r)).toEqual([pathAt(doc, 0.4)]);
    mm.state.on = true;
    mm.fire();
    expect(ds(r)).toEqual([pathAt(doc, 1)]);
    expect(r.emitted('end')).toHaveLength(1);
    r.unmount();
    w.unmount();
    expect(mm.state.listeners.size).toBe(0);
  });
});

describe('ShapeBlend (Vue) accessibility', () => {
  test('unlabelled it is decorative: aria-hidden="true", focusable="false" on the <svg>', async () => {
    const w = mountSB({ data: doc, progress: 0.5 });
    await nextTick();
    expect(w.attributes('aria-hidden')).toBe('true');
    expect(w.attributes('focusable')).toBe('false');
    expect(w.attributes('role')).toBeUndefined();
  });

  test('aria-label, aria-labelledby or title label it (role="img"); a role given or aria-hidden given wins', async () => {
    for (const attrs of [{ 'aria-label': 'B into D' }, { 'aria-labelledby': 'cap' }]) {
      const w = mountSB({ data: doc, progress: 0.5 }, attrs);
      await nextTick();
      expect(w.attributes('role'), JSON.stringify(attrs)).toBe('img');
      expect(w.attributes('aria-hidden')).toBeUndefined();
      expect(w.attributes('focusable')).toBeUndefined();
    }
    const t = mountSB({ data: doc, progress: 0.5, title: 'B into D' });
    await nextTick();
    expect(t.attributes('role')).toBe('img');
    expect(t.find('title').text()).toBe('B into D');
    expect(t.attributes('title')).toBeUndefined();
    const r = mountSB({ data: doc, progress: 0.5 }, { role: 'presentation' });
    await nextTick();
    expect([r.attributes('role'), r.attributes('aria-hidden')]).toEqual(['presentation', undefined]);
    const b = mountSB({ data: doc, progress: 0.5 }, { role: 'button', 'aria-label': 'morph' });
    await nextTick();
    expect(b.attributes('role')).toBe('button');
    const h2 = mountSB({ data: doc, progress: 0.5 }, { 'aria-hidden': 'false' });
    await nextTick();
    expect(h2.attributes('aria-hidden')).toBe('false');
  });

  test('a canvas: aria-hidden when unlabelled; a title is its title attribute and makes it role="img"', async () => {
    const m = mockCanvas(HTMLCanvasElement.prototype);
    try {
      const a = mountSB({ data: doc, renderer: 'canvas', progress: 0.5, width: 40 });
      await nextTick();
      expect([a.attributes('aria-hidden'), a.attributes('focusable')]).toEqual(['true', undefined]);
      const b = mountSB({ data: doc, renderer: 'canvas', progress: 0.5, width: 40, title: 'B into D' });
      await nextTick();
      expect([b.attributes('title'), b.attributes('role'), b.attributes('aria-hidden')]).toEqual(['B into D', 'img', undefined]);
    } finally {
      m.restore();
    }
  });
});
