// blend(): the whole pipeline on real glyphs and icons, with invariant oracles.
import { beforeAll, describe, expect, test } from 'vitest';
import { judgeInk } from '../../src/analyze/ink.js';
import { blend } from '../../src/blend/blend.js';
import { frameContours, localTime, splineAt } from '../../src/frame/frame-contours.js';
import { evaluateAt } from '../../src/bspline/evaluate-at.js';
import type { BlendDocumentV1 } from '../../src/format/types.js';
import { shapeFromPathData } from '../../src/svg/shape-from-path-data.js';
import { signedArea } from '../../src/shape/signed-area.js';
import type { CubicContour } from '../../src/shape/types.js';
import { parsePath } from '../../src/svg/parse-path.js';
import { contoursToPathData } from '../../src/svg/serialize.js';
import { SvgPathError } from '../../src/svg/svg-path-error.js';
import { courier, glyph, GLYPH_CHARS, iconPathData, ICON_PAIRS, tinos } from '../helpers/fixtures.js';

/** Dense samples of a cubic contour (interleaved). */
function sample(c: CubicContour, perSegment = 12): number[] {
  const p = c.points;
  const out: number[] = [];
  for (let s = 0; 6 * s + 7 < p.length; s++) {
    const o = 6 * s;
    for (let k = 0; k < perSegment; k++) {
      const t = k / perSegment;
      const m = 1 - t;
      const b = [m * m * m, 3 * m * m * t, 3 * m * t * t, t * t * t];
      out.push(b[0] * p[o] + b[1] * p[o + 2] + b[2] * p[o + 4] + b[3] * p[o + 6]);
      out.push(b[0] * p[o + 1] + b[1] * p[o + 3] + b[2] * p[o + 5] + b[3] * p[o + 7]);
    }
  }
  return out;
}

function cubicPoint(p: readonly number[], seg: number, t: number): [number, number] {
  const o = 6 * seg;
  const m = 1 - t;
  const b0 = m * m * m, b1 = 3 * m * m * t, b2 = 3 * m * t * t, b3 = t * t * t;
  return [b0 * p[o] + b1 * p[o + 2] + b2 * p[o + 4] + b3 * p[o + 6], b0 * p[o + 1] + b1 * p[o + 3] + b2 * p[o + 5] + b3 * p[o + 7]];
}

/**
 * One-sided Hausdorff distance from sample points of `a` to the curve `b`. Per segment of b: the
 * nearest of 24 samples, then golden-section refinement of t around it, on every segment whose
 * samples come within one sample spacing of the best distance so far (so a nearer point between
 * coarse samples of another segment is never missed).
 */
function distanceTo(a: number[], b: CubicContour): number {
  const N = 24;
  const segs = (b.points.length - 2) / 6;
  const coarse: number[] = [];
  const spacing: number[] = [];
  for (let s = 0; s < segs; s++) {
    let sp = 0;
    for (let k = 0; k <= N; k++) {
      const q = cubicPoint(b.points, s, k / N);
      if (k > 0) sp = Math.max(sp, Math.hypot(q[0] - coarse[coarse.length - 2], q[1] - coarse[coarse.length - 1]));
      coarse.push(q[0], q[1]);
    }
    spacing.push(sp);
  }
  let worst = 0;
  for (let i = 0; i < a.length; i += 2) {
    const x = a[i], y = a[i + 1];
    const segBest: number[] = [];
    const segIdx: number[] = [];
    let overall = Infinity;
    for (let s = 0; s < segs; s++) {
      let bd = Infinity;
      let bk = 0;
      for (let k = 0; k <= N; k++) {
        const j = 2 * (s * (N + 1) + k);
        const d = Math.hypot(coarse[j] - x, coarse[j + 1] - y);
        if (d < bd) {
          bd = d;
          bk = k;
        }
      }
      segBest.push(bd);
      segIdx.push(bk);
      overall = Math.min(overall, bd);
    }
    let best = overall;
    for (let s = 0; s < segs; s++) {
      if (segBest[s] > best + spacing[s]) continue;
      const t0 = segIdx[s] / N;
      let lo = Math.max(0, t0 - 1 / N);
      let hi = Math.min(1, t0 + 1 / N);
      const dist = (t: number) => {
        const q = cubicPoint(b.points, s, t);
        return Math.hypot(q[0] - x, q[1] - y);
      };
      const g = (Math.sqrt(5) - 1) / 2;
      for (let it = 0; it < 50; it++) {
        const m1 = hi - g * (hi - lo);
        const m2 = lo + g * (hi - lo);
        if (dist(m1) < dist(m2)) hi = m2;
        else lo = m1;
      }
      best = Math.min(best, dist((lo + hi) / 2));
    }
    worst = Math.max(worst, best);
  }
  return worst;
}

