// The browser build for pages without a bundler (issue 26 item 4): one self-contained ES module
// per way in, at stable paths in the tarball, so that a page can load it from a CDN or its own
// folder with a plain <script type="module"> or an import map:
//
//   dist/browser/shape-blend.js   registers <shape-blend> (src/element/define.ts), with the player
//                                 and everything the element loads on demand inlined (the
//                                 intrinsic path, sequences): one request, no bare specifiers
//   dist/browser/element.js       the same without registering (src/element/index.ts)
//   dist/browser/player.js        the 2 KB player (src/player/index.ts)
//
// esbuild bundles and minifies them (ES2020, no code splitting, so a dynamic import() of the
// package's own modules is inlined), each with a source map into the shipped src/. Run by `npm run build`; `node scripts/build-browser.mjs DIR`
// writes into DIR instead (the tests do).
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { gzipSync } from 'node:zlib';
import { build } from 'esbuild';

const root = resolve(import.meta.dirname, '..');
const out = resolve(process.argv[2] ?? join(root, 'dist/browser'));
const version = JSON.parse(readFileSync(join(root, 'package.json'), 'utf8')).version;
const ENTRIES = [
  ['shape-blend', 'src/element/define.ts'],
  ['element', 'src/element/index.ts'],
  ['player', 'src/player/index.ts'],
];
mkdirSync(out, { recursive: true });
for (const [name, entry] of ENTRIES) {
  const r = await build({
    entryPoints: [join(root, entry)], bundle: true, minify: true, format: 'esm', target: 'es2020', splitting: false,
    outfile: join(out, `${name}.js`), write: true, metafile: true, logLevel: 'error', legalComments: 'none', sourcemap: true,
    banner: { js: `/* shapeblend ${version} ${name}.js (MIT): a self-contained ES module, see docs/guide/element.md "Without a bundler" */` },
  });
  const imports = Object.values(r.metafile.outputs).flatMap((o) => o.imports.map((i) => i.path));
  if (imports.length > 0) throw new Error(`${name}.js imports ${imports.join(', ')}: the browser build must be self-contained`);
  // The map names its file, as tsc's maps do (esbuild leaves the field out).
  const mapFile = join(out, `${name}.js.map`);
  writeFileSync(mapFile, JSON.stringify({ version: 3, file: `${name}.js`, ...JSON.parse(readFileSync(mapFile, 'utf8')) }));
  const bytes = readFileSync(join(out, `${name}.js`));
  console.log(`${join(out, `${name}.js`)}: ${bytes.length} bytes, ${gzipSync(bytes, { level: 9 }).length} gzipped`);
}
