// An SVG elliptical arc as cubic Bézier pieces of at most 90° each, via svg-arc-to-cubic-bezier.
// Reference: W3C SVG 1.1 (Second Edition), Appendix F.6 "Elliptical arc implementation notes".

import arcToBezier from 'svg-arc-to-cubic-bezier';
import { lineToCubic } from './line-to-cubic.js';

/**
 * Half-chord (in units of the radius, in the unit-circle frame) under which the library is
 * not used. Its sweep angle comes from acos(v1·v2), whose absolute error is about 1e-16/Δθ,
 * i.e. a relative error of 1e-16/Δθ² — 2.5e-11 at this threshold, but 2.5e-7 at 1e-5, which
 * a flat ellipse (axis ratio 1e5) magnifies into a visible kink at the snapped end point.
 */
const ILL_CONDITIONED_HALF_CHORD = 1e-3;

/**
 * p·q/r (r > 0) without a spurious overflow or underflow in the intermediate product: the
 * first evaluation order whose intermediate stays in the normal range is used. The result is
 * ±Infinity only if the exact value exceeds the double range.
 */
function mulDiv(p: number, q: number, r: number): number {
  if (p === 0 || q === 0) return 0;
  const inRange = (v: number) => Number.isFinite(v) && Math.abs(v) >= 2 ** -1000;
  const pq = p * q;
  if (inRange(pq)) return pq / r;
  const pr = p / r;
  if (inRange(pr)) return pr * q;
  return p * (q / r);
}

/**
 * Appends the cubic approximation of the SVG arc command `A rx ry rotation largeArc sweep x y`
 * drawn from (x0, y0) to `out`, following SVG 1.1 Appendix F.6:
 *
 * - end point equal to the start point (exactly): the arc is omitted, nothing is appended
 *   (F.6.2);
 * - rx = 0 or ry = 0: a straight line, appended as an exact cubic (F.6.2);
 * - negative radii: their absolute values are used (F.6.6 step 1);
 * - radii too small to reach the end point are scaled up uniformly by √Λ,
 *   Λ = x1′²/rx² + y1′²/ry² (F.6.6 step 3), so the arc is then half an ellipse.
 *
 * Method: the end point is mapped into the ellipse's unit-circle frame (p ↦ diag(1/rx, 1/ry)·
 * R(−φ)·(p − p0)), where the arc is a circular arc with the same flags; the library converts
 * that circular arc into ⌈|Δθ|/90°⌉ equal pieces with handle length (4/3)·tan(Δθ/4) (for an
 * exactly 90° piece it uses Mortensen's 0.551915024494 instead), and the control points are
 * mapped back by the inverse affine map, which is exact for Bézier curves. This is the
 * library's own construction, but the library only ever sees a circle of radius 1 and a chord
 * of length ≤ 2, computed from ratios, so extreme radii or coordinates (1e200, 1e-300) do not
 * overflow its squares (left alone, it returns NaN, or silently nothing, beyond about 1e154).
 * The radial error relative to the radius is at most 2.71e-4 for a 90° piece (1.96e-4 with
 * Mortensen's constant) and falls as Δθ⁶ for shorter pieces (3.3e-8 for 20°).
 *
 * Arcs whose chord is tiny next to the radii (half-chord h < 1e-3 in the unit frame) are
 * done here, from the well-conditioned centre c = e/2 ± √(1 − h²)·n (F.6.5.2 rewritten with
 * the unit chord e and its unit normal n): the small arc is the single standard cubic with
 * handles (4/3)·tan(Δθ/4) along the tangents, Δθ = 2·asin(h); the large arc is split at the
 * point opposite the start, giving two well-conditioned half arcs for the library.
 * The last end point is set to (x, y) exactly.
 *
 * Library quirk guarded here: svg-arc-to-cubic-bezier 3.2.0 compares the flags with `=== 0` /
 * `=== 1`, so the booleans svg-path-parser produces would silently skip its sweep-direction
 * fix for arcs over 180°; the flags are passed as the numbers 0 and 1.
 *
 * Limitation: when the arc's true geometry leaves the double range (radii scaled up by F.6.6
 * beyond 1.8e308, e.g. ry = 5e-324 tilted against a 1e200 chord), one piece of NaNs is
 * appended, which parsePath reports as 'non-finite' rather than dropping the arc silently.
 *
 * @param out - array to append 6 numbers per piece to (c1x, c1y, c2x, c2y, x, y)
 * @param x0 - current point x
 * @param y0 - current point y
 * @param rx - x radius (any sign; 0 means a line)
 * @param ry - y radius (any sign; 0 means a line)
 * @param rotation - x-axis rotation in degrees
 * @param largeArc - SVG large-arc-flag
 * @param sweep - SVG sweep-flag (true: angle increasing, i.e. clockwise on screen, y down)
 * @param x - end point x
 * @param y - end point y
 * @returns `out`
 * @see W3C, "Scalable Vector Graphics (SVG) 1.1 (Second Edition)", 2011, Appendix F.6.5–F.6.6;
 *      S. Mortensen, "Approximate a circle with cubic Bézier curves", 2012
 *      (https://spencermortensen.com/articles/bezier-circle/).
 * @internal
 */
