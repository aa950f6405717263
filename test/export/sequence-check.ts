// Test helper of the sequence export suites (sequence.browser.test.ts, sequence-engines.test.ts):
// real sequences with unequal per-step timing, the times to check (every keyframe, halfway
// between, and either side of every junction), the sequence player's drawing at a time, and two
// comparisons:
//
// - against the player, point by point (path-compare's frameDistance) once segments of zero
//   length are dropped on both sides: a slot's padding (zero-length segments at its end point)
//   and a span of zero width the player skips are then gone, a slot the step does not use is a
//   lone point (frameDistance lets left-over points be), and what remains has the step's own
//   layout, so any drift of any point counts;
// - across a junction, by ink: the two sides list the same shape in different contours (the
//   step that ends, the step that starts), so no point-by-point match exists. Both drawings are
//   filled (or stroked) by resvg on a fine raster (16 pixels per output pixel) and the distance
//   between the two inked regions measured (how far an inked pixel of one lies from the other's
//   ink, both ways: a Hausdorff distance of the regions, to 1/16 px).
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { Resvg } from '@resvg/resvg-js';
import { blendSequence } from '../../src/blend/blend-sequence.js';
import { JUNCTION } from '../../src/export/sample-sequence.js';
import type { EasingName } from '../../src/export/options.js';
import type { Sampling } from '../../src/export/sample.js';
import type { BlendSequenceV1 } from '../../src/format/types.js';
import { easings } from '../../src/player/index.js';
import { intrinsic } from '../../src/player/intrinsic.js';
import { sequencePathAt, sequencePlace } from '../../src/player/sequence.js';
import { expect } from 'vitest';
import { frameDistance, subpaths, type Subpath } from './path-compare.js';

const mdi = (name: string) => [...readFileSync(resolve(import.meta.dirname, `../../node_modules/@mdi/svg/svg/${name}.svg`), 'utf8').matchAll(/<path\b[^>]*\sd="([^"]*)"/g)].map((m) => m[1]).join(' ');
const tinos = (JSON.parse(readFileSync(resolve(import.meta.dirname, '../fixtures/glyphs/tinos.json'), 'utf8')) as { glyphs: { char: string; d: string }[] }).glyphs;
const glyph = (c: string) => tinos.find((g) => g.char === c)!.d;

/** A sequence to export, and its per-step timing as the exporters and the player take it. */
export interface Case {
  readonly name: string;
  readonly seq: BlendSequenceV1;
  readonly steps: Array<{ duration: number; easing: EasingName }>;
  /** Output width in pixels (the tolerance's pixels), or the view box's width. */
  readonly width?: number;
}

/** The timing of a case for the player (sequencePathAt). */
export const playerTiming = (c: Case) => ({ durations: c.steps.map((x) => x.duration), easings: c.steps.map((x) => easings[x.easing]) });

let cached: Case[] | undefined;
/** Two filled sequences (mdi icons with a loop, Tinos glyphs) and a stroke one, each of unequal steps. */
export function cases(): Case[] {
  cached ??= [
    {
      name: 'mdi weather-sunny → weather-night → weather-cloudy (loop)',
      seq: blendSequence([mdi('weather-sunny'), mdi('weather-night'), mdi('weather-cloudy')], { loop: true }),
      steps: [{ duration: 400, easing: 'linear' }, { duration: 900, easing: 'easeInOut' }, { duration: 600, easing: 'easeOut' }],
    },
    {
      name: 'Tinos glyphs A → B → C',
      seq: blendSequence([glyph('A'), glyph('B'), glyph('C')]),
      steps: [{ duration: 700, easing: 'easeIn' }, { duration: 300, easing: 'linear' }],
      // 120 px wide (the glyphs are 700 units): an icon-sized output, and a raster of it that is quick.
      width: 120,
    },
    {
      // Two strokes, one, one, two: step 1 (one stroke to one) leaves slot 1 unused in the
      // middle of the run; steps 0 and 2 have a stroke vanishing and one appearing.
      name: 'strokes: cross → slash → bar → cross',
      seq: blendSequence(['M4 4L20 20M20 4L4 20', 'M4 20L20 4', 'M4 12L20 12', 'M4 4L20 20M20 4L4 20'], { paint: 'stroke', stroke: { width: [2, 2], cap: 'round', join: 'round' } }),
      steps: [{ duration: 500, easing: 'linear' }, { duration: 250, easing: 'easeInOut' }, { duration: 750, easing: 'linear' }],
    },
  ];
  return cached;
}

