// The quality record of a text blend (docs/design.md §11.7), put together from its letters'
// own checks instead of judging the whole text again: each letter pair was checked by its own
// blend's guard (19 frames, ink rules), and a letter moved along the baseline is the same
// letter, moved; what the letters' checks cannot see is two letters meeting. That is bounded
// without drawing (lettersMayMeet), and only letters that may meet are analysed together.

import { analyzeBlend } from '../analyze/analyze-blend.js';
import { DEFAULT_ANALYSIS_TOLERANCE, resolveTimes } from '../analyze/analyze-options.js';
import { documentExtent } from '../analyze/document-extent.js';
import type { FrameAnalysis } from '../analyze/types.js';
import type { BlendDocumentV1, ContourPairV1, QualityV1 } from '../format/types.js';
import { frameContours } from '../frame/frame-contours.js';
import { signedArea } from '../shape/signed-area.js';
import { contactTimes } from './letter-contact.js';
import type { LetterPair } from './pair-letters.js';

/** The guard's 19 frames, t = 0.05 … 0.95. */
const TIMES = resolveTimes({});

/** What a letter pair's check says, as the text blend keeps it. */
export interface LetterCheck {
  readonly pair: LetterPair;
  /** The solved pair: its contours at the pen origin and its blend's quality (null: two spaces). */
  readonly solved: { readonly contours: readonly ContourPairV1[]; readonly quality: QualityV1 | undefined; readonly judged: boolean } | null;
  /** How the record names it, e.g. `letter 3 "a" → "á"`. */
  readonly name: string;
}

/** Filled area of a letter's contours at the ends and the 19 frames (translation does not change it), per solved pair. */
const areas = new WeakMap<readonly ContourPairV1[], number[]>();

/**
 * The text document's quality:
 * - clean: every letter pair's blend is clean, and no two letters meet in a frame (letters
 *   that may meet, by lettersMayMeet, are analysed together under the document's fill rule);
 * - minAreaRatio: of the whole text, Σ areas over its letters at each of the 19 frames;
 * - holesKeepWinding: every letter's;
 * - tried, skipped: every letter's, each prefixed with its letter; chosen: the letters'
 *   choices so prefixed and joined with "; ", or null when every letter kept its least-work blend;
 * - ink: the least shared ink kept and the largest weight drift over the letters that have them.
 * Undefined when a letter pair was not checked (its ends cross: the guard does not judge it) or
 * two letters already meet at an end.
 */
export function lettersQuality(doc: BlendDocumentV1, groups: readonly (readonly ContourPairV1[])[], checks: readonly LetterCheck[]): QualityV1 | undefined {
  if (checks.some((c) => c.solved && c.solved.contours.length > 0 && !c.solved.judged)) return undefined;
  const margin = DEFAULT_ANALYSIS_TOLERANCE * (documentExtent(doc) || 1);
  let clean = checks.every((c) => !c.solved?.quality || c.solved.quality.clean);
  for (let i = 0; i < groups.length; i++) {
    for (let j = i + 1; j < groups.length; j++) {
      const contact = contactTimes(groups[i], groups[j], margin);
      if (!contact.ends && contact.times.length === 0) continue;
      const meet = lettersMeet(doc, groups[i], groups[j], contact.times);
      if (meet === 'ends') return undefined;
      if (meet === 'frames') clean = false;
    }
  }
  // The text's area at each time: the letters' summed.
  const sum = new Array<number>(TIMES.length + 2).fill(0);
  for (const c of checks) {
    if (!c.solved || c.solved.contours.length === 0) continue;
    const a = letterAreas(c.solved.contours);
    for (let k = 0; k < sum.length; k++) sum[k] += a[k];
  }
  const reference = Math.min(Math.abs(sum[0]), Math.abs(sum[1]));
  let minAreaRatio: number | null = null;
  if (reference > 0) {
    minAreaRatio = Infinity;
    for (let k = 2; k < sum.length; k++) minAreaRatio = Math.min(minAreaRatio, Math.abs(sum[k]) / reference);
  }
  const quality: QualityV1 = {
    clean,
    minAreaRatio: minAreaRatio === null ? null : Number(minAreaRatio.toPrecision(6)),
    holesKeepWinding: checks.every((c) => !c.solved?.quality || c.solved.quality.holesKeepWinding),
    tried: [],
    chosen: null,
  };
  const chosen: string[] = [];
  const skipped: string[] = [];
  let sharedKept: number | null = null, weightDrift: number | null = null, ink = false;
  for (const c of checks) {
    const q = c.solved?.quality;
    if (!q) continue;
    for (const t of q.tried) quality.tried.push({ ...t, change: `${c.name}: ${t.change}` });
    if (q.chosen !== null) chosen.push(`${c.name}: ${q.chosen}`);
    for (const s of q.skipped ?? []) skipped.push(`${c.name}: ${s}`);
    if (q.ink) {
      ink = true;
      if (q.ink.sharedKept !== null) sharedKept = Math.min(sharedKept ?? Infinity, q.ink.sharedKept);
      if (q.ink.weightDrift !== null) weightDrift = Math.max(weightDrift ?? -Infinity, q.ink.weightDrift);
    }
  }
  if (chosen.length > 0) quality.chosen = listed(chosen);
  if (skipped.length > 0) quality.skipped = skipped;
  quality.fillRule = doc.fillRule;
  if (ink) quality.ink = { sharedKept, weightDrift };
  return quality;
}

