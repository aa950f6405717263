// SVG as icon sets ship it, made plain before reading: resvg's usvg (through the optional
// dependency @resvg/resvg-js) applies CSS (<style> classes), expands <use> and <symbol>, turns
// text into paths and resolves currentColor, and writes back an SVG of plain paths and groups.
//
// usvg loads what `<image>` and `<feImage>` point at from the local file system (any path, a
// device or a FIFO included: /dev/zero grew without bound, a FIFO blocked for ever), and
// resvg-js has no option to turn that off. So resvg is never given the input's text: it gets a
// copy rebuilt here from fast-xml-parser's tree, without those elements, without any reference
// that leaves the document (href other than "#id"), without processing instructions, comments
// or a DOCTYPE (whose entities could hide markup), and with system fonts off unless asked for.
// Reference: resvg-js 2.6 (src/options.rs: the image href resolver reads local paths);
// usvg's ImageHrefResolver; W3C XML 1.0 §2.4, §3.3.3 (escaping text and attribute values).

import { XMLParser } from 'fast-xml-parser';

/** The part of @resvg/resvg-js used here (typed locally: it is an optional dependency). */
interface ResvgModule {
  Resvg: new (svg: string, options?: Record<string, unknown>) => { toString(): string };
}

let cached: Promise<ResvgModule | null> | undefined;

/** @resvg/resvg-js, or null when it is not installed (or has no binary for this platform). */
function loadResvg(): Promise<ResvgModule | null> {
  const name = '@resvg/resvg-js'; // optional dependency: resolved at run time only
  cached ??= import(name).then(
    (mod: Partial<ResvgModule> & { default?: Partial<ResvgModule> }) => {
      const Resvg = mod.Resvg ?? mod.default?.Resvg;
      return Resvg ? { Resvg } : null;
    },
    () => null,
  );
  return cached;
}

/** Options of the normaliser. */
export interface NormalizeOptions {
  /**
   * Let usvg load the system's fonts to turn `<text>` into outlines (default false: the
   * normaliser reads no file but its input, and text then draws nothing).
   */
  readonly systemFonts?: boolean;
}

/**
 * The document normalised by usvg, or null when resvg is not available or refuses the text
 * (the caller then keeps its own reading, with its own precise error). usvg computes in 32-bit
 * floats: coordinates keep about 7 significant digits, so plain files are read without it.
 * usvg reads no file: see `selfContainedSvg`.
 */
export async function normalizeSvg(text: string, options: NormalizeOptions = {}): Promise<string | null> {
  const resvg = await loadResvg();
  if (!resvg) return null;
  const safe = selfContainedSvg(text);
  if (safe === null) return null;
  try {
    return new resvg.Resvg(safe, { font: { loadSystemFonts: options.systemFonts === true }, logLevel: 'off' }).toString();
  } catch {
    return null;
  }
}

/** Elements whose content usvg loads from a file (by local name, lower case). */
const LOADING = new Set(['image', 'feimage']);

/** An XML node as fast-xml-parser's `preserveOrder` mode gives it. */
type XmlNode = Record<string, unknown>;

/**
 * `text` rebuilt from its parse tree so that usvg has nothing to load: no `<image>` or
 * `<feImage>` (whatever their namespace prefix), no `href` / `xlink:href` that is not a
 * reference inside the document ("#id"), no DOCTYPE, processing instruction or comment. Entity
 * references are expanded by the parser into text, never into markup. Null when the text does
 * not parse (the caller keeps the plain reader's verdict).
 */
export function selfContainedSvg(text: string): string | null {
  const parser = new XMLParser({
    preserveOrder: true, ignoreAttributes: false, attributeNamePrefix: '', parseAttributeValue: false,
    parseTagValue: false, trimValues: false, processEntities: true, maxNestedTags: 1000,
    // Character references decoded too (&#35; is "#"), so that what is escaped again below
    // means what the input meant.
    htmlEntities: true,
  });
  let tree: XmlNode[];
  try {
    tree = parser.parse(text.charCodeAt(0) === 0xfeff ? text.slice(1) : text) as XmlNode[];
  } catch {
    return null;
  }
  const out: string[] = [];
  // Iterative, so that a deep document cannot overflow the stack.
  const stack: Array<XmlNode | string> = [...tree].reverse();
  while (stack.length > 0) {
    const node = stack.pop()!;
    if (typeof node === 'string') {
      out.push(node);
      continue;
    }
    const tag = Object.keys(node).find((k) => k !== ':@');
    if (tag === undefined || tag.startsWith('?') || tag.startsWith('!')) continue;
    if (tag === '#text') {
      out.push(escapeText(String(node[tag])));
      continue;
    }
    if (tag.startsWith('#')) continue; // comments, CDATA kept apart: not asked for, never present
    if (LOADING.has(localName(tag).toLowerCase())) continue;
    let attrs = '';
    const a = node[':@'];
    if (a && typeof a === 'object') {
      for (const [k, v] of Object.entries(a as Record<string, unknown>)) {
        const value = String(v);
        if (localName(k).toLowerCase() === 'href' && !value.trim().startsWith('#')) continue;
        attrs += ` ${k}="${escapeAttribute(value)}"`;
      }
    }
    const children = Array.isArray(node[tag]) ? (node[tag] as XmlNode[]) : [];
    if (children.length === 0) {
      out.push(`<${tag}${attrs}/>`);
      continue;
    }
    out.push(`<${tag}${attrs}>`);
    stack.push(`</${tag}>`);
    for (let i = children.length - 1; i >= 0; i--) stack.push(children[i]);
  }
  return out.join('');
}

function localName(name: string): string {
  const colon = name.lastIndexOf(':');
  return colon < 0 ? name : name.slice(colon + 1);
}

function escapeText(s: string): string {
  return s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;');
}

function escapeAttribute(s: string): string {
  return s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;')
    .replace(/\t/g, '&#9;').replace(/\n/g, '&#10;').replace(/\r/g, '&#13;');
}
