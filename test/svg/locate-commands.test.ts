// Tests for locateCommands, the offset scanner behind SvgPathError offsets: it must agree with
// svg-path-parser command by command (same count, same numbers) on any valid path data.

import fc from 'fast-check';
import svgPathParser from 'svg-path-parser';
import { describe, expect, test } from 'vitest';
import { locateCommands } from '../../src/svg/locate-commands.js';
import { arbWrittenPath } from './svg-test-utils.js';

/** The numeric arguments of a parser command in written order (flags as 0/1). */
function parserArgs(c: ReturnType<typeof svgPathParser.parseSVG>[number]): number[] {
  switch (c.code) {
    case 'M': case 'm': case 'L': case 'l': case 'T': case 't': return [c.x, c.y];
    case 'H': case 'h': return [c.x];
    case 'V': case 'v': return [c.y];
    case 'C': case 'c': return [c.x1, c.y1, c.x2, c.y2, c.x, c.y];
    case 'S': case 's': return [c.x2, c.y2, c.x, c.y];
    case 'Q': case 'q': return [c.x1, c.y1, c.x, c.y];
    case 'A': case 'a': return [c.rx, c.ry, c.xAxisRotation, c.largeArc ? 1 : 0, c.sweep ? 1 : 0, c.x, c.y];
    default: return [];
  }
}

describe('locateCommands', () => {
  test('hand-checked offsets, including implicit repeats and compact flags', () => {
    const d = 'M0 0 1 1a1 1 0 1110 10Z';
    const located = locateCommands(d);
    expect(located.map((c) => c.offset)).toEqual([0, 5, 8, 22]);
    expect(located[2].args.map((a) => a.text)).toEqual(['1', '1', '0', '1', '1', '10', '10']);
  });

  test('agrees with svg-path-parser on random valid data: count, numbers, offsets', () => {
    fc.assert(fc.property(arbWrittenPath(), (d) => {
      const parsed = svgPathParser.parseSVG(d);
      const located = locateCommands(d);
      expect(located).toHaveLength(parsed.length);
      located.forEach((loc, i) => {
        const args = parserArgs(parsed[i]);
        expect(loc.args.map((a) => Number(a.text))).toEqual(args);
        for (const a of loc.args) expect(d.startsWith(a.text, a.offset)).toBe(true);
        // A command starts at its letter, or (implicit repeat) at its first argument.
        if (loc.args.length === 0 || loc.offset !== loc.args[0].offset) {
          expect(d[loc.offset]).toMatch(/^[MLHVCSQTAZ]$/i);
        }
      });
    }), { numRuns: 500 });
  });
});
