// The ways in of issue 14, measured: what each ships to a browser (esbuild --minify, gzip -9,
// the same bundling for the peers in the same run: GSAP with MorphSVGPlugin, flubber, and
// lottie-web, the player a Lottie export needs), what an export costs against shipping the
// document and the player, and what reading a .woff2 costs against the .woff of the same font.
import { readFileSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { gzipSync } from 'node:zlib';
import { build } from 'esbuild';
import { parseFont, readGlyph } from '../src/cli/input/read-glyph.js';
import { toCssKeyframes, toLottie, toSmil } from '../src/export/index.js';
import { decodeDrawable } from '../src/player/decode.js';
import { median, table, timeMs, writeResults } from './harness.js';

const require = createRequire(import.meta.url);
const gz = (b: Uint8Array | string) => gzipSync(typeof b === 'string' ? Buffer.from(b) : b, { level: 9 }).length;

async function bundled(entry: string, external: string[] = []): Promise<number> {
  const r = await build({ entryPoints: [entry], bundle: true, minify: true, format: 'esm', target: 'es2022', write: false, logLevel: 'error', external, platform: 'browser' });
  return gz(r.outputFiles[0].contents);
}

writeFileSync('bench/.out/eco-gsap.mjs', "import { gsap } from 'gsap';\nimport { MorphSVGPlugin } from 'gsap/MorphSVGPlugin';\ngsap.registerPlugin(MorphSVGPlugin);\nexport { gsap, MorphSVGPlugin };\n");
writeFileSync('bench/.out/eco-flubber.mjs', "export { interpolate } from 'flubber';\n");
writeFileSync('bench/.out/eco-lottie.mjs', "export { default } from 'lottie-web/build/player/lottie_svg.js';\n");
writeFileSync('bench/.out/eco-element.mjs', "import { defineShapeBlend } from '../../src/element/index.ts';\ndefineShapeBlend();\n");

const sizes: Array<[string, number]> = [
  ['shapeblend/player', await bundled('src/player/index.ts')],
  ['shapeblend/element (with the player, registered)', await bundled('bench/.out/eco-element.mjs')],
  ['shapeblend/react (react external)', await bundled('src/react/index.ts', ['react', 'react/jsx-runtime', 'react-dom'])],
  ['shapeblend/vue (vue external)', await bundled('src/vue/index.ts', ['vue'])],
  ['shapeblend/export (runs in a browser too)', await bundled('src/export/index.ts')],
  ['peer: GSAP + MorphSVGPlugin', await bundled('bench/.out/eco-gsap.mjs')],
  ['peer: flubber interpolate', await bundled('bench/.out/eco-flubber.mjs')],
  ['lottie-web SVG player (what a Lottie export plays in)', await bundled('bench/.out/eco-lottie.mjs')],
];
const gsapSize = sizes.find(([n]) => n.startsWith('peer: GSAP'))![1];
console.log('What each way in ships to a browser (bytes, minified and gzipped; ratio to GSAP + MorphSVG in this run):\n');
table(['bundle', 'bytes', '÷ GSAP + MorphSVG'], sizes.map(([n, b]) => [n, b, b / gsapSize]));

// Exports of the golden documents: keyframes, output size, time; against the document + player.
const fixtures = 'test/fixtures/format/v1';
const NAMES = ['glyph-B-to-D', 'glyph-o', 'icon-lock', 'open-wave', 'square-to-circle', 'stroke-x-to-check'];
const player = sizes[0][1];
const rows = NAMES.map((name) => {
  const text = readFileSync(`${fixtures}/${name}.json`, 'utf8');
  const doc = decodeDrawable(JSON.parse(text));
  const css = toCssKeyframes(doc, {}), smil = toSmil(doc, {}), lottie = toLottie(doc, {});
  const ms = timeMs(() => toLottie(doc, {}), 5, 1);
  return { name, keyframes: css.sampling.keyframes.length, doc: gz(text) + player, css: gz(css.svg), smil: gz(smil.svg), lottie: gz(lottie.json), lottieMs: ms };
});
console.log('\nExports at the default 0.25 px (gzip -9 bytes; "document + player" is what shapeblend/player ships instead):\n');
table(['document', 'keyframes', 'document + player', 'CSS svg', 'SMIL svg', 'Lottie json', 'Lottie ÷ (document + player)', 'toLottie ms'],
  rows.map((r) => [r.name, r.keyframes, r.doc, r.css, r.smil, r.lottie, r.lottie / r.doc, r.lottieMs]));

// .woff2 against .woff of the same Fontsource file, through the CLI's reader: parse + every glyph.
const woff = new Uint8Array(readFileSync(require.resolve('@fontsource/tinos/files/tinos-latin-400-normal.woff')));
const woff2 = new Uint8Array(readFileSync(require.resolve('@fontsource/tinos/files/tinos-latin-400-normal.woff2')));
const all = (bytes: Uint8Array, file: string) => {
  const font = parseFont(bytes, file);
  let n = 0;
  for (const c of 'abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789') n += readGlyph(font, c, file).d.length;
  return n;
};
const tWoff = timeMs(() => all(woff, 'tinos.woff'), 9, 2);
const tWoff2 = timeMs(() => all(woff2, 'tinos.woff2'), 9, 2);
console.log('\nReading Tinos (latin 400), parse + 62 glyphs, through the CLI reader (median ms):\n');
table(['file', 'bytes', 'ms', '÷ .woff'], [['.woff', woff.length, tWoff, 1], ['.woff2', woff2.length, tWoff2, tWoff2 / tWoff]]);

writeResults('ecosystem', { sizes: Object.fromEntries(sizes), exports: rows, font: { woffMs: tWoff, woff2Ms: tWoff2, woffBytes: woff.length, woff2Bytes: woff2.length }, medianLottieRatio: median(rows.map((r) => r.lottie / r.doc)) });
