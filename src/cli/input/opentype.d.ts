// The part of opentype.js 2.0.0 (a CommonJS/UMD package without type declarations) the CLI uses.
// Reference: opentype.js README, "Loading a font" and "Glyph" (https://github.com/opentypejs/opentype.js).

declare module 'opentype.js' {
  /** One path command in font units, y up (as stored in the font). */
  export interface PathCommand {
    type: 'M' | 'L' | 'Q' | 'C' | 'Z';
    x?: number; y?: number; x1?: number; y1?: number; x2?: number; y2?: number;
  }
  export interface Path {
    commands: PathCommand[];
    unitsPerEm?: number;
  }
  export interface Glyph {
    index: number;
    name: string | null;
    unicode?: number;
    advanceWidth?: number;
    path: Path;
    getPath(x: number, y: number, fontSize: number): Path;
  }
  export interface Font {
    unitsPerEm: number;
    outlinesFormat: string;
    numGlyphs: number;
    charToGlyph(char: string): Glyph | null;
    nameToGlyph(name: string): Glyph | null | undefined;
    hasChar(char: string): boolean;
    /** Kerning between two glyphs in font units: GPOS pair adjustments where the font has GPOS (extension lookups skipped), else the `kern` table. */
    getKerningValue(left: Glyph, right: Glyph): number;
    names: Record<string, unknown>;
  }
  const opentype: { parse(buffer: ArrayBuffer): Font };
  export default opentype;
}
