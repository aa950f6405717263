// `shapeblend blend`, run as the built CLI: SVG files (transforms, nested groups, basic shapes, an
// id pick), font glyphs, raw path data, stdin/stdout, and the oracles that tie them together.
import { readFileSync, existsSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { beforeAll, describe, expect, test } from 'vitest';
import { decodeDocument } from '../../src/format/decode.js';
import { frameContours } from '../../src/frame/frame-contours.js';
import type { BlendDocumentV1 } from '../../src/format/types.js';
import { parsePath } from '../../src/svg/parse-path.js';
import { contoursToPathData } from '../../src/svg/serialize.js';
import { blend } from '../../src/blend/blend.js';
import { readSvg } from '../../src/cli/input/read-svg.js';
import { controlBounds } from '../../src/shape/control-bounds.js';
import { flattenContour } from '../../src/shape/flatten-contour.js';
import { signedArea } from '../../src/shape/signed-area.js';
import type { CubicContour } from '../../src/shape/types.js';
import { cli, courierWoff, ensureBuilt, fixtures, root, tempDir, tinosWoff } from './run-cli.js';

beforeAll(ensureBuilt, 120_000);

const TRIANGLE = 'M12 2L22 21L2 21Z';

function doc(stdout: string): BlendDocumentV1 {
  return decodeDocument(stdout);
}

/** Every number of two documents within `tol` of each other, and the same structure. */
function expectSameDocument(a: unknown, b: unknown, tol: number, path = '$'): void {
  if (typeof a === 'number' && typeof b === 'number') {
    if (!(Math.abs(a - b) <= tol * Math.max(1, Math.abs(b)))) throw new Error(`${path}: ${a} vs ${b}`);
    return;
  }
  if (Array.isArray(a) && Array.isArray(b)) {
    expect(a.length, `${path}.length`).toBe(b.length);
    a.forEach((x, i) => expectSameDocument(x, b[i], tol, `${path}[${i}]`));
    return;
  }
  if (a && b && typeof a === 'object' && typeof b === 'object') {
    expect(Object.keys(a).sort(), path).toEqual(Object.keys(b).sort());
    for (const k of Object.keys(a)) expectSameDocument((a as Record<string, unknown>)[k], (b as Record<string, unknown>)[k], tol, `${path}.${k}`);
    return;
  }
  expect(a, path).toEqual(b);
}

describe('shapeblend blend FROM TO', () => {
  test('a rect under transform="translate(10,20) scale(2)" blends like the equivalent path data', () => {
    const fromSvg = cli(['blend', 'rect-transform.svg', '--to-d', TRIANGLE]);
    expect(fromSvg.stderr).toBe('');
    expect(fromSvg.status).toBe(0);
    const fromD = cli(['blend', '--from-d', 'M20 30H40V70H20Z', '--to-d', TRIANGLE]);
    expect(fromD.status).toBe(0);
    // The SVG's document also records the file's view box (path data has none).
    const svgDoc = doc(fromSvg.stdout) as { viewBox?: number[] };
    expect(svgDoc.viewBox).toHaveLength(4);
    const { viewBox: _vb, ...rest } = svgDoc;
    expectSameDocument(rest, doc(fromD.stdout), 1e-12);
  });

  test('nested group transforms compose parent·child: translate(100 0)·rotate(90)·rotate(180 10 20) on a rect', () => {
    // (x, y) ↦ rotate(180 10 20) ↦ (20 − x, 40 − y) ↦ rotate(90) ↦ (y − 40, 20 − x) ↦ translate ↦ (60 + y, 20 − x)
    const a = cli(['blend', 'nested-groups.svg', '--to-d', TRIANGLE]);
    expect(a.status).toBe(0);
    const b = cli(['blend', '--from-d', 'M80 10L80 -50L110 -50L110 10Z', '--to-d', TRIANGLE]);
    // Exact: quarter turns map integers to integers. (The SVG's document also records its view box.)
    const { viewBox, ...rest } = JSON.parse(a.stdout) as { viewBox?: number[] };
    expect(viewBox).toHaveLength(4);
    expect(`${JSON.stringify(rest)}\n`).toBe(b.stdout);
    const out = cli(['outline', 'nested-groups.svg']);
    expect(out.stdout.trim()).toBe(contoursToPathData(parsePath('M80 10L80 -50L110 -50L110 10Z')));
  });

  test('a circle\'s outline lies on the circle (within the arc approximation, 2.7e-4 of r)', () => {
    const r = cli(['blend', 'circle.svg', 'circle.svg']);
    expect(r.status).toBe(0);
    const d = doc(r.stdout);
    for (const t of [0, 1]) {
      for (const c of frameContours(d, t)) {
        const p = c.points;
        for (let k = 0; k + 7 < p.length; k += 6) {
          for (const s of [0, 0.25, 0.5, 0.75]) {
            const u = 1 - s;
            const x = u * u * u * p[k] + 3 * u * u * s * p[k + 2] + 3 * u * s * s * p[k + 4] + s * s * s * p[k + 6];
            const y = u * u * u * p[k + 1] + 3 * u * u * s * p[k + 3] + 3 * u * s * s * p[k + 5] + s * s * s * p[k + 7];
            expect(Math.abs(Math.hypot(x - 50, y - 40) - 30)).toBeLessThan(30 * 2.7e-4 + 10 ** -d.options.precision);
          }
        }
      }
    }
  });

  test('basic shapes: rect rx/ry, circle, ellipse, polygon, polyline; <line> and fill="none" are skipped', () => {
    const out = cli(['outline', 'shapes.svg']);
    expect(out.status).toBe(0);
    const contours = parsePath(out.stdout);
    // rounded, ry-only, dot, oval, tri, wedge (closed: SVG fills a polyline as if closed).
    expect(contours.length).toBe(6);
    expect(contours.every((c) => c.closed)).toBe(true);
    const blended = cli(['blend', 'shapes.svg', 'shapes.svg']);
    expect(blended.status).toBe(0);
    expect(doc(blended.stdout).contours.length).toBe(6);
  });

  test('rect rx/ry: a missing radius equals the other, both clamped to half the size', () => {
    // ry="30" on a 40 × 40 rect: rx = ry = 30, clamped to 20: a circle of radius 20 about (100, 30).
    const out = cli(['outline', 'shapes.svg#ry-only']);
    expect(out.status).toBe(0);
    const [c] = parsePath(out.stdout);
    for (let k = 0; k < c.points.length; k += 6) {
      expect(Math.hypot(c.points[k] - 100, c.points[k + 1] - 30)).toBeCloseTo(20, 9);
    }
  });

  test('an ellipse under skewX(10) inside a translated group', () => {
    const out = cli(['outline', 'shapes.svg#oval']);
    const [c] = parsePath(out.stdout);
    const tan = Math.tan((10 * Math.PI) / 180);
    // The ellipse's rightmost point (70, 30) goes to (70 + tan·30, 30) under skewX, then + (0, 60).
    expect(c.points[0]).toBeCloseTo(70 + tan * 30, 9);
    expect(c.points[1]).toBeCloseTo(90, 9);
  });

  test('FILE.svg#id picks one element; a group pick takes its children; a stroke-only pick is its open curve', () => {
    const one = cli(['outline', 'shapes.svg#dot']);
    expect(parsePath(one.stdout).length).toBe(1);
    const group = cli(['outline', 'shapes.svg#all']);
    expect(parsePath(group.stdout).length).toBe(6);
    const stroke = cli(['outline', 'strokes-only.svg#check']);
    expect(stroke.status).toBe(0);
    const [c] = parsePath(stroke.stdout);
    expect(c.closed).toBe(false);
    const inDefs = cli(['outline', 'nested-groups.svg#template']);
    expect(inDefs.status).toBe(0);
    expect(parsePath(inDefs.stdout).length).toBe(1);
  });

  test('the plain reader maps a nested <svg> viewport and reports <style>, <use> and <text>, which it does not apply', () => {
    const r = readSvg(readFileSync(join(fixtures, 'nested-svg.svg'), 'utf8'), 'nested-svg.svg');
    expect(contoursToPathData(r.contours.map((c) => c.contour))).toBe(contoursToPathData(parsePath('M50 0H100V50H50Z')));
    expect(r.unsupported).toEqual(['style', 'use', 'text']);
    expect(r.warnings.join('\n')).toMatch(/nested-svg\.svg:2:3: <style> \(element 2\): CSS in <style> is not applied/);
    expect(r.warnings.join('\n')).toMatch(/nested-svg\.svg:5:3: <use> \(element 5\): <use> is not supported and was skipped/);
    expect(r.warnings.join('\n')).toMatch(/nested-svg\.svg:6:3: <text> \(element 6\): <text> is not supported/);
  });

  test('where the plain reader meets <style>, <use> or <text>, the file is read through resvg\'s normaliser: <use> expanded, hidden and unpainted shapes still skipped', () => {
    const r = cli(['outline', 'nested-svg.svg']);
    expect(r.status).toBe(0);
    expect(r.stderr).toMatch(/nested-svg\.svg: read through resvg's normaliser, which applied CSS in <style>, <use>, <text>/);
    const [viewport, used, ...text] = parsePath(r.stdout);
    // resvg computes in 32-bit floats: 5 decimals here.
    const box = (c: { points: readonly number[] }) => { const b = controlBounds(c.points); return [b.minX, b.minY, b.maxX, b.maxY]; };
    box(viewport).forEach((v, i) => expect(v).toBeCloseTo([50, 0, 100, 50][i], 4));
    box(used).forEach((v, i) => expect(v).toBeCloseTo([10, 0, 20, 10][i], 4));
    // The text's outlines depend on the fonts installed; the hidden square (y 80…90, x 0…10) is not there.
    expect(text.every((c) => !(box(c)[0] === 0 && box(c)[1] === 80))).toBe(true);
  });

  test('a sprite sheet (<symbol> and <use>) styled with CSS classes blends as a browser draws it', () => {
    const dir = tempDir();
    writeFileSync(join(dir, 'sprite.svg'), [
      '<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink" viewBox="0 0 24 24">',
      '<style>.off { fill: none } .on { fill: #123 }</style>',
      '<defs><symbol id="box" viewBox="0 0 10 10"><rect width="10" height="10"/></symbol></defs>',
      '<use xlink:href="#box" x="2" y="2" width="10" height="10"/>',
      '<circle class="on" cx="17" cy="17" r="4"/><rect class="off" x="0" y="20" width="4" height="4"/>',
      '</svg>',
    ].join(''));
    const r = cli(['outline', 'sprite.svg'], { cwd: dir });
    expect(r.status, r.stderr).toBe(0);
    const cs = parsePath(r.stdout);
    expect(cs).toHaveLength(2);
    const b0 = controlBounds(cs[0].points);
    expect([b0.minX, b0.minY, b0.maxX, b0.maxY].map((v) => Number(v.toFixed(4)))).toEqual([2, 2, 12, 12]);
    const b1 = controlBounds(cs[1].points);
    expect([b1.minX, b1.maxX].map((v) => Number(v.toFixed(4)))).toEqual([13, 21]);
    expect(cli(['blend', 'sprite.svg', 'sprite.svg'], { cwd: dir }).status).toBe(0);
  });

  test('a font glyph is the fixture\'s glyph: font.woff:G, U+0047, Tinos and Courier Prime', () => {
    const tinos = JSON.parse(readFileSync(join(fixtures, '../glyphs/tinos.json'), 'utf8')) as { glyphs: { char: string; d: string; advance: number }[] };
    const courier = JSON.parse(readFileSync(join(fixtures, '../glyphs/courier-prime.json'), 'utf8')) as { glyphs: { char: string; d: string; advance: number }[] };
    for (const [font, data, spec, ch] of [[tinosWoff, tinos, 'G', 'G'], [tinosWoff, tinos, 'U+0067', 'g'], [courierWoff, courier, 'u+41', 'A'], [courierWoff, courier, '8', '8']] as const) {
      const out = cli(['outline', `${font}:${spec}`]);
      expect(out.stderr).toBe('');
      expect(out.status).toBe(0);
      const expected = data.glyphs.find((g) => g.char === ch)!.d;
      expect(out.stdout.trim()).toBe(contoursToPathData(parsePath(expected)));
    }
    const b = cli(['blend', `${tinosWoff}:O`, `${courierWoff}:O`]);
    expect(b.status).toBe(0);
    const glyph = (font: { glyphs: { char: string; d: string; advance: number }[] }) => font.glyphs.find((g) => g.char === 'O')!;
    // The em box, as wide as the wider advance, recorded as the document's view box.
    const viewBox = [0, 0, Math.max(glyph(tinos).advance, glyph(courier).advance), 1000] as const;
    expect(b.stdout).toBe(`${JSON.stringify(blend(glyph(tinos).d, glyph(courier).d, { viewBox }))}\n`);
  });

  test('raw path data from stdin (--from-d -) and the document on stdout, or -o FILE', () => {
    const r = cli(['blend', '--from-d', '-', '--to-d', TRIANGLE], { input: 'M0 0H10V10H0Z' });
    expect(r.status).toBe(0);
    expect(r.stdout).toBe(`${JSON.stringify(blend('M0 0H10V10H0Z', TRIANGLE))}\n`);
    const dir = tempDir();
    const file = join(dir, 'sub/out.json');
    const w = cli(['blend', 'square.svg', 'triangle.svg', '-o', file]);
    expect(w.status).toBe(0);
    expect(w.stdout).toBe('');
    expect(decodeDocument(readFileSync(file, 'utf8')).contours.length).toBe(1);
    const dash = cli(['blend', 'square.svg', 'triangle.svg', '-o', '-']);
    expect(dash.stdout).toBe(readFileSync(file, 'utf8'));
  });

  test('an SVG document on stdin ("-")', () => {
    const r = cli(['blend', '-', 'triangle.svg'], { input: readFileSync(join(fixtures, 'square.svg'), 'utf8') });
    expect(r.status).toBe(0);
    expect(r.stdout).toBe(cli(['blend', 'square.svg', 'triangle.svg']).stdout);
  });

  test('every blend option is a flag and lands in the document', () => {
    const r = cli(['blend', 'square.svg', 'triangle.svg', '--stretch', '2', '--bend', '0.5', '--kink', '3', '--kink-exponent', '1.5',
      '--travel', '0', '--soft-knots', '0.1', '--max-run', '2', '--band', '0.5', '--path', 'intrinsic', '--precision', '5',
      '--anchor', '3,3:12,2', '--fill-rule', 'evenodd', '--vanish-span', '0.6', '--lean', '0.002', '--no-guard']);
    // The one warning: the document needs shapeblend/player/intrinsic (test/cli/intrinsic.test.ts).
    expect(r.stderr).toMatch(/^shapeblend: warning: the document: needs the intrinsic vertex path \(every contour, as asked\): [^\n]*\n$/);
    expect(r.status).toBe(0);
    expect(doc(r.stdout).options).toEqual({
      stretch: 2, bend: 0.5, kink: 3, kinkExponent: 1.5, travel: 0, softKnots: 0.1, maxRun: 2, band: 0.5, path: 'intrinsic',
      precision: 5, anchors: [{ from: [3, 3], to: [12, 2] }], guard: false, vanishSpan: 0.6, lean: 0.002,
    });
    expect(doc(r.stdout).quality).toBeUndefined();
    expect(doc(cli(['blend', 'square.svg', 'triangle.svg']).stdout).options.guard).toBe(true);
  });

  test('--fill-rule applies to raw path data; a negative anchor coordinate with --anchor=', () => {
    const r = cli(['blend', '--from-d', 'M-5 -5H5V5H-5Z', '--to-d', 'M-5 -5H5V5H-5Z', '--anchor=-5,-5:5,5', '--fill-rule', 'evenodd']);
    expect(r.status).toBe(0);
    expect(doc(r.stdout).options.anchors).toEqual([{ from: [-5, -5], to: [5, 5] }]);
  });

  test('--meta writes the viewBoxes and a box containing every frame', () => {
    const dir = tempDir();
    const r = cli(['blend', 'rect-transform.svg', 'ring.svg', '-o', join(dir, 'a.json'), '--meta', join(dir, 'a.meta.json')]);
    expect(r.status).toBe(0);
    const meta = JSON.parse(readFileSync(join(dir, 'a.meta.json'), 'utf8'));
    expect(meta).toMatchObject({
      format: 'shapeblend-meta', version: 1, document: join(dir, 'a.json'),
      from: { input: 'rect-transform.svg', viewBox: [0, 0, 64, 80] }, to: { input: 'ring.svg', viewBox: [0, 0, 24, 24] },
    });
    const [x, y, w, h] = meta.bounds as number[];
    const d = doc(readFileSync(join(dir, 'a.json'), 'utf8'));
    for (const t of [0, 0.3, 0.7, 1]) {
      for (const c of frameContours(d, t)) {
        for (let k = 0; k < c.points.length; k += 2) {
          expect(c.points[k]).toBeGreaterThanOrEqual(x - 1e-9);
          expect(c.points[k]).toBeLessThanOrEqual(x + w + 1e-9);
          expect(c.points[k + 1]).toBeGreaterThanOrEqual(y - 1e-9);
          expect(c.points[k + 1]).toBeLessThanOrEqual(y + h + 1e-9);
        }
      }
    }
  });

  test('a contour inside another element that the blend makes a hole is flagged (the SVG paints it)', () => {
    const r = cli(['blend', 'overlap-reversed.svg', 'square.svg']);
    expect(r.status).toBe(0);
    expect(r.stderr).toMatch(/warning: overlap-reversed\.svg:4:3: <path id="spot"> \(element 3\): a contour lies inside <rect> \(element 2\) and winds against it/);
    expect(cli(['blend', 'overlap-reversed.svg', 'square.svg', '--quiet']).stderr).toBe('');
    // A circle on a rect winds the same way (SVG draws both clockwise): painted by both, no hole, no warning.
    expect(cli(['blend', 'overlap.svg', 'square.svg']).stderr).toBe('');
    // One nonzero path whose inner square winds like the outer one: painted, and the blend agrees.
    expect(cli(['blend', '--from-d', 'M0 0H10V10H0Z M2 2H8V8H2Z', '--to-d', 'M0 0H10V10H0Z']).stderr).toBe('');
    expect(cli(['blend', '--from-d', 'M0 0H10V10H0Z M2 2H8V8H2Z', '--to-d', 'M0 0H10V10H0Z', '--fill-rule', 'evenodd']).stderr).toBe('');
    expect(cli(['blend', '--from-d', 'M0 0H10V10H0Z M2 2V8H8V2Z', '--to-d', 'M0 0H10V10H0Z']).stderr).toBe('');
    expect(existsSync(join(fixtures, 'out'))).toBe(false);
  });

});

describe('icons from sets of different sizes', () => {
  /** Control box of one end of every contour. */
  const box = (d: BlendDocumentV1, end: 'from' | 'to') => {
    const p = d.contours.flatMap((c) => c[end].points);
    const xs = p.filter((_, i) => i % 2 === 0), ys = p.filter((_, i) => i % 2 === 1);
    return [Math.min(...xs), Math.min(...ys), Math.max(...xs), Math.max(...ys)];
  };

  test('TO\'s viewBox is mapped onto FROM\'s (uniform scale, centred), unless --raw-coordinates', () => {
    const dir = tempDir();
    // A 512-unit icon (as Font Awesome's) and a 24-unit one (as Heroicons'), the second wider than tall.
    writeFileSync(join(dir, 'big.svg'), '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 512 512"><path d="M0 0H512V512H0Z"/></svg>');
    writeFileSync(join(dir, 'small.svg'), '<svg xmlns="http://www.w3.org/2000/svg" viewBox="2 0 24 12"><path d="M2 0H26V12H2Z"/></svg>');
    const mappedDoc = doc(cli(['blend', 'big.svg', 'small.svg'], { cwd: dir }).stdout);
    // 24 × 12 fitted into 512 × 512: scale 512/24, centred vertically.
    const b = box(mappedDoc, 'to');
    expect(b[0]).toBeCloseTo(0, 2);
    expect(b[2]).toBeCloseTo(512, 2);
    expect(b[1]).toBeCloseTo(128, 2);
    expect(b[3]).toBeCloseTo(384, 2);
    expect(box(mappedDoc, 'from')).toEqual([0, 0, 512, 512]);
    const raw = doc(cli(['blend', 'big.svg', 'small.svg', '--raw-coordinates'], { cwd: dir }).stdout);
    expect(box(raw, 'to')).toEqual([2, 0, 26, 12]);
  });

  test('a batch entry maps the same way, and "rawCoordinates": true keeps the files\' coordinates', () => {
    const dir = tempDir();
    writeFileSync(join(dir, 'big.svg'), '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 512 512"><path d="M0 0H512V512H0Z"/></svg>');
    writeFileSync(join(dir, 'small.svg'), '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 24 24"><path d="M0 0H24V24H0Z"/></svg>');
    writeFileSync(join(dir, 'm.json'), JSON.stringify([
      { from: 'big.svg', to: 'small.svg', out: 'a.json' },
      { from: 'big.svg', to: 'small.svg', out: 'b.json', rawCoordinates: true },
    ]));
    expect(cli(['batch', 'm.json', '--jobs', '1'], { cwd: dir }).status).toBe(0);
    expect(box(doc(readFileSync(join(dir, 'a.json'), 'utf8')), 'to')).toEqual([0, 0, 512, 512]);
    expect(box(doc(readFileSync(join(dir, 'b.json'), 'utf8')), 'to')).toEqual([0, 0, 24, 24]);
  });
});

describe('stroke icons from whole files', () => {
  const lucide = (name: string) => join(root, 'node_modules/lucide-static/icons', `${name}.svg`);
  const tablerOutline = (name: string) => join(root, 'node_modules/@tabler/icons/icons/outline', `${name}.svg`);
  const feather = (name: string) => join(root, 'node_modules/feather-icons/dist/icons', `${name}.svg`);

  test('Lucide, Tabler outline and Feather files blend as centre lines: exit 0, paint "stroke", open lines open, exact ends', () => {
    let cut = 0;
    for (const [a, b] of [[lucide('circle-check'), lucide('circle-x')], [tablerOutline('player-play'), tablerOutline('player-pause')], [feather('plus'), feather('x')], [lucide('sun'), lucide('moon')]]) {
      const r = cli(['blend', a, b]);
      expect(r.status, r.stderr).toBe(0);
      // decodeDocument rejects any number that is not finite (JSON writes NaN as null).
      const d = doc(r.stdout);
      expect(d.options.paint).toBe('stroke');
      // t = 0 is the first file's centre lines: every line drawn, each where its source is; a
      // line parted at corners (docs/design.md §6.5) is drawn by its parts, open lines as long
      // as it is.
      const outline = cli(['outline', a]);
      const input = parsePath(outline.stdout);
      const live = d.contours.filter((c) => c.source.from !== null);
      expect(new Set(live.map((c) => c.source.from))).toEqual(new Set(input.map((_, k) => k)));
      const length = (x: CubicContour) => { const v = flattenContour(x, 1e-4).vertices; let l = 0; for (let i = 2; i < v.length; i += 2) l += Math.hypot(v[i] - v[i - 2], v[i + 1] - v[i - 1]); return l; };
      const parted = new Set(live.filter((c, k) => live.findIndex((o) => o.source.from === c.source.from) !== k).map((c) => c.source.from!));
      for (const k of parted) {
        const parts = live.filter((c) => c.source.from === k).map((c) => frameContours({ ...d, contours: [c] }, 0)[0]);
        expect(parts.every((x) => !x.closed)).toBe(true);
        expect(parts.reduce((l, x) => l + length(x), 0)).toBeCloseTo(length(input[k]), 1);
      }
      for (const c of live.filter((x) => !parted.has(x.source.from!))) {
        const got = frameContours({ ...d, contours: [c] }, 0)[0];
        const want = input[c.source.from!];
        // A closed line paired with an open one is drawn open, cut where it is paired: its two
        // ends then meet (docs/design.md §6.5). Otherwise it keeps its closedness.
        if (want.closed && !got.closed) expect(Math.hypot(got.points[0] - got.points.at(-2)!, got.points[1] - got.points.at(-1)!)).toBeLessThan(1e-2);
        else expect(got.closed).toBe(want.closed);
        // Same curve: an open line keeps its end points; a closed one (re-cut at another seam)
        // its area and box; both their length, to the document's 3 decimals.
        expect(length(got)).toBeCloseTo(length(want), 1);
        if (want.closed) {
          expect(Math.abs(signedArea({ ...got, closed: true }))).toBeCloseTo(Math.abs(signedArea(want)), 0);
          expect(controlBounds(got.points).minX).toBeCloseTo(controlBounds(want.points).minX, 2);
        } else {
          const n = got.points.length, m = want.points.length;
          const ends = (p: readonly number[], k: number) => [p[0], p[1], p[k - 2], p[k - 1]];
          const [g, w] = [ends(got.points, n), ends(want.points, m)];
          const reversed = [w[2], w[3], w[0], w[1]];
          const near = (a: number[], b: number[]) => a.every((v, i) => Math.abs(v - b[i]) < 1e-2);
          expect(near(g, w) || near(g, reversed)).toBe(true);
        }
        if (want.closed && !got.closed) cut++;
      }
    }
    expect(cut).toBeGreaterThan(0); // Lucide's circle pairs with an open line of circle-x, the sun's with the open moon
  });

  test('the document records the files\' strokes: width per end (in FROM\'s frame), caps and joins', () => {
    const r = cli(['blend', lucide('sun'), join(root, 'node_modules/heroicons/24/outline/moon.svg')]);
    expect(r.status, r.stderr).toBe(0);
    expect(doc(r.stdout).stroke).toEqual({ width: [2, 1.5], cap: 'round', join: 'round' });
    const dir = tempDir();
    // A 48-unit stroke icon with width 4 drawn in a 24-unit one's frame: width 2 there.
    writeFileSync(join(dir, 'big.svg'), '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 48 48" fill="none" stroke="#000" stroke-width="4" stroke-linecap="square"><path d="M4 4L44 44"/></svg>');
    const m = doc(cli(['blend', lucide('minus'), 'big.svg'], { cwd: dir }).stdout);
    expect(m.stroke).toEqual({ width: [2, 2], cap: 'round', join: 'round' });
    const g = doc(cli(['blend', 'big.svg', lucide('minus')], { cwd: dir }).stdout);
    expect(g.stroke).toEqual({ width: [4, 4], cap: 'square', join: 'miter' });
  });

  test('a file with filled shapes is a fill (its stroke-only shapes skipped, warned); mixing a stroke file with a fill is a typed error', () => {
    const dir = tempDir();
    writeFileSync(join(dir, 'both.svg'), '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 24 24"><rect width="10" height="10"/><path d="M12 12L20 20" fill="none" stroke="black"/></svg>');
    const r = cli(['blend', 'both.svg', 'both.svg'], { cwd: dir });
    expect(r.status).toBe(0);
    expect(r.stderr).toMatch(/both\.svg: 1 stroke-only shape element was skipped: a file with filled shapes is blended as a fill/);
    expect(doc(r.stdout).contours).toHaveLength(1);
    const mixed = cli(['blend', lucide('circle'), 'both.svg'], { cwd: dir });
    expect(mixed.status).toBe(2);
    expect(mixed.stderr).toMatch(/circle\.svg is drawn with strokes \(no filled shape\) and both\.svg with fills/);
    expect(cli(['blend', lucide('circle'), 'both.svg', '--paint', 'fill'], { cwd: dir }).status).toBe(0);
  });
});
