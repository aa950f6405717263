// The ink both ends paint, kept still: where one shape is nearly the other plus or minus a part
// (wifi-off → wifi, bell → bell with a badge, mute → volume), a designer leaves what both draw
// where it is and animates only what differs. Here that common ink, A ∩ B under the nonzero
// rule, becomes contours of its own that do not move (from = to), drawn with the blend: under
// the nonzero fill outlines of one orientation paint their union, so every frame paints the
// common ink, whatever the moving parts do over it, and the ends paint exactly A and B
// (A ∩ B lies inside each). docs/design.md §6.8.
// Reference: paper.js 0.12.20, PathItem#intersect (boolean operations on cubic paths).

import paper from 'paper/dist/paper-core.js'; // CJS/UMD: default import only (docs/design.md §10.6)
import { correspondPair } from '../correspond/correspond-pair.js';
import type { ContourPairing } from '../pair/pair-contours.js';
import { sharedLineRuns } from '../pair/shared-boundary.js';
import { lineToCubic } from '../svg/line-to-cubic.js';
import { prepareContour, type PreparedContour } from '../prepare/prepare-contour.js';
import { buildShape } from '../shape/build-shape.js';
import { paintedDepths } from '../shape/painted-depths.js';
import type { Shape } from '../shape/types.js';
import { parsePath } from '../svg/parse-path.js';
import { contoursToPathData } from '../svg/serialize.js';
import { encodeBlend } from './encode-blend.js';
import { withPairs, type BlendPlan } from './plan-blend.js';

/** A contour of the common ink smaller than this share of the ends' smaller ink is dropped (boolean noise). */
const SLIVER = 1e-4;

let scope: paper.PaperScope | null = null;

/** A paper.js scope of our own, created once: items are never inserted into a project. */
function paperScope(): paper.PaperScope {
  if (scope === null) {
    scope = new paper.PaperScope();
    scope.setup(new scope.Size(1, 1));
    scope.settings.insertItems = false;
  }
  return scope;
}

/**
 * The common ink of two filled shapes, A ∩ B, as a shape of its own (its outlines and holes,
 * nested among themselves): null when either shape is not filled under the nonzero rule with
 * closed contours only (under even-odd, parts that overlap cut holes, so ink cannot be laid
 * over ink), or the two share no ink.
 *
 * paper.js intersects the two paths (curves split where they cross, no flattening); its path
 * data, written at 10 decimals (the canonical frame's shapes are about 1000 units wide), is
 * read back by our own parser.
 */
export function sharedInkShape(A: Shape, B: Shape): Shape | null {
  if (A.fillRule !== 'nonzero' || B.fillRule !== 'nonzero') return null;
  if (!A.contours.every((c) => c.closed) || !B.contours.every((c) => c.closed)) return null;
  const ps = paperScope();
  const item = (s: Shape) => {
    const p = (ps as unknown as { PathItem: { create(d: string): paper.PathItem } }).PathItem.create(contoursToPathData(s.contours));
    (p as unknown as { fillRule: string }).fillRule = 'nonzero';
    return p as unknown as PaperBoolean;
  };
  const common = item(A).intersect(item(B), { insert: false });
  const d = common.getPathData(null, 10);
  if (d.trim() === '') return null;
  const inkOf = (s: Shape) => Math.abs(s.contours.reduce((sum, c) => sum + c.area, 0));
  const floor = SLIVER * Math.min(inkOf(A), inkOf(B));
  const shape = paintedDepths(buildShape(parsePath(d, { closeSubpaths: true }), 'nonzero'));
  // Slivers where the two outlines nearly coincide (and the curves of boolean noise) paint nothing visible.
  const kept = shape.contours.filter((c) => Math.abs(c.area) > floor);
  if (kept.length === 0) return null;
  return kept.length === shape.contours.length ? shape : paintedDepths(buildShape(kept, 'nonzero'));
}

/**
 * The common ink of two stroked shapes (centre lines, at depth 0) as still lines of their own:
 * the runs of centre line both shapes draw (sharedLineRuns), each an open contour of straight
 * segments through samples every 0.5 % of the extent (knot removal, §5.6, thins them out when
 * the document is encoded). Null when nothing is shared.
 */
export function sharedLineShape(A: readonly PreparedContour[], B: readonly PreparedContour[], extent: number): Shape | null {
  const runs = sharedLineRuns(A, B, extent);
  if (runs.length === 0) return null;
  const contours = runs.map((pts) => {
    const points: number[] = [pts[0][0], pts[0][1]];
    for (let k = 1; k < pts.length; k++) lineToCubic(points, pts[k - 1][0], pts[k - 1][1], pts[k][0], pts[k][1]);
    return { closed: false, points, area: 0, depth: 0, parent: -1 };
  });
  return { contours, fillRule: 'nonzero' };
}

/** The part of paper.js's PathItem the intersection uses. */
interface PaperBoolean {
  intersect(other: PaperBoolean, options: { insert: boolean }): PaperBoolean;
  getPathData(matrix: null, precision: number): string;
}

/**
 * The plan with the common ink laid under it: every contour of `common` paired with itself
 * (a still contour, marked `shared` in the document, its `source` its index in `common`), after
 * the plan's own pairs. An encoding and one search per contour of the common ink (a contour against itself:
 * zero work, found at the first start).
 */
export function withSharedInk(plan: BlendPlan, common: Shape): { plan: BlendPlan; doc: ReturnType<typeof encodeBlend> } {
  const still: ContourPairing[] = common.contours.map((c, k) => {
    const a: PreparedContour = prepareContour(c, k, 0);
    const b: PreparedContour = prepareContour(c, k, 0);
    const corr = correspondPair(a, b, plan.settings);
    return { a, b, corr, work: corr.work, shared: true };
  });
  const next = withPairs(plan, [...plan.pairs, ...still]);
  return { plan: next, doc: encodeBlend(next) };
}
