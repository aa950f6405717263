// Markup injection (issue 25, item 5): strings that end attributes, elements or style blocks in
// any string field of a document, or in the exporters' string options, never reach the SVG,
// CSS or Lottie as markup. The fuzz class (test/fuzz/markup-strings.ts) checks every output with
// real parsers; the named cases below are the ways in that were open.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import fc from 'fast-check';
import { JSDOM } from 'jsdom';
import { beforeAll, describe, expect, test } from 'vitest';
import { ExportError } from '../../src/export/export-error.js';
import { toCssKeyframes, toLottie, toSmil } from '../../src/export/index.js';
import { FormatError } from '../../src/format/format-error.js';
import { escapeCase, markupCase, markupCases, SLOTS, type Outcome } from '../fuzz/markup-strings.js';
import { thrown } from '../helpers/thrown.js';

const fixture = (name: string) => JSON.parse(readFileSync(resolve(import.meta.dirname, `../fixtures/format/v1/${name}.json`), 'utf8'));
const xml = (s: string) => new new JSDOM('').window.DOMParser().parseFromString(s, 'image/svg+xml');

describe('markup-significant strings in every string field, checked with real parsers', () => {
  // Starts jsdom (its parsers) before the timed tests.
  beforeAll(() => expect(escapeCase('x')).toEqual({ kind: 'result' }));
  // 300 seeded cases in all, in four tests (each well under the 2 s a test may take).
  const counts: Record<string, number> = { result: 0, typed: 0 };
  for (const seed of [2505, 2506, 2507, 2508]) {
    test(`seeded fuzz cases (seed ${seed}): every output parses to what the exporter means to write, or the value is refused with a typed error`, () => {
      fc.assert(fc.property(markupCases, (run) => {
        const o: Outcome = run();
        if (o.kind === 'violation') throw new Error(o.what);
        counts[o.kind]++;
      }), { numRuns: 75, seed });
    }, 20_000);
  }
  test('the seeded cases reached both endings: values taken (fields no exporter writes) and values refused', () => {
    expect(counts.result).toBeGreaterThan(20);
    expect(counts.typed).toBeGreaterThan(20);
  });

  test('every slot with the payload of the report, plain, in an array and as a getter that changes after the check', () => {
    const payload = '"/><script>alert(1)</script>';
    for (let s = 0; s < SLOTS.length; s++) {
      for (const wrap of ['plain', 'array', 'flip'] as const) {
        for (const stroked of [false, true]) {
          const o = markupCase(s, payload, wrap, stroked);
          expect(o.kind === 'violation' ? `${SLOTS[s].name} (${wrap}): ${o.what}` : 'ok').toBe('ok');
        }
      }
    }
    for (const v of ['"/><script>alert(1)</script>', ']]></style>', '\u000b\u0000\ud800', "'&amp;<"]) expect(escapeCase(v)).toEqual({ kind: 'result' });
  }, 20_000);

  test('Markup injection through stroke.cap: a cap that passes the check and then reads as "/><script> cannot reach toSmil or toCssKeyframes (was: a <script> element in the SVG)', () => {
    for (const field of ['cap', 'join'] as const) {
      for (const exporter of [(d: unknown) => toSmil(d as never, { frames: 2 }).svg, (d: unknown) => toCssKeyframes(d as never, { frames: 2 }).svg]) {
        const doc = fixture('stroke-x-to-check');
        let reads = 0;
        const valid = doc.stroke[field];
        Object.defineProperty(doc.stroke, field, { get: () => (reads++ === 0 ? valid : '"/><script>alert(1)</script>'), enumerable: true });
        let svg = '';
        try {
          svg = exporter(doc);
        } catch (e) {
          expect(e).toBeInstanceOf(FormatError);
          expect((e as FormatError).path).toBe(`$.stroke.${field}`);
          continue;
        }
        expect(xml(svg).getElementsByTagName('script').length).toBe(0);
        expect(svg).not.toContain('<script');
      }
    }
    // An array holding the name passes a string comparison: the writers take only their own constants.
    const doc = fixture('stroke-x-to-check');
    doc.stroke.cap = ['round'];
    expect(thrown(() => toSmil(doc, { frames: 2 }))).toMatchObject({ name: 'FormatError', path: '$.stroke.cap' });
    expect(thrown(() => toLottie(doc, { frames: 2 }))).toMatchObject({ name: 'FormatError', path: '$.stroke.cap' });
  });

  test('A colour holding a vertical tab or form feed is refused (was: taken by CSS_COLOR\'s \\s, and the SVG was not well-formed XML)', () => {
    const doc = fixture('square-to-circle');
    for (const color of ['rgb(1,\u000b2,3)', 'rgb(1,\f2,3)', 'rgb(1,\n2,3)', 'red;}</style><script>alert(1)</script>']) {
      for (const f of [toSmil, toCssKeyframes]) {
        const e = thrown(() => f(doc, { frames: 2, color }));
        expect(e).toBeInstanceOf(ExportError);
        expect((e as ExportError).path).toBe('options.color');
      }
    }
    // Spaces still separate.
    expect(xml(toSmil(doc, { frames: 2, color: 'rgb(31, 41, 55)' }).svg).documentElement.firstElementChild!.getAttribute('fill')).toBe('rgb(31, 41, 55)');
  });
});
