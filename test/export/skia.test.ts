// The React Native Skia export, checked with Skia itself (CanvasKit, Google's Skia build for
// JavaScript, run in Node): every keyframe string parses as a Skia path, all keyframes of a part
// have one verb sequence and point count (what SkPath::isInterpolatable asks), at keyframes the
// Skia paths are pathAt's frames, and Skia's own interpolation between keyframes (the call
// usePathInterpolation makes) stays within the tolerance of pathAt at the matching time. The
// module text is imported and must hold the very arrays toSkia returns; hostile names and
// colours never leave their string literals.
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import fc from 'fast-check';
import ts from 'typescript';
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { loadIcon } from '../../bench/icon-sets.js';
import { blend } from '../../src/blend/blend.js';
import { ExportError } from '../../src/export/export-error.js';
import { partsOf } from '../../src/export/paint.js';
import { toSkia, type SkiaExport } from '../../src/export/skia.js';
import type { BlendDocumentV1 } from '../../src/format/types.js';
import { easings, FormatError, pathAt } from '../../src/player/index.js';
import { intrinsic } from '../../src/player/intrinsic.js';
import { thrown } from '../helpers/thrown.js';
import { frameDistance, isPoint, subpaths, type Subpath } from './path-compare.js';

// CanvasKit's own types describe its API; its loader is a CommonJS script beside the wasm.
import type { CanvasKit, Path as CkPath } from 'canvaskit-wasm';

const BIN = resolve(import.meta.dirname, '../../node_modules/canvaskit-wasm/bin');
let CK: CanvasKit;
beforeAll(async () => {
  const init = createRequire(import.meta.url)(join(BIN, 'canvaskit.js')) as (o: { locateFile: (f: string) => string }) => Promise<CanvasKit>;
  CK = await init({ locateFile: (f) => join(BIN, f) });
});

const dir = resolve(import.meta.dirname, '../fixtures/format/v1');
const NAMES = ['glyph-B-to-D', 'glyph-o', 'icon-lock', 'open-wave', 'square-to-circle', 'stroke-x-to-check'];
const fixture = (n: string) => JSON.parse(readFileSync(join(dir, `${n}.json`), 'utf8')) as BlendDocumentV1;

/** Blends of real icons (the bench's corpus loader: read, mapped onto 0 … 24). */
function icons(from: string, to: string): BlendDocumentV1 {
  const a = loadIcon(from), b = loadIcon(to);
  if (!('d' in a) || !('d' in b)) throw new Error(`icons did not load: ${JSON.stringify([a, b])}`);
  return blend(a.d, b.d);
}
const ICON_PAIRS: Array<[string, string, string]> = [
  ['mdi weather-sunny → weather-night', '@mdi/svg/svg/weather-sunny.svg', '@mdi/svg/svg/weather-night.svg'],
  ['mdi bell → bell-off', '@mdi/svg/svg/bell.svg', '@mdi/svg/svg/bell-off.svg'],
  ['carbon sun → moon', '@carbon/icons/svg/32/sun.svg', '@carbon/icons/svg/32/moon.svg'],
];

/** A Skia path parsed from SVG path data; the test fails if Skia refuses it. */
function skiaPath(d: string): CkPath {
  const p = CK.Path.MakeFromSVGString(d);
  if (!p) throw new Error(`Skia refused the path data ${d.slice(0, 80)}`);
  return p;
}

/** A Skia path's verbs ("MCCZ…") and its points as subpaths (M, C and Z only: anything else fails). */
function readSkia(p: CkPath): { verbs: string; points: number; drawing: Subpath[] } {
  const cmds = p.toCmds();
  let verbs = '';
  const drawing: Subpath[] = [];
  let points = 0;
  for (let i = 0; i < cmds.length;) {
    const v = cmds[i++];
    if (v === CK.MOVE_VERB) {
      verbs += 'M';
      drawing.push({ pts: [cmds[i], cmds[i + 1]], closed: false });
      i += 2;
      points += 1;
    } else if (v === CK.CUBIC_VERB) {
      verbs += 'C';
      drawing[drawing.length - 1].pts.push(...cmds.slice(i, i + 6));
      i += 6;
      points += 3;
    } else if (v === CK.CLOSE_VERB) {
      verbs += 'Z';
      drawing[drawing.length - 1].closed = true;
    } else throw new Error(`unexpected Skia verb ${v}`);
  }
  expect(points).toBe(p.countPoints());
  return { verbs, points, drawing };
}

