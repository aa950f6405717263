// An SVG file as cubic contours: the filled geometry of its elements, transforms applied.
// Reference: W3C, SVG 1.1 (Second Edition), 2011, §5 (document structure), §7 (coordinate systems,
// transforms, viewBox), §11.3 (fill, fill-rule), §14 (display, visibility); SVG 2 §10 (basic shapes).

import { XMLParser, XMLValidator } from 'fast-xml-parser';
import type { CubicContour, FillRule } from '../../shape/types.js';
import { signedArea } from '../../shape/signed-area.js';
import { READ_LIMITS } from '../../shape/build-shape.js';
import { parsePath } from '../../svg/parse-path.js';
import { InputError, locateError } from '../cli-error.js';
import { IDENTITY, multiply, parseTransform, TransformSyntaxError, transformContours, type Matrix } from './parse-transform.js';
import { AttributeError, parseLength, shapeElementPath } from './shape-element-path.js';

/** Where an element is in its file. */
export interface SvgElementRef {
  /** Local tag name, e.g. `path`. */
  readonly tag: string;
  readonly id: string | null;
  /** 1-based position among all elements of the file, in document order. */
  readonly index: number;
  /** 1-based line and column of its start tag. */
  readonly line: number;
  readonly column: number;
}

/** One contour read from the file and the element it came from. */
export interface SvgContour {
  readonly contour: CubicContour;
  readonly element: SvgElementRef;
  /** The element's fill rule (attribute, style or inherited). */
  readonly fillRule: FillRule;
}

/** How a stroked shape is drawn, in the root's user units. */
export interface SvgStroke {
  readonly width: number;
  readonly cap: 'butt' | 'round' | 'square';
  readonly join: 'miter' | 'round' | 'bevel';
}

/** What `readSvg` found. */
export interface SvgReadResult {
  /** Contours in document order, in the root's user units (the viewBox coordinates). */
  readonly contours: readonly SvgContour[];
  /**
   * How the contours are painted: 'fill' when the part read has any filled shape (then only
   * filled shapes are read), else 'stroke' (the centre lines of shapes with fill="none" and a
   * stroke; open subpaths stay open).
   */
  readonly paint: 'fill' | 'stroke';
  /** With paint 'stroke': the first stroked shape's width (in root units), cap and join. */
  readonly stroke: SvgStroke | null;
  /** The root `<svg>`'s viewBox [minX, minY, width, height], or [0, 0, width, height] from its
   * width/height when it has none, or null. */
  readonly viewBox: readonly [number, number, number, number] | null;
  /** Things that were skipped or may not look as in a browser. */
  readonly warnings: readonly string[];
  /**
   * What this reader met in the part read but does not apply: 'style' (CSS sheets) and the tags
   * of skipped elements ('use', 'text', …). A normaliser can apply them first (see normalize-svg.ts).
   */
  readonly unsupported: readonly string[];
}

/** Elements whose content is never rendered directly. */
const NON_RENDERING = new Set([
  'defs', 'symbol', 'clipPath', 'mask', 'pattern', 'marker', 'linearGradient', 'radialGradient',
  'filter', 'title', 'desc', 'metadata', 'script', 'style', 'font', 'font-face', 'cursor', 'view',
]);
/** Rendered elements this reader does not draw: warned about. */
const UNSUPPORTED = new Set(['use', 'text', 'image', 'foreignObject', 'textPath', 'tspan']);
const CONTAINERS = new Set(['g', 'a', 'svg', 'switch']);
const SHAPES = new Set(['path', 'rect', 'circle', 'ellipse', 'line', 'polyline', 'polygon']);

/** An XML element as fast-xml-parser's `preserveOrder` mode gives it. */
type XmlNode = Record<string, unknown>;

interface Context {
  readonly m: Matrix;
  /** Inherited `fill` paint (only whether it is "none" matters). */
  readonly fill: string;
  /** Inherited `stroke` paint (only whether it is "none" matters; SVG's initial value is none). */
  readonly stroke: string;
  /** Inherited stroke-width, stroke-linecap and stroke-linejoin (SVG's initial values 1, butt, miter). */
  readonly strokeWidth: string;
  readonly lineCap: string;
  readonly lineJoin: string;
  readonly fillRule: FillRule;
  /** Inherited visibility: false for hidden/collapse. */
  readonly visible: boolean;
  /** False inside display:none subtrees and non-rendering containers. */
  readonly rendered: boolean;
  /** Viewport size for nested <svg> percentages (width, height). */
  readonly viewport: readonly [number, number] | null;
}

