// Two texts blended letter by letter into one document (docs/design.md §11.7): each pair of
// letters solved by blend() exactly as two single glyphs are (the letter's own least-work search
// and quality guard), at the pen origin, then moved to where each text sets it. A letter without
// a partner shrinks to (or grows from) its own centre. The document records the pairing.

import { blend, vanishInPlace } from '../blend/blend.js';
import type { BlendOptions } from '../blend/blend-options.js';
import { encodeOptions } from '../blend/encode-blend.js';
import { resolveBlendOptions } from '../blend/blend-options.js';
import { refuseOversized } from '../blend/blend.js';
import { GENERATOR } from '../format/generator.js';
import { controlBounds } from '../shape/control-bounds.js';
import { addWork, roundWork, zeroWork } from '../work/work-breakdown.js';
import { roundNumber } from '../format/round-number.js';
import type { BlendDocumentV1, BlendSequenceV1, ContourPairV1, QualityV1, SplineV1, TextLetterV1, WorkV1 } from '../format/types.js';
import { FORMAT_NAME, FORMAT_VERSION, SEQUENCE_FORMAT_NAME, SEQUENCE_FORMAT_VERSION } from '../format/version.js';
import type { Shape } from '../shape/types.js';
import { lettersQuality } from './letters-quality.js';
import { pairLetters, type LetterPairing } from './pair-letters.js';
import type { TextShape } from './shape-from-text.js';
import { TextError } from './text-error.js';

/** Options of a text blend: blend()'s, and how the letters pair and the texts align. */
export interface TextBlendOptions extends BlendOptions {
  /**
   * Which letters blend with which: 'position' (default), the i-th with the i-th; 'lcs', a
   * longest common subsequence of equal letters stays paired (so "Sign in" → "Signed" keeps
   * S, i, g, n) and the letters between are paired by position.
   */
  readonly pairing?: LetterPairing;
  /** How the two texts line up on their shared baseline: both start (default), centre or end at the same x. */
  readonly align?: 'start' | 'center' | 'end';
}

/** One solved letter pair, at the pen origin: plain data (a worker can send it). */
export interface SolvedLetter {
  readonly contours: readonly ContourPairV1[];
  readonly decimals: number;
  readonly quality: QualityV1 | undefined;
  readonly work: WorkV1;
  readonly fillRule: 'nonzero' | 'evenodd';
  /** The letter blend ran its guard on clean ends (a document with `quality`). */
  readonly judged: boolean;
}

/** Solved letter pairs by their letters' keys (one call, or one sequence). */
type SolvedCache = Map<string, SolvedLetter>;

/**
 * Blends two laid-out texts (`shapeFromText`) letter by letter into one document that the
 * player draws. Letter pairs follow `options.pairing`; each is solved as `blend()` solves two
 * glyphs (the same correspondence, the same guard), once per distinct pair of glyphs in the
 * call, then moved to its place: at t = 0 the document is the first text as laid out, at t = 1
 * the second, both on one baseline, aligned by `options.align` within the wider text. A
 * letter without a partner (the longer text's surplus) shrinks to its centre or grows from it;
 * spaces take up room and draw nothing. The document's `text` records the pairing, and its
 * `quality` the letters' checks put together (see lettersQuality).
 *
 * @throws TextError `bad-option` (a stroke paint, anchors, unknown pairing or alignment, an
 *   argument that is not a laid-out text); BlendInputError, RangeError as blend() throws them
 */
export function blendText(from: TextShape, to: TextShape, options: TextBlendOptions = {}): BlendDocumentV1 {
  return blendTextWith(from, to, options, new Map());
}

/**
 * blendText with letter pairs already solved (by `solveLetter`, e.g. in workers), keyed by their
 * jobs' keys (`letterJobs`); a pair missing from `solved` is solved here. The same document.
 */
