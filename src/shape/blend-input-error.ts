// The typed error of blend()'s inputs, its options and its shapes (in the shape layer, so that
// every layer that checks an input can throw it).

/**
 * Stable codes of BlendInputError:
 * - 'unknown-option': an option blend() does not have (a misspelling, usually);
 * - 'bad-option': an option's value out of its documented range;
 * - 'not-a-shape': neither path data nor a Shape, or a contour without its fields;
 * - 'not-finite': a coordinate that is not a finite number;
 * - 'out-of-range': a coordinate beyond ±1e14 (or control points beyond what a document holds);
 * - 'too-small': shapes smaller than 1e-9;
 * - 'too-large': more contours, segments, anchors or lattice nodes than the limits allow (option `limits`).
 *
 * A getter or Proxy trap that throws while blend() reads the caller's options or shapes is a
 * 'bad-option' (options) or 'not-a-shape' (shapes) error whose path names the field being read,
 * the thrown value its `cause`.
 */
export type BlendInputErrorCode = 'unknown-option' | 'bad-option' | 'not-a-shape' | 'not-finite' | 'out-of-range' | 'too-small' | 'too-large';

/**
 * Bad input to blend(). A RangeError (as blend()'s option errors always were), with a stable
 * `code` and `path`: where the problem is, e.g. `options.strech`, `from.contours[2].points[7]`,
 * `to` or `limits.segments`. The message starts with the path, then says what was expected.
 */
export class BlendInputError extends RangeError {
  readonly code: BlendInputErrorCode;
  readonly path: string;
  constructor(code: BlendInputErrorCode, path: string, detail: string, options?: ErrorOptions) {
    super(`${path}: ${detail}`, options);
    this.name = 'BlendInputError';
    this.code = code;
    this.path = path;
  }
}