/** Hausdorff distance between two contours (samples of each against the other curve). */
function contourDistance(a: CubicContour, b: CubicContour): number {
  return Math.max(distanceTo(sample(a, 5), b), distanceTo(sample(b, 5), a));
}

/** Both ends of a document against its inputs, contour by contour (via `source`). */
function endError(doc: BlendDocumentV1, from: string, to: string): number {
  const A = parsePath(from);
  const B = parsePath(to);
  const f0 = frameContours(doc, 0);
  const f1 = frameContours(doc, 1);
  let worst = 0;
  // A document the guard cut into pieces of ink (docs/design.md §6.8) has no input contours of
  // its own: its ends must paint the inputs' ink (up to the lattice and the dropped slivers).
  if (doc.contours.some((c) => c.ink === 'from' || c.ink === 'to')) {
    for (const [input, end] of [[A, f0], [B, f1]] as const) {
      const ink = judgeInk(input, input, () => end, { fillRule: 'nonzero', times: [0.5] });
      expect(Math.abs(ink.frames[0].area - ink.areaFrom) / ink.areaFrom).toBeLessThan(5e-3);
      expect(ink.frames[0].sharedKept).toBeGreaterThan(0.99);
    }
    return 0;
  }
  // Still contours of the common ink are no input's contours; the inputs' own are compared.
  const own = doc.contours.filter((c) => c.ink === undefined);
  doc.contours.forEach((c, k) => {
    if (c.ink !== undefined) return;
    if (c.source.from !== null) worst = Math.max(worst, contourDistance(f0[k], A[c.source.from]));
    if (c.source.to !== null) worst = Math.max(worst, contourDistance(f1[k], B[c.source.to]));
  });
  // Every input contour is used exactly once.
  expect(own.map((c) => c.source.from).filter((x) => x !== null).sort((x, y) => x! - y!)).toEqual(A.map((_, i) => i));
  expect(own.map((c) => c.source.to).filter((x) => x !== null).sort((x, y) => x! - y!)).toEqual(B.map((_, i) => i));
  return worst;
}

/**
 * How far a document's ends may lie from its inputs: rounding (2e-3 at 3 decimals) plus the
 * knot-removal tolerance it was made with (`options.lean`, a fraction of the larger
 * control-point box side of the two inputs).
 */
function endTolerance(doc: BlendDocumentV1, ...inputs: string[]): number {
  const side = (d: string) => {
    const p = parsePath(d).flatMap((c) => c.points);
    const xs = p.filter((_, i) => i % 2 === 0), ys = p.filter((_, i) => i % 2 === 1);
    return Math.max(Math.max(...xs) - Math.min(...xs), Math.max(...ys) - Math.min(...ys));
  };
  return 2e-3 + (doc.options.lean ?? 0) * Math.max(...inputs.map(side));
}

function rotateStart(d: string, k: number): string {
  return contoursToPathData(parsePath(d).map((c) => {
    const p = c.points;
    const segs = (p.length - 2) / 6;
    const kk = k % segs;
    const pts: number[] = [p[6 * kk], p[6 * kk + 1]];
    for (let s = 0; s < segs; s++) {
      const o = 6 * ((kk + s) % segs);
      for (let q = 2; q < 8; q++) pts.push(p[o + q]);
    }
    pts[pts.length - 2] = pts[0];
    pts[pts.length - 1] = pts[1];
    return { closed: true, points: pts };
  }));
}

function transformPath(d: string, f: (x: number, y: number) => [number, number]): string {
  return contoursToPathData(parsePath(d).map((c) => {
    const pts: number[] = [];
    for (let i = 0; i < c.points.length; i += 2) pts.push(...f(c.points[i], c.points[i + 1]));
    return { closed: c.closed, points: pts };
  }));
}

