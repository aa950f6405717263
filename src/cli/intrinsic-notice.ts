// The warning the CLI (blend, batch) and the Vite plugin give when a document they write needs the
// intrinsic vertex path: the bare player refuses such a document unless it is given
// `intrinsic` from shapeblend/player/intrinsic (the components and <shape-blend> load it
// themselves), and the quality guard may choose it without being asked (options.path 'linear').

import type { BlendDocumentV1 } from '../format/types.js';

/** The contours of `doc` drawn intrinsically (indices), or [] when none is. */
export function intrinsicContours(doc: Pick<BlendDocumentV1, 'contours'>): number[] {
  return doc.contours.flatMap((c, i) => (c.path === 'intrinsic' ? [i] : []));
}

/**
 * What to warn about `doc`, without the name of the file it goes to ("needs the intrinsic vertex
 * path (contour 0 of 3, chosen by the quality guard): …"), or null when it needs nothing.
 */
export function intrinsicNotice(doc: Pick<BlendDocumentV1, 'contours' | 'options'>): string | null {
  const k = intrinsicContours(doc);
  if (k.length === 0) return null;
  const which = k.length === doc.contours.length ? `every contour` : `contour${k.length === 1 ? '' : 's'} ${k.join(', ')} of ${doc.contours.length}`;
  const why = doc.options?.path === 'intrinsic' ? 'as asked' : 'chosen by the quality guard';
  return `needs the intrinsic vertex path (${which}, ${why}): pathAt, drawAt and createPlayer need option intrinsic from shapeblend/player/intrinsic (the React and Vue components and <shape-blend> load it themselves)`;
}
