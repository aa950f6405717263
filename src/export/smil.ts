// Export to SMIL: a standalone SVG whose path data is animated by <animate attributeName="d">.
// Reference: SVG Animations Level 2 (W3C) / SMIL 3.0 Animation: values, keyTimes, calcMode
// (linear between values; discrete holds each value until the next key), dur, repeatCount, fill.

import type { BlendDocumentJson, BlendDocumentV1 } from '../player/index.js';
import type { BlendSequenceV1 } from '../format/types.js';
import { type ExportOptions } from './options.js';
import { sampleInput } from './sample-sequence.js';
import { paintAttributes, partsOf, svgOpen } from './paint.js';
import { pathData, type Sampling } from './sample.js';
import { cycleKeys, fixed, heldVisibility, hiddenOnCycle } from './timeline.js';

/** What toSmil makes. */
export interface SmilExport {
  /** The standalone SVG document. */
  readonly svg: string;
  /** Keyframes and what they were measured to achieve. */
  readonly sampling: Sampling;
}

/** How far after a hidden interval's end a held visibility switches back, as a share of the cycle. */
const AFTER = 1e-7;

/**
 * A standalone SVG animating the blend with SMIL: `<path><animate attributeName="d" values="…"
 * keyTimes="…" dur=… repeatCount=…/></path>`, painted from the document (fill and fill-rule, or
 * a stroke document's stroke, width, caps and joins; one path per stroked contour, hidden by a
 * discrete visibility animation where the player draws nothing of it). SMIL has no alternate
 * direction: with `alternate` one cycle runs there and back (dur = 2 × duration, repeatCount =
 * iterations / 2).
 * @throws FormatError for a document that cannot be drawn; ExportError for bad options or an empty document
 */
export function toSmil(input: BlendDocumentV1 | BlendDocumentJson | BlendSequenceV1, options?: ExportOptions): SmilExport {
  const { sampling, o } = sampleInput(input, options);
  // Checked by the sampling: from here on the strict type (a sequence's layout of slots).
  const doc = sampling.doc;
  const { keyframes, closed } = sampling;
  const keys = cycleKeys(sampling, o.alternate);
  const cycles = o.alternate ? 2 : 1;
  const dur = `${fixed(o.duration * cycles, 3, 'options.duration')}ms`;
  const repeat = o.iterations === Infinity ? 'indefinite' : fixed(o.iterations / cycles, 6, 'options.iterations');
  const timing = `dur="${dur}" repeatCount="${repeat}" fill="freeze"`;
  const keyTimes = keys.map((k) => fixed(k.k, 9)).join(';');
  const out: string[] = [svgOpen(sampling)];
  const first = keyframes[0];
  const group = paintAttributes(doc, o.color) + (first.strokeWidth !== undefined ? ` stroke-width="${first.strokeWidth}"` : '');
  out.push(`<g ${group}>`);
  if (first.strokeWidth !== undefined) {
    out.push(`<animate attributeName="stroke-width" calcMode="linear" ${timing} keyTimes="${keyTimes}" values="${keys.map((k) => keyframes[k.frame].strokeWidth).join(';')}"/>`);
  }
  for (const part of partsOf(doc)) {
    const hidden = doc.stroke ? hiddenOnCycle(sampling.hidden[part.contours[0]], o.alternate) : [];
    const vis = hidden.length ? heldVisibility(hidden, AFTER) : [];
    out.push(`<path d="${pathData(first, closed, part.contours)}"${vis.length && !vis[0].visible ? ' visibility="hidden"' : ''}>`);
    const values = keys.map((k) => pathData(keyframes[k.frame], closed, part.contours)).join(';');
    out.push(`<animate attributeName="d" calcMode="linear" ${timing} keyTimes="${keyTimes}" values="${values}"/>`);
    if (vis.length) {
      out.push(`<animate attributeName="visibility" calcMode="discrete" ${timing} keyTimes="${vis.map((v) => fixed(v.k, 9)).join(';')}" values="${vis.map((v) => (v.visible ? 'visible' : 'hidden')).join(';')}"/>`);
    }
    out.push('</path>');
  }
  out.push('</g>', '</svg>');
  return { svg: `${out.join('\n')}\n`, sampling };
}
