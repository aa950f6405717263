// @vitest-environment happy-dom
// <shape-blend> under happy-dom with a manual clock: registration, data and src, attributes and
// their properties, playback methods and events, typed errors as events, reduced motion, the
// canvas renderer, the on-demand intrinsic path. Chromium checks the rest (shape-blend.e2e.test.ts).
import { afterEach, beforeAll, describe, expect, test, vi } from 'vitest';
import { FADE_MS, viewBoxOf } from '../../src/player/attach-blend.js';
import { easings, FormatError, pathAt } from '../../src/player/index.js';
import { intrinsic } from '../../src/player/intrinsic.js';
import { defineShapeBlend, ShapeBlendElement, ShapeBlendElementError } from '../../src/element/index.js';
import { clock, load, mockCanvas } from '../helpers/player-doubles.js';

const doc = load('glyph-B-to-D.json');
const other = load('glyph-o.json');
const wave = load('open-wave.json');
const xCheck = load('stroke-x-to-check.json');

beforeAll(() => {
  defineShapeBlend();
});

afterEach(() => {
  document.body.replaceChildren();
  vi.unstubAllGlobals();
  vi.restoreAllMocks();
});

/** A <shape-blend> with these attributes, its clock, and its data (set before it is attached). */
function make(attrs: Record<string, string>, data?: unknown, sch = clock()) {
  const el = document.createElement('shape-blend');
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, v);
  el.scheduler = sch.sch;
  if (data !== undefined) el.data = data as typeof doc;
  document.body.append(el);
  return { el, c: sch };
}
const paths = (el: Element) => [...el.shadowRoot!.querySelectorAll('path')];
const dOf = (el: Element) => paths(el).map((p) => p.getAttribute('d'));
/** Resolves after queued microtasks and one macrotask (fetches, error events, dynamic imports). */
const settle = () => new Promise((ok) => setTimeout(ok, 0));
/** The next `type` event of `el`. */
const next = <E extends Event>(el: EventTarget, type: string) => new Promise<E>((ok) => el.addEventListener(type, (e) => ok(e as E), { once: true }));

function stubFetch(routes: Record<string, () => Response | Promise<Response>>) {
  const f = vi.fn(async (input: RequestInfo | URL) => {
    const url = new URL(String(input));
    const route = routes[url.pathname];
    if (!route) return new Response('missing', { status: 404, statusText: 'Not Found' });
    return route();
  });
  vi.stubGlobal('fetch', f);
  return f;
}

describe('registration', () => {
  test("defineShapeBlend registers <shape-blend> once; another name gets a subclass; an invalid name throws the registry's error", () => {
    expect(customElements.get('shape-blend')).toBe(ShapeBlendElement);
    expect(defineShapeBlend()).toBe(ShapeBlendElement);
    const other = defineShapeBlend('my-morph')!;
    expect(other).not.toBe(ShapeBlendElement);
    expect(document.createElement('my-morph')).toBeInstanceOf(ShapeBlendElement);
    expect(defineShapeBlend('my-morph')).toBe(other);
    expect(() => defineShapeBlend('nodash')).toThrow();
  });

  test('properties set before the element is defined are taken over when it upgrades', () => {
    const el = document.createElement('late-blend') as ShapeBlendElement;
    el.setAttribute('progress', '0.6');
    (el as unknown as { data: unknown }).data = doc;
    document.body.append(el);
    expect(el.shadowRoot).toBeNull();
    defineShapeBlend('late-blend');
    expect(dOf(el)).toEqual([pathAt(doc, 0.6)]);
  });
});