/**
 * Reads the filled geometry of an SVG document, or of one element (`pick` = its id).
 *
 * Whole file (or a picked group): every rendered `path`, `rect`, `circle`, `ellipse`, `polyline`
 * and `polygon` whose fill is not `none`, in document order. Open subpaths of a filled element
 * are closed with a straight segment (SVG fills them that way); contours of zero area paint
 * nothing and are dropped (so `<line>` never counts).
 *
 * The rule for files that fill and stroke: a part with any filled shape is read as a fill (its
 * filled shapes; stroke-only shapes are skipped with a warning, and strokes of filled shapes
 * are not outlines). A part with no filled shape is read as strokes: the centre lines of its
 * shapes with `fill="none"` and a stroke (as Lucide, Tabler outline, Feather and Heroicons
 * outline draw), open subpaths open, `<line>` included. A picked shape element whose fill is
 * `none` is read as the curve its stroke draws.
 *
 * Applied: `transform` on every element, composed through nested groups (parent·child); nested
 * `<svg>` viewports (x, y, viewBox with preserveAspectRatio); `display="none"`, `visibility`,
 * non-rendering containers (`defs`, `clipPath`, …; a pick inside them is honoured). Properties
 * come from attributes and from `style="…"` (which wins); CSS in `<style>` sheets is not
 * applied (warned). `<use>`, `<text>` and `<image>` are skipped with a warning.
 *
 * @param text the file's content
 * @param file the name used in messages
 * @param pick an element id, or undefined for the whole file
 * @throws InputError (codes `xml`, `svg-not-svg`, `svg-id-not-found`, `svg-attribute`,
 *   `svg-transform`, `svg-path-syntax`, `svg-path-non-finite`, `svg-no-shapes`), each naming
 *   the file, line:column and element
 */
export function readSvg(text: string, file: string, pick?: string): SvgReadResult {
  if (text.charCodeAt(0) === 0xfeff) text = text.slice(1);
  const tree = parseXml(text, file);
  const root = documentRoot(tree, file);
  const viewBox = rootViewBox(attrsOf(root), file);
  const state = newReadState(text, file, pick);
  const initial: Context = { m: IDENTITY, fill: 'black', stroke: 'none', strokeWidth: '1', lineCap: 'butt', lineJoin: 'miter', fillRule: 'nonzero', visible: true, rendered: true, viewport: viewBox ? [viewBox[2], viewBox[3]] : null };
  visit(state, root, initial, pick === undefined, true);
  if (pick !== undefined && state.found === null) throw idNotFoundError(file, pick, state.ids);
  if (state.out.length > 0) {
    if (state.stroked.length > 0) {
      const n = new Set(state.stroked.map((c) => c.element.index)).size;
      state.warnings.push(`${file}: ${n} stroke-only shape element${n > 1 ? 's were' : ' was'} skipped: a file with filled shapes is blended as a fill`);
    }
    return { contours: state.out, paint: 'fill', stroke: null, viewBox, warnings: state.warnings, unsupported: [...state.unsupported] };
  }
  if (state.stroked.length > 0) return { contours: state.stroked, paint: 'stroke', stroke: state.strokeStyle, viewBox, warnings: state.warnings, unsupported: [...state.unsupported] };
  throw noShapesError(state);
}

/** What a `readSvg` traversal accumulates. */
interface ReadState {
  readonly file: string;
  readonly pick: string | undefined;
  /** fast-xml-parser's metadata key (start offsets of tags). */
  readonly meta: symbol;
  /** Offset of the first character of each line of the file. */
  readonly lineStarts: readonly number[];
  readonly warnings: string[];
  /** Keys of the warnings given once per file. */
  readonly warned: Set<string>;
  /** Features met and not applied ('style', 'use', …). */
  readonly unsupported: Set<string>;
  readonly out: SvgContour[];
  /** Elements met so far (document order), for `SvgElementRef.index`. */
  elementCount: number;
  /** The picked element, once met. */
  found: SvgElementRef | null;
  /** Every id in the file, in document order (for the id-not-found message). */
  readonly ids: string[];
  /** Shape elements read but skipped for `fill="none"` (and no stroke). */
  unfilled: number;
  /** Centre lines of stroke-only shapes (fill="none", a stroke): the contours if nothing is filled. */
  readonly stroked: SvgContour[];
  /** The first stroked shape's stroke. */
  strokeStyle: SvgStroke | null;
  /** Rendered shape elements in the part being read. */
  shapesSeen: number;
}

