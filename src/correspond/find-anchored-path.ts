// The least-work correspondence constrained to pass through user anchors (the paper's remedy,
// §4, when no set of coefficients gives the blend a user wants).

import type { SpanTable } from '../bspline/span-table.js';
import type { WorkParams } from '../work/work-params.js';
import { addTerms, sumTerms, zeroWork } from '../work/work-breakdown.js';
import { findLeastWorkPath, type LeastWorkPath, type SearchOptions } from './find-least-work-path.js';
import type { Move } from './moves.js';
import { BlendInputError } from '../shape/blend-input-error.js';

/**
 * Least-work path through the lattice of two curves that passes through every anchor node
 * (i, j) = (knot i of a, knot j of b).
 *
 * Open curves: the path runs (0,0) → anchors → (R,C). Closed curves: the tables must already be
 * cut so that the first anchor is the seam of both (anchor (0,0)); the path then runs from the
 * seam through the other anchors back to it. Moves cannot cross an anchor, so the problem splits
 * into independent open problems between consecutive anchors, each solved exactly; a kink at an
 * anchor is charged once, by the segment that arrives there.
 *
 * @param anchors nodes in increasing order in both coordinates
 * @throws RangeError if the anchors are not in the same order along both curves
 */
export function findAnchoredPath(
  a: SpanTable, b: SpanTable, params: WorkParams, scale: number, anchors: ReadonlyArray<readonly [number, number]>,
  options: Omit<SearchOptions, 'starts' | 'startOrder'> = {},
): LeastWorkPath {
  const R = a.spanLength.length;
  const C = b.spanLength.length;
  const stops: Array<readonly [number, number]> = [[0, 0], ...anchors.filter(([i, j]) => !(i === 0 && j === 0)), [R, C]];
  for (let k = 1; k < stops.length; k++) {
    const [i0, j0] = stops[k - 1];
    const [i1, j1] = stops[k];
    if (i1 < i0 || j1 < j0 || (i1 === i0 && j1 === j0)) {
      throw new BlendInputError('bad-option', 'options.anchors', 'anchors must follow each other in the same order along both contours');
    }
  }
  const nodes: Array<readonly [number, number]> = [[0, 0]];
  const moves: Move[] = [];
  const work = zeroWork();
  let nodesRelaxed = 0;
  for (let k = 1; k < stops.length; k++) {
    const [i0, j0] = stops[k - 1];
    const [i1, j1] = stops[k];
    const first = k === 1;
    const last = k === stops.length - 1;
    const sa = sliceTable(a, i0, i1, !first);
    const sb = sliceTable(b, j0, j1, !first);
    const positions = options.positions && {
      a: Array.prototype.slice.call(options.positions.a, 2 * i0, 2 * i1 + 2) as number[],
      b: Array.prototype.slice.call(options.positions.b, 2 * j0, 2 * j1 + 2) as number[],
    };
    const seg = findLeastWorkPath(sa, sb, params, scale, { ...options, positions, exemptEnd: last && a.closed });
    for (let e = 0; e < seg.moves.length; e++) {
      moves.push(seg.moves[e]);
      nodes.push([seg.nodes[e + 1][0] + i0, seg.nodes[e + 1][1] + j0]);
    }
    addTerms(work, seg.work);
    nodesRelaxed += seg.stats.nodes;
  }
  return { start: 0, nodes, moves, work: sumTerms(work), stats: { starts: 1, tried: 1, pruned: 0, nodes: nodesRelaxed, maxRun: options.maxRun ?? 3 } };
}

/**
 * Knots i0…i1 of a table as an open table of its own. With `dropStartKink` the kink at its first
 * knot is 0: the segment before, which arrived there, has charged it.
 */
function sliceTable(t: SpanTable, i0: number, i1: number, dropStartKink: boolean): SpanTable {
  const kink = t.kink.slice(i0, i1 + 1);
  if (dropStartKink) kink[0] = 0;
  return {
    closed: false,
    u: t.u.slice(i0, i1 + 1),
    mult: t.mult.slice(i0, i1 + 1),
    spanLength: t.spanLength.slice(i0, i1),
    turning: t.turning.slice(i0, i1),
    kink,
    cumLength: t.cumLength.slice(i0, i1 + 1),
    cumTurning: t.cumTurning.slice(i0, i1 + 1),
    samples: t.samples,
  };
}