describe('<shape-blend> with data', () => {
  test('progress shows pathAt(doc, p) in an <svg> with the documents\' view box, sized by width/height', () => {
    const { el } = make({ progress: '0.37', width: '120' }, doc);
    expect(dOf(el)).toEqual([pathAt(doc, 0.37)]);
    const svg = el.shadowRoot!.querySelector('svg')!;
    const vb = viewBoxOf(doc);
    expect(svg.getAttribute('viewBox')).toBe(vb.join(' '));
    expect(Number(svg.getAttribute('width'))).toBe(120);
    expect(Number(svg.getAttribute('height'))).toBeCloseTo((120 * vb[3]) / vb[2], 9);
    expect(paths(el)[0].getAttribute('fill-rule')).toBe(doc.fillRule);
    expect(paths(el)[0].getAttribute('fill')).toBe('currentColor');
    expect(el.viewBox).toBe(vb.join(' '));
    // Later progress seeks (linear); out of range is clamped.
    for (const p of [0.9, 0, 4]) {
      el.progress = p;
      expect(dOf(el)).toEqual([pathAt(doc, Math.min(p, 1))]);
    }
    expect(el.getAttribute('progress')).toBe('4');
  });

  test('without progress it plays by the clock with duration and easing; shapeblend-end once; paused, play, pause, seek, reverse', () => {
    const { el, c } = make({ duration: '400', easing: 'easeOut' }, doc);
    const end = vi.fn();
    el.addEventListener('shapeblend-end', end);
    expect(dOf(el)).toEqual([pathAt(doc, 0)]);
    c.advance(100);
    expect(dOf(el)).toEqual([pathAt(doc, easings.easeOut(0.25))]);
    el.setAttribute('paused', '');
    expect(el.playing).toBe(false);
    c.advance(100);
    expect(dOf(el)).toEqual([pathAt(doc, easings.easeOut(0.25))]);
    el.paused = false;
    c.advance(100);
    expect(dOf(el)).toEqual([pathAt(doc, easings.easeOut(0.5))]);
    el.pause();
    el.seek(0.9);
    expect(dOf(el)).toEqual([pathAt(doc, easings.easeOut(0.9))]);
    el.reverse();
    el.play();
    c.advance(200);
    expect(dOf(el)).toEqual([pathAt(doc, easings.easeOut(0.4))]);
    el.duration = 100;
    c.advance(40);
    expect(dOf(el)).toEqual([pathAt(doc, 0)]);
    expect(end).toHaveBeenCalledTimes(1);
    expect(el.playing).toBe(false);
  });

  test('loop, alternate and several documents as one timeline', () => {
    const { el, c } = make({ duration: '200', easing: 'linear', loop: '', alternate: '' }, [doc, other]);
    c.advance(250);
    expect(dOf(el)).toEqual([pathAt(other, 0.5)]);
    c.advance(100);
    expect(dOf(el)).toEqual([pathAt(doc, 0.5)]);
    expect(el.loop).toBe(true);
    el.loop = 3;
    expect(el.getAttribute('loop')).toBe('3');
  });

  test('properties mirror attributes', () => {
    const { el } = make({}, doc);
    el.duration = 500;
    el.easing = 'linear';
    el.alternate = true;
    el.renderer = 'svg';
    el.path = 'linear';
    el.reducedMotion = false;
    el.width = 40;
    el.fill = '#123';
    el.strokeWidth = 2;
    el.viewBox = '0 0 10 10';
    expect(['duration', 'easing', 'alternate', 'renderer', 'path', 'reduced-motion', 'width', 'fill', 'stroke-width', 'view-box'].map((a) => el.getAttribute(a))).toEqual(['500', 'linear', '', 'svg', 'linear', 'never', '40', '#123', '2', '0 0 10 10']);
    expect([el.duration, el.easing, el.alternate, el.path, el.reducedMotion, el.width, el.fill, el.strokeWidth, el.viewBox]).toEqual([500, 'linear', true, 'linear', 'never', 40, '#123', 2, '0 0 10 10']);
    expect(el.shadowRoot!.querySelector('svg')!.getAttribute('viewBox')).toBe('0 0 10 10');
    expect(paths(el)[0].getAttribute('fill')).toBe('#123');
    const f = (x: number) => x * x;
    el.easing = f;
    expect(el.easing).toBe(f);
    expect(el.hasAttribute('easing')).toBe(false);
    el.duration = null;
    expect(el.hasAttribute('duration')).toBe(false);
  });

  test('seek and pause before a document is shown are kept for it', () => {
    const el = document.createElement('shape-blend');
    el.scheduler = clock().sch;
    document.body.append(el);
    expect(el.player).toBeNull();
    el.pause();
    el.seek(0.3);
    el.data = doc;
    expect(el.playing).toBe(false);
    expect(dOf(el)).toEqual([pathAt(doc, easings.easeInOut(0.3))]);
  });

  test('a stroke document is stroked with its width, caps and joins', () => {
    const { el } = make({ progress: '0.5' }, xCheck);
    const p = paths(el)[0];
    expect([p.getAttribute('fill'), p.getAttribute('stroke'), p.getAttribute('stroke-linecap'), p.getAttribute('stroke-linejoin')]).toEqual(['none', 'currentColor', xCheck.stroke!.cap, xCheck.stroke!.join]);
    expect(Number(p.getAttribute('stroke-width'))).toBeCloseTo((xCheck.stroke!.width[0] + xCheck.stroke!.width[1]) / 2, 9);
  });

  test('a JSON string is decoded; null clears; removing and re-adding the element stops and restarts the player', () => {
    const { el, c } = make({}, JSON.stringify(doc));
    expect(dOf(el)).toEqual([pathAt(doc, 0)]);
    el.remove();
    expect(c.pending.size).toBe(0);
    document.body.append(el);
    expect(c.pending.size).toBe(1);
    el.data = null;
    expect(dOf(el)).toEqual([]);
    expect(c.pending.size).toBe(0);
  });

  test('a document that needs the intrinsic path loads it on demand; the intrinsic property or path="linear" skip that', async () => {
    const { el } = make({ progress: '0.4' }, wave);
    const loaded = next(el, 'shapeblend-load');
    expect(dOf(el)).toEqual([]);
    await loaded;
    expect(dOf(el)).toEqual([pathAt(wave, 0.4, { intrinsic })]);
    const b = make({ progress: '0.4', path: 'linear' }, wave).el;
    expect(dOf(b)).toEqual([pathAt(wave, 0.4, { path: 'linear' })]);
    const own = vi.fn(intrinsic);
    const e = document.createElement('shape-blend');
    e.intrinsic = own;
    e.setAttribute('progress', '0.4');
    e.data = wave;
    document.body.append(e);
    expect(dOf(e)).toEqual([pathAt(wave, 0.4, { intrinsic })]);
    expect(own).toHaveBeenCalled();
  });
});

