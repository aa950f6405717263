// Test-only helpers for the svg area: cubic evaluation, error capture, contour comparison and
// fast-check generators of SVG path data biased toward degenerate input.

import fc from 'fast-check';
import { expect } from 'vitest';
import type { CubicContour } from '../../src/shape/types.js';

/** Runs `f` and returns what it throws (fails the test if it returns normally). */
export function captureError(f: () => unknown): unknown {
  try {
    f();
  } catch (e) {
    return e;
  }
  throw new Error('expected the call to throw');
}

/** Point on the cubic Bézier (p0, p1, p2, p3) at t, Bernstein form. */
export function cubicAt(p: readonly number[], t: number): [number, number] {
  const s = 1 - t;
  const b0 = s * s * s;
  const b1 = 3 * s * s * t;
  const b2 = 3 * s * t * t;
  const b3 = t * t * t;
  return [
    b0 * p[0] + b1 * p[2] + b2 * p[4] + b3 * p[6],
    b0 * p[1] + b1 * p[3] + b2 * p[5] + b3 * p[7],
  ];
}

/** The 8 numbers (p0, c1, c2, end) of segment `s` of a contour. */
export function segment(c: CubicContour, s: number): number[] {
  return c.points.slice(6 * s, 6 * s + 8);
}

/** Number of segments of a contour. */
export function segmentCount(c: CubicContour): number {
  return (c.points.length - 2) / 6;
}

/** Strict structural equality with `===` per number (so 0 and −0 are equal, nothing else is). */
export function expectSameContours(a: readonly CubicContour[], b: readonly CubicContour[]): void {
  expect(a.length).toBe(b.length);
  a.forEach((ca, i) => {
    const cb = b[i];
    expect(ca.closed).toBe(cb.closed);
    expect(ca.points.length).toBe(cb.points.length);
    const diff = ca.points.findIndex((v, k) => v !== cb.points[k]);
    if (diff >= 0) {
      expect.fail(`contour ${i}: points[${diff}] ${ca.points[diff]} !== ${cb.points[diff]}`);
    }
  });
}

// ---------------------------------------------------------------------------------------------
// Random path data

/** One command as written: a letter and its numeric arguments (flags as 0/1). */
export interface WrittenCommand {
  readonly letter: string;
  readonly args: readonly number[];
}

const ARITY: Record<string, number> = { M: 2, L: 2, T: 2, H: 1, V: 1, C: 6, S: 4, Q: 4, A: 7, Z: 0 };

/** Coordinates biased toward degeneracy: a small pool (repeated points, collinear controls),
 * plus ordinary doubles, tiny and huge magnitudes. */
export const arbCoordinate: fc.Arbitrary<number> = fc.oneof(
  { weight: 5, arbitrary: fc.constantFrom(0, 1, 2, -1, 10, 0.5) },
  { weight: 3, arbitrary: fc.integer({ min: -100, max: 100 }) },
  { weight: 3, arbitrary: fc.double({ min: -1000, max: 1000, noNaN: true }) },
  { weight: 1, arbitrary: fc.double({ min: -1e-200, max: 1e-200, noNaN: true }) },
  { weight: 1, arbitrary: fc.constantFrom(1e200, -1e200, 3e150, 1e-300, 5e-324) },
);

/** Arc radii: nice values, ordinary doubles, and extremes (subnormal, huge). */
export const arbRadius: fc.Arbitrary<number> = fc.oneof(
  { weight: 3, arbitrary: fc.constantFrom(0, 1, 5, 10, 1e-3, 1e6) },
  { weight: 3, arbitrary: fc.double({ min: 0, max: 500, noNaN: true }) },
  { weight: 1, arbitrary: fc.constantFrom(5e-324, 1e-300, 1e200, 1.7e308) },
);