const glyphDocs = new Map<string, BlendDocumentV1>();
const iconDocs = new Map<string, BlendDocumentV1>();
beforeAll(() => {
  for (const ch of GLYPH_CHARS) glyphDocs.set(ch, blend(glyph(courier, ch), glyph(tinos, ch)));
  for (const [a, b] of ICON_PAIRS) iconDocs.set(`${a}>${b}`, blend(iconPathData(a), iconPathData(b)));
}, 120_000);

describe('blend() on every glyph pair (Courier Prime → Tinos) and the icon pairs', () => {
  test('t = 0 and t = 1 reproduce the inputs, every input contour used once', () => {
    for (const ch of GLYPH_CHARS) {
      const doc = glyphDocs.get(ch)!;
      // 3 decimals at this size: rounding moves a point by at most 0.0007 units; knot removal
      // (lean documents) by at most its tolerance.
      expect(doc.options.lean).toBe(0.001);
      expect(endError(doc, glyph(courier, ch), glyph(tinos, ch)), ch).toBeLessThan(endTolerance(doc, glyph(courier, ch), glyph(tinos, ch)));
    }
    for (const [a, b] of ICON_PAIRS) {
      const doc = iconDocs.get(`${a}>${b}`)!;
      expect(endError(doc, iconPathData(a), iconPathData(b)), `${a}>${b}`).toBeLessThan(endTolerance(doc, iconPathData(a), iconPathData(b)));
    }
  });

  test('with lean: 0 every knot stays and the ends are the inputs up to rounding', () => {
    for (const ch of 'aBgQ8') {
      const doc = blend(glyph(courier, ch), glyph(tinos, ch), { lean: 0 });
      expect(doc.options.lean).toBeUndefined();
      expect(endError(doc, glyph(courier, ch), glyph(tinos, ch)), ch).toBeLessThan(2e-3);
      // Lean documents carry fewer segments than the full one, never more.
      const segments = (d: BlendDocumentV1) => d.contours.reduce((n, c) => n + c.from.points.length / 2 - 3, 0);
      expect(segments(glyphDocs.get(ch)!), ch).toBeLessThan(segments(doc));
    }
  });

  test('both ends of every contour pair have identical knot structure; in-between knots stay ordered with interior multiplicity ≤ 3', () => {
    for (const doc of [...glyphDocs.values(), ...iconDocs.values()]) {
      for (const c of doc.contours) {
        expect(c.from.knots.length).toBe(c.to.knots.length);
        expect(c.from.points.length).toBe(c.to.points.length);
        expect(c.from.knots.length).toBe(c.from.points.length / 2 + 4);
        for (const t of [0.25, 0.5, 0.75]) {
          const k = splineAt(c, t).knots;
          let run = 1;
          for (let i = 1; i < k.length; i++) {
            expect(k[i]).toBeGreaterThanOrEqual(k[i - 1]);
            run = k[i] === k[i - 1] ? run + 1 : 1;
            if (i > 4 && i < k.length - 4) expect(run).toBeLessThanOrEqual(3);
          }
        }
      }
    }
  });

  test('holes stay holes: every hole winds against the outlines in every frame', () => {
    for (const [name, doc] of [...glyphDocs, ...iconDocs]) {
      for (let q = 1; q <= 19; q++) {
        const t = q / 20;
        frameContours(doc, t).forEach((c, k) => {
          const pair = doc.contours[k];
          if (!pair.closed) return;
          // Near its point (in its own time: a part appears or vanishes within its `time` window).
          const u = localTime(pair, t);
          const collapsing = (pair.source.from === null && u < 0.1) || (pair.source.to === null && u > 0.9);
          if (collapsing) return;
          const a = signedArea(c);
          if (pair.depth % 2 === 0) expect(a, `${name} contour ${k} at t=${t}`).toBeGreaterThan(0);
          else expect(a, `${name} contour ${k} at t=${t}`).toBeLessThan(0);
        });
      }
    }
  });

  test('every document reports finite, non-negative work that adds up', () => {
    for (const doc of [...glyphDocs.values(), ...iconDocs.values()]) {
      const w = doc.work;
      for (const v of [w.stretch, w.bend, w.kink, w.travel, w.total]) expect(Number.isFinite(v) && v >= 0).toBe(true);
      // Each term is rounded on its own (six significant digits): the sum agrees to that.
      expect(Math.abs(w.total - (w.stretch + w.bend + w.kink + w.travel))).toBeLessThanOrEqual(1e-5 * Math.max(1, w.total));
      const sum = doc.contours.reduce((s, c) => s + c.work.total, 0);
      expect(Math.abs(sum - w.total)).toBeLessThanOrEqual(1e-4 * Math.max(1, w.total));
    }
  });

  test('counters: a two-counter glyph into a one-counter glyph keeps one hole and shrinks the other inside its outline', () => {
    const doc = blend(glyph(courier, 'B'), glyph(tinos, 'D'));
    const holes = doc.contours.filter((c) => c.depth === 1);
    expect(holes).toHaveLength(2);
    const vanishing = holes.filter((c) => c.source.to === null);
    expect(vanishing).toHaveLength(1);
    const pts = vanishing[0].to.points;
    for (let i = 2; i < pts.length; i += 2) expect([pts[i], pts[i + 1]]).toEqual([pts[0], pts[1]]);
    // The point it shrinks to lies inside Tinos 'D' and outside its counter.
    const D = shapeFromPathData(glyph(tinos, 'D'));
    const outline = D.contours.find((c) => c.depth === 0)!;
    const counter = D.contours.find((c) => c.depth === 1)!;
    const inside = (c: CubicContour, x: number, y: number) => windingOf(c, x, y) !== 0;
    expect(inside(outline, pts[0], pts[1])).toBe(true);
    expect(inside(counter, pts[0], pts[1])).toBe(false);
  });

  test('parts: an icon of 3 contours into one of 5 pairs what it can and grows the rest', () => {
    // The pairing itself (the guard cuts this pair into pieces of ink: the paw's pads lie in the ghost).
    const doc = blend(iconPathData('mdi/ghost'), iconPathData('mdi/paw'), { guard: false });
    expect(doc.contours.filter((c) => c.source.from !== null)).toHaveLength(3);
    expect(doc.contours.filter((c) => c.source.to !== null)).toHaveLength(5);
    // The ghost's outline pairs with one of the paw's pads; its two eye holes vanish.
    expect(doc.contours.filter((c) => c.source.from !== null && c.source.to !== null)).toHaveLength(1);
  });
});

