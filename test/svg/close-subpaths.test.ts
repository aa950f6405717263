// closeSubpaths: what a renderer fills. An open subpath gets exactly the segment `Z` would have
// added; closed ones are untouched.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { closeSubpaths } from '../../src/svg/close-subpaths.js';
import { parsePath } from '../../src/svg/parse-path.js';
import { arbCoord } from '../helpers/arbitraries.js';

/** Path data of one subpath from points and a command per segment (L or C or Q). */
const arbSubpath = fc
  .tuple(fc.tuple(arbCoord(), arbCoord()), fc.array(fc.tuple(fc.constantFrom('L', 'Q', 'C'), fc.array(arbCoord(), { minLength: 6, maxLength: 6 })), { minLength: 1, maxLength: 6 }))
  .map(([[x, y], segs]) => `M${x} ${y}` + segs.map(([c, v]) => (c === 'L' ? `L${v[0]} ${v[1]}` : c === 'Q' ? `Q${v.slice(0, 4).join(' ')}` : `C${v.join(' ')}`)).join(''));

/** The same, on integer coordinates: no segment is short enough for parsing to drop it. */
const arbPlainSubpath = fc
  .tuple(fc.tuple(fc.integer({ min: -50, max: 50 }), fc.integer({ min: -50, max: 50 })), fc.array(fc.tuple(fc.integer({ min: -50, max: 50 }), fc.integer({ min: -50, max: 50 })), { minLength: 1, maxLength: 6 }))
  .map(([[x, y], ps]) => `M${x} ${y}` + ps.map(([a, b]) => `L${a} ${b}`).join(''));

describe('parsePath(d, { closeSubpaths: true })', () => {
  test('reads every subpath as if it ended with Z, bit for bit, degenerate data included', () => {
    fc.assert(
      fc.property(fc.array(arbSubpath, { minLength: 1, maxLength: 3 }), (subs) => {
        expect(parsePath(subs.join(''), { closeSubpaths: true })).toEqual(parsePath(subs.map((d) => `${d}Z`).join('')));
      }),
      { numRuns: 300 },
    );
  });
});

describe('closeSubpaths', () => {
  test('an open contour becomes what Z would have made of it, bit for bit', () => {
    fc.assert(
      fc.property(arbPlainSubpath, (d) => {
        expect(closeSubpaths(parsePath(d))).toEqual(parsePath(`${d}Z`));
      }),
      { numRuns: 300 },
    );
  });

  test('several subpaths: each closed on its own, closed ones returned as they are', () => {
    const cs = parsePath('M0 0H10V10H0ZM2 2V8H8V2M20 0L30 0L25 5');
    const out = closeSubpaths(cs);
    expect(out[0]).toBe(cs[0]);
    expect(out.map((c) => c.closed)).toEqual([true, true, true]);
    expect(out).toEqual(parsePath('M0 0H10V10H0ZM2 2V8H8V2ZM20 0L30 0L25 5Z'));
  });

  test('an open subpath that already ends at its start gets no extra segment', () => {
    const [c] = closeSubpaths(parsePath('M0 0H10V10L0 0'));
    expect(c.closed).toBe(true);
    expect(c.points.length).toBe(2 + 6 * 3);
    expect(c.points.slice(-2)).toEqual([0, 0]);
  });

  test('the input is not modified', () => {
    const cs = parsePath('M3,3V21H21V3');
    const before = JSON.stringify(cs);
    closeSubpaths(cs);
    expect(JSON.stringify(cs)).toBe(before);
  });
});
