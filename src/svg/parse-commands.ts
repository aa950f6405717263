// SVG path data → svg-path-parser commands, subpath by subpath (the library is quadratic otherwise).
// Reference: svg-path-parser 1.1.0 (github.com/hughsk/svg-path-parser); W3C SVG 1.1, §8.3.9.

import svgPathParser from 'svg-path-parser';
import type { Command } from 'svg-path-parser';
import { SvgPathError } from './svg-path-error.js';

/**
 * Parses path data into svg-path-parser commands, one subpath at a time.
 *
 * Output is identical to `svgPathParser.parseSVG(d)`, and so are syntax-error offsets. The
 * library's result assembly (`cmds = cmds.concat(…)` per moveto group) is quadratic in the
 * number of subpaths: in one call 10 000 subpaths take 1.4 s and 50 000 take 30 s (Node 20).
 * Splitting before every
 * `M`/`m` is safe because those letters occur nowhere else in path data, and a path is valid
 * exactly when each piece is (the grammar is a sequence of moveto groups). Two fix-ups: the
 * parser treats each piece's leading `m` as absolute (the rule for the first command of the
 * whole path), so later pieces get it back as relative; error offsets are shifted by the
 * piece's start.
 *
 * Cost: O(d.length).
 *
 * @param d - SVG path data
 * @returns a new array of parser commands (empty for empty or whitespace-only data)
 * @throws {@link SvgPathError} with code `'syntax'` and svg-path-parser's offset
 * @see H. Kennedy, svg-path-parser 1.1.0, `parser.js` (PEG.js 0.10 grammar of SVG 1.1 §8.3.9).
 * @internal
 */
export function parseCommands(d: string): Command[] {
  const starts = [0];
  const first = d.search(/[^ \t\n\r]/);
  for (let i = first + 1; first >= 0 && i < d.length; i++) {
    const ch = d.charCodeAt(i);
    if (ch === 77 || ch === 109) starts.push(i); // 'M' | 'm'
  }
  const out: Command[] = [];
  for (let k = 0; k < starts.length; k++) {
    const from = starts[k];
    const piece = d.slice(from, k + 1 < starts.length ? starts[k + 1] : d.length);
    let commands: Command[];
    try {
      commands = svgPathParser.parseSVG(piece);
    } catch (e) {
      const offset = pegOffset(e);
      if (offset === undefined) throw e;
      throw new SvgPathError('syntax', from + offset, d, (e as Error).message, { cause: e });
    }
    if (k > 0 && piece[0] === 'm' && commands.length > 0) {
      commands[0] = { ...commands[0], code: 'm', relative: true } as Command;
    }
    for (const c of commands) out.push(c);
  }
  return out;
}

/** The offset of a PEG.js `SyntaxError` (`location.start.offset`), or undefined if `e` is not one. */
function pegOffset(e: unknown): number | undefined {
  if (typeof e !== 'object' || e === null) return undefined;
  const offset = (e as { location?: { start?: { offset?: unknown } } }).location?.start?.offset;
  return typeof offset === 'number' ? offset : undefined;
}

