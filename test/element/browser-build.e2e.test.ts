// The browser build (scripts/build-browser.mjs, issue 26 item 4) in headless Chromium with no
// bundler: a page loads dist/browser/shape-blend.js with one plain <script type="module">, another
// maps 'shapeblend/element' to dist/browser/element.js with an import map (as the README shows),
// a third imports dist/browser/player.js. Each draws pathAt's frames (computed here in Node), the
// intrinsic path a document needs comes with the bundle (no second module request), and nothing
// logs an error. The bundles import nothing (no bare specifier is left for the page to map).
import { execFileSync } from 'node:child_process';
import { copyFileSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { chromium, type Browser, type Page } from 'playwright-core';
import { afterAll, beforeAll, expect, test } from 'vitest';
import type { BlendDocumentV1 } from '../../src/format/types.js';
import { pathAt } from '../../src/player/index.js';
import { intrinsic } from '../../src/player/intrinsic.js';
import { CHROMIUM, CHROMIUM_ARGS, describeBrowser, recordPageProblems, requireChromium, serveFolder, type ServedFolder } from '../helpers/browser.js';

const root = resolve(import.meta.dirname, '../..');
const fixtures = join(root, 'test/fixtures/format/v1');
const load = (n: string) => JSON.parse(readFileSync(join(fixtures, `${n}.json`), 'utf8')) as BlendDocumentV1;
const square = load('square-to-circle');
const open = load('open-wave'); // a contour on the intrinsic path

/** The README's snippet, its CDN URLs pointing at the files built here (the test has no network). */
const SNIPPET = readFileSync(join(root, 'examples/snippets/no-bundler.html'), 'utf8');
const CDN = /https:\/\/cdn\.jsdelivr\.net\/npm\/shapeblend@[^/]+\/dist\/browser\//g;

const PAGES: Record<string, string> = {
  'snippet.html': `<!doctype html><html><head><meta charset="utf-8"><link rel="icon" href="data:,"><title>snippet</title></head><body>
${SNIPPET.replace(CDN, './')}
<script type="module">
  import { ShapeBlendElement } from 'shapeblend/element';
  window.__mapped = typeof ShapeBlendElement === 'function';
</script>
</body></html>`,
  'script.html': `<!doctype html><html><head><meta charset="utf-8"><link rel="icon" href="data:,"><title>script</title></head><body>
<script type="module" src="./shape-blend.js"></script>
<shape-blend id="a" src="./square-to-circle.json" progress="0.5"></shape-blend>
<shape-blend id="b" src="./open-wave.json" progress="0.4"></shape-blend>
</body></html>`,
  'importmap.html': `<!doctype html><html><head><meta charset="utf-8"><link rel="icon" href="data:,"><title>import map</title>
<script type="importmap">{ "imports": { "shapeblend/element": "./element.js" } }</script></head><body>
<shape-blend id="a" src="./square-to-circle.json" progress="0.25"></shape-blend>
<script type="module">
  import { defineShapeBlend } from 'shapeblend/element';
  defineShapeBlend();
</script>
</body></html>`,
  'player.html': `<!doctype html><html><head><meta charset="utf-8"><link rel="icon" href="data:,"><title>player</title></head><body>
<svg viewBox="0 0 100 100"><path id="p"/></svg>
<script type="module">
  import { pathAt } from './player.js';
  const doc = await (await fetch('./square-to-circle.json')).json();
  document.querySelector('#p').setAttribute('d', pathAt(doc, 0.75));
  window.__done = true;
</script>
</body></html>`,
};

let dir = '';
let served: ServedFolder | undefined;
let browser: Browser | undefined;
const sizes: Record<string, number> = {};

beforeAll(async () => {
  requireChromium('the browser build test');
  dir = mkdtempSync(join(tmpdir(), 'shapeblend-browser-build-'));
  const log = execFileSync(process.execPath, [join(root, 'scripts/build-browser.mjs'), dir], { encoding: 'utf8' });
  for (const m of log.matchAll(/(\w[\w-]*)\.js: (\d+) bytes, (\d+) gzipped/g)) sizes[m[1]] = Number(m[3]);
  for (const n of ['square-to-circle', 'open-wave']) copyFileSync(join(fixtures, `${n}.json`), join(dir, `${n}.json`));
  for (const [name, html] of Object.entries(PAGES)) writeFileSync(join(dir, name), html);
  served = await serveFolder(dir);
  browser = await chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_ARGS });
}, 120_000);

