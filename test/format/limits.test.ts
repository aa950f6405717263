// The decoders' size limits (issue 25, item 10): a document within them draws a frame in well
// under 100 ms (src/format/check-size.ts has the measurements), and every document the package
// itself writes is within them.
import { readdirSync, readFileSync } from 'node:fs';
import { join, relative, resolve } from 'node:path';
import { describe, expect, test } from 'vitest';
import { DEFAULT_DOCUMENT_LIMITS } from '../../src/format/check-size.js';
import { decodeDocument } from '../../src/format/decode.js';
import { FormatError } from '../../src/format/format-error.js';
import { decodeDrawable } from '../../src/player/decode.js';

const root = resolve(import.meta.dirname, '../..');
const work = { stretch: 0, bend: 0, kink: 0, travel: 0, total: 0 };

/** A closed contour pair of n control points per end (a wavy circle at each end). */
function contour(n: number, i: number) {
  const spline = (r: number) => {
    const knots = [0, 0, 0, 0];
    for (let k = 1; k <= n - 4; k++) knots.push(k);
    knots.push(n - 3, n - 3, n - 3, n - 3);
    const points: number[] = [];
    for (let k = 0; k < n - 1; k++) {
      const a = (2 * Math.PI * k) / (n - 1);
      points.push(Math.round(r * Math.cos(a) * 1000) / 1000 + i * 30, Math.round(r * Math.sin(a) * 1000) / 1000);
    }
    points.push(points[0], points[1]);
    return { knots, points };
  };
  return { closed: true, depth: 0, path: 'linear', source: { from: i, to: i }, work, from: spline(10), to: spline(12) };
}
const documentOf = (contours: number, n: number) => ({
  format: 'shapeblend', version: 1, generator: 'test', options: { precision: 3 }, fillRule: 'nonzero', work,
  contours: Array.from({ length: contours }, (_, i) => contour(n, i)),
});

function failure(f: () => unknown): FormatError {
  try {
    f();
  } catch (e) {
    if (e instanceof FormatError) return e;
    throw e;
  }
  throw new Error('decoded without error');
}

describe('document size limits', () => {
  test('A document of 660,000 segments within the old limits is refused (was: accepted at 4,000,000 numbers, then 2.5 to 3.5 s per pathAt frame and 30 s / 3.8 GB to export)', () => {
    // 1,601 contours of 414 control points: 3,989,692 numbers, under the old 4,000,000.
    const big = documentOf(1601, 414);
    for (const decode of [decodeDocument, decodeDrawable]) {
      const e = failure(() => decode(big));
      expect(e.code).toBe('too-large');
      expect(e.path).toBe('$.contours');
      expect(e.message).toMatch(/^\$\.contours: 3989692 knots and coordinates, more than the limit of 120000 \(the decoder's limits\.numbers raises it\)$/);
    }
  });

  test('the largest document allowed, 19,998 control points in one contour, decodes; one more point is refused; limits raise it', () => {
    // 6n + 8 numbers for a contour of n points: 19,998 → 119,996.
    expect(decodeDocument(documentOf(1, 19_998)).contours[0].from.points.length).toBe(2 * 19_998);
    const over = documentOf(1, 19_999);
    expect(failure(() => decodeDrawable(over)).message).toMatch(/120002 knots and coordinates, more than the limit of 120000/);
    expect(decodeDrawable(over, { numbers: 120_002 }).contours.length).toBe(1);
  });

  test('2,001 contours are refused, naming limits.contours (was: 10,000 allowed)', () => {
    const many = documentOf(2001, 4);
    const e = failure(() => decodeDocument(many));
    expect(e.message).toMatch(/2001 contours, more than the limit of 2000 \(the decoder's limits\.contours raises it\)/);
    expect(decodeDocument(many, { contours: 2001 }).contours.length).toBe(2001);
    expect(DEFAULT_DOCUMENT_LIMITS).toEqual({ contours: 2000, numbers: 120_000 });
  });

  test('every blend document the package holds (fixtures, examples, bench results) is within the default limits', () => {
    const found: string[] = [];
    const walk = (dir: string) => {
      for (const e of readdirSync(dir, { withFileTypes: true })) {
        const p = join(dir, e.name);
        if (e.isDirectory()) {
          if (e.name !== 'node_modules' && !e.name.startsWith('.')) walk(p);
        } else if (e.name.endsWith('.json')) {
          const text = readFileSync(p, 'utf8');
          if (!/"format": ?"shapeblend"/.test(text)) continue;
          const value = JSON.parse(text);
          // A document, or a file holding documents (anything with format "shapeblend").
          const docs: unknown[] = [];
          const collect = (v: any) => {
            if (v && typeof v === 'object') {
              if (v.format === 'shapeblend' && Array.isArray(v.contours)) docs.push(v);
              else Object.values(v).forEach(collect);
            }
          };
          collect(value);
          for (const d of docs) {
            expect(() => decodeDocument(d), relative(root, p)).not.toThrow();
            found.push(relative(root, p));
          }
        }
      }
    };
    for (const dir of ['test', 'examples', 'bench', 'schema']) walk(join(root, dir));
    // The golden documents at least (test/fixtures/format/v1) and the intrinsic fixture.
    expect(found.length).toBeGreaterThanOrEqual(7);
  });
});
