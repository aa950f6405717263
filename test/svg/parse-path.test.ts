// Tests for parsePath: command semantics (SVG 1.1 §8.3), exact conversions, clean-up rules,
// errors, and metamorphic/round-trip properties over random path data.

import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { contoursToPathData, parsePath, SvgPathError } from '../../src/svg/index.js';
import {
  arbCommands,
  arbWrittenPath,
  captureError,
  cubicAt,
  expectSameContours,
  segment,
  segmentCount,
  type WrittenCommand,
} from './svg-test-utils.js';

const line = (x0: number, y0: number, x: number, y: number) => [
  x0 + (x - x0) / 3, y0 + (y - y0) / 3, x0 + (2 * (x - x0)) / 3, y0 + (2 * (y - y0)) / 3, x, y,
];

describe('parsePath: commands', () => {
  test('M L with H/V and their relative forms give exact line cubics', () => {
    const [c] = parsePath('M 1 2 L 4 2 H 7 V 11 h -3 v -6 l -3 0');
    expect(c.closed).toBe(false);
    expect(c.points).toEqual([
      1, 2,
      ...line(1, 2, 4, 2), ...line(4, 2, 7, 2), ...line(7, 2, 7, 11),
      ...line(7, 11, 4, 11), ...line(4, 11, 4, 5), ...line(4, 5, 1, 5),
    ]);
  });

  test('line cubics are the same line with the same uniform parametrisation', () => {
    fc.assert(fc.property(
      fc.array(fc.double({ min: -1e6, max: 1e6, noNaN: true }), { minLength: 4, maxLength: 4 }),
      ([x0, y0, x, y]) => {
        fc.pre(Math.max(Math.abs(x - x0), Math.abs(y - y0)) > 1e-3);
        const [c] = parsePath(`M ${x0} ${y0} L ${x} ${y}`);
        const scale = Math.max(1, Math.abs(x0), Math.abs(y0), Math.abs(x), Math.abs(y));
        for (let i = 0; i <= 32; i++) {
          const t = i / 32;
          const [px, py] = cubicAt(c.points, t);
          expect(Math.abs(px - (x0 + t * (x - x0)))).toBeLessThan(1e-14 * scale);
          expect(Math.abs(py - (y0 + t * (y - y0)))).toBeLessThan(1e-14 * scale);
        }
        expect(c.points[6] === x && c.points[7] === y).toBe(true); // end copied exactly
      }));
  });

  test('C is kept as written; implicit repeats split into one segment per argument group', () => {
    const a = parsePath('M 0 0 C 1 2 3 4 5 6 7 8 9 10 11 12');
    const b = parsePath('M 0 0 C 1 2 3 4 5 6 C 7 8 9 10 11 12');
    expect(a[0].points).toEqual([0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]);
    expectSameContours(a, b);
  });

  test('coordinates after M/m are implicit L/l; a leading m is absolute', () => {
    expectSameContours(parsePath('M 0 0 1 1 2 3'), parsePath('M 0 0 L 1 1 L 2 3'));
    expectSameContours(parsePath('m 1 1 2 2 1 0'), parsePath('M 1 1 L 3 3 L 4 3'));
    expectSameContours(parsePath('M 0 0 H 1 2 3 V 4 5'), parsePath('M 0 0 H 1 H 2 H 3 V 4 V 5'));
    expectSameContours(parsePath('M 0 0 Q 1 1 2 0 3 -1 4 0'), parsePath('M 0 0 Q 1 1 2 0 Q 3 -1 4 0'));
    expectSameContours(
      parsePath('M 0 0 A 5 5 0 0 1 10 0 5 5 0 1 0 20 0'),
      parsePath('M 0 0 A 5 5 0 0 1 10 0 A 5 5 0 1 0 20 0'),
    );
  });

  test('compact spellings from real files: adjacent signs, ".5.5", flags written together', () => {
    expectSameContours(parsePath('M.5.5L-1-1e1'), parsePath('M 0.5 0.5 L -1 -10'));
    expectSameContours(parsePath('M0 0a1 1 0 1110 10'), parsePath('M 0 0 a 1 1 0 1 1 10 10'));
  });

  test('S reflects the previous C/S second control point about the current point (hand-computed)', () => {
    // C ends at (5,5) with c2 = (3,4): reflection 2·(5,5) − (3,4) = (7,6).
    const [c] = parsePath('M 0 0 C 1 2 3 4 5 5 S 9 8 10 10 s 1 1 2 0');
    expect(segment(c, 1)).toEqual([5, 5, 7, 6, 9, 8, 10, 10]);
    // Then s after S: reflection of (9,8) about (10,10) is (11,12); relative args from (10,10).
    expect(segment(c, 2)).toEqual([10, 10, 11, 12, 11, 11, 12, 10]);
  });

  test('S after a non-cubic command uses the current point as first control point', () => {
    expect(segment(parsePath('M 0 0 L 4 0 S 6 2 8 0')[0], 1)).toEqual([4, 0, 4, 0, 6, 2, 8, 0]);
    expect(segment(parsePath('M 0 0 Q 2 2 4 0 S 6 2 8 0')[0], 1)).toEqual([4, 0, 4, 0, 6, 2, 8, 0]);
    expect(parsePath('M 3 3 S 6 2 8 0')[0].points).toEqual([3, 3, 3, 3, 6, 2, 8, 0]);
  });

  test('T reflects the previous Q/T control point, chained (hand-computed)', () => {
    // Q control (2,4) ending at (4,0) → T control (6,-4); next T: reflection of (6,-4) about (8,0) = (10,4).
    expectSameContours(
      parsePath('M 0 0 Q 2 4 4 0 T 8 0 t 4 0'),
      parsePath('M 0 0 Q 2 4 4 0 Q 6 -4 8 0 Q 10 4 12 0'),
    );
  });

  test('T after a non-quadratic command has its control point at the current point', () => {
    expectSameContours(parsePath('M 0 0 C 1 1 2 1 3 0 T 6 3'), parsePath('M 0 0 C 1 1 2 1 3 0 Q 3 0 6 3'));
    expectSameContours(parsePath('M 0 0 L 3 0 T 6 3'), parsePath('M 0 0 L 3 0 Q 3 0 6 3'));
  });

  test('quadratic degree elevation is exact (quadratic vs cubic at many t)', () => {
    const coord = fc.double({ min: -1000, max: 1000, noNaN: true });
    fc.assert(fc.property(fc.array(coord, { minLength: 6, maxLength: 6 }), ([x0, y0, qx, qy, x, y]) => {
      fc.pre(Math.max(Math.abs(x - x0), Math.abs(y - y0), Math.abs(qx - x0), Math.abs(qy - y0)) > 1e-6);
      const [c] = parsePath(`M ${x0} ${y0} Q ${qx} ${qy} ${x} ${y}`);
      expect(segmentCount(c)).toBe(1);
      const scale = Math.max(1, ...[x0, y0, qx, qy, x, y].map(Math.abs));
      for (let i = 0; i <= 64; i++) {
        const t = i / 64;
        const s = 1 - t;
        const qxT = s * s * x0 + 2 * s * t * qx + t * t * x;
        const qyT = s * s * y0 + 2 * s * t * qy + t * t * y;
        const [px, py] = cubicAt(c.points, t);
        expect(Math.abs(px - qxT) / scale).toBeLessThan(1e-12);
        expect(Math.abs(py - qyT) / scale).toBeLessThan(1e-12);
      }
    }));
  });

  test('absolute, relative and implicit-repeat spellings of the same path give identical geometry', () => {
    // Small integer coordinates keep every relative sum exact, so equality is bit for bit.
    const int = fc.integer({ min: -20, max: 20 });
    const arbAbs = fc.array(
      fc.oneof(
        fc.tuple(fc.constantFrom('M', 'L', 'T'), int, int).map(([l, x, y]) => ({ letter: l, args: [x, y] })),
        fc.tuple(fc.constantFrom('H', 'V'), int).map(([l, v]) => ({ letter: l, args: [v] })),
        fc.tuple(fc.constantFrom('S', 'Q'), int, int, int, int).map(([l, ...a]) => ({ letter: l, args: a })),
        fc.tuple(int, int, int, int, int, int).map((a) => ({ letter: 'C', args: a })),
        fc.tuple(fc.integer({ min: 0, max: 30 }), fc.integer({ min: 0, max: 30 }), fc.integer({ min: -90, max: 90 }),
          fc.boolean(), fc.boolean(), int, int)
          .map(([rx, ry, r, la, sw, x, y]) => ({ letter: 'A', args: [rx, ry, r, la ? 1 : 0, sw ? 1 : 0, x, y] })),
        fc.constant({ letter: 'Z', args: [] as number[] }),
      ),
      { maxLength: 15 },
    );
    fc.assert(fc.property(int, int, arbAbs, (x0, y0, rest) => {
      const abs: WrittenCommand[] = [{ letter: 'M', args: [x0, y0] }, ...rest];
      const absolute = abs.map((c) => `${c.letter} ${c.args.join(' ')}`).join(' ');
      const relative = toRelative(abs).map((c) => `${c.letter}${c.args.join(',')}`).join('');
      const compact = abs.map((c, i) => (i > 0 && c.letter === abs[i - 1].letter && c.letter !== 'Z' && c.letter !== 'M'
        ? ' ' : c.letter) + c.args.join(' ')).join('');
      const expected = parsePath(absolute);
      expectSameContours(parsePath(relative), expected);
      expectSameContours(parsePath(compact), expected);
    }));
  });
});

