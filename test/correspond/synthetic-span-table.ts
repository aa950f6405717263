// Synthetic span tables for testing the search in isolation from geometry: random lengths,
// turnings and kinks (with zeros and repeats mixed in, as degenerate input).
import type { SpanTable } from '../../src/bspline/span-table.js';

export interface SpanSpec {
  length: number[];
  turning: number[];
  kink: number[]; // R + 1 entries; closed: kink[R] must equal kink[0]
  /** Optional interior turning profile: fraction of each span's turning reached at its midpoint. */
  mid?: number[];
}

export function spanTableFrom(spec: SpanSpec, closed: boolean): SpanTable {
  const R = spec.length.length;
  const u = Array.from({ length: R + 1 }, (_, i) => i);
  const cumLength = [0];
  const cumTurning = [0];
  for (let r = 0; r < R; r++) {
    cumLength.push(cumLength[r] + spec.length[r]);
    cumTurning.push(cumTurning[r] + spec.turning[r]);
  }
  const su: number[] = [];
  const ss: number[] = [];
  const sp: number[] = [];
  for (let r = 0; r < R; r++) {
    su.push(r);
    ss.push(cumLength[r]);
    sp.push(cumTurning[r]);
    const f = spec.mid ? spec.mid[r] : 0.5;
    su.push(r + 0.5);
    ss.push(cumLength[r] + spec.length[r] / 2);
    sp.push(cumTurning[r] + f * spec.turning[r]);
  }
  su.push(R);
  ss.push(cumLength[R]);
  sp.push(cumTurning[R]);
  const mult = u.map((_, i) => (i === 0 || i === R || spec.kink[i] !== 0 ? 3 : 1));
  return { closed, u, mult, spanLength: spec.length, turning: spec.turning, kink: spec.kink, cumLength, cumTurning, samples: { u: su, s: ss, phi: sp } };
}

/** Small deterministic PRNG (mulberry32) so failures reproduce. */
export function rng(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

export function randomSpec(rand: () => number, R: number, closed: boolean): SpanSpec {
  const pick = <T>(xs: T[]) => xs[Math.floor(rand() * xs.length)];
  const length = Array.from({ length: R }, () => pick([0, 0.05, 0.3, 1, 1, 2.5, rand() * 3]));
  const turning = Array.from({ length: R }, () => pick([0, 0, 0.5, -0.4, Math.PI / 2, rand() * 2 - 1]));
  const kink = Array.from({ length: R + 1 }, () => pick([0, 0, 0, Math.PI / 2, -Math.PI / 2, rand() * 6 - 3]));
  if (closed) kink[R] = kink[0];
  else {
    kink[0] = 0;
    kink[R] = 0;
  }
  const mid = Array.from({ length: R }, () => rand());
  return { length, turning, kink, mid };
}
