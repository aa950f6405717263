// The CLI's inputs with their overlaps removed (src/overlap): a glyph's or path data's contours
// united under their fill rule, an SVG file's per element and then across elements, as the file
// paints them. What still crosses after that is reported, naming the contour and where.
// Reference: docs/design.md §2.1 (overlaps), §6.5 (what the SVG reader reads as a fill).

import type { Crossing } from '../../analyze/types.js';
import { closedCrossings, uniteOverlaps } from '../../overlap/remove-overlaps.js';
import { buildShape } from '../../shape/build-shape.js';
import type { CubicContour, FillRule, Shape } from '../../shape/types.js';
import { describe, type SvgContour } from './read-svg.js';

/** How many crossings a warning lists before "and N more". */
const LISTED = 3;

/**
 * A glyph or path data with its overlaps removed (`uniteOverlaps`), and a warning when contours
 * still cross: the blend is then not checked by the quality guard (its ends cross).
 * @param label how messages name the input, e.g. `Roboto.woff2:a`
 */
export function uniteShape(shape: Shape, label: string, units: string): { shape: Shape; warnings: string[] } {
  const u = uniteOverlaps(shape);
  const warnings = u.crossings.length === 0 ? [] : [crossingWarning(label, u.crossings, (i) => `contour ${i}`, units)];
  return { shape: u.shape, warnings };
}

/**
 * An SVG file's filled contours with their overlaps removed, as the file paints them: first each
 * element's own contours under its fill rule, then, where contours of different elements still
 * cross, all of them united (each element oriented alike first, outlines one way and holes the
 * other, so that winding numbers add up to "painted by some element"). Stroked centre lines
 * (`paint` 'stroke') are left alone. United contours are credited to the element they came from,
 * or, when elements were united, to the first of them.
 */
export function uniteSvgContours(sources: readonly SvgContour[], paint: 'fill' | 'stroke', file: string): { sources: SvgContour[]; warnings: string[] } {
  if (paint === 'stroke' || sources.length === 0) return { sources: [...sources], warnings: [] };
  if (closedCrossings(sources.map((s) => s.contour)).length === 0) return { sources: [...sources], warnings: [] };
  // Each element on its own, in document order.
  const byElement = new Map<number, SvgContour[]>();
  for (const s of sources) byElement.set(s.element.index, [...(byElement.get(s.element.index) ?? []), s]);
  let out: SvgContour[] = [];
  for (const group of byElement.values()) {
    const u = uniteOverlaps(buildShape(group.map((s) => s.contour), group[0].fillRule));
    out.push(...(u.united ? u.shape.contours.map((c) => ({ ...group[0], contour: { closed: c.closed, points: c.points } })) : group));
  }
  const crossing = (list: readonly SvgContour[]) => closedCrossings(list.map((s) => s.contour));
  if (crossing(out).length > 0) {
    // Across elements: every element's outlines the same way round, then one union.
    const oriented: CubicContour[] = [];
    const groups = new Map<number, SvgContour[]>();
    for (const s of out) groups.set(s.element.index, [...(groups.get(s.element.index) ?? []), s]);
    for (const group of groups.values()) oriented.push(...orientByDepth(group.map((s) => s.contour)));
    const u = uniteOverlaps(buildShape(oriented, 'nonzero'));
    if (u.united) out = u.shape.contours.map((c) => ({ ...out[0], fillRule: 'nonzero' as FillRule, contour: { closed: c.closed, points: c.points } }));
  }
  const left = crossing(out);
  if (left.length === 0) return { sources: out, warnings: [] };
  const name = (i: number) => `contour ${i} (${describe(out[i].element)}, line ${out[i].element.line})`;
  return { sources: out, warnings: [crossingWarning(file, left, name, 'user units')] };
}

/**
 * Contours of one element, their orientation set by nesting: the outermost counter-clockwise in
 * y-up terms (positive area), each level in the other direction. For an element whose contours do
 * not cross, that is what it paints under 'evenodd', and under 'nonzero' wherever its holes
 * already wind against their outlines (fonts, icon sets).
 */
function orientByDepth(contours: readonly CubicContour[]): CubicContour[] {
  const s = buildShape(contours);
  return s.contours.map((c) => {
    if (!c.closed || c.area === 0) return { closed: c.closed, points: c.points };
    const want = c.depth % 2 === 0 ? 1 : -1;
    return Math.sign(c.area) === want ? { closed: true, points: c.points } : { closed: true, points: reversed(c.points) };
  });
}

function reversed(p: readonly number[]): number[] {
  const out: number[] = [];
  for (let i = p.length - 2; i >= 0; i -= 2) out.push(p[i], p[i + 1]);
  return out;
}

function crossingWarning(label: string, crossings: readonly Crossing[], name: (i: number) => string, units: string): string {
  const f = (v: number) => String(Math.round(v * 100) / 100);
  const listed = crossings.slice(0, LISTED).map((c) => {
    const [i, j] = c.contours;
    return `${name(i)} ${i === j ? 'crosses itself' : `crosses ${name(j)}`} at (${f(c.point[0])}, ${f(c.point[1])})`;
  });
  const more = crossings.length > LISTED ? `, and ${crossings.length - LISTED} more` : '';
  return `${label}: after its overlaps were removed, ${listed.join('; ')}${more} (${units}); the ends cross, so the quality guard does not check this blend`;
}