/** Rewrites absolute commands as relative ones (SVG 1.1 §8.3.2: offsets from the current point). */
function toRelative(cmds: readonly WrittenCommand[]): WrittenCommand[] {
  let cx = 0, cy = 0, sx = 0, sy = 0;
  return cmds.map(({ letter, args }) => {
    const a = [...args];
    const rel = (i: number, d: number) => { a[i] -= d; };
    switch (letter) {
      case 'M': rel(0, cx); rel(1, cy); [cx, cy, sx, sy] = [args[0], args[1], args[0], args[1]]; break;
      case 'L': case 'T': rel(0, cx); rel(1, cy); [cx, cy] = [args[0], args[1]]; break;
      case 'H': rel(0, cx); cx = args[0]; break;
      case 'V': rel(0, cy); cy = args[0]; break;
      case 'C': for (let i = 0; i < 6; i++) rel(i, i % 2 ? cy : cx); [cx, cy] = [args[4], args[5]]; break;
      case 'S': case 'Q': for (let i = 0; i < 4; i++) rel(i, i % 2 ? cy : cx); [cx, cy] = [args[2], args[3]]; break;
      case 'A': rel(5, cx); rel(6, cy); [cx, cy] = [args[5], args[6]]; break;
      case 'Z': [cx, cy] = [sx, sy]; break;
    }
    return { letter: letter.toLowerCase(), args: a };
  });
}

