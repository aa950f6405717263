// Absolute path commands → subpaths made only of cubic Béziers, with explicit closing segments.
// Reference: W3C SVG 1.1 (Second Edition), §8.3.3 (closepath) and Appendix F.6; docs/design.md §2.1.

import type { AbsoluteCommand } from './absolutize.js';
import { arcToCubic } from './arc-to-cubic.js';
import { lineToCubic } from './line-to-cubic.js';
import { quadraticToCubic } from './quadratic-to-cubic.js';

/**
 * One subpath before clean-up: all its segments as cubics, zero-length ones included.
 *
 * @internal
 */
export interface RawSubpath {
  /** Whether the subpath ended with `Z`. */
  readonly closed: boolean;
  /** Start point, then (c1, c2, end) per segment, interleaved x,y (as in `CubicContour`). */
  readonly points: number[];
  /** Parser command index of the moveto (or of the command that implicitly started it). */
  readonly startCommand: number;
  /** Parser command index of each segment, for error offsets. */
  readonly segmentCommands: number[];
}

/**
 * Converts absolute commands to subpaths of cubic Bézier segments.
 *
 * - `L` → exact cubic ({@link lineToCubic}); `Q` → exact degree elevation
 *   ({@link quadraticToCubic}); `C` as is; `A` → ≤ 90° cubic pieces ({@link arcToCubic}).
 * - `Z` appends an explicit straight closing segment when the current point differs from the
 *   subpath start (compared exactly; near-equal closing segments are removed later by the
 *   zero-length rule), and marks the subpath closed.
 * - A drawing command right after `Z` starts a new subpath at the closed subpath's start point
 *   (SVG 1.1 §8.3.3). A `Z` with no open subpath (e.g. `Z Z`) produces an empty closed one.
 * - Subpaths are returned even when they have no segments; the caller drops them.
 *
 * Cost: O(commands). The input is not modified.
 *
 * @param commands - output of `absolutize`, starting with `M`
 * @returns new subpaths in path order
 * @see W3C, "Scalable Vector Graphics (SVG) 1.1 (Second Edition)", 2011, §8.3.3 "The
 *      'closepath' command".
 * @internal
 */
export function normalizeToCubics(commands: readonly AbsoluteCommand[]): RawSubpath[] {
  const out: RawSubpath[] = [];
  let current: Building | null = null;
  let cx = 0;
  let cy = 0;
  let sx = 0;
  let sy = 0;
  for (const c of commands) {
    if (c.type === 'M') {
      if (current !== null) out.push({ closed: false, ...current });
      cx = sx = c.x;
      cy = sy = c.y;
      current = { points: [sx, sy], startCommand: c.index, segmentCommands: [] };
      continue;
    }
    // After Z (or Z Z) the next subpath starts at the previous subpath's start point.
    const sub: Building = current ?? { points: [sx, sy], startCommand: c.index, segmentCommands: [] };
    const pts = sub.points;
    const before = pts.length;
    switch (c.type) {
      case 'L':
        lineToCubic(pts, cx, cy, c.x, c.y);
        break;
      case 'C':
        pts.push(c.x1, c.y1, c.x2, c.y2, c.x, c.y);
        break;
      case 'Q':
        quadraticToCubic(pts, cx, cy, c.x1, c.y1, c.x, c.y);
        break;
      case 'A':
        arcToCubic(pts, cx, cy, c.rx, c.ry, c.rotation, c.largeArc, c.sweep, c.x, c.y);
        break;
      case 'Z':
        if (cx !== sx || cy !== sy) lineToCubic(pts, cx, cy, sx, sy);
        break;
    }
    for (let k = before; k < pts.length; k += 6) sub.segmentCommands.push(c.index);
    if (c.type === 'Z') {
      out.push({ closed: true, ...sub });
      current = null;
      cx = sx;
      cy = sy;
    } else {
      current = sub;
      cx = c.x;
      cy = c.y;
    }
  }
  if (current !== null) out.push({ closed: false, ...current });
  return out;
}

/** A subpath being built. */
interface Building {
  points: number[];
  startCommand: number;
  segmentCommands: number[];
}
