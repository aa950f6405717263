// The typed error of <shape-blend> for what is not a document's fault: a `src` that could not be
// fetched, an attribute whose value it cannot use. (A document that cannot be read or drawn is
// the player's FormatError.)

/** Stable codes of ShapeBlendElementError. */
export type ShapeBlendElementErrorCode = 'fetch-failed' | 'bad-attribute';

/**
 * `code` says what went wrong, `source` where: the URL for 'fetch-failed' (with the HTTP `status`
 * when there was a response), the attribute's name for 'bad-attribute'. The message names both.
 */
export class ShapeBlendElementError extends Error {
  readonly code: ShapeBlendElementErrorCode;
  readonly source: string;
  readonly status?: number;
  constructor(code: ShapeBlendElementErrorCode, source: string, detail: string, status?: number, cause?: unknown) {
    super(code === 'fetch-failed' ? `<shape-blend> src "${source}": ${detail}` : `<shape-blend> attribute ${source}: ${detail}`, cause === undefined ? undefined : { cause });
    this.name = 'ShapeBlendElementError';
    this.code = code;
    this.source = source;
    if (status !== undefined) this.status = status;
  }
}
