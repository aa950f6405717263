// The quality guard: the least-work blend is the paper's answer, but when its frames cross or
// collapse while both ends are clean, a few principled alternatives are tried.

import { analyzeBlend } from '../analyze/analyze-blend.js';
import type { BlendDocumentV1, QualityV1 } from '../format/types.js';
import type { ResolvedBlendOptions } from './blend-options.js';
import type { BlendPlan } from './plan-blend.js';

/** A document together with the plan it was encoded from. */
export interface PlannedBlend {
  readonly plan: BlendPlan;
  readonly doc: BlendDocumentV1;
}

/** Least area ratio a frame may fall to before the blend counts as collapsing. */
const MIN_AREA_RATIO = 0.25;

/**
 * The alternatives, in the order tried: from the least change to the paper's model to the most.
 * 1. Soft knots at half the spacing: same model, a finer search (paper §5).
 * 2. Stronger travel (c_t = 2): correspondences that move points less.
 * 3. Gentler kinks (c_k = 1): corners may move more freely (the paper's c_k range, §7).
 * 4. Stiffer stretching (c_s = 4): closer to proportional arc length (within 0.01 ≤ c_s ≤ 16, §7).
 * 5. The intrinsic vertex path (SG93): the same correspondence, other in-betweens — the
 *    paper's remedy for linear paths that fold (§1, §6). Last, because a document that uses it
 *    needs `shapeblend/player/intrinsic` in the player.
 */
const ALTERNATIVES: Array<{ change: string; apply: (o: ResolvedBlendOptions) => ResolvedBlendOptions }> = [
  { change: 'soft knots at half the spacing', apply: (o) => ({ ...o, softKnots: o.softKnots / 2 }) },
  { change: 'travel c_t = 2', apply: (o) => ({ ...o, work: { ...o.work, travel: 2 } }) },
  { change: 'kink c_k = 1', apply: (o) => ({ ...o, work: { ...o.work, kink: 1 } }) },
  { change: 'stretch c_s = 4', apply: (o) => ({ ...o, work: { ...o.work, stretch: 4 } }) },
  { change: 'intrinsic vertex path', apply: (o) => ({ ...o, path: 'intrinsic' }) },
];

/** The guard's verdict on one document (19 sampled frames). */
function check(doc: BlendDocumentV1) {
  const q = analyzeBlend(doc);
  const minAreaRatio = Number.isFinite(q.minAreaRatio) ? Number(q.minAreaRatio.toPrecision(4)) : null;
  const good = q.clean && q.holesKeepWinding && !(minAreaRatio !== null && minAreaRatio < MIN_AREA_RATIO);
  return { q, good, minAreaRatio };
}

/**
 * Checks the document of `first` and, if its ends are clean but a frame crosses, a hole flips or
 * the area falls below 1/4 of the ends', re-blends with each alternative in turn and returns the
 * first that passes, else `first`. The returned document carries `quality`: the final check and
 * the alternatives tried. Documents whose ends already cross are returned unchanged, without
 * `quality` (nothing can be promised about their frames).
 *
 * Cost: one analysis (about 7 ms for a glyph) per blend; the alternatives only when needed.
 *
 * @param reblend plans and encodes the same shapes with other options
 */
export function guardBlend(first: PlannedBlend, reblend: (o: ResolvedBlendOptions) => PlannedBlend): PlannedBlend {
  const firstCheck = check(first.doc);
  if (!firstCheck.q.endsClean) return first;
  const tried: QualityV1['tried'] = [];
  let chosen: { blend: PlannedBlend; check: ReturnType<typeof check>; change: string } | null = null;
  if (!firstCheck.good) {
    for (const alt of ALTERNATIVES) {
      const b = reblend(alt.apply(first.plan.options));
      const c = check(b.doc);
      tried.push({ change: alt.change, clean: c.q.clean, minAreaRatio: c.minAreaRatio });
      if (c.good) {
        chosen = { blend: b, check: c, change: alt.change };
        break;
      }
    }
  }
  const final = chosen ?? { blend: first, check: firstCheck, change: null };
  return {
    plan: final.blend.plan,
    doc: {
      ...final.blend.doc,
      quality: {
        clean: final.check.q.clean,
        minAreaRatio: final.check.minAreaRatio,
        holesKeepWinding: final.check.q.holesKeepWinding,
        tried,
        chosen: final.change,
      },
    },
  };
}
