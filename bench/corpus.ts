// The benchmark corpus, each pair with its provenance.
// Glyphs: Courier Prime 400 → Tinos 400 (the paper's Courier → Times case in open fonts; both
// OFL-1.1, from @fontsource/courier-prime@5.3.0 and @fontsource/tinos@5.3.0, extracted into
// test/fixtures/glyphs by scripts/extract-glyphs.mjs). Icons: designer-style pairs across
// @mdi/svg@7.4.47 (Apache-2.0) and bootstrap-icons@1.13.2 (MIT), from test/fixtures/icons,
// scaled to a 1000-unit box.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { parsePath } from '../src/svg/parse-path.js';
import { contoursToPathData } from '../src/svg/serialize.js';

const fx = resolve(process.cwd(), 'test/fixtures');
const glyphs = (f: string) => JSON.parse(readFileSync(resolve(fx, 'glyphs', f), 'utf8')).glyphs as Array<{ char: string; d: string }>;
const courier = glyphs('courier-prime.json');
const tinos = glyphs('tinos.json');
const icons = JSON.parse(readFileSync(resolve(fx, 'icons/icons.json'), 'utf8')).icons as Array<{ name: string; viewBox: number[]; d: string }>;

export interface Pair { name: string; kind: 'glyph' | 'icon' | 'synthetic'; from: string; to: string }

export const GLYPH_PAIRS: Pair[] = [...'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789'].map((ch) => ({
  name: ch, kind: 'glyph', from: courier.find((g) => g.char === ch)!.d, to: tinos.find((g) => g.char === ch)!.d,
}));

const iconD = (name: string) => {
  const i = icons.find((x) => x.name === name)!;
  const s = 1000 / i.viewBox[2];
  return contoursToPathData(parsePath(i.d).map((c) => ({ closed: c.closed, points: c.points.map((x) => x * s) })));
};

const iconPairs = JSON.parse(readFileSync(resolve(fx, 'icons/pairs.json'), 'utf8')).pairs as Array<[string, string]>;

export const ICON_PAIRS: Pair[] = iconPairs.map(([a, b]) => ({ name: `${a}→${b}`, kind: 'icon', from: iconD(a), to: iconD(b) }));

/**
 * A smooth closed curve of `segments` cubic Béziers through points of r(θ) = 1 + Σ a_k cos(kθ + φ_k)
 * (Catmull-Rom tangents): a stand-in of the paper's butterfly (84 cubics) and moth (45), whose
 * outlines we do not have. Deterministic for a given seed.
 */
export function syntheticOutline(segments: number, seed: number, size = 1000): string {
  let s = seed >>> 0;
  const rand = () => ((s = (Math.imul(s ^ (s >>> 15), 2246822519) + 0x9e3779b9) >>> 0) / 4294967296);
  const harmonics = Array.from({ length: 5 }, (_, k) => ({ k: k + 2, a: 0.25 * rand() / (k + 1), p: 6.283 * rand() }));
  const pts: Array<[number, number]> = [];
  for (let i = 0; i < segments; i++) {
    const th = (2 * Math.PI * i) / segments;
    const r = 1 + harmonics.reduce((acc, h) => acc + h.a * Math.cos(h.k * th + h.p), 0);
    pts.push([(size / 2) * (1 + 0.8 * r * Math.cos(th)), (size / 2) * (1 + 0.8 * r * Math.sin(th))]);
  }
  const f = (x: number) => Number(x.toFixed(3));
  let d = `M${f(pts[0][0])} ${f(pts[0][1])}`;
  for (let i = 0; i < segments; i++) {
    const p0 = pts[(i - 1 + segments) % segments], p1 = pts[i], p2 = pts[(i + 1) % segments], p3 = pts[(i + 2) % segments];
    const c1 = [p1[0] + (p2[0] - p0[0]) / 6, p1[1] + (p2[1] - p0[1]) / 6];
    const c2 = [p2[0] - (p3[0] - p1[0]) / 6, p2[1] - (p3[1] - p1[1]) / 6];
    d += `C${f(c1[0])} ${f(c1[1])} ${f(c2[0])} ${f(c2[1])} ${f(p2[0])} ${f(p2[1])}`;
  }
  return `${d}Z`;
}

export const BUTTERFLY_PAIR: Pair = { name: 'synthetic 84 × 45 cubics (butterfly/moth-sized)', kind: 'synthetic', from: syntheticOutline(84, 1), to: syntheticOutline(45, 2) };
