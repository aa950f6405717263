// Work split into its terms: the one record every part of the pipeline accumulates, totals and
// reports (the search's edges and paths, collapsing contours, whole blends, documents).

import type { WorkV1 } from '../format/types.js';

/** Work split into the paper's three terms and our travel term; `total` is their sum. */
export interface WorkBreakdown {
  stretch: number;
  bend: number;
  kink: number;
  travel: number;
  total: number;
}

/** A zero work breakdown, to accumulate into. */
export function zeroWork(): WorkBreakdown {
  return { stretch: 0, bend: 0, kink: 0, travel: 0, total: 0 };
}

/** Adds the four terms of `w` to `acc` (not the total: call `sumTerms` when done). */
export function addTerms(acc: WorkBreakdown, w: WorkBreakdown): void {
  acc.stretch += w.stretch;
  acc.bend += w.bend;
  acc.kink += w.kink;
  acc.travel += w.travel;
}

/** Sets `w.total` to the sum of its four terms; returns `w`. */
export function sumTerms(w: WorkBreakdown): WorkBreakdown {
  w.total = w.stretch + w.bend + w.kink + w.travel;
  return w;
}

/**
 * Adds every field of `w`, its total included, to `acc`: the work of a whole blend is the sum
 * of its pairs' totals (each already the sum of its terms).
 */
export function addWork(acc: WorkBreakdown, w: WorkBreakdown): void {
  addTerms(acc, w);
  acc.total += w.total;
}

/** Work figures with 6 significant digits, as documents report them (never computed with). */
export function roundWork(w: WorkBreakdown): WorkV1 {
  const r = (x: number) => (x === 0 ? 0 : Number(x.toPrecision(6)));
  return { stretch: r(w.stretch), bend: r(w.bend), kink: r(w.kink), travel: r(w.travel), total: r(w.total) };
}
