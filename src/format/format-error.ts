// The typed error of the blend document decoders.

/** Stable codes of FormatError. */
export type FormatErrorCode = 'not-json' | 'not-a-document' | 'unsupported-version' | 'bad-value' | 'bad-structure' | 'too-large';

/**
 * A blend document that cannot be read or drawn. `path` is a JSON path to the offending value
 * (e.g. `$.contours[2].to.knots[7]`), `code` a stable machine-readable reason. The message
 * starts with the path, then says what is wrong (the code itself, in the player's compact
 * checks: 'bad-value' = not a finite number within ±1e15, knots out of order, an empty domain
 * or an open end on a closed contour; 'bad-structure' = a missing or mis-sized array; 'too-large' =
 * over the decoders' size limits, check-size.ts).
 */
export class FormatError extends Error {
  // `declare`: assigned in the constructor, no class-field code emitted (the player counts bytes).
  declare readonly code: FormatErrorCode;
  declare readonly path: string;
  constructor(code: FormatErrorCode, path: string, detail?: string) {
    super(`${path}: ${detail ?? code}`);
    this.name = 'FormatError';
    this.code = code;
    this.path = path;
  }
}
