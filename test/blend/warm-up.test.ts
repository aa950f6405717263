// warmUp(): one blend of a tiny built-in pair before an app's first real blend(). What it must
// run (the guard's ink path, not only the search) and what it must not do (change any result).
import { BAND_CHANGE } from '../../src/blend/quality-guard.js';
import { describe, expect, test, vi } from 'vitest';
import { blend } from '../../src/blend/blend.js';
import { WARM_UP_PAIR } from '../../src/blend/warm-up.js';
import { courier, glyph, iconPathData, ICON_PAIRS, tinos } from '../helpers/fixtures.js';

/** A fresh instance of the package root: its modules evaluated anew, no state of earlier blends. */
async function freshRoot(): Promise<typeof import('../../src/index.js')> {
  vi.resetModules();
  return import('../../src/index.js');
}

/** The inputs compared: a glyph pair of the cold-start benchmark's kind and an icon pair (mdi/lock → bi/lock-fill). */
const [iconFrom, iconTo] = ICON_PAIRS[2];
const PAIRS: Array<[string, string]> = [
  [glyph(courier, 'o'), glyph(tinos, 'o')],
  [iconPathData(iconFrom), iconPathData(iconTo)],
];

describe('warmUp', () => {
  test('its built-in pair runs the whole guard: the analysis, the ink judgement with its line weight, the common ink laid still, and the centre lines', () => {
    const doc = blend(WARM_UP_PAIR.from, WARM_UP_PAIR.to, WARM_UP_PAIR.options);
    const q = doc.quality!;
    // Clean from the start (both screening passes of the analysis ran), then the ink step; the
    // two rings only overlap, so the still fragments of their common ink send them to their
    // centre lines (band-blend.ts wantsBands), which are read and blended as strokes.
    expect(q.clean).toBe(true);
    expect(q.tried.map((t) => t.change)).toEqual(['shared ink kept still', BAND_CHANGE]);
    expect(q.chosen).toBe(BAND_CHANGE);
    expect(doc.stroke).toBeDefined();
    // The ink was judged on band-like ends: the line weight was measured.
    expect(q.ink?.sharedKept).toBeGreaterThan(0.9);
    expect(typeof q.ink?.weightDrift).toBe('number');
    // Each end is one square band (an outline and its hole): one closed centre line.
    expect(doc.contours).toHaveLength(1);
    expect(doc.contours[0].closed).toBe(true);
  });

  test('warm-up changes no result: blends after warmUp() are the JSON of blends in a fresh instance without it', async () => {
    const cold = await freshRoot();
    const without = PAIRS.map(([a, b]) => JSON.stringify(cold.blend(a, b)));
    const warm = await freshRoot();
    expect(warm.warmUp()).toBeUndefined();
    const after = PAIRS.map(([a, b]) => JSON.stringify(warm.blend(a, b)));
    expect(after).toEqual(without);
  });

  test('a warm-up between blends of one instance changes neither, and its own document is the same on every run', async () => {
    const root = await freshRoot();
    const [a, b] = PAIRS[0];
    const before = JSON.stringify(root.blend(a, b));
    const own = JSON.stringify(root.blend(WARM_UP_PAIR.from, WARM_UP_PAIR.to, WARM_UP_PAIR.options));
    root.warmUp();
    expect(JSON.stringify(root.blend(a, b))).toBe(before);
    expect(JSON.stringify(root.blend(WARM_UP_PAIR.from, WARM_UP_PAIR.to, WARM_UP_PAIR.options))).toBe(own);
  });
});