/** One element being visited: what it is, where, and the context its content is read in. */
interface ElementVisit {
  readonly node: XmlNode;
  /** Local tag name. */
  readonly tag: string;
  readonly attrs: Readonly<Record<string, string>>;
  readonly ref: SvgElementRef;
  /** Whether this is the picked element. */
  readonly isPick: boolean;
  /** Inside the part being read (the whole file, or the pick and its content). */
  readonly active: boolean;
  /** Its own context (a pick is always rendered and visible). */
  readonly ctx: Context;
}

/**
 * Most tags (`<`, closing tags and comments included) an SVG input may have: 100,000, room for
 * the READ_LIMITS.contours shapes with groups, definitions and styles around them many times
 * over (600,000 elements took 3.8 s to validate and parse before a shape was counted).
 */
const MAX_TAGS = 100_000;

/** Validates and parses the XML text (preserving order and start offsets). */
function parseXml(text: string, file: string): XmlNode[] {
  // The XML is validated and parsed whole before any element is walked (and counted against
  // READ_LIMITS): far more tags than an SVG of READ_LIMITS.contours shapes can need are refused
  // first, by a count that builds nothing.
  let tags = 0;
  for (let i = text.indexOf('<'); i >= 0; i = text.indexOf('<', i + 1)) {
    if (++tags > MAX_TAGS) throw new InputError('svg-too-large', `${file}: more than ${MAX_TAGS} tags (an SVG of at most ${READ_LIMITS.contours} shapes needs far fewer)`);
  }
  const valid = XMLValidator.validate(text, { allowBooleanAttributes: false });
  if (valid !== true) {
    const { line, col } = valid.err;
    // The validator gives no column for some errors (an empty file): name what it gives.
    const place = Number.isInteger(line) ? (Number.isInteger(col) ? `${file}:${line}:${col}` : `${file}:${line}`) : file;
    throw new InputError('xml', `${place}: not well-formed XML: ${xmlProblem(valid.err.code, valid.err.msg)}`);
  }
  const parser = new XMLParser({
    preserveOrder: true, ignoreAttributes: false, attributeNamePrefix: '', captureMetaData: true,
    parseAttributeValue: false, parseTagValue: false, trimValues: false, processEntities: true,
    maxNestedTags: 1000,
  });
  try {
    return parser.parse(text) as XmlNode[];
  } catch (e) {
    // The parser's message may quote the file's bytes: it stays in the cause (--debug).
    throw new InputError('xml', `${file}: cannot parse XML (a structure fast-xml-parser refuses)`, { cause: e });
  }
}

/**
 * What is wrong, in words that quote nothing of the file: the validator's messages echo its
 * bytes ("char 'r' is not expected"), and any file can be given as an input (a password file),
 * so the message says what kind of problem it is and the caller says where.
 */
function xmlProblem(code: string, msg: string): string {
  const kinds: Array<[RegExp, string]> = [
    [/is repeated\.$/, 'an attribute is repeated'],
    [/is without value\.$|^boolean attribute/, 'an attribute has no value'],
    [/have open quote\.$/, 'an attribute value is not closed'],
    [/^Tag .* is an invalid name\.$/, 'a tag has an invalid name'],
    [/is an invalid name\.$/, 'an attribute has an invalid name'],
    [/has no space in starting\.$/, 'attributes are not separated by spaces'],
    [/has not been opened\.$/, 'a closing tag has no opening tag'],
    [/^Unclosed tag/, 'a tag is never closed'],
    [/^Expected closing tag/, 'a closing tag does not match the open tag'],
    [/doesn't have proper closing\.$|can't have attributes or invalid starting\.$/, 'a closing tag is malformed'],
    [/^Extra text at the end/, 'text after the root element'],
    [/^Multiple possible root nodes/, 'more than one root element'],
    [/^Start tag expected/, 'no start tag where the document should begin'],
    [/^XML declaration allowed only/, 'an XML declaration after the start of the document'],
  ];
  // "(opened in line 3, col 5)": a position, which may be said.
  const opened = /opened in line (\d+), col (\d+)/.exec(msg);
  for (const [re, words] of kinds) if (re.test(msg)) return opened ? `${words} (opened at ${opened[1]}:${opened[2]})` : words;
  switch (code) {
    case 'InvalidChar': return 'a character that is not allowed here';
    case 'InvalidAttr': return 'a malformed attribute';
    case 'InvalidTag': return 'a malformed tag';
    default: return 'the markup is malformed here';
  }
}

