// The docs gallery's blend documents (docs/public/gallery/*.json), made with the package itself:
// two glyph pairs and two icon pairs from test/fixtures (through demo/pairs.ts, as the demo and
// the README figures take them), a word set in two Fontsource typefaces, and a looping sequence
// of Material Design weather icons. scripts/docs/build.mjs bundles this file with esbuild (the
// package's TypeScript source, no `npm run build` needed) and calls writeGallery(dir, root).
//
// Deterministic: blend() is, and nothing here depends on time or locale, so the same source
// writes the same bytes.

import { mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { glyphPair, iconPair, ICON_UNITS, scaleToUnits, type BlendPair } from '../../demo/pairs.js';
import { blend } from '../../src/blend/blend.js';
import { blendSequence } from '../../src/blend/blend-sequence.js';
import { blendText, shapeFromText } from '../../src/text/node.js';
import type { BlendDocumentV1, BlendSequenceV1 } from '../../src/format/types.js';

/** One gallery entry: the file docs/gallery.md shows, and how it was made (for the build's log). */
export interface GalleryEntry {
  readonly file: string;
  readonly made: string;
}

function pairDocument(pair: BlendPair): BlendDocumentV1 {
  const { from, to } = pair;
  if (from.fillRule !== to.fillRule) throw new Error(`${pair.id}: the ends have different fill rules (${from.fillRule}, ${to.fillRule})`);
  return blend(from.d, to.d, { fillRule: from.fillRule, viewBox: pair.viewBox });
}

function fontsource(root: string, pkg: string): Uint8Array {
  return new Uint8Array(readFileSync(join(root, 'node_modules/@fontsource', pkg, 'files', `${pkg}-latin-400-normal.woff2`)));
}

/** A Material Design icon's path data (24 × 24), scaled to the icon pairs' 1000 units. */
function mdi(root: string, name: string): string {
  const svg = readFileSync(join(root, 'node_modules/@mdi/svg/svg', `${name}.svg`), 'utf8');
  return scaleToUnits([...svg.matchAll(/ d="([^"]+)"/g)].map((m) => m[1]).join(' '), [0, 0, 24, 24]);
}

/** The icon pairs' frame (demo/pairs.ts iconPair): the icon square with a margin. */
const ICON_FRAME = ((m) => [-m, -m, ICON_UNITS + 2 * m, ICON_UNITS + 2 * m] as const)(0.06 * ICON_UNITS);

/** Writes every gallery document into `dir` (emptied first), reading fonts and icons under the repository `root`; returns what it wrote. */
export function writeGallery(dir: string, root: string): GalleryEntry[] {
  const made: Array<[string, string, BlendDocumentV1 | BlendSequenceV1]> = [
    ['glyph-a.json', 'Courier Prime “a” → Tinos “a” (test/fixtures/glyphs)', pairDocument(glyphPair('a'))],
    ['glyph-R.json', 'Courier Prime “R” → Tinos “R” (test/fixtures/glyphs)', pairDocument(glyphPair('R'))],
    ['icon-heart-star.json', 'mdi/heart → mdi/star (test/fixtures/icons)', pairDocument(iconPair('mdi/heart', 'mdi/star'))],
    ['icon-cog-gear.json', 'mdi/cog → bi/gear-fill (test/fixtures/icons)', pairDocument(iconPair('mdi/cog', 'bi/gear-fill'))],
    ['text-shape.json', 'Inter “Shape” → Tinos “Shape” (shapeFromText, blendText; @fontsource WOFF2)',
      blendText(shapeFromText(fontsource(root, 'inter'), 'Shape'), shapeFromText(fontsource(root, 'tinos'), 'Shape'), { align: 'center' })],
    ['sequence-weather.json', 'mdi weather-sunny → weather-night → weather-cloudy → back (blendSequence, loop)',
      blendSequence(['weather-sunny', 'weather-night', 'weather-cloudy'].map((n) => mdi(root, n)), { loop: true, viewBox: ICON_FRAME })],
  ];
  rmSync(dir, { recursive: true, force: true });
  mkdirSync(dir, { recursive: true });
  for (const [file, , doc] of made) writeFileSync(join(dir, file), JSON.stringify(doc));
  return made.map(([file, how]) => ({ file, made: how }));
}