describe('blend() oracles', () => {
  const A = glyph(courier, 'a');
  test('a shape blended with itself needs no work and stays put', () => {
    const doc = blend(A, A);
    expect(doc.work.total).toBeLessThan(1e-9);
    const mid = frameContours(doc, 0.5);
    const input = parsePath(A);
    doc.contours.forEach((c, k) => expect(contourDistance(mid[k], input[c.source.from!])).toBeLessThan(endTolerance(doc, A)));
  });

  test('a shape against itself with its start moved needs no work (the search finds the shift)', () => {
    for (const [d, k] of [[A, 5], [glyph(tinos, 'S'), 11], [iconPathData('mdi/cog'), 7]] as const) {
      const doc = blend(d, rotateStart(d, k));
      expect(doc.work.total).toBeLessThan(1e-6);
      const mid = frameContours(doc, 0.5);
      const input = parsePath(d);
      doc.contours.forEach((c, q) => expect(contourDistance(mid[q], input[c.source.from!])).toBeLessThan(endTolerance(doc, d)));
    }
  });

  test('translating, rotating a quarter turn or scaling both inputs gives the same correspondence and work', () => {
    const B = glyph(tinos, 'a');
    // The moving contours (the guard may lay the common ink still under them, judged on a
    // lattice that is not turned with the shapes: those contours are compared apart, below).
    const moving = (d: ReturnType<typeof blend>) => ({ ...d, contours: d.contours.filter((c) => c.ink !== 'shared') });
    const base = moving(blend(A, B));
    const transforms: Array<(x: number, y: number) => [number, number]> = [
      (x, y) => [x + 1234.5, y - 77],
      (x, y) => [-y, x],
      (x, y) => [3 * x, 3 * y],
    ];
    for (const f of transforms) {
      const whole = blend(transformPath(A, f), transformPath(B, f));
      const doc = moving(whole);
      expect(doc.contours).toHaveLength(base.contours.length);
      expect(whole.contours.slice(0, doc.contours.length)).toEqual(doc.contours);
      expect(doc.work.total).toBeCloseTo(base.work.total, 3);
      doc.contours.forEach((c, k) => {
        const b0 = base.contours[k];
        expect(c.source).toEqual(b0.source);
        expect(c.from.knots.length).toBe(b0.from.knots.length);
        // Same knot structure: the same multiplicity pattern.
        const pattern = (ks: number[]) => ks.map((x, i) => (i > 0 && x === ks[i - 1] ? 1 : 0)).join('');
        expect(pattern(c.from.knots)).toBe(pattern(b0.from.knots));
      });
    }
  });

  test('deterministic: the same input gives byte-identical JSON, and the document survives a JSON round trip', () => {
    const B = glyph(tinos, 'g');
    const a = JSON.stringify(blend(glyph(courier, 'g'), B));
    const b = JSON.stringify(blend(glyph(courier, 'g'), B));
    expect(a).toBe(b);
    expect(JSON.stringify(JSON.parse(a))).toBe(a);
  });

  test('anchors: the correspondence passes through each anchored pair of points', () => {
    const from = glyph(courier, 'I');
    const to = glyph(tinos, 'I');
    const anchors = [{ from: [98, 767] as [number, number], to: [36, 145] as [number, number] }];
    const doc = blend(from, to, { anchors });
    const c = doc.contours[0];
    let best = Infinity;
    for (let i = 3; i < c.from.knots.length - 3; i++) {
      const p = evaluateAt(c.from, c.from.knots[i]);
      const q = evaluateAt(c.to, c.to.knots[i]);
      best = Math.min(best, Math.hypot(p[0] - 98, p[1] - 767) + Math.hypot(q[0] - 36, q[1] - 145));
    }
    // Both anchor points lie on their contours (up to the nearest-point search and rounding).
    expect(best).toBeLessThan(1);
    expect(doc.options.anchors).toEqual(anchors);
    expect(doc.work.total).toBeGreaterThan(blend(from, to).work.total);
  });

  test('every work coefficient option reaches the search and the document', () => {
    const B = glyph(tinos, 'a');
    const base = blend(A, B);
    for (const [key, value] of [['stretch', 3], ['bend', 0.2], ['kink', 9], ['kinkExponent', 2], ['travel', 0]] as const) {
      const doc = blend(A, B, { [key]: value });
      expect(doc.options[key]).toBe(value);
      expect(doc.work.total, key).not.toBeCloseTo(base.work.total, 3);
    }
    expect(blend(A, B, { travel: 0 }).work.travel).toBe(0);
  });

  test('bad input is a typed error that says where', () => {
    expect(() => blend('M 0 0 L 10', A)).toThrow(SvgPathError);
    expect(() => blend('', A)).toThrow(RangeError);
    expect(() => blend(A, A, { stretch: -1 })).toThrow(/stretch/);
    expect(() => blend(A, A, { maxRun: 0 })).toThrow(/maxRun/);
    expect(() => blend(A, A, { anchors: [{ from: [0, 0], to: [Number.NaN, 0] }] })).toThrow(/anchors\[0\]\.to/);
    // An anchor from an outline to a counter cannot hold.
    const o = glyph(tinos, 'o');
    expect(() => blend(o, o, { anchors: [{ from: [250, 800], to: [250, 500] }] })).toThrow(/cannot correspond/);
  });
});

