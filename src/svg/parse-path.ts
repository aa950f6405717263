// SVG path data → cubic Bézier contours: the package's SVG input.
// Reference: W3C SVG 1.1 (Second Edition), §8.3 "Path data" and Appendix F.6; docs/design.md §2.1.

import type { Command } from 'svg-path-parser';
import type { CubicContour } from '../shape/types.js';
import { absolutize } from './absolutize.js';
import { closedPoints } from './close-subpaths.js';
import { dropDegenerateSegments } from './drop-degenerate-segments.js';
import { findCountOverflow, locateCommands } from './locate-commands.js';
import { normalizeToCubics, type RawSubpath } from './normalize-to-cubics.js';
import { parseCommands } from './parse-commands.js';
import { SvgPathError } from './svg-path-error.js';

/**
 * Parses SVG path data (the `d` attribute) into cubic Bézier contours, one per drawn subpath.
 *
 * Every SVG 1.1 command is accepted, absolute and relative: M L H V C S Q T A Z, with implicit
 * repeats (extra coordinates repeat the command; after `M`/`m` they are `L`/`l`) and any
 * number of subpaths. The conversion (docs/design.md §2.1) is:
 *
 *   L, H, V  → exact cubic: c1 = p0 + (p3 − p0)/3, c2 = p0 + 2(p3 − p0)/3
 *   Q, T     → exact degree elevation: c1 = p0 + 2(q − p0)/3, c2 = p3 + 2(q − p3)/3
 *   C, S     → as written
 *   A        → cubic pieces of ≤ 90° (svg-arc-to-cubic-bezier), per SVG 1.1 App. F.6:
 *              rx = 0 or ry = 0 draws a line, radii too small are scaled up, an arc ending
 *              where it starts is omitted; radial error ≤ about 2.7e-4 of the radius
 *   Z        → explicit straight closing segment if the current point is not the start;
 *              the last end point is then the start point exactly (bit for bit)
 *
 * `S` and `T` reflect the previous control point only when the previous command is `C`/`S`
 * (resp. `Q`/`T`); otherwise the first control point is the current point. After `Z`, a
 * following drawing command starts at the closed subpath's start point.
 *
 * Clean-up: segments whose four points coincide within `ZERO_LENGTH_RELATIVE_TOLERANCE` × the
 * path's bounding-box extent are dropped (so are duplicate points), and so are subpaths left
 * without segments, since they draw nothing (`"M 5 5"`, `"M 0 0 Z"`). An open subpath whose
 * last point equals its first is still open (`closed: false`): SVG draws it with line caps,
 * not a join.
 *
 * With `closeSubpaths: true` every subpath is read as filled: one left open gets its implicit
 * closing line as a real segment before the clean-up, exactly as if it ended with `Z` (see
 * closeSubpaths).
 *
 * Empty or whitespace-only data returns `[]`: the SVG grammar allows it and it draws nothing.
 *
 * Limitations: the grammar is SVG 1.1's as implemented by svg-path-parser 1.1.0 (negative arc
 * radii and SVG 2 extensions such as numbers after `Z` are syntax errors); SVG's error
 * recovery ("render up to the first error") is not attempted, the whole input is rejected.
 *
 * Limits: with `limits`, the subpaths and drawing commands are counted first, as written (see
 * findCountOverflow: each moveto and each drawing command right after `Z` begins a subpath; L H
 * V C S Q T A are drawing commands, M and Z are not), by a scan that builds nothing, and
 * parsing does not begin when a count passes its limit. Counted as written, an input may pass
 * a limit that its contours, after empty subpaths and zero-length segments are dropped, would
 * not; an arc counts once though it may become up to four cubics.
 *
 * Cost: O(d.length).
 *
 * @param d - SVG path data, e.g. `"M 10 10 L 90 10 Q 90 90 50 90 Z"`
 * @param options - `closeSubpaths`: close every subpath, as a fill paints it [false];
 *   `limits`: the most `subpaths` and `segments` (drawing commands) accepted [no limit]
 * @returns new contours in document order; `points` are interleaved x,y: the start point,
 *   then (c1, c2, end) per segment, in the input's user units
 * @throws TypeError if `d` is not a string
 * @throws {@link SvgPathError} with code `'syntax'` for text that is not path data (offset
 *   from svg-path-parser), or `'non-finite'` for a number that overflows to ±Infinity (offset
 *   of that number) or a coordinate that does so once made absolute (offset of the command)
 * @see W3C, "Scalable Vector Graphics (SVG) 1.1 (Second Edition)", 2011, §8.3 and Appendix
 *      F.6; T. W. Sederberg & E. Greenwood, "Shape blending of 2-D piecewise curves", in
 *      Mathematical Methods for Curves and Surfaces, 1995 (input as cubic Béziers).
 */
