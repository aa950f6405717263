// GSAP's MorphSVGPlugin as a peer of the benchmarks: the public `gsap` package (3.13 and later
// ship the plugin under GSAP's standard no-charge licence), run in Node under a jsdom DOM. The
// morph is a tween of an SVG <path>'s `d` with `shapeIndex: 'auto'` (GSAP's own start-point
// matching); a frame is read back as the attribute GSAP writes at that progress.
import { JSDOM } from 'jsdom';
import { timeMs } from './harness.js';

const dom = new JSDOM('<!doctype html><html><body><svg xmlns="http://www.w3.org/2000/svg"></svg></body></html>');
const g = globalThis as Record<string, unknown>;
// What GSAP looks for when it loads and whenever it renders. They are there only while GSAP
// runs (withDom): flubber, which runs in the same process, takes another code path when it
// sees a `document`.
const DOM_GLOBALS = ['window', 'document', 'navigator', 'Element', 'SVGElement', 'HTMLElement', 'getComputedStyle'].filter((k) => !(k in g));
function withDom<T>(fn: () => T): T {
  for (const k of DOM_GLOBALS) g[k] = k === 'window' ? dom.window : (dom.window as unknown as Record<string, unknown>)[k];
  try {
    return fn();
  } finally {
    for (const k of DOM_GLOBALS) delete g[k];
  }
}
for (const k of DOM_GLOBALS) g[k] = k === 'window' ? dom.window : (dom.window as unknown as Record<string, unknown>)[k];
const { gsap } = await import('gsap');
const { MorphSVGPlugin } = await import('gsap/MorphSVGPlugin.js');
gsap.registerPlugin(MorphSVGPlugin);
for (const k of DOM_GLOBALS) delete g[k];
const svg = dom.window.document.querySelector('svg')!;

/** The installed gsap version (read from the library). */
export const GSAP_VERSION: string = gsap.version;

/** A GSAP morph of `from` into `to`: `at(t)` is the path data at progress t; `kill()` frees it. */
export function gsapMorph(from: string, to: string): { at(t: number): string; kill(): void } {
  const el = dom.window.document.createElementNS('http://www.w3.org/2000/svg', 'path');
  el.setAttribute('d', from);
  svg.appendChild(el);
  const tween = withDom(() => gsap.to(el, { morphSVG: { shape: to, shapeIndex: 'auto' }, duration: 1, ease: 'none', paused: true, immediateRender: false }));
  return {
    at: (t: number) => withDom(() => {
      tween.progress(t);
      return el.getAttribute('d') ?? '';
    }),
    kill() {
      withDom(() => tween.kill());
      el.remove();
    },
  };
}

/**
 * GSAP's preparation of a morph, timed as every bench reports it: the tween's creation and first
 * render (median of `runs` after `warmup`), and the last morph made, for its frames (the caller
 * kills it).
 */
export function timedGsapMorph(from: string, to: string, runs: number, warmup: number): { prepMs: number; morph: ReturnType<typeof gsapMorph> } {
  let m = gsapMorph(from, to);
  m.at(0.5);
  const prepMs = timeMs(() => {
    m.kill();
    m = gsapMorph(from, to);
    m.at(0.01);
  }, runs, warmup);
  return { prepMs, morph: m };
}
