// Issue 26, item 1, in a real Vite build: a React app shows a document that needs the intrinsic
// vertex path without passing `intrinsic` (test/fixtures/intrinsic-app). Before, the first render
// threw a FormatError and React unmounted the whole tree: a blank page. Now: the build says (on
// Vite's logger) that the morph it wrote needs the intrinsic path; shapeblend/player/intrinsic is
// a chunk of its own, fetched by the page; in headless Chromium both pictures draw exactly
// pathAt(doc, p, { intrinsic }) computed here, and nothing logs an error.
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { chromium, type Browser, type Page } from 'playwright-core';
import { build, createLogger } from 'vite';
import { afterAll, beforeAll, expect, test } from 'vitest';
import type { BlendDocumentV1 } from '../../src/format/types.js';
import { pathAt } from '../../src/player/index.js';
import { intrinsic } from '../../src/player/intrinsic.js';
import { CHROMIUM, CHROMIUM_ARGS, describeBrowser, recordPageProblems, requireChromium, serveFolder, type ServedFolder } from '../helpers/browser.js';
import { carbonLock } from '../helpers/intrinsic-docs.js';
import { removeTemps, repo, tempDir } from './helpers.js';

const app = join(repo, 'test/fixtures/intrinsic-app');

describeBrowser('a Vite app showing an intrinsic document with <ShapeBlend>, in headless Chromium', () => {
  let served: ServedFolder | undefined;
  let browser: Browser | undefined;
  let page: Page;
  const errors: string[] = [];
  const warnings: string[] = [];
  const requested: string[] = [];
  let chunks: string[] = [];
  let html = '';

  beforeAll(async () => {
    requireChromium('the intrinsic Vite app test');
    if (!existsSync(join(repo, 'dist/vite/index.js'))) throw new Error('dist/vite/index.js is missing: build the package first (npm run build)');
    const { default: shapeblend } = (await import(join(repo, 'dist/vite/index.js'))) as { default: (o?: object) => never };
    const outDir = tempDir('intrinsic-out');
    const logger = createLogger('warn');
    const warn = logger.warn.bind(logger);
    logger.warn = (msg, o) => {
      warnings.push(msg);
      warn(msg, o);
    };
    await build({
      root: app,
      configFile: false,
      customLogger: logger,
      cacheDir: tempDir('intrinsic-cache'),
      base: './',
      mode: 'production',
      plugins: [shapeblend()],
      // shapeblend/react as a user's bundler resolves it: this checkout's source (its dynamic import included).
      resolve: { alias: [{ find: /^shapeblend\/react$/, replacement: join(repo, 'src/react/index.ts') }] },
      oxc: { jsx: { runtime: 'automatic', development: false } },
      define: { 'process.env.NODE_ENV': '"production"' },
      build: { outDir, emptyOutDir: true, reportCompressedSize: false },
    });
    chunks = readdirSync(join(outDir, 'assets')).filter((f) => f.endsWith('.js'));
    html = readFileSync(join(outDir, 'index.html'), 'utf8');
    served = await serveFolder(outDir);
    browser = await chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_ARGS, headless: true });
    page = await browser.newPage();
    recordPageProblems(page, errors);
    page.on('request', (r) => requested.push(new URL(r.url()).pathname.split('/').pop()!));
  }, 120_000);

  afterAll(async () => {
    await browser?.close();
    await served?.close();
    removeTemps();
  });

  test('the build warns that the morph needs the intrinsic path', () => {
    const notes = warnings.filter((w) => w.includes('needs the intrinsic vertex path'));
    expect(notes, warnings.join('\n')).toHaveLength(1);
    expect(notes[0]).toMatch(/main\.tsx imports "@carbon\/icons\/svg\/32\/locked\.svg\?to=.*: needs the intrinsic vertex path \(contour 0 of 5, chosen by the quality guard\): .*option intrinsic from shapeblend\/player\/intrinsic/s);
  });

  for (const p of [0.4, 0, 1, 0.75]) {
    test(`at progress ${p} both pictures draw pathAt(doc, ${p}, { intrinsic }), and the intrinsic path came as its own chunk`, async () => {
      requested.length = 0;
      await page.goto(`${served!.url}?p=${p}`);
      await page.waitForFunction(() => window.__intrinsicApp !== undefined, undefined, { timeout: 15_000 });
      const lock = (await page.evaluate(() => window.__intrinsicApp!.lock)) as BlendDocumentV1;
      expect(lock.contours.map((c) => c.path)).toContain('intrinsic');
      for (const [id, doc] of [['morph', lock], ['json', carbonLock]] as const) {
        const want = pathAt(doc, p, { intrinsic });
        await page.waitForFunction(([sel, d]) => document.querySelector(sel)?.getAttribute('d') === d, [`#${id} path`, want] as const, { timeout: 15_000 }).catch(async () => {
          throw new Error(`#${id}: d is ${await page.evaluate((s) => document.querySelector(s)?.getAttribute('d'), `#${id} path`)}; errors: ${JSON.stringify(errors)}`);
        });
      }
      // A chunk the HTML does not load but the page fetched: the intrinsic path, split off.
      const lazy = chunks.filter((c) => !html.includes(c));
      const own = lazy.filter((c) => c.startsWith('intrinsic-'));
      expect(own.length, `chunks ${chunks}`).toBe(1);
      expect(requested).toContain(own[0]);
      // The sequence code is split off too and, on a page of documents, never fetched.
      const seqChunks = lazy.filter((c) => c.startsWith('attach-sequence-'));
      expect(seqChunks.length, `chunks ${chunks}`).toBe(1);
      expect(lazy.length, `chunks ${chunks}`).toBe(2);
      expect(requested).not.toContain(seqChunks[0]);
      expect(errors).toEqual([]);
    });
  }
});
