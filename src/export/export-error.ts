// The typed error of the exporters (CSS keyframes, SMIL, Lottie): a bad option, a document
// that has nothing the engines could animate, an export that would hold a number that is not
// finite, or one too large to make in seconds. A document that cannot be drawn at all is the
// player's FormatError, passed through unchanged.

/**
 * Stable codes of ExportError: 'bad-option'; 'empty-document'; 'not-finite' (the options scale
 * a value of the export past what a double holds: the exporters write no Infinity or NaN);
 * 'too-large' (the keyframes asked for would take more than the sampling budget, see sample.ts).
 */
export type ExportErrorCode = 'bad-option' | 'empty-document' | 'not-finite' | 'too-large';

/**
 * An export that cannot be made. `path` names the offending value: an option
 * (`options.frames`) or a place in the document (`$.contours`); `code` is the stable reason.
 * The message starts with the path, then says what is wrong and what is expected.
 */
export class ExportError extends Error {
  declare readonly code: ExportErrorCode;
  declare readonly path: string;
  constructor(code: ExportErrorCode, path: string, detail: string) {
    super(`${path}: ${detail}`);
    this.name = 'ExportError';
    this.code = code;
    this.path = path;
  }
}
