// The quality guard's candidates share work within one blend() (encodings of unchanged contour
// pairs, prepared contours, the still common ink): nothing of it may leak between calls.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { expect, test } from 'vitest';
import { blend } from '../../src/blend/blend.js';

const glyphs = (f: string) => JSON.parse(readFileSync(resolve(import.meta.dirname, '../fixtures/glyphs', f), 'utf8')).glyphs as Array<{ char: string; d: string }>;
const courier = glyphs('courier-prime.json'), tinos = glyphs('tinos.json');
const d = (set: typeof courier, c: string) => set.find((g) => g.char === c)!.d;

test('a document returned by blend() is its own: mutating its splines changes no later blend of the same inputs', () => {
  // Each has the guard try alternatives: "g" pairings, crossing parts fading and the common ink laid under; "J" and "a" the common ink.
  for (const c of ['g', 'J', 'a']) {
    const first = blend(d(courier, c), d(tinos, c));
    const text = JSON.stringify(first);
    expect(first.quality?.tried.length ?? 0, c).toBeGreaterThanOrEqual(1);
    for (const k of first.contours) {
      k.from.points.fill(0);
      k.to.knots.fill(1);
    }
    expect(JSON.stringify(blend(d(courier, c), d(tinos, c))), c).toBe(text);
  }
});