/** Run progress of every junction (where a step ends and the next starts), from the keyframes. */
export function junctions(s: Sampling): number[] {
  const out: number[] = [];
  const ks = s.keyframes;
  for (let i = 1; i < ks.length; i++) if (Math.abs(ks[i].s - ks[i - 1].s - JUNCTION) < 1e-12) out.push(ks[i - 1].s);
  return out;
}

/**
 * A time to check: progress s, and what it is: a keyframe, between two, beside a junction, or
 * the junction keyframe itself (s = J: the engine draws the ending step's listing of the shape,
 * the player the next step's at t = 0; the same shape, in other contours).
 */
export interface When { s: number; kind: 'key' | 'between' | 'junction' | 'junction-key' }

/**
 * Every keyframe, halfway between neighbours (except across a junction), and J − 1e-4, J + 2e-6,
 * J + 1e-4 at every junction J. The junction instant itself (J to J + JUNCTION, where an engine
 * interpolates between the two listings of the shape) is never seen on a display, and an engine
 * that writes its times rounded (CSS percentages to 1e-8 of the run, SMIL key times and Lottie
 * frames alike) moves it by that much: for such an engine (`rounded`, the rounding's size) the
 * junction keyframe is checked that much before J, point by point against the ending step; for
 * an engine of exact times (Skia) at J itself, by ink. The next step's first keyframe (J +
 * JUNCTION) is left to J + 2e-6.
 */
export function checkTimes(s: Sampling, rounded = 0): When[] {
  const ks = s.keyframes.map((k) => k.s);
  const js = new Set(junctions(s));
  const out: When[] = [];
  ks.forEach((x, i) => {
    if (js.has(x)) out.push(rounded > 0 ? { s: x - 2 * rounded, kind: 'junction' } : { s: x, kind: 'junction-key' });
    else if (!(i > 0 && js.has(ks[i - 1]))) out.push({ s: x, kind: 'key' });
  });
  ks.slice(1).forEach((x, i) => {
    if (x - ks[i] > 2 * JUNCTION) out.push({ s: (ks[i] + x) / 2, kind: 'between' });
  });
  for (const j of junctions(s)) for (const d of [-1e-4, 2e-6, 1e-4]) out.push({ s: j + d, kind: 'junction' });
  return out;
}

/**
 * A drawing without its segments of zero length (all six numbers at the current point), or of
 * a length within `tol` (all three points within tol of the current point: the segment draws
 * nothing farther than tol from it, and a span the player skips at a keyframe has about that
 * width a rounding of the time later).
 */
export function withoutNullSegments(d: Subpath[], tol = 1e-9): Subpath[] {
  return d.map(({ pts, closed }) => {
    const out = [pts[0], pts[1]];
    for (let j = 2; j < pts.length; j += 6) {
      const x = out[out.length - 2], y = out[out.length - 1];
      const seg = pts.slice(j, j + 6);
      if (!seg.every((v, m) => m % 2 === 1 || Math.hypot(v - x, seg[m + 1] - y) <= tol)) out.push(...seg);
    }
    return { pts: out, closed };
  });
}

/** The sequence player's drawing at progress s (document units), as subpaths. */
export function playerDrawing(c: Case, s: number): Subpath[] {
  return subpaths(sequencePathAt(c.seq, s, playerTiming(c), { intrinsic }));
}

/** The sequence player's step at progress s. */
export const stepAt = (c: Case, s: number) => sequencePlace(c.seq, s, playerTiming(c)).step;

/** Whether every point of a subpath lies within `tol` of its first. */
const within = (p: Subpath, tol: number) => p.pts.every((v, m) => m % 2 === 1 || Math.hypot(v - p.pts[0], p.pts[m + 1] - p.pts[1]) <= tol);

