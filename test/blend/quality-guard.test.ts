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

  test('an unclean blend gets alternatives tried in order; a chosen one really is clean', () => {
    for (const [from, to] of [[glyph(courier, 'g'), glyph(tinos, 'g')], [iconPathData('mdi/email'), iconPathData('bi/envelope-fill')], [iconPathData('mdi/ghost'), iconPathData('mdi/paw')]]) {
      const plain = analyzeBlend(blend(from, to, { guard: false }));
      expect(plain.endsClean).toBe(true);
      expect(plain.clean).toBe(false);
      const doc = blend(from, to);
      const q = doc.quality!;
      expect(q.tried.length).toBeGreaterThan(0);
      expect(q.tried[0].change).toBe('soft knots at half the spacing');
      const check = analyzeBlend(doc);
      expect(check.clean).toBe(q.clean);
      if (q.chosen) {
        expect(check.clean).toBe(true);
        expect(q.tried.at(-1)!.change).toBe(q.chosen);
      } else {
        expect(q.tried).toHaveLength(5);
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
