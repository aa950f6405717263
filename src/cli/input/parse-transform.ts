// SVG `transform` attribute values as affine matrices, and applying them to cubic contours.
// Reference: W3C, SVG 1.1 (Second Edition), 2011, §7.6 "The 'transform' attribute" (grammar) and §7.4.

import type { CubicContour } from '../../shape/types.js';

/**
 * An affine map [a, b, c, d, e, f]: (x, y) ↦ (a·x + c·y + e, b·x + d·y + f), the SVG
 * `matrix(a b c d e f)` convention.
 */
export type Matrix = readonly [number, number, number, number, number, number];

/** The identity map. */
export const IDENTITY: Matrix = [1, 0, 0, 1, 0, 0];

/** A transform list that does not follow the grammar; `offset` is a character index into it. */
export class TransformSyntaxError extends Error {
  readonly offset: number;
  constructor(offset: number, message: string) {
    super(message);
    this.name = 'TransformSyntaxError';
    this.offset = offset;
  }
}

/**
 * The product m·n (apply n first, then m): how a parent's transform composes with a child's.
 * @returns a new matrix
 */
export function multiply(m: Matrix, n: Matrix): Matrix {
  return [
    m[0] * n[0] + m[2] * n[1],
    m[1] * n[0] + m[3] * n[1],
    m[0] * n[2] + m[2] * n[3],
    m[1] * n[2] + m[3] * n[3],
    m[0] * n[4] + m[2] * n[5] + m[4],
    m[1] * n[4] + m[3] * n[5] + m[5],
  ];
}

const NUMBER = /^[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?/;
const ARITY: Record<string, readonly number[]> = {
  matrix: [6], translate: [1, 2], scale: [1, 2], rotate: [1, 3], skewX: [1], skewY: [1],
};

/**
 * Parses an SVG transform list, e.g. `translate(10,20) scale(2) rotate(45 5 5)`, into one matrix
 * (the functions' product in reading order: the rightmost applies first).
 *
 *   translate(tx [ty=0])      [1 0 0 1 tx ty]
 *   scale(sx [sy=sx])         [sx 0 0 sy 0 0]
 *   rotate(a [cx cy])         translate(cx cy)·[cos a, sin a, −sin a, cos a, 0, 0]·translate(−cx −cy), a in degrees
 *   skewX(a) / skewY(a)       [1 0 tan a 1 0 0] / [1 tan a 0 1 0 0]
 *   matrix(a b c d e f)       as given
 *
 * Arguments are separated by commas and/or whitespace, functions by whitespace and/or an
 * optional comma. An empty or all-whitespace value is the identity.
 *
 * @param text the attribute value
 * @returns a new matrix
 * @throws TransformSyntaxError with the offset of the problem
 * @see W3C, Scalable Vector Graphics (SVG) 1.1 (Second Edition), 2011, §7.6.
 */
export function parseTransform(text: string): Matrix {
  let m: Matrix = IDENTITY;
  let i = 0;
  const n = text.length;
  const ws = () => { while (i < n && /[\s]/.test(text[i])) i++; };
  ws();
  let first = true;
  while (i < n) {
    if (!first && text[i] === ',') { i++; ws(); }
    first = false;
    const start = i;
    const name = /^[a-zA-Z]+/.exec(text.slice(i))?.[0];
    if (!name || !(name in ARITY)) {
      throw new TransformSyntaxError(start, `expected one of matrix, translate, scale, rotate, skewX, skewY at offset ${start}${name ? `, got "${name}"` : ''}`);
    }
    i += name.length;
    ws();
    if (text[i] !== '(') throw new TransformSyntaxError(i, `expected "(" after ${name} at offset ${i}`);
    i++;
    ws();
    const args: number[] = [];
    while (i < n && text[i] !== ')') {
      if (args.length > 0 && text[i] === ',') { i++; ws(); }
      const num = NUMBER.exec(text.slice(i))?.[0];
      if (!num) throw new TransformSyntaxError(i, `expected a number or ")" in ${name}(…) at offset ${i}`);
      const v = Number(num);
      if (!Number.isFinite(v)) throw new TransformSyntaxError(i, `number ${num} in ${name}(…) at offset ${i} is not finite`);
      args.push(v);
      i += num.length;
      ws();
    }
    if (text[i] !== ')') throw new TransformSyntaxError(i, `missing ")" to close ${name}( at offset ${i}`);
    if (!ARITY[name].includes(args.length)) {
      throw new TransformSyntaxError(start, `${name} takes ${ARITY[name].join(' or ')} arguments, got ${args.length} at offset ${start}`);
    }
    i++;
    ws();
    m = multiply(m, transformFunction(name, args));
  }
  return m;
}

function transformFunction(name: string, a: readonly number[]): Matrix {
  const rad = (deg: number) => (deg * Math.PI) / 180;
  switch (name) {
    case 'matrix': return [a[0], a[1], a[2], a[3], a[4], a[5]];
    case 'translate': return [1, 0, 0, 1, a[0], a[1] ?? 0];
    case 'scale': return [a[0], 0, 0, a[1] ?? a[0], 0, 0];
    case 'rotate': {
      const [c, s] = cosSin(a[0]);
      const r: Matrix = [c, s, -s, c, 0, 0];
      if (a.length === 1) return r;
      return multiply(multiply([1, 0, 0, 1, a[1], a[2]], r), [1, 0, 0, 1, -a[1], -a[2]]);
    }
    case 'skewX': return [1, 0, Math.tan(rad(a[0])), 1, 0, 0];
    case 'skewY': return [1, Math.tan(rad(a[0])), 0, 1, 0, 0];
    default: throw new Error(`unknown transform function ${name}`);
  }
}

/** cos and sin of an angle in degrees, exact at multiples of 90° (so rotate(90) maps integers to integers). */
function cosSin(deg: number): [number, number] {
  const q = deg / 90;
  if (Number.isInteger(q)) {
    const k = ((q % 4) + 4) % 4;
    return [[1, 0], [0, 1], [-1, 0], [0, -1]][k] as [number, number];
  }
  const r = (deg * Math.PI) / 180;
  return [Math.cos(r), Math.sin(r)];
}

/** Whether m is the identity. */
export function isIdentity(m: Matrix): boolean {
  return m[0] === 1 && m[1] === 0 && m[2] === 0 && m[3] === 1 && m[4] === 0 && m[5] === 0;
}

/**
 * Applies m to every control point (exact for cubic Béziers: affine maps commute with the
 * Bernstein combination).
 * @returns new contours; the input is not modified
 */
export function transformContours(contours: readonly CubicContour[], m: Matrix): CubicContour[] {
  if (isIdentity(m)) return contours.slice();
  return contours.map((c) => {
    const p = c.points;
    const out = new Array<number>(p.length);
    for (let k = 0; k < p.length; k += 2) {
      const x = p[k], y = p[k + 1];
      out[k] = m[0] * x + m[2] * y + m[4];
      out[k + 1] = m[1] * x + m[3] * y + m[5];
    }
    return { closed: c.closed, points: out };
  });
}
