// The quality guard: alternatives only when the least-work blend crosses or collapses.
import { describe, expect, test } from 'vitest';
import { analyzeBlend } from '../../src/analyze/analyze-blend.js';
import { blend } from '../../src/blend/blend.js';
import { courier, glyph, iconPathData, tinos } from '../helpers/fixtures.js';

describe('blend() quality guard', () => {
  test('a clean least-work blend is kept as it is, with its check recorded', () => {
    const doc = blend(glyph(courier, 'o'), glyph(tinos, 'o'));
    expect(doc.quality).toMatchObject({ clean: true, holesKeepWinding: true, tried: [], chosen: null });
    expect(doc.options.guard).toBe(true);
    const { quality, ...rest } = doc;
    const unguarded = blend(glyph(courier, 'o'), glyph(tinos, 'o'), { guard: false });
    expect(unguarded.quality).toBeUndefined();
    expect(JSON.stringify({ ...rest, options: { ...rest.options, guard: false } })).toBe(JSON.stringify(unguarded));
  });

  test('an unclean blend gets alternatives tried in order; a chosen one is clean, or the most orderly found', () => {
    const PRESETS = ['soft knots at half the spacing', 'travel c_t = 2', 'kink c_k = 1', 'stretch c_s = 4', 'intrinsic vertex path'];
    const crossingFrames = (a: ReturnType<typeof analyzeBlend>) => a.frames.filter((f) => !f.clean).length;
    for (const [from, to] of [[glyph(courier, 'g'), glyph(tinos, 'g')], [iconPathData('mdi/email'), iconPathData('bi/envelope-fill')], [iconPathData('mdi/ghost'), iconPathData('mdi/paw')]]) {
      const plain = analyzeBlend(blend(from, to, { guard: false }));
      expect(plain.endsClean).toBe(true);
      expect(plain.clean).toBe(false);
      const doc = blend(from, to);
      const q = doc.quality!;
      expect(q.tried.length).toBeGreaterThan(0);
      // Next-best pairings first (at most six), then the option presets in their order.
      const pairings = q.tried.filter((x) => x.change.startsWith('pairing: '));
      expect(pairings.length).toBeLessThanOrEqual(6);
      expect(q.tried.slice(0, pairings.length)).toEqual(pairings);
      expect(q.tried.slice(pairings.length).map((x) => x.change)).toEqual(PRESETS.slice(0, q.tried.length - pairings.length));
      const check = analyzeBlend(doc);
      expect(check.clean).toBe(q.clean);
      if (check.clean) {
        expect(q.tried.at(-1)!.change).toBe(q.chosen);
      } else {
        expect(q.tried).toHaveLength(pairings.length + PRESETS.length);
        expect(crossingFrames(check)).toBeLessThanOrEqual(crossingFrames(plain));
        if (q.chosen) expect(crossingFrames(check)).toBeLessThan(crossingFrames(plain));
      }
    }
  });

  test('ends that cross already: nothing is promised, no check recorded', () => {
    const bow = 'M0 0L100 100L100 0L0 100Z'; // a self-crossing bow tie
    expect(blend(bow, 'M0 0H100V100H0Z').quality).toBeUndefined();
  });

  test('guard must be a boolean', () => {
    expect(() => blend('M0 0H1V1Z', 'M0 0H1V1Z', { guard: 'yes' as unknown as boolean })).toThrow(/guard/);
  });
});
