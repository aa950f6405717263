// End to end in headless Chromium: a Vite-built page renders every golden document (one stroked) at a fixed
// progress with the React and Vue components (svg and canvas). The <path d> of both must equal
// pathAt computed here in Node, the canvases must not be blank and must cover the same pixels as
// the SVG, and nothing may log an error. Screenshots go to /tmp/shapeblend-e2e/. Without Chromium
// the suite is skipped, unless CI is set (test/helpers/browser.ts).
import { mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { chromium, type BrowserContext, type Page } from 'playwright-core';
import { build } from 'vite';
import { afterAll, beforeAll, expect, test } from 'vitest';
import type { BlendDocumentV1 } from '../../src/format/types.js';
import { pathAt } from '../../src/player/index.js';
import { intrinsic } from '../../src/player/intrinsic.js';
import { CHROMIUM, CHROMIUM_ARGS, describeBrowser, recordPageProblems, requireChromium, serveFolder, type ServedFolder } from '../helpers/browser.js';

const SHOTS = '/tmp/shapeblend-e2e';
const P = 0.37;
const pageDir = resolve(import.meta.dirname, '../e2e-page');
const fixtures = resolve(import.meta.dirname, '../fixtures/format/v1');
const NAMES = ['glyph-B-to-D', 'glyph-o', 'icon-lock', 'open-wave', 'square-to-circle', 'stroke-x-to-check'];
const KINDS = ['react-svg', 'vue-svg', 'react-canvas', 'vue-canvas'] as const;
const docs = Object.fromEntries(NAMES.map((n) => [n, JSON.parse(readFileSync(join(fixtures, `${n}.json`), 'utf8')) as BlendDocumentV1]));

const timings: Record<string, number> = {};
const errors: string[] = [];
let served: ServedFolder | undefined;
let context: BrowserContext | undefined;
let page: Page;
const temps: string[] = [];

async function since<T>(name: string, f: () => Promise<T>): Promise<T> {
  const t = performance.now();
  try {
    return await f();
  } finally {
    timings[name] = Math.round(performance.now() - t);
  }
}

/** Set when the build, the server or the browser could not start: every test then fails with it. */
let setupError: unknown;
function need(): void {
  if (setupError) throw setupError;
}

async function setUp(): Promise<void> {
  requireChromium('the components end-to-end suite');
  mkdirSync(SHOTS, { recursive: true });
  const outDir = mkdtempSync(join(tmpdir(), 'shapeblend-e2e-build-'));
  const profile = mkdtempSync(join(tmpdir(), 'shapeblend-e2e-profile-'));
  temps.push(outDir, profile);
  await since('vite build', () =>
    build({
      root: pageDir,
      configFile: false,
      logLevel: 'warn',
      base: './',
      mode: 'production',
      oxc: { jsx: { runtime: 'automatic', development: false } },
      define: {
        'process.env.NODE_ENV': '"production"',
        __VUE_OPTIONS_API__: 'false',
        __VUE_PROD_DEVTOOLS__: 'false',
        __VUE_PROD_HYDRATION_MISMATCH_DETAILS__: 'false',
      },
      build: { outDir, emptyOutDir: true, reportCompressedSize: false },
    }),
  );
  served = await serveFolder(outDir);
  context = await since('chromium launch', () =>
    chromium.launchPersistentContext(profile, { executablePath: CHROMIUM, headless: true, args: CHROMIUM_ARGS, deviceScaleFactor: 2, viewport: { width: 900, height: 1100 } }),
  );
  page = context.pages()[0] ?? (await context.newPage());
  recordPageProblems(page, errors);
  await since('page load', async () => {
    await page.goto(`${served!.url}?p=${P}`);
    await page.waitForFunction(() => window.__ready === true, undefined, { timeout: 15_000 }).catch((e: Error) => {
      throw new Error(`the page did not get ready: ${e.message}; errors: ${JSON.stringify(errors)}`);
    });
  });
}

/** Decodes PNGs in the page: per image, the fraction of dark pixels and of pixels differing from the first. */
async function compare(pngs: Buffer[]): Promise<Array<{ w: number; h: number; dark: number; differs: number }>> {
  return page.evaluate(async (b64s) => {
    const masks: Array<{ w: number; h: number; m: Uint8Array }> = [];
    for (const b of b64s) {
      const img = new Image();
      img.src = `data:image/png;base64,${b}`;
      await img.decode();
      const c = document.createElement('canvas');
      c.width = img.naturalWidth;
      c.height = img.naturalHeight;
      const g = c.getContext('2d')!;
      g.drawImage(img, 0, 0);
      const px = g.getImageData(0, 0, c.width, c.height).data;
      const m = new Uint8Array(c.width * c.height);
      for (let i = 0; i < m.length; i++) m[i] = 0.299 * px[4 * i] + 0.587 * px[4 * i + 1] + 0.114 * px[4 * i + 2] < 128 ? 1 : 0;
      masks.push({ w: c.width, h: c.height, m });
    }
    const ref = masks[0];
    return masks.map(({ w, h, m }) => {
      let dark = 0, differs = 0;
      for (let i = 0; i < m.length; i++) {
        dark += m[i];
        if (w === ref.w && h === ref.h && m[i] !== ref.m[i]) differs++;
      }
      return { w, h, dark: dark / m.length, differs: w === ref.w && h === ref.h ? differs / m.length : 1 };
    });
  }, pngs.map((p) => p.toString('base64')));
}

describeBrowser('components in headless Chromium', () => {
  beforeAll(async () => {
    try {
      await setUp();
    } catch (e) {
      setupError = e;
    }
  }, 90_000);

  afterAll(async () => {
    await context?.close();
    await served?.close();
    for (const t of temps) rmSync(t, { recursive: true, force: true });
    console.log(`e2e timings (ms): ${JSON.stringify(timings)}`);
  });

  test('the page renders 4 pictures per golden document and logs no errors', async () => {
    need();
    for (const name of NAMES) {
      for (const kind of KINDS) expect(await page.locator(`[data-doc="${name}"] [data-kind="${kind}"]`).count(), `${name} ${kind}`).toBe(1);
    }
    expect(errors).toEqual([]);
  });

  test('React and Vue <path d> equal pathAt(doc, p) computed in Node; view boxes agree', async () => {
    need();
    for (const name of NAMES) {
      const want = pathAt(docs[name], P, { intrinsic });
      const row = page.locator(`[data-doc="${name}"]`);
      expect(await row.locator('[data-kind="react-svg"] path').getAttribute('d'), `${name} React`).toBe(want);
      expect(await row.locator('[data-kind="vue-svg"] path').getAttribute('d'), `${name} Vue`).toBe(want);
      const vbR = await row.locator('[data-kind="react-svg"]').getAttribute('viewBox');
      expect(await row.locator('[data-kind="vue-svg"]').getAttribute('viewBox')).toBe(vbR);
    }
  });

  test('a stroke document is stroked in the browser: no fill, the frame\'s width, its caps and joins', async () => {
    need();
    const doc = docs['stroke-x-to-check'];
    const [w0, w1] = doc.stroke!.width;
    for (const kind of ['react-svg', 'vue-svg']) {
      const attrs = await page.locator(`[data-doc="stroke-x-to-check"] [data-kind="${kind}"] path`).evaluate((p) => {
        const cs = getComputedStyle(p);
        return { fill: cs.fill, width: p.getAttribute('stroke-width'), cap: cs.strokeLinecap, join: cs.strokeLinejoin };
      });
      expect(attrs.fill, kind).toBe('none');
      expect(Number(attrs.width), kind).toBeCloseTo((1 - P) * w0 + P * w1, 9);
      expect([attrs.cap, attrs.join], kind).toEqual([doc.stroke!.cap, doc.stroke!.join]);
    }
  });

  test('the canvases are not blank, are drawn at the device pixel ratio, and cover the same pixels as the SVG', async () => {
    need();
    const report: string[] = [];
    await since('screenshots', async () => {
      for (const name of NAMES) {
        const row = page.locator(`[data-doc="${name}"]`);
        const shots: Buffer[] = [];
        for (const kind of KINDS) {
          const shot = await row.locator(`[data-kind="${kind}"]`).screenshot();
          writeFileSync(join(SHOTS, `${name}-${kind}.png`), shot);
          shots.push(shot);
        }
        const [svg, vue, rc, vc] = await compare(shots);
        report.push(`${name}: dark ${KINDS.map((k, i) => `${k} ${[svg, vue, rc, vc][i].dark.toFixed(3)}`).join(', ')}; differ from svg ${[vue, rc, vc].map((r) => r.differs.toFixed(4)).join(' ')}`);
        expect(svg.w, 'screenshots are at 2 device pixels per CSS pixel').toBe(320);
        // A stroked document paints a thin band (open-wave: width 1 in a 100-unit box), a filled one an area.
        const least = docs[name].stroke ? 0.005 : 0.02;
        expect(svg.dark, `${name} svg is not blank`).toBeGreaterThan(least);
        expect(vue.differs, `${name} Vue svg = React svg (up to a few edge pixels)`).toBeLessThan(0.001);
        for (const [kind, r] of [['react-canvas', rc], ['vue-canvas', vc]] as const) {
          expect(r.dark, `${name} ${kind} is not blank`).toBeGreaterThan(least);
          expect(Math.abs(r.dark - svg.dark) / svg.dark, `${name} ${kind} dark fraction vs svg`).toBeLessThan(0.03);
          // Only antialiased edge pixels may land on the other side of the threshold.
          expect(r.differs, `${name} ${kind} pixels differing from the svg`).toBeLessThan(0.01);
        }
      }
    });
    console.log(report.join('\n'));
    const canvasW = await page.locator('[data-doc="glyph-o"] [data-kind="react-canvas"]').evaluate((c) => (c as HTMLCanvasElement).width);
    expect(canvasW).toBe(320);
  });

  test('a playing instance animates in the browser', async () => {
    need();
    const d0 = await page.locator('[data-kind="react-playing"] path').getAttribute('d');
    const p0 = await page.evaluate(() => window.__progress);
    await page.waitForTimeout(150);
    const d1 = await page.locator('[data-kind="react-playing"] path').getAttribute('d');
    const p1 = await page.evaluate(() => window.__progress);
    expect(await page.evaluate(() => window.__ended), 'a looping player never ends').toBeUndefined();
    expect(p1).not.toBe(p0);
    expect(d1).not.toBe(d0);
    expect(errors).toEqual([]);
  });

  test('a full-page screenshot is saved and not blank', async () => {
    need();
    const shot = await page.screenshot({ fullPage: true });
    writeFileSync(join(SHOTS, 'page.png'), shot);
    const [r] = await compare([shot]);
    expect(r.dark).toBeGreaterThan(0.01);
    expect(r.dark).toBeLessThan(0.9);
  });
});
