// Fuzz class: markup-significant strings in every string field of a document (and in the
// exporters' string options), checked in every exporter's output with real parsers. A case
// passes when the decoders and exporters refuse the value with a typed error (FormatError,
// ExportError), or when every output parses (the SVG as XML, by jsdom's DOMParser; the CSS by
// jsdom's CSSOM; the Lottie by JSON.parse) to exactly the elements, attributes and rules the
// exporter means to write, with no number that is not finite. The escaping helper itself is
// checked the same way: what it writes must parse back to the string it was given.
//
// Used by test/export/markup-injection.test.ts (a few hundred seeded cases); `markupCases` is
// shaped like the long run's targets (test/fuzz/long-run.ts) so that it can join them.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import fc from 'fast-check';
import { JSDOM } from 'jsdom';
import { escapeXml, escapeXmlText } from '../../src/export/escape.js';
import { ExportError } from '../../src/export/export-error.js';
import { toCssKeyframes, toLottie, toSmil } from '../../src/export/index.js';
import { decodeDocument } from '../../src/format/decode.js';
import { FormatError } from '../../src/format/format-error.js';
import { decodeDrawable } from '../../src/player/decode.js';

import { nonFinite, type Outcome } from './targets.js';

export type { Outcome };

const SVG_NS = 'http://www.w3.org/2000/svg';

/** Strings that end attributes, elements, style blocks, CDATA; control characters; lone surrogates. */
const NASTY = [
  '"', "'", '<', '>', '&', '&amp;', '&#0;', '&unknown;', ']]>', '</style>', '"/><script>alert(1)</script>',
  "'/><script>alert(1)</script>", '<![CDATA[x]]>', '<!--', '-->', '<?xml version="1.0"?>', ';}</style><script>alert(1)</script>',
  'red;}</style><script>alert(1)</script>', 'round" onload="alert(1)', 'url(javascript:alert(1))', '*/ .x { }', '\u0000', '\u0001', '\u0008',
  '\u000b', '\u000c', '\u001b[31m', '\u007f', '\u0085', '\u2028', '\ufffe', '\uffff', '\ud800', '\udfff', '\udfff\ud800', '\t\n\r', 'round\n',
  'butt ', ' round', 'ROUND', 'evenodd\u0000', '__proto__', 'constructor', 'toString',
];

/** A markup-significant string: one of NASTY, any string with one inside, or any string at all. */
export const markupString: fc.Arbitrary<string> = fc.oneof(
  { weight: 4, arbitrary: fc.constantFrom(...NASTY) },
  { weight: 3, arbitrary: fc.tuple(fc.string({ maxLength: 6 }), fc.constantFrom(...NASTY), fc.string({ maxLength: 6, unit: 'binary' })).map(([a, b, c]) => a + b + c) },
  { weight: 2, arbitrary: fc.string({ maxLength: 12, unit: 'binary' }) },
  { weight: 1, arbitrary: fc.string({ maxLength: 12 }) },
);

/** Where a string goes: a field of the document, or an exporter option. */
interface Slot {
  readonly name: string;
  /** Only in a stroke document. */
  readonly stroke?: boolean;
  readonly set: (doc: any, opts: Record<string, unknown>, v: unknown) => void;
}

const field = (name: string, at: (d: any) => [any, string | number], stroke?: boolean): Slot => ({
  name, stroke, set: (d, _o, v) => { const [o, k] = at(d); o[k] = v; },
});

/** Every string field a document carries, a few numbers given strings, and the exporters' string options. */
export const SLOTS: readonly Slot[] = [
  field('format', (d) => [d, 'format']),
  field('generator', (d) => [d, 'generator']),
  field('options.path', (d) => [d.options, 'path']),
  field('options.paint', (d) => [d.options, 'paint']),
  field('fillRule', (d) => [d, 'fillRule']),
  field('contours[0].path', (d) => [d.contours[0], 'path']),
  field('contours[0].ink', (d) => [d.contours[0], 'ink']),
  field('stroke.cap', (d) => [d.stroke, 'cap'], true),
  field('stroke.join', (d) => [d.stroke, 'join'], true),
  field('stroke.width[0]', (d) => [d.stroke.width, 0], true),
  field('contours[0].from.points[0]', (d) => [d.contours[0].from.points, 0]),
  field('quality.tried[0].change', (d) => [d.quality.tried[0], 'change']),
  field('quality.skipped[0]', (d) => [d.quality.skipped, 0]),
  field('quality.chosen', (d) => [d.quality, 'chosen']),
  field('quality.fillRule', (d) => [d.quality, 'fillRule']),
  { name: 'options.color', set: (_d, o, v) => { o.color = v; } },
  { name: 'options.name', set: (_d, o, v) => { o.name = v; } },
];

