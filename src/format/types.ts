// The blend document, format version 1: what `blend()` produces and the player draws.
// Type-only module (the player imports it with `import type`). Kept in sync with
// schema/blend-v1.schema.json by test/format/schema-sync.test.ts.

/** A clamped cubic B-spline as stored in a document. */
export interface SplineV1 {
  /** n + 4 non-decreasing knots (index conventions as in the package's BSpline type). */
  knots: number[];
  /** n control points interleaved x, y (2n numbers). */
  points: number[];
}

/**
 * Work of a blend or of one contour pair: the paper's three terms (stretching, bending,
 * kinking) and the travel term that keeps corresponding points near each other.
 */
export interface WorkV1 {
  stretch: number;
  bend: number;
  kink: number;
  travel: number;
  total: number;
}

/** How a blend's outlines are painted: filled (every subpath closed) or stroked as centre lines. */
export type PaintModeV1 = 'fill' | 'stroke';

/** How centre lines are stroked: the width at each end (interpolated like the knots), caps and joins. */
export interface StrokeV1 {
  /** Stroke width at t = 0 and at t = 1, in the document's units; a frame's width is (1 − t)·w₀ + t·w₁. */
  width: [number, number];
  cap: 'butt' | 'round' | 'square';
  join: 'miter' | 'round' | 'bevel';
}

/** How the control points travel from one end to the other. */
export type VertexPathV1 = 'linear' | 'intrinsic';

/**
 * One contour of the blend: the same contour at both ends as two B-splines with identical
 * knot structure (equal lengths; the i-th knot of one is paired with the i-th knot of the other).
 * A contour that appears or vanishes has one end collapsed to a point (all control points equal).
 */
export interface ContourPairV1 {
  closed: boolean;
  /** Nesting depth in the shape: 0 outline, 1 hole, 2 island in a hole, … */
  depth: number;
  /** Vertex path the player should use for this contour. */
  path: VertexPathV1;
  from: SplineV1;
  to: SplineV1;
  /**
   * Index of the source contour in each input shape, or null for the collapsed end. For a
   * contour with `ink`, its index among the pieces of that ink.
   */
  source: { from: number | null; to: number | null };
  /**
   * A piece of the ends' ink made by the quality guard (docs/design.md §6.8), not a contour of
   * either input: 'shared', a still contour of the ink both ends paint (`from` equals `to`);
   * 'from', a piece of the ink only the first end paints (it vanishes in place); 'to', of the ink
   * only the second end paints (it appears in place). Absent: an input's contour.
   */
  ink?: InkPieceV1;
  work: WorkV1;
  /**
   * The part of the timeline in which this contour moves, [t₀, t₁] with 0 ≤ t₀ < t₁ ≤ 1: at
   * document time t it is drawn at u = clamp((t − t₀)/(t₁ − t₀), 0, 1). Absent: [0, 1], u = t.
   * Written for contours that appear (ending at 1) or vanish (starting at 0).
   */
  time?: [number, number];
  /**
   * Present when the least-work search of this pair was bounded (docs/design.md §4.8): `tried` of
   * its `starts` starting correspondences were searched before the node budget ran out, and
   * multi-span moves ran to at most `maxRun` spans (less than options.maxRun on a very fine
   * lattice). The correspondence is the least-work one among those searched. Absent: exact.
   */
  search?: { starts: number; tried: number; maxRun: number };
}

/** The options that produced a document, recorded so the document is reproducible. */
export interface BlendOptionsV1 {
  stretch: number;
  bend: number;
  kink: number;
  kinkExponent: number;
  travel: number;
  /** Soft-knot spacing L_max as a fraction of the larger bounding-box extent of the two shapes. */
  softKnots: number;
  /** Longest run of the multi-span moves. */
  maxRun: number;
  /** Band width as a fraction of arc length, or null for the exact search. */
  band: number | null;
  /** Vertex path of every contour. */
  path: VertexPathV1;
  /** Decimal places kept in coordinates and knots. */
  precision: number;
  /** Anchor pairs: a point of the first shape pinned to a point of the second. */
  anchors: Array<{ from: [number, number]; to: [number, number] }>;
  /** Whether the quality guard ran. */
  guard: boolean;
  /** How the outlines were read: absent for 'fill' (every subpath closed), 'stroke' for centre lines. */
  paint?: PaintModeV1;
  /** Share of the timeline in which unpaired parts vanish or appear (absent: 1, the whole blend). */
  vanishSpan?: number;
  /** Knot-removal tolerance the document was made with, a fraction of the shapes' extent (absent: 0, every knot kept). */
  lean?: number;
  /** false: the guard was not to blend filled bands by their centre lines (absent: it may, docs/design.md §6.9). */
  centreLines?: false;
}

