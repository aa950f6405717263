// Centre lines of filled bands (src/analyze/centre-lines.ts): closed forms (a bar, a ring, a
// plus, a chevron), a round trip (lines stroked and outlined by Clipper, read back, stroked
// again: the same ink), real outlined icons of five sets, and what is not a band.
import fc from 'fast-check';
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { describe, expect, test } from 'vitest';
import { centreLines, centreLineStyles, MIN_SPREAD_FIDELITY, SCREEN_MARGIN, screenAndFitted, stagedCentreLines } from '../../src/analyze/centre-lines.js';
import { fillEdges, inkPolylines, overlapArea, scanEdges, strokeEdges, type InkStroke } from '../../src/analyze/ink-raster.js';
import { readSvg } from '../../src/cli/input/read-svg.js';
import type { CubicContour } from '../../src/shape/types.js';
import { parsePath } from '../../src/svg/parse-path.js';
import { outlineOfStroke } from '../helpers/stroke-outline.js';

fc.configureGlobal({ seed: 20261224, numRuns: 40 });

const fill = (d: string) => parsePath(d, { closeSubpaths: true });
const rect = (x: number, y: number, w: number, h: number) => `M${x} ${y}H${x + w}V${y + h}H${x}Z`;
/** A circle of radius r about (cx, cy), four arcs; `ccw` reverses it (a hole under nonzero). */
const circle = (cx: number, cy: number, r: number, ccw = false) => (ccw
  ? `M${cx + r} ${cy}A${r} ${r} 0 0 0 ${cx} ${cy - r}A${r} ${r} 0 0 0 ${cx - r} ${cy}A${r} ${r} 0 0 0 ${cx} ${cy + r}A${r} ${r} 0 0 0 ${cx + r} ${cy}Z`
  : `M${cx + r} ${cy}A${r} ${r} 0 0 1 ${cx} ${cy + r}A${r} ${r} 0 0 1 ${cx - r} ${cy}A${r} ${r} 0 0 1 ${cx} ${cy - r}A${r} ${r} 0 0 1 ${cx + r} ${cy}Z`);

/** Every on-curve and control point of the lines. */
const pointsOf = (lines: readonly CubicContour[]) => lines.flatMap((c) => Array.from({ length: c.points.length / 2 }, (_, i) => [c.points[2 * i], c.points[2 * i + 1]] as const));
/** The end points of an open line. */
const endsOf = (c: CubicContour) => [[c.points[0], c.points[1]], [c.points[c.points.length - 2], c.points[c.points.length - 1]]] as const;

/**
 * |S ∩ F| / |S ∪ F| of lines stroked at `width` and the filled `outline`, judged here on a finer
 * lattice than centreLines judges on (an oracle of its own fidelity figure).
 */
function repaint(outline: readonly CubicContour[], lines: readonly CubicContour[], width: number, style: InkStroke, rule: 'nonzero' | 'evenodd' = 'nonzero'): number {
  const box = pointsOf(outline);
  const xs = box.map((p) => p[0]), ys = box.map((p) => p[1]);
  const size = Math.max(Math.max(...xs) - Math.min(...xs), Math.max(...ys) - Math.min(...ys)) + 2 * width;
  const h = size / 1024;
  const lattice = { ox: Math.min(...xs) - width, oy: Math.min(...ys) - width, h };
  const f = scanEdges(fillEdges(inkPolylines(outline, h / 8)), lattice, 0, 1026, rule, false, 1e-9);
  const s = scanEdges(strokeEdges(inkPolylines(lines, h / 8), width / 2, style, true), lattice, 0, 1026, 'nonzero', false, 1e-9);
  const both = overlapArea(f, s, h);
  return both / (f.area + s.area - both);
}

