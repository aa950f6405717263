// Test helper of the export suites: SVG path data (pathAt's, a browser's computed `d`,
// lottie-web's) as subpaths of points, and the distance between two frames' drawings.

/** A subpath: its start point, then three points (two controls, the end) per cubic; closed or not. */
export interface Subpath {
  pts: number[];
  closed: boolean;
}

/**
 * Parses path data made of M, C and Z (what pathAt and the exports write, in any spacing, with or without commas).
 */
export function subpaths(d: string): Subpath[] {
  const out: Subpath[] = [];
  const tokens = d.match(/[MCZmcz]|-?(?:\d+\.?\d*|\.\d+)(?:e[-+]?\d+)?/gi) ?? [];
  let cur: Subpath | undefined;
  let cmd = '';
  for (const tok of tokens) {
    if (/^[MCZ]$/i.test(tok)) {
      // z closes like Z (lottie-web writes it); relative m and c are not expected.
      if (tok === 'm' || tok === 'c') throw new Error(`relative command ${tok} in ${d.slice(0, 60)}`);
      cmd = tok.toUpperCase();
      if (cmd === 'M') out.push((cur = { pts: [], closed: false }));
      else if (cmd === 'Z') cur!.closed = true;
      continue;
    }
    if (!cur || cmd === 'Z') throw new Error(`number outside a subpath in ${d.slice(0, 60)}`);
    cur.pts.push(Number(tok));
  }
  for (const s of out) {
    if ((s.pts.length - 2) % 6 !== 0) throw new Error(`subpath with ${s.pts.length} numbers`);
    // A closed subpath's closing line written out as a last cubic (previous end, start, start),
    // as Lottie draws it, is dropped: Z draws that line anyway.
    const n = s.pts.length;
    const near = (i: number, j: number) => Math.abs(s.pts[i] - s.pts[j]) < 1e-3 && Math.abs(s.pts[i + 1] - s.pts[j + 1]) < 1e-3;
    if (s.closed && n >= 14 && near(n - 6, n - 8) && near(n - 4, 0) && near(n - 2, 0)) s.pts.length = n - 6;
  }
  return out;
}

/** All points of a subpath coincide (a part drawn as a point). */
export function isPoint(s: Subpath): boolean {
  return s.pts.every((v, i) => Math.abs(v - s.pts[i % 2]) < 1e-9);
}

/** Largest distance between corresponding points, or Infinity if the structures differ. */
export function pointDistance(a: Subpath, b: Subpath): number {
  if (a.pts.length !== b.pts.length || a.closed !== b.closed) return Infinity;
  let worst = 0;
  for (let i = 0; i < a.pts.length; i += 2) worst = Math.max(worst, Math.hypot(a.pts[i] - b.pts[i], a.pts[i + 1] - b.pts[i + 1]));
  return worst;
}

/**
 * How far a drawing `actual` is from `expected`: every expected subpath is matched to the
 * nearest unused actual one (point by point); actual subpaths left over must be points (parts
 * the player does not draw). Returns the largest distance of a match (Infinity when a subpath has
 * no match of its structure, or a left-over one is not a point).
 */
export function frameDistance(expected: Subpath[], actual: Subpath[]): number {
  const used = new Set<number>();
  let worst = 0;
  for (const e of expected) {
    let best = Infinity, at = -1;
    actual.forEach((a, i) => {
      if (used.has(i)) return;
      const d = pointDistance(e, a);
      if (d < best) (best = d), (at = i);
    });
    if (at < 0) return Infinity;
    used.add(at);
    worst = Math.max(worst, best);
  }
  return actual.every((a, i) => used.has(i) || isPoint(a)) ? worst : Infinity;
}

/** Maps every point of a drawing (x, y) → f(x, y). */
export function mapPoints(s: Subpath[], f: (x: number, y: number) => [number, number]): Subpath[] {
  return s.map(({ pts, closed }) => {
    const out: number[] = [];
    for (let i = 0; i < pts.length; i += 2) out.push(...f(pts[i], pts[i + 1]));
    return { pts: out, closed };
  });
}