/**
 * Distance (the drawing's units) between the player's drawing and an engine's, null segments
 * dropped on both sides. With `tol`, a subpath within tol of a point is dropped on either side:
 * it paints nothing farther than tol from that point (a fill's contour just past or just before
 * its collapsed end, which the player leaves out and an engine draws, or the other way round,
 * when the engine's time is a rounding away from a keyframe's). A stroke drawn that small is a
 * dot: the shown-strokes count catches those, away from the switches. `collapsed` (tol unless
 * given) is that size for whole subpaths: checkEngine drops contours within the between-keyframes
 * bound of a point at keyframes too, since an engine whose clock rounds (SMIL's microsecond)
 * draws a keyframe a little off its time, when a collapsing contour can have moved more than
 * 0.002 units yet paints nothing.
 */
export function distanceToPlayer(want: Subpath[], got: Subpath[], tol = 0, collapsed = tol): number {
  const keep = (d: Subpath[]) => withoutNullSegments(d, Math.max(1e-9, tol / 2)).filter((p) => !(collapsed > 0 && within(p, collapsed)));
  return frameDistance(keep(want), keep(got));
}

/** Path data of subpaths. */
export const dataOf = (d: Subpath[]) => d.map(({ pts, closed }) => `M${pts[0]} ${pts[1]}${pts.length > 2 ? `C${pts.slice(2).join(' ')}` : ''}${closed ? 'Z' : ''}`).join('');

/** Fine pixels per output pixel of the ink comparison. */
const FINE = 16;

/** Inked fine pixels (coverage ≥ 1/2) of a drawing in output pixels, painted as the export paints it. */
function ink(d: Subpath[], w: number, h: number, paint: { fillRule: string } | { width: number; cap: string; join: string }): Uint8Array {
  const W = Math.ceil(w * FINE), H = Math.ceil(h * FINE);
  const style = 'fillRule' in paint
    ? `fill="#000" fill-rule="${paint.fillRule}"`
    : `fill="none" stroke="#000" stroke-width="${paint.width}" stroke-linecap="${paint.cap}" stroke-linejoin="${paint.join}"`;
  // Points (unused slots, collapsed parts) draw nothing filled; stroked, the export hides them
  // (a caller passes only what is shown), so they are left out here.
  const drawn = withoutNullSegments(d).filter((p) => p.pts.length > 2);
  const svg = `<svg xmlns="http://www.w3.org/2000/svg" width="${W}" height="${H}" viewBox="0 0 ${w} ${h}"><path d="${dataOf(drawn)}" ${style}/></svg>`;
  const rgba = new Resvg(svg, { fitTo: { mode: 'original' } }).render().pixels;
  const out = new Uint8Array(W * H);
  for (let i = 0; i < out.length; i++) out[i] = rgba[4 * i + 3] >= 128 ? 1 : 0;
  return out;
}

/**
 * How far apart two drawings' ink is, in output pixels: the largest distance from an inked fine
 * pixel of either to the nearest inked one of the other (searched up to 4 px; farther is 4).
 */
export function inkDistance(a: Subpath[], b: Subpath[], w: number, h: number, paint: Parameters<typeof ink>[3]): number {
  const W = Math.ceil(w * FINE), H = Math.ceil(h * FINE);
  const p = ink(a, w, h, paint), q = ink(b, w, h, paint);
  const R = 4 * FINE;
  let worst = 0;
  const from = (x: Uint8Array, y: Uint8Array) => {
    for (let i = 0; i < x.length; i++) {
      if (!x[i] || y[i]) continue;
      const cx = i % W, cy = (i / W) | 0;
      let best = R * R;
      for (let dy = -R; dy <= R; dy++) {
        const yy = cy + dy;
        if (yy < 0 || yy >= H || dy * dy >= best) continue;
        for (let dx = -R; dx <= R; dx++) {
          const xx = cx + dx;
          if (xx < 0 || xx >= W) continue;
          const r = dx * dx + dy * dy;
          if (r < best && y[yy * W + xx]) best = r;
        }
      }
      worst = Math.max(worst, Math.sqrt(best) / FINE);
    }
  };
  from(p, q);
  from(q, p);
  return worst;
}

