// The intrinsic vertex path (SG93) on the control polygon.
import { describe, expect, test } from 'vitest';
import { blend } from '../../src/blend/blend.js';
import { FormatError, pathAt, createPlayer } from '../../src/player/index.js';
import { intrinsic } from '../../src/player/intrinsic.js';
import { parsePath } from '../../src/svg/parse-path.js';
import { courier, glyph, tinos } from '../helpers/fixtures.js';

/** Vertices (segment end points) of a polygonal frame. */
function vertices(d: string): Array<[number, number]> {
  const p = parsePath(d)[0].points;
  const out: Array<[number, number]> = [];
  for (let i = 0; i + 7 < p.length; i += 6) out.push([p[i], p[i + 1]]);
  return out;
}

describe('intrinsic vertex path', () => {
  // A 200 × 50 rectangle and the same rectangle turned a quarter turn about its centre.
  const square = 'M-100 -25L100 -25L100 25L-100 25Z';
  const turned = 'M25 -100L25 100L-25 100L-25 -100Z';
  /** Side lengths between the polygon's corners (vertices where the direction turns). */
  const sides = (v: Array<[number, number]>) => {
    const n = v.length;
    const dir = (i: number) => Math.atan2(v[(i + 1) % n][1] - v[i][1], v[(i + 1) % n][0] - v[i][0]);
    const corners = v.filter((_, i) => {
      const turn = dir(i) - dir((i - 1 + n) % n);
      return Math.abs(Math.atan2(Math.sin(turn), Math.cos(turn))) > 1e-3;
    });
    return corners.map((p, i) => Math.hypot(corners[(i + 1) % corners.length][0] - p[0], corners[(i + 1) % corners.length][1] - p[1]));
  };

  test('a rectangle turning a quarter turn keeps its sides (the linear path shrinks it)', () => {
    const doc = blend(square, turned, { softKnots: 0, path: 'intrinsic', travel: 0 });
    expect(doc.work.total).toBeLessThan(1e-9);
    for (const t of [0.25, 0.5, 0.75]) {
      const s = sides(vertices(pathAt(doc, t, { intrinsic }))).sort((a, b) => a - b);
      expect(s[0]).toBeCloseTo(50, 3);
      expect(s[1]).toBeCloseTo(50, 3);
      expect(s[2]).toBeCloseTo(200, 3);
      expect(s[3]).toBeCloseTo(200, 3);
    }
    const lin = sides(vertices(pathAt(doc, 0.5, { path: 'linear' })));
    expect(Math.max(...lin)).toBeLessThan(150);
  });

  test('the ends are exact and every frame closes (first point = last point) with finite numbers', () => {
    const doc = blend(glyph(courier, 'g'), glyph(tinos, 'g'), { path: 'intrinsic' });
    expect(pathAt(doc, 0, { intrinsic })).toBe(pathAt(doc, 0, { path: 'linear' }));
    expect(pathAt(doc, 1, { intrinsic })).toBe(pathAt(doc, 1, { path: 'linear' }));
    for (const t of [0.1, 0.3, 0.5, 0.7, 0.9]) {
      const d = pathAt(doc, t, { intrinsic });
      expect(d).not.toMatch(/NaN|Infinity/);
      for (const c of parsePath(d)) {
        expect(c.closed).toBe(true);
        const p = c.points;
        expect([p[p.length - 2], p[p.length - 1]]).toEqual([p[0], p[1]]);
      }
    }
  });

  test('the closing tweak closes the polygon: the last edge keeps its interpolated direction', () => {
    // Two different rectangles: without the SG93 length tweak the laid-out polygon would not
    // return to its start, and the forced closing edge would bend.
    const doc = blend('M0 0L200 0L200 50L0 50Z', 'M0 0L60 0L60 160L0 160Z', { softKnots: 0, path: 'intrinsic', travel: 0 });
    const v = vertices(pathAt(doc, 0.5, { intrinsic }));
    const dirs = v.map((p, i) => Math.atan2(v[(i + 1) % v.length][1] - p[1], v[(i + 1) % v.length][0] - p[0]));
    // Right angles between the sides of the in-between rectangle.
    const corners = v.length / 3;
    for (let c = 0; c < corners; c++) {
      const turn = dirs[((c + 1) * 3) % v.length] - dirs[c * 3];
      const wrapped = Math.atan2(Math.sin(turn), Math.cos(turn));
      expect(Math.abs(Math.abs(wrapped) - Math.PI / 2)).toBeLessThan(1e-6);
    }
  });

  test('a document asking for intrinsic without the implementation fails at first use, naming the contour', () => {
    const doc = blend(square, turned, { path: 'intrinsic' });
    expect(() => pathAt(doc, 0.5)).toThrow(FormatError);
    expect(() => pathAt(doc, 0.5)).toThrow(/contours\[0\]\.path/);
    expect(() => createPlayer(doc, () => {}, { autoplay: false })).toThrow(FormatError);
    expect(pathAt(doc, 0.5, { path: 'linear' })).toMatch(/^M/);
  });

  test('an outline with a needle (a turn of exactly half a turn) rotating keeps its shape at every angle: no stretch spins', () => {
    // The needle's out-and-back turn is +π in one key and −π in the other (atan2 of a tiny
    // rotation); blending the two turns' values would fold the needle through a straight line.
    const needle: Array<[number, number]> = [[0, 0], [100, 0], [100, 50], [160, 50], [100, 50], [100, 100], [0, 100]];
    const rot = (a: number) => ([x, y]: [number, number]): [number, number] => [x * Math.cos(a) - y * Math.sin(a), x * Math.sin(a) + y * Math.cos(a)];
    const d = (pts: Array<[number, number]>) => `M${pts.map(([x, y]) => `${x} ${y}`).join('L')}Z`;
    const deg = Math.PI / 180;
    let worst = 0;
    for (let angle = 1; angle <= 40; angle += 3) {
      const doc = blend(d(needle), d(needle.map(rot(angle * deg))), { softKnots: 0, travel: 0, path: 'intrinsic', guard: false, precision: 9 });
      /** Bézier points of a frame, centred on their mean. */
      const centred = (f: string) => {
        const p = parsePath(f)[0].points;
        const n = p.length / 2;
        let mx = 0, my = 0;
        for (let i = 0; i < n; i++) (mx += p[2 * i] / n), (my += p[2 * i + 1] / n);
        return Array.from({ length: n }, (_, i): [number, number] => [p[2 * i] - mx, p[2 * i + 1] - my]);
      };
      const start = centred(pathAt(doc, 0, { intrinsic }));
      for (const t of [0.25, 0.5, 0.75]) {
        const want = start.map(rot(angle * deg * t));
        const got = centred(pathAt(doc, t, { intrinsic }));
        expect(got.length).toBe(want.length);
        worst = Math.max(worst, ...got.map(([x, y], i) => Math.hypot(x - want[i][0], y - want[i][1])));
      }
    }
    expect(worst).toBeLessThan(1e-4);
  });

  test('a spike becoming a notch (the tip turns +161° in one key, −161° in the other) flattens and keeps one turn', () => {
    // Each edge's shortest rotation would send the tip through a cusp and leave the loop a whole
    // turn out; that turn is given back at the tip, which then straightens half way.
    const spike = [[0, 0], [100, 0], [100, 100], [60, 100], [50, 160], [40, 100], [0, 100]];
    const notch = spike.map(([x, y], i) => (i === 4 ? [x, 40] : [x, y]));
    const poly = (p: number[][]) => [...p, p[0]].flat();
    const out = new Float64Array(2 * 8);
    /** Whole turns of a closed polygon (exterior angles wrapped to (−π, π]). */
    const turns = (o: Float64Array) => {
      const n = o.length / 2 - 1;
      const dir = (i: number) => Math.atan2(o[2 * ((i + 1) % n) + 1] - o[2 * i + 1], o[2 * ((i + 1) % n)] - o[2 * i]);
      let sum = 0;
      for (let i = 0; i < n; i++) sum += Math.atan2(Math.sin(dir(i) - dir((i + n - 1) % n)), Math.cos(dir(i) - dir((i + n - 1) % n)));
      return sum / (2 * Math.PI);
    };
    let lastTip = Infinity;
    for (let k = 0; k <= 20; k++) {
      const t = k / 20;
      intrinsic(out, poly(spike), poly(notch), t, true);
      expect(turns(out)).toBeCloseTo(1, 9);
      // The tip moves straight down, through the top edge's line at t = 1/2.
      expect(out[9]).toBeLessThan(lastTip);
      lastTip = out[9];
      if (k === 10) expect(out[9]).toBeCloseTo(100, 6);
      // The square's corners stay near where they are in both keys.
      for (const c of [0, 1, 2, 6]) expect(Math.hypot(out[2 * c] - spike[c][0], out[2 * c + 1] - spike[c][1])).toBeLessThan(15);
    }
  });

  test('the keys\' edges, kept between frames, give what a first call on fresh copies gives: every frame of real documents, and the same first key with another second key or closedness (seeded)', () => {
    const fresh = (pa: readonly number[], pb: readonly number[], t: number, closed: boolean) => {
      const out = new Float64Array(pa.length);
      intrinsic(out, [...pa], [...pb], t, closed);
      return out;
    };
    const kept = (pa: readonly number[], pb: readonly number[], t: number, closed: boolean) => {
      const out = new Float64Array(pa.length);
      intrinsic(out, pa, pb, t, closed);
      return out;
    };
    const same = (x: Float64Array, y: Float64Array) => x.length === y.length && x.every((v, i) => Object.is(v, y[i]));
    for (const c of ['a', 'g', 'S', '8']) {
      for (const k of blend(glyph(courier, c), glyph(tinos, c), { guard: false }).contours) {
        for (let i = 0; i <= 20; i++) expect(same(kept(k.from.points, k.to.points, i / 20, k.closed), fresh(k.from.points, k.to.points, i / 20, k.closed)), `${c} t=${i / 20}`).toBe(true);
      }
    }
    let seed = 20261224;
    const rnd = () => ((seed = (seed * 1103515245 + 12345) >>> 0) / 2 ** 32);
    for (let r = 0; r < 300; r++) {
      const n = 3 + Math.floor(rnd() * 8);
      const ring = () => { const p: number[] = []; for (let i = 0; i < n; i++) p.push(rnd() * 10, rnd() * 10); p.push(p[0], p[1]); return p; };
      const pa = ring(), pb = ring(), pc = ring();
      const t = rnd();
      expect(same(kept(pa, pb, t, true), fresh(pa, pb, t, true))).toBe(true);
      // The same first key with another second key, then drawn open: each computed anew.
      expect(same(kept(pa, pc, t, true), fresh(pa, pc, t, true))).toBe(true);
      expect(same(kept(pa, pc, t, false), fresh(pa, pc, t, false))).toBe(true);
    }
  });
});
