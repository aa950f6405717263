// Absolute, reduced path commands: relative forms, H/V and the S/T reflections resolved.
// Reference: W3C SVG 1.1 (Second Edition), §8.3.2–8.3.8 (command semantics).

import type {
  Command,
  CurveToCommand,
  EllipticalArcCommand,
  HorizontalLineToCommand,
  LineToCommand,
  MoveToCommand,
  QuadraticCurveToCommand,
  SmoothCurveToCommand,
  SmoothQuadraticCurveToCommand,
  VerticalLineToCommand,
} from 'svg-path-parser';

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
  const pen: Pen = {
    cx: 0, cy: 0, sx: 0, sy: 0, cubicX: 0, cubicY: 0, quadX: 0, quadY: 0, previous: 'other',
  };
  for (let index = 0; index < commands.length; index++) {
    const resolved = resolveCommand(commands[index], index, pen);
    if (resolved !== undefined) out.push(resolved);
    // Only C/S resolve to a `C` and only Q/T to a `Q`.
    pen.previous = resolved?.type === 'C' ? 'C' : resolved?.type === 'Q' ? 'Q' : 'other';
  }
  return out;
}

/** What `absolutize` carries from one command to the next. */
interface Pen {
  /** The current point. */
  cx: number;
  cy: number;
  /** The current subpath's start point (the last moveto), where `Z` returns to. */
  sx: number;
  sy: number;
  /** The last cubic's second control point, for `S` reflection. */
  cubicX: number;
  cubicY: number;
  /** The last quadratic's control point, for `T` reflection. */
  quadX: number;
  quadY: number;
  /** The family of the previous command: `C`/`S`, `Q`/`T` or any other. */
  previous: 'C' | 'Q' | 'other';
}

/** Resolves one command by its family, updating the pen; undefined for an unknown code. */
function resolveCommand(c: Command, index: number, pen: Pen): AbsoluteCommand | undefined {
  switch (c.code) {
    case 'M':
    case 'm':
      return moveTo(c, index, pen);
    case 'L':
    case 'l':
    case 'H':
    case 'h':
    case 'V':
    case 'v':
      return lineTo(c, index, pen);
    case 'C':
    case 'c':
    case 'S':
    case 's':
      return cubicTo(c, index, pen);
    case 'Q':
    case 'q':
    case 'T':
    case 't':
      return quadTo(c, index, pen);
    case 'A':
    case 'a':
      return arcTo(c, index, pen);
    case 'Z':
    case 'z':
      return closePath(index, pen);
    default:
      return undefined;
  }
}

/** The point a command's coordinates are offsets from: the current point if relative, else 0. */
function origin(c: Command, pen: Pen): [number, number] {
  return c.relative === true ? [pen.cx, pen.cy] : [0, 0];
}

/** The implied `S`/`T` control point: (px, py) mirrored after `family`, else the current point. */
function smoothControl(pen: Pen, family: 'C' | 'Q', px: number, py: number): [number, number] {
  return pen.previous === family ? [2 * pen.cx - px, 2 * pen.cy - py] : [pen.cx, pen.cy];
}

/** `M`: moves the current point and starts a subpath there. */
function moveTo(c: MoveToCommand, index: number, pen: Pen): AbsoluteCommand {
  const [ox, oy] = origin(c, pen);
  pen.cx = ox + c.x;
  pen.cy = oy + c.y;
  pen.sx = pen.cx;
  pen.sy = pen.cy;
  return { type: 'M', index, x: pen.cx, y: pen.cy };
}

/** `L`, `H`, `V`: a line to the new current point; `H`/`V` copy the other coordinate exactly. */
function lineTo(
  c: LineToCommand | HorizontalLineToCommand | VerticalLineToCommand,
  index: number,
  pen: Pen,
): AbsoluteCommand {
  const [ox, oy] = origin(c, pen);
  switch (c.code) {
    case 'H':
    case 'h':
      pen.cx = ox + c.x;
      break;
    case 'V':
    case 'v':
      pen.cy = oy + c.y;
      break;
    default:
      pen.cx = ox + c.x;
      pen.cy = oy + c.y;
  }
  return { type: 'L', index, x: pen.cx, y: pen.cy };
}

/** `C`, `S`: a cubic, `S`'s first control point made explicit; keeps the second for `S`. */
function cubicTo(
  c: CurveToCommand | SmoothCurveToCommand,
  index: number,
  pen: Pen,
): AbsoluteCommand {
  const [ox, oy] = origin(c, pen);
  const [x1, y1] =
    c.code === 'C' || c.code === 'c'
      ? [ox + c.x1, oy + c.y1]
      : smoothControl(pen, 'C', pen.cubicX, pen.cubicY);
  const x2 = ox + c.x2;
  const y2 = oy + c.y2;
  const x = ox + c.x;
  const y = oy + c.y;
  pen.cubicX = x2;
  pen.cubicY = y2;
  pen.cx = x;
  pen.cy = y;
  return { type: 'C', index, x1, y1, x2, y2, x, y };
}

/** `Q`, `T`: a quadratic, `T`'s control point made explicit; remembers it for the next `T`. */
function quadTo(
  c: QuadraticCurveToCommand | SmoothQuadraticCurveToCommand,
  index: number,
  pen: Pen,
): AbsoluteCommand {
  const [ox, oy] = origin(c, pen);
  const [x1, y1] =
    c.code === 'Q' || c.code === 'q'
      ? [ox + c.x1, oy + c.y1]
      : smoothControl(pen, 'Q', pen.quadX, pen.quadY);
  const x = ox + c.x;
  const y = oy + c.y;
  pen.quadX = x1;
  pen.quadY = y1;
  pen.cx = x;
  pen.cy = y;
  return { type: 'Q', index, x1, y1, x, y };
}

/** `A`: an elliptical arc, its end point made absolute (radii, rotation, flags as written). */
function arcTo(c: EllipticalArcCommand, index: number, pen: Pen): AbsoluteCommand {
  const [ox, oy] = origin(c, pen);
  const x = ox + c.x;
  const y = oy + c.y;
  pen.cx = x;
  pen.cy = y;
  return {
    type: 'A',
    index,
    rx: c.rx,
    ry: c.ry,
    rotation: c.xAxisRotation,
    largeArc: c.largeArc,
    sweep: c.sweep,
    x,
    y,
  };
}

/** `Z`: closes the subpath; the current point returns to its start. */
function closePath(index: number, pen: Pen): AbsoluteCommand {
  pen.cx = pen.sx;
  pen.cy = pen.sy;
  return { type: 'Z', index };
}
