// The typed error of the blend document decoder.

/** Stable codes of FormatError. */
export type FormatErrorCode =
  | 'not-json'
  | 'not-a-document'
  | 'unsupported-version'
  | 'bad-value'
  | 'bad-structure';

/**
 * A blend document that cannot be read or drawn. `path` is a JSON path to the offending value
 * (e.g. `$.contours[2].to.knots[7]`), `code` a stable machine-readable reason.
 */
export class FormatError extends Error {
  readonly code: FormatErrorCode;
  readonly path: string;
  constructor(code: FormatErrorCode, path: string, message: string) {
    super(`${path}: ${message}`);
    this.name = 'FormatError';
    this.code = code;
    this.path = path;
  }
}
