// Quadratic work before the limits are checked: path data and SVG files are counted first, then
// built. parsePath's `limits` count subpaths and drawing commands as written, by a scan that
// builds nothing; shapeFromPathData and the CLI's SVG reader apply READ_LIMITS before nesting.
import { describe, expect, test } from 'vitest';
import { InputError } from '../../src/cli/cli-error.js';
import { readSvg } from '../../src/cli/input/read-svg.js';
import { BlendInputError } from '../../src/shape/blend-input-error.js';
import { buildShape, READ_LIMITS } from '../../src/shape/build-shape.js';
import { findCountOverflow } from '../../src/svg/locate-commands.js';
import { parsePath } from '../../src/svg/parse-path.js';
import { shapeFromPathData } from '../../src/svg/shape-from-path-data.js';
import { SvgPathError } from '../../src/svg/svg-path-error.js';
import fc from 'fast-check';
import { hostileCountSvgs, manyElements, manySegments, manySubpaths } from '../fuzz/hostile-counts.js';
import { svgCase } from '../fuzz/targets.js';
import { thrown } from '../helpers/thrown.js';

describe('quadratic work before the limits: path data is counted first', () => {
  test('one path of 80,000 tiny subpaths stops at the subpath limit, naming it and the offset of the first subpath past it (was: all parsed, then 30 s nesting)', () => {
    const d = manySubpaths('grid', 80_000);
    const e = thrown(() => parsePath(d, { limits: { subpaths: 200 } })) as SvgPathError;
    expect(e).toBeInstanceOf(SvgPathError);
    expect(e.code).toBe('too-large');
    expect(e.limit).toBe('subpaths');
    // The 201st subpath: 200 squares written before it.
    const offset = manySubpaths('grid', 200).length;
    expect(e.offset).toBe(offset);
    expect(d.slice(e.offset, e.offset + 1)).toBe('M');
    expect(e.message).toMatch(/^Invalid SVG path data \(too-large\) at offset \d+: More than 200 subpaths, the limit/);
  });

  test('one subpath of 200,000 segments stops at the segment limit', () => {
    for (const c of ['L', 'C', 'A'] as const) {
      const d = manySegments(200_000, c);
      const e = thrown(() => parsePath(d, { limits: { segments: 10_000 } })) as SvgPathError;
      expect(e.code, c).toBe('too-large');
      expect(e.limit).toBe('segments');
      expect(e.message).toMatch(/More than 10000 drawing commands \(segments\), the limit/);
      expect(e.offset).toBe(manySegments(10_000, c).length - 1); // the 10,001st command (where the 10,000's "Z" is)
    }
  });

  test('counted as written: each moveto, each drawing command after Z, each implicit repeat; M and Z are not segments', () => {
    const counts = (d: string): [number, number] => {
      let s = 0;
      while (findCountOverflow(d, s, Infinity)) s++;
      let g = 0;
      while (findCountOverflow(d, Infinity, g)) g++;
      return [s, g];
    };
    expect(counts('M0 0 1 1 2 2')).toEqual([1, 2]); // the pairs after M are linetos
    expect(counts('M0 0L1 1 2 2 3 3Z')).toEqual([1, 3]);
    expect(counts('M0 0h1v1zl1 1z')).toEqual([2, 3]); // l after z begins a subpath
    expect(counts('M0 0m1 1M2 2')).toEqual([3, 0]);
    expect(counts('M0 0A1 1 0 1110 10')).toEqual([1, 1]); // arc flags as single digits
    expect(counts('')).toEqual([0, 0]);
    // The offsets are the commands' (implicit repeats: the first argument's).
    expect(findCountOverflow('M0 0L1 1 2 2', Infinity, 1)).toEqual({ limit: 'segments', offset: 9 });
    expect(findCountOverflow('M0 0 M5 5', 1, Infinity)).toEqual({ limit: 'subpaths', offset: 5 });
    // Text that is not path data is left to the parser, which says where.
    expect(findCountOverflow('M0 0 L1 x', 0, 0)).toEqual({ limit: 'subpaths', offset: 0 });
    expect(() => parsePath('M0 0 L1 x', { limits: { subpaths: 5 } })).toThrow(/\(syntax\)/);
  });

  test('within the limits, parsing gives exactly what it gives without them', () => {
    for (const d of [manySubpaths('nested', 50), manySegments(300, 'C'), 'M0 0h10v10h-10zm2 2h1v1h-1z', 'M0 0 L10 0 L10 10']) {
      expect(parsePath(d, { limits: { subpaths: 60, segments: 2000 } })).toEqual(parsePath(d));
    }
  });
});