describe('parsePath: Z and subpaths', () => {
  test('Z appends an explicit closing line and closes exactly', () => {
    const [c] = parsePath('M 0 0 L 10 0 L 10 10 Z');
    expect(c.closed).toBe(true);
    expect(segmentCount(c)).toBe(3);
    expect(segment(c, 2)).toEqual([10, 10, ...line(10, 10, 0, 0)]);
  });

  test('no closing segment when the current point already is the start', () => {
    const [c] = parsePath('M 0 0 L 10 0 L 10 10 L 0 0 Z');
    expect(segmentCount(c)).toBe(3);
    expect(c.closed).toBe(true);
  });

  test('closure is bit-exact even when relative rounding leaves the current point a hair off', () => {
    // 0.1 + 0.3 − 0.3 = 0.10000000000000003 ≠ 0.1: the sub-tolerance closing line is dropped
    // and the last end point is the start point's numbers.
    const [c] = parsePath('m 0.1 0.2 l 0.3 0.4 l 0.2 -0.1 l -0.5 -0.3 z');
    const p = c.points;
    expect(c.closed).toBe(true);
    expect(Object.is(p[p.length - 2], p[0]) && Object.is(p[p.length - 1], p[1])).toBe(true);
    expect(segmentCount(c)).toBe(3);
  });

  test('after Z the next command starts at the subpath start; m after z is relative to it', () => {
    const r = parsePath('M 1 1 L 5 1 L 5 5 Z l 2 0 m 1 1 l 1 0');
    expect(r).toHaveLength(3);
    expect(r[1].points).toEqual([1, 1, ...line(1, 1, 3, 1)]);
    expect(r[1].closed).toBe(false);
    expect(r[2].points.slice(0, 2)).toEqual([4, 2]); // (3,1) + (1,1)
  });

  test('an open subpath that returns to its start stays open (SVG: caps, not a join)', () => {
    const [c] = parsePath('M 0 0 L 10 0 L 10 10 L 0 0');
    expect(c.closed).toBe(false);
    expect(segmentCount(c)).toBe(3);
  });

  test('multiple subpaths, closed and open, in document order', () => {
    const r = parsePath('M0 0h10v10h-10z M20 0 L30 0 M 40 0 C 41 1 42 1 43 0 Z');
    expect(r.map((c) => [c.closed, segmentCount(c)])).toEqual([[true, 4], [false, 1], [true, 2]]);
  });

  test('subpaths that draw nothing are dropped; empty data gives []', () => {
    expect(parsePath('')).toEqual([]);
    expect(parsePath(' \n\t ')).toEqual([]);
    expect(parsePath('M 5 5')).toEqual([]);
    expect(parsePath('M 0 0 Z')).toEqual([]);
    expect(parsePath('M 0 0 Z Z z')).toEqual([]);
    expect(parsePath('M 1 1 L 1 1 L 1 1 Z')).toEqual([]);
    const r = parsePath('M 0 0 M 5 5 L 6 6 M 9 9');
    expect(r).toHaveLength(1);
    expect(r[0].points.slice(0, 2)).toEqual([5, 5]);
  });
});

