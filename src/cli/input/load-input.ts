// The CLI's shape inputs: an SVG file (or one element of it), a font glyph, a text laid out in a
// font (FONT:"TEXT", see text-spec.ts), or raw path data.
// Reference: docs/design.md §10.4 (the CLI reads files or stdin and calls the public API).

import { statSync } from 'node:fs';
import { resolve } from 'node:path';
import { buildShape } from '../../shape/build-shape.js';
import { paintedDepths } from '../../shape/painted-depths.js';
import { shapeFromPathData } from '../../svg/shape-from-path-data.js';
import type { FillRule, Shape } from '../../shape/types.js';
import { InputError, locateError, UsageError } from '../cli-error.js';
import { normalizeSvg } from './normalize-svg.js';
import { MAX_FONT_BYTES, readInputFile } from './read-input-file.js';
import { isQuotedText, parseQuotedText, TextSpecError } from './text-spec.js';
import type { TextShape } from '../../text/shape-from-text.js';

// Kept here too: the Vite plugin (src/vite/morph.ts) imports it from this module.
export { readInputFile } from './read-input-file.js';
import { describe, readSvg, type SvgContour, type SvgReadResult, type SvgStroke } from './read-svg.js';
import { uniteShape, uniteSvgContours } from './unite-input.js';

/** What an input argument names. */
export type InputSpec =
  | { readonly kind: 'svg'; readonly file: string; readonly id?: string }
  | { readonly kind: 'svg-stdin' }
  | { readonly kind: 'glyph'; readonly file: string; readonly glyph: string }
  /** `quoted`: the pick as written, quotes and escapes included; `text`: what it reads as. */
  | { readonly kind: 'text'; readonly file: string; readonly quoted: string; readonly text: string }
  | { readonly kind: 'path-data'; readonly d: string; readonly label: string; readonly fillRule: FillRule };

/** A loaded input, ready for `blend()`. */
export interface LoadedInput {
  /** How messages and the meta sidecar name it, e.g. `a.svg#star`, `font.woff:G`, `--from-d`. */
  readonly label: string;
  readonly shape: Shape;
  /** A text input's letters as laid out (what blendText takes); `shape` is all of them as one. */
  readonly text?: TextShape;
  /** viewBox of an SVG file's root (or [0, 0, w, h] from width/height), else null. */
  readonly viewBox: readonly [number, number, number, number] | null;
  /** What the coordinates are: an SVG document's user units (mapped between files by their
   * viewBoxes), a glyph's 1000-unit em (the same for every font), or raw path data. */
  readonly frame: 'svg' | 'em' | 'raw';
  /** How the input is painted: an SVG part without filled shapes is its strokes' centre lines. */
  readonly paint: 'fill' | 'stroke';
  /** With paint 'stroke': the stroke it is drawn with (in its own units), else null. */
  readonly stroke: SvgStroke | null;
  /** Files it was read from (for up-to-date checks). */
  readonly files: readonly string[];
  /** Non-fatal observations, each a full sentence naming the file. */
  readonly warnings: readonly string[];
}

