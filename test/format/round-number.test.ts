// roundNumber skips formatting and parsing where the quotient is already the double nearest the
// decimal: it must give what the text round trip gives, bit for bit, everywhere.
import fc from 'fast-check';
import { expect, test } from 'vitest';
import { roundNumber } from '../../src/format/round-number.js';

/** The definition: round to `d` decimals, then the double the fixed-point text parses back to. */
const byText = (x: number, d: number) => {
  const f = 10 ** d;
  const r = Math.round(x * f) / f;
  return r === 0 ? 0 : Number(r.toFixed(d));
};

test('roundNumber equals rounding through fixed-point text, near ±2^52 units of the last decimal too (seeded property)', () => {
  const value = fc.oneof(
    fc.double({ noNaN: true, noDefaultInfinity: true, min: -1e6, max: 1e6 }),
    fc.double({ noNaN: true, noDefaultInfinity: true, min: -1e-3, max: 1e-3 }),
    fc.double({ noNaN: true, noDefaultInfinity: true, min: -1e300, max: 1e300 }),
    fc.integer({ min: -1000, max: 1000 }).map((k) => k / 8 + 0.5 / 8),
  );
  fc.assert(fc.property(value, fc.integer({ min: 0, max: 15 }), (x, d) => {
    expect(Object.is(roundNumber(x, d), byText(x, d))).toBe(true);
  }), { seed: 20261224, numRuns: 20000 });
  // Around the switch between the two ways: |x·10^d| just under and over 2^52.
  for (const d of [0, 3, 6, 9, 12, 15]) {
    for (const k of [-3, -1, 0, 1, 3]) {
      const x = (2 ** 52 + k) / 10 ** d;
      for (const s of [1, -1]) expect(Object.is(roundNumber(s * x, d), byText(s * x, d)), `${s * x} ${d}`).toBe(true);
    }
  }
  expect(Object.is(roundNumber(-1e-9, 3), 0)).toBe(true);
});
