// <shape-blend> in headless Chromium: the element module bundled with esbuild and served by
// node:http with the golden documents. Two pages: the README snippet (examples/snippets/element.html,
// verbatim, with an import map for 'shapeblend/element') and a test page. Paths must equal pathAt
// computed here in Node, canvases must not be blank, src failures must be error events, reduced
// motion (emulated with page.emulateMedia) must show no in-between shape, and nothing may log an error.
import { readFileSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import { join, resolve } from 'node:path';
import { build } from 'esbuild';
import { chromium, type Browser, type Page } from 'playwright-core';
import { afterAll, beforeAll, expect, test } from 'vitest';
import type { BlendDocumentV1 } from '../../src/format/types.js';
import { easings, pathAt } from '../../src/player/index.js';
import { CHROMIUM, CHROMIUM_ARGS, describeBrowser, requireChromium } from '../helpers/browser.js';

const root = resolve(import.meta.dirname, '../..');
const fixtures = resolve(root, 'test/fixtures/format/v1');
const SNIPPET = readFileSync(resolve(root, 'examples/snippets/element.html'), 'utf8');
const docs = Object.fromEntries(['glyph-B-to-D', 'glyph-o', 'icon-lock', 'square-to-circle', 'stroke-x-to-check'].map((n) => [n, JSON.parse(readFileSync(join(fixtures, `${n}.json`), 'utf8')) as BlendDocumentV1]));

/** The test page: elements by src and by data, a 404 and a broken src, a canvas, reduced-motion cases. */
const TEST_PAGE = `<!doctype html><html><head><meta charset="utf-8"><title>shape-blend</title></head><body>
<script>
  // Every path data an SVG path is given, kept per shape-blend (by id) once the path is in its shadow root.
  window.__events = [];
  window.__d = new Set();
  const set = Element.prototype.setAttribute;
  Element.prototype.setAttribute = function (n, v) {
    if (n === 'd') window.__d.add(v);
    return set.call(this, n, v);
  };
</script>
<shape-blend id="by-src" src="/glyph-o.json" progress="0.3"></shape-blend>
<shape-blend id="by-data" easing="linear" paused aria-label="B into D"></shape-blend>
<shape-blend id="missing" src="/nope.json"></shape-blend>
<shape-blend id="broken" src="/broken.json"></shape-blend>
<shape-blend id="canvas" src="/glyph-B-to-D.json" renderer="canvas" width="160" progress="0.5" title="B into D"></shape-blend>
<shape-blend id="toggle" src="/glyph-B-to-D.json" duration="800" paused></shape-blend>
<shape-blend id="forever" src="/square-to-circle.json" duration="400" loop alternate></shape-blend>
<script type="module">
  import { defineShapeBlend } from '/element.js';
  for (const el of document.querySelectorAll('shape-blend')) {
    for (const type of ['error', 'shapeblend-load', 'shapeblend-end']) {
      el.addEventListener(type, (e) => window.__events.push({ id: el.id, type, name: e.error?.name, code: e.error?.code, status: e.error?.status, path: e.error?.path, message: e.message }));
    }
  }
  defineShapeBlend();
  document.querySelector('#by-data').data = await (await fetch('/glyph-B-to-D.json')).json();
  window.__ready = true;
</script>
</body></html>`;

/** The snippet as the README shows it, in a page whose import map points 'shapeblend/element' at the bundle. */
const SNIPPET_PAGE = `<!doctype html><html><head><meta charset="utf-8"><title>snippet</title>
<script type="importmap">{ "imports": { "shapeblend/element": "/element.js" } }</script></head><body>
${SNIPPET}
</body></html>`;

describeBrowser('<shape-blend> in headless Chromium', () => {
  let server: Server;
  let browser: Browser;
  let base = '';
  let bundleBytes = 0;
  /** Console errors, page errors and failed requests of the page open now. */
  let errors: string[] = [];

  beforeAll(async () => {
    requireChromium('the <shape-blend> browser tests');
    const out = await build({ entryPoints: [resolve(root, 'src/element/index.ts')], bundle: true, format: 'esm', target: 'es2022', minify: true, write: false, logLevel: 'error' });
    const bundle = out.outputFiles[0].text;
    bundleBytes = out.outputFiles[0].contents.length;
    server = createServer((req, res) => {
      const path = new URL(req.url ?? '/', 'http://x').pathname;
      const send = (type: string, body: string) => res.writeHead(200, { 'content-type': type }).end(body);
      if (path === '/' || path === '/snippet.html') return send('text/html', SNIPPET_PAGE);
      if (path === '/test.html') return send('text/html', TEST_PAGE);
      if (path === '/element.js') return send('text/javascript', bundle);
      if (path === '/favicon.ico') return void res.writeHead(204).end();
      if (path === '/broken.json') return send('application/json', '{"format": "shapeblend", ');
      const name = path.slice(1).replace(/\.json$/, '');
      if (docs[name]) return send('application/json', JSON.stringify(docs[name]));
      res.writeHead(404, { 'content-type': 'text/plain' }).end('not found');
    });
    await new Promise<void>((ok) => server.listen(0, '127.0.0.1', ok));
    base = `http://127.0.0.1:${(server.address() as AddressInfo).port}`;
    browser = await chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_ARGS, headless: true });
  });

  afterAll(async () => {
    await browser?.close();
    await new Promise((ok) => (server ? server.close(ok) : ok(undefined)));
    console.log(`element bundle: ${bundleBytes} bytes minified`);
  });

  /** A new page (reduced motion or not) at `path`, its console errors, page errors and failed requests kept in `errors`. */
  async function open(path: string, reducedMotion: 'reduce' | 'no-preference'): Promise<Page> {
    const page = await browser.newPage();
    errors = [];
    await page.emulateMedia({ reducedMotion });
    page.on('console', (m) => {
      // The 404 of #missing is the one expected failure (Chromium logs every failed resource).
      if (m.type() === 'error' && !(m.text().includes('404') && m.location().url.endsWith('/nope.json'))) errors.push(`${path} console: ${m.text()}`);
    });
    page.on('pageerror', (e) => errors.push(`${path} page: ${e.message}`));
    page.on('requestfailed', (r) => errors.push(`${path} request failed: ${r.url()}`));
    await page.goto(base + path);
    return page;
  }

  /** The d of every path in the shadow root of `sel`. */
  const dsOf = (page: Page, sel: string) => page.locator(sel).evaluate((el) => [...el.shadowRoot!.querySelectorAll('path')].map((p) => p.getAttribute('d')));
  /** Waits until every <shape-blend> on the page shows something. */
  const allShown = (page: Page) => page.waitForFunction(() => [...document.querySelectorAll('shape-blend')].every((e) => e.shadowRoot?.querySelector('path, canvas') || (e as HTMLElement).id === 'missing' || (e as HTMLElement).id === 'broken'));
  /** Share of the canvas's pixels with any paint. */
  const inked = (page: Page, sel: string) =>
    page.locator(sel).evaluate((el) => {
      const c = el.shadowRoot!.querySelector('canvas')!;
      const px = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
      let n = 0;
      for (let i = 3; i < px.length; i += 4) if (px[i] > 0) n++;
      return n / (px.length / 4);
    });
  /** Resolves after `n` animation frames in the page. */
  const frames = (page: Page, n: number) => page.evaluate((k) => new Promise<void>((ok) => { const step = (i: number) => (i ? requestAnimationFrame(() => step(i - 1)) : ok()); step(k); }), n);

  test('the README snippet: src and .data elements draw pathAt at a seeked progress, the canvas is not blank, the toggle runs both ways', async () => {
    const page = await open('/snippet.html', 'no-preference');
    await page.waitForFunction(() => [...document.querySelectorAll('shape-blend')].every((e) => (e as HTMLElement & { player: unknown }).player));
    const [loop, lock, canvas] = ['shape-blend:nth-of-type(1)', '#lock', 'shape-blend:nth-of-type(3)'];
    for (const [sel, doc] of [[loop, docs['square-to-circle']], [lock, docs['icon-lock']]] as const) {
      for (const p of [0.2, 0.5, 0.85]) {
        await page.locator(sel).evaluate((el, q) => {
          const e = el as HTMLElement & { pause(): void; seek(p: number): void };
          e.pause();
          e.seek(q);
        }, p);
        expect(await dsOf(page, sel), `${sel} at ${p}`).toEqual([pathAt(doc, easings.easeInOut(p))]);
      }
    }
    expect(await inked(page, canvas)).toBeGreaterThan(0.01);
    // The toggle: the first click runs forwards to the open lock, the second back.
    await page.locator(lock).evaluate((el) => (el as HTMLElement & { seek(p: number): void }).seek(0));
    for (const end of [1, 0]) {
      const ended = page.locator(lock).evaluate((el) => new Promise<void>((ok) => el.addEventListener('shapeblend-end', () => ok(), { once: true })));
      await page.locator(lock).click();
      await ended;
      expect(await dsOf(page, lock), `after a click, at ${end}`).toEqual([pathAt(docs['icon-lock'], end)]);
    }
    // Only the labelled lock is in the accessibility tree, as an image.
    const tree = await page.locator('body').ariaSnapshot();
    expect(tree).toContain('img "Lock"');
    expect(tree.match(/img/g)).toHaveLength(1);
    expect(errors).toEqual([]);
    await page.close();
  });

  test('the test page: src and data at a progress equal pathAt; 404 and broken JSON are error events; the canvas is not blank; labels reach the accessibility tree', async () => {
    const page = await open('/test.html', 'no-preference');
    await page.waitForFunction(() => (window as { __ready?: boolean }).__ready === true);
    await allShown(page);
    await page.waitForFunction(() => (window as unknown as { __events: Array<{ type: string }> }).__events.filter((e) => e.type === 'error').length >= 2);
    expect(await dsOf(page, '#by-src')).toEqual([pathAt(docs['glyph-o'], 0.3)]);
    for (const p of [0, 0.37, 1]) {
      await page.locator('#by-data').evaluate((el, q) => (el as HTMLElement & { seek(p: number): void }).seek(q), p);
      expect(await dsOf(page, '#by-data'), `data at ${p}`).toEqual([pathAt(docs['glyph-B-to-D'], p)]);
    }
    const events = await page.evaluate(() => (window as unknown as { __events: Array<Record<string, unknown>> }).__events);
    const errorsOf = (id: string) => events.filter((e) => e.id === id && e.type === 'error');
    expect(errorsOf('missing')).toEqual([{ id: 'missing', type: 'error', name: 'ShapeBlendElementError', code: 'fetch-failed', status: 404, message: '<shape-blend> src "/nope.json": HTTP 404 Not Found' }]);
    expect(errorsOf('broken')).toEqual([{ id: 'broken', type: 'error', name: 'FormatError', code: 'not-json', path: '$', message: '<shape-blend> src "/broken.json": $: not-json' }]);
    expect(events.filter((e) => e.type === 'error')).toHaveLength(2);
    expect(events.filter((e) => e.type === 'shapeblend-load').map((e) => e.id).sort()).toEqual(['by-data', 'by-src', 'canvas', 'forever', 'toggle']);
    expect(await inked(page, '#canvas')).toBeGreaterThan(0.02);
    expect(await page.locator('#canvas').evaluate((el) => el.shadowRoot!.querySelector('canvas')!.width)).toBe(160);
    // Decorative elements are absent from the tree; the labelled ones are images with their names.
    const tree = await page.locator('body').ariaSnapshot();
    expect(tree).toContain('img "B into D"');
    expect(tree.match(/img/g)).toHaveLength(2);
    // Playing elements move without reduced motion.
    const before = await dsOf(page, '#forever');
    await frames(page, 5);
    await page.waitForFunction((d) => document.querySelector('#forever')!.shadowRoot!.querySelector('path')!.getAttribute('d') !== d, before[0]);
    expect(errors).toEqual([]);
    await page.close();
  });

  test('reduced motion emulated: a run cross-fades between its two ends with no in-between shape; a morph looping forever stands still; reduced-motion="never" still moves', async () => {
    const page = await open('/test.html', 'reduce');
    await page.waitForFunction(() => (window as { __ready?: boolean }).__ready === true);
    await allShown(page);
    expect(await page.evaluate(() => matchMedia('(prefers-reduced-motion: reduce)').matches)).toBe(true);
    const doc = docs['glyph-B-to-D'];
    // Watch the toggle's shadow root, then play it.
    await page.locator('#toggle').evaluate((el) => {
      const w = window as unknown as { __fade: { added: string[]; removed: number; opacity: string[]; d: Set<string> } };
      w.__fade = { added: [], removed: 0, opacity: [], d: new Set() };
      new MutationObserver((records) => {
        for (const r of records) {
          for (const n of r.addedNodes) if (n instanceof SVGPathElement) w.__fade.added.push(`${n.getAttribute('aria-hidden')} ${n.getAttribute('d')}`);
          w.__fade.removed += r.removedNodes.length;
          if (r.type === 'attributes' && r.target instanceof SVGPathElement) {
            if (r.attributeName === 'd') w.__fade.d.add(r.target.getAttribute('d')!);
            if (r.attributeName === 'style' && !r.target.hasAttribute('aria-hidden')) w.__fade.opacity.push(r.target.style.opacity);
          }
        }
      }).observe(el.shadowRoot!, { subtree: true, childList: true, attributes: true, attributeFilter: ['d', 'style'] });
      (el as HTMLElement & { play(): void }).play();
    });
    // The fade ends with the one path showing the end frame at full opacity.
    await page.waitForFunction(() => {
      const ps = document.querySelector('#toggle')!.shadowRoot!.querySelectorAll('path');
      return ps.length === 1 && ps[0].style.opacity === '';
    });
    const fade = await page.evaluate(() => {
      const f = (window as unknown as { __fade: { added: string[]; removed: number; opacity: string[]; d: Set<string> } }).__fade;
      return { ...f, d: [...f.d] };
    });
    expect(await dsOf(page, '#toggle')).toEqual([pathAt(doc, 1)]);
    expect(fade.added).toEqual([`true ${pathAt(doc, 0)}`]);
    expect(fade.removed).toBe(1);
    expect(fade.d).toEqual([pathAt(doc, 1)]);
    expect(fade.opacity[0]).toBe('0');
    expect(fade.opacity.at(-1)).toBe('');
    expect(fade.opacity.slice(0, -1).every((o) => Number(o) >= 0 && Number(o) < 1)).toBe(true);
    // The events of the run: one end.
    const ends = await page.evaluate(() => (window as unknown as { __events: Array<{ id: string; type: string }> }).__events.filter((e) => e.type === 'shapeblend-end').map((e) => e.id));
    expect(ends).toEqual(['toggle']);
    // The forever loop shows its first frame and no other.
    await frames(page, 10);
    expect(await dsOf(page, '#forever')).toEqual([pathAt(docs['square-to-circle'], 0)]);
    // Every path data ever set on the page is one of the ends shown (nothing half-way).
    const all = await page.evaluate(() => [...(window as unknown as { __d: Set<string> }).__d]);
    // (#by-src shows 0.3; its player draws frame 0 first, in the same task, then seeks.)
    expect(all.sort()).toEqual([pathAt(doc, 0), pathAt(doc, 1), pathAt(docs['glyph-o'], 0), pathAt(docs['glyph-o'], 0.3), pathAt(docs['square-to-circle'], 0)].sort());
    // reduced-motion="never" moves all the same.
    await page.evaluate(() => {
      const el = document.createElement('shape-blend');
      el.id = 'never';
      for (const [k, v] of Object.entries({ src: '/glyph-o.json', duration: '400', loop: '', alternate: '', 'reduced-motion': 'never' })) el.setAttribute(k, v);
      document.body.append(el);
    });
    await page.waitForFunction(() => document.querySelector('#never')!.shadowRoot?.querySelector('path'));
    const never0 = (await dsOf(page, '#never'))[0];
    await page.waitForFunction((d) => document.querySelector('#never')!.shadowRoot!.querySelector('path')!.getAttribute('d') !== d, never0);
    expect(errors).toEqual([]);
    await page.close();
  });
});
