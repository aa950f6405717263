// The fonts the demo's text mode offers: the Latin subsets of @fontsource packages (devDependencies),
// the same files the glyph fixtures were read from for Courier Prime and Tinos. The browser entry of
// shapeblend/text reads TrueType or OpenType bytes only, so the demo's Vite config
// (demo/vite.config.ts) unwraps these WOFF files with the package's own Node decoders and serves or
// emits them as `fonts/<id>.ttf`. Shared by that config (Node) and the page: no imports.

/** One font of the text mode. */
export interface TextFont {
  /** The file name under `fonts/` (without `.ttf`) and the value of the font pickers. */
  readonly id: string;
  /** The family name, as the page and error messages name it. */
  readonly family: string;
  /** The font's file inside node_modules, as a package path Node can resolve. */
  readonly source: string;
  readonly license: string;
}

const fontsource = (id: string, family: string): TextFont => ({
  id,
  family,
  source: `@fontsource/${id}/files/${id}-latin-400-normal.woff`,
  license: 'SIL OFL 1.1',
});

/** The fonts, in the pickers' order: a monospace, a serif, three sans serifs. */
export const TEXT_FONTS: readonly TextFont[] = [
  fontsource('courier-prime', 'Courier Prime'),
  fontsource('tinos', 'Tinos'),
  fontsource('inter', 'Inter'),
  fontsource('work-sans', 'Work Sans'),
  fontsource('roboto', 'Roboto'),
];

/** Where a font's TrueType bytes are, relative to the page. */
export const fontPath = (id: string): string => `fonts/${id}.ttf`;