export function parsePath(d: string, options: ParsePathOptions = {}): CubicContour[] {
  if (typeof d !== 'string') {
    throw new TypeError(`parsePath expects SVG path data as a string, got ${describe(d)}`);
  }
  checkCounts(d, options.limits);
  const commands = parseCommands(d);
  if (commands.length === 0) return [];
  checkNumbers(d, commands);
  const raw = normalizeToCubics(absolutize(commands));
  checkOverflow(d, raw);
  return dropDegenerateSegments(options.closeSubpaths ? raw.map(closeRaw) : raw);
}

/** Options of {@link parsePath}. */
export interface ParsePathOptions {
  /** Close every subpath, as a fill paints it [false]. */
  readonly closeSubpaths?: boolean;
  /** The most subpaths and drawing commands the path data may have, counted as written [no limit]. */
  readonly limits?: PathLimits;
}

/** Count limits of path data (see parsePath). */
export interface PathLimits {
  readonly subpaths?: number;
  readonly segments?: number;
}

/** Throws 'too-large' at the first command past a limit, before anything is parsed. */
function checkCounts(d: string, limits: PathLimits | undefined): void {
  const maxSubpaths = limits?.subpaths ?? Infinity, maxSegments = limits?.segments ?? Infinity;
  if (maxSubpaths === Infinity && maxSegments === Infinity) return;
  const over = findCountOverflow(d, maxSubpaths, maxSegments);
  if (over === null) return;
  const [max, what] = over.limit === 'subpaths' ? [maxSubpaths, 'subpaths'] : [maxSegments, 'drawing commands (segments)'];
  throw new SvgPathError('too-large', over.offset, d, `More than ${max} ${what}, the limit: the first past it starts here.`, { limit: over.limit });
}

/** An open raw subpath as `Z` would have closed it (its segment commands: the closing line counts as the last command's). */
function closeRaw(sub: RawSubpath): RawSubpath {
  if (sub.closed) return sub;
  const points = closedPoints(sub.points);
  const added = (points.length - sub.points.length) / 6;
  const last = sub.segmentCommands[sub.segmentCommands.length - 1] ?? sub.startCommand;
  return { ...sub, closed: true, points, segmentCommands: [...sub.segmentCommands, ...Array<number>(added).fill(last)] };
}

/** Throws 'non-finite' at the first number token that overflows (e.g. `1e400`). */
function checkNumbers(d: string, commands: readonly Command[]): void {
  if (allFinite(commands)) return;
  for (const located of locateCommands(d)) {
    for (const arg of located.args) {
      if (!Number.isFinite(Number(arg.text))) {
        throw new SvgPathError('non-finite', arg.offset, d,
          `The number "${arg.text}" is too large for a 64-bit float (|x| ≤ 1.8e308).`);
      }
    }
  }
  // Unreachable if the scanner agrees with the parser; keep a sound error anyway.
  throw new SvgPathError('non-finite', 0, d, 'A number is too large for a 64-bit float.');
}

/** Whether every number of every command is finite (a loop over the fields: no array per command). */
function allFinite(commands: readonly Command[]): boolean {
  for (const c of commands) {
    const fields = c as unknown as Record<string, unknown>;
    for (const key in fields) {
      const v = fields[key];
      if (typeof v === 'number' && !Number.isFinite(v)) return false;
    }
  }
  return true;
}

/** Throws 'non-finite' at the first command whose absolute coordinates overflow. */
function checkOverflow(d: string, raw: readonly RawSubpath[]): void {
  let bad = -1;
  for (const sub of raw) {
    const p = sub.points;
    if (!Number.isFinite(p[0]) || !Number.isFinite(p[1])) {
      bad = minIndex(bad, sub.startCommand);
    }
    for (let k = 2; k < p.length; k++) {
      if (!Number.isFinite(p[k])) {
        bad = minIndex(bad, sub.segmentCommands[Math.floor((k - 2) / 6)]);
        break;
      }
    }
  }
  if (bad < 0) return;
  const offset = locateCommands(d)[bad]?.offset ?? 0;
  throw new SvgPathError('non-finite', offset, d,
    'This command takes a coordinate beyond the 64-bit float range (|x| ≤ 1.8e308).');
}

function minIndex(a: number, b: number): number {
  return a < 0 ? b : Math.min(a, b);
}

function describe(v: unknown): string {
  if (v === null) return 'null';
  if (Array.isArray(v)) return 'an array';
  return typeof v;
}