describe('closed forms', () => {
  test('a 600 × 60 bar: one straight line along its axis, width 60, its caps repainting the ends', () => {
    const c = centreLines(fill(rect(100, 200, 600, 60)), 'nonzero')!;
    expect(c.lines).toHaveLength(1);
    expect(c.width).toBeCloseTo(60, 1);
    for (const [, y] of pointsOf(c.lines)) expect(Math.abs(y - 230)).toBeLessThan(0.6);
    // The line's reach: its ends plus the cap's (half a width for square and round caps).
    const reach = c.cap === 'butt' ? 0 : 30;
    const xs = endsOf(c.lines[0]).map((p) => p[0]).sort((a, b) => a - b);
    expect(xs[0] - reach).toBeCloseTo(100, 0);
    expect(xs[1] + reach).toBeCloseTo(700, 0);
    expect(c.fidelity).toBeGreaterThan(0.99);
    expect(repaint(fill(rect(100, 200, 600, 60)), c.lines, c.width, c)).toBeGreaterThan(0.99);
  });

  test('a ring of radii 240 and 300: one closed line on the circle of radius 270, width 60', () => {
    const ring = fill(`${circle(500, 500, 300)} ${circle(500, 500, 240, true)}`);
    const c = centreLines(ring, 'nonzero')!;
    expect(c.lines).toHaveLength(1);
    expect(c.lines[0].closed).toBe(true);
    expect(c.width).toBeCloseTo(60, 0);
    // On-curve points (every third point) lie on the middle circle.
    const p = c.lines[0].points;
    for (let i = 0; i < p.length; i += 6) expect(Math.abs(Math.hypot(p[i] - 500, p[i + 1] - 500) - 270)).toBeLessThan(1.5);
    expect(repaint(ring, c.lines, c.width, c)).toBeGreaterThan(0.98);
  });

  test('a plus drawn as one outline: two straight lines through its junction', () => {
    const plus = fill('M470 100H530V470H900V530H530V900H470V530H100V470H470Z');
    const c = centreLines(plus, 'nonzero')!;
    expect(c.lines).toHaveLength(2);
    for (const line of c.lines) {
      const pts = pointsOf([line]);
      const horizontal = pts.every(([, y]) => Math.abs(y - 500) < 1), vertical = pts.every(([x]) => Math.abs(x - 500) < 1);
      expect(horizontal || vertical).toBe(true);
    }
    expect(c.fidelity).toBeGreaterThan(0.99);
  });

  test('a bar and a dot 2½ widths across: the dot is drawn as rings about its centre that paint the disc', () => {
    const shape = fill(`${rect(100, 200, 600, 60)} ${circle(850, 230, 75)}`);
    const c = centreLines(shape, 'nonzero')!;
    expect(c.width).toBeCloseTo(60, 0);
    // The bar's line, and two rings: radius 75 − 30 = 45 (paints 15 … 75) and one at the middle.
    expect(c.lines).toHaveLength(3);
    const rings = c.lines.filter((l) => l.closed);
    expect(rings).toHaveLength(2);
    for (const r of rings) {
      const p = r.points;
      // On-curve points (every third point) on circles of radius at most 45.
      for (let i = 0; i < p.length; i += 6) expect(Math.hypot(p[i] - 850, p[i + 1] - 230)).toBeLessThan(45.5);
    }
    expect(c.fidelity).toBeGreaterThan(0.98);
    expect(repaint(shape, c.lines, c.width, c)).toBeGreaterThan(0.98);
  });

  test('a chevron with a mitred corner: one line that turns at the corner, mitred', () => {
    // Arms 60 wide at ±45° from (100, 300) down to (500, 700) and up to (900, 300), butt ends.
    const v = outlineOfStroke([[[100, 300], [500, 700], [900, 300]]], 60, { cap: 'butt', join: 'miter' });
    const styles = centreLineStyles(v, 'nonzero')!;
    const c = styles[0];
    expect(c.lines).toHaveLength(1);
    expect(c.join).toBe('miter');
    expect(c.fidelity).toBeGreaterThan(0.98);
    // The corner: some on-curve point within a twentieth of the width of (500, 700).
    const p = c.lines[0].points;
    let nearest = Infinity;
    for (let i = 0; i < p.length; i += 6) nearest = Math.min(nearest, Math.hypot(p[i] - 500, p[i + 1] - 700));
    expect(nearest).toBeLessThan(3);
    // Round joins repaint a mitred corner less well.
    expect(styles.find((s) => s.join === 'round' && s.cap === 'butt')!.fidelity).toBeLessThan(c.fidelity);
  });
});

