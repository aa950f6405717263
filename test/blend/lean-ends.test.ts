// Knot removal (options.lean) must not make the ends of a blend cross when the inputs do not:
// Work Sans "W" (Fontsource .woff2, overlaps united) has a 1-unit segment at its inner apex that
// knot removal within 0.7 units pushed past the next segment, so the guard found the ends
// crossing and judged nothing (the document had no quality record).
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { expect, test } from 'vitest';
import { analyzeBlend } from '../../src/analyze/analyze-blend.js';
import { analyzeFrame } from '../../src/analyze/analyze-frame.js';
import { blend } from '../../src/blend/blend.js';
import { parseFont, readGlyph } from '../../src/cli/input/read-glyph.js';
import { uniteShape } from '../../src/cli/input/unite-input.js';
import { shapeFromPathData } from '../../src/svg/shape-from-path-data.js';

const glyph = (family: string, ch: string) => {
  const file = resolve(process.cwd(), `node_modules/@fontsource/${family}/files/${family}-latin-400-normal.woff2`);
  const font = parseFont(new Uint8Array(readFileSync(file)), family);
  return uniteShape(shapeFromPathData(readGlyph(font, ch, family).d, 'nonzero'), family, 'em').shape;
};

test('Work Sans "W" → Courier Prime "W": ends that knot removal made cross are made again with every knot kept, and judged', () => {
  const from = glyph('work-sans', 'W'), to = glyph('courier-prime', 'W');
  // The input itself does not cross; with knot removal and no guard, its end does.
  expect(analyzeFrame(from.contours, from.contours.map((c) => c.depth), { fillRule: 'nonzero' }).clean).toBe(true);
  const lean = blend(from, to, { guard: false });
  expect(lean.options.lean).toBeGreaterThan(0);
  expect(analyzeBlend(lean, { ink: false }).endsClean).toBe(false);
  const doc = blend(from, to);
  expect(doc.options.lean).toBeUndefined();
  expect(doc.quality).toBeDefined();
  expect(doc.quality!.clean).toBe(true);
  expect(analyzeBlend(doc, { ink: false }).endsClean).toBe(true);
});

test('where knot removal keeps the ends clean, the lean document stays (Courier Prime "W" → Tinos "W")', () => {
  const doc = blend(glyph('courier-prime', 'W'), glyph('tinos', 'W'));
  expect(doc.options.lean).toBeGreaterThan(0);
  expect(doc.quality).toBeDefined();
});
