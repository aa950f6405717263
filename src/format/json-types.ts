// The blend document as JSON gives it: what `JSON.parse` returns is `any`, but a JSON import
// (`import doc from './a.json'`, resolveJsonModule) is typed from the file, with every string a
// `string` and every tuple a `number[]`, which the strict BlendDocumentV1 ('shapeblend', 1,
// 'nonzero' | 'evenodd', [number, number]) does not take. The drawing entries (player,
// components, element, exporters) accept this loose shape and check at run time what the types
// no longer say (checkDrawable, checkFields: FormatError with a JSON path). Type-only module.

/** A spline as JSON gives it: knots and interleaved control points. */
export interface SplineJson {
  knots: readonly number[];
  points: readonly number[];
}

/** One contour pair as JSON gives it (see ContourPairV1; checked when first drawn). */
export interface ContourPairJson {
  closed: boolean;
  depth?: number;
  /** 'linear' or 'intrinsic' (checkFields). */
  path?: string;
  from: SplineJson;
  to: SplineJson;
  source?: { from: number | null; to: number | null };
  /** [t₀, t₁] (checkFields). */
  time?: readonly number[];
}

/**
 * A blend document as a JSON import or `JSON.parse` gives it: the fields the drawing code reads,
 * with JSON's types. Every BlendDocumentV1 is one. `format` must be "shapeblend" and `version`
 * 1 (checked on first use, FormatError 'not-a-document' / 'unsupported-version').
 */
export interface BlendDocumentJson {
  format: string;
  version: number;
  generator?: string;
  options?: { precision?: number; path?: string };
  /** 'nonzero' or 'evenodd' (checkFields). */
  fillRule?: string;
  contours: readonly ContourPairJson[];
  /** width [w₀, w₁], cap butt | round | square, join miter | round | bevel (checkFields). */
  stroke?: { width: readonly number[]; cap: string; join: string };
  /** [x, y, width, height], width and height positive: the box players show by default (a malformed one is ignored). */
  viewBox?: readonly number[];
}