export function arcToCubic(
  out: number[],
  x0: number,
  y0: number,
  rx: number,
  ry: number,
  rotation: number,
  largeArc: boolean,
  sweep: boolean,
  x: number,
  y: number,
): number[] {
  if (x === x0 && y === y0) return out;
  rx = Math.abs(rx);
  ry = Math.abs(ry);
  if (rx === 0 || ry === 0) return lineToCubic(out, x0, y0, x, y);

  const phi = (rotation * 2 * Math.PI) / 360; // the library's expression
  const cos = Math.cos(phi);
  const sin = Math.sin(phi);
  // Half chord, rotated into the ellipse's axes, as c·(a, b) with |a|, |b| ≤ √2; halving
  // first keeps x − x0 from overflowing.
  const hx = x / 2 - x0 / 2;
  const hy = y / 2 - y0 / 2;
  const c = Math.max(Math.abs(hx), Math.abs(hy));
  if (c === 0) return lineToCubic(out, x0, y0, x, y); // chord below double resolution
  const a = (cos * hx + sin * hy) / c;
  const b = (-sin * hx + cos * hy) / c;
  // In the unit-circle frame the half chord is u = (a·c/rx, b·c/ry), of length h. Its pieces
  // are formed without h itself, which can over- or underflow when a radius is far from the
  // chord: wx = rx·h and wy = ry·h (the radii after an F.6.6 scale-up), then h = wx/rx and the
  // direction d = u/h = (a·c/wx, b·c/wy), whose components are at most 1 in magnitude.
  const wx = Math.hypot(a * c, mulDiv(b * c, rx, ry));
  const wy = Math.hypot(mulDiv(a * c, ry, rx), b * c);
  if (wx === 0 || wy === 0) return lineToCubic(out, x0, y0, x, y); // chord below resolution
  if (!Number.isFinite(wx) || !Number.isFinite(wy)) {
    out.push(NaN, NaN, NaN, NaN, NaN, NaN); // the scaled-up ellipse exceeds the double range
    return out;
  }
  const h = wx / rx;
  const dx = (a * c) / wx;
  const dy = (b * c) / wy;

  const pieces: CubicPiece[] = [];
  const sweepFlag = sweep ? 1 : 0;
  // Unit-frame output is scaled back by (sx, sy), then rotated by φ.
  let sx = rx;
  let sy = ry;
  if (h >= 1) {
    // F.6.6 step 3: radii too small. The arc is half of the ellipse with radii (wx, wy); in
    // that ellipse's unit frame the chord is 2·d.
    sx = wx;
    sy = wy;
    pieces.push(...arcToBezier({ px: 0, py: 0, cx: 2 * dx, cy: 2 * dy, rx: 1, ry: 1, largeArcFlag: 0, sweepFlag }));
  } else if (h >= ILL_CONDITIONED_HALF_CHORD) {
    pieces.push(...arcToBezier({
      px: 0, py: 0, cx: 2 * h * dx, cy: 2 * h * dy, rx: 1, ry: 1, largeArcFlag: largeArc ? 1 : 0, sweepFlag,
    }));
  } else {
    // Tiny chord e = 2h·d. Centre c = e/2 + σ·√(1 − h²)·(−dy, dx), σ = +1 when the flags
    // differ (F.6.5.2).
    const ex = 2 * h * dx;
    const ey = 2 * h * dy;
    const w = (largeArc !== sweep ? 1 : -1) * Math.sqrt(1 - h * h);
    const ccx = ex / 2 - w * dy;
    const ccy = ey / 2 + w * dx;
    if (!largeArc) {
      // One cubic: tangents ⊥ radii, turned the way the sweep goes; α = 2·asin(h) ≤ 0.002 rad.
      const k = (4 / 3) * Math.tan(Math.asin(h) / 2);
      const turn = sweep ? 1 : -1;
      const t0x = -turn * (0 - ccy), t0y = turn * (0 - ccx);
      const t3x = -turn * (ey - ccy), t3y = turn * (ex - ccx);
      pieces.push({ x1: k * t0x, y1: k * t0y, x2: ex - k * t3x, y2: ey - k * t3y, x: ex, y: ey });
    } else {
      // Through the antipode A = 2c of the start: two halves the library handles well.
      const ax = 2 * ccx;
      const ay = 2 * ccy;
      const first = arcToBezier({ px: 0, py: 0, cx: ax, cy: ay, rx: 1, ry: 1, largeArcFlag: 0, sweepFlag });
      if (first.length > 0) first[first.length - 1] = { ...first[first.length - 1], x: ax, y: ay };
      pieces.push(...first);
      pieces.push(...arcToBezier({ px: ax, py: ay, cx: ex, cy: ey, rx: 1, ry: 1, largeArcFlag: 0, sweepFlag }));
    }
  }

  const put = (ux: number, uy: number) => {
    const vx = ux * sx;
    const vy = uy * sy;
    out.push(x0 + (cos * vx - sin * vy), y0 + (sin * vx + cos * vy));
  };
  for (const p of pieces) {
    put(p.x1, p.y1);
    put(p.x2, p.y2);
    put(p.x, p.y);
  }
  if (pieces.length > 0) {
    out[out.length - 2] = x;
    out[out.length - 1] = y;
  }
  return out;
}

/** One piece as the library returns it. */
type CubicPiece = ReturnType<typeof arcToBezier>[number];
