// End-to-end test of the demo's animation downloads (CSS, SMIL, Lottie, Android, React Native
// Skia) in headless Chromium, set up as demo.e2e.test.ts is (a Vite build in a temporary
// directory, served on 127.0.0.1, Debian's Chromium through playwright-core). Every file the page
// offers is downloaded and compared with what the library makes in Node from the page's own JSON
// download with the options the page is meant to use (its stage's timing, its ink colour).
// Screenshot: /tmp/demo-exports.png.

import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { afterAll, beforeAll, expect, test } from 'vitest';
import { chromium, type BrowserContext, type Page } from 'playwright-core';
import { build } from 'vite';
import {
  toAnimatedVectorDrawable, toCssKeyframes, toLottie, toSkia, toSmil, toVectorDrawable, type ExportOptions,
} from '../../src/export/index.js';
import type { BlendDocumentV1 } from '../../src/format/types.js';
import { CHROMIUM, CHROMIUM_ARGS, describeBrowser, recordPageProblems, requireChromium, serveFolder, type ServedFolder } from '../helpers/browser.js';

const root = resolve(import.meta.dirname, '../..');

let tmp = '';
let served: ServedFolder | undefined;
let context: BrowserContext | undefined;
let page: Page;
const problems: string[] = [];

/** What each link must hold, made in Node (written out here, not taken from the demo's table). */
function expectedFiles(d: BlendDocumentV1, o: ExportOptions): { files: Record<string, string>; restartOnEnd: boolean } {
  const css = toCssKeyframes(d, o);
  const avd = toAnimatedVectorDrawable(d, o);
  const files = {
    'css-svg': css.svg, css: css.css, smil: toSmil(d, o).svg, lottie: toLottie(d, o).json,
    avd: avd.xml, vd: toVectorDrawable(d, o).xml, skia: toSkia(d, o).module,
  };
  return { files, restartOnEnd: avd.restartOnEnd };
}

/** The file names for a JSON base name `b` and animation name `n`. */
const names = (b: string, n: string): Record<string, string> => ({
  'css-svg': `${b}--css.svg`, css: `${b}.css`, smil: `${b}--smil.svg`, lottie: `${b}--lottie.json`,
  avd: `${n}_animated.xml`, vd: `${n}.xml`, skia: `${b}--skia.ts`,
});

/** The stage's timing and ink as the exporters' options. */
const options = (duration: number, easing: 'linear' | 'easeInOut', name: string): ExportOptions =>
  ({ duration, easing, iterations: 'infinite', alternate: true, color: '#1d2433', name });

async function ready(): Promise<void> {
  await page.waitForFunction(() => document.querySelector<HTMLElement>('#status')?.dataset.state === 'ready', undefined, { timeout: 15_000 });
  await page.waitForFunction(() => document.querySelector<HTMLElement>('#exports')?.dataset.state === 'done', undefined, { timeout: 15_000 });
}

/** The page's JSON download, parsed, and its file name. */
async function pageDocument(): Promise<{ doc: BlendDocumentV1; file: string }> {
  const text = await page.evaluate(async () => (await fetch(document.querySelector<HTMLAnchorElement>('#export')!.href)).text());
  return { doc: JSON.parse(text) as BlendDocumentV1, file: (await page.locator('#export').getAttribute('download'))! };
}

/** Clicks a link and returns the download's suggested name and text. */
async function download(id: string): Promise<{ name: string; text: string }> {
  const [dl] = await Promise.all([page.waitForEvent('download'), page.locator(`#export-${id}`).click()]);
  const path = await dl.path();
  return { name: dl.suggestedFilename(), text: readFileSync(path, 'utf8') };
}

/** `a` and `b` where they first differ (a short report instead of two big texts). */
function firstDifference(a: string, b: string): string {
  if (a === b) return 'equal';
  let i = 0;
  while (i < a.length && a[i] === b[i]) i++;
  return `differ at ${i} of ${a.length}/${b.length}: ${JSON.stringify(a.slice(Math.max(0, i - 40), i + 40))} vs ${JSON.stringify(b.slice(Math.max(0, i - 40), i + 40))}`;
}

/** Every link downloads the file Node makes from the page's document with `o`, under `expectedNames`. */
async function checkAll(o: ExportOptions, expectedNames: Record<string, string>): Promise<void> {
  const { doc } = await pageDocument();
  const { files, restartOnEnd } = expectedFiles(doc, o);
  expect(await page.locator('.export-files li').count()).toBe(Object.keys(files).length);
  for (const [id, text] of Object.entries(files)) {
    const got = await download(id);
    expect(got.name, id).toBe(expectedNames[id]);
    expect(firstDifference(got.text, text), `${id}: the download is what the library makes`).toBe('equal');
  }
  // The AVD's note is there exactly when the app has to restart the animation.
  const note = page.locator('li[data-format="avd"] .export-note');
  expect(await note.isVisible()).toBe(restartOnEnd);
  if (restartOnEnd) expect(await note.textContent()).toMatch(/your app must start it again when it ends/);
  expect(await page.locator('.export-error:visible').count()).toBe(0);
}