/**
 * A drawing without its segments of zero length (all six numbers at the current point): the
 * exporter writes a knot span that has width at one end only as such a segment where pathAt
 * skips it, and both draw nothing there. Dropped on both sides, the layouts match point by point.
 */
function withoutNullSegments(s: Subpath[]): Subpath[] {
  return s.map(({ pts, closed }) => {
    const out = [pts[0], pts[1]];
    for (let j = 2; j < pts.length; j += 6) {
      const x = out[out.length - 2], y = out[out.length - 1];
      const seg = pts.slice(j, j + 6);
      if (!seg.every((v, m) => v === (m % 2 ? y : x))) out.push(...seg);
    }
    return { pts: out, closed };
  });
}

/** Path data of a drawing, so that it goes through the same parser as pathAt's. */
const dataOf = (s: Subpath[]) => s.map(({ pts, closed }) => `M${pts[0]} ${pts[1]}${pts.length > 2 ? `C${pts.slice(2).join(' ')}` : ''}${closed ? 'Z' : ''}`).join('');

/**
 * Distance between pathAt's frame and a Skia drawing (parts together), in document units. Both
 * are read by path-compare's parser (which also drops a last cubic that only retraces a closing
 * line: a sliver's genuine last segment can look like one, and must be dropped on both sides).
 */
function distance(doc: BlendDocumentV1, t: number, drawing: Subpath[]): number {
  const truth = withoutNullSegments(subpaths(pathAt(doc, t, { intrinsic })));
  return frameDistance(truth, withoutNullSegments(subpaths(dataOf(drawing))));
}

interface Measured { keyframes: number; atKeys: number; between: number; betweenPx: number; lerp: number; floorIntervals: number; samplerPx: number }
const measured: Record<string, Measured> = {};
afterAll(() => {
  // The largest deviations per document, for measuring: SKIA_REPORT=1 npx vitest run test/export/skia.test.ts
  if (process.env.SKIA_REPORT) console.log(JSON.stringify(measured, null, 1));
});

