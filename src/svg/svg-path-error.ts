// The typed error thrown by the SVG path parser, with a stable code and a character offset.
// Reference: docs/design.md §10.3 (errors and validation policy); W3C SVG 1.1, §8.3.9 (path grammar).

/**
 * Stable machine-readable reason of an {@link SvgPathError}.
 *
 * - `'syntax'`: the text is not SVG path data (bad or missing number, unknown command letter,
 *   a drawing command before the first `M`, wrong argument count, negative arc radius…).
 *   The offset is where svg-path-parser stopped, which may be just after a truncated token
 *   (for `"M 10 10 L 1e"` it is 12, the end of the input).
 * - `'non-finite'`: the text is valid path data but a number overflows to ±Infinity
 *   (e.g. `1e400`), or an absolute coordinate computed from finite input does (relative
 *   offsets adding up past ±1.8e308). The offset is that of the number or of the command.
 * - `'too-large'`: more subpaths or drawing commands than the caller's limit (parsePath's
 *   option `limits`); the offset is that of the first command past it, and `limit` says which.
 *
 * New codes may be added in a minor version; existing codes never change meaning.
 */
export type SvgPathErrorCode = 'syntax' | 'non-finite' | 'too-large';

/** Characters of context shown on each side of the offset in the message. */
const SNIPPET_RADIUS = 24;

/** A short valid example quoted in every message. */
const VALID_EXAMPLE = 'M 10 10 L 90 10 Q 90 90 50 90 Z';

/**
 * Error thrown by {@link parsePath} for path data it cannot turn into geometry.
 *
 * `offset` is a 0-based UTF-16 code-unit index into the original `d` string (0 ≤ offset ≤
 * d.length). The message quotes the input around the offset with a caret under it, and
 * shows a valid example:
 *
 *     Invalid SVG path data (syntax) at offset 12: Expected [+\-] or [0-9] but end of input found.
 *       M 10 10 L 1e
 *                   ^
 *     Path data looks like "M 10 10 L 90 10 Q 90 90 50 90 Z".
 *
 * @see W3C, "Scalable Vector Graphics (SVG) 1.1 (Second Edition)", 2011, §8.3.9 "The grammar
 *      for path data".
 */
export class SvgPathError extends Error {
  /** Stable reason; see {@link SvgPathErrorCode}. */
  readonly code: SvgPathErrorCode;
  /** 0-based character offset into the path data where the problem was found. */
  readonly offset: number;
  /** With code 'too-large': the count that passed its limit. */
  readonly limit?: 'subpaths' | 'segments';

  /**
   * @param code - stable reason
   * @param offset - 0-based character offset into `input`
   * @param input - the whole path data (only a snippet of it is kept, in the message)
   * @param detail - one-sentence description of what is wrong
   * @param options - standard `ErrorOptions` (e.g. `cause`: the underlying parser error)
   */
  constructor(
    code: SvgPathErrorCode,
    offset: number,
    input: string,
    detail: string,
    options?: ErrorOptions & { readonly limit?: 'subpaths' | 'segments' },
  ) {
    super(formatMessage(code, offset, input, detail), options);
    this.name = 'SvgPathError';
    this.code = code;
    this.offset = offset;
    if (options?.limit !== undefined) this.limit = options.limit;
  }
}

/** Builds the message: reason, offset, a one-line snippet with a caret, and an example. */
function formatMessage(code: SvgPathErrorCode, offset: number, input: string, detail: string): string {
  const from = Math.max(0, offset - SNIPPET_RADIUS);
  const to = Math.min(input.length, offset + SNIPPET_RADIUS);
  const head = from > 0 ? '…' : '';
  const tail = to < input.length ? '…' : '';
  // Whitespace other than a space would break the caret alignment.
  const body = input.slice(from, to).replace(/[\t\n\r\f\v]/g, ' ');
  const caret = ' '.repeat(head.length + offset - from) + '^';
  return (
    `Invalid SVG path data (${code}) at offset ${offset}: ${detail}\n` +
    `  ${head}${body}${tail}\n` +
    `  ${caret}\n` +
    `Path data looks like "${VALID_EXAMPLE}".`
  );
}
