// Lean documents (docs/design.md §5.6): segments a frame draws and JSON size, with every knot
// the search placed (lean 0) and after knot removal (the default lean 0.001 and 0.0005), against
// the larger input's segment count; whether the frames stay clean (analyzeBlend, 19 frames).
// The target: a frame has at most 2× the segments of the larger input.
import { analyzeBlend } from '../src/analyze/analyze-blend.js';
import { blend } from '../src/blend/blend.js';
import type { BlendDocumentV1 } from '../src/format/types.js';
import { parsePath } from '../src/svg/parse-path.js';
import { GLYPH_PAIRS, ICON_PAIRS, type Pair } from './corpus.js';
import { median, quantile, table, writeResults } from './harness.js';

/** Bézier segments of a frame in (0, 1): spans of positive width at either end (an in-between frame draws both ends' spans). */
function frameSegments(doc: BlendDocumentV1): number {
  let n = 0;
  for (const c of doc.contours) {
    const ka = c.from.knots, kb = c.to.knots;
    for (let j = 3; j < ka.length - 4; j++) if (ka[j + 1] > ka[j] || kb[j + 1] > kb[j]) n++;
  }
  return n;
}

const inputSegments = (d: string) => parsePath(d).reduce((s, c) => s + (c.points.length - 2) / 6, 0);

const LEANS = [0, 0.0005, 0.001];
const corpora: Array<[string, Pair[]]> = [['glyph', GLYPH_PAIRS], ['icon', ICON_PAIRS]];
const results: Record<string, Record<string, unknown>> = {};
const rows: Array<Array<string | number>> = [];
for (const [kind, pairs] of corpora) {
  for (const lean of LEANS) {
    const segs: number[] = [], ratio: number[] = [], bytes: number[] = [];
    let clean = 0, within2 = 0;
    for (const p of pairs) {
      const doc = blend(p.from, p.to, { lean });
      const s = frameSegments(doc);
      const r = s / Math.max(inputSegments(p.from), inputSegments(p.to));
      segs.push(s);
      ratio.push(r);
      if (r <= 2) within2++;
      bytes.push(JSON.stringify(doc).length);
      if (analyzeBlend(doc).clean) clean++;
    }
    const row = { segments: median(segs), ratio: median(ratio), ratioP90: quantile(ratio, 0.9), ratioMax: Math.max(...ratio), within2, pairs: pairs.length, kb: median(bytes) / 1024, clean };
    results[`${kind}@${lean}`] = row;
    rows.push([kind, lean === 0 ? '0 (every knot)' : String(lean), row.segments, row.ratio.toFixed(2), row.ratioP90.toFixed(2), row.ratioMax.toFixed(2), `${within2}/${pairs.length}`, row.kb.toFixed(1), `${clean}/${pairs.length}`]);
  }
}
console.log('Segments per in-between frame and document size, with and without knot removal (median over pairs).\n');
table(['corpus', 'lean', 'segments', '× larger input', 'p90 ×', 'max ×', 'pairs ≤ 2×', 'JSON KB', 'clean frames'], rows);
writeResults('lean', results);
