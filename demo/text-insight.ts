// Text mode in the blend worker: two words laid out in the fonts the page picked (shapeblend/text's
// browser entry, reading the TrueType bytes demo/vite.config.ts serves) and blended letter by
// letter into one document, with what the page shows about it (the analysis, corresponding
// knots). No lattice: a text blend is many small searches, one per letter pair.

import { blendText, shapeFromText } from '../src/text/index.js';
import type { LetterPairing } from '../src/text/index.js';
import { analyseDocument, knotLinks, type BlendInsight, type InsightOptions } from './blend-insight.js';

/** One word as the page sends it: its text and where its font's TrueType bytes are. */
export interface TextEnd {
  readonly text: string;
  /** The font's family name (how messages name it). */
  readonly family: string;
  /** An absolute URL of the font's TrueType bytes. */
  readonly url: string;
}

/** A text blend to make. */
export interface TextRequest {
  readonly from: TextEnd;
  readonly to: TextEnd;
  readonly options: InsightOptions;
  readonly pairing: LetterPairing;
  readonly align: 'start' | 'center' | 'end';
}

/** A text blend with what the page shows: the insight, the layout's time and its warnings. */
export interface TextInsight extends BlendInsight {
  readonly layoutMs: number;
  /** The layout's observations (letters whose contours still cross), both words'. */
  readonly warnings: readonly string[];
}

/**
 * Each font's bytes, fetched once per worker. The same Uint8Array every time, so shapeFromText
 * reads each font once too (it keeps parsed fonts by their bytes).
 */
const fonts = new Map<string, Promise<Uint8Array>>();

function fontBytes(end: TextEnd): Promise<Uint8Array> {
  let bytes = fonts.get(end.url);
  if (!bytes) {
    bytes = (async () => {
      let res: Response;
      try {
        res = await fetch(end.url);
      } catch (e) {
        throw new Error(`${end.family}: cannot load the font ${end.url}: ${(e as Error).message}`);
      }
      // A dev server without the demo's config answers index.html for an unknown path.
      const type = res.headers.get('content-type') ?? '';
      if (!res.ok || type.startsWith('text/html')) {
        throw new Error(`${end.family}: the font ${end.url} is missing (HTTP ${res.status}${res.ok ? `, ${type}` : ''}); the demo's Vite config, demo/vite.config.ts, makes it`);
      }
      return new Uint8Array(await res.arrayBuffer());
    })();
    fonts.set(end.url, bytes);
    // A failed load is tried again next time (the server may have been restarted).
    bytes.catch(() => fonts.delete(end.url));
  }
  return bytes;
}

/**
 * Lays out both words and blends them (blendText with the page's coefficients, pairing and
 * alignment), then analyses the document's frames.
 * @throws TextError as shapeFromText and blendText throw it (an empty text, a character the
 *   font lacks), Error for a font that cannot be loaded
 */
export async function textInsight(req: TextRequest, now: () => number = () => performance.now()): Promise<TextInsight> {
  const [bytesA, bytesB] = await Promise.all([fontBytes(req.from), fontBytes(req.to)]);
  const t0 = now();
  const a = shapeFromText(bytesA, req.from.text, { name: req.from.family });
  const b = shapeFromText(bytesB, req.to.text, { name: req.to.family });
  const t1 = now();
  const doc = blendText(a, b, { ...req.options, pairing: req.pairing, align: req.align });
  const blendMs = now() - t1;
  return {
    doc,
    blendMs,
    layoutMs: t1 - t0,
    warnings: [...a.warnings, ...b.warnings],
    ...analyseDocument(doc, now),
    links: doc.contours.map((c) => knotLinks(c.from, c.to, c.closed)),
    lattice: null,
  };
}
