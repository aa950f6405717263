// A contact sheet of a blend: frames side by side as one SVG document, optionally with a panel
// showing the correspondence (both ends and lines joining corresponding knots).
// Reference: W3C SVG 1.1 (Second Edition), 2011, §8 (paths), §7 (transform), §10 (text).

import { analyzeBlend } from '../../analyze/analyze-blend.js';
import type { InkJudgement } from '../../analyze/ink.js';
import { evaluateAt } from '../../bspline/evaluate-at.js';
import type { BlendDocumentV1, SplineV1 } from '../../format/types.js';
import { intrinsic } from '../../player/intrinsic.js';
import { pathAt } from '../../player/path-at.js';
import { parsePath } from '../../svg/parse-path.js';
import { escapeXml, escapeXmlText } from '../../export/escape.js';
import { strokeStyle } from '../../export/paint.js';

/** Options of {@link contactSheet}. */
export interface ContactSheetOptions {
  /** Number of frames, t = k/(frames − 1). */
  readonly frames: number;
  /** Add the correspondence panel first. */
  readonly lines: boolean;
  /** Side of one square panel, in sheet units. */
  readonly size: number;
  /** Panels per row (all in one row when undefined). */
  readonly columns?: number;
  readonly fill: string;
  /** Background colour, or 'none'. */
  readonly background: string;
  /** A title for the sheet's <title>. */
  readonly title: string;
  /**
   * Label the pair with its ink (analyzeBlend's judgement at t = 0.05 … 0.95): a strip under
   * the panels with the least share of the shared ink kept and the largest line-weight drift,
   * also in the sheet's <desc> [false: the sheet is the panels alone].
   */
  readonly ink?: boolean;
}

const LABEL = 22; // height of the label strip under each panel
const MARGIN = 0.08; // of the panel size, around the drawing

/**
 * Draws the sheet. Frames come from the player's `pathAt` (each contour's own vertex path,
 * intrinsic ones included), all panels at one scale so sizes compare, fitted to the union of the
 * frames' control-point boxes.
 * @returns the SVG document (a new string)
 */
export function contactSheet(doc: BlendDocumentV1, o: ContactSheetOptions): string {
  const times = Array.from({ length: o.frames }, (_, k) => k / (o.frames - 1));
  const paths = times.map((t) => pathAt(doc, t, { intrinsic }));
  let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
  for (const d of paths) {
    for (const c of parsePath(d)) {
      for (let k = 0; k < c.points.length; k += 2) {
        minX = Math.min(minX, c.points[k]); maxX = Math.max(maxX, c.points[k]);
        minY = Math.min(minY, c.points[k + 1]); maxY = Math.max(maxY, c.points[k + 1]);
      }
    }
  }
  if (!Number.isFinite(minX)) { minX = minY = 0; maxX = maxY = 1; }
  // A stroked document's lines reach half the widest stroke beyond their centre lines.
  const reach = doc.stroke ? Math.max(...doc.stroke.width) / 2 : 0;
  minX -= reach; minY -= reach; maxX += reach; maxY += reach;
  const w = maxX - minX || 1, h = maxY - minY || 1;
  const inner = o.size * (1 - 2 * MARGIN);
  const scale = inner / Math.max(w, h);
  const panels = o.frames + (o.lines ? 1 : 0);
  const columns = Math.min(o.columns ?? panels, panels);
  const rows = Math.ceil(panels / columns);
  const sheetW = columns * o.size;
  const ink = o.ink ? analyzeBlend(doc).ink : null;
  const sheetH = rows * (o.size + LABEL) + (ink ? LABEL : 0);
  const n = (x: number) => String(Number(x.toFixed(4)));
  // Centre the drawing in its panel.
  const offX = (o.size - w * scale) / 2 - minX * scale;
  const offY = (o.size - h * scale) / 2 - minY * scale;
  const stroke = 1.25 / scale; // about 1.25 sheet units, whatever the shapes' size

  const out: string[] = [];
  out.push(`<svg xmlns="http://www.w3.org/2000/svg" width="${n(sheetW)}" height="${n(sheetH)}" viewBox="0 0 ${n(sheetW)} ${n(sheetH)}">`);
  out.push(`<title>${escapeXmlText(o.title)}</title>`);
  if (ink) out.push(`<desc>${escapeXmlText(inkLabel(ink))}</desc>`);
  if (o.background !== 'none') out.push(`<rect width="100%" height="100%" fill="${escapeXml(o.background)}"/>`);
  const panel = (i: number, label: string, body: string) => {
    const px = (i % columns) * o.size, py = Math.floor(i / columns) * (o.size + LABEL);
    out.push(`<g transform="translate(${n(px)} ${n(py)})">`);
    out.push(`<rect x="0.5" y="0.5" width="${n(o.size - 1)}" height="${n(o.size - 1)}" fill="none" stroke="#e5e7eb"/>`);
    out.push(`<g transform="translate(${n(offX)} ${n(offY)}) scale(${n(scale)})">${body}</g>`);
    out.push(`<text x="${n(o.size / 2)}" y="${n(o.size + LABEL * 0.7)}" text-anchor="middle" font-family="sans-serif" font-size="13" fill="#374151">${escapeXmlText(label)}</text>`);
    out.push('</g>');
  };
  let i = 0;
  if (o.lines) panel(i++, 'correspondence', correspondence(doc, paths[0], paths[paths.length - 1], stroke));
  times.forEach((t, k) => {
    panel(i++, `t = ${Number(t.toFixed(3))}`, framePath(doc, paths[k], t, o.fill));
  });
  if (ink) {
    out.push(`<text x="6" y="${n(rows * (o.size + LABEL) + LABEL * 0.7)}" font-family="sans-serif" font-size="13" fill="#374151">${escapeXmlText(inkLabel(ink))}</text>`);
  }
  out.push('</svg>');
  return `${out.join('\n')}\n`;
}

