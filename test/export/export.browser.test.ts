// The exports played by the engines themselves, in headless Chromium, against the player's
// pathAt at the same times: CSS paused at a time (negative animation-delay, paused play state)
// read back with getComputedStyle(path).d; SMIL paused and seeked (pauseAnimations,
// setCurrentTime) read back the same way; Lottie played by lottie-web 5.13 (svg renderer,
// goToAndStop) read back from the <path d> it renders and mapped back to document units. At
// every keyframe the drawing must be pathAt's within rounding; halfway between keyframes within
// the export's tolerance (0.25 px). Those bounds are far below what a wrong keyframe time, a
// wrong tangent or a flipped axis would give (checked too, so the comparison can fail).
import { readFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import type { Page } from 'playwright-core';
import { readCss, readLottie, readSmil, sharedPage, shownPaths } from './engine-reads.js';
import { expect, test } from 'vitest';
import { toCssKeyframes, toLottie, toSmil, type Sampling } from '../../src/export/index.js';
import type { BlendDocumentV1 } from '../../src/format/types.js';
import { easings, pathAt } from '../../src/player/index.js';
import { intrinsic } from '../../src/player/intrinsic.js';
import { describeBrowser } from '../helpers/browser.js';
import { frameDistance, mapPoints, subpaths, type Subpath } from './path-compare.js';

const dir = resolve(import.meta.dirname, '../fixtures/format/v1');
const NAMES = ['glyph-B-to-D', 'glyph-o', 'icon-lock', 'open-wave', 'square-to-circle', 'stroke-x-to-check'];
const docs = Object.fromEntries(NAMES.map((n) => [n, JSON.parse(readFileSync(join(dir, `${n}.json`), 'utf8')) as BlendDocumentV1]));

/** At a keyframe: pathAt's numbers, up to the browser's single-precision storage of path data. */
const AT_KEY = 2e-3;
/** Between keyframes: the export's tolerance (0.25 px at 1 unit = 1 px), plus the same rounding. */
const BETWEEN = 0.25 * 1.05 + AT_KEY;

/** What a page reads back at one time: every path's d, whether it is shown, its stroke width. */
interface Read { d: string; shown: boolean; width: number }

/** The times to check: every keyframe, and halfway between neighbours. */
function times(s: Sampling): Array<{ s: number; key: boolean }> {
  const ks = s.keyframes.map((k) => k.s);
  return [...ks.map((x) => ({ s: x, key: true })), ...ks.slice(1).map((x, i) => ({ s: (ks[i] + x) / 2, key: false }))];
}

/** The player's drawing at document time t: its subpaths, and its stroke width. */
function truth(doc: BlendDocumentV1, t: number): { paths: Subpath[]; width: number } {
  const w = doc.stroke ? (1 - t) * doc.stroke.width[0] + t * doc.stroke.width[1] : NaN;
  return { paths: subpaths(pathAt(doc, t, { intrinsic })), width: w };
}

describeBrowser('exports played in Chromium match pathAt', () => {
  let page: Page;
  sharedPage('the export browser tests', (p) => { page = p; });

  /** Checks one read-back against the player at document time t (mapped: document → output). */
  function check(doc: BlendDocumentV1, t: number, read: Read[], tol: number, label: string, map = (x: number, y: number): [number, number] => [x, y], unit = 1) {
    const want = truth(doc, t);
    const got = shownPaths(read);
    expect(frameDistance(mapPoints(want.paths, map), got), label).toBeLessThanOrEqual(tol * unit);
    // A stroke document hides what the player leaves out (a point would show as a dot with round caps).
    if (doc.stroke) expect(read.filter((x) => x.shown), `${label}: shown strokes`).toHaveLength(want.paths.length);
    if (doc.stroke) for (const r of read.filter((x) => x.shown)) expect(Math.abs(r.width - want.width * unit), `${label}: stroke width`).toBeLessThanOrEqual(tol * unit);
  }

  for (const n of NAMES) {
    test(`CSS keyframes, ${n}: at every keyframe pathAt's frame, between them within 0.25 px, hidden where the player draws nothing`, async () => {
      const doc = docs[n];
      const r = toCssKeyframes(doc, { duration: 1000 });
      const ts = times(r.sampling);
      const reads = await readCss(page, r.svg, 1000, ts.map((x) => x.s));
      ts.forEach(({ s, key }, i) => check(doc, s, reads[i], key ? AT_KEY : BETWEEN, `${n} at s = ${s}`));
    });
  }

  test('CSS keyframes with easeInOut sampled in: still pathAt at eased times, the second run backwards', async () => {
    const doc = docs['glyph-o'];
    const r = toCssKeyframes(doc, { duration: 800, easing: 'easeInOut' });
    const ts = times(r.sampling);
    // The second run (alternate) at 800 + (1 − s)·800 ms shows progress s again.
    const reads = await readCss(page, r.svg, 800, [...ts.map((x) => x.s), ...ts.map((x) => 2 - x.s)]);
    ts.forEach(({ s, key }, i) => {
      check(doc, easings.easeInOut(s), reads[i], key ? AT_KEY : BETWEEN, `eased at s = ${s}`);
      check(doc, easings.easeInOut(s), reads[ts.length + i], key ? AT_KEY : BETWEEN, `eased, backwards, at s = ${s}`);
    });
  });

  test('the comparison can fail: a keyframe time off by 0.01, or a linear timing instead of the sampled easing, are far outside the bounds', async () => {
    const doc = docs['square-to-circle'];
    const r = toCssKeyframes(doc, { easing: 'easeInOut' });
    const keys = r.sampling.keyframes.filter((k) => k.s > 0.1 && k.s < 0.9);
    expect(keys.length).toBeGreaterThan(2);
    const reads = await readCss(page, r.svg, 1000, keys.map((k) => k.s));
    const d = (t: number, read: Read[]) => frameDistance(truth(doc, t).paths, shownPaths(read));
    keys.forEach((k, i) => {
      expect(d(k.t, reads[i])).toBeLessThanOrEqual(AT_KEY);
      expect(d(k.t + 0.01, reads[i])).toBeGreaterThan(10 * AT_KEY); // the keyframe a little late
      expect(d(k.t - 0.01, reads[i])).toBeGreaterThan(10 * AT_KEY);
      if (Math.abs(k.s - 0.5) > 0.05) expect(d(k.s, reads[i])).toBeGreaterThan(4 * BETWEEN); // linear timing: the wrong frame
    });
  });

  for (const n of NAMES) {
    test(`SMIL, ${n}: seeked to every keyframe pathAt's frame, between them within 0.25 px, on the way there and back`, async () => {
      const doc = docs[n];
      const r = toSmil(doc, { duration: 1000 });
      const ts = times(r.sampling);
      // One cycle is there (0 … 1 s) and back (1 … 2 s); progress s is at s and at 2 − s seconds.
      const reads = (await readSmil(page, r.svg, [...ts.map((x) => x.s), ...ts.map((x) => 2 - x.s)])).map((x) => x.paths);
      ts.forEach(({ s, key }, i) => {
        check(doc, s, reads[i], key ? AT_KEY : BETWEEN, `${n} at ${s} s`);
        // At the exact switch of a held visibility on the way back the engine may show either side: skip that instant.
        const atSwitch = r.sampling.hidden.some((h) => (h.from !== null && Math.abs(s - h.from) < 1e-6) || (h.until !== null && Math.abs(s - h.until) < 1e-6));
        if (!atSwitch) check(doc, s, reads[ts.length + i], key ? AT_KEY : BETWEEN, `${n} at ${2 - s} s (back)`);
      });
    });
  }

  for (const n of NAMES) {
    test(`Lottie in lottie-web, ${n}: at every keyframe pathAt's frame mapped into the canvas, between them within 0.25 px`, async () => {
      const doc = docs[n];
      const r = toLottie(doc, { duration: 1000, frameRate: 60 });
      const a = r.animation as { w: number; h: number; op: number };
      const ts = times(r.sampling);
      const reads = await readLottie(page, r.animation, a.w, a.h, [...ts.map((x) => x.s * 60), ...ts.map((x) => (2 - x.s) * 60)]);
      const { x0, y0, scale } = r.mapping;
      const map = (x: number, y: number): [number, number] => [(x - x0) * scale, (y - y0) * scale];
      ts.forEach(({ s, key }, i) => {
        check(doc, s, reads[i], key ? AT_KEY : BETWEEN, `${n} at frame ${s * 60}`, map, scale);
        const atSwitch = r.sampling.hidden.some((h) => (h.from !== null && Math.abs(s - h.from) < 1e-6) || (h.until !== null && Math.abs(s - h.until) < 1e-6));
        if (!atSwitch) check(doc, s, reads[ts.length + i], key ? AT_KEY : BETWEEN, `${n} at frame ${(2 - s) * 60} (back)`, map, scale);
      });
    });
  }

  test('Lottie at twice the size; and the comparison can fail: a flipped y axis or a wrong tangent are far outside the bounds', async () => {
    const doc = docs['glyph-o'];
    const r = toLottie(doc, { width: 996, frames: 3, alternate: false });
    const a = r.animation as { w: number; h: number };
    const [read] = await readLottie(page, r.animation, a.w, a.h, [30]);
    const { x0, y0, scale } = r.mapping;
    expect(scale).toBeCloseTo(2, 12);
    const want = truth(doc, 0.5).paths;
    const map = (x: number, y: number): [number, number] => [(x - x0) * scale, (y - y0) * scale];
    const got = shownPaths(read);
    expect(frameDistance(mapPoints(want, map), got)).toBeLessThanOrEqual(AT_KEY * scale);
    const flipped = mapPoints(want, (x, y) => [(x - x0) * scale, a.h - (y - y0) * scale]);
    expect(frameDistance(flipped, got)).toBeGreaterThan(10 * BETWEEN * scale);
    // A tangent taken as absolute instead of relative to its vertex: one control point moved by that vertex.
    const bent = mapPoints(want, map).map((p, i) => (i === 0 ? { ...p, pts: p.pts.map((v, k) => (k === 2 ? v + p.pts[0] : k === 3 ? v + p.pts[1] : v)) } : p));
    expect(frameDistance(bent, got)).toBeGreaterThan(10 * BETWEEN * scale);
  });
});
