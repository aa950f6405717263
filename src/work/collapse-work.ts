// The work of shrinking a contour to a point, or growing it from one: what a contour without a
// partner costs the pairing.

import type { SpanTable } from '../bspline/span-table.js';
import { sumTerms, zeroWork, type WorkBreakdown } from './work-breakdown.js';
import type { WorkParams } from './work-params.js';
import { bendWork, kinkWork, stretchWork } from './work-terms.js';

/**
 * Work to shrink a contour to a point (or grow it from one): every span collapses
 * (W_s(L, 0) + W_b(α, 0; L, 0)) and every corner straightens (W_k(θ, 0)); the seam of a closed
 * contour counts once. Travel is 0: the point is where the contour is.
 *
 * @param t the contour's span table
 * @param scale the blend's unit of length (lengths are divided by it)
 */
export function collapseWork(t: SpanTable, work: WorkParams, scale: number): WorkBreakdown {
  const out = zeroWork();
  for (let r = 0; r < t.spanLength.length; r++) {
    const l = t.spanLength[r] / scale;
    out.stretch += stretchWork(l, 0, work);
    out.bend += bendWork(l > 0 ? t.turning[r] : 0, 0, l, 0, work);
  }
  const knots = t.closed ? t.kink.length - 1 : t.kink.length;
  for (let k = 0; k < knots; k++) out.kink += kinkWork(t.kink[k], 0, work);
  return sumTerms(out);
}