/**
 * Whether two letters cross each other, by analysing them together (analyzeBlend, at the ends
 * and the given frames, under the document's fill rule): 'ends' when they cross at t = 0 or 1, 'frames'
 * when only between, else null. Only crossings of a contour of one letter with one of the other
 * count: each letter's own were judged by its blend. Ink pieces are judged as plain contours here
 * (a letter that moves carries its still common ink along, so it is still only relative to it).
 */
function lettersMeet(doc: BlendDocumentV1, a: readonly ContourPairV1[], b: readonly ContourPairV1[], times: readonly number[]): 'ends' | 'frames' | null {
  const plain = (c: ContourPairV1): ContourPairV1 => {
    if (!c.ink) return c;
    const { ink: _, ...rest } = c;
    return rest;
  };
  // Only the frames at which they may meet (contactTimes): at the others they provably do not.
  const analysis = analyzeBlend({ ...doc, contours: [...a, ...b].map(plain), quality: undefined, text: undefined }, { ink: false, times: [...times] });
  const n = a.length;
  const across = (f: FrameAnalysis) => f.crossings.some((c) => c.contours[0] < n && c.contours[1] >= n);
  if (across(analysis.ends.from) || across(analysis.ends.to)) return 'ends';
  return analysis.frames.some(across) ? 'frames' : null;
}

/**
 * Entries joined with "; ", cut to at most MAX_CHOSEN characters (a document's strings are at
 * most 1,000: decode.ts) with the number left out said at the end.
 */
function listed(entries: readonly string[]): string {
  let out = '';
  for (let i = 0; i < entries.length; i++) {
    const next = out === '' ? entries[i] : `${out}; ${entries[i]}`;
    const rest = entries.length - i - 1;
    if (next.length + (rest > 0 ? 40 : 0) > MAX_CHOSEN) return `${out}; and ${entries.length - i} more letters`;
    out = next;
  }
  return out;
}

/** The longest `quality.chosen` of a text document. */
const MAX_CHOSEN = 900;

/** [area at t = 0, at t = 1, at each of the 19 frames] of a letter's contours. */
function letterAreas(contours: readonly ContourPairV1[]): number[] {
  const known = areas.get(contours);
  if (known) return known;
  const one = { contours: [...contours] } as BlendDocumentV1;
  const at = (t: number) => frameContours(one, t).reduce((s, c) => s + (c.closed ? signedArea(c) : 0), 0);
  const out = [at(0), at(1), ...TIMES.map(at)];
  areas.set(contours, out);
  return out;
}
