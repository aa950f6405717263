// Test-only loaders for the committed glyph and icon fixtures (test/fixtures/), with their types.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';

export const FIXTURES = resolve(import.meta.dirname, '../fixtures');

/** One glyph: its character, advance width and SVG path data in the font file's frame. */
export interface GlyphFixture {
  readonly char: string;
  readonly name: string | null;
  readonly advance: number;
  readonly d: string;
}

/** test/fixtures/glyphs/<font>.json, written by scripts/extract-glyphs.mjs. */
export interface GlyphFile {
  readonly family: string;
  readonly version: string;
  readonly license: string;
  readonly source: string;
  readonly frame: string;
  readonly unitsPerEm: number;
  readonly ascender: number;
  readonly descender: number;
  readonly glyphs: readonly GlyphFixture[];
}

/** One icon of test/fixtures/icons/icons.json, written by scripts/extract-icons.mjs. */
export interface IconFixture {
  readonly name: string;
  readonly source: string;
  readonly file: string;
  readonly license: string;
  readonly viewBox: readonly [number, number, number, number];
  readonly fillRule: 'nonzero' | 'evenodd';
  readonly d: string;
  readonly sourcePaths: readonly string[];
}

export const FONT_FILES = ['courier-prime', 'tinos'] as const;

export function loadGlyphFile(font: (typeof FONT_FILES)[number]): GlyphFile {
  return JSON.parse(readFileSync(resolve(FIXTURES, 'glyphs', `${font}.json`), 'utf8')) as GlyphFile;
}

export function loadIcons(): readonly IconFixture[] {
  const doc = JSON.parse(readFileSync(resolve(FIXTURES, 'icons', 'icons.json'), 'utf8')) as { icons: IconFixture[] };
  return doc.icons;
}