/** The document's root element, which must be `<svg>`. */
function documentRoot(tree: readonly XmlNode[], file: string): XmlNode {
  const root = tree.find((n) => isElementTag(tagOf(n)));
  if (!root || localName(tagOf(root)!) !== 'svg') {
    throw new InputError('svg-not-svg', `${file}: not an SVG document (the root element is ${root ? `<${tagOf(root)}>` : 'missing'}, not <svg>)`);
  }
  return root;
}

/** A fresh traversal state for `text`. */
function newReadState(text: string, file: string, pick: string | undefined): ReadState {
  const lineStarts = [0];
  for (let i = 0; i < text.length; i++) if (text.charCodeAt(i) === 10) lineStarts.push(i + 1);
  return {
    file, pick, meta: XMLParser.getMetaDataSymbol() as unknown as symbol, lineStarts,
    warnings: [], warned: new Set<string>(), out: [], elementCount: 0, found: null, ids: [],
    unfilled: 0, shapesSeen: 0, stroked: [], strokeStyle: null, unsupported: new Set<string>(),
  };
}

/** 1-based [line, column] of a character offset; [0, 0] when the offset is unknown. */
function position(lineStarts: readonly number[], index: number | undefined): [number, number] {
  if (index === undefined) return [0, 0];
  let lo = 0, hi = lineStarts.length - 1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (lineStarts[mid] <= index) lo = mid; else hi = mid - 1;
  }
  return [lo + 1, index - lineStarts[lo] + 1];
}

/** "file:line:column: <tag id=…> (element n)", the prefix of messages about an element. */
function place(file: string, ref: SvgElementRef): string {
  return `${file}:${ref.line}:${ref.column}: ${describe(ref)}`;
}

/** Adds a warning unless one with the same key was already given. */
function warnOnce(state: ReadState, key: string, message: string): void {
  if (!state.warned.has(key)) {
    state.warned.add(key);
    state.warnings.push(message);
  }
}

/** Visits `node` with its parent's context; `active` = inside the part being read. */
function visit(state: ReadState, node: XmlNode, parent: Context, active: boolean, isRoot: boolean): void {
  const el = enterElement(state, node, parent, active, isRoot);
  if (el !== null) visitElement(state, el);
  // Counted as read, before anything nests or unites them (quadratic in contours: READ_LIMITS).
  const read = state.out.length + state.stroked.length;
  if (el !== null && read > READ_LIMITS.contours) throw new InputError('svg-too-large', `${place(state.file, el.ref)}: brings the contours read to ${read}, more than the limit of ${READ_LIMITS.contours} (twice what blend() takes, for parts that unite)`);
}

/** Counts, locates and contextualizes an element (noting its id and the pick); null if it is none of ours. */
function enterElement(state: ReadState, node: XmlNode, parent: Context, active: boolean, isRoot: boolean): ElementVisit | null {
  const rawTag = tagOf(node);
  if (!isElementTag(rawTag)) return null;
  state.elementCount++;
  if (rawTag.includes(':') && !rawTag.startsWith('svg:')) return null; // another namespace (sodipodi:, inkscape:)
  const tag = localName(rawTag);
  const attrs = attrsOf(node);
  const [line, column] = position(state.lineStarts, ((node as Record<symbol, unknown>)[state.meta] as { startIndex?: number } | undefined)?.startIndex);
  const ref: SvgElementRef = { tag, id: attrs.id ?? null, index: state.elementCount, line, column };
  if (ref.id !== null) state.ids.push(ref.id);
  const isPick = state.pick !== undefined && ref.id === state.pick && state.found === null;
  if (isPick) state.found = ref;
  const props = { ...attrs, ...parseStyle(attrs.style) };
  const ctx = childContext(state.file, parent, props, tag, isRoot, ref);
  // An explicit pick is read even where it would not render.
  const effective: Context = isPick ? { ...ctx, rendered: true, visible: true } : ctx;
  return { node, tag, attrs, ref, isPick, active: active || isPick, ctx: effective };
}

