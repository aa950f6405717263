// Anchors as the pairing sees them: which contour pairs they force, and the parameters they
// pin on each contour.

import { locatePoint } from '../prepare/locate-point.js';
import type { PreparedContour } from '../prepare/prepare-contour.js';
import { BlendInputError } from '../shape/blend-input-error.js';

/** A point of the first shape that must correspond to a point of the second. */
export interface AnchorPoints {
  readonly from: readonly [number, number];
  readonly to: readonly [number, number];
}

/** An anchored pair: contour `b` of the second shape, and the anchors' parameters on both. */
export interface ForcedPair {
  readonly b: number;
  readonly anchors: Array<{ a: number; b: number }>;
}

/**
 * Finds each anchor's contour and parameter on both shapes (nearest point) and groups them by
 * contour pair, keyed by the first shape's contour index.
 * @throws RangeError if an anchor joins contours that cannot pair (outline with hole, open with
 *   closed) or one contour with two different partners
 */
export function locateAnchors(
  A: readonly PreparedContour[], B: readonly PreparedContour[], anchors: readonly AnchorPoints[],
): Map<number, ForcedPair> {
  const out = new Map<number, ForcedPair>();
  const partnerOfB = new Map<number, number>();
  anchors.forEach((an, k) => {
    const la = locatePoint(A, an.from[0], an.from[1]);
    const lb = locatePoint(B, an.to[0], an.to[1]);
    const ca = A[la.contour];
    const cb = B[lb.contour];
    if (ca.depth !== cb.depth || ca.closed !== cb.closed) {
      const kind = (c: PreparedContour) => `${c.closed ? 'closed' : 'open'} ${c.depth % 2 ? 'hole' : 'outline'} (depth ${c.depth})`;
      throw new BlendInputError('bad-option', `options.anchors[${k}]`, `joins contour ${la.contour} of "from", a ${kind(ca)}, to contour ${lb.contour} of "to", a ${kind(cb)}: they cannot correspond`);
    }
    const prev = out.get(la.contour);
    if ((prev && prev.b !== lb.contour) || (partnerOfB.has(lb.contour) && partnerOfB.get(lb.contour) !== la.contour)) {
      throw new BlendInputError('bad-option', `options.anchors[${k}]`, `pairs contour ${la.contour} of "from" with contour ${lb.contour} of "to", but another anchor pairs one of them differently`);
    }
    partnerOfB.set(lb.contour, la.contour);
    const f = prev ?? { b: lb.contour, anchors: [] };
    f.anchors.push({ a: seamParameter(ca, la.u), b: seamParameter(cb, lb.u) });
    out.set(la.contour, f);
  });
  return out;
}

/** On a closed contour the domain's end is its start. */
function seamParameter(c: PreparedContour, u: number): number {
  return c.closed && u === c.table.u[c.table.u.length - 1] ? c.table.u[0] : u;
}

/** The anchor parameters of each anchored contour, per side: the knots preparation must add. */
export function anchorKnots(forced: ReadonlyMap<number, ForcedPair>): { a: Map<number, number[]>; b: Map<number, number[]> } {
  const a = new Map<number, number[]>();
  const b = new Map<number, number[]>();
  for (const [ia, f] of forced) {
    a.set(ia, f.anchors.map((x) => x.a));
    b.set(f.b, f.anchors.map((x) => x.b));
  }
  return { a, b };
}