const FONT = /^(.*\.(?:otf|ttf|woff2?|ttc|otc))(?::(.*))?$/is;
/** A font and a quoted text: the first `.ttf:"` (or another font extension) splits them. */
const FONT_TEXT = /^(.*?\.(?:otf|ttf|woff2?|ttc|otc)):(".+)$/is;

/**
 * Classifies an input argument:
 *
 *   FONT.(otf|ttf|woff|woff2):G | :U+0047 | :glyphname   a glyph
 *   FONT.(otf|ttf|woff|woff2):"TEXT"                     a text (escapes: text-spec.ts)
 *   FILE.svg#id                                          one element (and its children)
 *   FILE.svg, any other file                             the whole SVG file
 *   -                                                    an SVG document on stdin
 *
 * A `#` is taken literally when a file with the whole name exists. Relative names resolve
 * against `baseDir` (the manifest's folder in `batch`).
 *
 * @throws UsageError for a font without a glyph, or a quoted text that does not read (naming the
 *   character at fault)
 */
export function parseInputSpec(arg: string, baseDir = '.'): InputSpec {
  if (arg === '-') return { kind: 'svg-stdin' };
  const text = FONT_TEXT.exec(arg);
  if (text && isQuotedText(text[2])) {
    try {
      return { kind: 'text', file: resolve(baseDir, text[1]), quoted: text[2], text: parseQuotedText(text[2], Array.from(text[1]).length + 1) };
    } catch (e) {
      if (e instanceof TextSpecError) throw new UsageError(`${arg}: ${e.message}`, { cause: e });
      throw e;
    }
  }
  const font = FONT.exec(arg);
  if (font) {
    if (font[2] === undefined || font[2] === '') {
      throw new UsageError(`${arg}: a font input names a glyph after a colon: ${font[1]}:G or ${font[1]}:U+0047, or a text in double quotes: ${font[1]}:"TEXT"`);
    }
    return { kind: 'glyph', file: resolve(baseDir, font[1]), glyph: font[2] };
  }
  const hash = arg.lastIndexOf('#');
  if (hash > 0 && !exists(resolve(baseDir, arg))) {
    const id = arg.slice(hash + 1);
    if (id === '') throw new UsageError(`${arg}: an element id follows the "#"`);
    return { kind: 'svg', file: resolve(baseDir, arg.slice(0, hash)), id };
  }
  return { kind: 'svg', file: resolve(baseDir, arg) };
}

/** Font files read for texts, by path, modification time and size (the last few). */
const textFonts = new Map<string, Buffer>();
const TEXT_FONTS_KEPT = 8;

/**
 * A text's font file, read once per command for every text in it: the same bytes make the same
 * font to shapeFromText, so equal letters of two texts in one font are one letter pair to solve.
 */
function textFontBytes(file: string, shown: string): Buffer {
  let key: string | null = null;
  try {
    const st = statSync(file);
    key = `${file}@${st.mtimeMs}@${st.size}`;
  } catch {
    // readInputFile says why
  }
  const known = key === null ? undefined : textFonts.get(key);
  if (known) return known;
  const bytes = readInputFile(file, shown, MAX_FONT_BYTES);
  if (key !== null) {
    if (textFonts.size >= TEXT_FONTS_KEPT) textFonts.delete(textFonts.keys().next().value!);
    textFonts.set(key, bytes);
  }
  return bytes;
}

function exists(p: string): boolean {
  try {
    statSync(p);
    return true;
  } catch {
    return false;
  }
}

/**
 * Loads an input as a Shape.
 *
 * SVG: all contours of the filled elements form one shape (see `readSvg`), nested by containment
 * (`buildShape`); the shape's fill rule is the elements' when they agree, else 'nonzero' (the
 * blend does not depend on it: it makes every contour nested an odd number of times a hole, and
 * draws with 'nonzero' after orienting holes against their outlines). Contours that the SVG
 * paints but the blend would turn into holes get a warning (see `holeWarnings`).
 *
 * @param spec from `parseInputSpec`, or path data
 * @param shown the argument as the user wrote it (for messages)
 * @param stdin reads standard input (called at most once per command)
 * @throws InputError naming the file and the place in it
 */
export async function loadInput(spec: InputSpec, shown: string, stdin: () => Promise<string>): Promise<LoadedInput> {
  switch (spec.kind) {
    case 'path-data': {
      let shape: Shape;
      try {
        shape = shapeFromPathData(spec.d, spec.fillRule);
      } catch (e) {
        throw locateError(e, spec.label);
      }
      if (shape.contours.length === 0) throw new InputError('path-data-empty', `${spec.label}: the path data draws nothing`);
      const united = uniteShape(shape, spec.label, 'user units');
      return { label: spec.label, shape: united.shape, viewBox: null, frame: 'raw', paint: 'fill', stroke: null, files: [], warnings: united.warnings };
    }
    case 'glyph': {
      const fontFile = shown.slice(0, shown.length - spec.glyph.length - 1);
      const bytes = readInputFile(spec.file, fontFile, MAX_FONT_BYTES);
      const mtime = statSync(spec.file).mtimeMs;
      // opentype.js is large: loaded only when a glyph is asked for.
      const { parseFont, readGlyph } = await import('./read-glyph.js');
      const font = parseFont(bytes, fontFile, `${spec.file}@${mtime}`);
      const g = readGlyph(font, spec.glyph, fontFile);
      let shape: Shape;
      try {
        shape = shapeFromPathData(g.d, 'nonzero');
      } catch (e) {
        throw locateError(e, `${shown}: the glyph's outline`);
      }
      // Fonts cut from variable masters draw overlapping contours (most Fontsource .woff2 files).
      const united = uniteShape(shape, shown, 'units of a 1000-unit em, y down');
      return { label: shown, shape: united.shape, viewBox: [0, 0, g.advance, 1000], frame: 'em', paint: 'fill', stroke: null, files: [spec.file], warnings: united.warnings };
    }
    case 'text': {
      const fontFile = shown.slice(0, shown.length - spec.quoted.length - 1);
      const bytes = textFontBytes(spec.file, fontFile);
      // fontkit and opentype.js are large: loaded only when a text is asked for.
      const { shapeFromText, TextError } = await import('../../text/node.js');
      let t: TextShape;
      try {
        t = shapeFromText(bytes, spec.text, { name: fontFile });
      } catch (e) {
        if (e instanceof TextError && e.code !== 'bad-option') throw new InputError(e.code, e.message, { cause: e });
        throw e;
      }
      // Laid out in the 1000-unit em of glyphs: the box is the pen's travel by one em.
      const shape: Shape = { contours: t.contours, fillRule: t.fillRule };
      return { label: shown, shape, text: t, viewBox: [0, 0, t.width, t.size], frame: 'em', paint: 'fill', stroke: null, files: [spec.file], warnings: t.warnings };
    }
    case 'svg':
    case 'svg-stdin': {
      const name = spec.kind === 'svg' ? shown.slice(0, spec.id !== undefined ? shown.length - spec.id.length - 1 : undefined) : '<stdin>';
      const text = spec.kind === 'svg' ? readInputFile(spec.file, name).toString('utf8') : await stdin();
      const r = await readSvgNormalizedIfNeeded(text, name, spec.kind === 'svg' ? spec.id : undefined);
      const united = uniteSvgContours(r.contours, r.paint, name);
      const rules = new Set(united.sources.map((c) => c.fillRule));
      const fillRule: FillRule = rules.size === 1 ? [...rules][0] : 'nonzero';
      const shape = buildShape(united.sources.map((c) => c.contour), fillRule);
      return {
        label: spec.kind === 'svg' ? shown : '<stdin>',
        shape,
        viewBox: r.viewBox,
        frame: 'svg',
        paint: r.paint,
        stroke: r.stroke,
        files: spec.kind === 'svg' ? [spec.file] : [],
        warnings: [...r.warnings, ...united.warnings, ...holeWarnings(shape, united.sources, name)],
      };
    }
  }
}

/**
 * Reads an SVG document with the package's own reader, which keeps every coordinate exact; where
 * that reader meets what it does not apply (CSS in <style>, <use>, <text>, …) or finds nothing
 * to blend, the document is read again after resvg's normaliser has applied them, when the
 * optional dependency @resvg/resvg-js is installed (a note says so; coordinates then keep about
 * 7 significant digits). Without resvg, or when the normalised document does not read (or lacks
 * the picked id), the plain reading and its warnings or error stand.
 */
async function readSvgNormalizedIfNeeded(text: string, name: string, pick: string | undefined): Promise<SvgReadResult> {
  let plain: SvgReadResult | undefined;
  let failure: unknown;
  try {
    plain = readSvg(text, name, pick);
    // The normaliser skips <image> as the plain reader does (it loads no file): nothing to gain.
    if (plain.unsupported.every((u) => u === 'image')) return plain;
  } catch (e) {
    if (!(e instanceof InputError && e.code === 'svg-no-shapes')) throw e;
    failure = e;
  }
  const normalized = await normalizeSvg(text);
  if (normalized !== null) {
    try {
      const r = readSvg(normalized, name, pick);
      // <image> is never loaded (normalize-svg.ts): it is not among what was applied.
      const applied = plain ? plain.unsupported.filter((u) => u !== 'image').map((u) => (u === 'style' ? 'CSS in <style>' : `<${u}>`)).join(', ') : 'what the plain reader skipped';
      const images = plain?.unsupported.includes('image') ? [`${name}: <image> elements were skipped: the normaliser reads no file but the input`] : [];
      return { ...r, warnings: [`${name}: read through resvg's normaliser, which applied ${applied}`, ...images, ...r.warnings] };
    } catch {
      // Keep the plain reading.
    }
  }
  if (plain) return plain;
  throw failure;
}

/**
 * Contours that the blend makes holes but the SVG paints: one inside a contour of another
 * element (separate elements paint on top of each other, whatever their winding) that the
 * blend counts as a hole — under fill-rule nonzero, one winding against the contour around it
 * (paintedDepths: the holes are exactly the contours of odd painted depth). Within one path the
 * blend's holes are the renderer's, so nothing is reported there.
 */
function holeWarnings(shape: Shape, sources: readonly SvgContour[], file: string): string[] {
  const out: string[] = [];
  const painted = paintedDepths(shape);
  painted.contours.forEach((c, i) => {
    if (c.depth % 2 === 0 || c.parent < 0) return;
    const own = sources[i];
    const outer = sources[c.parent];
    if (own.element.index === outer.element.index) return;
    const at = `${file}:${own.element.line}:${own.element.column}: ${describe(own.element)}`;
    out.push(`${at}: a contour lies inside ${describe(outer.element)} and winds against it; the SVG paints it over that shape, but the blend makes it a hole: merge the two into one path with the intended holes, reverse it, or pick one with #id`);
  });
  return out;
}

function subpathIndex(sources: readonly SvgContour[], i: number): number {
  let k = 0;
  for (let j = 0; j < i; j++) if (sources[j].element.index === sources[i].element.index) k++;
  return k;
}