describe('<shape-blend src>', () => {
  test('fetches the document (relative to the page), shows it and fires shapeblend-load', async () => {
    const f = stubFetch({ '/docs/b-d.json': () => new Response(JSON.stringify(doc)) });
    const { el } = make({ src: 'docs/b-d.json', progress: '0.5' });
    const e = await next<CustomEvent>(el, 'shapeblend-load');
    expect(e.detail.data).toEqual(doc);
    expect(String(f.mock.calls[0][0])).toBe(new URL('docs/b-d.json', document.baseURI).href);
    expect(dOf(el)).toEqual([pathAt(doc, 0.5)]);
    // A new src replaces it.
    stubFetch({ '/o.json': () => new Response(JSON.stringify(other)) });
    el.src = '/o.json';
    await next(el, 'shapeblend-load');
    expect(dOf(el)).toEqual([pathAt(other, 0.5)]);
  });

  test('a 404, a network failure, bad JSON and an undrawable document are error events with typed errors, never throws', async () => {
    const bad = JSON.parse(JSON.stringify(doc));
    bad.contours[1].to.knots[2] = 'x';
    stubFetch({
      '/text.json': () => new Response('{ not json'),
      '/bad.json': () => new Response(JSON.stringify(bad)),
      '/down.json': () => Promise.reject(new TypeError('Failed to fetch')),
    });
    const cases: Array<[string, (e: ErrorEvent) => void]> = [
      ['/missing.json', (e) => {
        expect(e.error).toBeInstanceOf(ShapeBlendElementError);
        expect([e.error.code, e.error.source, e.error.status]).toEqual(['fetch-failed', '/missing.json', 404]);
        expect(e.message).toBe('<shape-blend> src "/missing.json": HTTP 404 Not Found');
      }],
      ['/down.json', (e) => {
        expect([e.error.code, e.error.status]).toEqual(['fetch-failed', undefined]);
        expect(e.error.cause).toBeInstanceOf(TypeError);
        expect(e.message).toContain('Failed to fetch');
      }],
      ['/text.json', (e) => {
        expect(e.error).toBeInstanceOf(FormatError);
        expect([e.error.code, e.error.path]).toEqual(['not-json', '$']);
        expect(e.message).toBe('<shape-blend> src "/text.json": $: not-json');
      }],
      ['/bad.json', (e) => {
        expect(e.error).toBeInstanceOf(FormatError);
        expect(e.error.path).toBe('$.contours[1].to.knots[2]');
        expect(e.message).toContain('/bad.json');
      }],
    ];
    for (const [src, check] of cases) {
      const { el } = make({ src });
      const e = await next<ErrorEvent>(el, 'error');
      expect(e.bubbles).toBe(false);
      check(e);
      expect(dOf(el)).toEqual([]);
    }
  });

  test('a src superseded before its response arrives is dropped', async () => {
    let release!: () => void;
    stubFetch({
      '/slow.json': () => new Promise<Response>((ok) => (release = () => ok(new Response(JSON.stringify(other))))),
      '/fast.json': () => new Response(JSON.stringify(doc)),
    });
    const { el } = make({ src: '/slow.json', progress: '0.5' });
    el.src = '/fast.json';
    await next(el, 'shapeblend-load');
    release();
    await settle();
    expect(dOf(el)).toEqual([pathAt(doc, 0.5)]);
  });
});

