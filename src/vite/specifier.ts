// The import specifiers shapeblend/vite answers, and the module ids it gives them.
//
//   import doc from './cat.svg?to=./dog.svg&morph';                 (typed: ends in "&morph")
//   import doc from './cat.svg?morph=./dog.svg&stretch=2';           (the same, untyped)
//   import a from './Courier.woff:a?to=./Tinos.ttf:U+0061&morph';   (glyphs, as the CLI names them)
//   import s from './sprite.svg#cat?to=./sprite.svg%23dog&morph';    (one element by id)
//   import w from './Courier.woff:"Hello"?to=./Tinos.ttf:"World"&pairing=lcs&morph';  (texts)
//
// Both inputs are written as the command line writes them (FILE.svg, FILE.svg#id, FONT.woff:G,
// FONT.woff:"TEXT" with the escapes of src/cli/input/text-spec.ts), each resolved against the importing module (or through the bundler's resolver: aliases,
// packages). The resolved id is the first file's absolute path followed by a canonical query
// that holds both inputs as absolute paths, so it names the module on its own: the dev server
// can load it from a URL without knowing who imported it.
// A text is percent-decoded once, before the "?" as after it, so `%3F`, `%26`, `%23` and `%25`
// write "?", "&", "#" and "%" in either input (as do the escapes \U+003F, \U+0026, \U+0023 and
// \U+0025); in the canonical id everything in the query is percent-encoded, so a text's quotes,
// spaces and those characters survive a dev server's URL.
// Node only, no bundler imports and nothing of the core (this file runs before the core is loaded).

import { isAbsolute } from 'node:path';
import { isQuotedText } from '../cli/input/text-spec.js';

/** The query keys that make an import a morph. */
export const MORPH_KEY = 'morph';

/** Query keys the dev server adds to URLs (not options). */
const BUNDLER_KEYS = new Set(['import', 't', 'v']);

/** An input as the CLI writes it, split: the file and what follows it. */
export interface InputPart {
  /** The file as written (relative, absolute, an alias or a package path). */
  readonly file: string;
  /** '#id', ':glyph' or ':"text"' as written (a text percent-decoded), or '' for the whole file. */
  readonly pick: string;
}

/** What a morph import asks for, before its files are resolved. */
export interface MorphSpecifier {
  readonly from: InputPart;
  readonly to: InputPart;
  /** The options given in the query, in order, as text (checked when the morph is loaded). */
  readonly options: ReadonlyArray<readonly [string, string]>;
  /** True for a canonical id (both inputs already absolute). */
  readonly canonical: boolean;
}

/** A specifier's problem that is the importer's to fix (missing target, two targets, …). */
export class MorphSpecifierError extends Error {
  readonly code: 'morph-no-target' | 'morph-two-targets' | 'morph-bad-query';
  /** The query key at fault, if any. */
  readonly option: string | null;
  constructor(code: MorphSpecifierError['code'], option: string | null, message: string) {
    super(message);
    this.name = 'MorphSpecifierError';
    this.code = code;
    this.option = option;
  }
}

