// `shapeblend inspect` and `shapeblend render`, run as the built CLI.
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { beforeAll, describe, expect, test } from 'vitest';
import { XMLParser } from 'fast-xml-parser';
import { analyzeBlend } from '../../src/analyze/index.js';
import { blend } from '../../src/blend/blend.js';
import { decodeDocument } from '../../src/format/decode.js';
import { pathAt } from '../../src/player/path-at.js';
import { inkLabel } from '../../src/cli/render/contact-sheet.js';
import { cli, ensureBuilt, tempDir } from './run-cli.js';

let dir = '';
let ringToSquare = '';
let squareToRing = '';

beforeAll(() => {
  ensureBuilt();
  dir = tempDir();
  ringToSquare = join(dir, 'ring-square.json');
  squareToRing = join(dir, 'square-ring.json');
  expect(cli(['blend', 'ring.svg', 'square.svg', '-o', ringToSquare]).status).toBe(0);
  expect(cli(['blend', 'square.svg', 'ring.svg', '-o', squareToRing]).status).toBe(0);
}, 120_000);

describe('shapeblend inspect DOC.json', () => {
  test('--json: contours with source indices, depth, closed, appear/vanish, knot counts, work, quality', () => {
    const r = cli(['inspect', ringToSquare, '--json']);
    expect(r.status).toBe(0);
    const report = JSON.parse(r.stdout);
    const doc = decodeDocument(readFileSync(ringToSquare, 'utf8'));
    expect(report.counts).toEqual({ pairs: 2, matched: 1, vanishes: 1, appears: 0, still: 0 });
    expect(report.contours.map((c: { kind: string; depth: number; closed: boolean; event: string; source: unknown }) => [c.kind, c.depth, c.closed, c.event, c.source])).toEqual([
      ['outline', 0, true, 'matched', { from: 0, to: 0 }],
      ['hole', 1, true, 'vanishes', { from: 1, to: null }],
    ]);
    // The vanishing hole's time window, and [0, 1] for the matched outline.
    expect(report.contours.map((c: { time: unknown }) => c.time)).toEqual([[0, 1], [0, 0.3]]);
    report.contours.forEach((c: { knots: number; controlPoints: number; work: unknown }, i: number) => {
      expect(c.knots).toBe(doc.contours[i].from.knots.length);
      expect(c.controlPoints).toBe(doc.contours[i].from.points.length / 2);
      expect(c.work).toEqual(doc.contours[i].work);
    });
    expect(report.work).toEqual(doc.work);
    expect(report.guard).toEqual(doc.quality ?? null);
    const q = analyzeBlend(doc);
    expect(report.quality).toMatchObject({ frames: 19, clean: q.clean, holesKeepWinding: q.holesKeepWinding, minAreaRatio: q.minAreaRatio });
    expect(report.quality.perFrame.map((f: { t: number }) => f.t)).toEqual(q.frames.map((f) => f.t));
    // The rule judged, and the ink per document and per frame (analyzeBlend's figures).
    expect(report.quality).toMatchObject({ fillRule: 'nonzero', overlaps: q.overlaps });
    expect(report.quality.ink).toMatchObject({ fillRule: 'nonzero', sharedApplies: q.ink!.sharedApplies, minSharedKept: q.ink!.minSharedKept, lineLike: q.ink!.lineLike });
    expect(report.quality.perFrame.map((f: { sharedKept: number }) => f.sharedKept)).toEqual(q.ink!.frames.map((f) => f.sharedKept));
  });

  test('a contour that grows from a point "appears"; --frames N samples N frames', () => {
    const report = JSON.parse(cli(['inspect', squareToRing, '--json', '--frames', '3']).stdout);
    expect(report.contours[1]).toMatchObject({ kind: 'hole', event: 'appears', source: { from: null, to: 1 } });
    expect(report.quality.perFrame.map((f: { t: number }) => f.t)).toEqual([0.25, 0.5, 0.75]);
    expect(report.quality.ink).toMatchObject({ countersArea: 0, countersApply: false, minCountersKept: 1 });
    expect(report.quality.perFrame.every((f: { countersKept: number }) => f.countersKept === 1)).toBe(true);
  });

  test('the text report names the pairing, the work and the quality check; reads stdin', () => {
    const r = cli(['inspect', '-'], { input: readFileSync(ringToSquare, 'utf8') });
    expect(r.status).toBe(0);
    expect(r.stdout).toMatch(/^<stdin>: format shapeblend 1, written by shapeblend \d/);
    expect(r.stdout).toMatch(/contours: 2 pairs \(1 matched, 1 vanish, 0 appear\)/);
    expect(r.stdout).toMatch(/\n {2}1 {2}hole +1 +closed +1 → · +vanishes +linear +0–0\.3 +\d+/);
    expect(r.stdout).toMatch(/vanishSpan 0\.3/);
    expect(r.stdout).toMatch(/quality: 19 frames, t = 0\.05 … 0\.95/);
    expect(r.stdout).toMatch(/holes stay holes: yes/);
    expect(r.stdout).toMatch(/\nguard: (the least-work blend passed|kept|no alternative passed)/);
    expect(r.stdout).toMatch(/smallest area: +\d/);
    expect(r.stdout).toMatch(/clean: +(yes|no): .*judged under nonzero/);
    expect(r.stdout).toMatch(/\n {2}shared ink: +(\d[\d.]* % kept at least, at t = 0\.\d+|n\/a)/);
    expect(r.stdout).toMatch(/\n {2}line weight: +(drifts at most|n\/a)/);
    // A ring's hole closes into a square: the ends enclose no space in common.
    expect(r.stdout).toMatch(/\n {2}counters: +n\/a: the ends enclose 0 units² in common/);
  });

  test('a damaged document is bad input, named by its JSON path (exit 2)', () => {
    const doc = JSON.parse(readFileSync(ringToSquare, 'utf8'));
    doc.contours[1].to.knots[5] = 'x';
    const bad = join(dir, 'bad.json');
    writeFileSync(bad, JSON.stringify(doc));
    const r = cli(['inspect', bad]);
    expect(r.status).toBe(2);
    expect(r.stderr).toMatch(/^shapeblend: error \[format-bad-value\]: .*bad\.json: \$\.contours\[1\]\.to\.knots\[5\]/);
    const notJson = cli(['inspect', '-'], { input: '{"format":' });
    expect(notJson.status).toBe(2);
    expect(notJson.stderr).toMatch(/\[format-not-json\]: <stdin>: \$/);
  });
});

