// Stroked lines cut into pieces (src/pair/shared-boundary.ts linePieces) and the guard's pieces
// step for stroke documents (docs/design.md §6.8): the runs both icons draw stay still, what only
// one draws shrinks away or grows in place, so no line doubles up beside itself on the way.
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { describe, expect, test } from 'vitest';
import { judgeInk } from '../../src/analyze/ink.js';
import { blendWithPlan } from '../../src/blend/blend.js';
import { readSvg } from '../../src/cli/input/read-svg.js';
import { frameContours } from '../../src/frame/frame-contours.js';
import { linePieces } from '../../src/pair/shared-boundary.js';
import type { Shape } from '../../src/shape/types.js';
import { parsePath } from '../../src/svg/parse-path.js';

const lines = (d: string): Shape => ({ fillRule: 'nonzero', contours: parsePath(d).map((c) => ({ ...c, area: 0, depth: 0, parent: -1 })) });
const STROKE = { paint: 'stroke' as const, stroke: { width: 20, cap: 'round' as const, join: 'round' as const } };
/** Length of a polyline of samples. */
const length = (pts: ReadonlyArray<readonly [number, number]>) => pts.slice(1).reduce((s, p, i) => s + Math.hypot(p[0] - pts[i][0], p[1] - pts[i][1]), 0);

describe('linePieces', () => {
  test('a square drawn closed and the same square with its top side left out: three sides shared, the top A\'s own, nothing B\'s', () => {
    const { plan } = blendWithPlan(lines('M100 100H900V900H100Z'), lines('M900 100V900H100V100'), { ...STROKE, guard: false });
    const p = linePieces(plan.from, plan.to, plan.extent)!;
    const total = (runs: ReadonlyArray<ReadonlyArray<readonly [number, number]>>) => runs.reduce((s, r) => s + length(r), 0);
    // In the canonical frame (the extent of 800 units maps to [512, 1024)): compare shares.
    const all = total(p.shared) + total(p.ownA);
    expect(total(p.shared) / all).toBeCloseTo(0.75, 1);
    expect(total(p.ownA) / all).toBeCloseTo(0.25, 1);
    expect(p.ownB).toHaveLength(0);
    // The pieces meet: every own piece ends where a shared one does.
    const ends = p.shared.flatMap((r) => [r[0], r[r.length - 1]]);
    for (const r of p.ownA) for (const q of [r[0], r[r.length - 1]]) expect(Math.min(...ends.map((e) => Math.hypot(e[0] - q[0], e[1] - q[1])))).toBeLessThan(1e-9);
  });

  test('lines that only cross share nothing: no pieces', () => {
    const { plan } = blendWithPlan(lines('M100 500H900'), lines('M500 100V900'), { ...STROKE, guard: false });
    expect(linePieces(plan.from, plan.to, plan.extent)).toBeNull();
  });
});

const nodeRequire = createRequire(import.meta.url);
/** A Lucide icon's centre lines and stroke width in a 24-unit box. */
function lucide(name: string): Shape {
  const file = `lucide-static/icons/${name}.svg`;
  const read = readSvg(readFileSync(nodeRequire.resolve(file), 'utf8'), file);
  return { fillRule: 'nonzero', contours: read.contours.map((c) => ({ ...c.contour, area: 0, depth: 0, parent: -1 })) };
}

describe('the guard\'s pieces for stroke documents', () => {
  test.each([['bell', 'bell-dot'], ['bell', 'bell-off'], ['eye', 'eye-off']])('Lucide %s → %s: the body stays, what differs shrinks or grows in place, the weight holds', (a, b) => {
    const A = lucide(a), B = lucide(b);
    const stroke = { width: 2, cap: 'round' as const, join: 'round' as const };
    const { doc } = blendWithPlan(A, B, { paint: 'stroke', stroke });
    expect(doc.quality!.chosen).toBe('parts that differ vanish and appear in place');
    const j = judgeInk(A.contours, B.contours, (t) => frameContours(doc, t), { fillRule: 'nonzero', stroke: { width: [2, 2], cap: 'round', join: 'round' } });
    expect(j.lineLike).toBe(true);
    expect(j.maxWeightDrift).toBeLessThanOrEqual(0.15);
    expect(j.minSharedKept).toBeGreaterThanOrEqual(0.9);
  });
});
