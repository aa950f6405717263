// The moves of the correspondence graph (Sederberg & Greenwood 1995, §5; SG92 §4; our
// generalisation in docs/design.md §4.2).

/**
 * A move from node (r, c) to (r + dr, c + dc) of the correspondence lattice:
 * (1,1) span ↔ span; (1,0) a span of the first curve collapses to a point of the second;
 * (0,1) the converse; (1,k) one span of the first curve is mapped onto k consecutive spans of
 * the second (by proportional arc length) and (k,1) the converse, so that whole spans need not
 * collapse to a point when the knot counts differ.
 */
export interface Move {
  readonly dr: number;
  readonly dc: number;
}

/**
 * The move set for a maximum run length K ≥ 1: the three unit moves, then (1,k), (k,1) for
 * k = 2…K. The order is the DP's fixed tie-break order (first wins on equal cost).
 */
export function moveSet(maxRun: number): Move[] {
  if (!Number.isInteger(maxRun) || maxRun < 1 || maxRun > 8) {
    throw new RangeError(`maxRun must be an integer from 1 to 8, got ${String(maxRun)}`);
  }
  const moves: Move[] = [
    { dr: 1, dc: 1 },
    { dr: 1, dc: 0 },
    { dr: 0, dc: 1 },
  ];
  for (let k = 2; k <= maxRun; k++) moves.push({ dr: 1, dc: k }, { dr: k, dc: 1 });
  return moves;
}
