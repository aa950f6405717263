// End-to-end test of the demo's text mode in headless Chromium, set up as demo.e2e.test.ts is (a
// Vite build in a temporary directory, served on 127.0.0.1, Debian's Chromium through
// playwright-core), but built with the demo's own config (demo/vite.config.ts), whose plugin
// writes the bundled fonts as TrueType for shapeblend/text's browser entry. Two typed words are
// laid out and blended in the demo's Web Worker and drawn by the player. Screenshots:
// /tmp/demo-text.png (the page mid-morph), /tmp/demo-text-stage.png, /tmp/demo-text-error.png.

import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { afterAll, beforeAll, expect, test } from 'vitest';
import { chromium, type BrowserContext, type Page } from 'playwright-core';
import { build } from 'vite';
import { TEXT_FONTS } from '../../demo/text-fonts.js';
import type { BlendDocumentV1 } from '../../src/format/types.js';
import { pathAt } from '../../src/player/index.js';
import { intrinsic } from '../../src/player/intrinsic.js';
import { CHROMIUM, CHROMIUM_ARGS, describeBrowser, inkFraction, recordPageProblems, requireChromium, serveFolder, type ServedFolder } from '../helpers/browser.js';

const root = resolve(import.meta.dirname, '../..');

let tmp = '';
let outDir = '';
let served: ServedFolder | undefined;
let context: BrowserContext | undefined;
let page: Page;
const problems: string[] = [];

const stageD = () => page.locator('#stage-path').getAttribute('d');
const subpaths = (d: string | null) => (d ?? '').match(/M/g)?.length ?? 0;

async function ready(): Promise<void> {
  await page.waitForFunction(() => document.querySelector<HTMLElement>('#status')?.dataset.state === 'ready', undefined, { timeout: 15_000 });
}

/** Shows timeline progress v / 1000, as dragging the time slider does. */
async function seek(v: number): Promise<void> {
  await page.locator('#scrub').evaluate((el, x) => {
    (el as HTMLInputElement).value = String(x);
    el.dispatchEvent(new Event('input', { bubbles: true }));
  }, v);
}

/** Sets a picker without a change event (in text mode a change applies at once: a blend of its own). */
async function setQuietly(selector: string, value: string): Promise<void> {
  await page.locator(selector).evaluate((el, v) => void ((el as HTMLSelectElement).value = v), value);
}

/**
 * Types two words, sets their fonts, asks for the morph (the form's submit button) and waits for
 * its answer: the stage showing these words, or the error naming them.
 */
async function morph(from: string, fontFrom: string, to: string, fontTo: string): Promise<'ready' | 'error'> {
  await page.locator('#text-from').fill(from);
  await setQuietly('#font-from', fontFrom);
  await page.locator('#text-to').fill(to);
  await setQuietly('#font-to', fontTo);
  await page.locator('#text-blend').click();
  const family = (id: string) => TEXT_FONTS.find((f) => f.id === id)!.family;
  const want = { from: `${family(fontFrom)} “${from}”`, to: `${family(fontTo)} “${to}”`, failed: `cannot blend “${from}” → “${to}”: ` };
  const answer = await page.waitForFunction((w) => {
    const status = document.querySelector<HTMLElement>('#status')!;
    if (status.dataset.state === 'error' && status.textContent!.startsWith(w.failed)) return 'error';
    const shown = document.querySelector('#from-label')?.textContent === w.from && document.querySelector('#to-label')?.textContent === w.to;
    return status.dataset.state === 'ready' && shown ? 'ready' : null;
  }, want, { timeout: 15_000 });
  return (await answer.jsonValue()) as 'ready' | 'error';
}

/** The blend document the page offers for download. */
async function pageDocument(): Promise<BlendDocumentV1> {
  return JSON.parse(await page.evaluate(async () => (await fetch(document.querySelector<HTMLAnchorElement>('#export')!.href)).text()));
}