describe('round trip: lines stroked, outlined, read back and stroked again paint the same ink', () => {
  const styles: InkStroke[] = [{ cap: 'butt', join: 'miter' }, { cap: 'round', join: 'round' }, { cap: 'square', join: 'miter' }];
  test('random open lines of one to three corners, every style (seeded)', () => {
    const line = fc.record({
      x: fc.double({ min: 200, max: 400, noNaN: true }), y: fc.double({ min: 200, max: 400, noNaN: true }),
      heading: fc.double({ min: 0, max: 2 * Math.PI, noNaN: true }),
      // Legs of 5 to 9 widths, turns of 20° to 110° alternately left and right (a zigzag: no leg crosses another).
      legs: fc.array(fc.double({ min: 5, max: 9, noNaN: true }), { minLength: 2, maxLength: 4 }),
      turn: fc.double({ min: (20 * Math.PI) / 180, max: (110 * Math.PI) / 180, noNaN: true }),
    });
    fc.assert(fc.property(line, fc.integer({ min: 0, max: 2 }), fc.double({ min: 30, max: 70, noNaN: true }), (l, si, w) => {
      const pts: [number, number][] = [[l.x, l.y]];
      let a = l.heading;
      for (const leg of l.legs) {
        const [x, y] = pts[pts.length - 1];
        pts.push([x + leg * w * Math.cos(a), y + leg * w * Math.sin(a)]);
        a += pts.length % 2 === 0 ? l.turn : -l.turn;
      }
      const style = styles[si];
      const outline = outlineOfStroke([pts], w, style);
      const c = centreLines(outline, 'nonzero');
      expect(c).not.toBeNull();
      expect(Math.abs(c!.width / w - 1)).toBeLessThan(0.02);
      expect(c!.fidelity).toBeGreaterThan(0.97);
      // The figure centreLines reports agrees with a finer judge.
      expect(Math.abs(repaint(outline, c!.lines, c!.width, c!) - c!.fidelity)).toBeLessThan(0.02);
    }));
  });
});

const nodeRequire = createRequire(import.meta.url);
/** An icon file's filled contours, read as the command line reads it, and their fill rule (these files have one path each). */
function iconOf(file: string): { contours: CubicContour[]; rule: 'nonzero' | 'evenodd' } {
  const read = readSvg(readFileSync(nodeRequire.resolve(file), 'utf8'), file).contours;
  return { contours: read.map((c) => c.contour), rule: read.some((c) => c.fillRule === 'evenodd') ? 'evenodd' : 'nonzero' };
}

describe('real line icons drawn as filled outlines', () => {
  const outlined = [
    '@carbon/icons/svg/32/locked.svg', '@carbon/icons/svg/32/notification.svg', '@carbon/icons/svg/32/bicycle.svg', '@carbon/icons/svg/32/wifi.svg',
    '@fluentui/svg-icons/icons/chevron_down_24_regular.svg', '@fluentui/svg-icons/icons/animal_cat_24_regular.svg', '@fluentui/svg-icons/icons/mic_24_regular.svg',
    '@material-symbols/svg-400/outlined/folder.svg', '@material-symbols/svg-400/outlined/menu.svg', '@material-symbols/svg-400/outlined/cloud.svg',
    // A keyhole dot, an island in the lock's body.
    '@material-symbols/svg-400/outlined/lock.svg',
    '@coreui/icons/svg/free/cil-envelope-open.svg', '@coreui/icons/svg/free/cil-check.svg',
    'bootstrap-icons/icons/sun.svg', 'bootstrap-icons/icons/unlock.svg',
  ];
  test.each(outlined)('%s repaints to within 5 %', (file) => {
    const { contours, rule } = iconOf(file);
    const c = centreLines(contours, rule)!;
    expect(c.fidelity).toBeGreaterThanOrEqual(0.95);
    for (const [x, y] of pointsOf(c.lines)) expect(Number.isFinite(x) && Number.isFinite(y)).toBe(true);
    expect(repaint(contours, c.lines, c.width, c, rule)).toBeGreaterThanOrEqual(0.94);
  });

  test('what is not bands of one width repaints poorly: a filled disc, a solid icon, a filled shape beside the lines', () => {
    const disc = centreLines(fill(circle(500, 500, 300)), 'nonzero');
    expect(disc === null || disc.fidelity < 0.9).toBe(true);
    const bell = iconOf('@mdi/svg/svg/bell.svg');
    const solid = centreLines(bell.contours, bell.rule);
    expect(solid === null || solid.fidelity < 0.95).toBe(true);
    // Material Symbols' videocam has a filled lens, a triangle no stroke of the lines' width draws.
    const cam = iconOf('@material-symbols/svg-400/outlined/videocam.svg');
    expect(centreLines(cam.contours, cam.rule)!.fidelity).toBeLessThan(0.95);
  });
});

