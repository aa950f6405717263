// Player speed: µs per frame of pathAt (SVG path data) and drawAt (canvas-style sink) on the
// glyph and icon corpus, against the core's reference evaluation (frameContours + path data
// writer, allocation-heavy) measured in the same run; and the player's size.
import { writeFileSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import flubber from 'flubber';
import { parsePath } from '../src/svg/parse-path.js';
import { build } from 'esbuild';
import { blend } from '../src/blend/blend.js';
import { frameContours } from '../src/frame/frame-contours.js';
import type { BlendDocumentV1 } from '../src/format/types.js';
import { drawAt, pathAt } from '../src/player/index.js';
import { intrinsic } from '../src/player/intrinsic.js';
import { contoursToPathData } from '../src/svg/serialize.js';
import { GLYPH_PAIRS, ICON_PAIRS } from './corpus.js';
import { median, table, writeResults } from './harness.js';

const docs: Array<[string, BlendDocumentV1]> = [...GLYPH_PAIRS, ...ICON_PAIRS].map((p) => [p.kind, blend(p.from, p.to)]);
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
for (const [kind, doc] of docs) {
  const spans = doc.contours.reduce((s, c) => s + c.from.points.length / 2 - 3, 0);
  rows.push({
    kind,
    spans,
    reference: usPerFrame(doc, (d, t) => contoursToPathData(frameContours(d, t), d.options.precision)),
    pathAt: usPerFrame(doc, (d, t) => pathAt(d, t)),
    drawAt: usPerFrame(doc, (d, t) => drawAt(sink, d, t)),
    intrinsic: usPerFrame(doc, (d, t) => drawAt(sink, d, t, { path: 'intrinsic', intrinsic })),
  });
}
const m = (kind: string, key: string) => median(rows.filter((r) => r.kind === kind).map((r) => r[key] as number));
console.log(`Frame cost, µs per frame (median over pairs; ${frames} frames each). Reference: the core's frameContours + contoursToPathData, same run.\n`);
table(['corpus', 'spans', 'reference µs', 'pathAt µs', '× faster', 'drawAt (canvas sink) µs', '× faster', 'drawAt intrinsic µs'],
  ['glyph', 'icon'].map((k) => [k, m(k, 'spans'), m(k, 'reference'), m(k, 'pathAt'), m(k, 'reference') / m(k, 'pathAt'), m(k, 'drawAt'), m(k, 'reference') / m(k, 'drawAt'), m(k, 'intrinsic')]));

async function gz(entry: string): Promise<number> {
  const r = await build({ entryPoints: [entry], bundle: true, minify: true, format: 'esm', target: 'es2022', write: false, logLevel: 'error' });
  return gzipSync(Buffer.from(r.outputFiles[0].contents), { level: 9 }).length;
}
// flubber's interpolate as a user would bundle it (same esbuild settings), from node_modules.
writeFileSync('bench/.out/flubber-entry.mjs', "export { interpolate } from 'flubber';\n");
const size = { player: await gz('src/player/index.ts'), intrinsic: await gz('src/player/intrinsic.ts'), flubber: await gz('bench/.out/flubber-entry.mjs') };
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
  ['shapeblend/player', size.player], ['shapeblend/player/intrinsic', size.intrinsic], ['flubber interpolate (same bundling)', size.flubber],
  ['glyph document JSON (median)', median(docBytes)], ['glyph document JSON gzipped (median)', median(docGz)],
  ['60 precomputed flubber frames of the outline, JSON (median)', median(flubberFrames.map((x) => x[0]))],
  ['the same, gzipped (median)', median(flubberFrames.map((x) => x[1]))],
]);
writeResults('player', { frames, rows, size, glyphDocumentBytes: { json: median(docBytes), gzip: median(docGz) }, flubber60FramesBytes: { json: median(flubberFrames.map((x) => x[0])), gzip: median(flubberFrames.map((x) => x[1])) } });