describe('parsePath: zero-length segments', () => {
  test('duplicate points and all-equal cubics are dropped; loops are kept', () => {
    const [c] = parsePath('M 0 0 L 0 0 L 10 0 L 10 0 C 10 0 10 0 10 0 l 0 0 L 10 10 C 11 11 9 11 10 10');
    expect(c.points).toEqual([0, 0, ...line(0, 0, 10, 0), ...line(10, 0, 10, 10), 11, 11, 9, 11, 10, 10]);
  });

  test('"zero" is relative to the path extent (ZERO_LENGTH_RELATIVE_TOLERANCE × extent)', () => {
    // Extent 1: a 1e-13 step is below 1e-12 and dropped; the next segment starts at (0,0).
    const [c] = parsePath('M 0 0 L 1e-13 0 L 1 0');
    expect(segmentCount(c)).toBe(1);
    expect(c.points.slice(0, 2)).toEqual([0, 0]);
    expect(c.points.slice(-2)).toEqual([1, 0]);
    // The same step in a tiny path is real geometry.
    expect(segmentCount(parsePath('M 0 0 L 1e-13 0 L 1e-12 0')[0])).toBe(2);
    // Arcs that end where they start are omitted (SVG 1.1 F.6.2).
    expect(segmentCount(parsePath('M 5 5 A 3 3 0 1 1 5 5 L 6 6')[0])).toBe(1);
  });

  test('scaling the data by 2^k scales the output exactly (scale-invariant clean-up, incl. arcs)', () => {
    const k = fc.integer({ min: -60, max: 60 });
    const coord = fc.oneof(fc.constantFrom(0, 1, 2, 10), fc.integer({ min: -50, max: 50 }),
      fc.double({ min: -100, max: 100, noNaN: true }).filter((v) => v === 0 || Math.abs(v) > 1e-200));
    // Radii and coordinates far from under/overflow, so that the scaling itself is exact.
    const radius = fc.oneof(fc.constantFrom(0, 1, 5, 1e-3, 1e6), fc.double({ min: 1e-3, max: 500, noNaN: true }));
    fc.assert(fc.property(arbCommands(coord, 10, radius), k, (cmds, e) => {
      const f = 2 ** e;
      const scaled = cmds.map((c) => ({
        letter: c.letter,
        args: c.letter.toUpperCase() === 'A'
          ? c.args.map((v, i) => (i === 2 || i === 3 || i === 4 ? v : v * f))
          : c.args.map((v) => v * f),
      }));
      const write = (cs: WrittenCommand[]) => cs.map((c) => c.letter + ' ' + c.args.join(' ')).join(' ');
      const a = parsePath(write(cmds)).map((c) => ({ closed: c.closed, points: c.points.map((v) => v * f) }));
      expectSameContours(parsePath(write(scaled)), a);
    }));
  });
});

/**
 * Parses random data; the only acceptable failure is 'non-finite', for arcs whose SVG geometry
 * genuinely leaves the double range (e.g. rx = 1, ry = 5e-324 tilted against a 1e200 chord:
 * F.6.6 scales the radii to ~1e500). Such cases are skipped.
 */
function parseOrSkip(d: string) {
  try {
    return parsePath(d);
  } catch (e) {
    expect(e).toBeInstanceOf(SvgPathError);
    expect((e as SvgPathError).code).toBe('non-finite');
    fc.pre(false);
    return [];
  }
}

describe('parsePath: output invariants and round trip over random data', () => {
  test('output is finite, well-formed, closed contours close bit for bit', () => {
    fc.assert(fc.property(arbWrittenPath(), (d) => {
      for (const c of parseOrSkip(d)) {
        expect((c.points.length - 2) % 6).toBe(0);
        expect(c.points.length).toBeGreaterThanOrEqual(8);
        expect(c.points.every(Number.isFinite)).toBe(true);
        const p = c.points;
        if (c.closed) expect(p[p.length - 2] === p[0] && p[p.length - 1] === p[1]).toBe(true);
      }
    }), { numRuns: 500 });
  });

  test('parse → serialise → parse is the identity on parsed contours, and serialising is stable', () => {
    fc.assert(fc.property(arbWrittenPath(), (d) => {
      const once = parseOrSkip(d);
      const text = contoursToPathData(once);
      const twice = parsePath(text);
      expectSameContours(twice, once);
      expect(contoursToPathData(twice)).toBe(text);
    }), { numRuns: 500 });
  });
});

