// One fuzzing case per call: run it, and say how it ended. A case passes when it gives a result
// with no NaN that the decoder accepts and the player draws, or a typed error of the kind that
// input may give (SvgPathError, BlendInputError, FormatError, the CLI's InputError). Anything
// else (an untyped error, a NaN, a document the decoder refuses) is a violation, returned as a
// message for the harness to report.
import { blend } from '../../src/blend/blend.js';
import { decodeDocument } from '../../src/format/decode.js';
import { FormatError } from '../../src/format/format-error.js';
import { pathAt } from '../../src/player/index.js';
import { intrinsic } from '../../src/player/intrinsic.js';
import { BlendInputError } from '../../src/shape/blend-input-error.js';
import { SvgPathError } from '../../src/svg/svg-path-error.js';
import { InputError } from '../../src/cli/cli-error.js';
import { readSvg } from '../../src/cli/input/read-svg.js';
import { parseFont, readGlyph } from '../../src/cli/input/read-glyph.js';

/** How a case ended: a result, a typed error, or a violation (with what went wrong). */
export type Outcome = { kind: 'result' } | { kind: 'typed'; code: string } | { kind: 'violation'; what: string };

/** Whether any number in a JSON-like value is NaN or infinite (the path of the first, or null). */
export function nonFinite(v: unknown, path = '$'): string | null {
  if (typeof v === 'number') return Number.isFinite(v) ? null : path;
  if (Array.isArray(v)) {
    for (let i = 0; i < v.length; i++) {
      const p = nonFinite(v[i], `${path}[${i}]`);
      if (p) return p;
    }
  } else if (v && typeof v === 'object') {
    for (const [k, x] of Object.entries(v)) {
      const p = nonFinite(x, `${path}.${k}`);
      if (p) return p;
    }
  }
  return null;
}

const typed = (e: unknown, kinds: Array<new (...a: never[]) => Error>): Outcome => {
  for (const K of kinds) if (e instanceof K) return { kind: 'typed', code: (e as { code?: string }).code ?? K.name };
  const err = e as Error;
  return { kind: 'violation', what: `untyped ${err?.name ?? typeof e}: ${String(err?.message ?? e).slice(0, 200)}` };
};

/** A document's frames at a few times: no NaN in the path data. */
function drawable(doc: unknown): string | null {
  for (const t of [0, 0.37, 1]) {
    // The guard may give contours the intrinsic path, which needs its module.
    const d = pathAt(doc as never, t, { intrinsic });
    if (/NaN|Infinity|undefined/.test(d)) return `pathAt(${t}) wrote ${d.slice(0, 80)}`;
  }
  return null;
}

/** blend(from, to, options), then its document decoded and drawn. */
export function blendCase(from: unknown, to: unknown, options: unknown): Outcome {
  let doc;
  try {
    doc = blend(from as string, to as string, options as never);
  } catch (e) {
    return typed(e, [SvgPathError, BlendInputError]);
  }
  const bad = nonFinite(doc);
  if (bad) return { kind: 'violation', what: `non-finite number at ${bad}` };
  if (Object.prototype.hasOwnProperty.call(Object.prototype, 'polluted')) return { kind: 'violation', what: 'Object.prototype polluted' };
  try {
    decodeDocument(JSON.parse(JSON.stringify(doc)));
  } catch (e) {
    return { kind: 'violation', what: `the decoder refuses blend()'s document: ${(e as Error).message.slice(0, 200)}` };
  }
  const f = drawable(doc);
  return f ? { kind: 'violation', what: f } : { kind: 'result' };
}

/** decodeDocument(text), then its frames drawn. */
export function decodeCase(text: string): Outcome {
  let doc;
  try {
    doc = decodeDocument(text);
  } catch (e) {
    return typed(e, [FormatError]);
  }
  if (Object.prototype.hasOwnProperty.call(Object.prototype, 'polluted')) return { kind: 'violation', what: 'Object.prototype polluted' };
  try {
    const f = drawable(doc);
    return f ? { kind: 'violation', what: f } : { kind: 'result' };
  } catch (e) {
    return { kind: 'violation', what: `a decoded document fails to draw: ${(e as Error).message.slice(0, 200)}` };
  }
}

/** readSvg(text): shapes with finite coordinates, or a typed error. */
export function svgCase(text: string): Outcome {
  let r;
  try {
    r = readSvg(text, 'fuzz.svg');
  } catch (e) {
    return typed(e, [InputError, SvgPathError]);
  }
  const bad = nonFinite(r.contours.map((c) => c.contour.points));
  return bad ? { kind: 'violation', what: `non-finite coordinate at ${bad}` } : { kind: 'result' };
}

/** parseFont(bytes) and a few glyphs read from it. */
export function fontCase(bytes: Uint8Array): Outcome {
  try {
    const font = parseFont(bytes, 'fuzz.woff');
    for (const g of ['a', 'g', 'B']) {
      try {
        const out = readGlyph(font, g, 'fuzz.woff');
        if (/NaN|Infinity|undefined/.test(out.d)) return { kind: 'violation', what: `glyph ${g}: ${out.d.slice(0, 80)}` };
      } catch (e) {
        const o = typed(e, [InputError]);
        if (o.kind === 'violation') return o;
      }
    }
    return { kind: 'result' };
  } catch (e) {
    return typed(e, [InputError]);
  }
}
