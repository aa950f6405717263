// shapeblend/text in Node: the same entry, with WOFF and WOFF2 fonts read too (unwrapped by the
// CLI's checked decoders: Node's zlib, Google's WOFF2 decoder).

import { unwrapFont } from '../cli/input/read-glyph.js';
import { useFontUnwrap } from './shape-from-text.js';

useFontUnwrap(unwrapFont);

export * from './index.js';