/**
 * The pair's ink in one line: "shared ink kept ≥ 97.3 % (t = 0.45) · weight drift ≤ 4.1 % (t = 0.55)",
 * with "n/a" and the reason where a measure does not apply, and the counters left open where
 * the ends enclose some in common.
 */
export function inkLabel(ink: InkJudgement): string {
  const pct = (x: number) => `${Number((100 * x).toFixed(1))} %`;
  const at = (t: number) => (Number.isFinite(t) ? ` (t = ${Number(t.toFixed(3))})` : '');
  const shared = ink.sharedApplies ? `shared ink kept ≥ ${pct(ink.minSharedKept)}${at(ink.minSharedKeptAt)}` : 'shared ink n/a (the ends share little)';
  const weight = ink.lineLike ? `weight drift ≤ ${pct(ink.maxWeightDrift)}${at(ink.maxWeightDriftAt)}` : 'weight drift n/a (not line-like)';
  const counters = ink.countersApply ? ` · counters open ≥ ${pct(ink.minCountersKept)}${at(ink.minCountersKeptAt)}` : '';
  return `${shared} · ${weight}${counters}`;
}

const CAP_NAMES = ['butt', 'round', 'square'] as const;
const JOIN_NAMES = ['miter', 'round', 'bevel'] as const;

/** One frame's path, painted as the document says: filled, or stroked with the width at t, its caps and joins. */
function framePath(doc: BlendDocumentV1, d: string, t: number, colour: string): string {
  const c = escapeXml(colour);
  // The fill rule, caps and joins from their enumerations only (the exporters' own checks), never as written.
  if (!doc.stroke) return `<path d="${d}" fill="${c}" fill-rule="${doc.fillRule === 'evenodd' ? 'evenodd' : 'nonzero'}"/>`;
  const style = strokeStyle(doc.stroke);
  const [w0, w1] = doc.stroke.width;
  const w = Number(((1 - t) * w0 + t * w1).toPrecision(7));
  return `<path d="${d}" fill="none" stroke="${c}" stroke-width="${w}" stroke-linecap="${CAP_NAMES[style.cap]}" stroke-linejoin="${JOIN_NAMES[style.join]}"/>`;
}

/** Both ends outlined, and a line from each knot of the first end to its partner on the second. */
function correspondence(doc: BlendDocumentV1, from: string, to: string, stroke: number): string {
  const s = (x: number) => String(Number(x.toPrecision(7)));
  const parts: string[] = [];
  parts.push(`<path d="${from}" fill="none" stroke="#2563eb" stroke-width="${s(stroke)}"/>`);
  parts.push(`<path d="${to}" fill="none" stroke="#ea580c" stroke-width="${s(stroke)}"/>`);
  let lines = '';
  let dots = '';
  for (const c of doc.contours) {
    for (const [a, b] of knotPairs(c.from, c.to, c.closed)) {
      lines += `M${s(a[0])} ${s(a[1])}L${s(b[0])} ${s(b[1])}`;
      dots += `M${s(a[0])} ${s(a[1])}h0M${s(b[0])} ${s(b[1])}h0`;
    }
  }
  parts.push(`<path d="${lines}" fill="none" stroke="#6b7280" stroke-width="${s(stroke * 0.6)}"/>`);
  parts.push(`<path d="${dots}" fill="none" stroke="#111827" stroke-width="${s(stroke * 2.4)}" stroke-linecap="round"/>`);
  return parts.join('');
}

/**
 * Corresponding points: the i-th knot of one end is paired with the i-th of the other (the
 * document's equalised structure); one point per distinct knot of the domain, the closing one of
 * a closed contour left out.
 */
function knotPairs(a: SplineV1, b: SplineV1, closed: boolean): Array<[[number, number], [number, number]]> {
  const n = a.points.length / 2;
  const out: Array<[[number, number], [number, number]]> = [];
  const last = closed ? n - 1 : n;
  for (let i = 3; i <= last; i++) {
    if (i > 3 && a.knots[i] === a.knots[i - 1] && b.knots[i] === b.knots[i - 1]) continue;
    out.push([evaluateAt(a, a.knots[i]), evaluateAt(b, b.knots[i])]);
  }
  return out;
}