afterAll(async () => {
  await browser?.close();
  await served?.close();
  if (dir) rmSync(dir, { recursive: true, force: true });
});

/** Opens a page of the folder, recording its problems and the scripts it requests. */
async function openPage(name: string): Promise<{ page: Page; problems: string[]; scripts: string[] }> {
  const page = await browser!.newPage();
  const problems: string[] = [];
  const scripts: string[] = [];
  recordPageProblems(page, problems);
  page.on('request', (r) => { if (r.resourceType() === 'script') scripts.push(new URL(r.url()).pathname.replace(/^.*\//, '')); });
  await page.goto(`${served!.url}${name}`);
  return { page, problems, scripts };
}

const dOf = (page: Page, sel: string) => page.locator(sel).evaluate((el) => el.shadowRoot?.querySelector('path')?.getAttribute('d') ?? null);

describeBrowser('the browser build, no bundler', () => {
  test('the bundles import nothing, and their sizes are printed (gzipped)', () => {
    for (const f of ['shape-blend.js', 'element.js', 'player.js']) {
      const text = readFileSync(join(dir, f), 'utf8');
      // No import statement and no import() call: nothing left for the page to resolve.
      expect(text, f).not.toMatch(/(?:^|[;}\n])\s*import\s*[\w{*"']/);
      expect(text, f).not.toMatch(/\bimport\s*\(/);
    }
    console.log(`browser build, gzipped: ${JSON.stringify(sizes)}`);
    expect(sizes.player).toBeLessThanOrEqual(2200);
  });

  test('one <script type="module" src="shape-blend.js">: the elements draw pathAt, the intrinsic path inlined (one script request)', async () => {
    const { page, problems, scripts } = await openPage('script.html');
    await page.waitForFunction(() => [...document.querySelectorAll('shape-blend')].every((e) => e.shadowRoot?.querySelector('path')?.getAttribute('d')));
    expect(await dOf(page, '#a')).toBe(pathAt(square, 0.5));
    expect(await dOf(page, '#b')).toBe(pathAt(open, 0.4, { intrinsic }));
    expect(scripts).toEqual(['shape-blend.js']);
    expect(problems).toEqual([]);
    await page.close();
  });

  test('the README snippet as it is (its CDN URLs served here): the element plays, the import map resolves', async () => {
    expect(SNIPPET.match(CDN)).toHaveLength(2);
    const { page, problems } = await openPage('snippet.html');
    await page.waitForFunction(() => document.querySelector('shape-blend')?.shadowRoot?.querySelector('path')?.getAttribute('d') && (window as unknown as { __mapped?: boolean }).__mapped);
    // It loops, so the frame shown is any of the run's: path data here (exact frames are checked on the pages below).
    const d = await dOf(page, 'shape-blend');
    expect(d).toMatch(/^M[\d. -]+C/);
    expect(problems).toEqual([]);
    await page.close();
  });

  test('an import map for shapeblend/element, as the README shows', async () => {
    const { page, problems, scripts } = await openPage('importmap.html');
    await page.waitForFunction(() => document.querySelector('shape-blend')?.shadowRoot?.querySelector('path')?.getAttribute('d'));
    expect(await dOf(page, '#a')).toBe(pathAt(square, 0.25));
    expect(scripts).toEqual(['element.js']);
    expect(problems).toEqual([]);
    await page.close();
  });

  test('the player alone', async () => {
    const { page, problems } = await openPage('player.html');
    await page.waitForFunction(() => (window as unknown as { __done?: boolean }).__done === true);
    expect(await page.locator('#p').getAttribute('d')).toBe(pathAt(square, 0.75));
    expect(problems).toEqual([]);
    await page.close();
  });
});