/** Reads an element by kind: style sheet, non-rendering, unsupported, container, other, or shape. */
function visitElement(state: ReadState, el: ElementVisit): void {
  const { node, tag, ctx, active } = el;
  if (tag === 'style') {
    if (active && textOf(node).trim() !== '') {
      state.unsupported.add('style');
      warnOnce(state, 'style', `${place(state.file, el.ref)}: CSS in <style> is not applied; fill, fill-rule, display and visibility come from attributes and style="" only`);
    }
    return;
  }
  if (NON_RENDERING.has(tag) && !el.isPick) {
    visitChildren(state, node, { ...ctx, rendered: false }, active);
    return;
  }
  if (UNSUPPORTED.has(tag)) {
    if (active && ctx.rendered) {
      state.unsupported.add(tag);
      warnOnce(state, `unsupported:${tag}`, `${place(state.file, el.ref)}: <${tag}> is not supported and was skipped`);
    }
    return;
  }
  if (tag === 'switch') {
    visitSwitch(state, el);
    return;
  }
  if (CONTAINERS.has(tag) || NON_RENDERING.has(tag)) {
    visitChildren(state, node, ctx, active);
    return;
  }
  if (!SHAPES.has(tag)) {
    visitChildren(state, node, { ...ctx, rendered: false }, active);
    return;
  }
  readShape(state, el);
}

/** Visits every child of `node` in the same context. */
function visitChildren(state: ReadState, node: XmlNode, ctx: Context, active: boolean): void {
  for (const child of childrenOf(node)) visit(state, child, ctx, active, false);
}

/** `<switch>`: renders its first direct child element only (conditional attributes are not evaluated). */
function visitSwitch(state: ReadState, el: ElementVisit): void {
  const children = childrenOf(el.node);
  const first = children.find((c) => isElementTag(tagOf(c)));
  for (const child of children) visit(state, child, child === first ? el.ctx : { ...el.ctx, rendered: false }, el.active, false);
}

/** A shape element: its contours if it is read and painted, else why it adds none. */
function readShape(state: ReadState, el: ElementVisit): void {
  if (!el.active) return;
  if (!el.ctx.rendered || !el.ctx.visible) return;
  state.shapesSeen++;
  const filled = !isNoPaint(el.ctx.fill);
  const stroked = !isNoPaint(el.ctx.stroke);
  if (!filled && !stroked && !el.isPick) {
    state.unfilled++;
    return;
  }
  const d = shapePathData(state, el);
  if (d === null) return;
  const contours = transformContours(parseShapePath(state.file, el, d), el.ctx.m);
  if (filled) addContours(state, el, contours);
  else {
    state.strokeStyle ??= strokeStyle(el.ctx);
    for (const contour of contours) state.stroked.push({ contour, element: el.ref, fillRule: el.ctx.fillRule });
  }
}

/** The shape's path data (`d`, or a basic shape's equivalent path); null, warned, if it draws nothing. */
function shapePathData(state: ReadState, el: ElementVisit): string | null {
  let elementPath;
  try {
    elementPath = shapeElementPath(el.tag, el.attrs);
  } catch (e) {
    if (e instanceof AttributeError) throw new InputError('svg-attribute', `${place(state.file, el.ref)}: ${e.message}`, { cause: e });
    throw e;
  }
  if (elementPath.d === null) {
    state.warnings.push(`${place(state.file, el.ref)}: draws nothing (${elementPath.reason}), skipped`);
    return null;
  }
  return elementPath.d;
}

