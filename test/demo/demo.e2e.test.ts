// End-to-end test of the demo page in headless Chromium: the demo is built with Vite into a
// temporary directory, served from node:http on 127.0.0.1 (port 0, inside this process), and
// driven with playwright-core through Debian's /usr/bin/chromium (docs/design.md §10.6). Screenshots
// are written to /tmp/demo-*.png. Without Chromium the suite is skipped, unless CI is set
// (test/helpers/browser.ts).

import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { afterAll, beforeAll, expect, test } from 'vitest';
import { chromium, type BrowserContext, type Page } from 'playwright-core';
import { build } from 'vite';
import { CHROMIUM, CHROMIUM_ARGS, describeBrowser, inkFraction, recordPageProblems, requireChromium, serveFolder, type ServedFolder } from '../helpers/browser.js';

const root = resolve(import.meta.dirname, '../..');

let tmp = '';
let served: ServedFolder | undefined;
let context: BrowserContext | undefined;
let page: Page;
let base = '';
const problems: string[] = [];

const state = () => page.locator('#status').getAttribute('data-state');
const stageD = () => page.locator('#stage-path').getAttribute('d');
const workTotal = () => page.locator('#work-table').getAttribute('data-total');

async function ready(): Promise<void> {
  await page.waitForFunction(() => document.querySelector<HTMLElement>('#status')?.dataset.state === 'ready', undefined, { timeout: 15_000 });
}

async function shot(name: string, selector?: string): Promise<Buffer> {
  const path = `/tmp/demo-${name}.png`;
  const buf = selector ? await page.locator(selector).screenshot({ path }) : await page.screenshot({ path, fullPage: true });
  return buf;
}