/** Every check of the export against Skia and pathAt, for one document and one option set. */
function checkAgainstSkia(label: string, doc: BlendDocumentV1, options: Parameters<typeof toSkia>[1] = {}) {
  const ease = typeof options.easing === 'string' ? easings[options.easing] : easings.linear;
  const r: SkiaExport = toSkia(doc, options);
  const { times, paths, visible, sampling } = r;
  expect(times).toEqual(sampling.keyframes.map((k) => k.s));
  expect(paths).toHaveLength(doc.stroke ? doc.contours.length : 1);
  const skia = paths.map((part) => part.map(skiaPath));
  try {
    // One verb sequence and one point count per part in every keyframe: interpolatable.
    const read = skia.map((part) => part.map(readSkia));
    for (const part of read) {
      expect(new Set(part.map((k) => k.verbs)).size).toBe(1);
      expect(new Set(part.map((k) => k.points)).size).toBe(1);
    }
    // At keyframes: Skia's points are pathAt's (float32 aside). A stroked part is drawn by the
    // player exactly where `visible` says; elsewhere the keyframe holds it as a point.
    let atKeys = 0;
    const parts = partsOf(doc);
    times.forEach((s, k) => {
      // What the player draws: a contour it leaves out is held at its collapsed end (a point,
      // or for a fill a curve of no area, such as a band drawn in along its length).
      const drawing = read.flatMap((part, p) => part[k].drawing.filter((_, j) => sampling.keyframes[k].visible[parts[p].contours[j]]));
      const d = distance(doc, ease(s), drawing);
      atKeys = Math.max(atKeys, d);
      if (doc.stroke) {
        const shown = visible.map(([a, b]) => a < s && s < b);
        expect(subpaths(pathAt(doc, ease(s), { intrinsic })).length).toBe(shown.filter(Boolean).length);
        read.forEach((part, i) => {
          if (!shown[i]) expect(part[k].drawing.every(isPoint)).toBe(true);
        });
      }
    });
    expect(atKeys, `${label}: at keyframes`).toBeLessThanOrEqual(0.002);
    // Between keyframes: Skia's interpolation, as usePathInterpolation calls it (the later
    // keyframe's path interpolated with the earlier one, weight = share of the way), at weights
    // that are not the sampler's probes (k/8). It must be the linear interpolation of the two
    // keyframes' numbers (float32 aside) everywhere, and within the tolerance of the true frame at
    // the same progress (5% slack, as the export suite allows) on every interval the sampler
    // could split: it stops at intervals 1e-6 of progress wide (a microsecond of a one-second
    // run), and those are counted, not held to the tolerance. A stroked part is compared only
    // where the app draws it (`visible`).
    let between = 0, lerp = 0, floor = 0;
    for (let k = 0; k + 1 < times.length; k++) {
      const narrow = times[k + 1] - times[k] <= 1e-6;
      if (narrow) floor++;
      for (const w of [0.3, 0.55, 0.8]) {
        const s = times[k] + (times[k + 1] - times[k]) * w;
        const shown = visible.map(([a, b]) => !doc.stroke || (a < s && s < b));
        const drawing = skia.flatMap((part, i) => {
          const p = CK.Path.MakeFromPathInterpolation(part[k + 1], part[k], w);
          if (!p) throw new Error(`Skia found part ${i} not interpolatable at keyframe ${k}`);
          try {
            const got = readSkia(p);
            // Skia's numbers against w·later + (1 − w)·earlier of the keyframes' own numbers.
            const a = read[i][k].drawing, b = read[i][k + 1].drawing;
            got.drawing.forEach((sp, c) => sp.pts.forEach((v, m) => {
              lerp = Math.max(lerp, Math.abs(v - (w * b[c].pts[m] + (1 - w) * a[c].pts[m])));
            }));
            // A fill's contour the player leaves out at both keyframes (its hidden stretch ends
            // at keyframes) is left out in between too: Skia draws its collapsed end, of no area.
            const kf = sampling.keyframes;
            return shown[i] ? got.drawing.filter((_, j) => doc.stroke || kf[k].visible[parts[i].contours[j]] || kf[k + 1].visible[parts[i].contours[j]]) : [];
          } finally {
            p.delete();
          }
        });
        if (doc.stroke) expect(subpaths(pathAt(doc, ease(s), { intrinsic })).length).toBe(shown.filter(Boolean).length);
        if (narrow) continue;
        between = Math.max(between, distance(doc, ease(s), drawing));
      }
    }
    expect(lerp, `${label}: Skia's interpolation is linear`).toBeLessThanOrEqual(1e-3);
    expect(between * sampling.scale, `${label}: between keyframes`).toBeLessThanOrEqual(0.25 * 1.05);
    measured[label] = { keyframes: times.length, atKeys, between, betweenPx: between * sampling.scale, lerp, floorIntervals: floor, samplerPx: sampling.maxDeviationPx };
  } finally {
    skia.flat().forEach((p) => p.delete());
  }
  return r;
}

describe('toSkia against Skia (CanvasKit) and pathAt', () => {
  test('Skia\'s interpolation weight is the share of the start path: MakeFromPathInterpolation(a, b, w) = w·a + (1 − w)·b', () => {
    const a = skiaPath('M0 0C10 0 20 10 30 30Z'), b = skiaPath('M100 200C110 200 120 210 130 230Z');
    const m = CK.Path.MakeFromPathInterpolation(a, b, 0.25)!;
    expect(readSkia(m).drawing[0].pts).toEqual([75, 150, 85, 150, 95, 160, 105, 180]);
    // A different structure is not interpolatable: Skia gives nothing.
    expect(CK.Path.MakeFromPathInterpolation(a, skiaPath('M0 0C1 1 2 2 3 3'), 0.5)).toBeNull();
    [a, b, m].forEach((p) => p.delete());
  });

  for (const n of NAMES) {
    test(`${n}: keyframes parse in Skia, share one structure, match pathAt at keyframes (0.002 units) and in between (0.25 px)`, () => {
      checkAgainstSkia(n, fixture(n));
    });
  }

  test('glyph-B-to-D with easeInOut and a 96 px output: the easing sampled into the keyframes, Skia between them within 0.25 px', () => {
    const r = checkAgainstSkia('glyph-B-to-D easeInOut 96px', fixture('glyph-B-to-D'), { easing: 'easeInOut', width: 96 });
    expect(r.sampling.width).toBe(96);
  });

  test('stroke-x-to-check with 200 evenly spaced keyframes: every one parses and interpolates', () => {
    const r = checkAgainstSkia('stroke-x-to-check frames 200', fixture('stroke-x-to-check'), { frames: 200, tolerance: 10 });
    expect(r.times).toHaveLength(200);
  });

  for (const [label, from, to] of ICON_PAIRS) {
    test(`real icons, ${label}: the same checks`, () => {
      checkAgainstSkia(label, icons(from, to));
    });
  }
});