/** Parses the shape's path data; errors name the `d` attribute or the equivalent path. */
function parseShapePath(file: string, el: ElementVisit, d: string): CubicContour[] {
  try {
    // Counted before it is built (READ_LIMITS): one huge `d` stops at the first command past them.
    return parsePath(d, { limits: { subpaths: READ_LIMITS.contours, segments: READ_LIMITS.segments } });
  } catch (e) {
    throw locateError(e, el.tag === 'path' ? `${place(file, el.ref)}, attribute d` : `${place(file, el.ref)}, its equivalent path "${d}"`);
  }
}

/** Records a filled shape's contours, closed; those painting no area are dropped with a warning. */
function addContours(state: ReadState, el: ElementVisit, contours: readonly CubicContour[]): void {
  let dropped = 0;
  for (let c of contours) {
    c = closeContour(c);
    if (isNegligibleArea(c)) {
      dropped++;
      continue;
    }
    state.out.push({ contour: c, element: el.ref, fillRule: el.ctx.fillRule });
  }
  if (dropped > 0) {
    state.warnings.push(`${place(state.file, el.ref)}: ${dropped === contours.length ? 'paints' : `${dropped} of its ${contours.length} subpaths paint`} no area, skipped`);
  }
}

/** The element's context: its parent's with its own transform, viewport, fill, fill-rule, visibility and display. */
function childContext(file: string, parent: Context, props: Readonly<Record<string, string>>, tag: string, isRoot: boolean, ref: SvgElementRef): Context {
  const [m, viewport] = elementMatrix(file, parent, props, tag, isRoot, ref);
  const fill = props.fill === undefined || props.fill.trim() === 'inherit' ? parent.fill : props.fill.trim();
  const inherit = (v: string | undefined, from: string) => (v === undefined || v.trim() === 'inherit' ? from : v.trim());
  const stroke = inherit(props.stroke, parent.stroke);
  const strokeWidth = inherit(props['stroke-width'], parent.strokeWidth);
  const lineCap = inherit(props['stroke-linecap'], parent.lineCap);
  const lineJoin = inherit(props['stroke-linejoin'], parent.lineJoin);
  let fillRule = parent.fillRule;
  const fr = props['fill-rule']?.trim();
  if (fr === 'evenodd' || fr === 'nonzero') fillRule = fr;
  else if (fr !== undefined && fr !== 'inherit') {
    throw new InputError('svg-attribute', `${place(file, ref)}: fill-rule="${fr}" is not "nonzero" or "evenodd"`);
  }
  const vis = props.visibility?.trim();
  const visible = vis === 'hidden' || vis === 'collapse' ? false : vis === 'visible' ? true : parent.visible;
  const rendered = parent.rendered && props.display?.trim() !== 'none';
  return { m, fill, stroke, strokeWidth, lineCap, lineJoin, fillRule, visible, rendered, viewport };
}

/** The element's user-space matrix and viewport: a nested `<svg>`'s viewport mapping, or its `transform`. */
function elementMatrix(
  file: string, parent: Context, props: Readonly<Record<string, string>>, tag: string, isRoot: boolean, ref: SvgElementRef,
): [Matrix, readonly [number, number] | null] {
  let m = parent.m;
  let viewport = parent.viewport;
  if (tag === 'svg' && !isRoot) {
    // A nested viewport: translate(x, y), then its viewBox mapped onto width × height.
    const [nm, vp] = nestedViewport(props, parent.viewport, (e) => new InputError('svg-attribute', `${place(file, ref)}: ${e.message}`, { cause: e }));
    m = multiply(m, nm);
    viewport = vp;
  }
  if (props.transform !== undefined && tag !== 'svg') {
    try {
      m = multiply(m, parseTransform(props.transform));
    } catch (e) {
      if (e instanceof TransformSyntaxError) {
        throw new InputError('svg-transform', `${place(file, ref)}, attribute transform="${props.transform}": ${e.message}`, { cause: e });
      }
      throw e;
    }
  }
  return [m, viewport];
}

/** The error for a pick that matches no id, listing the file's first ids. */
function idNotFoundError(file: string, pick: string, ids: readonly string[]): InputError {
  const known = ids.length ? ` (ids in the file: ${ids.slice(0, 12).join(', ')}${ids.length > 12 ? ', …' : ''})` : ' (it has no ids)';
  return new InputError('svg-id-not-found', `${file}: no element with id="${pick}"${known}`);
}

