// Text split into letters as a reader sees them: extended grapheme clusters (Unicode UAX #29),
// by the platform's Intl.Segmenter, after NFC normalisation (so "e" + U+0301 is the one letter
// "é", drawn with the font's precomposed glyph where it has one).

let segmenter: Intl.Segmenter | undefined;

/** The grapheme clusters of `text`, NFC-normalised, in order. */
export function graphemes(text: string): string[] {
  segmenter ??= new Intl.Segmenter(undefined, { granularity: 'grapheme' });
  const out: string[] = [];
  for (const s of segmenter.segment(text.normalize('NFC'))) out.push(s.segment);
  return out;
}
