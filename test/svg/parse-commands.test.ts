// Tests for parseCommands (svg-path-parser run subpath by subpath): identical output and
// error offsets to one whole-string svg-path-parser call, without its quadratic cost.

import fc from 'fast-check';
import svgPathParser from 'svg-path-parser';
import { describe, expect, test } from 'vitest';
import { parseCommands } from '../../src/svg/parse-commands.js';
import { SvgPathError } from '../../src/svg/index.js';
import { arbWrittenPath, captureError } from './svg-test-utils.js';

/** The offset svg-path-parser reports for `d` in one call, or undefined if it accepts `d`. */
function wholeOffset(d: string): number | undefined {
  try {
    svgPathParser.parseSVG(d);
    return undefined;
  } catch (e) {
    return (e as { location: { start: { offset: number } } }).location.start.offset;
  }
}

describe('parseCommands', () => {
  test('same commands as one svg-path-parser call on random valid data (relative m kept)', () => {
    fc.assert(fc.property(arbWrittenPath(), (d) => {
      expect(parseCommands(d)).toEqual(svgPathParser.parseSVG(d));
    }), { numRuns: 500 });
    expect(parseCommands('m 1 1 m 2 2')).toEqual(svgPathParser.parseSVG('m 1 1 m 2 2'));
    expect(parseCommands('m 1 1 m 2 2')[1]).toMatchObject({ code: 'm', relative: true, x: 2, y: 2 });
  });

  test('same syntax-error offsets as one call, on randomly corrupted data', () => {
    const corrupt = fc.tuple(arbWrittenPath(), fc.nat(), fc.constantFrom('', 'M', 'm', 'x', ',', '-', '.', 'e', 'Z', '1', ' '))
      .map(([d, at, ins]) => {
        const i = d.length === 0 ? 0 : at % d.length;
        return d.slice(0, i) + ins + d.slice(i + (at % 3 === 0 ? 1 : 0));
      });
    fc.assert(fc.property(corrupt, (d) => {
      const expected = wholeOffset(d);
      if (expected === undefined) {
        expect(parseCommands(d)).toEqual(svgPathParser.parseSVG(d));
      } else {
        const err = captureError(() => parseCommands(d));
        expect(err).toBeInstanceOf(SvgPathError);
        expect((err as SvgPathError).offset).toBe(expected);
      }
    }), { numRuns: 1000 });
  });

  test('linear in the number of subpaths (the library alone is quadratic)', () => {
    const d = (n: number) => Array.from({ length: n }, (_, i) => `M ${i} 0 l 1 1 h 2 z`).join(' ');
    const time = (s: string) => {
      let best = Infinity; // best of 3, to shrug off GC pauses and CI noise
      for (let r = 0; r < 3; r++) {
        const t0 = performance.now();
        parseCommands(s);
        best = Math.min(best, performance.now() - t0);
      }
      return best;
    };
    time(d(2000)); // warm up
    const small = Math.max(time(d(4000)), 1);
    const large = time(d(16000));
    // 4× the subpaths: ≈ 4× the time if linear, 16× if quadratic. Generous bound for noisy CI.
    expect(large / small).toBeLessThan(9);
    expect(parseCommands(d(16000))).toHaveLength(64000);
  });
});