/**
 * A shape's stroke in root units: the width scaled by the element's transform (the square root of
 * its determinant: exact for similarities, the mean scale otherwise); unknown caps and joins, and
 * widths that are not plain numbers (percentages), fall back to SVG's initial values.
 */
function strokeStyle(ctx: Context): SvgStroke {
  const w = Number.parseFloat(ctx.strokeWidth);
  const [a, b, c, d] = ctx.m;
  const scale = Math.sqrt(Math.abs(a * d - b * c));
  const cap = ctx.lineCap === 'round' || ctx.lineCap === 'square' ? ctx.lineCap : 'butt';
  const join = ctx.lineJoin === 'round' || ctx.lineJoin === 'bevel' ? ctx.lineJoin : 'miter';
  return { width: (Number.isFinite(w) && w >= 0 && !ctx.strokeWidth.endsWith('%') ? w : 1) * scale, cap, join };
}

/** The error for a read that found no filled shape, saying why. */
function noShapesError(state: ReadState): InputError {
  const what = state.found ? place(state.file, state.found) : state.file;
  const why = state.unfilled > 0
    ? `: ${state.unfilled} shape element${state.unfilled > 1 ? 's have' : ' has'} fill="none" and no stroke`
    : state.shapesSeen > 0 ? ': every shape draws nothing' : ': no path, rect, circle, ellipse, polyline or polygon';
  return new InputError('svg-no-shapes', `${what}: no painted shape to blend${why}`);
}

/** `<path id="a">` or `<rect>`, with the element's position: "(element 4)". */
export function describe(ref: SvgElementRef): string {
  return `<${ref.tag}${ref.id !== null ? ` id="${ref.id}"` : ''}> (element ${ref.index})`;
}

function tagOf(node: XmlNode): string | null {
  for (const k of Object.keys(node)) if (k !== ':@') return k;
  return null;
}

/** Whether a node's tag names an element (not text, a comment or a processing instruction). */
function isElementTag(tag: string | null): tag is string {
  return tag !== null && !tag.startsWith('#') && !tag.startsWith('?');
}

function localName(tag: string): string {
  return tag.startsWith('svg:') ? tag.slice(4) : tag;
}

function attrsOf(node: XmlNode): Record<string, string> {
  const a = node[':@'];
  if (!a || typeof a !== 'object') return {};
  const out: Record<string, string> = {};
  for (const [k, v] of Object.entries(a as Record<string, unknown>)) out[k] = String(v);
  return out;
}

function childrenOf(node: XmlNode): XmlNode[] {
  const tag = tagOf(node);
  const c = tag === null ? undefined : node[tag];
  return Array.isArray(c) ? (c as XmlNode[]) : [];
}

function textOf(node: XmlNode): string {
  return childrenOf(node).map((c) => (typeof c['#text'] === 'string' ? c['#text'] : '')).join('');
}

/** CSS declarations of a `style` attribute ("fill: none; fill-rule: evenodd"). */
function parseStyle(style: string | undefined): Record<string, string> {
  const out: Record<string, string> = {};
  if (!style) return out;
  for (const decl of style.split(';')) {
    const i = decl.indexOf(':');
    if (i < 0) continue;
    const name = decl.slice(0, i).trim().toLowerCase();
    const value = decl.slice(i + 1).replace(/!important\s*$/i, '').trim();
    if (name) out[name] = value;
  }
  return out;
}

/** Whether a fill paint paints nothing. */
function isNoPaint(fill: string): boolean {
  const f = fill.trim().toLowerCase();
  return f === 'none' || f === 'transparent';
}

/** Closes an open contour with a straight segment back to its start (as SVG fills it). */
function closeContour(c: CubicContour): CubicContour {
  if (c.closed) return c;
  const p = c.points;
  const n = p.length;
  const x0 = p[0], y0 = p[1], x1 = p[n - 2], y1 = p[n - 1];
  if (x0 === x1 && y0 === y1) return { closed: true, points: p.slice() };
  return {
    closed: true,
    points: [...p, x1 + (x0 - x1) / 3, y1 + (y0 - y1) / 3, x1 + (2 * (x0 - x1)) / 3, y1 + (2 * (y0 - y1)) / 3, x0, y0],
  };
}

