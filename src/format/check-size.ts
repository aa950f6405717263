// Size limits of untrusted blend documents: checked before anything else, so that a document
// too large to draw in reasonable time is refused at once rather than drawn for seconds.

import { FormatError } from './format-error.js';

/** Most contours, and most numbers (knots and control-point coordinates), a document may hold. */
export interface DocumentLimits {
  readonly contours?: number;
  readonly numbers?: number;
}

/**
 * Default limits: 2,000 contours and 120,000 numbers. A contour of n control points holds
 * 6n + 8 numbers (n + 4 knots and 2n coordinates at each end), so the documents allowed hold at
 * most 20,000 control points, each a cubic segment of every frame. A frame costs 2 to 4 µs per
 * segment (pathAt, this machine), so one frame of the largest document allowed takes well
 * under 100 ms (measured 35 to 90 ms at 20,000; the limits before, 10,000 contours and
 * 4,000,000 numbers, allowed 660,000 segments and 2.5 to 3.5 s a frame). A glyph document holds
 * a few hundred control points, an icon's a few thousand, blend()'s of large inputs about
 * 11,000.
 */
export const DEFAULT_DOCUMENT_LIMITS = { contours: 2_000, numbers: 120_000 } as const;

/**
 * Refuses a document over the limits (only counts: the structure is checked afterwards).
 * @throws FormatError 'too-large' naming the limit and how to raise it
 */
export function checkSize(doc: unknown, limits: DocumentLimits = {}): void {
  const contours = (doc as { contours?: unknown } | null)?.contours;
  if (!Array.isArray(contours)) return;
  const over = (key: keyof DocumentLimits, count: number, what: string) => {
    const max = limits[key] ?? DEFAULT_DOCUMENT_LIMITS[key];
    if (count > max) throw new FormatError('too-large', '$.contours', `${count} ${what}, more than the limit of ${max} (the decoder's limits.${key} raises it)`);
  };
  over('contours', contours.length, 'contours');
  let numbers = 0;
  for (const c of contours as any[]) {
    for (const end of ['from', 'to']) for (const a of [c?.[end]?.knots, c?.[end]?.points]) if (Array.isArray(a)) numbers += a.length;
  }
  over('numbers', numbers, 'knots and coordinates');
}

/** Knots and control-point coordinates of a well-formed document, as checkSize counts them. */
export function documentNumbers(doc: { readonly contours: ReadonlyArray<{ readonly from: { readonly knots: readonly number[]; readonly points: readonly number[] }; readonly to: { readonly knots: readonly number[]; readonly points: readonly number[] } }> }): number {
  let n = 0;
  for (const c of doc.contours) n += c.from.knots.length + c.from.points.length + c.to.knots.length + c.to.points.length;
  return n;
}
