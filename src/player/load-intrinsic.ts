// The intrinsic vertex path on demand, for the components and the element (not part of the
// player's entry point, so not of its 2 KB): a document that needs it loads
// shapeblend/player/intrinsic with a dynamic import(), which bundlers split into a chunk of its
// own (0.9 KB), fetched once and only by pages that show such a document.

import type { BlendDocumentJson } from '../format/json-types.js';
import type { VertexPathFn } from '../motion/vertex-path-fn.js';

let loaded: VertexPathFn | undefined;
let loading: Promise<VertexPathFn> | undefined;

/**
 * Whether drawing `docs` needs the intrinsic vertex path: `path` forces it (or forbids it with
 * 'linear'); otherwise any contour whose own path is 'intrinsic' does.
 */
export function needsIntrinsic(docs: BlendDocumentJson | readonly BlendDocumentJson[], path?: string): boolean {
  if (path === 'linear') return false;
  return path === 'intrinsic' || ([] as BlendDocumentJson[]).concat(docs as BlendDocumentJson[]).some((d) => d?.contours?.some?.((c) => c?.path === 'intrinsic'));
}

/** The intrinsic path if it has been loaded already (synchronously usable), else undefined. */
export const loadedIntrinsic = (): VertexPathFn | undefined => loaded;

/**
 * Loads shapeblend/player/intrinsic (once; later calls share the promise). A failed load (a chunk
 * that could not be fetched) rejects, and the next call tries again.
 */
export function loadIntrinsic(): Promise<VertexPathFn> {
  loading ??= import('./intrinsic.js').then(
    (m) => (loaded = m.intrinsic),
    (e: unknown) => {
      loading = undefined;
      throw e;
    },
  );
  return loading;
}
