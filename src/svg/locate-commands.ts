// Character offsets of the commands and numbers of SVG path data, for error messages only.
// Reference: W3C SVG 1.1 (Second Edition), §8.3.9 "The grammar for path data".

/** One argument token of a command: its text and where it starts. */
export interface LocatedArgument {
  /** 0-based character offset of the token's first character. */
  readonly offset: number;
  /** The token exactly as written (a number, or `0` / `1` for an arc flag). */
  readonly text: string;
}

/**
 * One command as svg-path-parser reports it: implicit repeats (`L 1 2 3 4`, the pairs after
 * an `M`) are separate commands, each starting at its first argument.
 */
export interface LocatedCommand {
  /** Offset of the command letter, or of the first argument for an implicit repeat. */
  readonly offset: number;
  /** The command's arguments in written order (empty for `Z`). */
  readonly args: readonly LocatedArgument[];
}

/** Number of arguments per command letter (lower case), SVG 1.1 §8.3.2–8.3.8. */
const ARITY: Readonly<Record<string, number>> = {
  m: 2, l: 2, t: 2, h: 1, v: 1, c: 6, s: 4, q: 4, a: 7, z: 0,
};

/** A number per the SVG 1.1 grammar (`1.`, `.5`, `1e5`, `-.5e-3`; an exponent has no fraction). */
const NUMBER = /[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?/y;

/** Separators: the grammar's `wsp` (space, tab, LF, CR) and commas. */
const SEPARATOR = /[ \t\n\r,]*/y;

/**
 * Splits path data into commands with the offsets of their letters and arguments, in the same
 * order and granularity as svg-path-parser's `parseSVG` output, so `result[i]` locates the
 * parser's command `i`.
 *
 * This is a scanner, not a validator: call it only on text the parser accepted. On invalid
 * text it stops at the first token it cannot read and returns what it found so far.
 * Arc flags (arguments 4 and 5 of `A`) are read as single characters, so `a1 1 0 1110 10`
 * gives the flags `1`, `1` and the number `10`, as the grammar requires.
 *
 * Cost: O(d.length).
 *
 * @param d - SVG path data
 * @returns a new array, one entry per parsed command
 * @see W3C, "Scalable Vector Graphics (SVG) 1.1 (Second Edition)", 2011, §8.3.9.
 * @internal
 */
export function locateCommands(d: string): LocatedCommand[] {
  const out: LocatedCommand[] = [];
  let args: LocatedArgument[] = [];
  scanCommands(
    d,
    (letter, offset) => {
      out.push({ offset, args: letter === 'z' ? [] : args });
      args = [];
    },
    // A command's first argument starts its list (the arguments of a command that a new letter
    // cut short are dropped, as the parser drops them).
    (offset, text, index) => {
      if (index === 0) args = [];
      args.push({ offset, text });
    },
  );
  return out;
}

/**
 * The scanner both readers share (the grammar of locateCommands): `command` is called for each
 * whole command, with its letter (lower case), offset (the letter's for its first occurrence,
 * else its first argument's) and how many times its letter repeated before it; Z as soon as it
 * is read. `arg`, when given, is called for each argument first, with its index in its command. Stops at the end, where the text
 * stops being path data, or when `command` returns true.
 */
function scanCommands(
  d: string, command: (letter: string, offset: number, repeat: number) => boolean | void, arg?: (offset: number, text: string, index: number) => void,
): void {
  let i = 0;
  let letter = '';
  let arity = 0;
  let letterOffset = 0;
  let repeat = 0;
  let argc = 0;
  let firstArg = 0;
  for (;;) {
    SEPARATOR.lastIndex = i;
    SEPARATOR.test(d);
    i = SEPARATOR.lastIndex;
    if (i >= d.length) return;
    const ch = d[i];
    const lower = ch.toLowerCase();
    if (Object.hasOwn(ARITY, lower)) {
      letter = lower;
      arity = ARITY[lower];
      letterOffset = i;
      repeat = 0;
      argc = 0;
      if (arity === 0 && command(letter, i, 0)) return;
      i += 1;
      continue;
    }
    if (arity === 0) return; // numbers after Z, or before any command: not path data
    let length: number;
    if (letter === 'a' && (argc === 3 || argc === 4)) {
      if (ch !== '0' && ch !== '1') return;
      length = 1;
    } else {
      NUMBER.lastIndex = i;
      const m = NUMBER.exec(d);
      if (m === null) return;
      length = m[0].length;
    }
    if (arg) arg(i, d.slice(i, i + length), argc);
    if (argc === 0) firstArg = i;
    argc += 1;
    i += length;
    if (argc < arity) continue;
    if (command(letter, repeat === 0 ? letterOffset : firstArg, repeat)) return;
    repeat += 1;
    argc = 0;
  }
}

/** Where path data first passes a count limit (see `findCountOverflow`). */
export interface CountOverflow {
  /** The count that passed its limit. */
  readonly limit: 'subpaths' | 'segments';
  /** Offset of the command that passed it (as in LocatedCommand). */
  readonly offset: number;
}

/**
 * Counts the subpaths and drawing commands of path data as written, without parsing it, and
 * stops at the first command past a limit. A subpath is begun by each moveto (explicit `M`/`m`;
 * the coordinate pairs after it are linetos) and by a drawing command right after `Z`; a
 * drawing command is any of L H V C S Q T A (each implicit repeat counts), not M or Z. Empty
 * subpaths and zero-length segments count: nothing is dropped yet.
 *
 * The same scanner as `locateCommands` (scanCommands), reading no argument text: on text that is not path data it
 * stops where that reader stops (the parser then reports the error).
 *
 * Cost: O(d.length) at most, O(offset of the overflow) when there is one.
 *
 * @returns the first overflow, or null if the text stays within both limits
 * @internal
 */
export function findCountOverflow(d: string, maxSubpaths: number, maxSegments: number): CountOverflow | null {
  let subpaths = 0, segments = 0;
  let afterClose = false;
  let overflow: CountOverflow | null = null;
  scanCommands(d, (letter, offset, repeat) => {
    if (letter === 'z') {
      afterClose = true;
      return false;
    }
    // One whole command: a moveto, or a drawing command (a lineto when it repeats a moveto).
    const moveto = letter === 'm' && repeat === 0;
    if (moveto || afterClose) {
      subpaths += 1;
      if (subpaths > maxSubpaths) overflow = { limit: 'subpaths', offset };
    }
    afterClose = false;
    if (!moveto && overflow === null) {
      segments += 1;
      if (segments > maxSegments) overflow = { limit: 'segments', offset };
    }
    return overflow !== null;
  });
  return overflow;
}
