// How the exported SVG (CSS and SMIL) paints a blend: one filled path holding every contour (so
// holes and the fill rule work), or, for a stroke document, one stroked path per contour (so a
// part the player leaves out can be hidden on its own).

import { FormatError } from '../format/format-error.js';
import type { BlendDocumentV1 } from '../player/index.js';
import { escapeXml } from './escape.js';
import type { Sampling } from './sample.js';
import { fixed } from './timeline.js';

/** A path element of the export: the contours it draws and its own suffix of the animation name. */
export interface Part {
  readonly contours: number[];
  /** "" for the single filled path, "-i" for stroked contour i. */
  readonly suffix: string;
}

/** The path elements of a document's export. */
export function partsOf(doc: BlendDocumentV1): Part[] {
  if (!doc.stroke) return [{ contours: doc.contours.map((_, i) => i), suffix: '' }];
  return doc.contours.map((_, i) => ({ contours: [i], suffix: `-${i}` }));
}

const CAPS = ['butt', 'round', 'square'] as const;
const JOINS = ['miter', 'round', 'bevel'] as const;

/**
 * A stroke document's cap and join as the exporters' own constants (their index in the lists:
 * Lottie's codes are index + 1). The decoders check both already; the writers still take only
 * these constants, never the document's own strings: a document object may change between the
 * check and the write (a getter), and an array ["round"] passes a string comparison.
 * @throws FormatError 'bad-value' at $.stroke.cap or $.stroke.join
 */
export function strokeStyle(stroke: NonNullable<BlendDocumentV1['stroke']>): { cap: number; join: number } {
  const { cap, join } = stroke;
  const c = typeof cap === 'string' ? CAPS.indexOf(cap) : -1;
  const j = typeof join === 'string' ? JOINS.indexOf(join) : -1;
  if (c < 0) throw new FormatError('bad-value', '$.stroke.cap', 'expected "butt", "round" or "square"');
  if (j < 0) throw new FormatError('bad-value', '$.stroke.join', 'expected "miter", "round" or "bevel"');
  return { cap: c, join: j };
}

/** Attributes of the group around the paths: paint, fill rule, caps and joins. */
export function paintAttributes(doc: BlendDocumentV1, color: string | undefined): string {
  const c = escapeXml(color ?? 'currentColor');
  const s = doc.stroke;
  if (!s) return `fill="${c}" fill-rule="${doc.fillRule === 'evenodd' ? 'evenodd' : 'nonzero'}" stroke="none"`;
  const { cap, join } = strokeStyle(s);
  return `fill="none" stroke="${c}" stroke-linecap="${CAPS[cap]}" stroke-linejoin="${JOINS[join]}"`;
}

/** The opening <svg> tag: the view box and the output size. */
export function svgOpen(sampling: Sampling): string {
  const [x, y, w, h] = sampling.viewBox;
  const v = (z: number) => fixed(z, 6, 'options.viewBox');
  return `<svg xmlns="http://www.w3.org/2000/svg" viewBox="${v(x)} ${v(y)} ${v(w)} ${v(h)}" width="${fixed(sampling.width, 3, 'options.width')}" height="${fixed(sampling.height, 3, 'options.width')}">`;
}
