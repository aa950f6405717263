// The toggle corpus (bench/toggles.ts, issue 21): every file is installed, there are enough
// pairs, both halves hold every kind, line icons drawn as filled outlines come from at least two
// sets, no pair is in both halves, and every end loads and is clean (filled ends: no contour
// crosses itself, and contours cross only where two outlines of the same orientation overlap,
// which nonzero paints as one; stroke ends: centre lines with a stroke width). No timings.
import { describe, expect, it } from 'vitest';
import { analyzeFrame } from '../../src/analyze/analyze-frame.js';
import { buildShape } from '../../src/shape/build-shape.js';
import { parsePath } from '../../src/svg/parse-path.js';
import { isLoaded, loadIcon } from '../../bench/icon-sets.js';
import { KINDS, missingToggleFiles, SET_STYLE, TOGGLE_PAIRS } from '../../bench/toggles.js';

describe('toggle corpus', () => {
  it('has every file in node_modules', () => {
    expect(missingToggleFiles()).toEqual([]);
  });

  it('has at least 80 pairs, every kind in both halves, from several sets each', () => {
    expect(TOGGLE_PAIRS.length).toBeGreaterThanOrEqual(80);
    for (const k of KINDS) {
      const ps = TOGGLE_PAIRS.filter((p) => p.kind === k);
      expect(ps.filter((p) => p.half === 'tune').length, k).toBeGreaterThan(0);
      expect(ps.filter((p) => p.half === 'held-out').length, k).toBeGreaterThan(0);
      expect(new Set(ps.map((p) => p.set)).size, k).toBeGreaterThanOrEqual(3);
    }
    // The halves are about equal.
    const tune = TOGGLE_PAIRS.filter((p) => p.half === 'tune').length;
    expect(Math.abs(2 * tune - TOGGLE_PAIRS.length)).toBeLessThanOrEqual(KINDS.length);
  });

  it('has line icons drawn as filled outlines from at least two sets, in both halves', () => {
    for (const h of ['tune', 'held-out'] as const) {
      const sets = new Set(TOGGLE_PAIRS.filter((p) => p.half === h && p.style === 'outlined' && p.lineIcon).map((p) => p.set));
      expect(sets.size, h).toBeGreaterThanOrEqual(2);
    }
    for (const p of TOGGLE_PAIRS) expect(p.style).toBe(SET_STYLE[p.set]);
  });

  it('has no pair twice, so none is in both halves', () => {
    expect(new Set(TOGGLE_PAIRS.map((p) => p.name)).size).toBe(TOGGLE_PAIRS.length);
    expect(new Set(TOGGLE_PAIRS.map((p) => `${p.from} ${p.to}`)).size).toBe(TOGGLE_PAIRS.length);
    for (const p of TOGGLE_PAIRS) expect(p.from).not.toBe(p.to);
  });

  it('has ends that load, paint alike and are clean', () => {
    const bad: string[] = [];
    const files = new Map<string, 'fill' | 'stroke'>();
    for (const f of new Set(TOGGLE_PAIRS.flatMap((p) => [p.from, p.to]))) {
      const r = loadIcon(f);
      if (!isLoaded(r)) {
        bad.push(`${f}: ${r.error}`);
        continue;
      }
      files.set(f, r.paint);
      const contours = parsePath(r.d);
      if (r.paint === 'stroke') {
        if (contours.length === 0) bad.push(`${f}: no centre lines`);
        continue;
      }
      const shape = buildShape(contours, 'nonzero');
      const a = analyzeFrame(shape.contours, shape.contours.map((c) => c.depth));
      const defects = a.crossings.filter(({ contours: [i, j] }) => {
        const ci = shape.contours[i], cj = shape.contours[j];
        return i === j || ci.depth % 2 !== 0 || cj.depth % 2 !== 0 || Math.sign(ci.area) !== Math.sign(cj.area);
      });
      if (defects.length) bad.push(`${f}: ${defects.length} crossings`);
    }
    for (const p of TOGGLE_PAIRS) {
      if (files.has(p.from) && files.has(p.to) && files.get(p.from) !== files.get(p.to)) bad.push(`${p.name}: ${files.get(p.from)} → ${files.get(p.to)}`);
      if (files.get(p.from) === 'stroke') expect(p.style, p.name).toBe('stroke');
      else if (files.has(p.from)) expect(p.style, p.name).not.toBe('stroke');
    }
    expect(bad).toEqual([]);
  }, 120_000);
});