describe('parsePath: errors', () => {
  test.each([
    ['M 10 10 L 1e', 12], // truncated exponent: the parser stops at the end of the input
    ['M 0 0 L 10', 10], // odd number of coordinates
    ['L 0 0', 0], // no leading moveto
    ['M 0 0 X 1 1', 6], // unknown command letter
    ['hello', 0],
    ['M 0 0 A 1 1 0 2 0 1 1', 14], // a flag must be 0 or 1
    ['M 0 0 A -1 1 0 0 0 1 1', 8], // negative radius: svg-path-parser's grammar rejects it
    ['M0 0z10 10', 5], // numbers after Z (SVG 2 only)
    ['M 0 0 L NaN 1', 8],
    ['M 0 0 L Infinity 1', 8],
    ['M 0,0, L 1 1', 7], // a comma must be followed by a number: reported at the L
  ])('%j → syntax error at offset %i', (d, offset) => {
    const err = captureError(() => parsePath(d));
    expect(err).toBeInstanceOf(SvgPathError);
    expect(err).toBeInstanceOf(Error);
    expect(err).toMatchObject({ name: 'SvgPathError', code: 'syntax', offset });
    expect((err as Error).cause).toBeDefined();
  });

  test.each([
    ['M 10 10 L 1e400 0', 10],
    ['M 0 0 L 1 -1e999', 10],
    ['M0 0a1 1 0 1 1 1e400 0', 15],
    ['M 0 0 A 1e999 1 0 0 1 1 1', 8],
    ['M 1E309,0', 2],
  ])('%j → non-finite at the offset of the number (%i)', (d, offset) => {
    expect(captureError(() => parsePath(d))).toMatchObject({ code: 'non-finite', offset });
  });

  test('coordinates that overflow once made absolute → non-finite at the command', () => {
    expect(captureError(() => parsePath('M 1e308 0 l 1e308 0'))).toMatchObject({ code: 'non-finite', offset: 10 });
    // Implicit repeat: the offending command starts at its first number.
    const d = 'M 1e308 0 l 1 1 1e308 0';
    expect(captureError(() => parsePath(d))).toMatchObject({ code: 'non-finite', offset: d.lastIndexOf('1e308') });
    // S reflection 2·1e308 − (−1e308) overflows.
    const s = 'M 0 0 C 0 0 -1e308 0 1e308 0 S 0 0 0 0';
    expect(captureError(() => parsePath(s))).toMatchObject({ code: 'non-finite', offset: s.indexOf('S') });
  });

  test('lines between huge finite coordinates do not overflow', () => {
    const [c] = parsePath('M -1.7e308 0 L 1.7e308 0');
    expect(c.points.every(Number.isFinite)).toBe(true);
    expect(c.points[2]).toBeCloseTo(-1.7e308 / 3, -300);
  });

  test('the message quotes the input around the offset with a caret and shows an example', () => {
    const d = 'M 0 0 L 10 10 L 20 20 L 30 30 L 40 40 L 50 50 X 1 1 L 60 60 L 70 70 L 80 80 L 90 90';
    const err = captureError(() => parsePath(d)) as SvgPathError;
    expect(err.offset).toBe(d.indexOf('X'));
    const [first, snippet, caret, example] = err.message.split('\n');
    expect(first).toContain(`(syntax) at offset ${err.offset}`);
    expect(snippet.startsWith('  …') && snippet.endsWith('…')).toBe(true);
    expect(snippet[caret.indexOf('^')]).toBe('X');
    expect(example).toMatch(/^Path data looks like "M /);
  });

  test('newlines in the snippet do not break the caret alignment', () => {
    const err = captureError(() => parsePath('M 0 0\nL 1 1\n\tQ 1')) as SvgPathError;
    const [, snippet, caret] = err.message.split('\n');
    expect(snippet.slice(2)).toBe('M 0 0 L 1 1  Q 1');
    expect(caret.indexOf('^')).toBe(2 + err.offset);
  });

  test('non-string input is a TypeError', () => {
    for (const v of [undefined, null, 42, ['M 0 0 L 1 1'], { d: 'M 0 0' }]) {
      expect(() => parsePath(v as unknown as string)).toThrow(TypeError);
    }
  });
});