/**
 * How the string is given: as itself; inside an array (which a string comparison lets through as
 * its text); or, on the library path, as a getter that gives the field's own valid value on its
 * first read and the string on every read after (a check passes, the writer reads again).
 */
export type Wrap = 'plain' | 'array' | 'flip';

// From the working directory (the repository's root), as long-run.ts reads its fixtures: the
// module also runs bundled elsewhere (scripts/fuzz.mjs writes the worker to bench/.out).
const fixture = (name: string) => JSON.parse(readFileSync(resolve(process.cwd(), `test/fixtures/format/v1/${name}.json`), 'utf8'));

let cached: { fill: any; stroke: any } | undefined;
/** The two valid documents the strings go into: a filled one and a stroked one, each with a full quality record. */
function bases(): { fill: any; stroke: any } {
  if (cached) return cached;
  const withQuality = (d: any) => ({
    ...d,
    quality: { clean: true, minAreaRatio: 1, holesKeepWinding: true, tried: [{ change: 'travel c_t = 2', clean: true, minAreaRatio: 1 }], skipped: ['kink c_k = 1'], chosen: 'travel c_t = 2', fillRule: 'nonzero' },
  });
  return (cached = { fill: withQuality(fixture('square-to-circle')), stroke: withQuality(fixture('stroke-x-to-check')) });
}

let parsers: { xml: (s: string) => Document; css: (s: string) => CSSRuleList } | undefined;
/** jsdom, started once: an XML DOMParser (strict: a document that is not well-formed gives <parsererror>) and a CSS parser. */
function parse() {
  if (!parsers) {
    const { window } = new JSDOM('<!doctype html><html><head></head></html>');
    const dp = new window.DOMParser();
    parsers = {
      xml: (s) => dp.parseFromString(s, 'image/svg+xml') as unknown as Document,
      css: (s) => {
        const style = window.document.createElement('style');
        style.textContent = s;
        window.document.head.replaceChildren(style);
        return style.sheet!.cssRules as unknown as CSSRuleList;
      },
    };
  }
  return parsers;
}

/** Attributes each element of the SVG exports may have (all in no namespace but xmlns). */
const ATTRIBUTES: Record<string, readonly string[]> = {
  svg: ['xmlns', 'viewBox', 'width', 'height'],
  g: ['fill', 'fill-rule', 'stroke', 'stroke-linecap', 'stroke-linejoin', 'stroke-width'],
  path: ['class', 'd', 'stroke-width', 'visibility'],
  animate: ['attributeName', 'calcMode', 'dur', 'repeatCount', 'fill', 'keyTimes', 'values'],
  style: [],
};
/** Values that are numbers, lists of numbers or path data: digits, signs, points, exponents, separators, commands, units. */
const NUMERIC = /^[-+0-9.e ;MCZms%]*$/;
const ENUMS: Record<string, readonly string[]> = {
  'fill-rule': ['nonzero', 'evenodd'], 'stroke-linecap': ['butt', 'round', 'square'], 'stroke-linejoin': ['miter', 'round', 'bevel'],
  visibility: ['hidden'], calcMode: ['linear', 'discrete'], attributeName: ['d', 'stroke-width', 'visibility'],
};

/**
 * The SVG as an XML parser reads it: well-formed, rooted in <svg> of the SVG namespace, holding
 * only the elements and attributes the exporters write, each attribute either a number list, a
 * value from its list, or exactly the colour or class the options gave. Null when so, else what is wrong.
 */