describe('quadratic work before the limits: shapes are counted before nesting', () => {
  test('buildShape with limits refuses before any work, naming the count', () => {
    const contours = parsePath(manySubpaths('grid', 500));
    const e = thrown(() => buildShape(contours, 'nonzero', { contours: 400 })) as BlendInputError;
    expect(e).toBeInstanceOf(BlendInputError);
    expect([e.code, e.path]).toEqual(['too-large', 'contours']);
    expect(e.message).toBe('contours: 500 contours, more than the limit of 400');
    const segments = contours.reduce((n, c) => n + (c.points.length - 2) / 6, 0);
    expect(thrown(() => buildShape(contours, 'nonzero', { segments: segments - 1 }))).toMatchObject({ code: 'too-large', path: 'segments', message: `segments: ${segments} cubic segments, more than the limit of ${segments - 1}` });
    expect(buildShape(contours).contours.length).toBe(500); // no limit unless asked
  });

  test('shapeFromPathData reads at most READ_LIMITS by default (was: 80,000 subpaths nested for 30 s); limits raise it', () => {
    expect(READ_LIMITS).toEqual({ contours: 400, segments: 20_000 });
    const e = thrown(() => shapeFromPathData(manySubpaths('grid', 80_000))) as SvgPathError;
    expect([e.code, e.limit]).toEqual(['too-large', 'subpaths']);
    expect(thrown(() => shapeFromPathData(manySegments(30_000)))).toMatchObject({ code: 'too-large', limit: 'segments' });
    expect(shapeFromPathData(manySubpaths('grid', 401), 'nonzero', { limits: { contours: 401 } }).contours.length).toBe(401);
    // Nested circles, the slowest kind to nest, are read at the limit.
    const nested = shapeFromPathData(manySubpaths('circles', 400));
    expect(nested.contours.map((c) => c.depth)).toEqual(Array.from({ length: 400 }, (_, i) => 399 - i));
  }, 20_000);
});

describe('quadratic work before the limits: the SVG reader counts contours as it walks', () => {
  test('a file of 20,000 <path> elements stops at the element that passes the limit (was: every element read, then nested)', () => {
    const e = thrown(() => readSvg(manyElements(20_000, 'path'), 'many.svg')) as InputError;
    expect(e).toBeInstanceOf(InputError);
    expect(e.code).toBe('svg-too-large');
    expect(e.message).toMatch(/^many\.svg:1:\d+: <path> \(element 402\): brings the contours read to 401, more than the limit of 400/);
  });

  test('one <path> of 8,000 subpaths is refused by its count', () => {
    const e = thrown(() => readSvg(`<svg xmlns="http://www.w3.org/2000/svg"><path d="${manySubpaths('grid', 8_000)}"/></svg>`, 'one.svg')) as InputError;
    expect(e.code).toMatch(/^svg-(too-large|path-too-large)$/);
    expect(e.message).toMatch(/more than the limit of 400|More than 400 subpaths/);
  });

  test('one <path> of 80,000 subpaths stops parsing at the first subpath past the limit (was: every subpath parsed, 3 s)', () => {
    const d = manySubpaths('grid', 80_000);
    const e = thrown(() => readSvg(`<svg xmlns="http://www.w3.org/2000/svg"><path d="${d}"/></svg>`, 'one.svg')) as InputError;
    expect(e).toBeInstanceOf(InputError);
    expect(e.code).toBe('svg-path-too-large');
    // Named at the offset of subpath 401 in the attribute: nothing after it was parsed.
    const cause = e.cause as SvgPathError;
    expect(cause).toBeInstanceOf(SvgPathError);
    expect(cause.code).toBe('too-large');
    expect(cause.offset).toBeLessThan(d.length / 100);
  });

  test('an SVG of more than 100,000 tags is refused before its XML is validated or parsed', () => {
    const text = `<svg xmlns="http://www.w3.org/2000/svg">${'<g/>'.repeat(100_001)}</svg>`;
    const e = thrown(() => readSvg(text, 'tags.svg')) as InputError;
    expect(e).toBeInstanceOf(InputError);
    expect(e.code).toBe('svg-too-large');
    expect(e.message).toBe('tags.svg: more than 100000 tags (an SVG of at most 400 shapes needs far fewer)');
    // 99,990 empty groups are still read (they draw nothing).
    expect(readSvg(`<svg xmlns="http://www.w3.org/2000/svg">${'<g/>'.repeat(99_990)}<rect width="1" height="1"/></svg>`, 'ok.svg').contours).toHaveLength(1);
  });

  test('a file at the limit reads', () => {
    expect(readSvg(manyElements(400, 'rect'), 'ok.svg').contours.length).toBe(400);
  });
});

describe('counts far past the limits, sampled (the fuzz class of test/fuzz/hostile-counts.ts)', () => {
  test('SVG files of many elements or subpaths: a typed error naming the limit (seeded property)', () => {
    fc.assert(fc.property(hostileCountSvgs, (text) => {
      expect(svgCase(text)).toMatchObject({ kind: 'typed', code: expect.stringMatching(/^svg-(too-large|path-too-large)$/) });
    }), { numRuns: 5 });
  }, 20_000);
});
