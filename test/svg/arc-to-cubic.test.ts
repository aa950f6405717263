// Tests for elliptical arcs (parsePath's `A`, via arcToCubic) against an independent oracle:
// the centre parameterisation of SVG 1.1 Appendix F.6.5, with the radii correction of F.6.6.

import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { parsePath } from '../../src/svg/index.js';
import { arcToCubic } from '../../src/svg/arc-to-cubic.js';
import { cubicAt, expectSameContours, segment, segmentCount } from './svg-test-utils.js';

/** Centre parameterisation of an SVG arc (SVG 1.1 F.6.5 steps 1–4, F.6.6 steps 1–3). Test oracle. */
interface Ellipse {
  cx: number; cy: number; rx: number; ry: number; phi: number; theta1: number; dtheta: number;
}

function arcOracle(
  x1: number, y1: number, rx: number, ry: number, phiDeg: number, fA: boolean, fS: boolean, x2: number, y2: number,
): Ellipse {
  const phi = (phiDeg * Math.PI) / 180;
  const cos = Math.cos(phi);
  const sin = Math.sin(phi);
  // F.6.5.1
  const xp = (cos * (x1 - x2)) / 2 + (sin * (y1 - y2)) / 2;
  const yp = (-sin * (x1 - x2)) / 2 + (cos * (y1 - y2)) / 2;
  // F.6.6: absolute radii, scaled up if too small.
  rx = Math.abs(rx);
  ry = Math.abs(ry);
  const lambda = (xp * xp) / (rx * rx) + (yp * yp) / (ry * ry);
  if (lambda > 1) {
    rx *= Math.sqrt(lambda);
    ry *= Math.sqrt(lambda);
  }
  // F.6.5.2
  const num = rx * rx * ry * ry - rx * rx * yp * yp - ry * ry * xp * xp;
  const den = rx * rx * yp * yp + ry * ry * xp * xp;
  const k = (fA !== fS ? 1 : -1) * Math.sqrt(Math.max(0, num / den));
  const cxp = (k * rx * yp) / ry;
  const cyp = (-k * ry * xp) / rx;
  // F.6.5.3
  const cx = cos * cxp - sin * cyp + (x1 + x2) / 2;
  const cy = sin * cxp + cos * cyp + (y1 + y2) / 2;
  // F.6.5.4 (angles via atan2)
  const ux = (xp - cxp) / rx, uy = (yp - cyp) / ry;
  const vx = (-xp - cxp) / rx, vy = (-yp - cyp) / ry;
  const theta1 = Math.atan2(uy, ux);
  let dtheta = Math.atan2(ux * vy - uy * vx, ux * vx + uy * vy);
  if (!fS && dtheta > 0) dtheta -= 2 * Math.PI;
  if (fS && dtheta < 0) dtheta += 2 * Math.PI;
  return { cx, cy, rx, ry, phi, theta1, dtheta };
}

/** (radius in the ellipse's unit frame, parameter angle) of a point; radius 1 = on the ellipse. */
function polar(e: Ellipse, x: number, y: number): [number, number] {
  const dx = x - e.cx, dy = y - e.cy;
  const lx = (Math.cos(e.phi) * dx + Math.sin(e.phi) * dy) / e.rx;
  const ly = (-Math.sin(e.phi) * dx + Math.cos(e.phi) * dy) / e.ry;
  return [Math.hypot(lx, ly), Math.atan2(ly, lx)];
}

const wrap = (a: number) => a - 2 * Math.PI * Math.round(a / (2 * Math.PI));

/** Max radial error of a ≤ 90° piece with handles (4/3)·tan(θ/4): 2.707e-4 (measured; see arc-to-cubic.ts). */
const RADIAL_90 = 2.75e-4;

/**
 * Checks one converted arc against the oracle: exact end points, every sampled point on the
 * ellipse (relative radial error), the parameter angle moving monotonically from θ1 through
 * exactly Δθ (so the large-arc and sweep flags were honoured), pieces of at most 90°, and the
 * arc's midpoint (angle θ1 + Δθ/2) where the oracle puts it.
 */
