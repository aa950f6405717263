// Letter pairing of text blends (src/text/pair-letters.ts): every letter of both texts exactly
// once and in reading order; by position the i-th with the i-th; along a longest common
// subsequence the kept pairs are equal letters and as many as a brute-force LCS finds.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { commonSubsequence, pairLetters } from '../../src/text/pair-letters.js';
import { graphemes } from '../../src/text/graphemes.js';

/** Length of a longest common subsequence by trying every subsequence of the shorter (tiny inputs only). */
function bruteLcs(a: readonly string[], b: readonly string[]): number {
  const [s, l] = a.length <= b.length ? [a, b] : [b, a];
  let best = 0;
  for (let mask = 0; mask < 1 << s.length; mask++) {
    const sub = s.filter((_, i) => mask & (1 << i));
    if (sub.length <= best) continue;
    let j = 0;
    for (const x of l) if (j < sub.length && x === sub[j]) j++;
    if (j === sub.length) best = sub.length;
  }
  return best;
}

// Small alphabets make repeated letters (the hard case for pairing) common.
const word = fc.array(fc.constantFrom('a', 'b', 'n', ' ', 'é'), { maxLength: 9 });

describe('pairLetters', () => {
  test('every letter of both texts appears exactly once, in reading order on each side', () => {
    fc.assert(fc.property(word, word, fc.constantFrom('position' as const, 'lcs' as const), (a, b, how) => {
      const pairs = pairLetters(a, b, how);
      const froms = pairs.map((p) => p.from).filter((x): x is number => x !== null);
      const tos = pairs.map((p) => p.to).filter((x): x is number => x !== null);
      expect(froms).toEqual(a.map((_, i) => i));
      expect(tos).toEqual(b.map((_, i) => i));
      expect(pairs.every((p) => p.from !== null || p.to !== null)).toBe(true);
    }));
  });

  test('by position: the i-th letter with the i-th, the longer text\'s surplus alone', () => {
    expect(pairLetters(['a', 'b', 'c'], ['x'], 'position')).toEqual([{ from: 0, to: 0 }, { from: 1, to: null }, { from: 2, to: null }]);
    expect(pairLetters([], ['x', 'y'], 'position')).toEqual([{ from: null, to: 0 }, { from: null, to: 1 }]);
  });

  test('longest common subsequence: pairs of equal letters, as many as brute force finds, in order', () => {
    fc.assert(fc.property(word, word, (a, b) => {
      const kept = commonSubsequence(a, b);
      expect(kept.length).toBe(bruteLcs(a, b));
      for (const [i, j] of kept) expect(a[i]).toBe(b[j]);
      for (let k = 1; k < kept.length; k++) {
        expect(kept[k][0]).toBeGreaterThan(kept[k - 1][0]);
        expect(kept[k][1]).toBeGreaterThan(kept[k - 1][1]);
      }
      // Every kept pair is a pair of the lcs pairing.
      const pairs = pairLetters(a, b, 'lcs');
      for (const [i, j] of kept) expect(pairs).toContainEqual({ from: i, to: j });
    }));
  });

  test('"Sign in" → "Signed" by common letters keeps S, i, g, n; the gap " in" / "ed" pairs by position', () => {
    const pairs = pairLetters(graphemes('Sign in'), graphemes('Signed'), 'lcs');
    expect(pairs).toEqual([
      { from: 0, to: 0 }, { from: 1, to: 1 }, { from: 2, to: 2 }, { from: 3, to: 3 },
      { from: 4, to: 4 }, { from: 5, to: 5 }, { from: 6, to: null },
    ]);
  });
});

describe('graphemes', () => {
  test('a letter is a grapheme cluster after NFC: e + combining acute is one letter é; a flag is one letter', () => {
    expect(graphemes('cafe\u0301')).toEqual(['c', 'a', 'f', 'é']);
    expect(graphemes('a🇫🇷b')).toEqual(['a', '🇫🇷', 'b']);
    expect(graphemes('')).toEqual([]);
  });
});
