// Cubic contours → SVG path data ("M x y C … Z"), with optional rounding to `digits` decimals.
// Reference: W3C SVG 1.1 (Second Edition), §8.3.9 (path grammar); d3-path's `digits` (M. Bostock, d3-path 3.1).

import type { CubicContour } from '../shape/types.js';

/** Largest `digits` accepted: the limit of `Number.prototype.toFixed`. */
const MAX_DIGITS = 100;

/**
 * Writes cubic contours as SVG path data: per contour `M x y`, then `C c1x c1y c2x c2y x y`
 * per segment, then `Z` if it is closed; tokens separated by single spaces, contours too.
 *
 * A closed contour's last end point is written (it equals the start), so `Z` adds no segment
 * when the result is parsed again: `parsePath(contoursToPathData(parsePath(d)))` deep-equals
 * `parsePath(d)` at full precision.
 *
 * Numbers:
 * - `digits` omitted: full precision, the shortest decimal that reads back to the same
 *   double (`String(x)`, ECMAScript Number::toString), e.g. `0.1`, `1e-7`, `1e+21`;
 * - `digits` = n: rounded to n decimal places (`toFixed(n)`, i.e. correctly rounded from the
 *   binary value: 1.005 → "1" with n = 2, since 1.005 is 1.00499999…), then trailing
 *   zeros and a trailing "." removed;
 * - in both cases −0 (and anything that rounds to it) is written `0`.
 *
 * A contour without segments is written as a lone `M x y` (plus `Z` if closed).
 *
 * @param contours - contours to write; `points` must have length 2 + 6·segments, finite
 * @param digits - decimal places, an integer in [0, 100]; omit for full precision
 * @returns a new string; `""` for no contours
 * @throws RangeError if `digits` is not an integer in [0, 100], or a contour has a malformed
 *   `points` length or a non-finite coordinate (SVG path data cannot express them)
 * @see W3C, "Scalable Vector Graphics (SVG) 1.1 (Second Edition)", 2011, §8.3.9; M. Bostock,
 *      d3-path, `pathRound(digits)` (https://github.com/d3/d3-path).
 */
export function contoursToPathData(contours: readonly CubicContour[], digits?: number): string {
  if (digits !== undefined && !(Number.isInteger(digits) && digits >= 0 && digits <= MAX_DIGITS)) {
    throw new RangeError(`digits must be an integer in [0, ${MAX_DIGITS}], got ${String(digits)}`);
  }
  const fmt = digits === undefined ? formatFull : (x: number) => formatFixed(x, digits);
  const parts: string[] = [];
  contours.forEach((contour, i) => {
    const p = contour.points;
    if (p.length < 2 || (p.length - 2) % 6 !== 0) {
      throw new RangeError(
        `contour ${i}: points must have length 2 + 6·segments, got ${p.length}`,
      );
    }
    for (let k = 0; k < p.length; k++) {
      if (!Number.isFinite(p[k])) {
        throw new RangeError(`contour ${i}: points[${k}] is ${String(p[k])}, not a finite number`);
      }
    }
    parts.push('M', fmt(p[0]), fmt(p[1]));
    for (let k = 2; k < p.length; k += 6) {
      parts.push('C', fmt(p[k]), fmt(p[k + 1]), fmt(p[k + 2]), fmt(p[k + 3]), fmt(p[k + 4]),
        fmt(p[k + 5]));
    }
    if (contour.closed) parts.push('Z');
  });
  return parts.join(' ');
}

/** Shortest round-trip decimal; −0 → "0". */
function formatFull(x: number): string {
  return String(x); // String(-0) is already "0"
}

/** Rounded to `digits` places, trailing zeros stripped, −0 → "0". */
function formatFixed(x: number, digits: number): string {
  let s = x.toFixed(digits); // exponential form for |x| ≥ 1e21, which has no trailing zeros
  if (s.includes('.') && !s.includes('e')) s = s.replace(/\.?0+$/, '');
  return s === '-0' ? '0' : s;
}
