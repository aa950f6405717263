// The committed glyph fixtures (Courier Prime, Tinos): provenance, reproducibility, and what
// buildShape makes of every glyph — contour and hole counts that a typographer would give, and
// the TrueType orientation convention (holes wound opposite to their outline).
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { describe, expect, test } from 'vitest';
import { shapeFromPathData } from '../../src/svg/shape-from-path-data.js';
import { containsPoint } from '../../src/shape/contains-point.js';
import { isHole } from '../../src/shape/is-hole.js';
import { FIXTURES, FONT_FILES, loadGlyphFile } from './load-fixtures.js';
import { pointInsideHole } from './hole-probe.js';

/** Glyphs with counters (holes); every other glyph of A–Z a–z 0–9 has none. */
const HOLES: Record<string, number> = {
  A: 1, B: 2, D: 1, O: 1, P: 1, Q: 1, R: 1,
  a: 1, b: 1, d: 1, e: 1, g: 1, o: 1, p: 1, q: 1,
  0: 1, 4: 1, 6: 1, 8: 2, 9: 1,
};
/** Glyphs made of two separate outlines (dotted letters); every other glyph has one. */
const OUTLINES: Record<string, number> = { i: 2, j: 2 };
/** Where the two fonts differ: Tinos has a two-storey g (two counters). */
const FONT_HOLES: Record<string, Record<string, number>> = { tinos: { g: 2 } };

describe('glyph fixtures', () => {
  test('re-running scripts/extract-glyphs.mjs reproduces the committed JSON byte for byte', () => {
    const out = mkdtempSync(join(tmpdir(), 'glyphs-'));
    const r = spawnSync(process.execPath, [resolve(FIXTURES, '../../scripts/extract-glyphs.mjs'), '--out', out], { encoding: 'utf8' });
    expect(r.status, r.stderr).toBe(0);
    for (const f of FONT_FILES) {
      expect(readFileSync(join(out, `${f}.json`), 'utf8')).toBe(readFileSync(resolve(FIXTURES, 'glyphs', `${f}.json`), 'utf8'));
    }
  });

  for (const font of FONT_FILES) {
    const file = loadGlyphFile(font);

    test(`${font}.json states its provenance and frame`, () => {
      expect(file.license).toBe('OFL-1.1');
      expect(file.source).toMatch(/^@fontsource\/[a-z-]+@\d+\.\d+\.\d+$/);
      expect(file.version).toMatch(/^Version \d/);
      expect(file.frame).toContain('baseline at y = 800');
      expect(file.glyphs.map((g) => g.char).join('')).toBe(
        'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789',
      );
    });

    test(`${font}: every glyph parses into closed contours with finite coordinates inside the em box`, () => {
      for (const g of file.glyphs) {
        const s = shapeFromPathData(g.d);
        expect(s.contours.length, g.char).toBeGreaterThan(0);
        expect(Number.isFinite(g.advance) && g.advance > 0, g.char).toBe(true);
        for (const c of s.contours) {
          expect(c.closed, g.char).toBe(true);
          expect(c.points.every(Number.isFinite), g.char).toBe(true);
          expect(Number.isFinite(c.area) && c.area !== 0, g.char).toBe(true);
          for (let i = 1; i < c.points.length; i += 2) {
            expect(c.points[i]).toBeGreaterThan(file.ascender - 1);
            expect(c.points[i]).toBeLessThan(file.descender + 1);
          }
        }
      }
    });

    test(`${font}: outline and hole counts per glyph (O: 1+1, B: 1+2, 8: 1+2, A: 1+1, i: 2+0, …)`, () => {
      for (const g of file.glyphs) {
        const s = shapeFromPathData(g.d);
        const holes = s.contours.filter(isHole).length;
        const outlines = s.contours.length - holes;
        const expectedHoles = FONT_HOLES[font]?.[g.char] ?? HOLES[g.char] ?? 0;
        expect({ char: g.char, outlines, holes }).toEqual({ char: g.char, outlines: OUTLINES[g.char] ?? 1, holes: expectedHoles });
        expect(Math.max(...s.contours.map((c) => c.depth)), g.char).toBeLessThanOrEqual(1);
      }
    });

    test(`${font}: outlines have positive area in the y-down frame, holes the opposite sign to their parent`, () => {
      // TrueType outlines run clockwise in y-up font units; the y flip makes them positive.
      for (const g of file.glyphs) {
        for (const c of shapeFromPathData(g.d).contours) {
          if (isHole(c)) {
            const parent = shapeFromPathData(g.d).contours[c.parent];
            expect(Math.sign(c.area), g.char).toBe(-Math.sign(parent.area));
          } else {
            expect(c.area, g.char).toBeGreaterThan(0);
          }
        }
      }
    });

    test(`${font}: every hole is drawn as a hole (a point inside it is not filled)`, () => {
      for (const g of file.glyphs) {
        const s = shapeFromPathData(g.d);
        s.contours.forEach((c, i) => {
          if (!isHole(c)) return;
          const [x, y] = pointInsideHole(s, i);
          expect(containsPoint(s.contours, x, y, s.fillRule), `${g.char} hole ${i}`).toBe(false);
          expect(containsPoint(s.contours[c.parent], x, y), `${g.char} hole ${i}`).toBe(true);
        });
      }
    });

    test(`${font}: glyph areas are plausible ('o' well inside the em square, 'O' larger than 'o')`, () => {
      const net = (ch: string) => {
        const g = file.glyphs.find((x) => x.char === ch)!;
        return shapeFromPathData(g.d).contours.reduce((a, c) => a + c.area, 0);
      };
      expect(net('o')).toBeGreaterThan(10_000);
      expect(net('o')).toBeLessThan(1_000_000);
      expect(net('O')).toBeGreaterThan(net('o'));
      expect(net('l')).toBeLessThan(net('m'));
    });
  }
});
