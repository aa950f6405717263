// The animation-library recipes (examples/snippets/recipe-*) in headless Chromium: a Vite build of
// test/fixtures/recipes-page mounts every recipe on an <svg> of its own, each driving the golden
// document glyph-B-to-D. For every library the path's d must equal pathAt(doc, t) computed here in
// Node, for the t that library reports: after seeking it with its own API (GSAP progress(p),
// anime.js seek(ms), Svelte's Tween set(p, { duration: 0 }), Motion's MotionValue.set,
// react-spring's SpringValue.set), in every animation frame of a run the library plays itself
// (started by a hover, a click, a prop or its own start call), and at the end of the run, which
// must be pathAt(doc, 1) (and pathAt(doc, 0) on the way back). Nothing may log an error.
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { eases } from 'animejs';
import { gsap } from 'gsap';
import { chromium, type Browser, type Page } from 'playwright-core';
import { compile } from 'svelte/compiler';
import { build, type Plugin } from 'vite';
import { afterAll, beforeAll, expect, test } from 'vitest';
import type { BlendDocumentV1 } from '../../src/format/types.js';
import { pathAt } from '../../src/player/index.js';
import type { Probe, Run, Sample } from '../fixtures/recipes-page/main.js';
import { CHROMIUM, CHROMIUM_ARGS, describeBrowser, recordPageProblems, requireChromium, serveFolder, type ServedFolder } from '../helpers/browser.js';

const repo = resolve(import.meta.dirname, '../..');
const pageDir = resolve(repo, 'test/fixtures/recipes-page');
const doc = JSON.parse(readFileSync(resolve(repo, 'test/fixtures/format/v1/glyph-B-to-D.json'), 'utf8')) as BlendDocumentV1;
const START = pathAt(doc, 0);
const END = pathAt(doc, 1);
const SEEKS = [0.2, 0.5, 0.85, 1, 0];

/** Compiles .svelte files for the browser (the recipes page has two), as a Svelte app's bundler would. */
const svelte: Plugin = {
  name: 'recipes-page-svelte',
  transform(code, id) {
    if (!id.endsWith('.svelte')) return null;
    const { js } = compile(code, { filename: id, generate: 'client', dev: false });
    return { code: js.code, map: js.map };
  },
};

