// The bundled outlines the demo shows: glyphs of two fonts and filled icons, from test/fixtures.

import courierPrime from '../test/fixtures/glyphs/courier-prime.json' with { type: 'json' };
import tinos from '../test/fixtures/glyphs/tinos.json' with { type: 'json' };
import iconFile from '../test/fixtures/icons/icons.json' with { type: 'json' };
import type { FillRule } from '../src/shape/types.js';
import { controlBounds } from '../src/shape/control-bounds.js';
import { parsePath } from '../src/svg/parse-path.js';

/** One outline to draw: SVG path data and the frame to draw it in. */
export interface GalleryItem {
  readonly name: string;
  readonly d: string;
  readonly fillRule: FillRule;
  /** [minX, minY, width, height] in the item's user units. */
  readonly viewBox: readonly [number, number, number, number];
  /** y of the baseline for glyphs (drawn as a guide), undefined for icons. */
  readonly baseline?: number;
}

/** A titled group of items with a provenance line. */
export interface GalleryGroup {
  readonly title: string;
  readonly meta: string;
  readonly items: readonly GalleryItem[];
}

interface GlyphFile {
  family: string; version: string; license: string; source: string;
  ascender: number; descender: number;
  glyphs: { char: string; advance: number; d: string }[];
}
interface IconFixture {
  name: string; source: string; license: string; fillRule: string;
  viewBox: number[]; d: string;
}

/** Glyphs shown by default: holes, several parts, corners and smooth curves. */
const FEATURED_GLYPHS = ['A', 'B', 'O', 'g', 'i', '8'];
/** Icons shown by default. */
const FEATURED_ICONS = [
  'mdi/heart', 'mdi/cog', 'mdi/lock', 'mdi/paw', 'mdi/ghost', 'mdi/pac-man',
  'bi/heart-fill', 'bi/star-fill', 'bi/gear-fill', 'bi/camera-fill', 'bi/droplet-fill', 'bi/house-fill',
];

function glyphGroup(file: GlyphFile, all: boolean): GalleryGroup {
  // One square frame per font, large enough for every glyph of the font, so all glyphs of a font
  // are drawn at the same scale; centred on the advance width.
  let top = Infinity, bottom = -Infinity, width = 0;
  for (const g of file.glyphs) {
    const b = controlBounds(parsePath(g.d).flatMap((c) => c.points));
    top = Math.min(top, b.minY);
    bottom = Math.max(bottom, b.maxY);
    width = Math.max(width, b.maxX - b.minX, g.advance);
  }
  const size = Math.max(bottom - top, width) * 1.08;
  top -= (size - (bottom - top)) / 2;
  const glyphs = all ? file.glyphs : FEATURED_GLYPHS.map((c) => file.glyphs.find((g) => g.char === c)!);
  return {
    title: `${file.family}`,
    meta: `${file.version} · ${file.license} · ${file.source} · 1 em = 1000 units, y down, baseline y = 800`,
    items: glyphs.map((g) => ({
      name: `“${g.char}”`,
      d: g.d,
      fillRule: 'nonzero',
      viewBox: [g.advance / 2 - size / 2, top, size, size],
      baseline: 800,
    })),
  };
}

function iconGroup(all: boolean): GalleryGroup {
  const icons = iconFile.icons as IconFixture[];
  const chosen = all ? icons : FEATURED_ICONS.map((n) => icons.find((i) => i.name === n)!);
  return {
    title: 'Icons',
    meta: 'Material Design Icons (@mdi/svg, Apache-2.0) and Bootstrap Icons (MIT), filled paths, fill rules as published',
    items: chosen.map((i) => {
      const [x, y, w, h] = i.viewBox;
      const pad = 0.06 * Math.max(w, h);
      return {
        name: i.name,
        d: i.d,
        fillRule: i.fillRule === 'evenodd' ? 'evenodd' : 'nonzero',
        viewBox: [x - pad, y - pad, w + 2 * pad, h + 2 * pad],
      };
    }),
  };
}

/**
 * The gallery's groups: a few glyphs of each font and a few icons, or every fixture.
 *
 * @param all - true for every glyph and icon in the fixtures
 * @returns new groups
 */
export function galleryGroups(all: boolean): GalleryGroup[] {
  return [glyphGroup(courierPrime as GlyphFile, all), glyphGroup(tinos as GlyphFile, all), iconGroup(all)];
}
