// Fonts whose contours overlap (`npm run bench overlaps`): the .woff2 files of Fontsource's
// Roboto, Work Sans and Inter (400, cut from variable masters) overlap contours in most letters,
// their .woff files do not. Each font's 52 letters blended into Tinos 400 (the glyph corpus's
// target, test/fixtures/glyphs), as the font draws them and with overlaps removed first
// (removeOverlaps, src/overlap): clean = ends do not cross and no sampled frame crosses
// (docs/design.md §9.1), counted over all 52 pairs. The .woff rows are the control.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { analyzeBlend } from '../src/analyze/analyze-blend.js';
import { blend } from '../src/blend/blend.js';
import { parseFont, readGlyph } from '../src/cli/input/read-glyph.js';
import { closedCrossings, uniteOverlaps } from '../src/overlap/remove-overlaps.js';
import type { Shape } from '../src/shape/types.js';
import { shapeFromPathData } from '../src/svg/shape-from-path-data.js';
import { median, table, writeResults } from './harness.js';

const LETTERS = [...'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz'];
const tinos = new Map((JSON.parse(readFileSync(resolve(process.cwd(), 'test/fixtures/glyphs/tinos.json'), 'utf8')).glyphs as Array<{ char: string; d: string }>).map((g) => [g.char, g.d]));

interface Row { font: string; letters: number; overlapping: number; endsClean: number; clean: number; unclean: string; uniteMs: number }
const rows: Row[] = [];
const results: Record<string, unknown> = {};
for (const family of ['roboto', 'work-sans', 'inter']) {
  for (const ext of ['woff2', 'woff']) {
    const file = resolve(process.cwd(), `node_modules/@fontsource/${family}/files/${family}-latin-400-normal.${ext}`);
    const font = parseFont(readFileSync(file), file);
    for (const united of [false, true]) {
      if (ext === 'woff' && united) continue;
      let overlapping = 0, endsClean = 0, clean = 0;
      const unclean: string[] = [];
      const times: number[] = [];
      for (const ch of LETTERS) {
        let shape: Shape = shapeFromPathData(readGlyph(font, ch, file).d);
        if (closedCrossings(shape.contours).length > 0) overlapping++;
        if (united) {
          const t0 = performance.now();
          shape = uniteOverlaps(shape).shape;
          times.push(performance.now() - t0);
        }
        const q = analyzeBlend(blend(shape, tinos.get(ch)!));
        if (q.endsClean) endsClean++;
        if (q.endsClean && q.clean) clean++;
        else unclean.push(ch);
      }
      const name = `${family} ${ext}${united ? ', overlaps removed' : ''}`;
      rows.push({ font: name, letters: LETTERS.length, overlapping, endsClean, clean, unclean: unclean.join(''), uniteMs: united ? median(times) : NaN });
      results[name] = rows[rows.length - 1];
    }
  }
}
console.log('Letters A–Z a–z of each font (400) blended into Tinos 400; clean = ends and all 19 sampled frames free of crossings.\n');
table(['font', 'letters overlapping', 'ends clean', 'clean blends', 'share', 'not clean', 'removeOverlaps ms (median)'],
  rows.map((r) => [r.font, `${r.overlapping}/${r.letters}`, `${r.endsClean}/${r.letters}`, `${r.clean}/${r.letters}`, `${((100 * r.clean) / r.letters).toFixed(0)}%`, r.unclean || '—', Number.isFinite(r.uniteMs) ? r.uniteMs.toFixed(1) : '—']));
const after = rows.filter((r) => r.font.endsWith('overlaps removed'));
const total = after.reduce((n, r) => n + r.clean, 0), all = after.reduce((n, r) => n + r.letters, 0);
console.log(`.woff2 with overlaps removed: ${total}/${all} clean (${((100 * total) / all).toFixed(1)}%)\n`);
writeResults('overlaps', results);
