// Player speed: µs per frame of pathAt (SVG path data) and drawAt (canvas-style sink) on the
// glyph and icon corpus, against the core's reference evaluation (frameContours + path data
// writer, allocation-heavy) measured in the same run; pathAt's byte writer (path-at-fast.ts)
// and GSAP MorphSVG's frame on the same pairs; and the player's size.
import { writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { gzipSync } from 'node:zlib';
import flubber from 'flubber';
import { parsePath } from '../src/svg/parse-path.js';
import { build, type Plugin } from 'esbuild';
import { blend } from '../src/blend/blend.js';
import { frameContours } from '../src/frame/frame-contours.js';
import type { BlendDocumentV1 } from '../src/format/types.js';
import { drawAt, pathAt } from '../src/player/index.js';
import { intrinsic } from '../src/player/intrinsic.js';
import { pathAtFast } from '../src/player/path-at-fast.js';
import { contoursToPathData } from '../src/svg/serialize.js';
import { GLYPH_PAIRS, ICON_PAIRS } from './corpus.js';
import { GSAP_VERSION, gsapMorph } from './gsap-peer.js';
import { median, table, writeResults } from './harness.js';

const pairs = [...GLYPH_PAIRS, ...ICON_PAIRS];
const docs: Array<[string, BlendDocumentV1]> = pairs.map((p) => [p.kind, blend(p.from, p.to)]);
const sink = { moveTo() {}, bezierCurveTo() {}, closePath() {} };
const frames = 400;

/** µs per frame over `frames` frames spread over t ∈ [0, 1], median of 5 repetitions. */
function usPerFrame(doc: BlendDocumentV1, f: (doc: BlendDocumentV1, t: number) => unknown): number {
  for (let i = 0; i < 50; i++) f(doc, i / 50);
  const reps: number[] = [];
  for (let r = 0; r < 5; r++) {
    const t0 = performance.now();
    for (let i = 0; i < frames; i++) f(doc, i / (frames - 1));
    reps.push(((performance.now() - t0) * 1000) / frames);
  }
  return median(reps);
}

const rows: Array<Record<string, number | string>> = [];
for (const [j, [kind, doc]] of docs.entries()) {
  const spans = doc.contours.reduce((s, c) => s + c.from.points.length / 2 - 3, 0);
  // GSAP's frame: the tween set to progress t, and the path data it wrote read back, on the same
  // frames and repetitions as the player's. Under jsdom its attribute write is jsdom's, and
  // bench/gsap-peer.ts sets and removes its DOM globals around each frame (about 5 µs here).
  const morph = gsapMorph(pairs[j].from, pairs[j].to);
  rows.push({
    kind,
    spans,
    reference: usPerFrame(doc, (d, t) => contoursToPathData(frameContours(d, t), d.options.precision)),
    pathAt: usPerFrame(doc, (d, t) => pathAt(d, t)),
    drawAt: usPerFrame(doc, (d, t) => drawAt(sink, d, t)),
    intrinsic: usPerFrame(doc, (d, t) => drawAt(sink, d, t, { path: 'intrinsic', intrinsic })),
    pathAtFast: usPerFrame(doc, (d, t) => pathAtFast(d, t)),
    gsap: usPerFrame(doc, (_, t) => morph.at(t)),
  });
  morph.kill();
}
const m = (kind: string, key: string) => median(rows.filter((r) => r.kind === kind).map((r) => r[key] as number));
console.log(`Frame cost, µs per frame (median over pairs; ${frames} frames each). Reference: the core's frameContours + contoursToPathData, same run.\n`);
table(['corpus', 'spans', 'reference µs', 'pathAt µs', '× faster', 'drawAt (canvas sink) µs', '× faster', 'drawAt intrinsic µs'],
  ['glyph', 'icon'].map((k) => [k, m(k, 'spans'), m(k, 'reference'), m(k, 'pathAt'), m(k, 'reference') / m(k, 'pathAt'), m(k, 'drawAt'), m(k, 'reference') / m(k, 'drawAt'), m(k, 'intrinsic')]));
// Ratios per pair, then the median (not a ratio of medians).
const mr = (kind: string, a: string, b: string) => median(rows.filter((r) => r.kind === kind).map((r) => (r[a] as number) / (r[b] as number)));
console.log(`pathAt's writers, and GSAP MorphSVG ${GSAP_VERSION} (shapeIndex 'auto', bench/gsap-peer.ts) on the same pairs, µs per frame (median over pairs; ratios: median of each pair's ratio). The byte writer (src/player/path-at-fast.ts, shipped as shapeblend/player/fast) writes the same text; it is not the player's pathAt (size below).\n`);
table(['corpus', 'pathAt µs', 'byte writer µs', '× faster', 'GSAP µs', 'pathAt ÷ GSAP', 'byte writer ÷ GSAP'],
  ['glyph', 'icon'].map((k) => [k, m(k, 'pathAt'), m(k, 'pathAtFast'), mr(k, 'pathAt', 'pathAtFast'), m(k, 'gsap'), mr(k, 'pathAt', 'gsap'), mr(k, 'pathAtFast', 'gsap')]));

// `fast`: the player with the byte writer as its pathAt (every import of path-at.js resolved to it).
const fastWriter: Plugin = {
  name: 'byte-writer',
  setup(b) {
    b.onResolve({ filter: /^\.\/path-at\.js$/ }, () => ({ path: 'path-at', namespace: 'byte-writer' }));
    b.onLoad({ filter: /.*/, namespace: 'byte-writer' }, () => ({ contents: "export { pathAtFast as pathAt } from './path-at-fast.js';", resolveDir: resolve('src/player'), loader: 'ts' }));
  },
};
async function gz(entry: string, fast = false): Promise<number> {
  const r = await build({ entryPoints: [entry], bundle: true, minify: true, format: 'esm', target: 'es2022', write: false, logLevel: 'error', plugins: fast ? [fastWriter] : [] });
  return gzipSync(Buffer.from(r.outputFiles[0].contents), { level: 9 }).length;
}
// flubber's interpolate as a user would bundle it (same esbuild settings), from node_modules.
writeFileSync('bench/.out/flubber-entry.mjs', "export { interpolate } from 'flubber';\n");
const size = { player: await gz('src/player/index.ts'), playerWithByteWriter: await gz('src/player/index.ts', true), intrinsic: await gz('src/player/intrinsic.ts'), flubber: await gz('bench/.out/flubber-entry.mjs') };
// What a page would ship instead of a document to skip flubber at run time: 60 frames of its path data.
const flubberFrames = GLYPH_PAIRS.map((p) => {
  const f = flubber.interpolate(parsePath(p.from).map((c) => contoursToPathData([c]))[0], parsePath(p.to).map((c) => contoursToPathData([c]))[0], { maxSegmentLength: 10 });
  const text = JSON.stringify(Array.from({ length: 60 }, (_, i) => f(i / 59)));
  return [text.length, gzipSync(text, { level: 9 }).length];
});
const docBytes = docs.filter(([k]) => k === 'glyph').map(([, d]) => JSON.stringify(d).length);
const docGz = docs.filter(([k]) => k === 'glyph').map(([, d]) => gzipSync(JSON.stringify(d), { level: 9 }).length);
console.log('Sizes (esbuild --minify, gzip -9):\n');
table(['what', 'bytes'], [
  ['shapeblend/player', size.player], ['shapeblend/player with the byte writer as pathAt (budget 2048)', size.playerWithByteWriter], ['shapeblend/player/intrinsic', size.intrinsic], ['flubber interpolate (same bundling)', size.flubber],
  ['glyph document JSON (median)', median(docBytes)], ['glyph document JSON gzipped (median)', median(docGz)],
  ['60 precomputed flubber frames of the outline, JSON (median)', median(flubberFrames.map((x) => x[0]))],
  ['the same, gzipped (median)', median(flubberFrames.map((x) => x[1]))],
]);
writeResults('player', { frames, rows, size, glyphDocumentBytes: { json: median(docBytes), gzip: median(docGz) }, flubber60FramesBytes: { json: median(flubberFrames.map((x) => x[0])), gzip: median(flubberFrames.map((x) => x[1])) } });
