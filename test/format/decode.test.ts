// decodeDocument: untrusted JSON in; a drawable document or a FormatError that says where.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { frameContours } from '../../src/frame/frame-contours.js';
import { decodeDocument } from '../../src/format/decode.js';
import { FormatError } from '../../src/format/format-error.js';

const golden = JSON.parse(readFileSync(resolve(import.meta.dirname, '../fixtures/format/v1/glyph-o.json'), 'utf8'));
const clone = () => JSON.parse(JSON.stringify(golden));

function failure(doc: unknown): FormatError {
  try {
    if (typeof doc === 'function') doc();
    else decodeDocument(doc);
  } catch (e) {
    if (e instanceof FormatError) return e;
    throw e;
  }
  throw new Error('decoded without error');
}

describe('decodeDocument', () => {
  test('accepts a golden document, as a string or as a value', () => {
    expect(decodeDocument(JSON.stringify(golden))).toEqual(golden);
    expect(decodeDocument(clone())).toEqual(golden);
  });

  test('100,000 contours are refused at once, before any check (was: accepted, then one pathAt took 25 s and 455 MB)', async () => {
    const { decodeDrawable } = await import('../../src/player/decode.js');
    const d = clone();
    d.contours = Array.from({ length: 100_000 }, () => d.contours[0]);
    for (const decode of [decodeDocument, decodeDrawable]) {
      const e = failure(() => decode(d));
      expect(e).toBeInstanceOf(FormatError);
      expect(e.code).toBe('too-large');
      expect(e.path).toBe('$.contours');
      expect(e.message).toMatch(/100000 contours, more than the limit of 2000 \(the decoder's limits\.contours raises it\)/);
    }
    // The limits can be raised, or lowered.
    expect(decodeDocument(clone(), { contours: golden.contours.length }).contours.length).toBe(golden.contours.length);
    const numbers = golden.contours.reduce((n: number, c: any) => n + c.from.knots.length + c.from.points.length + c.to.knots.length + c.to.points.length, 0);
    expect(failure(() => decodeDocument(clone(), { numbers: numbers - 1 })).message).toMatch(/knots and coordinates, more than the limit/);
    expect(decodeDrawable(clone(), { numbers }).contours.length).toBe(golden.contours.length);
  });

  test('accepts a bounded-search record', () => {
    const d = clone();
    d.contours[1].search = { starts: 40, tried: 12, maxRun: 1 };
    expect(decodeDocument(JSON.stringify(d)).contours[1].search).toEqual({ starts: 40, tried: 12, maxRun: 1 });
  });

  const cases: Array<[string, (d: any) => unknown, string, string]> = [
    ['not JSON', () => '{"format": ', 'not-json', '$'],
    ['an array', () => [], 'not-a-document', '$'],
    ['another format', (d) => ({ ...d, format: 'lottie' }), 'not-a-document', '$.format'],
    ['a newer version', (d) => ({ ...d, version: 2 }), 'unsupported-version', '$.version'],
    ['a bad fill rule', (d) => ({ ...d, fillRule: 'winding' }), 'bad-value', '$.fillRule'],
    ['NaN in points', (d) => { d.contours[1].to.points[5] = Number.NaN; return d; }, 'bad-value', '$.contours[1].to.points[5]'],
    ['a string in knots', (d) => { d.contours[0].from.knots[3] = '0'; return d; }, 'bad-value', '$.contours[0].from.knots[3]'],
    ['decreasing knots', (d) => { d.contours[0].to.knots[9] = -5; return d; }, 'bad-value', '$.contours[0].to.knots[9]'],
    ['an odd number of coordinates', (d) => { d.contours[0].from.points.push(1); return d; }, 'bad-structure', '$.contours[0].from.points'],
    ['knots not matching the points', (d) => { d.contours[0].from.knots.push(1e9); return d; }, 'bad-structure', '$.contours[0].from.knots'],
    ['ends of unequal length', (d) => { const c = d.contours[0]; c.to.points.push(c.to.points[0], c.to.points[1]); c.to.knots.push(c.to.knots[c.to.knots.length - 1]); c.to.points.splice(-4, 2); return d; }, 'bad-structure', '$.contours[0].to.knots'],
    ['an open end on a closed contour', (d) => { d.contours[0].to.points[0] += 1; return d; }, 'bad-value', '$.contours[0].to.points'],
    ['an empty domain', (d) => { const k = d.contours[0].from.knots; k.fill(0); return d; }, 'bad-value', '$.contours[0].from.knots'],
    ['too few points', (d) => { d.contours[0].from = { knots: [0, 0, 0, 0, 1, 1, 1], points: [0, 0, 1, 1, 2, 2] }; return d; }, 'bad-structure', '$.contours[0].from.points'],
    ['a coordinate too large to draw', (d) => { d.contours[0].from.points[2] = 1e300; return d; }, 'bad-value', '$.contours[0].from.points[2]'],
    ['missing contours', (d) => { delete d.contours; return d; }, 'bad-structure', '$.contours'],
    ['a bad depth', (d) => { d.contours[1].depth = -1; return d; }, 'bad-value', '$.contours[1].depth'],
    ['a bad vertex path', (d) => { d.contours[1].path = 'spiral'; return d; }, 'bad-value', '$.contours[1].path'],
    ['missing work', (d) => { delete d.contours[0].work.travel; return d; }, 'bad-value', '$.contours[0].work.travel'],
    ['a start that is not clamped', (d) => { const k = d.contours[0].from.knots; k[0] = k[1] = -1; k[2] = -0.5; return d; }, 'bad-value', '$.contours[0].from.knots'],
    ['a time window that is not a pair', (d) => { d.contours[1].time = [0.2]; return d; }, 'bad-structure', '$.contours[1].time'],
    ['an empty time window', (d) => { d.contours[1].time = [0.5, 0.5]; return d; }, 'bad-value', '$.contours[1].time'],
    ['a time window beyond [0, 1]', (d) => { d.contours[1].time = [0, 1.5]; return d; }, 'bad-value', '$.contours[1].time'],
    ['a bounded-search record that is not an object', (d) => { (d.contours[1] as any).search = 3; return d; }, 'bad-structure', '$.contours[1].search'],
    ['a bounded-search record with more starts tried than there are', (d) => { d.contours[1].search = { starts: 4, tried: 5, maxRun: 3 }; return d; }, 'bad-value', '$.contours[1].search.tried'],
    ['a bounded-search record with a fractional run', (d) => { d.contours[1].search = { starts: 4, tried: 2, maxRun: 1.5 }; return d; }, 'bad-value', '$.contours[1].search.maxRun'],
    ['a bounded-search record with an unknown field', (d) => { (d.contours[1] as any).search = { starts: 4, tried: 2, maxRun: 1, nodes: 9 }; return d; }, 'bad-structure', '$.contours[1].search.nodes'],
    ['a vanish span of 0', (d) => { d.options.vanishSpan = 0; return d; }, 'bad-value', '$.options.vanishSpan'],
    ['a knot-removal tolerance above 0.01', (d) => { d.options.lean = 0.5; return d; }, 'bad-value', '$.options.lean'],
    ['a knot-removal tolerance that is not a number', (d) => { (d.options as unknown as Record<string, unknown>).lean = '0.001'; return d; }, 'bad-value', '$.options.lean'],
    // Issue 25: values the exporters and the CLI's reports wrote as they came.
    ['a stroke width of 1e308 (was: accepted, and the exports wrote stroke-width="Infinity" and Lottie "s":[null])', (d) => { d.stroke = { width: [1e308, 1], cap: 'round', join: 'round' }; return d; }, 'bad-value', '$.stroke.width[0]'],
    ['a stroke width past 1e15, the bound of every number', (d) => { d.stroke = { width: [1, 2e15], cap: 'round', join: 'round' }; return d; }, 'bad-value', '$.stroke.width[1]'],
    ['a stroke cap that is an array holding a cap (decodeDrawable and the exporters let it through a string comparison)', (d) => { d.stroke = { width: [1, 1], cap: ['round'], join: 'round' }; return d; }, 'bad-value', '$.stroke.cap'],
    ['a stroke join of markup', (d) => { d.stroke = { width: [1, 1], cap: 'round', join: '"/><script>alert(1)</script>' }; return d; }, 'bad-value', '$.stroke.join'],
    ['a generator holding a terminal escape (was: accepted; inspect printed it to the terminal)', (d) => { d.generator = 'x\u001b]0;pwned\u0007'; return d; }, 'bad-value', '$.generator'],
    ['a generator holding an unpaired surrogate (no XML or UTF-8 writer can hold it)', (d) => { d.generator = 'shapeblend \ud800'; return d; }, 'bad-value', '$.generator'],
    ['a generator of 100,000 characters', (d) => { d.generator = 'x'.repeat(100_000); return d; }, 'bad-value', '$.generator'],
    ['an unknown options.path (was: accepted; inspect printed it)', (d) => { d.options.path = 'spiral\n' as never; return d; }, 'bad-value', '$.options.path'],
    ['a quality record that is not an object (was: accepted; inspect failed on it untyped)', (d) => { (d as any).quality = 'clean'; return d; }, 'bad-structure', '$.quality'],
    ['a quality change description with a control character', (d) => { d.quality = { clean: true, minAreaRatio: 1, holesKeepWinding: true, tried: [{ change: 'travel\u001b[2J', clean: true, minAreaRatio: 1 }], chosen: null }; return d; }, 'bad-value', '$.quality.tried[0].change'],
    ['a quality record whose chosen change is not a string', (d) => { d.quality = { clean: true, minAreaRatio: 1, holesKeepWinding: true, tried: [], chosen: 3 as never }; return d; }, 'bad-value', '$.quality.chosen'],
    ['a quality record with skipped changes that are not strings', (d) => { d.quality = { clean: true, minAreaRatio: 1, holesKeepWinding: true, tried: [], chosen: null, skipped: [{}] as never }; return d; }, 'bad-value', '$.quality.skipped[0]'],
  ];
  for (const [what, mutate, code, path] of cases) {
    test(`rejects ${what} with code ${code} at ${path}`, () => {
      const e = failure(mutate(clone()));
      expect(e.code).toBe(code);
      expect(e.path).toBe(path);
      expect(e.message).toContain(path);
    });
  }

  test('any document it accepts draws finite frames at every t (random corruptions)', () => {
    const numbers: Array<[number, string, number]> = [];
    golden.contours.forEach((c: any, i: number) => {
      for (const end of ['from', 'to']) {
        c[end].knots.forEach((_: number, j: number) => numbers.push([i, `${end}.knots`, j]));
        c[end].points.forEach((_: number, j: number) => numbers.push([i, `${end}.points`, j]));
      }
    });
    const value = fc.oneof(fc.double(), fc.constant(0), fc.constant(-1e308), fc.constant(1e15), fc.constant(-1e15), fc.constant(Number.NaN), fc.constant(null), fc.string(), fc.double({ min: -1000, max: 1000 }));
    fc.assert(
      fc.property(fc.array(fc.tuple(fc.constantFrom(...numbers), value), { minLength: 1, maxLength: 4 }), fc.double({ min: 0, max: 1, noNaN: true }), (edits, t) => {
        const d = clone();
        for (const [[i, field, j], v] of edits) {
          const [end, key] = field.split('.');
          d.contours[i][end][key][j] = v;
        }
        let doc;
        try {
          doc = decodeDocument(d);
        } catch (e) {
          expect(e).toBeInstanceOf(FormatError);
          return;
        }
        for (const c of frameContours(doc, t)) for (const x of c.points) expect(Number.isFinite(x)).toBe(true);
      }),
      { numRuns: 300 },
    );
  });
});