describe('the screen before the fits (centreLineStyles with atLeast)', () => {
  // Bands of five sets, solid silhouettes, and glyphs of a monoline and a serif face.
  const glyphs = (f: string) => JSON.parse(readFileSync(`test/fixtures/glyphs/${f}`, 'utf8')).glyphs as Array<{ char: string; d: string }>;
  const shapes: Array<[string, CubicContour[], 'nonzero' | 'evenodd']> = [
    ...['@carbon/icons/svg/32/bicycle.svg', '@fluentui/svg-icons/icons/animal_cat_24_regular.svg', '@material-symbols/svg-400/outlined/lock.svg',
      '@coreui/icons/svg/free/cil-envelope-open.svg', 'bootstrap-icons/icons/sun.svg', '@mdi/svg/svg/bell.svg', '@mdi/svg/svg/cat.svg',
      '@fortawesome/fontawesome-free/svgs/solid/kiwi-bird.svg', '@tabler/icons/filled/spider.svg', 'heroicons/24/solid/key.svg',
      '@material-symbols/svg-400/outlined/videocam.svg'].map((f) => { const i = iconOf(f); return [f, i.contours, i.rule] as [string, CubicContour[], 'nonzero' | 'evenodd']; }),
    ...['a', 'g', 'N', '8'].flatMap((ch) => [['courier-prime.json', ch], ['tinos.json', ch]] as const).map(([f, ch]) => [`${f} ${ch}`, fill(glyphs(f).find((g) => g.char === ch)!.d), 'nonzero'] as [string, CubicContour[], 'nonzero']),
  ];
  test.each(shapes)('%s: the unfitted lines repaint within half the margin of the fitted ones, and the screen refuses only what the fits would', (_, contours, rule) => {
    const r = screenAndFitted(contours, rule)!;
    expect(r).not.toBeNull();
    expect(Math.abs(r.fitted - r.screen)).toBeLessThan(SCREEN_MARGIN / 2);
    const full = centreLineStyles(contours, rule)!;
    const screened = centreLineStyles(contours, rule, 0.95);
    if (screened === null) expect(full[0].fidelity).toBeLessThan(0.95);
    else expect(screened).toEqual(full);
    // Where the fitted lines repaint it well, the screen lets them through, whatever atLeast up to their own fidelity.
    if (full[0].fidelity >= 0.95) expect(centreLineStyles(contours, rule, full[0].fidelity)).toEqual(full);
    // Read in stages (band-blend.ts screens both ends before fitting either): the same screen and the same lines, made once.
    const staged = stagedCentreLines(contours, rule)!;
    expect(staged.screen()).toBe(r.screen);
    expect(staged.styles()).toEqual(full);
    expect(staged.styles()).toBe(staged.styles());
    // Asked for MIN_SPREAD_FIDELITY, the spread refuses only shapes that no fit repaints that well.
    if (stagedCentreLines(contours, rule, MIN_SPREAD_FIDELITY) === null) expect(full[0].fidelity).toBeLessThan(MIN_SPREAD_FIDELITY);
  });

  test('the spread refuses a serif face\'s glyphs (thick stems, thin hairlines) before their lines are read, not a monoline face\'s', () => {
    const glyph = (f: string, ch: string) => fill(glyphs(f).find((g) => g.char === ch)!.d);
    for (const ch of ['a', 'g', 'N', 'x', 'O']) {
      expect(stagedCentreLines(glyph('tinos.json', ch), 'nonzero', MIN_SPREAD_FIDELITY)).toBeNull();
      // Without the fidelity asked for, the same glyph is read (its lines repaint it at under 0.95).
      expect(stagedCentreLines(glyph('tinos.json', ch), 'nonzero')!.styles()![0].fidelity).toBeLessThan(0.95);
    }
    for (const ch of ['I', 'O', 'o', '0']) expect(stagedCentreLines(glyph('courier-prime.json', ch), 'nonzero', MIN_SPREAD_FIDELITY)).not.toBeNull();
  });

  test('random fills: screened, the reading is the same or refused, and refused only below atLeast (seeded)', () => {
    const point = fc.tuple(fc.integer({ min: 0, max: 1000 }), fc.integer({ min: 0, max: 1000 }));
    const ring = fc.array(point, { minLength: 3, maxLength: 7 });
    fc.assert(fc.property(fc.array(ring, { minLength: 1, maxLength: 3 }), fc.double({ min: 0.5, max: 1, noNaN: true }), (rings, atLeast) => {
      const contours = fill(rings.map((r) => `M${r.map(([x, y]) => `${x} ${y}`).join('L')}Z`).join(' '));
      const full = centreLineStyles(contours, 'nonzero');
      const screened = centreLineStyles(contours, 'nonzero', atLeast);
      if (screened !== null) expect(screened).toEqual(full);
      else if (full !== null) expect(full[0].fidelity).toBeLessThan(atLeast);
    }), { numRuns: 30 });
  });
});

