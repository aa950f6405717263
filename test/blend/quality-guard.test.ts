// The quality guard: alternatives only when the least-work blend crosses or collapses.
import { describe, expect, test } from 'vitest';
import { analyzeBlend } from '../../src/analyze/analyze-blend.js';
import { blend, blendWithPlan } from '../../src/blend/blend.js';
import { resolveBlendOptions } from '../../src/blend/blend-options.js';
import { GUARD_BUDGET, optionsAfterChange } from '../../src/blend/quality-guard.js';
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { courier, glyph, tinos } from '../helpers/fixtures.js';
import { FormatError, pathAt } from '../../src/player/index.js';
import { intrinsic } from '../../src/player/intrinsic.js';

/** An icon of @mdi/svg (a devDependency) as its joined path data. */
const mdi = (name: string) => [...readFileSync(createRequire(import.meta.url).resolve(`@mdi/svg/svg/${name}.svg`), 'utf8').matchAll(/ d="([^"]+)"/g)].map((m) => m[1]).join(' ');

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
    // The work coefficients first, then the finer search (about four plans' work).
    const PRESETS = ['travel c_t = 2', 'kink c_k = 1', 'stretch c_s = 4', 'soft knots at half the spacing'];
    const SELF = 'intrinsic path where a contour crosses itself';
    const crossingFrames = (a: ReturnType<typeof analyzeBlend>) => a.frames.filter((f) => !f.clean).length;
    // Pairs the least-work blend does not make clean: a glyph, and one of the icon corpus's tune
    // half (bench/icon-sets.ts). (mdi weather-sunny → weather-night was one until frames were
    // judged under the document's nonzero rule: its only crossing is a ray passing over the
    // growing moon, two outlines of one orientation whose union is painted, no defect.)
    for (const [from, to] of [[glyph(courier, 'g'), glyph(tinos, 'g')], [mdi('coffee'), mdi('glass-wine')]]) {
      const plain = analyzeBlend(blend(from, to, { guard: false }));
      expect(plain.endsClean).toBe(true);
      expect(plain.clean).toBe(false);
      const doc = blend(from, to);
      const q = doc.quality!;
      // The ink-keeping steps (docs/design.md §6.8, tested in shared-ink.test.ts) come first and last where the ends are nearly alike; the order below is of the others.
      const seq = q.tried.filter((x) => !x.change.includes('shared ink kept still') && !x.change.startsWith('shared outline pinned'));
      const check = analyzeBlend(doc);
      expect(q.tried.length).toBeGreaterThan(0);
      // Next-best pairings first (at most six), then (where two contours cross) the crossing
      // parts unpaired, then other vanish spans where a part vanishes or appears (half the
      // default 0.3, then the whole blend), then the option presets in order.
      const pairings = seq.filter((x) => x.change.startsWith('pairing: '));
      expect(pairings.length).toBeLessThanOrEqual(6);
      expect(seq.slice(0, pairings.length)).toEqual(pairings);
      const plainDoc = blend(from, to, { guard: false });
      const unpaired = (k: number) => plainDoc.contours[k].source.from === null || plainDoc.contours[k].source.to === null;
      const mutual = plain.frames.some((f) => f.crossings.some((x) => x.contours[0] !== x.contours[1]));
      // Other vanish spans only where a part at fault vanishes or appears, or the area falls (the
      // guard's check: t = 0.1 … 0.9, then all 19 frames if those pass): re-timing the others
      // cannot change the faulty contours' frames.
      const screened = analyzeBlend(plainDoc, { times: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9], ink: false });
      const judged = screened.clean && screened.holesKeepWinding && !(screened.minAreaRatio < 0.25) ? plain : screened;
      const retime = plainDoc.contours.some((_, k) => unpaired(k)) && (judged.minAreaRatio < 0.25
        || judged.frames.some((f) => [...f.crossings.flatMap((x) => x.contours), ...f.flipped].some(unpaired)));
      const linear = [...(mutual ? ['crossing parts vanish and appear'] : []), ...(retime ? ['vanish span 0.15', 'vanish span 1'] : []), ...PRESETS];
      const rest = seq.slice(pairings.length).map((x) => x.change);
      expect(rest.slice(0, linear.length)).toEqual(linear.slice(0, rest.length));
      // Then the intrinsic pass: candidates tried before (the least-work blend first), in their
      // order, with their self-crossing contours intrinsic; last, every contour intrinsic.
      const intrinsicPass = rest.slice(linear.length);
      const bases = intrinsicPass.filter((c) => c !== 'intrinsic vertex path').map((c) => (c === SELF ? null : c.slice(0, -`, ${SELF}`.length)));
      const earlier = [null, ...seq.map((x) => x.change)];
      expect(bases.map((b) => earlier.indexOf(b))).toEqual(bases.map((b) => earlier.indexOf(b)).sort((x, y) => x - y));
      for (const b of bases) expect(earlier).toContain(b);
      expect(intrinsicPass.slice(0, -1).every((c) => c.endsWith(SELF))).toBe(true);
      const after = [...linear, ...intrinsicPass];
      if (!check.clean) expect(intrinsicPass.at(-1)).toBe('intrinsic vertex path');
      expect(check.clean).toBe(q.clean);
      if (check.clean) {
        expect(q.chosen?.includes("shared ink kept still") ? q.tried.at(-1)!.change : seq.at(-1)!.change).toBe(q.chosen);
      } else {
        expect(seq).toHaveLength(pairings.length + after.length);
        // Never a collapse where something kept its area: Courier "g" → Tinos "g" once chose to
        // shrink the whole g to nothing and grow the other (few crossings, no blend).
        const keeps = (r: number | null) => r === null || r >= 0.25;
        if (keeps(plain.minAreaRatio) || q.tried.some((x) => keeps(x.minAreaRatio))) expect(keeps(q.minAreaRatio)).toBe(true);
        if (keeps(q.minAreaRatio) === keeps(plain.minAreaRatio)) expect(crossingFrames(check)).toBeLessThanOrEqual(crossingFrames(plain));
        if (q.chosen && keeps(q.minAreaRatio) === keeps(plain.minAreaRatio)) expect(crossingFrames(check)).toBeLessThan(crossingFrames(plain));
      }
    }
  });

  test('a part passing over another of the same orientation is an overlap under nonzero, not a crossing: mdi weather-sunny → weather-night', () => {
    const sunny = mdi('weather-sunny'), night = mdi('weather-night');
    // Least work pairs two rays with the stars; the top ray passes over the growing moon on its
    // way. Both are outlines winding the same way, so under the document's nonzero rule their
    // union is painted: an overlap, not a defect (this test once showed the guard making the
    // crossing parts vanish and appear; that step now acts on crossings that are defects).
    const plain = blend(sunny, night, { guard: false });
    const a = analyzeBlend(plain);
    expect(a.fillRule).toBe('nonzero');
    expect(a.clean).toBe(true);
    expect(a.overlapFrames).toBeGreaterThan(0);
    for (const f of a.frames) {
      for (const x of f.overlapCrossings) {
        expect(x.contours.map((i) => plain.contours[i].depth)).toEqual([0, 0]);
        expect(Math.sign(f.areas[x.contours[0]])).toBe(Math.sign(f.areas[x.contours[1]]));
      }
    }
    // Judged strictly (as under evenodd), the same frames cross.
    const strict = analyzeBlend({ ...plain, fillRule: 'evenodd' }, { ink: false });
    expect(strict.mutualCrossingFrames).toBeGreaterThan(0);
    const doc = blend(sunny, night);
    expect(analyzeBlend(doc).clean).toBe(true);
    expect(doc.quality!.minAreaRatio!).toBeGreaterThanOrEqual(0.25);
  });

  test('where a candidate only crosses itself, its crossing contours alone go intrinsic: Simple Icons Firefox → mdi fire', () => {
    const si = (name: string) => readFileSync(createRequire(import.meta.url).resolve(`simple-icons/icons/${name}.svg`), 'utf8').match(/ d="([^"]+)"/)![1];
    const [from, to] = [si('firefox'), mdi('fire')];
    const whole = blend(from, to);
    const q = whole.quality!;
    const SUFFIX = ', intrinsic path where a contour crosses itself';
    // The least-work blend itself, or another candidate, with its crossing contours intrinsic,
    // and the ink both ends paint maybe laid still under it (its own contours, after the rest).
    const SELF = SUFFIX.slice(2);
    const INK = ', shared ink kept still';
    const chosen = q.chosen?.endsWith(INK) ? q.chosen.slice(0, -INK.length) : q.chosen;
    expect(chosen === SELF || chosen?.endsWith(SUFFIX)).toBe(true);
    const doc = { ...whole, contours: whole.contours.filter((c) => c.ink !== 'shared') };
    expect(whole.contours.slice(0, doc.contours.length)).toEqual(doc.contours);
    expect(q.clean).toBe(true);
    // The candidate it edits: the same blend with the base change's options, every path linear.
    const asked = resolveBlendOptions({});
    const o = chosen === SELF ? asked : optionsAfterChange(asked, chosen!.slice(0, -SUFFIX.length))!;
    const plainDoc = blend(from, to, { ...o.work, softKnots: o.softKnots, vanishSpan: o.vanishSpan, guard: false });
    const plain = analyzeBlend(plainDoc);
    expect(plain.clean).toBe(false);
    expect(plain.frames.every((f) => f.crossings.every((x) => x.contours[0] === x.contours[1]))).toBe(true);
    const crossing = new Set(plain.frames.flatMap((f) => f.crossings.map((x) => x.contours[0])));
    expect(doc.contours.flatMap((c, k) => (c.path === 'intrinsic' ? [k] : []))).toEqual([...crossing].sort((a, b) => a - b));
    expect(doc.contours.map(({ path, ...c }) => c)).toEqual(plainDoc.contours.map(({ path, ...c }) => c));
    expect(analyzeBlend(doc).clean).toBe(true);
    expect(analyzeBlend(whole).clean).toBe(true);
    // Its frames need the intrinsic module.
    expect(() => pathAt(whole, 0.5)).toThrow(FormatError);
    expect(pathAt(whole, 0.5, { intrinsic })).toMatch(/^M/);
  });

  test('the guard screens at every other frame, but what it keeps is judged on all 19: its record equals a full analysis', () => {
    // Clean at once, clean through an alternative, and never clean (a many-part pair).
    for (const [from, to] of [[glyph(courier, 'o'), glyph(tinos, 'o')], [mdi('weather-sunny'), mdi('weather-night')], [mdi('coffee'), mdi('glass-wine')], [glyph(courier, 'g'), glyph(tinos, 'g')]]) {
      const doc = blend(from, to);
      const q = doc.quality!;
      const full = analyzeBlend(doc);
      expect(q.clean).toBe(full.clean);
      expect(q.holesKeepWinding).toBe(full.holesKeepWinding);
      expect(q.minAreaRatio).toBe(Number.isFinite(full.minAreaRatio) ? Number(full.minAreaRatio.toPrecision(4)) : null);
    }
  });

  test('every change the guard records maps back to the options its document records (optionsAfterChange)', () => {
    const asked = resolveBlendOptions({});
    for (const [from, to] of [[mdi('weather-sunny'), mdi('weather-night')], [mdi('coffee'), mdi('glass-wine')], [glyph(courier, 'g'), glyph(tinos, 'g')]]) {
      const doc = blend(from, to);
      for (const t of doc.quality!.tried) expect(optionsAfterChange(asked, t.change), t.change).toBeDefined();
      const kept = doc.quality!.chosen === null ? asked : optionsAfterChange(asked, doc.quality!.chosen)!;
      const o = doc.options;
      expect([o.stretch, o.bend, o.kink, o.travel, o.softKnots, o.path, o.vanishSpan ?? 1]).toEqual([kept.work.stretch, kept.work.bend, kept.work.kink, kept.work.travel, kept.softKnots, kept.path, kept.vanishSpan]);
    }
    expect(optionsAfterChange(asked, 'vanish span 0.15')!.vanishSpan).toBe(0.15);
    expect(optionsAfterChange(asked, 'kink c_k = 1')!.work.kink).toBe(1);
    expect(optionsAfterChange(asked, 'kink c_k = 1, intrinsic path where a contour crosses itself')).toEqual({ ...asked, work: { ...asked.work, kink: 1 } });
    expect(optionsAfterChange(asked, 'intrinsic path where a contour crosses itself')).toEqual(asked);
    expect(optionsAfterChange(asked, 'intrinsic vertex path')!.path).toBe('intrinsic');
    expect(optionsAfterChange(asked, 'something new')).toBeUndefined();
    expect(optionsAfterChange(asked, 'something new, intrinsic path where a contour crosses itself')).toBeUndefined();
  });

  test('a work budget bounds the alternatives: the ones that do not fit are skipped, in order, and recorded', () => {
    for (const [from, to] of [[glyph(courier, 'g'), glyph(tinos, 'g')], [mdi('coffee'), mdi('glass-wine')]]) {
      const free = blendWithPlan(from, to, {}, Infinity).doc.quality!;
      expect(free.skipped).toBeUndefined();
      // Budget 0: nothing is tried, everything is skipped, the least-work blend is kept.
      const none = blendWithPlan(from, to, {}, 0).doc;
      expect(none.quality!.tried).toEqual([]);
      expect(none.quality!.chosen).toBeNull();
      expect(none.quality!.skipped!.length).toBeGreaterThan(0);
      const { quality, ...rest } = none;
      const { quality: _q, ...plain } = blend(from, to, { guard: false });
      expect({ ...rest, options: { ...rest.options, guard: false } }).toEqual(plain);
      expect(quality!.clean).toBe(analyzeBlend(none).clean);
      // A budget in between: what is tried is what the free guard tries, less what is skipped,
      // in the same order, until one passes.
      let skippedSome = false;
      for (const budget of [1_000, 4_000, 10_000]) {
        const q = blendWithPlan(from, to, {}, budget).doc.quality!;
        skippedSome ||= (q.skipped ?? []).length > 0;
        const order = [...free.tried.map((x) => x.change)];
        const done = q.tried.map((x) => x.change);
        for (const c of q.skipped ?? []) expect(done).not.toContain(c);
        expect(done.filter((c) => order.includes(c))).toEqual(order.filter((c) => done.includes(c)));
        if (q.chosen !== null) expect(q.tried.at(-1)!.change).toBe(q.chosen);
      }
      expect(skippedSome).toBe(true);
    }
    // The default is the budget blend() uses, and it is deterministic.
    const a = blend(mdi('coffee'), mdi('glass-wine'));
    expect(blendWithPlan(mdi('coffee'), mdi('glass-wine'), {}, GUARD_BUDGET).doc).toEqual(a);
    expect(blend(mdi('coffee'), mdi('glass-wine'))).toEqual(a);
  });

  test('ends that cross already: nothing is promised, no check recorded', () => {
    const bow = 'M0 0L100 100L100 0L0 100Z'; // a self-crossing bow tie
    expect(blend(bow, 'M0 0H100V100H0Z').quality).toBeUndefined();
  });

  test('guard must be a boolean', () => {
    expect(() => blend('M0 0H1V1Z', 'M0 0H1V1Z', { guard: 'yes' as unknown as boolean })).toThrow(/guard/);
  });
});
