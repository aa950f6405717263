// Test helpers of the browser export suites: a CSS export paused at a delay, and a Lottie export
// played with lottie-web (svg renderer), each read back path by path.
import { createRequire } from 'node:module';
import { chromium, type Browser, type Page } from 'playwright-core';
import { afterAll, beforeAll } from 'vitest';
import { CHROMIUM, CHROMIUM_ARGS, requireChromium } from '../helpers/browser.js';
import { subpaths, type Subpath } from './path-compare.js';

/** lottie-web's svg player, as installed. */
export const LOTTIE = createRequire(import.meta.url).resolve('lottie-web/build/player/lottie_svg.min.js');

/** A rendered path: its data, whether it shows (no ancestor at opacity 0 or display none), its stroke width (NaN if none). */
export interface LottieRead { d: string; shown: boolean; width: number }

/** Loads `animation` on a w × h stage and reads its paths at each frame (goToAndStop, frames). */
export async function readLottie(page: Page, animation: unknown, w: number, h: number, frames: number[]): Promise<LottieRead[][]> {
  await page.setContent(`<!doctype html><html><body style="margin:0"><div id="stage" style="width:${w}px;height:${h}px"></div></body></html>`);
  await page.addScriptTag({ path: LOTTIE });
  return page.evaluate(({ animation, frames }) => {
    const stage = document.getElementById('stage')!;
    const anim = (window as any).lottie.loadAnimation({ container: stage, renderer: 'svg', loop: false, autoplay: false, animationData: animation });
    return frames.map((f) => {
      anim.goToAndStop(f, true);
      return [...stage.querySelectorAll('path')].map((p) => {
        let shown = true;
        for (let e: Element | null = p; e && e !== stage; e = e.parentElement) if (e.getAttribute('opacity') === '0' || (e as SVGElement).style?.display === 'none') shown = false;
        return { d: p.getAttribute('d') ?? '', shown, width: Number(p.getAttribute('stroke-width') ?? NaN) };
      });
    });
  }, { animation, frames });
}

/** Loads the CSS export and reads every path at each progress s (paused at −s·duration). */
export async function readCss(page: Page, svg: string, duration: number, at: number[]): Promise<LottieRead[][]> {
  // Paused from the start, so that an animation's own time stays 0 and the delay alone sets its progress.
  await page.setContent(`<!doctype html><html><head><style>path { animation-play-state: paused !important; }</style></head><body style="margin:0">${svg}</body></html>`);
  return page.evaluate(({ at, duration }) => at.map((s) => [...document.querySelectorAll('path')].map((p) => {
    p.style.animationDelay = `${-s * duration}ms`;
    const cs = getComputedStyle(p);
    return { d: cs.d, shown: cs.visibility !== 'hidden', width: parseFloat(cs.strokeWidth) };
  })), { at, duration });
}

/**
 * Registers hooks that launch Chromium (Debian's, see test/helpers/browser.ts) with one page for
 * the suite, handed to `use`, and close it after the suite.
 */
export function sharedPage(what: string, use: (page: Page) => void): void {
  let browser: Browser | undefined;
  beforeAll(async () => {
    requireChromium(what);
    browser = await chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_ARGS, headless: true });
    use(await browser.newPage());
  }, 60_000);
  afterAll(async () => {
    await browser?.close();
  });
}

/** A read-back's shown drawing (hidden paths dropped), as subpaths. */
export const shownPaths = (r: ReadonlyArray<{ d: string; shown: boolean }>): Subpath[] => r.filter((x) => x.shown).flatMap((x) => subpaths(x.d));

/**
 * Loads the SMIL export and reads every path at each time in seconds (animations paused, seeked),
 * with the time the document then reports: Chromium's SMIL clock counts whole microseconds (a seek
 * to 0.1234567891 s lands at 0.123456 s), so that is the time to compare at.
 */
export async function readSmil(page: Page, svg: string, seconds: number[]): Promise<Array<{ at: number; paths: LottieRead[] }>> {
  await page.setContent(`<!doctype html><html><body style="margin:0">${svg}</body></html>`);
  return page.evaluate((seconds) => {
    const root = document.querySelector('svg')!;
    root.pauseAnimations();
    return seconds.map((t) => {
      root.setCurrentTime(t);
      return {
        at: root.getCurrentTime(),
        paths: [...document.querySelectorAll('path')].map((p) => {
          const cs = getComputedStyle(p);
          return { d: cs.d, shown: cs.visibility !== 'hidden', width: parseFloat(cs.strokeWidth) };
        }),
      };
    });
  }, seconds);
}