describe('degenerate input', () => {
  test('random fills, self-crossing and tiny parts included: never a throw, a NaN or a fidelity outside [0, 1] (seeded)', () => {
    const point = fc.tuple(fc.integer({ min: 0, max: 1000 }), fc.integer({ min: 0, max: 1000 }));
    const ring = fc.array(point, { minLength: 3, maxLength: 9 });
    fc.assert(fc.property(fc.array(ring, { minLength: 1, maxLength: 4 }), fc.constantFrom<'nonzero' | 'evenodd'>('nonzero', 'evenodd'), (rings, rule) => {
      const contours = fill(rings.map((r) => `M${r.map(([x, y]) => `${x} ${y}`).join('L')}Z`).join(' '));
      const styles = centreLineStyles(contours, rule);
      if (styles === null) return;
      for (const c of styles) {
        expect(c.fidelity >= 0 && c.fidelity <= 1).toBe(true);
        expect(c.width > 0 && Number.isFinite(c.width)).toBe(true);
        for (const [x, y] of pointsOf(c.lines)) expect(Number.isFinite(x) && Number.isFinite(y)).toBe(true);
        for (const l of c.lines) expect((l.points.length - 2) % 6).toBe(0);
      }
    }), { numRuns: 60 });
  });

  test('work is bounded: bars 8 wide in a grid are read while few, and not read (the filled blend stays) when 2,400 of them make samples × edges pass the budget', () => {
    const grid = (rows: number, cols: number) => {
      const parts: string[] = [];
      for (let i = 0; i < rows; i++) for (let k = 0; k < cols; k++) parts.push(rect(k * 25, i * 16.6, 24, 8));
      // One far corner fixes the box, so that the cells are as large in both.
      parts.push(rect(992, 992, 8, 8));
      return fill(parts.join(' '));
    };
    expect(centreLines(grid(4, 4), 'nonzero')).not.toBeNull();
    expect(centreLines(grid(60, 40), 'nonzero')).toBeNull();
  });

  test('nothing, a point, a hairline in a big box: no centre lines', () => {
    expect(centreLines([], 'nonzero')).toBeNull();
    expect(centreLines([{ closed: true, points: [5, 5, 5, 5, 5, 5, 5, 5] }], 'nonzero')).toBeNull();
    // 0.2 wide in a box of 1000: under 4 cells of the 1,200 the grid may have.
    expect(centreLines(fill(`${rect(0, 0, 1000, 0.2)} ${rect(0, 999, 0.2, 1)}`), 'nonzero')).toBeNull();
  });
});
