// What each way into the package costs a browser bundle, as README "What each way in costs"
// reports it: every entry bundled by esbuild (minified, ES modules, code splitting, the
// frameworks left out), the chunks it loads at once gzipped (-9) and added up, and apart from
// them the chunks it imports on demand (the intrinsic vertex path, sequences).
// Run: node bench/entry-sizes.mjs
import { build } from 'esbuild';
import { gzipSync } from 'node:zlib';

const ENTRIES = {
  'shapeblend/player': 'src/player/index.ts',
  'shapeblend/react': 'src/react/index.ts',
  'shapeblend/vue': 'src/vue/index.ts',
  'shapeblend/element/define': 'src/element/define.ts',
  'shapeblend/export': 'src/export/index.ts',
  shapeblend: 'src/index.ts',
  'shapeblend/text (browser entry)': 'src/text/index.ts',
};

const kb = (bytes) => `${(bytes / 1024).toFixed(1)} KB`;
console.log('| entry | at first load | on demand |\n|---|---:|---:|');
for (const [name, file] of Object.entries(ENTRIES)) {
  const r = await build({
    entryPoints: { entry: file }, bundle: true, minify: true, write: false, format: 'esm', platform: 'browser',
    splitting: true, outdir: 'bench/.out/entry-sizes', metafile: true, logLevel: 'silent',
    external: ['react', 'react/jsx-runtime', 'react-dom', 'vue'],
  });
  const base = (p) => p.replace(/.*\//, '');
  const bytes = new Map(r.outputFiles.map((f) => [base(f.path), gzipSync(f.contents, { level: 9 }).length]));
  const imports = new Map(Object.entries(r.metafile.outputs).map(([p, o]) => [base(p), o.imports]));
  const atOnce = new Set(), onDemand = new Set();
  const visit = (f) => {
    if (atOnce.has(f)) return;
    atOnce.add(f);
    for (const i of imports.get(f) ?? []) {
      if (i.external) continue;
      if (i.kind === 'dynamic-import') onDemand.add(base(i.path));
      else visit(base(i.path));
    }
  };
  visit('entry.js');
  const sum = (files) => [...files].reduce((n, f) => n + (bytes.get(f) ?? 0), 0);
  const later = [...onDemand].filter((f) => !atOnce.has(f));
  console.log(`| ${name} | ${kb(sum(atOnce))} | ${later.length ? kb(sum(later)) : '—'} |`);
}
