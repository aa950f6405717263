// Numbers the exporters must not write (issue 25, item 6) and work they must not do (item 10):
// no Infinity or NaN in any export, whatever the document and the options (FormatError for the
// document, ExportError 'not-finite' for options that scale it past what a double holds), and
// keyframes within the sampling budget (ExportError 'too-large' at once, not minutes of sampling).
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, test } from 'vitest';
import { ExportError } from '../../src/export/export-error.js';
import { toCssKeyframes, toLottie, toSmil } from '../../src/export/index.js';
import { SAMPLING_BUDGET } from '../../src/export/sample.js';
import { FormatError } from '../../src/format/format-error.js';
import { decodeDrawable } from '../../src/player/decode.js';
import { thrown } from '../helpers/thrown.js';

const fixture = (name: string) => JSON.parse(readFileSync(resolve(import.meta.dirname, `../fixtures/format/v1/${name}.json`), 'utf8'));
const exporters = [
  ['toSmil', (d: unknown, o: object) => toSmil(d as never, o).svg],
  ['toCssKeyframes', (d: unknown, o: object) => toCssKeyframes(d as never, o).svg],
  ['toLottie', (d: unknown, o: object) => toLottie(d as never, o).json],
] as const;

describe('no export writes a number that is not finite', () => {
  test('A stroke width of 1e308 is refused by decodeDrawable and every exporter (was: stroke-width="Infinity", Lottie "s":[null])', () => {
    const doc = fixture('stroke-x-to-check');
    doc.stroke.width = [1e308, 1e308];
    expect(thrown(() => decodeDrawable(structuredClone(doc)))).toMatchObject({ name: 'FormatError', path: '$.stroke' });
    for (const [name, f] of exporters) {
      const e = thrown(() => f(doc, { frames: 2 }));
      expect(e, name).toBeInstanceOf(FormatError);
      expect((e as FormatError).path, name).toBe('$.stroke');
    }
    // A width given as a numeric string JSON would not write ("1e999" multiplies to Infinity).
    doc.stroke.width = ['1e999', 1];
    for (const [name, f] of exporters) expect(thrown(() => f(doc, { frames: 2 })), name).toBeInstanceOf(FormatError);
  });

  test('Options that scale the document past what a double holds are refused as not-finite (was: width="Infinity" in the SVG, null in the Lottie)', () => {
    const doc = fixture('square-to-circle');
    // A view box 1e-10 wide shown 1e300 pixels wide: a scale of 1e310.
    for (const [name, f] of exporters) {
      const e = thrown(() => f(doc, { frames: 2, viewBox: [0, 0, 1e-10, 1e-10], width: 1e300 }));
      expect(e, name).toBeInstanceOf(ExportError);
      expect((e as ExportError).code, name).toBe('not-finite');
      expect((e as ExportError).path, name).toBe('options.width');
    }
    // SMIL runs there and back in one cycle of twice the duration: 2 × 1e308 ms.
    const e = thrown(() => toSmil(doc, { frames: 2, duration: 1e308 }));
    expect(e).toMatchObject({ name: 'ExportError', code: 'not-finite', path: 'options.duration' });
    // Lottie's last frame is duration × frame rate × 2.
    expect(thrown(() => toLottie(doc, { frames: 2, duration: 1e308, frameRate: 1000 }))).toMatchObject({ name: 'ExportError', code: 'not-finite' });
    // Within range the same options export, with finite numbers only.
    expect(toSmil(doc, { frames: 2, duration: 1e6 }).svg).not.toMatch(/Infinity|NaN/);
  });
});

describe('the sampling budget', () => {
  /** One closed contour of n control points per end. */
  function large(n: number) {
    const doc = fixture('square-to-circle');
    const c = doc.contours[0];
    const spline = (r: number) => {
      const knots = [0, 0, 0, 0];
      for (let k = 1; k <= n - 4; k++) knots.push(k);
      knots.push(n - 3, n - 3, n - 3, n - 3);
      const points: number[] = [];
      for (let k = 0; k < n - 1; k++) points.push(r * Math.cos((2 * Math.PI * k) / (n - 1)), r * Math.sin((2 * Math.PI * k) / (n - 1)));
      points.push(points[0], points[1]);
      return { knots, points };
    };
    doc.contours = [{ ...c, from: spline(10), to: spline(20) }];
    return doc;
  }

  test('2,000 keyframes of a 10,000-point document are refused at once, naming options.frames (was: sampled for minutes, and a string past what V8 holds)', () => {
    const doc = large(10_000);
    for (const [name, f] of exporters) {
      const e = thrown(() => f(doc, { frames: 2000 }));
      expect(e, name).toBeInstanceOf(ExportError);
      expect((e as ExportError).code).toBe('too-large');
      expect((e as ExportError).path).toBe('options.frames');
      // floor((budget / points − 65 + 7) / 8) keyframes fit.
      expect(e.message).toContain(`at most ${Math.floor((SAMPLING_BUDGET / 10_000 - 58) / 8)} keyframes`);
    }
  });

  test('a document too large for even two keyframes is refused, naming the document', () => {
    const e = thrown(() => toSmil(large(40_000)));
    expect(e).toMatchObject({ name: 'ExportError', code: 'too-large', path: '$.contours' });
    expect(e.message).toMatch(/the document is too large to export/);
  });
});
