// Export to CSS: @keyframes animating the `d` property (path()), a class rule that plays them,
// and the SVG to apply it to.
// Reference: CSS Animations Level 1 (W3C), §3 (@keyframes), §4 (animation properties);
// SVG 2, §9.4.1 (the d property); CSS Values 4, interpolation of path() (number by number when
// the commands match, which every keyframe's do).

import type { BlendDocumentJson, BlendDocumentV1 } from '../player/index.js';
import type { BlendSequenceV1 } from '../format/types.js';
import { type ExportOptions } from './options.js';
import { sampleInput } from './sample-sequence.js';
import { escapeXml, escapeXmlText } from './escape.js';
import { paintAttributes, partsOf, svgOpen } from './paint.js';
import { pathData, type Sampling } from './sample.js';
import { fixed, hiddenOnCycle, interpolatedVisibility } from './timeline.js';

/** What toCssKeyframes makes. */
export interface CssExport {
  /** The stylesheet: @keyframes and the class rules (and a comment saying what to apply them to). */
  readonly css: string;
  /** The SVG the stylesheet animates, without the stylesheet. */
  readonly markup: string;
  /** One standalone SVG document: the markup with the stylesheet in a <style> element. */
  readonly svg: string;
  /** Keyframes and what they were measured to achieve. */
  readonly sampling: Sampling;
}

const pct = (s: number) => `${fixed(s * 100, 6, 'options.easing')}%`;

/**
 * CSS keyframes of a blend: `@keyframes NAME { 0% { d: path("…") } … }` and `.NAME { animation:
 * NAME <duration> linear … }` (the easing is sampled into the keyframes, so the engine
 * interpolates linearly between them). A fill document is one path with every contour; a stroke
 * document one path per contour (NAME-0, NAME-1, …), whose stroke-width is animated too and which
 * is hidden (a second animation, NAME-i-visibility) where the player draws nothing of it.
 * Browsers that animate `d` in CSS: Chromium and Firefox; Safari does not (use SMIL there).
 * @throws FormatError for a document that cannot be drawn; ExportError for bad options or an empty document
 */
export function toCssKeyframes(input: BlendDocumentV1 | BlendDocumentJson | BlendSequenceV1, options?: ExportOptions): CssExport {
  const { sampling, o } = sampleInput(input, options);
  // Checked by the sampling: from here on the strict type (a sequence's layout of slots).
  const doc = sampling.doc;
  const { keyframes, closed } = sampling;
  const timing = `${fixed(o.duration, 3, 'options.duration')}ms linear 0s ${o.iterations === Infinity ? 'infinite' : fixed(o.iterations, 6, 'options.iterations')} ${o.alternate ? 'alternate' : 'normal'} both`;
  const rules: string[] = [];
  const paths: string[] = [];
  for (const part of partsOf(doc)) {
    const name = `${o.name}${part.suffix}`;
    const frames = keyframes.map((k) => `  ${pct(k.s)} { d: path("${pathData(k, closed, part.contours)}");${k.strokeWidth !== undefined ? ` stroke-width: ${k.strokeWidth}px;` : ''} }`);
    rules.push(`@keyframes ${name} {\n${frames.join('\n')}\n}`);
    const animations = [`${name} ${timing}`];
    let startsHidden = false;
    if (doc.stroke) {
      const hidden = hiddenOnCycle(sampling.hidden[part.contours[0]], false);
      if (hidden.length > 0) {
        const keys = interpolatedVisibility(hidden);
        startsHidden = !keys[0].visible;
        rules.push(`@keyframes ${name}-visibility {\n${keys.map((v) => `  ${pct(v.k)} { visibility: ${v.visible ? 'visible' : 'hidden'}; }`).join('\n')}\n}`);
        animations.push(`${name}-visibility ${timing}`);
      }
    }
    rules.push(`.${name} { animation: ${animations.join(', ')}; }`);
    const first = keyframes[0];
    const width = first.strokeWidth !== undefined ? ` stroke-width="${first.strokeWidth}"` : '';
    paths.push(`<path class="${escapeXml(name)}" d="${pathData(first, closed, part.contours)}"${width}${startsHidden ? ' visibility="hidden"' : ''}/>`);
  }
  const markup = `${svgOpen(sampling)}\n<g ${paintAttributes(doc, o.color)}>\n${paths.join('\n')}\n</g>\n</svg>\n`;
  const note = `shapeblend: ${keyframes.length} keyframes of a blend document, linear between them (at most ${fixed(sampling.maxDeviationPx, 3)} px from the true frames). Apply to: ${partsOf(doc).map((p) => `<path class="${o.name}${p.suffix}">`).join(', ')}`;
  const css = `/* ${note} */\n${rules.join('\n')}\n`;
  // Element content: & < > as references, in XML and in inline SVG alike (there entities are
  // decoded in <style> too), so no text of the sheet can close the element.
  const svg = markup.replace(/>\n/, `>\n<style>\n${escapeXmlText(css)}</style>\n`);
  return { css, markup, svg, sampling };
}