function checkSvg(svg: string, paint: string, name: string, which: 'smil' | 'css' | 'css markup'): string | null {
  const doc = parse().xml(svg);
  if (doc.getElementsByTagName('parsererror').length > 0) return `${which}: not well-formed XML: ${doc.getElementsByTagName('parsererror')[0].textContent?.slice(0, 120)}`;
  const root = doc.documentElement;
  if (root.localName !== 'svg' || root.namespaceURI !== SVG_NS) return `${which}: the root is <${root.nodeName}>`;
  const allowed = which === 'smil' ? ['svg', 'g', 'path', 'animate'] : which === 'css' ? ['svg', 'g', 'path', 'style'] : ['svg', 'g', 'path'];
  const walk = (el: Element): string | null => {
    if (el.namespaceURI !== SVG_NS || !allowed.includes(el.localName)) return `${which}: an element <${el.nodeName}> (${el.namespaceURI})`;
    for (const a of Array.from(el.attributes)) {
      if (!ATTRIBUTES[el.localName].includes(a.name) || (a.namespaceURI !== null && a.name !== 'xmlns')) return `${which}: <${el.localName} ${a.name}="${a.value.slice(0, 40)}">`;
      const v = a.value;
      const ok = a.name === 'xmlns' ? v === SVG_NS
        : ENUMS[a.name] ? ENUMS[a.name].includes(v) || (a.name === 'visibility' && v === 'visible')
          : a.name === 'fill' || a.name === 'stroke' ? [paint, 'none', 'freeze'].includes(v)
            : a.name === 'class' ? v === name || v.startsWith(`${name}-`) && /^-\d+$/.test(v.slice(name.length))
              : a.name === 'values' ? NUMERIC.test(v) || /^(visible|hidden)(;(visible|hidden))*$/.test(v)
                : a.name === 'repeatCount' ? v === 'indefinite' || NUMERIC.test(v)
                  : NUMERIC.test(v) && !/Infinity|NaN/.test(v);
      if (!ok) return `${which}: <${el.localName} ${a.name}="${v.slice(0, 60)}">`;
    }
    for (const n of Array.from(el.childNodes)) {
      if (n.nodeType === 1) {
        const bad = walk(n as Element);
        if (bad) return bad;
      } else if (n.nodeType === 3) {
        if (el.localName !== 'style' && n.textContent!.trim() !== '') return `${which}: text ${JSON.stringify(n.textContent!.slice(0, 40))} in <${el.localName}>`;
      } else return `${which}: a node of type ${n.nodeType} in <${el.localName}>`;
    }
    return null;
  };
  const bad = walk(root);
  if (bad) return bad;
  if (which === 'css') {
    const style = root.getElementsByTagName('style');
    if (style.length !== 1) return `css: ${style.length} <style> elements`;
    return checkCss(style[0].textContent ?? '', name, 'css svg <style>');
  }
  return null;
}

/** The stylesheet as a CSS parser reads it: only @keyframes NAME[-i][-visibility] of d / stroke-width / visibility, and .NAME[-i] { animation }. */
function checkCss(css: string, name: string, where: string): string | null {
  const rules = Array.from(parse().css(css));
  if (rules.length === 0) return `${where}: no rules`;
  const ours = (n: string) => n === name || (n.startsWith(`${name}-`) && /^-(\d+)(-visibility)?$|^-visibility$/.test(n.slice(name.length)));
  for (const r of rules as any[]) {
    if (r.constructor.name === 'CSSKeyframesRule') {
      if (!ours(r.name)) return `${where}: @keyframes ${r.name}`;
      for (const k of Array.from(r.cssRules) as any[]) {
        if (!/^\d+(\.\d+)?%$/.test(k.keyText)) return `${where}: keyframe ${k.keyText}`;
        for (const p of Array.from(k.style) as string[]) {
          if (!['d', 'stroke-width', 'visibility'].includes(p)) return `${where}: property ${p} in @keyframes ${r.name}`;
          const v = k.style.getPropertyValue(p) as string;
          if (/Infinity|NaN/.test(v)) return `${where}: ${p}: ${v.slice(0, 40)}`;
        }
      }
    } else if (r.constructor.name === 'CSSStyleRule') {
      if (!r.selectorText.startsWith('.') || !ours(r.selectorText.slice(1))) return `${where}: rule ${r.selectorText}`;
      const props = Array.from(r.style) as string[];
      if (props.some((p) => !p.startsWith('animation'))) return `${where}: property ${props.join(', ')} in ${r.selectorText}`;
    } else return `${where}: a ${r.constructor.name}`;
  }
  return null;
}

/** Every string in a JSON value. */
function strings(v: unknown, out: Set<string> = new Set()): Set<string> {
  if (typeof v === 'string') out.add(v);
  else if (Array.isArray(v)) v.forEach((x) => strings(x, out));
  else if (v && typeof v === 'object') Object.values(v).forEach((x) => strings(x, out));
  return out;
}

/** The Lottie as JSON.parse reads it: valid JSON, every number finite, no strings but its own names. */
function checkLottie(json: string, name: string): string | null {
  let a: unknown;
  try {
    a = JSON.parse(json);
  } catch (e) {
    return `lottie: not JSON (${(e as Error).message})`;
  }
  const bad = nonFinite(a);
  if (bad) return `lottie: not finite at ${bad}`;
  for (const s of strings(a)) {
    const own = s === '5.7.4' || s === name || /^shapeblend export: \d+ keyframes, at most [\d.]+ px from the true frames$/.test(s)
      || /^(contour \d+|Fill|Stroke|Transform|gr|sh|fl|st|tr)$/.test(s) || (s.startsWith(`${name}-`) && /^-\d+$/.test(s.slice(name.length)));
    if (!own) return `lottie: a string ${JSON.stringify(s.slice(0, 40))}`;
  }
  return null;
}

/** Typed refusals: the decoders' FormatError and the exporters' ExportError. */
function refusal(e: unknown): Outcome {
  if (e instanceof FormatError || e instanceof ExportError) return { kind: 'typed', code: `${e.name}:${e.code}` };
  return { kind: 'violation', what: `untyped ${(e as Error)?.name}: ${String((e as Error)?.message ?? e).slice(0, 200)}` };
}

