// Rounding of document numbers at encode time.

/**
 * x rounded to `decimals` decimal places, with −0 and the tiny residues of binary floating
 * point normalised so that JSON.stringify writes the short form (e.g. 0.1, not
 * 0.10000000000000002).
 */
export function roundNumber(x: number, decimals: number): number {
  const f = 10 ** decimals;
  const xf = x * f;
  const r = Math.round(xf) / f;
  if (r === 0) return 0;
  // n / 10^d with both exact (|n| < 2^52, 10^d exact up to d = 22) is the correctly rounded
  // quotient, the double nearest the decimal n·10^−d: what the text below would parse back to,
  // without formatting and parsing (most of an encoding's time once went there).
  if (decimals <= 22 && Math.abs(xf) < 2 ** 52) return r;
  // Parse the fixed-point text back: the shortest double that prints with these decimals.
  return Number(r.toFixed(decimals));
}
