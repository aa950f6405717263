// The "Outlines" view: a gallery of the bundled outlines (fixture glyphs and icons), each drawn
// with its fill, its contours (outlines and holes), its B-spline control polygon and its knots.

import { shapeFromPathData } from '../src/svg/shape-from-path-data.js';
import { isHole } from '../src/shape/is-hole.js';
import { contoursToPathData } from '../src/svg/serialize.js';
import type { Shape } from '../src/shape/types.js';
import { galleryGroups, type GalleryItem } from './fixtures.js';
import { splineOverlay, type SplineOverlay } from './spline-overlay.js';

const SVG_NS = 'http://www.w3.org/2000/svg';
/** Drawn size of a card's picture in CSS pixels (approximate; used to size the markers). */
const CARD_PX = 210;

function el<K extends keyof SVGElementTagNameMap>(name: K, attrs: Record<string, string | number> = {}): SVGElementTagNameMap[K] {
  const e = document.createElementNS(SVG_NS, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  return e;
}

function html<K extends keyof HTMLElementTagNameMap>(name: K, className?: string, text?: string): HTMLElementTagNameMap[K] {
  const e = document.createElement(name);
  if (className) e.className = className;
  if (text !== undefined) e.textContent = text;
  return e;
}

const fmt = (v: number) => String(Math.round(v * 1000) / 1000);

function polylinePoints(xy: readonly number[], closed: boolean): string {
  const parts: string[] = [];
  for (let i = 0; i + 1 < xy.length; i += 2) parts.push(`${fmt(xy[i])},${fmt(xy[i + 1])}`);
  if (closed && xy.length >= 2) parts.push(`${fmt(xy[0])},${fmt(xy[1])}`);
  return parts.join(' ');
}

/** One card: the picture with its layers, the name, and the numbers. */
function drawItem(item: GalleryItem): HTMLElement {
  const card = html('figure', 'card');
  const [vx, vy, vw, vh] = item.viewBox;
  const unit = Math.max(vw, vh) / CARD_PX; // user units per CSS pixel
  const svg = el('svg', { viewBox: `${vx} ${vy} ${vw} ${vh}`, role: 'img', 'aria-label': item.name });
  card.append(svg);
  let shape: Shape;
  try {
    shape = shapeFromPathData(item.d, item.fillRule);
  } catch (e) {
    card.classList.add('error');
    card.append(html('figcaption', 'name', item.name), html('div', 'stats', `cannot parse: ${(e as Error).message}`));
    return card;
  }

  if (item.baseline !== undefined) {
    svg.append(el('line', { class: 'baseline', x1: vx, x2: vx + vw, y1: item.baseline, y2: item.baseline }));
  }
  const fill = el('path', { class: 'fill', d: contoursToPathData(shape.contours), 'fill-rule': shape.fillRule });
  const outline = el('g', { class: 'outline' });
  const polygon = el('g', { class: 'polygon' });
  const knots = el('g', { class: 'knots' });
  const direction = el('g', { class: 'direction' });

  let controlPoints = 0, knotCount = 0, corners = 0;
  const problems: string[] = [];
  shape.contours.forEach((c, i) => {
    outline.append(el('path', { d: contoursToPathData([c]), class: isHole(c) ? 'hole' : 'outline' }));
    let o: SplineOverlay;
    try {
      o = splineOverlay(c);
    } catch (e) {
      problems.push(`contour ${i}: ${(e as Error).message}`);
      return;
    }
    controlPoints += o.n;
    knotCount += o.knotPoints.length / 2 + o.cornerPoints.length / 2;
    corners += o.cornerPoints.length / 2;
    polygon.append(el('polyline', { points: polylinePoints(o.controlPoints, false) }));
    for (let k = 0; k < o.controlPoints.length; k += 2) {
      polygon.append(el('circle', { cx: fmt(o.controlPoints[k]), cy: fmt(o.controlPoints[k + 1]), r: fmt(1.6 * unit) }));
    }
    for (let k = 0; k < o.knotPoints.length; k += 2) {
      knots.append(el('circle', { cx: fmt(o.knotPoints[k]), cy: fmt(o.knotPoints[k + 1]), r: fmt(1.9 * unit) }));
    }
    const s = 2.6 * unit;
    for (let k = 0; k < o.cornerPoints.length; k += 2) {
      knots.append(el('rect', { x: fmt(o.cornerPoints[k] - s), y: fmt(o.cornerPoints[k + 1] - s), width: fmt(2 * s), height: fmt(2 * s) }));
    }
    // A small arrowhead just after the start, pointing along the contour.
    const [sx, sy, tx, ty] = o.start;
    const a = 7 * unit, w = 3.5 * unit;
    const bx = sx + tx * 3 * unit, by = sy + ty * 3 * unit;
    const tip = [bx + tx * a, by + ty * a];
    direction.append(el('path', {
      d: `M${fmt(tip[0])} ${fmt(tip[1])}L${fmt(bx - ty * w)} ${fmt(by + tx * w)}L${fmt(bx + ty * w)} ${fmt(by - tx * w)}Z`,
    }));
  });
  svg.append(fill, outline, polygon, knots, direction);

  const holes = shape.contours.filter(isHole).length;
  const caption = html('figcaption');
  caption.append(html('div', 'name', item.name));
  const stats = [
    `${shape.contours.length} contour${shape.contours.length === 1 ? '' : 's'}` + (holes ? ` · ${holes} hole${holes === 1 ? '' : 's'}` : '') +
      (shape.fillRule === 'evenodd' ? ' · evenodd' : ''),
    `${controlPoints} control points · ${knotCount} knots`,
    `${corners} C0 corner${corners === 1 ? '' : 's'}`,
  ].filter(Boolean);
  caption.append(html('div', 'stats', stats.join('\n')));
  if (problems.length) {
    card.classList.add('error');
    caption.append(html('div', 'stats', problems.join('\n')));
  }
  card.append(caption);
  return card;
}

/**
 * URL parameters: `?only=Tinos/O,mdi/cog` shows just those items (font family or icon set, then
 * the glyph or icon name), drawn large, a debugging aid for looking closely at one outline;
 * `?only=Icons` (a group title) shows that whole group; `?all` starts with every fixture shown.
 */
const params = new URLSearchParams(location.search);
const onlyList = params.get('only')?.split(',').filter(Boolean) ?? [];
const only = onlyList.length ? onlyList : undefined;

/** Whether the URL asks for the outlines gallery (`?only=…` or `?all`). */
export const outlinesRequested = only !== undefined || params.has('all');

function render(all: boolean): void {
  const gallery = document.getElementById('gallery')!;
  gallery.replaceChildren();
  for (const group of galleryGroups(all || only !== undefined)) {
    const items = only && !only.includes(group.title) ? group.items.filter((i) => only.includes(itemKey(group.title, i))) : group.items;
    if (!items.length) continue;
    const section = html('section', 'group');
    section.append(html('h2', undefined, group.title), html('p', 'meta', group.meta));
    const cards = html('div', 'cards');
    for (const item of items) cards.append(drawItem(item));
    section.append(cards);
    gallery.append(section);
  }
}

function itemKey(groupTitle: string, item: GalleryItem): string {
  return item.baseline === undefined ? item.name : `${groupTitle}/${item.name.replace(/[“”]/g, '')}`;
}

function bindLayers(): void {
  const form = document.getElementById('layers') as HTMLFormElement;
  form.addEventListener('change', (ev) => {
    const input = ev.target as HTMLInputElement;
    if (input.name === 'all') render(input.checked);
    else document.body.classList.toggle(`hide-${input.name}`, !input.checked);
  });
}

let shown = false;

/** Draws the gallery the first time the view is opened. */
export function showOutlines(): void {
  if (shown) return;
  shown = true;
  if (only?.every((k) => k.includes('/'))) document.body.classList.add('large');
  document.getElementById('foot')!.textContent =
    'Each contour is converted from its cubic Béziers to one clamped cubic B-spline: interior knots of multiplicity 3 are C0 corners, ' +
    'multiplicity 2 and 1 are C1 and C2 joints. Holes are contours of odd nesting depth; fills use each shape’s own fill rule.';
  bindLayers();
  const startAll = params.has('all');
  (document.querySelector('#layers input[name="all"]') as HTMLInputElement).checked = startAll;
  render(startAll);
}
