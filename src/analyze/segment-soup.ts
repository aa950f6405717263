// The edges of a set of polylines in flat typed arrays, for intersection tests.
// Layout: structure of arrays in typed arrays, as earcut and gl-matrix keep geometry
// (docs/design.md §10.2), so the pair search runs without allocation or property lookups.

import type { Polyline } from '../shape/polyline.js';

/**
 * Every non-degenerate edge of a list of polylines, in flat arrays.
 *
 * Edge e runs from (x0[e], y0[e]) to (x1[e], y1[e]). The edges of polyline p are
 * first[p] … first[p + 1] − 1, in order along it, so consecutive edges of a polyline are
 * consecutive indices and share an end point (the last and first edges of a closed polyline too).
 * `arcStart[e]` / `arcEnd[e]` are the arc lengths along the polyline, from its first vertex,
 * at the two ends of edge e.
 */
export interface SegmentSoup {
  /** Number of edges. */
  readonly count: number;
  readonly x0: Float64Array;
  readonly y0: Float64Array;
  readonly x1: Float64Array;
  readonly y1: Float64Array;
  /** Index of the polyline each edge belongs to. */
  readonly owner: Int32Array;
  /** First edge of each polyline, plus a final entry = count (length polylines + 1). */
  readonly first: Int32Array;
  /** Whether each polyline is closed (1) or open (0). */
  readonly closed: Uint8Array;
  readonly arcStart: Float64Array;
  readonly arcEnd: Float64Array;
}

/**
 * Collects the edges of polylines into a {@link SegmentSoup}.
 *
 * Repeated consecutive vertices are skipped (no zero-length edges: a contour collapsed to a
 * point has none at all). A closed polyline gets its closing edge, last vertex → first vertex,
 * when the last vertex does not already repeat the first one.
 *
 * Cost: O(vertices).
 *
 * @param polylines - the polylines (vertices interleaved x,y); not modified
 * @returns a new soup
 */
export function buildSegmentSoup(polylines: readonly Polyline[]): SegmentSoup {
  let capacity = 0;
  for (const p of polylines) capacity += p.vertices.length / 2 + 1;
  const x0 = new Float64Array(capacity), y0 = new Float64Array(capacity);
  const x1 = new Float64Array(capacity), y1 = new Float64Array(capacity);
  const owner = new Int32Array(capacity);
  const arcStart = new Float64Array(capacity), arcEnd = new Float64Array(capacity);
  const first = new Int32Array(polylines.length + 1);
  const closed = new Uint8Array(polylines.length);
  let e = 0;
  for (let p = 0; p < polylines.length; p++) {
    first[p] = e;
    const v = polylines[p].vertices;
    const n = v.length >> 1;
    const isClosed = polylines[p].closed;
    closed[p] = isClosed ? 1 : 0;
    if (n === 0) continue;
    let px = v[0], py = v[1];
    let arc = 0;
    // Vertices 1 … n − 1, then the first one again for a closed polyline.
    const last = isClosed ? n : n - 1;
    for (let i = 1; i <= last; i++) {
      const k = i === n ? 0 : 2 * i;
      const qx = v[k], qy = v[k + 1];
      if (qx === px && qy === py) continue;
      const dx = qx - px, dy = qy - py;
      x0[e] = px; y0[e] = py; x1[e] = qx; y1[e] = qy;
      owner[e] = p;
      arcStart[e] = arc;
      arc += Math.sqrt(dx * dx + dy * dy);
      arcEnd[e] = arc;
      e++;
      px = qx; py = qy;
    }
  }
  first[polylines.length] = e;
  return {
    count: e,
    x0: x0.subarray(0, e), y0: y0.subarray(0, e), x1: x1.subarray(0, e), y1: y1.subarray(0, e),
    owner: owner.subarray(0, e), first, closed,
    arcStart: arcStart.subarray(0, e), arcEnd: arcEnd.subarray(0, e),
  };
}
