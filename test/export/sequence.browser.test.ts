// Sequences (blendSequence) exported and played by the engines themselves in headless Chromium,
// against the sequence player (sequencePathAt) with the same per-step timing: CSS paused at a
// run's progress (negative animation-delay) and SMIL seeked (setCurrentTime), both read back with
// getComputedStyle(path).d and visibility; Lottie played by lottie-web (svg renderer,
// goToAndStop) read back from its <path d> and mapped back to document units. At keyframes within
// rounding of the player's frame, between them and beside every junction within 0.25 px, the
// junction keyframe and the two sides of every junction the same ink within 0.25 px, and a
// stroke sequence's slots shown exactly where the player draws them (sequence-check.ts). The
// patterns are export.browser.test.ts's; the suite is skipped without Chromium unless CI is set.
import type { Page } from 'playwright-core';
import { readCss, readLottie, readSmil, sharedPage, shownPaths } from './engine-reads.js';
import { afterAll, expect, test } from 'vitest';
import { toCssKeyframes, toLottie, toSmil } from '../../src/export/index.js';
import { describeBrowser } from '../helpers/browser.js';
import { subpaths, type Subpath } from './path-compare.js';
import { cases, checkEngine, checkTimes, junctions, measured, switchesOf, type Drawn } from './sequence-check.js';

/**
 * How far the engines' written times may be from a keyframe's, as a share of the run: CSS
 * percentages have 6 decimals (1e-8 of the run), SMIL key times 9 (of a cycle twice the run),
 * Lottie frames 6 (of ~100 frames): 1e-8 with room.
 */
const ROUNDED = 1e-8;

/** What a page reads back at one time: every path's d and whether it is shown. */
interface Read { d: string; shown: boolean }

describeBrowser('sequences played in Chromium match the sequence player', () => {
  let page: Page;
  sharedPage('the sequence browser tests', (p) => { page = p; });

  afterAll(() => {
    // SEQUENCE_REPORT=1 npx vitest run test/export/sequence.browser.test.ts prints the largest deviations.
    if (process.env.SEQUENCE_REPORT) console.log(JSON.stringify(measured, null, 1));
  });

  /** The times checkEngine asks for, read in one page load: a lookup from progress to drawing. */
  const lookup = (times: number[], reads: Array<Subpath[] | Drawn>) => {
    const m = new Map(times.map((s, i) => [s, reads[i]]));
    return (s: number) => {
      const d = m.get(s);
      if (!d) throw new Error(`no read-back at s = ${s}`);
      return d;
    };
  };
  /** checkTimes and the two sides of every junction that checkEngine draws for the jump. */
  const allTimes = (s: Parameters<typeof checkTimes>[0], rounded = ROUNDED) => [...new Set([...checkTimes(s, rounded).map((w) => w.s), ...junctions(s).flatMap((j) => [j - 1e-4, j + 2e-6, j + 1e-4])])];

  for (const c of cases()) {
    test(`CSS keyframes, ${c.name}: the player's frames at keyframes, within 0.25 px between and beside the junctions, no jump`, async () => {
      const r = toCssKeyframes(c.seq, { steps: c.steps, width: c.width });
      const D = c.steps.reduce((a, x) => a + x.duration, 0);
      expect(r.css).toContain(`${D}ms linear`);
      const at = allTimes(r.sampling);
      const reads = await readCss(page, r.svg, D, at);
      checkEngine(`CSS: ${c.name}`, c, r.sampling, lookup(at, reads.map(shownPaths)), checkTimes(r.sampling, ROUNDED), switchesOf(r.sampling), ROUNDED);
    });

    test(`SMIL, ${c.name}: seeked, the same checks on the way there and back`, async () => {
      const r = toSmil(c.seq, { steps: c.steps, width: c.width });
      const D = c.steps.reduce((a, x) => a + x.duration, 0) / 1000;
      // One cycle is there (0 … D) and back (D … 2D): progress s at s·D and at (2 − s)·D seconds.
      // The clock's microsecond is the rounding of this engine's times.
      const rounded = 1e-6 / D;
      const at = allTimes(r.sampling, rounded);
      const there = await readSmil(page, r.svg, at.map((s) => s * D));
      checkEngine(`SMIL: ${c.name}`, c, r.sampling, lookup(at, there.map((x) => ({ s: x.at / D, d: shownPaths(x.paths) }))), checkTimes(r.sampling, rounded), switchesOf(r.sampling), rounded);
      const back = await readSmil(page, r.svg, at.map((s) => (2 - s) * D));
      checkEngine(`SMIL back: ${c.name}`, c, r.sampling, lookup(at, back.map((x) => ({ s: 2 - x.at / D, d: shownPaths(x.paths) }))), checkTimes(r.sampling, rounded), switchesOf(r.sampling), rounded);
    });

    test(`Lottie in lottie-web, ${c.name}: the same checks, mapped back from the canvas`, async () => {
      const r = toLottie(c.seq, { steps: c.steps, width: c.width, frameRate: 60, alternate: false });
      const a = r.animation as { w: number; h: number; op: number };
      const at = allTimes(r.sampling);
      const reads = await readLottie(page, r.animation, a.w, a.h, at.map((s) => s * a.op));
      const { x0, y0, scale } = r.mapping;
      const toDoc = (d: Subpath[]) => d.map((p) => ({ ...p, pts: p.pts.map((v, m) => v / scale + (m % 2 ? y0 : x0)) }));
      checkEngine(`Lottie: ${c.name}`, c, r.sampling, lookup(at, reads.map((x) => toDoc(shownPaths(x)))), checkTimes(r.sampling, ROUNDED), switchesOf(r.sampling), ROUNDED);
    });
  }
});
