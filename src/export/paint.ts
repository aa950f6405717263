// How the exported SVG (CSS and SMIL) paints a blend: one filled path holding every contour (so
// holes and the fill rule work), or, for a stroke document, one stroked path per contour (so a
// part the player leaves out can be hidden on its own).

import type { BlendDocumentV1 } from '../player/index.js';
import type { Sampling } from './sample.js';
import { escapeXml, fixed } from './timeline.js';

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

/** Attributes of the group around the paths: paint, fill rule, caps and joins. */
export function paintAttributes(doc: BlendDocumentV1, color: string | undefined): string {
  const c = escapeXml(color ?? 'currentColor');
  const s = doc.stroke;
  if (!s) return `fill="${c}" fill-rule="${doc.fillRule === 'evenodd' ? 'evenodd' : 'nonzero'}" stroke="none"`;
  return `fill="none" stroke="${c}" stroke-linecap="${s.cap}" stroke-linejoin="${s.join}"`;
}

/** The opening <svg> tag: the view box and the output size. */
export function svgOpen(sampling: Sampling): string {
  const [x, y, w, h] = sampling.viewBox;
  return `<svg xmlns="http://www.w3.org/2000/svg" viewBox="${fixed(x, 6)} ${fixed(y, 6)} ${fixed(w, 6)} ${fixed(h, 6)}" width="${fixed(sampling.width, 3)}" height="${fixed(sampling.height, 3)}">`;
}