describeBrowser('animation-library recipes in headless Chromium', () => {
  const errors: string[] = [];
  const frameCounts: string[] = [];
  const temps: string[] = [];
  let served: ServedFolder | undefined;
  let browser: Browser | undefined;
  let page: Page;

  beforeAll(async () => {
    requireChromium('the recipes page test');
    const outDir = mkdtempSync(join(tmpdir(), 'shapeblend-recipes-'));
    temps.push(outDir);
    await build({
      root: pageDir,
      configFile: false,
      logLevel: 'warn',
      base: './',
      mode: 'production',
      plugins: [svelte],
      // The recipes import 'shapeblend/player' as a user would; here it is this checkout's source.
      resolve: { alias: [{ find: /^shapeblend\/player$/, replacement: resolve(repo, 'src/player/index.ts') }] },
      oxc: { jsx: { runtime: 'automatic', development: false } },
      define: { 'process.env.NODE_ENV': '"production"' },
      build: {
        outDir,
        emptyOutDir: true,
        reportCompressedSize: false,
        chunkSizeWarningLimit: 2000,
        // Motion's modules start with 'use client' (for React Server Components), which a client bundle drops.
        rollupOptions: { onwarn: (w, warn) => (w.code === 'MODULE_LEVEL_DIRECTIVE' ? undefined : warn(w)) },
      },
    });
    served = await serveFolder(outDir);
    browser = await chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_ARGS, headless: true });
    page = await browser.newPage({ viewport: { width: 700, height: 1400 } });
    recordPageProblems(page, errors, { warnings: true });
    await page.goto(served.url);
    await page.waitForFunction(() => window.__ready === true, undefined, { timeout: 15_000 }).catch((e: Error) => {
      throw new Error(`the recipes page did not get ready: ${e.message}; errors: ${JSON.stringify(errors)}`);
    });
  }, 120_000);

  afterAll(async () => {
    await browser?.close();
    await served?.close();
    for (const t of temps) rmSync(t, { recursive: true, force: true });
    console.log(`recipe runs, frames sampled: ${frameCounts.join(', ')}`);
  });

  const read = (name: string): Promise<Sample> => page.evaluate((n) => window.__recipes![n].read(), name);
  const seek = (name: string, p: number): Promise<Sample> =>
    page.evaluate(async ([n, q]) => {
      const probe = window.__recipes![n];
      await probe.seek!(q);
      return probe.read();
    }, [name, p] as const);
  /** Follows a run towards `to`: arms the probe, starts the run (`trigger`, or the probe's own start), waits for the library's end. */
  async function run(name: string, to: 0 | 1, trigger?: () => Promise<void>): Promise<Run> {
    await page.evaluate(([n, k]) => {
      const probe: Probe = window.__recipes![n];
      probe.watch(k);
    }, [name, to] as const);
    if (trigger) await trigger();
    else await page.evaluate(([n, k]) => window.__recipes![n].start!(k), [name, to] as const);
    return page.evaluate((n) => window.__recipes![n].ended!, name);
  }
  /** Every sampled frame of a run draws pathAt(doc, t) at the library's t; some are strictly in between. */
  function checkRun(name: string, r: Run, to: 0 | 1): void {
    frameCounts.push(`${name} → ${to}: ${r.samples.length}`);
    const inside = r.samples.filter((s) => s.t > 0 && s.t < 1);
    expect(inside.length, `${name}: frames strictly between the ends`).toBeGreaterThanOrEqual(2);
    for (const s of r.samples) expect(s.d, `${name} at t = ${s.t}`).toBe(pathAt(doc, s.t));
    expect(r.final.t, `${name}: the library's t at the end`).toBe(to);
    expect(r.final.d, `${name}: the last frame`).toBe(to === 1 ? END : START);
  }
  /** A run whose t the recipe keeps to itself: it passes through in-between frames and ends on the end's frame. */
  function checkOpaqueRun(name: string, r: Run, to: 0 | 1): void {
    frameCounts.push(`${name} → ${to}: ${r.samples.length}`);
    const between = r.samples.filter((s) => s.d !== START && s.d !== END);
    expect(between.length, `${name}: in-between frames`).toBeGreaterThanOrEqual(2);
    for (const s of between) expect(s.d, `${name}: a frame is path data`).toMatch(/^M[-\d. MCZ]+$/);
    expect(r.final.d, `${name}: the last frame`).toBe(to === 1 ? END : START);
  }

  test('every recipe is mounted and draws pathAt(doc, t) at the t its library reports', async () => {
    const names = await page.evaluate(() => Object.keys(window.__recipes!));
    expect(names.sort()).toEqual(['anime', 'anime-autoplay', 'gsap', 'motion', 'motion-toggle', 'react-spring', 'react-spring-toggle', 'svelte', 'svelte-component']);
    for (const name of names) {
      const s = await read(name);
      if (Number.isNaN(s.t)) expect(s.d, name).toBe(START);
      else expect(s.d, `${name} at t = ${s.t}`).toBe(pathAt(doc, s.t));
    }
    expect(errors).toEqual([]);
  });

  test('seeking with each library\'s own API draws pathAt(doc, t) at the t it reports', async () => {
    const ease: Record<string, (p: number) => number> = {
      gsap: gsap.parseEase('power2.inOut'),
      anime: eases.inOutQuad,
      svelte: (p) => p,
      motion: (p) => p,
      'react-spring': (p) => p,
    };
    for (const [name, f] of Object.entries(ease)) {
      const seen = new Set<string | null>();
      for (const p of SEEKS) {
        const s = await seek(name, p);
        expect(s.t, `${name}: t after seeking to ${p}`).toBeCloseTo(f(p), 9);
        expect(s.d, `${name} seeked to ${p} (t = ${s.t})`).toBe(pathAt(doc, s.t));
        seen.add(s.d);
      }
      expect(seen.size, `${name}: distinct frames over ${SEEKS.length} seeks`).toBe(SEEKS.length);
    }
    expect(errors).toEqual([]);
  });

  test('GSAP: hovering plays the tween to pathAt(doc, 1), leaving reverses it to pathAt(doc, 0)', async () => {
    await seek('gsap', 0);
    const svg = page.locator('[data-recipe="gsap"] svg');
    checkRun('gsap', await run('gsap', 1, () => svg.hover()), 1);
    checkRun('gsap', await run('gsap', 0, () => page.mouse.move(690, 1390)), 0);
    expect(errors).toEqual([]);
  });

  test('anime.js: play() ends on pathAt(doc, 1), reverse() on pathAt(doc, 0), an autoplaying one on pathAt(doc, 1)', async () => {
    await seek('anime', 0);
    checkRun('anime', await run('anime', 1), 1);
    checkRun('anime', await run('anime', 0), 0);
    await page.evaluate(() => window.__recipes!['anime-autoplay'].watch(1));
    const auto = await page.evaluate(() => window.__recipes!['anime-autoplay'].ended!);
    for (const s of auto.samples) expect(s.d, `anime-autoplay at t = ${s.t}`).toBe(pathAt(doc, s.t));
    expect([auto.final.t, auto.final.d]).toEqual([1, END]);
    expect(errors).toEqual([]);
  });

  test('Svelte (plain TypeScript): each click tweens to the other end', async () => {
    await seek('svelte', 0);
    const svg = page.locator('[data-recipe="svelte"] svg');
    checkRun('svelte', await run('svelte', 1, () => svg.click()), 1);
    checkRun('svelte', await run('svelte', 0, () => svg.click()), 0);
    expect(errors).toEqual([]);
  });

  test('Svelte component: its Tween follows the `on` prop there and back', async () => {
    checkRun('svelte-component', await run('svelte-component', 1), 1);
    checkRun('svelte-component', await run('svelte-component', 0), 0);
    expect(errors).toEqual([]);
  });

  test('Motion: animate() on the MotionValue, and MorphToggle switched on and off', async () => {
    await seek('motion', 0);
    checkRun('motion', await run('motion', 1), 1);
    checkRun('motion', await run('motion', 0), 0);
    checkOpaqueRun('motion-toggle', await run('motion-toggle', 1), 1);
    checkOpaqueRun('motion-toggle', await run('motion-toggle', 0), 0);
    expect(errors).toEqual([]);
  });

  test('react-spring: start() on the SpringValue, and MorphToggle switched on and off', async () => {
    await seek('react-spring', 0);
    checkRun('react-spring', await run('react-spring', 1), 1);
    checkRun('react-spring', await run('react-spring', 0), 0);
    checkOpaqueRun('react-spring-toggle', await run('react-spring-toggle', 1), 1);
    checkOpaqueRun('react-spring-toggle', await run('react-spring-toggle', 0), 0);
    expect(errors).toEqual([]);
  });
});