/** At a keyframe: the player's numbers, up to float32 storage and the engines' own rounding (document units). */
export const AT_KEY = 2e-3;
/** Between keyframes (and beside a junction): the export's tolerance, 5 % slack as the export suites allow, plus that rounding (px). */
export const BETWEEN_PX = 0.25 * 1.05;
/** Across a junction, by ink: 0.25 px (the raster reads to 1/16 px). */
export const JUMP_PX = 0.25;

/** The largest deviations per engine and case, in output px (at keys: document units), for the report. */
export const measured: Record<string, Record<string, number>> = {};

/**
 * Every check of one engine's playing of one case. `draw(s)` is what the engine shows at run
 * progress s (hidden parts left out), in document units; `at` the times to check (default
 * checkTimes); `switches` instants where a stroked part's visibility switches (the engine may
 * show either side there: the count of shown strokes is not checked within `slack` of them).
 */
export function checkEngine(label: string, c: Case, s: Sampling, draw: (x: number) => Subpath[] | Drawn, at: When[] = checkTimes(s), switches: number[] = [], slack = 1e-6): void {
  const [vx, vy] = s.viewBox;
  const px = (d: Subpath[]) => d.map((p) => ({ ...p, pts: p.pts.map((v, m) => (v - (m % 2 ? vy : vx)) * s.scale) }));
  const stroke = c.seq.steps[0].stroke;
  const paint = stroke ? { width: stroke.width[0] * s.scale, cap: stroke.cap, join: stroke.join } : { fillRule: c.seq.steps[0].fillRule };
  const m = (measured[label] ??= {});
  const note = (k: string, v: number) => (m[k] = Math.max(m[k] ?? 0, v));
  const drawn = new Map<number, Drawn>();
  const drawnAt = (x: number) => {
    let d = drawn.get(x);
    if (!d) {
      const r = draw(x);
      drawn.set(x, (d = Array.isArray(r) ? { s: x, d: r } : r));
    }
    return d;
  };
  const drawAt = (x: number) => drawnAt(x).d;
  for (const w0 of at) {
    // The time the engine drew (its own clock's, if it rounds the one asked for).
    const { s: when, d: got } = drawnAt(w0.s);
    const w = { ...w0, s: when };
    const want = playerDrawing(c, w.s);
    const where = `${label} at s = ${w.s} (${w.kind}, step ${stepAt(c, w.s)})`;
    if (w.kind === 'junction-key') {
      const d = inkDistance(px(want), px(got), s.width, s.height, paint);
      note('junction keyframe vs player, ink px', d);
      expect(d, where).toBeLessThanOrEqual(JUMP_PX);
      continue;
    }
    const d = distanceToPlayer(want, got, w.kind === 'key' ? AT_KEY : BETWEEN_PX / s.scale, BETWEEN_PX / s.scale);
    if (w.kind === 'key') {
      note('at keyframes, units', d);
      expect(d, where).toBeLessThanOrEqual(AT_KEY);
    } else {
      note(w.kind === 'between' ? 'between keyframes, px' : 'beside junctions, px', d * s.scale);
      expect(d * s.scale, where).toBeLessThanOrEqual(BETWEEN_PX + AT_KEY * s.scale);
    }
    // A stroke sequence shows a stroke exactly where the player draws one (a point stroked with round caps would show as a dot).
    if (stroke && !switches.some((x) => Math.abs(x - w.s) <= slack)) expect(got.length, `${where}: shown strokes`).toBe(want.length);
  }
  // No jump at a junction: what the engine draws just before and just after it paints the same shape.
  for (const j of junctions(s)) {
    for (const after of [2e-6, 1e-4]) {
      const d = inkDistance(px(drawAt(j - 1e-4)), px(drawAt(j + after)), s.width, s.height, paint);
      note('jump across a junction, ink px', d);
      expect(d, `${label}: junction at ${j}, before vs ${after} after`).toBeLessThanOrEqual(JUMP_PX);
    }
  }
}

/** What an engine drew, and at which progress of the run (when its clock rounds the time asked for). */
export interface Drawn { s: number; d: Subpath[] }

/** Every instant where some slot's visibility switches (the ends of its hidden intervals). */
export function switchesOf(s: Sampling): number[] {
  return s.hidden.flatMap((h) => (h.intervals ?? []).flat());
}