describeBrowser('demo page: animation downloads (headless Chromium)', () => {
  beforeAll(async () => {
    requireChromium("the demo's export suite");
    tmp = mkdtempSync(join(tmpdir(), 'shapeblend-demo-exports-'));
    const outDir = join(tmp, 'dist');
    await build({ root: join(root, 'demo'), configFile: false, build: { outDir, emptyOutDir: true }, logLevel: 'error' });
    served = await serveFolder(outDir);
    context = await chromium.launchPersistentContext(join(tmp, 'profile'), {
      executablePath: CHROMIUM,
      headless: true,
      viewport: { width: 1360, height: 900 },
      args: CHROMIUM_ARGS,
      acceptDownloads: true,
    });
    page = context.pages()[0] ?? (await context.newPage());
    recordPageProblems(page, problems, { requests: false });
    await page.goto(served.url);
    await ready();
  }, 90_000);

  afterAll(async () => {
    await context?.close();
    await served?.close();
    if (tmp) rmSync(tmp, { recursive: true, force: true });
  });

  test('every download of the first pair is the library\'s export of the JSON download, at the stage\'s timing and colour', async () => {
    const { file } = await pageDocument();
    expect(file).toBe('courier-prime-a--tinos-a.json');
    await checkAll(options(1600, 'easeInOut', 'courier_prime_a__tinos_a'), names('courier-prime-a--tinos-a', 'courier_prime_a__tinos_a'));
    expect(await page.locator('.export-summary').textContent()).toBe('Played as on the stage: 1.6 s each way, ease in-out, back and forth without end; colour #1d2433.');
    await page.locator('#view-blend aside').screenshot({ path: '/tmp/demo-exports.png' });
  });

  test('another pair, another timing and the intrinsic path change the files and their names', async () => {
    await page.locator('.pair-card[data-pair="icon-mdi/cog>bi/gear-fill"]').click();
    await page.waitForFunction(() => document.querySelector('#export')?.getAttribute('download') === 'mdi-cog--bi-gear-fill.json', undefined, { timeout: 15_000 });
    await ready();
    await page.locator('#duration').selectOption('900');
    await page.locator('#easing').selectOption('linear');
    await page.locator('input[name="path"][value="intrinsic"]').check();
    await page.waitForFunction(() => document.querySelector('#export-css')?.getAttribute('download') === 'mdi-cog--bi-gear-fill--intrinsic.css');
    await ready();
    const { doc } = await pageDocument();
    expect(doc.contours.every((c) => c.path === 'intrinsic')).toBe(true);
    await checkAll(options(900, 'linear', 'mdi_cog__bi_gear_fill__intrinsic'), names('mdi-cog--bi-gear-fill--intrinsic', 'mdi_cog__bi_gear_fill__intrinsic'));
    expect(await page.locator('.export-summary').textContent()).toMatch(/^Played as on the stage: 0\.9 s each way, linear,/);
  });

  test('a stroke pair exports too', async () => {
    await page.locator('.pair-card[data-pair="stroke-lucide/sun>lucide/moon"]').click();
    await page.waitForFunction(() => document.querySelector('#export')?.getAttribute('download')?.startsWith('lucide-sun--lucide-moon'), undefined, { timeout: 15_000 });
    await ready();
    const { doc, file } = await pageDocument();
    expect(doc.stroke).toBeDefined();
    const base = file.replace(/\.json$/, '');
    const o = options(900, 'linear', base.replace(/-/g, '_'));
    const { files } = expectedFiles(doc, o);
    for (const id of ['smil', 'avd', 'skia']) expect(firstDifference((await download(id)).text, files[id]), id).toBe('equal');
  });

  test('a format that fails shows its error next to its link; the others still download', async () => {
    // A stand-in for the export worker (served instead of the bundled one, in a second page):
    // Lottie fails, every other format gets a one-line file.
    const fake = `self.addEventListener('message', (e) => {
      for (const format of ['css-svg', 'css', 'smil', 'lottie', 'avd', 'vd', 'skia']) {
        if (format === 'lottie') self.postMessage({ id: e.data.id, format, ok: false, error: 'ExportError: options.color: Lottie needs a colour as #rgb or #rrggbb' });
        else self.postMessage({ id: e.data.id, format, ok: true, text: format + ' of ' + e.data.name, ms: 1 });
      }
    });`;
    const second = await context!.newPage();
    const seen: string[] = [];
    recordPageProblems(second, seen, { requests: false });
    await second.route(/export-worker[^/]*\.js$/, (r) => r.fulfill({ contentType: 'text/javascript', body: fake }));
    try {
      await second.goto(served!.url);
      await second.waitForFunction(() => document.querySelector<HTMLElement>('#exports')?.dataset.state === 'done', undefined, { timeout: 15_000 });
      const lottie = second.locator('li[data-format="lottie"]');
      expect(await lottie.getAttribute('data-state')).toBe('error');
      expect(await lottie.locator('.export-error').textContent()).toBe('ExportError: options.color: Lottie needs a colour as #rgb or #rrggbb');
      expect(await lottie.locator('a').getAttribute('href')).toBeNull();
      expect(await second.locator('.export-files li[data-state="ready"]').count()).toBe(6);
      const [dl] = await Promise.all([second.waitForEvent('download'), second.locator('#export-smil').click()]);
      expect(readFileSync(await dl.path(), 'utf8')).toBe('smil of courier_prime_a__tinos_a');
      // The rest of the page works on.
      expect(await second.locator('#status').getAttribute('data-state')).toBe('ready');
      await second.locator('#view-blend aside').screenshot({ path: '/tmp/demo-exports-error.png' });
    } finally {
      await second.close();
    }
    expect(seen).toEqual([]);
  });

  test('no console errors and no page errors', () => {
    expect(problems).toEqual([]);
  });
});