function windingOf(c: CubicContour, x: number, y: number): number {
  const s = sample(c, 32);
  let w = 0;
  for (let i = 0; i < s.length; i += 2) {
    const x0 = s[i], y0 = s[i + 1];
    const x1 = s[(i + 2) % s.length], y1 = s[(i + 3) % s.length];
    if (y0 <= y) {
      if (y1 > y && (x1 - x0) * (y - y0) - (x - x0) * (y1 - y0) > 0) w++;
    } else if (y1 <= y && (x1 - x0) * (y - y0) - (x - x0) * (y1 - y0) < 0) w--;
  }
  return w;
}

describe('blend() and the fill rule', () => {
  test('nonzero: an inner contour winding like its outer one is painted, so it is not a hole', () => {
    const same = 'M0 0H100V100H0Z M20 20H80V80H20Z'; // both clockwise on screen: a filled square
    const doc = blend(same, 'M0 0H100V100H0Z');
    expect(doc.contours.every((c) => c.depth === 0)).toBe(true);
    const hole = 'M0 0H100V100H0Z M20 20V80H80V20Z'; // the inner one winds the other way: a hole
    expect(blend(hole, hole).contours.filter((c) => c.depth === 1)).toHaveLength(1);
  });

  test('evenodd: nesting alone decides, whatever the winding', () => {
    const same = 'M0 0H100V100H0Z M20 20H80V80H20Z';
    const doc = blend(same, same, { fillRule: 'evenodd' });
    expect(doc.contours.filter((c) => c.depth === 1)).toHaveLength(1);
    // Drawn with the document's nonzero rule, the hole is still a hole at every t.
    expect(doc.fillRule).toBe('nonzero');
    for (const t of [0.3, 0.7]) {
      const areas = frameContours(doc, t).map((c) => signedArea(c));
      expect(Math.sign(areas[0])).not.toBe(Math.sign(areas[1]));
    }
  });
});

