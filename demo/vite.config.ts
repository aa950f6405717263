// The demo's Vite config (`npm start` = `vite demo`, `npm run demo:build` = `vite build demo` find
// it in demo/). Everything is Vite's default but ES workers (below) and one plugin, the text
// mode's fonts. The browser entry of shapeblend/text reads TrueType or OpenType bytes only (WOFF
// and WOFF2 are unwrapped in Node alone), and the fonts the demo bundles come as WOFF in
// @fontsource packages; so here, in Node, each is unwrapped by the package's own checked decoders
// (unwrapFont, as the CLI reads a font) and served by the dev server, or written into the build,
// as `fonts/<id>.ttf`. The page fetches them only when text mode is used: a build without this
// config (as the other demo tests make) still works, with text mode reporting the missing fonts.

import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { defineConfig, type Plugin } from 'vite';
import { unwrapFont } from '../src/cli/input/read-glyph.js';
import { fontPath, TEXT_FONTS } from './text-fonts.js';

/** Serves (dev) and emits (build) the text mode's fonts as TrueType bytes. */
export function textFonts(): Plugin {
  const require = createRequire(import.meta.url);
  const made = new Map<string, Uint8Array>();
  const ttf = (id: string): Uint8Array | null => {
    const font = TEXT_FONTS.find((f) => f.id === id);
    if (!font) return null;
    let bytes = made.get(id);
    if (!bytes) {
      bytes = unwrapFont(new Uint8Array(readFileSync(require.resolve(font.source))));
      made.set(id, bytes);
    }
    return bytes;
  };
  return {
    name: 'shapeblend-demo-text-fonts',
    configureServer(server) {
      const base = server.config.base;
      server.middlewares.use((req, res, next) => {
        const path = (req.url ?? '').split('?')[0];
        const m = path.startsWith(base) ? /^fonts\/([a-z0-9-]+)\.ttf$/.exec(path.slice(base.length)) : null;
        const bytes = m ? ttf(m[1]) : null;
        if (!bytes) return next();
        res.writeHead(200, { 'content-type': 'font/ttf', 'content-length': String(bytes.length), 'cache-control': 'no-cache' });
        res.end(bytes);
      });
    },
    generateBundle() {
      for (const f of TEXT_FONTS) this.emitFile({ type: 'asset', fileName: fontPath(f.id), source: ttf(f.id)! });
    },
  };
}

export default defineConfig({
  plugins: [textFonts()],
  // ES workers, so that the blend worker's text-mode code is a chunk of its own, loaded on first
  // use (without this config the workers are single files, text mode inlined: slower to start).
  worker: { format: 'es' },
  // The workers' CommonJS dependencies, bundled when the dev server starts: found only once a
  // worker first imports them, they would make the dev server re-bundle and reload the page.
  optimizeDeps: { include: ['clipper-lib', 'polygon-clipping', 'paper/dist/paper-core.js', 'fontkit', 'opentype.js'] },
});
