// The bundled real-world fixtures: glyphs of two fonts and filled icons (see their JSON headers
// for provenance and licences).
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { parsePath } from '../../src/svg/parse-path.js';
import { contoursToPathData } from '../../src/svg/serialize.js';

const dir = resolve(import.meta.dirname, '../fixtures');

export interface GlyphRecord { char: string; name: string; advance: number; d: string }
export interface IconRecord { name: string; viewBox: number[]; fillRule: 'nonzero' | 'evenodd'; d: string }

function load<T>(file: string): T {
  return JSON.parse(readFileSync(resolve(dir, file), 'utf8')) as T;
}

export const courier = load<{ glyphs: GlyphRecord[] }>('glyphs/courier-prime.json').glyphs;
export const tinos = load<{ glyphs: GlyphRecord[] }>('glyphs/tinos.json').glyphs;
export const icons = load<{ icons: IconRecord[] }>('icons/icons.json').icons;

export function glyph(font: GlyphRecord[], ch: string): string {
  const g = font.find((x) => x.char === ch);
  if (!g) throw new Error(`no glyph ${ch}`);
  return g.d;
}

export function icon(name: string): IconRecord {
  const i = icons.find((x) => x.name === name);
  if (!i) throw new Error(`no icon ${name}`);
  return i;
}

/** The characters every glyph fixture has: A–Z, a–z, 0–9. */
export const GLYPH_CHARS = [...'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789'];

/** Icon pairs a designer would morph between (different sets, different contour counts). */
export const ICON_PAIRS: Array<[string, string]> = load<{ pairs: Array<[string, string]> }>('icons/pairs.json').pairs;

/** An icon's path data scaled to a 1000-unit box, so icons of 16- and 24-unit sets compare. */
export function iconPathData(name: string): string {
  const i = icon(name);
  const s = 1000 / i.viewBox[2];
  return contoursToPathData(parsePath(i.d).map((c) => ({ closed: c.closed, points: c.points.map((x) => x * s) })));
}
