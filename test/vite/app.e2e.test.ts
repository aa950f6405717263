// A real `vite build` of test/fixtures/vite-app with the README's config (examples/snippets/
// vite.config.ts, whose `shapeblend/vite` is this package's built entry) and its usage snippet
// (examples/snippets/vite-usage.ts): the bundle holds the documents the CLI writes for the same
// files and options and none of the core; served and opened in headless Chromium, the snippet's
// player draws at every seeked progress exactly pathAt(doc, eased progress) computed here.
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { chromium, type Browser, type Page } from 'playwright-core';
import { build } from 'vite';
import { afterAll, beforeAll, expect, test } from 'vitest';
import type { BlendDocumentV1 } from '../../src/format/types.js';
import { easings, pathAt } from '../../src/player/index.js';
import { CHROMIUM, CHROMIUM_ARGS, describeBrowser, recordPageProblems, requireChromium, serveFolder, type ServedFolder } from '../helpers/browser.js';
import { cliBlend, fonts, icons, removeTemps, repo, tempDir, writeProject } from './helpers.js';

const app = join(repo, 'test/fixtures/vite-app');
/** The snippets import 'shapeblend/player' as a user would; here it is this checkout's source. */
const alias = [{ find: /^shapeblend\/player$/, replacement: join(repo, 'src/player/index.ts') }];

/**
 * Strings only the core holds, from four of its layers (messages: minifiers keep string
 * literals). Each is checked to be in a bundle that does import the core, so that its absence
 * from the app's bundle means something.
 */
const CORE_MARKERS = ['no finite assignment exists', 'pair every contour that can pair', 'has no option', 'findCrossings: tolerance must be'];

/** The JS of a built app (its one script chunk). */
function bundleOf(outDir: string): string {
  const assets = join(outDir, 'assets');
  const js = readdirSync(assets).filter((f) => f.endsWith('.js'));
  return js.map((f) => readFileSync(join(assets, f), 'utf8')).join('\n');
}

describeBrowser('a Vite app importing morphs, in headless Chromium', () => {
  let served: ServedFolder | undefined;
  let browser: Browser | undefined;
  let page: Page;
  let outDir = '';
  let bundle = '';
  let control = '';
  const errors: string[] = [];
  const want: Record<string, BlendDocumentV1> = {};

  beforeAll(async () => {
    requireChromium('the Vite plugin\'s end-to-end test');
    if (!existsSync(join(repo, 'dist/vite/index.js'))) throw new Error('dist/vite/index.js is missing: build the package first (npx tsc -p tsconfig.build.json)');
    outDir = tempDir('app-out');
    const cacheDir = tempDir('app-cache');
    await build({
      root: app,
      configFile: join(repo, 'examples/snippets/vite.config.ts'),
      cacheDir,
      logLevel: 'warn',
      base: './',
      mode: 'production',
      resolve: { alias },
      build: { outDir, emptyOutDir: true, reportCompressedSize: false },
    });
    bundle = bundleOf(outDir);
    // The control: the same build settings for a page that does import the core.
    const controlRoot = tempDir('control');
    const controlOut = tempDir('control-out');
    writeProject(controlRoot, {
      'index.html': '<!doctype html><script type="module" src="./main.ts"></script>\n',
      'main.ts': `import { blend } from ${JSON.stringify(join(repo, 'src/index.ts'))};\ndocument.title = String(blend('M0 0H1V1Z', 'M0 0H2V1Z').contours.length);\n`,
    });
    await build({ root: controlRoot, configFile: false, logLevel: 'warn', base: './', mode: 'production', build: { outDir: controlOut, emptyOutDir: true, reportCompressedSize: false } });
    control = bundleOf(controlOut);

    want.heartToStar = cliBlend([join(icons, 'heart.svg'), join(icons, 'star-fill.svg'), '--travel', '1']);
    want.glyphA = cliBlend([`${fonts.courier}:a`, `${fonts.tinos}:a`, '--travel', '1', '--stretch', '2']);

    served = await serveFolder(outDir);
    browser = await chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_ARGS, headless: true });
    page = await browser.newPage();
    recordPageProblems(page, errors);
    await page.goto(served.url);
    await page.waitForFunction(() => window.__app !== undefined, undefined, { timeout: 15_000 }).catch((e: Error) => {
      throw new Error(`the app did not start: ${e.message}; errors: ${JSON.stringify(errors)}`);
    });
  }, 120_000);

  afterAll(async () => {
    await browser?.close();
    await served?.close();
    const sizes = { bundle: bundle.length, coreControl: control.length, documents: Object.values(want).map((d) => JSON.stringify(d).length) };
    console.log(`vite app bundle: ${JSON.stringify(sizes)} bytes`);
    removeTemps();
  });

  test('the bundle holds the documents\' numbers and none of the core', () => {
    for (const [name, doc] of Object.entries(want)) {
      for (const c of doc.contours) {
        expect(bundle.includes(JSON.stringify(c.to.points)), `${name}: control points of a contour`).toBe(true);
        expect(bundle.includes(JSON.stringify(c.from.knots)), `${name}: knots of a contour`).toBe(true);
      }
    }
    for (const marker of CORE_MARKERS) {
      expect(control.includes(marker), `"${marker}" is in a bundle that imports the core`).toBe(true);
      expect(bundle.includes(marker), `"${marker}" is not in the app's bundle`).toBe(false);
    }
    // The player is in (the app draws with it), the core is not: the app's bundle is smaller
    // than the core's alone.
    expect(bundle.length).toBeLessThan(control.length);
  });

  test('the page\'s documents are the ones the CLI writes for the same files and options', async () => {
    const docs = await page.evaluate(() => ({ heartToStar: window.__app!.heartToStar, glyphA: window.__app!.glyphA }));
    expect(docs.heartToStar).toEqual(want.heartToStar);
    expect(docs.glyphA).toEqual(want.glyphA);
    expect(errors).toEqual([]);
  });

  test('the snippet\'s player draws pathAt(doc, easeInOut(p)) at every seeked p', async () => {
    for (const p of [0, 0.1, 0.25, 0.5, 0.7, 0.9, 1]) {
      const d = await page.evaluate((q) => {
        const { player } = window.__app!;
        player.pause();
        player.seek(q);
        return document.querySelector('#icon path')!.getAttribute('d');
      }, p);
      expect(d, `p = ${p}`).toBe(pathAt(want.heartToStar, easings.easeInOut(p)));
    }
    expect(errors).toEqual([]);
  });

  test('the glyph morph draws pathAt(doc, t) at sampled t', async () => {
    for (const t of [0, 0.3, 0.5, 1]) {
      const d = await page.evaluate((x) => {
        window.__app!.drawGlyph(x);
        return document.querySelector('#glyph path')!.getAttribute('d');
      }, t);
      expect(d, `t = ${t}`).toBe(pathAt(want.glyphA, t));
    }
  });
});