const FONT = /^(.*\.(?:otf|ttf|woff2?|ttc|otc))(:.*)?$/is;
/** A font and a quoted text: the first `.ttf:"` (or another font extension) splits them, as in the CLI. */
const FONT_TEXT = /^(.*?\.(?:otf|ttf|woff2?|ttc|otc))(:".+)$/is;

/**
 * Splits an input as the CLI writes it into its file and its pick: `font.woff:"text"` (a text),
 * `font.woff:G` (a glyph), `file.svg#id` (an element; `%23` is read as `#`), else the whole file.
 */
export function splitInput(arg: string): InputPart {
  const text = FONT_TEXT.exec(arg);
  if (text && isQuotedText(text[2].slice(1))) return { file: text[1], pick: text[2] };
  const font = FONT.exec(arg);
  if (font) return { file: font[1], pick: font[2] ?? '' };
  const hash = arg.lastIndexOf('#');
  if (hash > 0) return { file: arg.slice(0, hash), pick: arg.slice(hash) };
  return { file: arg, pick: '' };
}

/** Whether a pick is a quoted text (`:"…"`), not a glyph or an element. */
export function isTextPick(pick: string): boolean {
  return pick.startsWith(':') && isQuotedText(pick.slice(1));
}

/** `%xx` decoded; a malformed escape is kept as written. */
function decode(s: string): string {
  try {
    return decodeURIComponent(s);
  } catch {
    return s;
  }
}

/**
 * A query's key–value pairs in order. Unlike URLSearchParams, a `+` stays a plus (as in a glyph
 * `U+0061`): only `%xx` escapes are decoded.
 */
export function parseQuery(query: string): Array<readonly [string, string]> {
  const out: Array<readonly [string, string]> = [];
  for (const part of query.split('&')) {
    if (part === '') continue;
    const eq = part.indexOf('=');
    out.push(eq < 0 ? [decode(part), ''] : [decode(part.slice(0, eq)), decode(part.slice(eq + 1))]);
  }
  return out;
}

/** Key–value pairs as a query, every character that could be read otherwise escaped. */
function formatQuery(pairs: ReadonlyArray<readonly [string, string]>): string {
  const enc = (s: string) => encodeURIComponent(s).replace(/[!'()*]/g, (c) => `%${c.charCodeAt(0).toString(16).toUpperCase()}`);
  return pairs.map(([k, v]) => (v === '' ? enc(k) : `${enc(k)}=${enc(v)}`)).join('&');
}

/** Whether a specifier (or a module id) is a morph import: its query has the key `morph`. */
export function isMorphSpecifier(source: string): boolean {
  const q = source.indexOf('?');
  if (q < 0) return false;
  return parseQuery(source.slice(q + 1)).some(([k]) => k === MORPH_KEY);
}

/**
 * Parses a morph specifier or canonical id.
 * @throws MorphSpecifierError without a target, with two, or with a malformed canonical query
 */
export function parseMorphSpecifier(source: string): MorphSpecifier {
  const q = source.indexOf('?');
  const head = source.slice(0, q);
  const params = parseQuery(source.slice(q + 1));
  const all = (key: string) => params.filter(([k]) => k === key).map(([, v]) => v);
  const marker = all(MORPH_KEY).filter((v) => v !== '');
  const to = all('to');
  const targets = [...marker, ...to];
  if (targets.length === 0) {
    throw new MorphSpecifierError('morph-no-target', 'to', 'names no shape to morph into: write "?to=./other.svg&morph" (or "?morph=./other.svg")');
  }
  if (targets.length > 1) {
    throw new MorphSpecifierError('morph-two-targets', marker.length > 1 ? MORPH_KEY : 'to', `names ${targets.length} shapes to morph into (${targets.map((t) => `"${t}"`).join(', ')}); give one, as "to=…" or "morph=…"`);
  }
  const fromParams = all('from');
  if (fromParams.length > 1 || (fromParams.length === 1 && !isAbsolute(splitInput(fromParams[0]).file))) {
    throw new MorphSpecifierError('morph-bad-query', 'from', '"from" is not an option: the first shape comes before the "?" (a glyph as ./font.woff:a, an element as ./file.svg#id)');
  }
  const options: Array<readonly [string, string]> = [];
  for (const [k, v] of params) {
    if (k === MORPH_KEY || k === 'to' || k === 'from' || BUNDLER_KEYS.has(k)) continue;
    options.push([k, v]);
  }
  const canonical = fromParams.length === 1;
  // Before the "?", a text is decoded here (after it, parseQuery has decoded every value); its
  // quotes may be %22 too, as a browser sends them in a URL's path.
  const written = splitInput(head);
  const pick = decode(written.pick);
  const from = canonical ? splitInput(fromParams[0]) : isTextPick(pick) ? { file: written.file, pick } : written;
  return { from, to: splitInput(targets[0]), options, canonical: canonical && isAbsolute(splitInput(targets[0]).file) };
}

/**
 * The canonical id: the first file's absolute path, then `?morph&from=…&to=…` with both inputs
 * absolute, then the options as given. Everything in the query is percent-encoded, so a `#` or
 * `&` in a name survives the trip through a URL.
 */
export function canonicalId(fromFile: string, fromPick: string, toFile: string, toPick: string, options: ReadonlyArray<readonly [string, string]>): string {
  return `${fromFile}?${formatQuery([[MORPH_KEY, ''], ['from', fromFile + fromPick], ['to', toFile + toPick], ...options])}`;
}