describe('shapeblend render DOC.json -o SHEET', () => {
  const parser = new XMLParser({ ignoreAttributes: false, attributeNamePrefix: '' });

  test('an SVG contact sheet: N frames side by side, each the player\'s frame at t = k/(N − 1)', () => {
    const out = join(dir, 'sheet.svg');
    const r = cli(['render', ringToSquare, '-o', out, '--frames', '4', '--size', '100']);
    expect(r.status).toBe(0);
    const text = readFileSync(out, 'utf8');
    const svg = parser.parse(text).svg;
    expect(svg.width).toBe('400');
    const doc = decodeDocument(readFileSync(ringToSquare, 'utf8'));
    const frames = [...text.matchAll(/<path d="([^"]*)" fill="#1f2937"/g)].map((m) => m[1]);
    expect(frames).toEqual([0, 1 / 3, 2 / 3, 1].map((t) => pathAt(doc, t)));
    expect([...text.matchAll(/>t = ([\d.]+)</g)].map((m) => m[1])).toEqual(['0', '0.333', '0.667', '1']);
    // The pair labelled with its ink (the same figures as analyzeBlend's), in the strip and the <desc>.
    const ink = analyzeBlend(doc).ink!;
    const label = text.match(/<desc>([^<]*)<\/desc>/)![1];
    expect(label).toBe(inkLabel(ink).replace(/&/g, '&amp;'));
    expect(label).toMatch(ink.sharedApplies ? /^shared ink kept ≥ [\d.]+ %/ : /^shared ink n\/a/);
    expect(text).toContain(`>${label}</text>`);
  });

  test('a stroked document renders as strokes: no fill, the width at each frame\'s t, its caps and joins', () => {
    const d = blend('M0 0L10 0', 'M0 0Q10 0 10 10', { paint: 'stroke', stroke: { width: [2, 1], cap: 'square', join: 'bevel' } });
    const file = join(dir, 'stroked.json');
    writeFileSync(file, JSON.stringify(d));
    const r = cli(['render', file, '-o', '-', '--frames', '3']);
    expect(r.status).toBe(0);
    const frames = [...r.stdout.matchAll(/<path d="([^"]*)" fill="none" stroke="#1f2937" stroke-width="([\d.]+)" stroke-linecap="square" stroke-linejoin="bevel"\/>/g)];
    expect(frames.map((m) => m[1])).toEqual([0, 0.5, 1].map((t) => pathAt(d, t)));
    expect(frames.map((m) => Number(m[2]))).toEqual([2, 1.5, 1]);
  });

  test('--lines adds the correspondence panel; -o - writes SVG to stdout; --columns wraps', () => {
    const r = cli(['render', ringToSquare, '-o', '-', '--lines', '--frames', '3', '--columns', '2', '--size', '50']);
    expect(r.status).toBe(0);
    expect(r.stdout.startsWith('<svg')).toBe(true);
    expect(r.stdout).toContain('>correspondence<');
    const svg = parser.parse(r.stdout).svg;
    // Two rows of panels and their labels, then the strip with the pair's ink.
    expect([svg.width, svg.height]).toEqual(['100', String(2 * (50 + 22) + 22)]);
  });

  test('PNG through @resvg/resvg-js: a real PNG of the sheet\'s size times --scale', () => {
    const out = join(dir, 'sheet.png');
    const r = cli(['render', ringToSquare, '-o', out, '--frames', '3', '--size', '80', '--scale', '2']);
    expect(r.stderr).toBe('');
    expect(r.status).toBe(0);
    const png = readFileSync(out);
    expect([...png.subarray(0, 8)]).toEqual([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
    expect([png.readUInt32BE(16), png.readUInt32BE(20)]).toEqual([3 * 80 * 2, (80 + 22 + 22) * 2]); // panels, labels, the ink strip
  });

  test('usage mistakes exit 1: no -o, --frames out of range, a bad colour', () => {
    expect(cli(['render', ringToSquare]).status).toBe(1);
    expect(cli(['render', ringToSquare, '-o', '-', '--frames', '1']).stderr).toMatch(/--frames "1": expected an integer from 2 to 60/);
    expect(cli(['render', ringToSquare, '-o', '-', '--fill', 'url(#x)']).status).toBe(1);
  });
});
