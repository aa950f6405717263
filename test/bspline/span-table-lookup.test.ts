// tableParamAtLength / tableTurningAtLength: exact at the knots, the inverse of the table's own
// length-at-parameter (read here from the samples directly), and close to the true arc length and
// turning between samples.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { buildSpanTable } from '../../src/bspline/build-span-table.js';
import { insertSoftKnots } from '../../src/bspline/insert-soft-knots.js';
import { spanArcLength } from '../../src/bspline/span-arc-length.js';
import { splineFromCubics } from '../../src/bspline/spline-from-cubics.js';
import type { SpanTable } from '../../src/bspline/span-table.js';
import { tableParamAtLength, tableTurningAtLength, tableTurningInSpan } from '../../src/bspline/span-table-lookup.js';
import { findSpan } from '../../src/bspline/find-span.js';
import { spanToCubic } from '../../src/bspline/spline-to-cubics.js';
import { cubicTurning } from '../../src/geom/cubic-turning.js';
import { arbUniform } from '../helpers/arbitraries.js';
import { expectClose } from '../helpers/expect-close.js';
import { glyphContours } from '../helpers/glyph-outlines.js';

/** Plain linear interpolation of the sample table at x (xs sorted), clamped: an oracle for the lookups. */
function lerpSamples(xs: readonly number[], ys: readonly number[], x: number): number {
  if (!(x > xs[0])) return ys[0];
  const last = xs.length - 1;
  if (x >= xs[last]) return ys[last];
  let k = 1;
  while (xs[k] < x) k++;
  if (xs[k] === x) return ys[k];
  return ys[k - 1] + ((x - xs[k - 1]) / (xs[k] - xs[k - 1])) * (ys[k] - ys[k - 1]);
}
const tableLengthAtParam = (t: SpanTable, u: number) => lerpSamples(t.samples.u, t.samples.s, u);
const tableTurningAtParam = (t: SpanTable, u: number) => lerpSamples(t.samples.u, t.samples.phi, u);

const glyph = insertSoftKnots(splineFromCubics(glyphContours('tinos-S', { dropZeroLength: true })[0]).spline, 80);
const table = buildSpanTable(glyph, true);
const R = table.u.length - 1;
const total = table.cumLength[R];

describe('span table lookups', () => {
  test('tableTurningInSpan gives exactly tableTurningAtLength, at any length inside the span (and falls back outside it)', () => {
    // A glyph with soft knots, and one with zero-length spans and fewer samples per span.
    const degenerate = buildSpanTable({ knots: [0, 0, 0, 0, 1, 1, 2, 3, 3, 3, 3], points: [0, 0, 0, 0, 0, 0, 10, 0, 10, 10, 0, 10, 0, 0] }, true, { samplesPerSpan: 5 });
    for (const t of [table, degenerate]) {
      const spans = t.spanLength.length;
      fc.assert(
        fc.property(fc.integer({ min: 0, max: spans - 1 }), fc.oneof(fc.double({ min: 0, max: 1, noNaN: true }), fc.constantFrom(0, 1, 1e-12, 1 - 1e-12, -0.5, 1.5)), (r, w) => {
          const s = t.cumLength[r] + w * t.spanLength[r];
          expect(tableTurningInSpan(t, r, s)).toBe(tableTurningAtLength(t, s));
        }),
        { numRuns: 500 },
      );
    }
  });

  test('are exact at every knot', () => {
    for (let r = 0; r <= R; r++) {
      expect(tableLengthAtParam(table, table.u[r])).toBe(table.cumLength[r]);
      expect(tableTurningAtParam(table, table.u[r])).toBe(table.cumTurning[r]);
      expect(tableParamAtLength(table, table.cumLength[r])).toBe(table.u[r]);
      expect(tableTurningAtLength(table, table.cumLength[r])).toBe(table.cumTurning[r]);
    }
  });

  test('tableParamAtLength inverts tableLengthAtParam, and both are monotone', () => {
    fc.assert(
      fc.property(arbUniform(0, 1), arbUniform(0, 1), (w1, w2) => {
        const [a, b] = w1 < w2 ? [w1, w2] : [w2, w1];
        const ua = table.u[0] + a * (table.u[R] - table.u[0]);
        const ub = table.u[0] + b * (table.u[R] - table.u[0]);
        expect(tableLengthAtParam(table, ub)).toBeGreaterThanOrEqual(tableLengthAtParam(table, ua));
        expectClose(tableParamAtLength(table, tableLengthAtParam(table, ua)), ua, { abs: 1e-9 * (table.u[R] - table.u[0]) });
        expectClose(tableLengthAtParam(table, tableParamAtLength(table, a * total)), a * total, { abs: 1e-9 * total });
      }),
    );
  });

  test('between samples: length within 1e-3 of the span length, turning within 1e-3 rad of the truth', () => {
    fc.assert(
      fc.property(fc.integer({ min: 0, max: R - 1 }), arbUniform(0, 1), (r, w) => {
        const u = table.u[r] + w * (table.u[r + 1] - table.u[r]);
        const exact = spanArcLength(glyph, table.u[0], u, 1e-10);
        expect(Math.abs(tableLengthAtParam(table, u) - exact)).toBeLessThanOrEqual(1e-3 * table.spanLength[r] + 1e-6);
        const c = spanToCubic(glyph, findSpan(glyph.knots, glyph.points.length / 2, table.u[r]));
        const phi = table.cumTurning[r] + cubicTurning(c, 0, w);
        expect(Math.abs(tableTurningAtParam(table, u) - phi)).toBeLessThanOrEqual(1e-3);
        expect(Math.abs(tableTurningAtLength(table, exact) - phi)).toBeLessThanOrEqual(1e-3);
      }),
    );
  });

  test('clamp outside the table and pick the smallest parameter across a zero-length span', () => {
    expect(tableLengthAtParam(table, -1e9)).toBe(0);
    expect(tableLengthAtParam(table, 1e9)).toBe(total);
    expect(tableParamAtLength(table, -5)).toBe(table.u[0]);
    expect(tableParamAtLength(table, total + 5)).toBe(table.u[R]);
    // a polyline with a zero-length middle segment: its whole parameter span has one length
    const t = buildSpanTable(splineFromCubics({ closed: false, points: [0, 0, 1, 0, 2, 0, 3, 0, 3, 0, 3, 0, 3, 0, 3, 1, 3, 2, 3, 3] }).spline, false);
    expect(t.spanLength[1]).toBe(0);
    expectClose(tableParamAtLength(t, t.cumLength[1]), t.u[1], { abs: 0 });
    expect(tableTurningAtLength(t, t.cumLength[1])).toBe(0);
  });
});