describeBrowser('demo text mode (headless Chromium)', () => {
  beforeAll(async () => {
    requireChromium("the demo's text-mode suite");
    tmp = mkdtempSync(join(tmpdir(), 'shapeblend-demo-text-'));
    outDir = join(tmp, 'dist');
    await build({ root: join(root, 'demo'), configFile: join(root, 'demo/vite.config.ts'), build: { outDir, emptyOutDir: true }, logLevel: 'error' });
    served = await serveFolder(outDir);
    context = await chromium.launchPersistentContext(join(tmp, 'profile'), {
      executablePath: CHROMIUM,
      headless: true,
      viewport: { width: 1360, height: 900 },
      args: CHROMIUM_ARGS,
    });
    page = context.pages()[0] ?? (await context.newPage());
    recordPageProblems(page, problems);
    // The page opens on words given in its URL: the only page load of the suite.
    await page.goto(`${served.url}?pair=text&from=Hi&to=Ok&fonts=work-sans,tinos&align=end`);
    await ready();
  }, 90_000);

  afterAll(async () => {
    await context?.close();
    await served?.close();
    if (tmp) rmSync(tmp, { recursive: true, force: true });
  });

  test('the build holds every picker font as TrueType bytes (an sfnt, not WOFF)', () => {
    expect(TEXT_FONTS.map((f) => f.family)).toEqual(expect.arrayContaining(['Courier Prime', 'Tinos', 'Inter']));
    for (const f of TEXT_FONTS) {
      const bytes = readFileSync(join(outDir, 'fonts', `${f.id}.ttf`));
      expect(bytes.subarray(0, 4).toString('hex'), f.id).toBe('00010000');
    }
  });

  test('a text-mode URL opens on its words', async () => {
    expect(await page.locator('#pair-title').textContent()).toBe('Work Sans → Tinos');
    expect(await page.locator('#text-from').inputValue()).toBe('Hi');
    expect(await page.locator('#font-to').inputValue()).toBe('tinos');
    expect(await page.locator('#text-align').inputValue()).toBe('end');
    expect(await page.evaluate(() => document.body.dataset.mode)).toBe('text');
    expect(subpaths(await stageD())).toBeGreaterThanOrEqual(2);
    // The animation files are made from a text blend as from any other.
    await page.waitForFunction(() => document.querySelector<HTMLElement>('#exports')?.dataset.state === 'done', undefined, { timeout: 15_000 });
    expect(await page.locator('#exports [data-state="error"]').allTextContents()).toEqual([]);
    expect(await page.locator('#export').getAttribute('download')).toBe('work-sans-hi--tinos-ok.json');
  });

  test('two typed words morph letter by letter in the worker and the player draws the frames', async () => {
    expect(await page.locator('#font-from option').count()).toBe(TEXT_FONTS.length);
    expect(await morph('Shape', 'courier-prime', 'Blend', 'inter')).toBe('ready');
    expect(await page.locator('#pair-title').textContent()).toBe('Courier Prime → Inter');
    expect(await page.evaluate(() => document.body.dataset.mode)).toBe('text');
    expect(await page.locator('#from-label').textContent()).toBe('Courier Prime “Shape”');
    expect(await page.locator('#status').textContent()).toMatch(/least-work searches of 5 letter pairs .* Web Worker/);
    expect(new URL(page.url()).searchParams.get('fonts')).toBe('courier-prime,inter');
    const doc = await pageDocument();
    expect(doc.text).toMatchObject({ from: 'Shape', to: 'Blend', pairing: 'position' });
    await seek(0);
    const d0 = await stageD();
    await seek(1000);
    const d1 = await stageD();
    await seek(500);
    const mid = await stageD();
    // "Shape" is five outlines, with the holes of a, p and e; "Blend" has B's two holes, e's and d's.
    expect(subpaths(d0)).toBeGreaterThanOrEqual(8);
    expect(subpaths(d1)).toBeGreaterThanOrEqual(9);
    expect(new Set([d0, mid, d1]).size).toBe(3);
    expect(await page.locator('#strip svg path').count()).toBe(7);
    expect(await inkFraction(page, await page.locator('#stage').screenshot({ path: '/tmp/demo-text-stage.png' }))).toBeGreaterThan(0.03);
    await page.screenshot({ path: '/tmp/demo-text.png' });
    expect(await page.locator('#export').getAttribute('download')).toBe('courier-prime-shape--inter-blend.json');
    // Playing draws new frames.
    await page.locator('#play').click();
    await page.waitForFunction((d) => document.querySelector('#stage-path')?.getAttribute('d') !== d, mid);
    await page.locator('#play').click();
  });

  test('the canvas renderer draws the wide text stage', async () => {
    await page.locator('input[name="renderer"][value="canvas"]').check();
    const box = await page.locator('#stage-canvas').boundingBox();
    expect(box!.width / box!.height).toBeCloseTo(12 / 5, 1);
    expect(await inkFraction(page, await page.locator('#stage').screenshot())).toBeGreaterThan(0.03);
    await page.locator('input[name="renderer"][value="svg"]').check();
  });

  test('the inspector shows the words\' corresponding knots', async () => {
    await page.locator('#tab-inspector').click();
    expect(await page.locator('#corr-svg .links line').count()).toBeGreaterThan(40);
    expect(await page.locator('#corr-svg path.end-fill').count()).toBe(2);
    await page.locator('#tab-blend').click();
    expect(await page.locator('#view-blend').isVisible()).toBe(true);
  });

  test('pairing by common letters and alignment are applied and recorded; a changed picker applies at once', async () => {
    await setQuietly('#text-pairing', 'lcs');
    expect(await morph('Sign in', 'tinos', 'Signed', 'tinos')).toBe('ready');
    // A picker changed while words are shown blends them again at once.
    await page.locator('#text-align').selectOption('center');
    await page.waitForFunction(() => new URL(location.href).searchParams.get('align') === 'center');
    await ready();
    const doc = await pageDocument();
    expect(doc.text).toMatchObject({ from: 'Sign in', to: 'Signed', pairing: 'lcs' });
    expect(doc.text!.letters).toContainEqual({ from: 0, to: 0, contours: 1 }); // S stays S
  });

  test('a character the font lacks, or an empty word, is a readable message and the stage keeps its drawing', async () => {
    const before = await stageD();
    expect(await morph('Жук', 'inter', 'Beetle', 'roboto')).toBe('error');
    const message = page.locator('#text-error');
    expect(await message.textContent()).toBe('TextError: Inter: the font has no glyph for U+0416 "Ж" (letter 1 of "Жук")');
    expect(await message.isVisible()).toBe(true);
    expect(await page.locator('#status').textContent()).toMatch(/^cannot blend “Жук” → “Beetle”: TextError/);
    expect(await stageD()).toBe(before);
    await page.locator('.text-row').screenshot({ path: '/tmp/demo-text-error.png' });
    expect(await morph('', 'inter', 'Beetle', 'roboto')).toBe('error');
    expect(await page.locator('#text-error').textContent()).toBe('TextError: Inter: the text is empty');
    expect(await stageD()).toBe(before);
  });

  test('a letter pair the quality guard put on the intrinsic path is drawn as recorded, not forced linear', async () => {
    // Tinos "H" → Roboto "W": straight-line in-betweens of the outline cross, so the guard records
    // the intrinsic path for it. The stage read the ends without the intrinsic module (a page error,
    // the stage stuck at "computing"), and its "linear" setting forced the crossing frames back.
    expect(await morph('H', 'tinos', 'W', 'roboto')).toBe('ready');
    const doc = await pageDocument();
    expect(doc.contours.map((c) => c.path), 'precondition: the guard chose the intrinsic path for H → W').toContain('intrinsic');
    expect(await page.locator('input[name="path"][value="linear"]').isChecked()).toBe(true);
    await seek(500);
    expect(await page.locator('#t-readout').textContent()).toBe('t = 0.50');
    const shown = await stageD();
    expect(shown).toBe(pathAt(doc, 0.5, { intrinsic }));
    expect(shown).not.toBe(pathAt(doc, 0.5, { path: 'linear' }));
    expect(await page.locator('#ghost-from').getAttribute('d')).toBe(pathAt(doc, 0, { intrinsic }));
  });

  test('picking a gallery pair leaves text mode', async () => {
    await page.locator('.pair-card[data-pair="glyph-g"]').click();
    await ready();
    await page.waitForFunction(() => document.body.dataset.mode === 'pairs');
    const box = await page.locator('#stage').boundingBox();
    expect(box!.width).toBeCloseTo(box!.height, 0);
    expect(new URL(page.url()).searchParams.get('pair')).toBe('glyph-g');
  });

  test('no console errors, page errors or failed requests', () => {
    expect(problems).toEqual([]);
  });
});
