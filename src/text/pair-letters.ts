// Which letter of one text blends with which of the other (docs/design.md §11.7): by position
// (the i-th with the i-th), or along a longest common subsequence of equal letters, with the
// letters between two kept ones paired by position inside their gap. A letter without a partner
// appears or vanishes in place.

/** How the letters of two texts pair. */
export type LetterPairing = 'position' | 'lcs';

/** One pair: a letter index of each text, or null for a letter that appears (from) or vanishes (to). */
export interface LetterPair {
  readonly from: number | null;
  readonly to: number | null;
}

/**
 * The letter pairs of two texts, in reading order: every index of each text exactly once.
 * 'position': i with i, then the longer text's surplus alone. 'lcs': a longest common
 * subsequence of equal letters is kept (among the longest, the one that takes the earliest
 * letters of `a`), and each gap between kept letters is paired by position.
 */
export function pairLetters(a: readonly string[], b: readonly string[], pairing: LetterPairing): LetterPair[] {
  if (pairing === 'position') return byPosition(0, a.length, 0, b.length);
  const kept = commonSubsequence(a, b);
  const out: LetterPair[] = [];
  let i = 0, j = 0;
  for (const [ki, kj] of kept) {
    out.push(...byPosition(i, ki, j, kj), { from: ki, to: kj });
    i = ki + 1;
    j = kj + 1;
  }
  out.push(...byPosition(i, a.length, j, b.length));
  return out;
}

/** Letters a[i0..i1) with b[j0..j1) by position, the surplus alone after them. */
function byPosition(i0: number, i1: number, j0: number, j1: number): LetterPair[] {
  const out: LetterPair[] = [];
  const n = Math.max(i1 - i0, j1 - j0);
  for (let k = 0; k < n; k++) {
    const i = i0 + k < i1 ? i0 + k : null;
    const j = j0 + k < j1 ? j0 + k : null;
    out.push({ from: i, to: j });
  }
  return out;
}

/**
 * Index pairs of a longest common subsequence (the classic dynamic programme over suffixes,
 * O(|a|·|b|)), read greedily from the front: at each step the earliest letter of `a` that still
 * allows a longest one, so the result is deterministic.
 */
export function commonSubsequence(a: readonly string[], b: readonly string[]): Array<[number, number]> {
  const n = a.length, m = b.length;
  // L[i][j]: length of a longest common subsequence of a[i..] and b[j..].
  const L = Array.from({ length: n + 1 }, () => new Int32Array(m + 1));
  for (let i = n - 1; i >= 0; i--) {
    for (let j = m - 1; j >= 0; j--) L[i][j] = a[i] === b[j] ? L[i + 1][j + 1] + 1 : Math.max(L[i + 1][j], L[i][j + 1]);
  }
  const out: Array<[number, number]> = [];
  let i = 0, j = 0;
  while (i < n && j < m) {
    if (a[i] === b[j] && L[i][j] === L[i + 1][j + 1] + 1) {
      out.push([i, j]);
      i++;
      j++;
    } else if (L[i + 1][j] >= L[i][j + 1]) i++;
    else j++;
  }
  return out;
}