function checkArc(points: readonly number[], e: Ellipse, radialTol = RADIAL_90): void {
  const n = (points.length - 2) / 6;
  const samples = 32;
  const [, a0] = polar(e, points[0], points[1]);
  expect(Math.abs(wrap(a0 - e.theta1))).toBeLessThan(1e-7);
  let unwrapped = 0;
  let prev = a0;
  let mid: [number, number] | undefined;
  const target = e.dtheta / 2;
  for (let s = 0; s < n; s++) {
    const seg = points.slice(6 * s, 6 * s + 8);
    const pieceStart = unwrapped;
    for (let i = 1; i <= samples; i++) {
      const [x, y] = cubicAt(seg, i / samples);
      const [rho, ang] = polar(e, x, y);
      expect(Math.abs(rho - 1)).toBeLessThan(radialTol);
      const step = wrap(ang - prev);
      expect(step * Math.sign(e.dtheta)).toBeGreaterThan(-1e-9); // monotone, the right way round
      if (mid === undefined && Math.abs(unwrapped + step) >= Math.abs(target)) {
        // Bisect this sample interval for the point at angle θ1 + Δθ/2.
        let lo = (i - 1) / samples, hi = i / samples;
        const angAt = (t: number) => { const [px, py] = cubicAt(seg, t); return unwrapped + wrap(polar(e, px, py)[1] - prev); };
        for (let it = 0; it < 60; it++) {
          const m = (lo + hi) / 2;
          if (Math.abs(angAt(m)) < Math.abs(target)) lo = m; else hi = m;
        }
        mid = cubicAt(seg, (lo + hi) / 2);
      }
      unwrapped += step;
      prev = ang;
    }
    expect(Math.abs(unwrapped - pieceStart)).toBeLessThanOrEqual(Math.PI / 2 + 1e-6); // 90° up to the oracle's rounding
  }
  expect(Math.abs(unwrapped - e.dtheta)).toBeLessThan(1e-7);
  const am = e.theta1 + e.dtheta / 2;
  const c = Math.cos(e.phi), s = Math.sin(e.phi);
  const mx = e.cx + c * e.rx * Math.cos(am) - s * e.ry * Math.sin(am);
  const my = e.cy + s * e.rx * Math.cos(am) + c * e.ry * Math.sin(am);
  expect(mid).toBeDefined();
  const r = Math.max(e.rx, e.ry);
  expect(Math.hypot(mid![0] - mx, mid![1] - my)).toBeLessThan(radialTol * r + 1e-9 * r);
}

function convert(x0: number, y0: number, rx: number, ry: number, rot: number, fA: boolean, fS: boolean, x: number, y: number) {
  return arcToCubic([x0, y0], x0, y0, rx, ry, rot, fA, fS, x, y);
}

