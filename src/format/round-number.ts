// Rounding of document numbers at encode time.

/**
 * x rounded to `decimals` decimal places, with −0 and the tiny residues of binary floating
 * point normalised so that JSON.stringify writes the short form (e.g. 0.1, not
 * 0.10000000000000002).
 */
export function roundNumber(x: number, decimals: number): number {
  const f = 10 ** decimals;
  const r = Math.round(x * f) / f;
  if (r === 0) return 0;
  // Parse the fixed-point text back: the shortest double that prints with these decimals.
  return Number(r.toFixed(decimals));
}