describe('errors', () => {
  test('an undrawable document set as data is an error event, not an exception', async () => {
    const bad = JSON.parse(JSON.stringify(doc));
    bad.contours[0].from.points[3] = null;
    const el = document.createElement('shape-blend');
    const got = next<ErrorEvent>(el, 'error');
    expect(() => (el.data = bad)).not.toThrow();
    const e = await got;
    expect(e.error).toBeInstanceOf(FormatError);
    expect(e.error.path).toBe('$.contours[0].from.points[3]');
  });

  test('an attribute value it cannot use is an error event naming the attribute; the default applies', async () => {
    const cases: Array<[string, string, string]> = [
      ['duration', '-5', '<shape-blend> attribute duration: "-5" is not a positive number of milliseconds'],
      ['easing', 'bouncy', '<shape-blend> attribute easing: "bouncy" is not one of linear, easeIn, easeOut, easeInOut'],
      ['loop', '2.5', '<shape-blend> attribute loop: "2.5" is not empty (forever), true, false or a whole number of runs (1 or more)'],
      ['renderer', 'webgl', '<shape-blend> attribute renderer: "webgl" is not one of svg, canvas'],
      ['progress', 'half', '<shape-blend> attribute progress: "half" is not a number from 0 to 1'],
      ['reduced-motion', 'sometimes', '<shape-blend> attribute reduced-motion: "sometimes" is not one of user, always, never, true, false'],
      ['view-box', '0 0 -1 1', '<shape-blend> attribute view-box: "0 0 -1 1" is not "min-x min-y width height" with a positive width and height'],
    ];
    for (const [name, value, message] of cases) {
      const el = document.createElement('shape-blend');
      el.scheduler = clock().sch;
      const got = next<ErrorEvent>(el, 'error');
      el.setAttribute(name, value);
      el.data = doc;
      document.body.append(el);
      const e = await got;
      expect(e.error).toBeInstanceOf(ShapeBlendElementError);
      expect([e.error.code, e.error.source, e.message]).toEqual(['bad-attribute', name, message]);
      expect(dOf(el), name).toEqual([pathAt(doc, 0)]);
    }
  });
});

