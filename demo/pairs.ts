// The from/to pairs the blend gallery offers: Courier Prime → Tinos glyphs and icon pairs
// across Material Design Icons and Bootstrap Icons, all from test/fixtures.

import courierPrime from '../test/fixtures/glyphs/courier-prime.json' with { type: 'json' };
import tinos from '../test/fixtures/glyphs/tinos.json' with { type: 'json' };
import iconFile from '../test/fixtures/icons/icons.json' with { type: 'json' };
import iconPairs from '../test/fixtures/icons/pairs.json' with { type: 'json' };
import type { FillRule } from '../src/shape/types.js';
import { controlBounds } from '../src/shape/control-bounds.js';
import { parsePath } from '../src/svg/parse-path.js';
import { contoursToPathData } from '../src/svg/serialize.js';

/** One end of a blend: SVG path data with its fill rule. */
export interface ShapeSource {
  readonly label: string;
  readonly d: string;
  readonly fillRule: FillRule;
}

/** A pair to blend, with the frame to draw it in. */
export interface BlendPair {
  readonly id: string;
  readonly title: string;
  readonly group: 'glyphs' | 'icons' | 'custom';
  readonly from: ShapeSource;
  readonly to: ShapeSource;
  /** [minX, minY, width, height], square, covering both ends with a margin. */
  readonly viewBox: readonly [number, number, number, number];
  /** y of the baseline for glyph pairs. */
  readonly baseline?: number;
}

interface GlyphRecord { char: string; d: string }
interface IconRecord { name: string; viewBox: number[]; fillRule: string; d: string }

const COURIER = (courierPrime as { glyphs: GlyphRecord[] }).glyphs;
const TINOS = (tinos as { glyphs: GlyphRecord[] }).glyphs;
const ICONS = (iconFile as { icons: IconRecord[] }).icons;

/** Every character both glyph fixtures have. */
export const GLYPH_CHARS = [...'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789'];

/** Glyph pairs shown as cards (the rest are in the "more glyphs" list). */
export const FEATURED_GLYPHS = [...'agReSBQkM258'];

/** Icon pairs a designer would morph between (test/fixtures/icons/pairs.json, shared with the tests and benchmarks). */
export const ICON_PAIRS: ReadonlyArray<readonly [string, string]> = iconPairs.pairs as Array<[string, string]>;

/** Icons are blended in a common 1000-unit box (mdi draws in 24 units, Bootstrap in 16). */
export const ICON_UNITS = 1000;

/**
 * A square frame around both ends' control points with a margin of `pad` of the larger side.
 * @throws SvgPathError if either path data cannot be parsed
 */
export function pairViewBox(a: string, b: string, pad = 0.08): [number, number, number, number] {
  const pts = [...parsePath(a), ...parsePath(b)].flatMap((c) => c.points);
  if (pts.length === 0) return [0, 0, 1, 1];
  const box = controlBounds(pts);
  const w = box.maxX - box.minX;
  const h = box.maxY - box.minY;
  const size = Math.max(w, h, 1e-9) * (1 + 2 * pad);
  return [(box.minX + box.maxX) / 2 - size / 2, (box.minY + box.maxY) / 2 - size / 2, size, size];
}

/** Path data scaled (and moved) so that `viewBox` becomes [0, 0, units, units] (its larger side). */
export function scaleToUnits(d: string, viewBox: readonly number[], units = ICON_UNITS): string {
  const [x, y, w, h] = viewBox;
  const s = units / Math.max(w, h);
  return contoursToPathData(parsePath(d).map((c) => ({
    closed: c.closed,
    points: c.points.map((v, i) => Math.round((i % 2 ? v - y : v - x) * s * 1000) / 1000),
  })));
}

function iconSource(name: string): ShapeSource {
  const i = ICONS.find((x) => x.name === name);
  if (!i) throw new Error(`no icon ${name} in the fixtures`);
  return { label: name, d: scaleToUnits(i.d, i.viewBox), fillRule: i.fillRule === 'evenodd' ? 'evenodd' : 'nonzero' };
}

/** The pair Courier Prime `ch` → Tinos `ch`. */
export function glyphPair(ch: string): BlendPair {
  const a = COURIER.find((g) => g.char === ch);
  const b = TINOS.find((g) => g.char === ch);
  if (!a || !b) throw new Error(`no glyph ${ch} in the fixtures`);
  return {
    id: `glyph-${ch}`,
    title: `“${ch}”`,
    group: 'glyphs',
    from: { label: `Courier Prime “${ch}”`, d: a.d, fillRule: 'nonzero' },
    to: { label: `Tinos “${ch}”`, d: b.d, fillRule: 'nonzero' },
    viewBox: pairViewBox(a.d, b.d),
    baseline: 800,
  };
}

/** An icon pair by the two icons' names (e.g. 'mdi/cog', 'bi/gear-fill'). */
export function iconPair(from: string, to: string): BlendPair {
  const a = iconSource(from);
  const b = iconSource(to);
  const m = 0.06 * ICON_UNITS;
  return {
    id: `icon-${from}>${to}`,
    title: `${from} → ${to}`,
    group: 'icons',
    from: a,
    to: b,
    viewBox: [-m, -m, ICON_UNITS + 2 * m, ICON_UNITS + 2 * m],
  };
}

/** A pair from the user's own path data. */
export function customPair(from: ShapeSource, to: ShapeSource): BlendPair {
  return { id: 'custom', title: 'your shapes', group: 'custom', from, to, viewBox: pairViewBox(from.d, to.d) };
}

/** The gallery's pairs: featured glyphs, then every icon pair. */
export function galleryPairs(): BlendPair[] {
  return [...FEATURED_GLYPHS.map(glyphPair), ...ICON_PAIRS.map(([a, b]) => iconPair(a, b))];
}
