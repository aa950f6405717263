// Path data out of a dropped SVG file: the `d` of its <path> elements, scaled from the file's
// viewBox to the 1000-unit box the icon pairs use, with a note of what was not read.

import type { FillRule } from '../src/shape/types.js';
import { ICON_UNITS, scaleToUnits } from './pairs.js';

/** What an SVG file gave. */
export interface SvgFileShape {
  /** The joined path data ('' when the file has no <path>). */
  readonly d: string;
  /** The first path's fill rule (attribute, or style property), else 'nonzero'. */
  readonly fillRule: FillRule;
  /** Human-readable notes: skipped elements, ignored transforms, scaling. */
  readonly notes: string[];
}

const BASIC_SHAPES = ['rect', 'circle', 'ellipse', 'line', 'polyline', 'polygon'];

/**
 * Reads an SVG document's <path> elements (DOMParser; the page's own parser, nothing runs).
 *
 * @param text - the file's contents
 * @returns the joined path data, a fill rule and notes; throws nothing (errors become notes)
 */
export function shapeFromSvgText(text: string): SvgFileShape {
  const doc = new DOMParser().parseFromString(text, 'image/svg+xml');
  const svg = doc.documentElement;
  if (!svg || svg.nodeName.toLowerCase() !== 'svg' || doc.getElementsByTagName('parsererror').length) {
    return { d: '', fillRule: 'nonzero', notes: ['not an SVG document (the file did not parse as SVG)'] };
  }
  const notes: string[] = [];
  const paths = [...svg.getElementsByTagName('path')].filter((p) => !p.closest('defs, clipPath, mask, symbol, marker, pattern'));
  const parts = paths.map((p) => (p.getAttribute('d') ?? '').trim()).filter(Boolean);
  const skipped = BASIC_SHAPES.map((n) => [n, svg.getElementsByTagName(n).length] as const).filter(([, k]) => k > 0);
  if (skipped.length) {
    notes.push(`skipped ${skipped.map(([n, k]) => `${k} <${n}>`).join(', ')}: only <path> elements are read`);
  }
  if (paths.some((p) => hasTransform(p, svg))) notes.push('transform attributes are ignored');
  if (!parts.length) notes.push('no <path> with path data in this file');
  const first = paths[0];
  const rule = first?.getAttribute('fill-rule') ?? first?.style?.getPropertyValue('fill-rule') ?? '';
  const fillRule: FillRule = rule.trim() === 'evenodd' ? 'evenodd' : 'nonzero';
  let d = parts.join(' ');
  const vb = (svg.getAttribute('viewBox') ?? '').trim().split(/[\s,]+/).map(Number);
  if (d && vb.length === 4 && vb.every(Number.isFinite) && vb[2] > 0 && vb[3] > 0) {
    try {
      d = scaleToUnits(d, vb, ICON_UNITS);
      notes.push(`${parts.length} path${parts.length === 1 ? '' : 's'} read, scaled from viewBox ${vb.join(' ')} to ${ICON_UNITS} units`);
    } catch (e) {
      notes.push(`path data does not parse: ${(e as Error).message}`);
    }
  } else if (d) {
    notes.push(`${parts.length} path${parts.length === 1 ? '' : 's'} read (no viewBox: coordinates kept)`);
  }
  return { d, fillRule, notes };
}

function hasTransform(el: Element, root: Element): boolean {
  for (let e: Element | null = el; e; e = e === root ? null : e.parentElement) {
    if (e.hasAttribute('transform')) return true;
  }
  return false;
}