export function blendTextSolved(from: TextShape, to: TextShape, options: TextBlendOptions, solved: ReadonlyMap<string, SolvedLetter>): BlendDocumentV1 {
  return blendTextWith(from, to, options, new Map(solved));
}

/**
 * A sequence through several texts (`blendSequence` for words): step i blends text i into
 * text i + 1 with blendText (the last back to the first when `loop`), letter pairs solved once
 * for the whole sequence.
 * @throws TextError `bad-option` for fewer than two texts; as blendText
 */
export function blendTextSequence(texts: readonly TextShape[], options: TextBlendOptions & { readonly loop?: boolean } = {}): BlendSequenceV1 {
  if (!Array.isArray(texts) || texts.length < 2) throw new TextError('bad-option', `a text sequence needs at least two texts, got ${Array.isArray(texts) ? texts.length : typeof texts}`);
  const { loop = false, ...rest } = options;
  if (typeof loop !== 'boolean') throw new TextError('bad-option', `option "loop": expected true or false, got ${String(loop)}`);
  const cache: SolvedCache = new Map();
  const n = texts.length;
  const steps = Array.from({ length: loop ? n : n - 1 }, (_, i) => blendTextWith(texts[i], texts[(i + 1) % n], rest, cache));
  return { format: SEQUENCE_FORMAT_NAME, version: SEQUENCE_FORMAT_VERSION, loop, steps };
}

function blendTextWith(from: TextShape, to: TextShape, options: TextBlendOptions, cache: SolvedCache): BlendDocumentV1 {
  checkText(from, 'from');
  checkText(to, 'to');
  const pairing = checkedPairing(options);
  checkOptions(options);
  const { pairing: _, align = 'start', ...blendOptions } = options;
  const opts = resolveBlendOptions(blendOptions);

  const pairs = pairLetters(from.letters.map((l) => l.text), to.letters.map((l) => l.text), pairing);
  const width = Math.max(from.width, to.width);
  const shift = (t: TextShape) => (align === 'start' ? 0 : align === 'center' ? (width - t.width) / 2 : width - t.width);
  const [shiftA, shiftB] = [shift(from), shift(to)];

  const solved = pairs.map((p) => {
    const a = p.from === null ? null : from.letters[p.from];
    const b = p.to === null ? null : to.letters[p.to];
    return solve(a, b, blendOptions, cache);
  });
  const decimals = Math.max(opts.precision ?? 0, ...solved.map((s) => s?.decimals ?? 0));

  const contours: ContourPairV1[] = [];
  const letters: TextLetterV1[] = [];
  const groups: ContourPairV1[][] = [];
  const total = zeroWork();
  pairs.forEach((p, k) => {
    const s = solved[k];
    // A letter without a partner stays where its own text sets it: both ends move by its place.
    const xA = p.from === null ? null : roundNumber(shiftA + from.letters[p.from].x, decimals);
    const xB = p.to === null ? null : roundNumber(shiftB + to.letters[p.to].x, decimals);
    const dxA = xA ?? xB!, dxB = xB ?? xA!;
    const moved = s ? s.contours.map((c) => movedPair(c, dxA, dxB, decimals, offsets(from, to, p))) : [];
    letters.push({ from: p.from, to: p.to, contours: moved.length });
    groups.push(moved);
    contours.push(...moved);
    if (s) addWork(total, s.work);
  });
  const fillRules = new Set(solved.filter((s) => s && s.contours.length > 0).map((s) => s!.fillRule));
  const fillRule = fillRules.size === 1 ? [...fillRules][0] : 'nonzero';
  const doc: BlendDocumentV1 = {
    format: FORMAT_NAME,
    version: FORMAT_VERSION,
    generator: GENERATOR,
    options: encodeOptions(opts, decimals),
    fillRule,
    work: roundWork(total),
    contours,
    viewBox: opts.viewBox ? [...opts.viewBox] : [0, 0, roundNumber(width, decimals), roundNumber(Math.max(from.size, to.size), decimals)],
    text: { from: from.text, to: to.text, pairing, ...(align !== 'start' ? { align } : {}), letters },
  };
  refuseOversized(doc);
  if (opts.guard) {
    const quality = lettersQuality(doc, groups, pairs.map((p, k) => ({ pair: p, solved: solved[k], name: letterName(from, to, p) })));
    if (quality) doc.quality = quality;
  }
  return doc;
}

