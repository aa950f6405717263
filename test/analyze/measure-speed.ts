// Speed of the analysis, and (with --survey) the clean share of the bundled glyph and icon
// blends. A measurement script, not a test: bundle it and run it under plain Node:
//
//   node_modules/.bin/esbuild test/analyze/measure-speed.ts --bundle --platform=node --format=esm \
//     --packages=external --outfile=test/analyze/.measure-speed.mjs \
//     && node test/analyze/.measure-speed.mjs --survey; rm -f test/analyze/.measure-speed.mjs
import { analyzeBlend } from '../../src/analyze/analyze-blend.js';
import { analyzeFrame } from '../../src/analyze/analyze-frame.js';
import { documentExtent } from '../../src/analyze/document-extent.js';
import { blend } from '../../src/blend/blend.js';
import { frameContours } from '../../src/frame/frame-contours.js';
import type { BlendDocumentV1 } from '../../src/format/types.js';
import { courier, glyph, GLYPH_CHARS, iconPathData, ICON_PAIRS, tinos } from '../helpers/fixtures.js';

/** Mean milliseconds per call over enough repetitions to fill about 20 ms. */
function time(f: () => void): number {
  f();
  let reps = 1;
  for (;;) {
    const t0 = performance.now();
    for (let i = 0; i < reps; i++) f();
    const dt = performance.now() - t0;
    if (dt > 20) return dt / reps;
    reps *= 2;
  }
}

const glyphDocs: Array<[string, BlendDocumentV1]> = GLYPH_CHARS.map((ch) => [ch, blend(glyph(courier, ch), glyph(tinos, ch))]);
const iconDocs: Array<[string, BlendDocumentV1]> = ICON_PAIRS.map(([a, b]) => [`${a} → ${b}`, blend(iconPathData(a), iconPathData(b))]);

for (const [label, docs] of [['62 Courier→Tinos glyph blends', glyphDocs], ['16 icon blends', iconDocs]] as const) {
  for (const tolerance of [1e-4, 1e-5, 1e-6]) {
    let frameSum = 0, frameMax = 0, blendSum = 0, blendMax = 0, edges = 0, edgesMax = 0;
    for (const [, doc] of docs) {
      const contours = frameContours(doc, 0.5);
      const depths = doc.contours.map((c) => c.depth);
      const options = { tolerance, extent: documentExtent(doc) };
      const e = analyzeFrame(contours, depths, options).edges;
      edges += e;
      edgesMax = Math.max(edgesMax, e);
      const tf = time(() => analyzeFrame(contours, depths, options));
      frameSum += tf;
      frameMax = Math.max(frameMax, tf);
      const tb = time(() => analyzeBlend(doc, { tolerance }));
      blendSum += tb;
      blendMax = Math.max(blendMax, tb);
    }
    const k = docs.length;
    console.log(
      `${label}, tolerance ${tolerance}: ${(edges / k).toFixed(0)} edges per frame (max ${edgesMax}); ` +
      `analyzeFrame(t = 0.5) ${(1000 * frameSum / k).toFixed(0)} µs mean, ${(1000 * frameMax).toFixed(0)} µs max; ` +
      `analyzeBlend (19 frames + 2 ends, including frameContours) ${(blendSum / k).toFixed(2)} ms mean, ${blendMax.toFixed(2)} ms max`,
    );
  }
}

if (process.argv.includes('--survey')) {
  for (const [label, docs] of [['glyph', glyphDocs], ['icon', iconDocs]] as const) {
    const rows = docs.map(([name, doc]) => ({ name, a: analyzeBlend(doc) }));
    const clean = rows.filter((r) => r.a.clean);
    const ratios = rows.map((r) => r.a.minAreaRatio);
    console.log(`${label} blends: ${clean.length}/${rows.length} clean; ends clean ${rows.filter((r) => r.a.endsClean).length}/${rows.length}; ` +
      `holes keep winding ${rows.filter((r) => r.a.holesKeepWinding).length}/${rows.length}; ` +
      `min area ratio: lowest ${Math.min(...ratios).toFixed(3)}, median ${ratios.sort((x, y) => x - y)[Math.floor(ratios.length / 2)].toFixed(3)}`);
    for (const r of rows.filter((x) => !x.a.clean)) {
      const f = r.a.firstCrossing!;
      console.log(`  unclean ${r.name}: ${r.a.selfCrossingFrames} frames self-crossing, ${r.a.mutualCrossingFrames} frames with contours crossing, ` +
        `first at t = ${f.t} (contours ${f.contours.join(' & ')}), min area ratio ${r.a.minAreaRatio.toFixed(3)}`);
    }
  }
}
