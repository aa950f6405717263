// Path data out of an SVG file, read by the command line's reader (src/cli/input/read-svg.ts,
// fast-xml-parser: no DOM, so it runs in the page, in the worker and in Node): every shape
// element, transforms and nested viewports applied; a file with no filled shape is its strokes'
// centre lines. Scaled from the file's viewBox to the 1000-unit box the icon pairs use.

import { readSvg } from '../src/cli/input/read-svg.js';
import type { StrokeV1 } from '../src/format/types.js';
import type { FillRule } from '../src/shape/types.js';
import { contoursToPathData } from '../src/svg/serialize.js';
import { ICON_UNITS, scaleToUnits } from './units.js';

/** What an SVG file gave. */
export interface SvgFileShape {
  /** The joined path data ('' when nothing could be read). */
  readonly d: string;
  /** The first contour's fill rule, else 'nonzero'. */
  readonly fillRule: FillRule;
  /** 'fill', or 'stroke' for a file of stroked centre lines (Lucide, Tabler outline, Feather…). */
  readonly paint: 'fill' | 'stroke';
  /** With paint 'stroke': the stroke, its width in the scaled units. */
  readonly stroke: Omit<StrokeV1, 'width'> & { readonly width: number } | null;
  /** Human-readable notes: what was read, skipped or not applied, and the scaling. */
  readonly notes: string[];
}

/**
 * Reads an SVG document as the CLI does (nothing in it runs).
 *
 * @param text - the file's contents
 * @param name - the file name, for messages
 * @returns the path data, fill rule, paint and notes; throws nothing (errors become notes)
 */
export function shapeFromSvgText(text: string, name = 'file.svg'): SvgFileShape {
  let r: ReturnType<typeof readSvg>;
  try {
    r = readSvg(text, name);
  } catch (e) {
    return { d: '', fillRule: 'nonzero', paint: 'fill', stroke: null, notes: [(e as Error).message] };
  }
  const notes = [...r.warnings];
  if (r.unsupported.length) notes.push(`not applied here: ${r.unsupported.join(', ')} (the command line applies them with resvg)`);
  const fillRule = r.contours[0]?.fillRule ?? 'nonzero';
  let d = contoursToPathData(r.contours.map((c) => c.contour));
  const vb = r.viewBox;
  let scale = 1;
  if (vb && vb[2] > 0 && vb[3] > 0) {
    scale = ICON_UNITS / Math.max(vb[2], vb[3]);
    d = scaleToUnits(d, vb, ICON_UNITS);
    notes.push(`${r.contours.length} ${r.paint === 'stroke' ? 'stroked centre line' : 'contour'}${r.contours.length === 1 ? '' : 's'} read, scaled from viewBox ${vb.join(' ')} to ${ICON_UNITS} units`);
  } else {
    notes.push(`${r.contours.length} contour${r.contours.length === 1 ? '' : 's'} read (no viewBox: coordinates kept)`);
  }
  const stroke = r.paint === 'stroke' && r.stroke ? { width: r.stroke.width * scale, cap: r.stroke.cap, join: r.stroke.join } : null;
  return { d, fillRule, paint: r.paint, stroke, notes };
}