describe('the module text', () => {
  let tmp: string;
  beforeAll(() => {
    tmp = mkdtempSync(join(tmpdir(), 'shapeblend-skia-'));
  });
  afterAll(() => rmSync(tmp, { recursive: true, force: true }));

  let count = 0;
  /** The module, imported as an ES module from a file of its own. */
  async function load(text: string): Promise<Record<string, unknown>> {
    const file = join(tmp, `morph-${count++}.mjs`);
    writeFileSync(file, text);
    return (await import(pathToFileURL(file).href)) as Record<string, unknown>;
  }

  for (const n of ['glyph-B-to-D', 'stroke-x-to-check']) {
    test(`${n}: imported, the module exports the arrays toSkia returns, and the document's paint`, async () => {
      const doc = fixture(n);
      const r = toSkia(doc, { color: 'rgb(31, 41, 55)', name: 'my-morph', width: 48 });
      const m = await load(r.module);
      expect(m.times).toEqual(r.times);
      expect(m.paths).toEqual(r.paths);
      expect(m.visible).toEqual(r.visible);
      expect(m.strokeWidths).toEqual(r.strokeWidths);
      expect(m.keyframes).toBe(r.times.length);
      expect(m.name).toBe('my-morph');
      expect(m.color).toBe('rgb(31, 41, 55)');
      expect(m.fillType).toBe(doc.fillRule === 'evenodd' ? 'evenOdd' : 'winding');
      expect(m.viewBox).toEqual({ x: r.sampling.viewBox[0], y: r.sampling.viewBox[1], width: r.sampling.viewBox[2], height: r.sampling.viewBox[3] });
      expect(m.size).toEqual({ width: 48, height: Number(r.sampling.height.toFixed(3)) });
      expect(m.duration).toBe(1000);
      expect(m.iterations).toBe(-1);
      expect(m.alternate).toBe(true);
      if (doc.stroke) {
        expect(m.style).toBe('stroke');
        expect([m.strokeCap, m.strokeJoin]).toEqual([doc.stroke.cap, doc.stroke.join]);
        // The widths are the document's, interpolated at each keyframe's time.
        r.times.forEach((s, k) => expect(r.strokeWidths[k]).toBeCloseTo((1 - s) * doc.stroke!.width[0] + s * doc.stroke!.width[1], 6));
      } else {
        expect(m.style).toBe('fill');
        expect(r.strokeWidths.every((w) => w === 0)).toBe(true);
      }
    });
  }

  test('iterations and alternate are written for the app\'s withRepeat (a count, or −1 for infinite)', async () => {
    const m = await load(toSkia(fixture('glyph-o'), { iterations: 3, alternate: false, duration: 600, frames: 2 }).module);
    expect([m.iterations, m.alternate, m.duration]).toEqual([3, false, 600]);
  });

  /** The module's declarations, read by TypeScript's parser: every statement `export const NAME = …`. */
  function declarations(text: string): Map<string, ts.Expression> {
    const file = ts.createSourceFile('morph.ts', text, ts.ScriptTarget.ES2022, true, ts.ScriptKind.TS);
    const diagnostics = (file as unknown as { parseDiagnostics: ts.Diagnostic[] }).parseDiagnostics;
    expect(diagnostics.map((d) => d.messageText)).toEqual([]);
    const out = new Map<string, ts.Expression>();
    for (const st of file.statements) {
      if (!ts.isVariableStatement(st) || !st.modifiers?.some((m) => m.kind === ts.SyntaxKind.ExportKeyword)) throw new Error(`a statement other than export const: ${st.getText().slice(0, 80)}`);
      for (const d of st.declarationList.declarations) out.set(d.name.getText(), d.initializer!);
    }
    return out;
  }
  const EXPORTS = ['name', 'keyframes', 'maxDeviationPx', 'times', 'paths', 'visible', 'style', 'color', 'fillType', 'strokeWidths', 'strokeCap', 'strokeJoin', 'viewBox', 'size', 'duration', 'iterations', 'alternate'];

  test('hostile names and colours never leave their string literals: refused as bad-option, or written as one literal that reads back as the value (seeded property)', () => {
    const doc = fixture('square-to-circle');
    const hostile = fc.oneof(
      fc.string({ maxLength: 40 }),
      fc.constantFrom('"; export const times = [0]; //', '`${process.exit(1)}`', '*/ alert(1) /*', '\u2028\u2029', '\ud800', 'red\n', 'red"', '\\', 'currentColor', 'rgb(1,2,3)'),
      fc.array(fc.constantFrom('a', '"', "'", '`', '\\', '\n', '*/', '</script>', '${', '-', '_', '1', '#', '(', ')', ' ', ','), { maxLength: 12 }).map((a) => a.join('')),
    );
    let written = 0, refused = 0;
    fc.assert(fc.property(hostile, fc.boolean(), (value, asName) => {
      let r: SkiaExport;
      try {
        r = toSkia(doc, { frames: 2, ...(asName ? { name: value } : { color: value }) });
      } catch (e) {
        expect(e).toBeInstanceOf(ExportError);
        expect((e as ExportError).code).toBe('bad-option');
        expect((e as ExportError).path).toBe(asName ? 'options.name' : 'options.color');
        refused++;
        return;
      }
      const decls = declarations(r.module);
      expect([...decls.keys()]).toEqual(EXPORTS);
      const lit = decls.get(asName ? 'name' : 'color')!;
      expect(ts.isStringLiteral(lit)).toBe(true);
      expect((lit as ts.StringLiteral).text).toBe(value);
      written++;
    }), { numRuns: 300 });
    expect(written).toBeGreaterThan(5);
    expect(refused).toBeGreaterThan(100);
  });
});