/** How the quality record names a letter pair: `letter 3 "a" → "á"`. */
function letterName(from: TextShape, to: TextShape, p: { from: number | null; to: number | null }): string {
  const a = p.from === null ? '∅' : JSON.stringify(from.letters[p.from].text);
  const b = p.to === null ? '∅' : JSON.stringify(to.letters[p.to].text);
  return `letter ${(p.from ?? p.to)! + 1} ${a} → ${b}`;
}

/** How many contours of each text come before the pair's letters: what its contours' sources are moved by (an ink piece's index numbers the pieces of its letter's ink and is kept). */
function offsets(from: TextShape, to: TextShape, p: { from: number | null; to: number | null }): [number, number] {
  const before = (t: TextShape, i: number | null) => (i === null ? 0 : t.letters.slice(0, i).reduce((n, l) => n + (l.shape?.contours.length ?? 0), 0));
  return [before(from, p.from), before(to, p.to)];
}

/** A distinct letter pair of a text blend, to solve (`solveLetter`): plain data (a worker can take it). */
export interface LetterJob {
  /** The pair's identity: its letters' keys. Equal keys, equal solutions. */
  readonly key: string;
  readonly from: Shape | null;
  readonly to: Shape | null;
}

/** The key of a letter pair, or null when neither letter draws anything (two spaces). */
function jobOf(a: { shape: Shape | null; key: string } | null, b: { shape: Shape | null; key: string } | null): LetterJob | null {
  const sa = a?.shape ? a : null, sb = b?.shape ? b : null;
  if (!sa && !sb) return null;
  return { key: `${sa?.key ?? ''}→${sb?.key ?? ''}`, from: sa?.shape ?? null, to: sb?.shape ?? null };
}

/**
 * The distinct letter pairs a text blend solves, in the order it meets them (each once): what
 * a pool of workers can solve in parallel before `blendText` puts the document together.
 * @throws TextError as blendText
 */
export function letterJobs(from: TextShape, to: TextShape, options: TextBlendOptions = {}): LetterJob[] {
  checkText(from, 'from');
  checkText(to, 'to');
  checkOptions(options);
  const pairs = pairLetters(from.letters.map((l) => l.text), to.letters.map((l) => l.text), checkedPairing(options));
  const seen = new Map<string, LetterJob>();
  for (const p of pairs) {
    const job = jobOf(p.from === null ? null : from.letters[p.from], p.to === null ? null : to.letters[p.to]);
    if (job && !seen.has(job.key)) seen.set(job.key, job);
  }
  return [...seen.values()];
}

/**
 * One letter pair solved at the pen origin: blend() of the two letters (the caller's options,
 * its guard), or one letter vanishing or appearing in place (vanishInPlace, to its centre).
 * @param options the text blend's options (pairing and align are ignored)
 */
export function solveLetter(job: LetterJob, options: TextBlendOptions = {}): SolvedLetter {
  const { pairing: _p, align: _a, ...rest } = options;
  // Every letter is a fill: one document paints all its letters alike (no centre lines).
  const blendOptions: BlendOptions = { ...rest, viewBox: undefined, centreLines: false };
  if (job.from && job.to) {
    const doc = blend(job.from, job.to, blendOptions);
    return { contours: doc.contours, decimals: doc.options.precision, quality: doc.quality, work: doc.work, fillRule: doc.fillRule, judged: doc.quality !== undefined || !doc.options.guard };
  }
  const one = (job.from ?? job.to)!;
  const v = vanishInPlace(one, job.from ? 'from' : 'to', centreOf(one), blendOptions);
  const work = zeroWork();
  for (const c of v.contours) addWork(work, c.work);
  return { contours: v.contours, decimals: v.decimals, quality: undefined, work, fillRule: 'nonzero', judged: true };
}

