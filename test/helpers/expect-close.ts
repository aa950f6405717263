// Closeness assertion with an absolute and a relative tolerance, for numbers and numeric arrays
// (docs/design.md §10.5: one expectClose helper). Runner-agnostic: it throws an Error.

/** Tolerances: |actual − expected| ≤ abs + rel·|expected| passes. Both default to 0. */
export interface CloseTolerance {
  readonly abs?: number;
  readonly rel?: number;
}

type Numeric = number | ArrayLike<number>;

/**
 * Assert that `actual` is within `abs + rel·|expected|` of `expected`, element by element for
 * arrays (which must have equal lengths). NaN never passes. Throws an Error naming the first
 * offending index and the size of the miss.
 */
export function expectClose(actual: Numeric, expected: Numeric, tol: CloseTolerance, label = ''): void {
  const abs = tol.abs ?? 0;
  const rel = tol.rel ?? 0;
  const where = label ? ` (${label})` : '';
  if (typeof actual === 'number' || typeof expected === 'number') {
    if (typeof actual !== 'number' || typeof expected !== 'number') throw new Error(`expectClose${where}: number vs array`);
    const d = Math.abs(actual - expected);
    if (!(d <= abs + rel * Math.abs(expected))) {
      throw new Error(`expectClose${where}: ${actual} vs ${expected}, |diff| = ${d} > ${abs + rel * Math.abs(expected)}`);
    }
    return;
  }
  if (actual.length !== expected.length) throw new Error(`expectClose${where}: length ${actual.length} vs ${expected.length}`);
  for (let i = 0; i < actual.length; i++) {
    const d = Math.abs(actual[i] - expected[i]);
    if (!(d <= abs + rel * Math.abs(expected[i]))) {
      throw new Error(`expectClose${where}: index ${i}: ${actual[i]} vs ${expected[i]}, |diff| = ${d} > ${abs + rel * Math.abs(expected[i])}`);
    }
  }
}

/** Largest |a[i] − b[i]| (Infinity on a length mismatch or NaN). */
export function maxAbsDiff(a: ArrayLike<number>, b: ArrayLike<number>): number {
  if (a.length !== b.length) return Infinity;
  let m = 0;
  for (let i = 0; i < a.length; i++) {
    const d = Math.abs(a[i] - b[i]);
    if (!(d <= m)) m = Number.isNaN(d) ? Infinity : d;
  }
  return m;
}