/** Zero area (to rounding): a closed contour that paints nothing. */
function isNegligibleArea(c: CubicContour): boolean {
  let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
  for (let k = 0; k < c.points.length; k += 2) {
    minX = Math.min(minX, c.points[k]); maxX = Math.max(maxX, c.points[k]);
    minY = Math.min(minY, c.points[k + 1]); maxY = Math.max(maxY, c.points[k + 1]);
  }
  const extent = Math.max(maxX - minX, maxY - minY);
  return !(Math.abs(signedArea(c)) > 1e-12 * extent * extent);
}

const NUMBER_LIST = /[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?/g;

function parseViewBox(raw: string | undefined): [number, number, number, number] | null | 'bad' {
  if (raw === undefined) return null;
  const nums = raw.match(NUMBER_LIST)?.map(Number) ?? [];
  if (nums.length !== 4 || !nums.every(Number.isFinite) || raw.replace(NUMBER_LIST, '').replace(/[\s,]/g, '') !== '' || nums[2] < 0 || nums[3] < 0) return 'bad';
  return [nums[0], nums[1], nums[2], nums[3]];
}

function rootViewBox(attrs: Readonly<Record<string, string>>, file: string): [number, number, number, number] | null {
  const vb = parseViewBox(attrs.viewBox);
  if (vb === 'bad') throw new InputError('svg-attribute', `${file}: <svg> (element 1): viewBox="${attrs.viewBox}" is not four numbers "min-x min-y width height" (width and height ≥ 0)`);
  if (vb) return vb;
  try {
    const w = attrs.width !== undefined && !attrs.width.includes('%') ? parseLength(attrs, 'width', 0) : undefined;
    const h = attrs.height !== undefined && !attrs.height.includes('%') ? parseLength(attrs, 'height', 0) : undefined;
    return w !== undefined && h !== undefined ? [0, 0, w, h] : null;
  } catch {
    return null; // width/height in other units: no user-unit box to record
  }
}

/** translate(x, y)·(viewBox → width × height, preserveAspectRatio) of a nested <svg>. */
function nestedViewport(
  props: Readonly<Record<string, string>>, parent: readonly [number, number] | null, fail: (e: Error) => Error,
): [Matrix, readonly [number, number] | null] {
  try {
    const length = (name: string, fallback: number) => {
      const raw = props[name]?.trim();
      if (raw?.endsWith('%') && parent) {
        const v = Number(raw.slice(0, -1));
        if (Number.isFinite(v)) return (v / 100) * (name === 'width' || name === 'x' ? parent[0] : parent[1]);
      }
      return parseLength(props, name, fallback);
    };
    const x = length('x', 0);
    const y = length('y', 0);
    const vb = parseViewBox(props.viewBox);
    if (vb === 'bad') throw new AttributeError('viewBox', `viewBox="${props.viewBox}" is not four numbers`);
    const w = length('width', parent ? parent[0] : vb ? vb[2] : 0);
    const h = length('height', parent ? parent[1] : vb ? vb[3] : 0);
    const t: Matrix = [1, 0, 0, 1, x, y];
    if (!vb || vb[2] === 0 || vb[3] === 0) return [t, [w, h]];
    const par = (props.preserveAspectRatio ?? 'xMidYMid meet').trim().split(/\s+/);
    let sx = w / vb[2], sy = h / vb[3];
    let tx = -vb[0] * sx, ty = -vb[1] * sy;
    if (par[0] !== 'none') {
      const s = par[1] === 'slice' ? Math.max(sx, sy) : Math.min(sx, sy);
      sx = sy = s;
      const align = par[0] ?? 'xMidYMid';
      const fx = align.startsWith('xMid') ? 0.5 : align.startsWith('xMax') ? 1 : 0;
      const fy = align.endsWith('YMid') ? 0.5 : align.endsWith('YMax') ? 1 : 0;
      tx = -vb[0] * s + fx * (w - vb[2] * s);
      ty = -vb[1] * s + fy * (h - vb[3] * s);
    }
    return [multiply(t, [sx, 0, 0, sy, tx, ty]), [vb[2], vb[3]]];
  } catch (e) {
    throw e instanceof AttributeError ? fail(e) : e;
  }
}