describeBrowser('demo page (headless Chromium)', () => {
  beforeAll(async () => {
    requireChromium("the demo's end-to-end suite");
    tmp = mkdtempSync(join(tmpdir(), 'shapeblend-demo-'));
    const outDir = join(tmp, 'dist');
    await build({ root: join(root, 'demo'), configFile: false, build: { outDir, emptyOutDir: true }, logLevel: 'error' });
    served = await serveFolder(outDir);
    base = served.url;
    context = await chromium.launchPersistentContext(join(tmp, 'profile'), {
      executablePath: CHROMIUM,
      headless: true,
      viewport: { width: 1360, height: 900 },
      args: CHROMIUM_ARGS,
    });
    page = context.pages()[0] ?? (await context.newPage());
    recordPageProblems(page, problems, { requests: false });
    await page.goto(base);
    await ready();
  }, 90_000);

  afterAll(async () => {
    await context?.close();
    await served?.close();
    if (tmp) rmSync(tmp, { recursive: true, force: true });
  });

  test('the first pair is blended in the worker: a drawing, a work breakdown, an analysis', async () => {
    expect(await stageD()).toMatch(/^M[-\d.]+ [-\d.]+C/);
    expect(Number(await workTotal())).toBeGreaterThan(0);
    const cells = await page.locator('#work-table tbody tr.sum td').allTextContents();
    expect(cells).toHaveLength(5); // stretch, bend, kink, travel, total
    expect(await page.locator('#analysis li').count()).toBeGreaterThan(0);
    expect(await page.locator('#status').textContent()).toMatch(/Web Worker/);
    expect(await page.locator('#strip svg path').count()).toBe(7);
  });

  test('picking another pair in the gallery changes the drawing', async () => {
    const before = await stageD();
    await page.locator('.pair-card[data-pair="glyph-g"]').click();
    await ready();
    await page.waitForFunction((d) => document.querySelector('#stage-path')?.getAttribute('d') !== d, before);
    expect(await page.locator('#pair-title').textContent()).toContain('“g”');
    await page.locator('.pair-card[data-pair="icon-mdi/cog>bi/gear-fill"]').click();
    await ready();
    await page.waitForFunction(() => document.querySelector('#pair-title')?.textContent === 'mdi/cog → bi/gear-fill');
    const icon = await stageD();
    expect(icon).not.toBe(before);
    await page.locator('#glyph-select').selectOption('R');
    await ready();
    await page.waitForFunction(() => document.querySelector('#pair-title')?.textContent?.includes('“R”'));
    expect(await stageD()).not.toBe(icon);
  });

  test('scrubbing the time slider changes the path', async () => {
    const seek = (v: number) => page.locator('#scrub').evaluate((el, x) => {
      (el as HTMLInputElement).value = String(x);
      el.dispatchEvent(new Event('input', { bubbles: true }));
    }, v);
    await seek(0);
    const d0 = await stageD();
    await seek(500);
    const d5 = await stageD();
    await seek(1000);
    const d1 = await stageD();
    expect(d5).not.toBe(d0);
    expect(d1).not.toBe(d5);
    expect(await page.locator('#t-readout').textContent()).toBe('t = 1.00');
    await seek(500);
    await shot('blend');
  });

  test('play animates the path, pause stops it', async () => {
    const d0 = await stageD();
    await page.locator('#play').click();
    await page.waitForTimeout(300);
    const d1 = await stageD();
    expect(d1).not.toBe(d0);
    expect(await page.locator('#play').getAttribute('data-playing')).toBe('true');
    await page.locator('#play').click();
    const paused = await stageD();
    await page.waitForTimeout(150);
    expect(await stageD()).toBe(paused);
  });

  test('the intrinsic vertex path draws other in-betweens than the linear one', async () => {
    await page.locator('.pair-card[data-pair="icon-bi/heart-fill>bi/star-fill"]').click();
    await ready();
    await page.locator('#scrub').evaluate((el) => {
      (el as HTMLInputElement).value = '500';
      el.dispatchEvent(new Event('input', { bubbles: true }));
    });
    const linear = await stageD();
    await page.locator('input[name="path"][value="intrinsic"]').check();
    const intrinsic = await stageD();
    expect(intrinsic).toMatch(/^M/);
    expect(intrinsic).not.toBe(linear);
    expect(await page.locator('#export').getAttribute('download')).toMatch(/--intrinsic\.json$/);
    await page.locator('input[name="path"][value="linear"]').check();
    expect(await stageD()).toBe(linear);
  });

  test('a coefficient slider recomputes in the worker, with a computing state, to a new work total', async () => {
    await page.locator('.pair-card[data-pair="glyph-g"]').click();
    await ready();
    const before = await workTotal();
    await page.evaluate(() => {
      const w = window as unknown as { __states: string[] };
      w.__states = [];
      const s = document.querySelector<HTMLElement>('#status')!;
      new MutationObserver(() => w.__states.push(s.dataset.state ?? '')).observe(s, { attributes: true, attributeFilter: ['data-state'] });
    });
    const t0 = Date.now();
    await page.locator('#c-kink').evaluate((el) => {
      (el as HTMLInputElement).value = '12';
      el.dispatchEvent(new Event('input', { bubbles: true }));
    });
    // The page answers at once: the slider's output shows the value while the worker computes.
    expect(await page.locator('#c-kink + output').textContent()).toBe('12');
    await page.waitForFunction((b) => document.querySelector('#work-table')?.getAttribute('data-total') !== b, before, { timeout: 15_000 });
    await ready();
    const after = await workTotal();
    expect(Number(after)).toBeGreaterThan(0);
    expect(after).not.toBe(before);
    expect(await page.evaluate(() => (window as unknown as { __states: string[] }).__states)).toContain('computing');
    expect(await page.locator('#status').textContent()).toMatch(/\d+ ms/);
    expect(Date.now() - t0).toBeLessThan(15_000);
    await page.locator('#reset').click();
    await page.waitForFunction((b) => document.querySelector('#work-table')?.getAttribute('data-total') === b, before, { timeout: 15_000 });
  });

  test('the canvas renderer draws the blend', async () => {
    await page.locator('input[name="renderer"][value="canvas"]').check();
    expect(await page.locator('#stage-canvas').isVisible()).toBe(true);
    expect(await page.locator('#stage-svg').isVisible()).toBe(false);
    const ink = await inkFraction(page, await shot('canvas', '#stage'));
    expect(ink).toBeGreaterThan(0.03);
    await page.locator('input[name="renderer"][value="svg"]').check();
    expect(await page.locator('#stage-svg').isVisible()).toBe(true);
  });

  test('the exported document is a valid blend document', async () => {
    const text = await page.evaluate(async () => {
      const a = document.querySelector<HTMLAnchorElement>('#export')!;
      return (await fetch(a.href)).text();
    });
    const doc = JSON.parse(text);
    expect(doc.format).toBe('shapeblend');
    expect(doc.version).toBe(1);
    expect(doc.work.total).toBe(Number(await workTotal()));
    expect(await page.locator('#export').getAttribute('download')).toMatch(/courier-prime-g--tinos-g\.json/);
  });

  test('your own path data, pasted or dropped as an SVG file, is blended', async () => {
    await page.locator('#from-d').fill('M0 0H100V100H0Z');
    await page.locator('#to-d').fill('M50 0A50 50 0 1 1 50 100A50 50 0 1 1 50 0Z');
    await page.locator('#blend-custom').click();
    await page.waitForFunction(() => document.querySelector('#pair-title')?.textContent === 'your shapes');
    await ready();
    const square = await stageD();
    expect(square).toMatch(/^M/);
    const svg = '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 24 24"><path d="M12 2L22 22H2Z"/><circle cx="12" cy="12" r="3"/></svg>';
    const file = join(tmp, 'triangle.svg');
    writeFileSync(file, svg);
    await page.locator('#to-file').setInputFiles(file);
    // Read as the command line reads files: the <circle> is a contour too.
    await page.waitForFunction(() => /2 contours read, scaled from viewBox 0 0 24 24/.test(document.querySelector('#to-note')?.textContent ?? ''));
    expect(await page.locator('#to-d').inputValue()).toMatch(/^M ?500 83\.333/);
    expect(await page.locator('#to-fill').inputValue()).toBe('nonzero');
    await page.locator('#from-d').fill('M0 0H1000V1000H0Z');
    await page.locator('#blend-custom').click();
    await ready();
    await page.waitForFunction((d) => document.querySelector('#stage-path')?.getAttribute('d') !== d, square);
    await page.locator('#from-d').fill('M0 0 L 1e');
    await page.locator('#blend-custom').click();
    await page.waitForFunction(() => document.querySelector<HTMLElement>('#status')?.dataset.state === 'error' || !!document.querySelector('#custom-error')?.textContent);
    await shot('custom', '.custom');
  });

  test('a stroke icon pair is drawn as strokes; a dropped stroke icon file blends as a stroke', async () => {
    const card = page.locator('.pair-card[data-pair="stroke-lucide/sun>lucide/moon"]');
    expect(await page.locator('#stroke-cards .pair-card').count()).toBeGreaterThanOrEqual(6);
    await card.click();
    await ready();
    await page.waitForFunction(() => document.querySelector('#pair-title')?.textContent === 'lucide/sun → lucide/moon');
    const look = () => page.locator('#stage-path').evaluate((p) => ({ fill: getComputedStyle(p).fill, width: p.getAttribute('stroke-width'), cap: p.getAttribute('stroke-linecap'), stroked: p.classList.contains('stroked') }));
    // Lucide draws at stroke-width 2 in 24 units: 83.333 in the demo's 1000-unit box.
    expect(await look()).toEqual({ fill: 'none', width: '83.333', cap: 'round', stroked: true });
    // At t = 0 the sun's nine parts (a ring and eight rays); the rays vanish in between.
    await page.locator('#scrub').fill('0');
    expect((await stageD())!.match(/M/g)).toHaveLength(9);
    expect(await page.locator('#strip svg path.stroked').count()).toBe(7);
    expect(await inkFraction(page, await shot('stroke-stage', '#stage'))).toBeGreaterThan(0.01);
    // The vanish span: at t = 0.5 the rays are gone (default 0.3); over the whole blend (1) they are still shrinking.
    await page.locator('#scrub').fill('500');
    expect((await stageD())!.match(/M/g)).toHaveLength(1);
    await page.locator('#c-vanishSpan').evaluate((el) => {
      (el as HTMLInputElement).value = '1';
      el.dispatchEvent(new Event('input', { bubbles: true }));
    });
    await page.waitForFunction(() => (document.querySelector('#stage-path')?.getAttribute('d')?.match(/M/g) ?? []).length === 9, undefined, { timeout: 15_000 });
    await page.locator('#reset').click();
    await page.waitForFunction(() => (document.querySelector('#stage-path')?.getAttribute('d')?.match(/M/g) ?? []).length === 1, undefined, { timeout: 15_000 });
    await ready();
    // A Feather file dropped on both ends: read as centre lines, blended as a stroke.
    const feather = (body: string) => `<svg xmlns="http://www.w3.org/2000/svg" width="24" height="24" viewBox="0 0 24 24" fill="none" stroke="currentColor" stroke-width="2" stroke-linecap="round" stroke-linejoin="round">${body}</svg>`;
    const plus = join(tmp, 'plus.svg'), minus = join(tmp, 'minus.svg');
    writeFileSync(plus, feather('<line x1="12" y1="5" x2="12" y2="19"></line><line x1="5" y1="12" x2="19" y2="12"></line>'));
    writeFileSync(minus, feather('<line x1="5" y1="12" x2="19" y2="12"></line>'));
    await page.locator('#from-file').setInputFiles(plus);
    await page.locator('#to-file').setInputFiles(minus);
    await page.waitForFunction(() => /stroked centre line/.test(document.querySelector('#to-note')?.textContent ?? ''));
    expect(await page.locator('#from-fill').inputValue()).toBe('stroke');
    await page.locator('#blend-custom').click();
    await page.waitForFunction(() => document.querySelector('#pair-title')?.textContent === 'your shapes');
    await ready();
    expect((await look()).fill).toBe('none');
    expect((await look()).width).toBe('83.333');
    await page.locator('#scrub').fill('1000');
    expect((await stageD())!.match(/M/g)).toHaveLength(1); // the vertical bar has vanished: no dot left
  });

  test('the inspector draws the correspondence and the lattice with the least-work path', async () => {
    await page.locator('.pair-card[data-pair="glyph-g"]').click();
    await ready();
    await page.locator('#tab-inspector').click();
    expect(await page.locator('#view-inspector').isVisible()).toBe(true);
    expect(await page.locator('#corr-svg .links line').count()).toBeGreaterThan(20);
    expect(await page.locator('#lattice-caption').textContent()).toMatch(/= the pair’s work in the document/);
    // Hovering needs the lattice on screen (the page above it may be taller than the viewport).
    await page.locator('#lattice').scrollIntoViewIfNeeded();
    const box = await page.locator('#lattice').boundingBox();
    expect(box!.width).toBeGreaterThan(300);
    await page.mouse.move(box!.x + box!.width / 2, box!.y + box!.height / 2);
    expect(await page.locator('#corr-svg .hover-marker circle').count()).toBe(2);
    expect(await inkFraction(page, await shot('lattice', '#lattice'))).toBeGreaterThan(0.2);
    expect(await inkFraction(page, await shot('inspector'))).toBeGreaterThan(0.05);
  });

  test('the outlines gallery still draws every featured outline', async () => {
    await page.locator('#tab-outlines').click();
    expect(await page.locator('#gallery .card').count()).toBeGreaterThanOrEqual(20);
    expect(await page.locator('#gallery .card.error').count()).toBe(0);
    expect(await inkFraction(page, await shot('outlines'))).toBeGreaterThan(0.03);
    await page.locator('#tab-blend').click();
    expect(await page.locator('#view-blend').isVisible()).toBe(true);
  });

  test('screenshots of the blend view are not blank', async () => {
    expect(await inkFraction(page, await shot('blend-stage', '#stage'))).toBeGreaterThan(0.03);
    expect(await inkFraction(page, await shot('blend'))).toBeGreaterThan(0.03);
  });

  test('no console errors and no page errors', () => {
    // The deliberately malformed path data above is reported on the page, not as an error.
    expect(problems).toEqual([]);
  });
});