describe('arcToCubic against the F.6.5 centre parameterisation', () => {
  test('the four flag combinations go the right way (hand-computed centres and midpoints)', () => {
    // Circle r = 10 through (0,0) and (10,0): centres (5, ±5√3), small arc 60°, large 300°.
    const h = 5 * Math.sqrt(3);
    const cases: [boolean, boolean, number, number, number][] = [
      // fA, fS, centre y, Δθ (degrees), midpoint y
      [false, true, h, 60, h - 10],
      [true, false, h, -300, h + 10],
      [false, false, -h, -60, -h + 10],
      [true, true, -h, 300, -h - 10],
    ];
    for (const [fA, fS, cy, dDeg, midY] of cases) {
      const e = arcOracle(0, 0, 10, 10, 0, fA, fS, 10, 0);
      expect(e.cx).toBeCloseTo(5, 12);
      expect(e.cy).toBeCloseTo(cy, 12);
      expect((e.dtheta * 180) / Math.PI).toBeCloseTo(dDeg, 9);
      const pts = convert(0, 0, 10, 10, 0, fA, fS, 10, 0);
      expect(segmentCount({ closed: false, points: pts })).toBe(Math.abs(dDeg) > 90 ? 4 : 1);
      checkArc(pts, e);
      // The sample farthest from the chord is the midpoint (5, midY).
      let best = [0, 0];
      for (let s = 0; s < (pts.length - 2) / 6; s++) {
        for (let i = 0; i <= 400; i++) {
          const p = cubicAt(pts.slice(6 * s, 6 * s + 8), i / 400);
          if (Math.abs(p[1]) > Math.abs(best[1])) best = p;
        }
      }
      expect(Math.abs(best[0] - 5)).toBeLessThan(0.2);
      expect(Math.abs(best[1] - midY)).toBeLessThan(RADIAL_90 * 10 + 1e-6);
    }
  });

  test('random arcs: on the ellipse, right direction and extent, ≤ 90° pieces, exact ends', () => {
    const coord = fc.integer({ min: -100, max: 100 });
    fc.assert(fc.property(
      coord, coord, coord, coord,
      fc.oneof(fc.double({ min: 0.5, max: 200, noNaN: true }), fc.double({ min: 1e-3, max: 5, noNaN: true })),
      fc.oneof(fc.double({ min: 0.5, max: 200, noNaN: true }), fc.double({ min: 1e-3, max: 5, noNaN: true })),
      fc.double({ min: -360, max: 720, noNaN: true }),
      fc.boolean(), fc.boolean(),
      fc.integer({ min: 0, max: 9 }), // chord scale 10^-k: tiny chords take the non-library path
      (x0, y0, x1, y1, rx, ry, rot, fA, fS, k) => {
        const f = 10 ** -k;
        const x = x0 + (x1 - x0) * f, y = y0 + (y1 - y0) * f;
        fc.pre(x !== x0 || y !== y0);
        const e = arcOracle(x0, y0, rx, ry, rot, fA, fS, x, y);
        const pts = convert(x0, y0, rx, ry, rot, fA, fS, x, y);
        expect(pts[pts.length - 2] === x && pts[pts.length - 1] === y).toBe(true);
        // 1e-9 extra: the oracle's own rounding for tiny chords.
        checkArc(pts, e, RADIAL_90 + 1e-9);
      }), { numRuns: 600 });
  });

  test('short arcs are much more accurate: radial error < 1e-7 for sweeps ≤ 20°', () => {
    fc.assert(fc.property(
      fc.double({ min: 1, max: 100, noNaN: true }), fc.double({ min: 1, max: 100, noNaN: true }),
      fc.double({ min: 0, max: 360, noNaN: true }), fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
      fc.double({ min: 0.01, max: (20 * Math.PI) / 180, noNaN: true }), fc.boolean(),
      (rx, ry, rot, t0, sweepAngle, fS) => {
        // Start and end on a known ellipse centred at the origin.
        const phi = (rot * Math.PI) / 180;
        const at = (t: number): [number, number] => [
          Math.cos(phi) * rx * Math.cos(t) - Math.sin(phi) * ry * Math.sin(t),
          Math.sin(phi) * rx * Math.cos(t) + Math.cos(phi) * ry * Math.sin(t),
        ];
        const t1 = t0 + (fS ? sweepAngle : -sweepAngle);
        const [xa, ya] = at(t0);
        const [xb, yb] = at(t1);
        const pts = convert(xa, ya, rx, ry, rot, false, fS, xb, yb);
        expect(pts.length).toBe(8);
        checkArc(pts, arcOracle(xa, ya, rx, ry, rot, false, fS, xb, yb), 1e-7);
      }));
  });
});