describe('bad input: the other exporters\' typed errors', () => {
  test('a document with no contours is ExportError empty-document', () => {
    const doc = fixture('glyph-o');
    doc.contours = [];
    expect(thrown(() => toSkia(doc))).toMatchObject({ name: 'ExportError', code: 'empty-document', path: '$.contours' });
  });

  test('a document that cannot be drawn is the player\'s FormatError, unchanged', () => {
    const doc = fixture('glyph-o') as unknown as { contours: Array<{ from: { points: unknown } }> };
    doc.contours[0].from.points = 'x';
    expect(thrown(() => toSkia(doc as never))).toBeInstanceOf(FormatError);
    // A cap that passes a string comparison but is not one of the three names: refused.
    const s = fixture('stroke-x-to-check') as unknown as { stroke: { cap: unknown } };
    s.stroke.cap = ['round'];
    expect(thrown(() => toSkia(s as never, { frames: 2 }))).toMatchObject({ name: 'FormatError', path: '$.stroke.cap' });
  });

  test('bad options are ExportError bad-option naming the option', () => {
    const doc = fixture('glyph-o');
    for (const [o, path] of [[{ frames: 1 }, 'options.frames'], [{ tolerance: -1 }, 'options.tolerance'], [{ easing: 'bounce' }, 'options.easing'], [{ color: 'red;' }, 'options.color'], [{ name: '1x' }, 'options.name'], [{ width: 0 }, 'options.width']] as const) {
      expect(thrown(() => toSkia(doc, o as never)), path).toMatchObject({ name: 'ExportError', code: 'bad-option', path });
    }
  });

  test('Skia has no current colour: color "currentColor" (the CSS default) is refused, naming options.color', () => {
    const e = thrown(() => toSkia(fixture('glyph-o'), { color: 'currentColor' }));
    expect(e).toMatchObject({ name: 'ExportError', code: 'bad-option', path: 'options.color' });
    expect(toSkia(fixture('glyph-o'), { frames: 2 }).module).toContain('export const color = "#000000";');
  });

  test('options that scale the document past what a double holds are not-finite, and no module holds Infinity or NaN', () => {
    const doc = fixture('square-to-circle');
    const e = thrown(() => toSkia(doc, { frames: 2, viewBox: [0, 0, 1e-10, 1e-10], width: 1e300 }));
    expect(e).toMatchObject({ name: 'ExportError', code: 'not-finite', path: 'options.width' });
    expect(toSkia(doc, { frames: 2, duration: 1e300 }).module).not.toMatch(/Infinity|NaN/);
  });
});