/** What the quality guard checked (19 frames, t = 0.05 … 0.95) and what it tried. */
export interface QualityV1 {
  /** No crossing in any sampled frame. */
  clean: boolean;
  /**
   * Least |area(t)| / min(|area(0)|, |area(1)|) over the sampled frames; for a stroke document,
   * of what its strokes paint, length × width (null where neither end has any).
   */
  minAreaRatio: number | null;
  holesKeepWinding: boolean;
  /** The alternatives tried, in order, each with its own check; empty when the first blend passed. */
  tried: Array<{ change: string; clean: boolean; minAreaRatio: number | null }>;
  /**
   * Alternatives not tried because they would have taken the guard past its work budget
   * (docs/design.md §9.3), in the order they came. Absent: none skipped.
   */
  skipped?: string[];
  /** The alternative kept, or null: the least-work blend itself (clean, or nothing better found). */
  chosen: string | null;
  /**
   * The fill rule the frames were judged under (under 'nonzero' outlines of one orientation that
   * overlap paint their union and are no crossing; 'evenodd' counts every crossing). Absent in
   * documents written before the ink rules.
   */
  fillRule?: 'nonzero' | 'evenodd';
  /** The ink of the kept blend (docs/design.md §9.1), where the ink rules apply (ends nearly alike, or band-like); absent elsewhere. */
  ink?: InkV1;
  /**
   * Present when the guard blended filled bands by their centre lines (chosen starts with
   * "bands blended by their centre lines", docs/design.md §6.9): how well the stroked ends
   * repaint each input's ink, |S ∩ F| / |S ∪ F|.
   */
  centreLines?: { fidelity: [number, number] };
}

/** Which ink a contour of the guard's ink pieces is a piece of (ContourPairV1.ink). */
export type InkPieceV1 = 'shared' | 'from' | 'to';

/** The ink of a blend as the guard judged it (19 frames). */
export interface InkV1 {
  /** Least share of the ink both ends paint (A ∩ B) that a frame still paints; null unless one end is nearly the other plus or minus a part (the common ink is at least 60 % of the larger end's). */
  sharedKept: number | null;
  /** Largest drift of the line weight from the ends' (line icons); null where the ends are not band-like. */
  weightDrift: number | null;
}

/** A blend document, format version 1. */
export interface BlendDocumentV1 {
  format: 'shapeblend';
  version: 1;
  /** Package name and version that wrote the document, e.g. "shapeblend 0.1.0". */
  generator: string;
  options: BlendOptionsV1;
  /** Fill rule to draw every frame with. */
  fillRule: 'nonzero' | 'evenodd';
  /** Total work of the blend (sum over contour pairs). */
  work: WorkV1;
  contours: ContourPairV1[];
  /** Present when the contours are centre lines to stroke (options.paint "stroke"); else they are filled. */
  stroke?: StrokeV1;
  /**
   * The box the inputs are drawn in, [x, y, width, height] in the document's units: an SVG's
   * viewBox, a glyph's em box and advance (both ends', as one box). The components, the element
   * and the exports show this box by default, so a morph sits where the icons it replaces sit.
   * Absent: they fit the control points.
   */
  viewBox?: [number, number, number, number];
  /** The quality guard's check (absent when the guard was off, or the ends cross already). */
  quality?: QualityV1;
  /**
   * Present in a blend of two texts (blendText, `shapeblend blend 'FONT:"TEXT"' …`): the texts
   * and which letter blended with which. The contours are listed letter pair by letter pair,
   * in the order of `letters`.
   */
  text?: TextV1;
}

/** The texts of a text blend and its letter pairs. */
export interface TextV1 {
  /** The text at t = 0 and at t = 1 (NFC-normalised). */
  from: string;
  to: string;
  /** How letters were paired: by position, or along a longest common subsequence of equal letters. */
  pairing: 'position' | 'lcs';
  /** How the two texts line up on their baseline: both start, centre or end at one x (absent: start). */
  align?: 'center' | 'end';
  /** Every letter of both texts exactly once, in reading order. */
  letters: TextLetterV1[];
}

/** One letter pair of a text blend. */
export interface TextLetterV1 {
  /** The letter's index in the first text (grapheme clusters, from 0), or null for a letter that appears. */
  from: number | null;
  /** Its partner's index in the second text, or null for a letter that vanishes. */
  to: number | null;
  /** How many of the document's contours, following those of the letter pairs before it, belong to this pair (0 for two spaces). */
  contours: number;
}

/** The current document type. */
export type BlendDocument = BlendDocumentV1;

/**
 * A sequence of blends, keyframe shapes K₀ → K₁ → … → Kₙ (→ K₀ when `loop`): what
 * `blendSequence` produces. Step i is an ordinary blend document from Kᵢ to Kᵢ₊₁ (the last step
 * of a loop from Kₙ to K₀), so step i ends where step i + 1 starts: the same shape, painted the
 * same, though its contours may be listed and parametrised differently. The player of
 * sequences (shapeblend/player/sequence) and the exporters play the steps one after the other.
 */
export interface BlendSequenceV1 {
  format: 'shapeblend-sequence';
  version: 1;
  /** Whether the last step returns to the first keyframe (the sequence is a cycle). */
  loop: boolean;
  /** At least one step; every step painted alike (fill or stroke). */
  steps: BlendDocumentV1[];
}
