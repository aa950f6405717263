// Size limits of untrusted blend documents: checked before anything else, so that a document
// too large to draw in reasonable time is refused at once rather than drawn for minutes.

import { FormatError } from './format-error.js';

/** Most contours, and most numbers (knots and control-point coordinates), a document may hold. */
export interface DocumentLimits {
  readonly contours?: number;
  readonly numbers?: number;
}

/**
 * Default limits: 10,000 contours and 4,000,000 numbers (32 MB as doubles). A glyph document
 * holds a few hundred numbers, an icon's a few thousand; a frame of the largest allowed
 * document is drawn in about a second.
 */
export const DEFAULT_DOCUMENT_LIMITS = { contours: 10_000, numbers: 4_000_000 } as const;

/**
 * Refuses a document over the limits (only counts: the structure is checked afterwards).
 * @throws FormatError 'too-large' naming the limit and how to raise it
 */
export function checkSize(doc: unknown, limits: DocumentLimits = {}): void {
  const contours = (doc as { contours?: unknown } | null)?.contours;
  if (!Array.isArray(contours)) return;
  const maxContours = limits.contours ?? DEFAULT_DOCUMENT_LIMITS.contours;
  const maxNumbers = limits.numbers ?? DEFAULT_DOCUMENT_LIMITS.numbers;
  if (contours.length > maxContours) {
    throw new FormatError('too-large', '$.contours', `${contours.length} contours, more than the limit of ${maxContours} (the decoder's limits.contours raises it)`);
  }
  let numbers = 0;
  for (const c of contours) {
    for (const end of ['from', 'to'] as const) {
      const s = (c as Record<string, { knots?: unknown; points?: unknown } | undefined> | null)?.[end];
      if (Array.isArray(s?.knots)) numbers += s.knots.length;
      if (Array.isArray(s?.points)) numbers += s.points.length;
    }
  }
  if (numbers > maxNumbers) {
    throw new FormatError('too-large', '$.contours', `${numbers} knots and coordinates, more than the limit of ${maxNumbers} (the decoder's limits.numbers raises it)`);
  }
}