describe('arcs in parsePath: special cases of SVG 1.1 F.6.2 and F.6.6', () => {
  test('rx = 0 or ry = 0 draws the straight line', () => {
    expectSameContours(parsePath('M 1 2 A 0 5 30 1 1 7 9'), parsePath('M 1 2 L 7 9'));
    expectSameContours(parsePath('M 1 2 a 5 0 30 0 0 6 7'), parsePath('M 1 2 L 7 9'));
  });

  test('an arc to its own start point is omitted', () => {
    expect(parsePath('M 3 3 A 5 5 0 1 1 3 3')).toEqual([]);
  });

  test('radii too small are scaled up uniformly: same curve as the half ellipse through both points', () => {
    const close = (a: readonly number[], b: readonly number[]) =>
      a.forEach((v, i) => expect(Math.abs(v - b[i])).toBeLessThan(1e-12 * 20));
    // Circle: r = 1 for a chord of 10 becomes r = 5, a semicircle centred on the chord.
    const [c] = parsePath('M 0 0 A 1 1 0 0 1 10 0');
    close(c.points, parsePath('M 0 0 A 5 5 0 0 1 10 0')[0].points);
    checkArc(c.points, arcOracle(0, 0, 1, 1, 0, false, true, 10, 0));
    expect(Math.abs(arcOracle(0, 0, 1, 1, 0, false, true, 10, 0).rx - 5)).toBeLessThan(1e-12);
    // Ellipse 1:2 stays 1:2: (rx, ry) = (5, 10); large-arc flag irrelevant for a half ellipse.
    const [d] = parsePath('M 0 0 A 1 2 0 1 1 10 0');
    close(d.points, parsePath('M 0 0 A 5 10 0 0 1 10 0')[0].points);
    checkArc(d.points, arcOracle(0, 0, 1, 2, 0, true, true, 10, 0));
    // Rotated, too small.
    checkArc(parsePath('M 0 0 A 2 1 30 0 0 10 5')[0].points, arcOracle(0, 0, 2, 1, 30, false, false, 10, 5));
  });

  test('x-axis rotation: 90° swaps the axes, 180° and 360° change nothing (up to rounding)', () => {
    const close = (a: readonly number[], b: readonly number[]) => {
      expect(a.length).toBe(b.length);
      a.forEach((v, i) => expect(Math.abs(v - b[i])).toBeLessThan(1e-11));
    };
    const base = parsePath('M 0 0 A 20 10 0 0 1 15 10')[0].points;
    close(parsePath('M 0 0 A 10 20 90 0 1 15 10')[0].points, base);
    close(parsePath('M 0 0 A 20 10 180 0 1 15 10')[0].points, base);
    close(parsePath('M 0 0 A 20 10 360 0 1 15 10')[0].points, base);
  });

  test('extreme magnitudes stay finite and correct (the library alone returns NaN or nothing)', () => {
    // Huge radius, small arc: indistinguishable from the chord.
    const [a] = parsePath('M 0 0 A 1e200 1e200 0 0 1 10 0');
    expect(segmentCount(a)).toBe(1);
    expect(a.points.filter((_, i) => i % 2 === 1).every((v) => Math.abs(v) < 1e-150)).toBe(true);
    // Huge radius, large arc: a full circle of radius 1e200 through the far point (5, −2e200).
    const [b] = parsePath('M 0 0 A 1e200 1e200 0 1 1 10 0');
    expect(b.points.every(Number.isFinite)).toBe(true);
    for (let s = 0; s < segmentCount(b); s++) {
      for (let i = 0; i <= 16; i++) {
        const [x, y] = cubicAt(segment(b, s), i / 16);
        expect(Math.abs(Math.hypot(x - 5, y + 1e200) / 1e200 - 1)).toBeLessThan(RADIAL_90);
      }
    }
    expect(Math.min(...b.points.filter((_, i) => i % 2 === 1))).toBeCloseTo(-2e200, -197);
    // Tiny everything.
    // Tiny everything (the oracle would underflow, so compare at scale 1 after multiplying by 1e200).
    const [c] = parsePath('M 1e-200 0 A 1e-200 1e-200 0 0 1 0 1e-200');
    checkArc(c.points.map((v) => v * 1e200), arcOracle(1, 0, 1, 1, 0, false, true, 0, 1), RADIAL_90 + 1e-12);
    // Radius far too small with an extreme axis ratio: half ellipse with radii (5, 5e300).
    const [d] = parsePath('M 0 0 A 1e-300 1 0 0 1 10 0');
    for (let s = 0; s < segmentCount(d); s++) {
      for (let i = 0; i <= 16; i++) {
        const [x, y] = cubicAt(segment(d, s), i / 16);
        expect(Math.abs(Math.hypot((x - 5) / 5, y / 5e300) - 1)).toBeLessThan(RADIAL_90);
      }
    }
    // Large arc over a tiny chord: almost the whole circle of radius 5, centre (0, −5).
    const [e] = parsePath('M 0 0 A 5 5 0 1 1 1e-9 0');
    checkArc(e.points, arcOracle(0, 0, 5, 5, 0, true, true, 1e-9, 0));
    // Small arc over a tiny chord at the tip of a very flat ellipse (axis ratio 1e5): from
    // parameter angle −1e-5 to +1e-5 the arc bulges by rx·(1 − cos 1e-5) = 5e-6, a quarter of
    // its 2e-5 chord. It must pass through the tip (1e5, 0), not be flattened into the chord.
    const t = 1e-5;
    const [f] = parsePath(`M ${1e5 * Math.cos(t)} ${-Math.sin(t)} A 1e5 1 0 0 1 ${1e5 * Math.cos(t)} ${Math.sin(t)}`);
    expect(segmentCount(f)).toBe(1);
    const [tipX, tipY] = cubicAt(f.points, 0.5);
    expect(Math.abs(tipX - 1e5)).toBeLessThan(1e-3 * 2e-5);
    expect(Math.abs(tipY)).toBeLessThan(1e-3 * 2e-5);
  });

  test('an arc whose SVG geometry exceeds the double range is a non-finite error, not a silent drop', () => {
    // ry = 5e-324 tilted against a 1e200 chord: F.6.6 scales rx to ~1e520.
    expect(() => parsePath('M 0 0 A 1 5e-324 1 0 0 1e200 0')).toThrow(/non-finite/);
  });
});