/** One random command (letter case random), arguments by the command's arity. */
export function arbCommand(
  coordinate: fc.Arbitrary<number> = arbCoordinate,
  radius: fc.Arbitrary<number> = arbRadius,
): fc.Arbitrary<WrittenCommand> {
  return fc
    .tuple(fc.constantFrom(...'MLHVCSQTAZ'), fc.boolean(), fc.array(coordinate, { minLength: 7, maxLength: 7 }),
      radius, radius, fc.integer({ min: -360, max: 360 }), fc.boolean(), fc.boolean())
    .map(([letter, lower, xs, rx, ry, rot, large, sweep]) => {
      const l = lower ? letter.toLowerCase() : letter;
      if (letter === 'A') return { letter: l, args: [rx, ry, rot, large ? 1 : 0, sweep ? 1 : 0, xs[0], xs[1]] };
      return { letter: l, args: xs.slice(0, ARITY[letter]) };
    });
}

/** A random command list that starts with a moveto. */
export function arbCommands(
  coordinate: fc.Arbitrary<number> = arbCoordinate,
  maxLength = 12,
  radius: fc.Arbitrary<number> = arbRadius,
): fc.Arbitrary<WrittenCommand[]> {
  return fc
    .tuple(fc.boolean(), coordinate, coordinate, fc.array(arbCommand(coordinate, radius), { maxLength }))
    .map(([lower, x, y, rest]) => [{ letter: lower ? 'm' : 'M', args: [x, y] }, ...rest]);
}

/** Number spellings that all read back to `n`: "0.5", ".5", "5e-1", "5E-1"… */
function spell(n: number, variant: number): string {
  const s = String(n);
  switch (variant % 4) {
    case 1: return s.replace(/^(-?)0\./, '$1.');
    case 2: return n.toExponential();
    case 3: return n.toExponential().toUpperCase().replace('E+', 'E');
    default: return s;
  }
}

/**
 * Writes commands as path data, with random but valid formatting: separators from
 * {" ", ",", "\n\t", ""} (empty only where the grammar allows it), number spellings varied,
 * and a letter repeated or left implicit at random.
 */
export function arbWrittenPath(commands: fc.Arbitrary<WrittenCommand[]> = arbCommands()): fc.Arbitrary<string> {
  return fc
    .tuple(commands, fc.array(fc.nat(), { minLength: 200, maxLength: 200 }))
    .map(([cmds, noise]) => {
      let k = 0;
      const rnd = () => noise[k++ % noise.length];
      type Tok = { text: string; kind: 'letter' | 'number' | 'flag' };
      const toks: Tok[] = [];
      let prevLetter = '';
      for (const c of cmds) {
        // Implicit repeat: omit the letter when it repeats (and is not Z / the M→L case).
        const canOmit = c.letter === prevLetter && c.letter.toUpperCase() !== 'Z' && c.letter.toUpperCase() !== 'M';
        if (!(canOmit && rnd() % 2 === 0)) toks.push({ text: c.letter, kind: 'letter' });
        c.args.forEach((a, i) => {
          const isFlag = c.letter.toUpperCase() === 'A' && (i === 3 || i === 4);
          toks.push(isFlag ? { text: String(a), kind: 'flag' } : { text: spell(a, rnd()), kind: 'number' });
        });
        prevLetter = c.letter;
      }
      let out = rnd() % 3 === 0 ? ' ' : '';
      toks.forEach((t, i) => {
        if (i > 0) {
          const prev = toks[i - 1];
          const tight =
            t.kind === 'letter' || prev.kind === 'letter' ||
            prev.kind === 'flag' ||
            (t.kind === 'number' && /^[-+]/.test(t.text)) ||
            (t.kind === 'number' && t.text.startsWith('.') && /[.eE]/.test(prev.text));
          const seps = tight ? ['', ' ', ',', '\n\t'] : [' ', ',', ' , ', '\n\t'];
          let sep = seps[rnd() % seps.length];
          // A comma may not follow or precede a letter, nor start the data.
          if (sep.includes(',') && (t.kind === 'letter' || prev.kind === 'letter')) sep = ' ';
          out += sep;
        }
        out += t.text;
      });
      return out + (rnd() % 3 === 0 ? '\n' : '');
    });
}