describe('<shape-blend> under reduced motion', () => {
  const stub = (on: boolean) => vi.stubGlobal('matchMedia', (q: string) => ({ matches: on && q.includes('prefers-reduced-motion'), addEventListener() {}, removeEventListener() {} }));

  test('a run cross-fades from its start shape to its end shape (no in-between); shapeblend-end fires', () => {
    stub(true);
    const c = clock();
    const el = document.createElement('shape-blend');
    el.scheduler = c.sch;
    el.setAttribute('duration', '600');
    const end = vi.fn();
    el.addEventListener('shapeblend-end', end);
    el.data = doc;
    document.body.append(el);
    expect(dOf(el)).toEqual([pathAt(doc, 0), pathAt(doc, 1)]);
    expect(end).toHaveBeenCalledTimes(1);
    c.advance(FADE_MS / 2);
    expect(Number(paths(el)[1].style.opacity)).toBeCloseTo(0.5, 9);
    c.advance(FADE_MS / 2);
    expect(dOf(el)).toEqual([pathAt(doc, 1)]);
    // The toggle back.
    el.reverse();
    el.play();
    expect(dOf(el)).toEqual([pathAt(doc, 1), pathAt(doc, 0)]);
  });

  test('looping forever: one still frame; reduced-motion="never" animates', () => {
    stub(true);
    const a = make({ loop: '', alternate: '', duration: '300' }, doc);
    a.c.advance(900, 3);
    expect(dOf(a.el)).toEqual([pathAt(doc, 0)]);
    const b = make({ 'reduced-motion': 'never', duration: '1000', easing: 'linear' }, doc);
    b.c.advance(300);
    expect(dOf(b.el)).toEqual([pathAt(doc, 0.3)]);
  });
});

describe('<shape-blend> accessibility and canvas', () => {
  test('the picture inside is hidden from assistive technology (aria-hidden, focusable="false")', () => {
    const { el } = make({ progress: '0.5' }, doc);
    const svg = el.shadowRoot!.querySelector('svg')!;
    expect([svg.getAttribute('aria-hidden'), svg.getAttribute('focusable')]).toEqual(['true', 'false']);
  });

  test('unlabelled it hides itself (aria-hidden="true"); a label makes it role="img"; what it set goes when it no longer applies; the page\'s own wins', () => {
    const { el } = make({ progress: '0.5' }, doc);
    const state = () => [el.getAttribute('role'), el.getAttribute('aria-hidden')];
    expect(state()).toEqual([null, 'true']);
    el.setAttribute('aria-label', 'B into D');
    expect(state()).toEqual(['img', null]);
    el.removeAttribute('aria-label');
    expect(state()).toEqual([null, 'true']);
    el.setAttribute('title', 'B into D');
    expect(state()).toEqual(['img', null]);
    el.setAttribute('role', 'button');
    expect(state()).toEqual(['button', null]);
    el.removeAttribute('title');
    expect(state()).toEqual(['button', null]);
    const l = make({ 'aria-labelledby': 'cap', role: 'figure' }, doc).el;
    expect([l.getAttribute('role'), l.getAttribute('aria-hidden')]).toEqual(['figure', null]);
    const h = make({ 'aria-hidden': 'false' }, doc).el;
    expect([h.getAttribute('role'), h.getAttribute('aria-hidden')]).toEqual([null, 'false']);
  });

  test('renderer="canvas" draws the frame with the fill rule onto a canvas sized by width/height', () => {
    const m = mockCanvas(HTMLCanvasElement.prototype);
    try {
      const { el } = make({ renderer: 'canvas', progress: '0.5', width: '100', height: '50' }, doc);
      const canvas = el.shadowRoot!.querySelector('canvas')!;
      expect(canvas.getAttribute('aria-hidden')).toBe('true');
      expect([canvas.style.width, canvas.style.height]).toEqual(['100px', '50px']);
      const { calls } = m.made.at(-1)!;
      expect(calls.filter((x) => x[0] === 'fill').at(-1)).toEqual(['fill', doc.fillRule]);
      expect(calls.filter((x) => x[0] === 'moveTo').length).toBeGreaterThanOrEqual(doc.contours.length);
      el.renderer = 'svg';
      expect(el.shadowRoot!.querySelector('canvas')).toBeNull();
      expect(dOf(el)).toEqual([pathAt(doc, 0.5)]);
    } finally {
      m.restore();
    }
  });
});
