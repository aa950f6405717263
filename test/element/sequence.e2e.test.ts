// Sequences in <shape-blend> in headless Chromium: the element bundled with code splitting (as an
// app's bundler does) and served by node:http. A page showing only a document never fetches the
// sequence chunk; a page with a sequence (by src, with step-durations) fetches it, shows
// sequencePathAt(seq, progress, { durations }) computed here in Node, plays the whole sequence in
// real time to its last step's end and back to step 0's start, and logs no error.
import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import { resolve } from 'node:path';
import { build } from 'esbuild';
import { chromium, type Browser, type Page } from 'playwright-core';
import { afterAll, beforeAll, expect, test } from 'vitest';
import type { BlendSequenceV1 } from '../../src/format/types.js';
import { pathAt } from '../../src/player/index.js';
import { sequencePathAt } from '../../src/player/sequence.js';
import { load } from '../helpers/player-doubles.js';
import { CHROMIUM, CHROMIUM_ARGS, describeBrowser, requireChromium } from '../helpers/browser.js';
import { iconLoop } from '../react/sequence-fixtures.js';

const root = resolve(import.meta.dirname, '../..');
const doc = load('glyph-B-to-D.json');

const page = (body: string) => `<!doctype html><html><head><meta charset="utf-8"><title>sequence</title></head><body>
${body}
<script type="module">
  window.__errors = [];
  for (const el of document.querySelectorAll('shape-blend')) el.addEventListener('error', (e) => window.__errors.push(e.message));
  const { defineShapeBlend } = await import('/element/index.js');
  defineShapeBlend();
</script></body></html>`;

describeBrowser('<shape-blend> sequences in headless Chromium', () => {
  let server: Server;
  let browser: Browser;
  let base = '';
  let seq: BlendSequenceV1;
  const files = new Map<string, string>();
  const requested: string[] = [];
  let errors: string[] = [];

  beforeAll(async () => {
    requireChromium('the <shape-blend> sequence browser tests');
    seq = iconLoop();
    const out = await build({ entryPoints: { 'element/index': resolve(root, 'src/element/index.ts') }, bundle: true, splitting: true, outdir: '/out', format: 'esm', target: 'es2022', minify: true, write: false, logLevel: 'error' });
    for (const f of out.outputFiles) files.set('/' + f.path.replace(/^\/out\//, ''), f.text);
    files.set('/doc.html', page('<shape-blend id="doc" src="/doc.json" progress="0.5"></shape-blend>'));
    files.set('/seq.html', page(`<shape-blend id="at" src="/seq.json" step-durations="300,600,300" progress="0.3"></shape-blend>
<shape-blend id="play" src="/seq.json" step-durations="100,200,100" easing="linear" paused></shape-blend>`));
    files.set('/doc.json', JSON.stringify(doc));
    files.set('/seq.json', JSON.stringify(seq));
    server = createServer((req, res) => {
      const path = new URL(req.url ?? '/', 'http://x').pathname;
      requested.push(path);
      const body = files.get(path);
      if (body === undefined) return void res.writeHead(path === '/favicon.ico' ? 204 : 404).end();
      const type = path.endsWith('.html') ? 'text/html' : path.endsWith('.json') ? 'application/json' : 'text/javascript';
      res.writeHead(200, { 'content-type': type }).end(body);
    });
    await new Promise<void>((ok) => server.listen(0, '127.0.0.1', ok));
    base = `http://127.0.0.1:${(server.address() as AddressInfo).port}`;
    browser = await chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_ARGS, headless: true });
  });

  afterAll(async () => {
    await browser?.close();
    await new Promise((ok) => (server ? server.close(ok) : ok(undefined)));
  });

  async function open(path: string): Promise<Page> {
    const p = await browser.newPage();
    errors = [];
    requested.length = 0;
    p.on('console', (m) => m.type() === 'error' && errors.push(`console: ${m.text()}`));
    p.on('pageerror', (e) => errors.push(`page: ${e.message}`));
    await p.goto(base + path);
    return p;
  }
  const dOf = (p: Page, sel: string) => p.locator(sel).evaluate((el) => [...el.shadowRoot!.querySelectorAll('path')].at(-1)?.getAttribute('d') ?? null);
  const chunk = () => [...files.keys()].find((k) => k.includes('attach-sequence'))!;

  test('the sequence code is a chunk of its own, not fetched for a page of documents', async () => {
    expect(chunk()).toMatch(/^\/attach-sequence-[\w-]+\.js$/);
    const p = await open('/doc.html');
    await p.waitForFunction(() => (document.querySelector('#doc') as HTMLElement & { player: unknown })?.player);
    expect(await dOf(p, '#doc')).toBe(pathAt(doc, 0.5));
    expect(requested).not.toContain(chunk());
    expect(errors).toEqual([]);
    await p.close();
  });

  test('a sequence by src: the chunk is fetched, progress and step-durations place the frame, a run plays A → B → C and back', async () => {
    const p = await open('/seq.html');
    await p.waitForFunction(() => ['#at', '#play'].every((s) => (document.querySelector(s) as HTMLElement & { player: unknown })?.player));
    expect(requested).toContain(chunk());
    expect(await dOf(p, '#at')).toBe(sequencePathAt(seq, 0.3, { durations: [300, 600, 300] }));
    // Real time: 400 ms to the end, then reversed back to the start.
    await p.evaluate(() => new Promise<void>((ok) => {
      const el = document.querySelector('#play') as HTMLElement & { play(): void };
      el.addEventListener('shapeblend-end', () => ok(), { once: true });
      el.play();
    }));
    expect(await dOf(p, '#play')).toBe(pathAt(seq.steps[2], 1));
    await p.evaluate(() => new Promise<void>((ok) => {
      const el = document.querySelector('#play') as HTMLElement & { play(): void; reverse(): void };
      el.addEventListener('shapeblend-end', () => ok(), { once: true });
      el.reverse();
      el.play();
    }));
    expect(await dOf(p, '#play')).toBe(pathAt(seq.steps[0], 0));
    expect(await p.evaluate(() => (window as unknown as { __errors: string[] }).__errors)).toEqual([]);
    expect(errors).toEqual([]);
    await p.close();
  });
});
