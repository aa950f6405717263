// The from/to pairs the blend gallery offers: Courier Prime → Tinos glyphs, filled icon pairs
// across Material Design Icons and Bootstrap Icons, and stroke icon pairs (Lucide, Tabler
// outline, Feather, read from their SVG files), all from test/fixtures.

import courierPrime from '../test/fixtures/glyphs/courier-prime.json' with { type: 'json' };
import tinos from '../test/fixtures/glyphs/tinos.json' with { type: 'json' };
import iconFile from '../test/fixtures/icons/icons.json' with { type: 'json' };
import iconPairs from '../test/fixtures/icons/pairs.json' with { type: 'json' };
import strokeIcons from '../test/fixtures/icons/stroke-icons.json' with { type: 'json' };
import type { StrokeV1 } from '../src/format/types.js';
import type { FillRule } from '../src/shape/types.js';
import { controlBounds } from '../src/shape/control-bounds.js';
import { parsePath } from '../src/svg/parse-path.js';
import { shapeFromSvgText } from './svg-file.js';
import { ICON_UNITS, scaleToUnits } from './units.js';

export { ICON_UNITS, scaleToUnits };

/** One end of a blend: SVG path data with its fill rule, or centre lines with their stroke. */
export interface ShapeSource {
  readonly label: string;
  readonly d: string;
  readonly fillRule: FillRule;
  /** 'stroke': the path data are centre lines drawn with `stroke` (absent: filled). */
  readonly paint?: 'fill' | 'stroke';
  readonly stroke?: { readonly width: number; readonly cap: StrokeV1['cap']; readonly join: StrokeV1['join'] } | null;
}

/** A pair to blend, with the frame to draw it in. */
export interface BlendPair {
  readonly id: string;
  readonly title: string;
  readonly group: 'glyphs' | 'icons' | 'strokes' | 'custom' | 'text';
  readonly from: ShapeSource;
  readonly to: ShapeSource;
  /** [minX, minY, width, height], covering both ends with a margin: square, but TEXT_ASPECT wide for text. */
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

/** Stroke icon pairs (test/fixtures/icons/stroke-icons.json: Lucide, Tabler outline, Feather). */
export const STROKE_PAIRS: ReadonlyArray<readonly [string, string]> = strokeIcons.pairs as Array<[string, string]>;

/** Where the stroke icons come from, for the page. */
export const STROKE_PROVENANCE = Object.values(strokeIcons.sets).map((s) => `${s.package} ${s.version} (${s.license})`).join(' · ');

/** A stroke icon read from its whole SVG file, as a user's file is read. */
function strokeSource(name: string): ShapeSource {
  const i = strokeIcons.icons.find((x) => x.name === name);
  if (!i) throw new Error(`no stroke icon ${name} in the fixtures`);
  const r = shapeFromSvgText(i.svg, i.file);
  if (r.paint !== 'stroke' || !r.d) throw new Error(`${i.file} did not read as strokes: ${r.notes.join('; ')}`);
  return { label: name, d: r.d, fillRule: r.fillRule, paint: 'stroke', stroke: r.stroke };
}

/** A stroke icon pair by name (e.g. 'lucide/sun', 'lucide/moon'): blended as centre lines. */
export function strokePair(from: string, to: string): BlendPair {
  const m = 0.06 * ICON_UNITS;
  return {
    id: `stroke-${from}>${to}`,
    title: `${from} → ${to}`,
    group: 'strokes',
    from: strokeSource(from),
    to: strokeSource(to),
    viewBox: [-m, -m, ICON_UNITS + 2 * m, ICON_UNITS + 2 * m],
  };
}

/** The width / height of a text pair's frame (the stage is this shape in text mode: style.css). */
export const TEXT_ASPECT = 12 / 5;

/**
 * A text blend's pair, made from its document's ends (`from.d`, `to.d`: the words as laid out):
 * the frame covers both with a margin and is widened (or heightened) to TEXT_ASPECT about them.
 */
export function textPair(title: string, from: ShapeSource, to: ShapeSource, baseline: number): BlendPair {
  const pts = [...parsePath(from.d), ...parsePath(to.d)].flatMap((c) => c.points);
  const box = pts.length ? controlBounds(pts) : { minX: 0, minY: 0, maxX: 1, maxY: 1 };
  const pad = 0.06 * Math.max(box.maxX - box.minX, box.maxY - box.minY);
  let w = box.maxX - box.minX + 2 * pad;
  let h = box.maxY - box.minY + 2 * pad;
  if (w / h > TEXT_ASPECT) h = w / TEXT_ASPECT;
  else w = h * TEXT_ASPECT;
  const viewBox: [number, number, number, number] = [(box.minX + box.maxX) / 2 - w / 2, (box.minY + box.maxY) / 2 - h / 2, w, h];
  return { id: 'text', title, group: 'text', from, to, viewBox, baseline };
}

/** A pair from the user's own path data. */
export function customPair(from: ShapeSource, to: ShapeSource): BlendPair {
  const viewBox = pairViewBox(from.d, to.d);
  // Typed centre lines with no file to give their stroke: round, 1/12 of the frame (an icon's 2 of 24).
  const stroked = (s: ShapeSource): ShapeSource => (s.paint === 'stroke' && !s.stroke ? { ...s, stroke: { width: viewBox[2] / 12, cap: 'round', join: 'round' } } : s);
  return { id: 'custom', title: 'your shapes', group: 'custom', from: stroked(from), to: stroked(to), viewBox };
}

/** The gallery's pairs: featured glyphs, every filled icon pair, then the stroke icon pairs. */
export function galleryPairs(): BlendPair[] {
  return [...FEATURED_GLYPHS.map(glyphPair), ...ICON_PAIRS.map(([a, b]) => iconPair(a, b)), ...STROKE_PAIRS.map(([a, b]) => strokePair(a, b))];
}