/** A letter pair's solution: from `cache`, else solved now and kept there. */
function solve(a: { shape: Shape | null; key: string } | null, b: { shape: Shape | null; key: string } | null, options: TextBlendOptions, cache: SolvedCache): SolvedLetter | null {
  const job = jobOf(a, b);
  if (!job) return null;
  const known = cache.get(job.key);
  if (known) return known;
  const s = solveLetter(job, options);
  cache.set(job.key, s);
  return s;
}

/** The centre of a shape's control-point box. */
function centreOf(shape: Shape): [number, number] {
  const b = controlBounds(shape.contours.flatMap((c) => c.points));
  return [(b.minX + b.maxX) / 2, (b.minY + b.maxY) / 2];
}

/**
 * A letter pair's contour moved along the baseline so that at every document time t the whole
 * letter sits at (1 − t)·dxA + t·dxB: a contour that moves in [0, 1] gets dxA at its `from` end
 * and dxB at its `to` end; one with its own time window [t₀, t₁] (a part that vanishes or
 * appears) gets the letter's place at t₀ and at t₁, so that inside the window it keeps up with
 * the rest of its letter (its own time u = (t − t₀)/(t₁ − t₀) is linear in t). Sources are
 * counted in the whole texts.
 */
function movedPair(c: ContourPairV1, dxA: number, dxB: number, decimals: number, [offA, offB]: [number, number]): ContourPairV1 {
  const source = c.ink ? c.source : { from: c.source.from === null ? null : c.source.from + offA, to: c.source.to === null ? null : c.source.to + offB };
  const [t0, t1] = c.time ?? [0, 1];
  const at = (t: number) => (t <= 0 ? dxA : t >= 1 ? dxB : roundNumber((1 - t) * dxA + t * dxB, decimals));
  return { ...c, from: movedSpline(c.from, at(t0), decimals), to: movedSpline(c.to, at(t1), decimals), source };
}

function movedSpline(s: SplineV1, dx: number, decimals: number): SplineV1 {
  if (dx === 0) return s;
  const points = s.points.slice();
  for (let i = 0; i < points.length; i += 2) points[i] = roundNumber(points[i] + dx, decimals);
  return { knots: s.knots, points };
}

/** The options a text blend refuses (what blend() refuses it says itself). */
function checkOptions(options: TextBlendOptions): void {
  const align = options.align ?? 'start';
  if (align !== 'start' && align !== 'center' && align !== 'end') throw new TextError('bad-option', `option "align": expected "start", "center" or "end", got ${String(align)}`);
  if (options.paint === 'stroke') throw new TextError('bad-option', 'option "paint": text is filled; "stroke" blends centre lines');
  if (options.anchors !== undefined && options.anchors.length > 0) throw new TextError('bad-option', 'option "anchors": anchors pin points of one shape pair; blend two letters with blend() to anchor them');
}

function checkedPairing(options: TextBlendOptions): LetterPairing {
  if (options === null || typeof options !== 'object') throw new TextError('bad-option', 'options: expected an object');
  const pairing = options.pairing ?? 'position';
  if (pairing !== 'position' && pairing !== 'lcs') throw new TextError('bad-option', `option "pairing": expected "position" or "lcs", got ${String(pairing)}`);
  return pairing;
}

function checkText(t: unknown, which: 'from' | 'to'): asserts t is TextShape {
  const x = t as TextShape | null;
  if (x === null || typeof x !== 'object' || !Array.isArray(x.letters) || typeof x.width !== 'number' || typeof x.text !== 'string') {
    throw new TextError('bad-option', `${which}: expected a laid-out text (what shapeFromText returns)`);
  }
}
