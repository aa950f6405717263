// The checks that make a blend document drawable at every t, shared by the player (which must
// stay tiny and dependency-free) and the core's full decoder. The error's path says where, its
// code what (FormatError gives the meaning of each code).

import { FormatError, type FormatErrorCode } from './format-error.js';
import type { BlendDocumentV1 } from './types.js';

/**
 * Throws FormatError unless `d` is a format-1 blend document whose every contour can be drawn
 * at every t: numbers finite and within ±1e15 (so no sum or difference in a frame overflows);
 * per end n ≥ 4 control points (x, y pairs) and n + 4 non-decreasing knots with a non-empty
 * domain [k₃, kₙ] and a clamped start (k₁ = k₃: the curve starts at the first control point); both ends of equal length. (That a closed contour's ends close exactly is
 * the full decoder's concern: drawing does not depend on it.) Then the knots at
 * any t are a convex combination of two such vectors, hence non-decreasing with a non-empty
 * domain, and every Bézier extraction divides by a positive span width: no NaN reaches a frame.
 */
export function checkDrawable(d: unknown): asserts d is BlendDocumentV1 {
  const doc = d as any;
  check(doc?.format === 'shapeblend', 'not-a-document', '$');
  check(doc.version === 1, 'unsupported-version', '$.version');
  check(Array.isArray(doc.contours), 'bad-structure', '$.contours');
  doc.contours.map((c: any, i: number) => {
    let n = 0;
    for (const end of ['from', 'to']) {
      const q = `$.contours[${i}].${end}`;
      const k = c?.[end]?.knots;
      const p = c?.[end]?.points;
      check(typeof c?.closed === 'boolean' && Array.isArray(k) && Array.isArray(p), 'bad-structure', q);
      const m = p.length / 2;
      check(m >= 4 && m % 1 === 0 && (!n || m === n), 'bad-structure', `${q}.points`);
      check(k.length === m + 4, 'bad-structure', `${q}.knots`);
      for (const [a, name] of [[k, 'knots'], [p, 'points']]) {
        const j = a.findIndex((x: unknown, i: number) => !(typeof x === 'number' && x * x <= 1e30) || (a === k && i && x < k[i - 1]));
        check(j < 0, 'bad-value', `${q}.${name}[${j}]`);
      }
      check(k[m] > k[3] && k[1] === k[3], 'bad-value', `${q}.knots`);
      n = m;
    }
  });
}

/** FormatError `code` at `path` unless `ok` (shared with checkFields). */
export function check(ok: boolean, code: FormatErrorCode, path: string): void {
  if (!ok) throw new FormatError(code, path);
}