describe('blend() bounds its search on curves the bound cannot prune', () => {
  /** A circle of n cubics about (500, 500), radius r: every start looks alike to the search. */
  const circleOf = (n: number, r: number) => {
    const k = (4 / 3) * Math.tan(Math.PI / (2 * n));
    const at = (i: number) => [500 + r * Math.cos((2 * Math.PI * i) / n), 500 + r * Math.sin((2 * Math.PI * i) / n)];
    const f = (v: number) => v.toFixed(2);
    let d = `M${f(at(0)[0])} ${f(at(0)[1])}`;
    for (let i = 0; i < n; i++) {
      const a0 = (2 * Math.PI * i) / n, a1 = (2 * Math.PI * (i + 1)) / n;
      const [x0, y0] = at(i), [x1, y1] = at(i + 1);
      d += `C${f(x0 - k * r * Math.sin(a0))} ${f(y0 + k * r * Math.cos(a0))} ${f(x1 + k * r * Math.sin(a1))} ${f(y1 - k * r * Math.cos(a1))} ${f(x1)} ${f(y1)}`;
    }
    return `${d}Z`;
  };

  test('320 against 320 cubics: the node budget stops the starts, the document says so, and the ends are the inputs', async () => {
    const { blendWithPlan } = await import('../../src/blend/blend.js');
    const { SEARCH_NODE_BUDGET } = await import('../../src/correspond/correspond-pair.js');
    const { decodeDocument } = await import('../../src/format/decode.js');
    const A = circleOf(320, 400), B = circleOf(320, 300);
    const { doc, plan } = blendWithPlan(A, B, { guard: false });
    const st = plan.pairs[0].corr!.stats;
    expect(st.tried).toBeLessThan(st.starts);
    expect(st.nodes).toBeLessThanOrEqual(SEARCH_NODE_BUDGET + 321 * 321);
    expect(doc.contours[0].search).toEqual({ starts: st.starts, tried: st.tried, maxRun: 3 });
    expect(decodeDocument(JSON.parse(JSON.stringify(doc)))).toEqual(doc);
    expect(endError(doc, A, B)).toBeLessThan(endTolerance(doc, A, B));
  });

  test('600 against 590 cubics: a lattice over the limit is searched with unit moves, recorded as maxRun 1', async () => {
    const { blendWithPlan } = await import('../../src/blend/blend.js');
    const A = circleOf(600, 400), B = circleOf(590, 300);
    const { doc, plan } = blendWithPlan(A, B, { guard: false });
    expect(plan.pairs[0].corr!.stats.maxRun).toBe(1);
    expect(doc.contours[0].search?.maxRun).toBe(1);
    expect(doc.options.maxRun).toBe(3);
    expect(endError(doc, A, B)).toBeLessThan(endTolerance(doc, A, B));
  });

  test('pairs the bench corpus holds are searched exactly: no glyph document records a bounded search', () => {
    for (const doc of glyphDocs.values()) for (const c of doc.contours) expect(c.search).toBeUndefined();
  });
});
