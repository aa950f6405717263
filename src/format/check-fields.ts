// The named values of a document that drawing reads besides its numbers: the fill rule, each
// contour's vertex path, the stroke's caps and joins. checkDrawable (the 2 KB player's check) keeps every frame
// finite whatever these hold (a malformed `time` window is clamped like t); this adds what a
// loosely typed JSON document (json-types.ts) may get wrong and a renderer would otherwise take
// silently (an unknown path drawn linearly) or throw on later (a canvas given an unknown fill
// rule). Run by decodeDrawable, the components, the element and the exporters; the core's
// decodeDocument checks all of it with longer messages. Compact as checkDrawable is (the message
// is the path and the code): it counts against shapeblend/player/decode's 1 KB.

import { check } from './check-drawable.js';

/**
 * Throws FormatError 'bad-value' at the JSON path of the first value that is wrong: `fillRule`
 * (when present) nonzero or evenodd; a contour's `path` (when present) linear or intrinsic;
 * `stroke` (when present) `width` [w₀, w₁] each from 0 to 1e15 (the bound of every number a
 * document holds: a wider stroke made exports write Infinity), `cap` butt, round or square and
 * `join` miter, round or bevel. Call after checkDrawable (which makes `contours` an array of
 * objects).
 */
export function checkFields(d: unknown): void {
  const doc = d as any;
  const s = doc.stroke;
  check(/^(nonzero|evenodd)?$/.test(doc.fillRule ?? ''), 'bad-value', '$.fillRule');
  doc.contours.map((c: any, i: number) => check(/^(linear|intrinsic)?$/.test(c.path ?? ''), 'bad-value', `$.contours[${i}].path`));
  if (s) check(Array.isArray(s.width) && s.width.length === 2 && s.width.every((w: number) => w >= 0 && w * w <= 1e30) && /^(butt|round|square)$/.test(s.cap) && /^(miter|round|bevel)$/.test(s.join), 'bad-value', '$.stroke');
}