/**
 * One case: `value` (wrapped as `wrap`) put at `slot` of the fill or stroke document, then the
 * decoders and every exporter run on it and their outputs parsed.
 */
export function markupCase(slotIndex: number, value: string, wrap: Wrap, stroked: boolean): Outcome {
  const slot = SLOTS[slotIndex % SLOTS.length];
  const base = bases();
  const doc = structuredClone(stroked || slot.stroke ? base.stroke : base.fill);
  const opts: Record<string, unknown> = { frames: 3 };
  if (wrap === 'flip' && !slot.name.startsWith('options.')) {
    // A getter at the field: its own valid value on the first read, the string on every read after.
    const path = slot.name.split(/[.[\]]/).filter(Boolean);
    let target: any = doc;
    for (const k of path.slice(0, -1)) target = target[k];
    const key = path[path.length - 1];
    const original = target[key];
    let reads = 0;
    Object.defineProperty(target, key, { get: () => (reads++ === 0 ? original : value), enumerable: true, configurable: true });
  } else {
    slot.set(doc, opts, wrap === 'array' ? [value] : value);
  }
  if (wrap !== 'flip') {
    for (const decode of [() => decodeDocument(JSON.stringify(doc)), () => decodeDrawable(structuredClone(doc))]) {
      try {
        decode();
      } catch (e) {
        const o = refusal(e);
        if (o.kind === 'violation') return o;
      }
    }
  }
  const paint = typeof opts.color === 'string' ? opts.color : 'currentColor';
  const name = typeof opts.name === 'string' ? opts.name : 'shapeblend';
  const exporters: Array<[string, () => string | null]> = [
    ['smil', () => checkSvg(toSmil(doc, opts).svg, paint, name, 'smil')],
    ['css', () => {
      const r = toCssKeyframes(doc, opts);
      return checkCss(r.css, name, 'css') ?? checkSvg(r.svg, paint, name, 'css') ?? checkSvg(r.markup, paint, name, 'css markup');
    }],
    ['lottie', () => checkLottie(toLottie(doc, opts).json, name)],
  ];
  let refused = 0;
  for (const [which, run] of exporters) {
    let bad: string | null;
    try {
      bad = run();
    } catch (e) {
      const o = refusal(e);
      if (o.kind === 'violation') return { kind: 'violation', what: `${which}: ${o.what}` };
      refused++;
      continue;
    }
    if (bad) return { kind: 'violation', what: `${slot.name} = ${JSON.stringify(value)} (${wrap}): ${bad}` };
  }
  return refused === exporters.length ? { kind: 'typed', code: 'refused' } : { kind: 'result' };
}

/** The escaping helper on its own: what it writes parses back, as an attribute and as text, to the string with only the characters XML cannot hold replaced. */
export function escapeCase(value: string): Outcome {
  const doc = parse().xml(`<svg xmlns="${SVG_NS}"><g a="${escapeXml(value)}" b='${escapeXml(value)}'>${escapeXmlText(value)}</g></svg>`);
  if (doc.getElementsByTagName('parsererror').length > 0) return { kind: 'violation', what: `escapeXml(${JSON.stringify(value)}) is not well-formed` };
  const g = doc.documentElement.firstChild as Element;
  const want = value.replace(/[\u0000-\u0008\u000b\u000c\u000e-\u001f\ufffe\uffff]|[\ud800-\udbff](?![\udc00-\udfff])|(?<![\ud800-\udbff])[\udc00-\udfff]/g, '\ufffd');
  if (doc.documentElement.childNodes.length !== 1 || g.localName !== 'g' || g.attributes.length !== 2) return { kind: 'violation', what: `escapeXml(${JSON.stringify(value)}) made other elements or attributes` };
  if (g.getAttribute('a') !== want || g.getAttribute('b') !== want) return { kind: 'violation', what: `escapeXml(${JSON.stringify(value)}) reads back as ${JSON.stringify(g.getAttribute('a'))}` };
  if (g.childNodes.length > 1 || (g.textContent ?? '') !== want) return { kind: 'violation', what: `escapeXmlText(${JSON.stringify(value)}) reads back as ${JSON.stringify(g.textContent)}` };
  return { kind: 'result' };
}

/** A case of this class, as the long run's targets are (fast-check gives the inputs, the thunk runs them). */
export const markupCases: fc.Arbitrary<() => Outcome> = fc.oneof(
  { weight: 9, arbitrary: fc.tuple(fc.nat({ max: SLOTS.length - 1 }), markupString, fc.constantFrom<Wrap>('plain', 'plain', 'array', 'flip'), fc.boolean()).map(([s, v, w, k]) => () => markupCase(s, v, w, k)) },
  { weight: 1, arbitrary: markupString.map((v) => () => escapeCase(v)) },
);
