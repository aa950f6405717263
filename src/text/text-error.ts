// The typed error of text input (shapeblend/text): what is wrong, naming the font, the
// character and where it is in the text.

/** Why text cannot be laid out or blended. */
export type TextErrorCode =
  /** The text is empty, or only white space that draws nothing at either end. */
  | 'text-empty'
  /** The text has more letters (grapheme clusters) than the limit, MAX_TEXT_LETTERS. */
  | 'text-too-long'
  /** The font has no glyph for a character of the text. */
  | 'text-no-glyph'
  /** The font cannot be read, or a glyph's outline data is damaged. */
  | 'font-parse'
  /** An option is not one the function takes. */
  | 'bad-option';

/** An error of `shapeFromText` or `blendText`, with a stable `code` and a message naming the font and the place. */
export class TextError extends Error {
  readonly code: TextErrorCode;
  /** The index of the letter at fault in its text (grapheme clusters, from 0), or null. */
  readonly letter: number | null;
  constructor(code: TextErrorCode, message: string, letter: number | null = null, options?: ErrorOptions) {
    super(message, options);
    this.name = 'TextError';
    this.code = code;
    this.letter = letter;
  }
}
