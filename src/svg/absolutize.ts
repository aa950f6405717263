// Absolute, reduced path commands: relative forms, H/V and the S/T reflections resolved.
// Reference: W3C SVG 1.1 (Second Edition), §8.3.2–8.3.8 (command semantics).

import type { Command } from 'svg-path-parser';

/**
 * A path command in absolute coordinates, reduced to six kinds: `H`/`V` become `L`, `S`
 * becomes `C` and `T` becomes `Q` with their reflected control points made explicit. The
 * start point of every drawing command is the current point after the previous command.
 * `index` is the position of the source command in svg-path-parser's output.
 *
 * @internal
 */
export type AbsoluteCommand =
  | { readonly type: 'M'; readonly index: number; readonly x: number; readonly y: number }
  | { readonly type: 'L'; readonly index: number; readonly x: number; readonly y: number }
  | {
      readonly type: 'C';
      readonly index: number;
      readonly x1: number;
      readonly y1: number;
      readonly x2: number;
      readonly y2: number;
      readonly x: number;
      readonly y: number;
    }
  | {
      readonly type: 'Q';
      readonly index: number;
      readonly x1: number;
      readonly y1: number;
      readonly x: number;
      readonly y: number;
    }
  | {
      readonly type: 'A';
      readonly index: number;
      readonly rx: number;
      readonly ry: number;
      /** x-axis rotation in degrees, as written. */
      readonly rotation: number;
      readonly largeArc: boolean;
      readonly sweep: boolean;
      readonly x: number;
      readonly y: number;
    }
  | { readonly type: 'Z'; readonly index: number };

/**
 * Resolves svg-path-parser commands into absolute {@link AbsoluteCommand}s.
 *
 * Rules (SVG 1.1 §8.3):
 * - relative coordinates are offsets from the current point at the start of the command
 *   (x = cx + dx); the parser already makes a leading `m` absolute and turns the pairs
 *   after `m`/`M` into `l`/`L`;
 * - `H x` is `L x cy` and `V y` is `L cx y`, the other coordinate copied exactly;
 * - `S`: the first control point is the reflection 2·current − c2 of the previous command's
 *   second control point if that command was `C` or `S`, else the current point;
 * - `T`: the control point is the reflection 2·current − q of the previous command's
 *   control point if that command was `Q` or `T`, else the current point;
 * - after `Z` the current point is the subpath's start point (the last `M`).
 *
 * Cost: O(commands). The input is not modified.
 *
 * @param commands - parser output, starting with a moveto (the parser guarantees it)
 * @returns a new array, one entry per input command, same order
 * @see W3C, "Scalable Vector Graphics (SVG) 1.1 (Second Edition)", 2011, §8.3.6 and §8.3.7.
 * @internal
 */
export function absolutize(commands: readonly Command[]): AbsoluteCommand[] {
  const out: AbsoluteCommand[] = [];
  let cx = 0;
  let cy = 0;
  let sx = 0;
  let sy = 0;
  // Last cubic second control point / quadratic control point, for S and T reflection.
  let cubicX = 0;
  let cubicY = 0;
  let quadX = 0;
  let quadY = 0;
  let previous: 'C' | 'Q' | 'other' = 'other';
  for (let index = 0; index < commands.length; index++) {
    const c = commands[index];
    const ox = c.relative === true ? cx : 0;
    const oy = c.relative === true ? cy : 0;
    let next: 'C' | 'Q' | 'other' = 'other';
    switch (c.code) {
      case 'M':
      case 'm': {
        cx = ox + c.x;
        cy = oy + c.y;
        sx = cx;
        sy = cy;
        out.push({ type: 'M', index, x: cx, y: cy });
        break;
      }
      case 'L':
      case 'l':
        cx = ox + c.x;
        cy = oy + c.y;
        out.push({ type: 'L', index, x: cx, y: cy });
        break;
      case 'H':
      case 'h':
        cx = ox + c.x;
        out.push({ type: 'L', index, x: cx, y: cy });
        break;
      case 'V':
      case 'v':
        cy = oy + c.y;
        out.push({ type: 'L', index, x: cx, y: cy });
        break;
      case 'C':
      case 'c':
      case 'S':
      case 's': {
        let x1: number;
        let y1: number;
        if (c.code === 'C' || c.code === 'c') {
          x1 = ox + c.x1;
          y1 = oy + c.y1;
        } else if (previous === 'C') {
          x1 = 2 * cx - cubicX;
          y1 = 2 * cy - cubicY;
        } else {
          x1 = cx;
          y1 = cy;
        }
        const x2 = ox + c.x2;
        const y2 = oy + c.y2;
        const x = ox + c.x;
        const y = oy + c.y;
        out.push({ type: 'C', index, x1, y1, x2, y2, x, y });
        cubicX = x2;
        cubicY = y2;
        cx = x;
        cy = y;
        next = 'C';
        break;
      }
      case 'Q':
      case 'q':
      case 'T':
      case 't': {
        let x1: number;
        let y1: number;
        if (c.code === 'Q' || c.code === 'q') {
          x1 = ox + c.x1;
          y1 = oy + c.y1;
        } else if (previous === 'Q') {
          x1 = 2 * cx - quadX;
          y1 = 2 * cy - quadY;
        } else {
          x1 = cx;
          y1 = cy;
        }
        const x = ox + c.x;
        const y = oy + c.y;
        out.push({ type: 'Q', index, x1, y1, x, y });
        quadX = x1;
        quadY = y1;
        cx = x;
        cy = y;
        next = 'Q';
        break;
      }
      case 'A':
      case 'a': {
        const x = ox + c.x;
        const y = oy + c.y;
        out.push({
          type: 'A',
          index,
          rx: c.rx,
          ry: c.ry,
          rotation: c.xAxisRotation,
          largeArc: c.largeArc,
          sweep: c.sweep,
          x,
          y,
        });
        cx = x;
        cy = y;
        break;
      }
      case 'Z':
      case 'z': {
        out.push({ type: 'Z', index });
        cx = sx;
        cy = sy;
        break;
      }
    }
    previous = next;
  }
  return out;
}
