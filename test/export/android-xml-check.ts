// Test helper of the Android export suite: strict XML parsing, a checker of the elements and
// attributes Android documents for VectorDrawable and AnimatedVectorDrawable files (and of their
// value formats), Android's path-morphing rule, the timeline an AVD's animators make, and the
// independent VectorDrawable → SVG conversion (vector-drawable-svg) as drawn subpaths.
import { createRequire } from 'node:module';
import { DOMParser } from '@xmldom/xmldom';
import { XMLValidator } from 'fast-xml-parser';
import { subpaths, type Subpath } from './path-compare.js';

const require = createRequire(import.meta.url);
/** xmldom's nodes, typed as the DOM's (its declarations use the DOM library's types). */
export type XDocument = Document;
export type XElement = Element;

const vd2svg = require('vector-drawable-svg') as { transform(xml: string): string };

export const ANDROID_NS = 'http://schemas.android.com/apk/res/android';
export const AAPT_NS = 'http://schemas.android.com/aapt';

/**
 * Parses XML strictly: fast-xml-parser's validator (well-formedness, one root, no unclosed or
 * mismatched tags, no bad entities), then xmldom with every warning and error fatal.
 * @throws Error naming the problem
 */
export function parseXmlStrict(xml: string): XDocument {
  const v = XMLValidator.validate(xml, { allowBooleanAttributes: false });
  if (v !== true) throw new Error(`not well-formed XML: ${v.err.code} ${v.err.msg} at line ${v.err.line}`);
  const fail = (m: string) => { throw new Error(`xmldom: ${m}`); };
  return new DOMParser({ errorHandler: { warning: fail, error: fail, fatalError: fail } }).parseFromString(xml, 'text/xml');
}

/** Value formats of attributes, as Android's resource compiler reads them. */
const FLOAT = /^-?(?:\d+\.?\d*|\.\d+)$/;
const INT = /^-?\d+$/;
const COLOR = /^#(?:[0-9a-fA-F]{3,4}|[0-9a-fA-F]{6}|[0-9a-fA-F]{8})$/;
const DIMENSION = /^(?:\d+\.?\d*|\.\d+)(?:dp|dip|px|sp|pt|in|mm)$/;
/** Path data of the commands Android's PathParser knows, plain decimal numbers only. */
const PATH = /^(?:[MmLlHhVvCcSsQqTtAaZz]|-?(?:\d+\.?\d*|\.\d+)|[ ,])+$/;

type Format = (v: string) => boolean;
const float: Format = (v) => FLOAT.test(v);
const positive: Format = (v) => FLOAT.test(v) && Number(v) > 0;
const nonNegative: Format = (v) => FLOAT.test(v) && Number(v) >= 0;
const unit: Format = (v) => FLOAT.test(v) && Number(v) >= 0 && Number(v) <= 1;
const int: Format = (v) => INT.test(v);
const color: Format = (v) => COLOR.test(v);
const dimension: Format = (v) => DIMENSION.test(v) && parseFloat(v) > 0;
const pathData: Format = (v) => PATH.test(v);
const oneOf = (...xs: string[]): Format => (v) => xs.includes(v);
const name: Format = (v) => /^[A-Za-z_][A-Za-z0-9_]*$/.test(v);
/** A reference to one of the platform's interpolators. */
const interpolator: Format = (v) => /^@android:(?:anim|interpolator)\/[a-z_]+$/.test(v);
const any: Format = () => true;

/**
 * Elements and their attributes, as documented:
 * - VectorDrawable: https://developer.android.com/reference/android/graphics/drawable/VectorDrawable
 * - AnimatedVectorDrawable: https://developer.android.com/reference/android/graphics/drawable/AnimatedVectorDrawable
 * - animation resources (<set>, <objectAnimator>): https://developer.android.com/guide/topics/resources/animation-resource
 * The element's parent is checked too (`parents`; "#document" for the root).
 */
export const SCHEMA: Record<string, { parents: string[]; attrs: Record<string, Format> }> = {
  vector: {
    parents: ['#document', 'aapt:attr'],
    attrs: {
      'android:name': any, 'android:width': dimension, 'android:height': dimension, 'android:viewportWidth': positive,
      'android:viewportHeight': positive, 'android:tint': color, 'android:tintMode': oneOf('src_over', 'src_in', 'src_atop', 'multiply', 'screen', 'add'),
      'android:autoMirrored': oneOf('true', 'false'), 'android:alpha': unit,
    },
  },
  group: {
    parents: ['vector', 'group'],
    attrs: {
      'android:name': any, 'android:rotation': float, 'android:pivotX': float, 'android:pivotY': float, 'android:scaleX': float,
      'android:scaleY': float, 'android:translateX': float, 'android:translateY': float,
    },
  },
  path: {
    parents: ['vector', 'group'],
    attrs: {
      'android:name': any, 'android:pathData': pathData, 'android:fillColor': color, 'android:strokeColor': color,
      'android:strokeWidth': nonNegative, 'android:strokeAlpha': unit, 'android:fillAlpha': unit,
      'android:trimPathStart': unit, 'android:trimPathEnd': unit, 'android:trimPathOffset': unit,
      'android:strokeLineCap': oneOf('butt', 'round', 'square'), 'android:strokeLineJoin': oneOf('miter', 'round', 'bevel'),
      'android:strokeMiterLimit': positive, 'android:fillType': oneOf('nonZero', 'evenOdd'),
    },
  },
  'animated-vector': { parents: ['#document'], attrs: { 'android:drawable': any } },
  target: { parents: ['animated-vector'], attrs: { 'android:name': any, 'android:animation': any } },
  'aapt:attr': { parents: ['animated-vector', 'target'], attrs: { name: oneOf('android:drawable', 'android:animation') } },
  set: { parents: ['aapt:attr', 'set'], attrs: { 'android:ordering': oneOf('together', 'sequentially') } },
  objectAnimator: {
    parents: ['aapt:attr', 'set'],
    attrs: {
      'android:propertyName': any, 'android:duration': (v) => int(v) && Number(v) >= 0, 'android:valueFrom': any, 'android:valueTo': any,
      'android:startOffset': (v) => int(v) && Number(v) >= 0, 'android:repeatCount': (v) => int(v) && Number(v) >= -1,
      'android:repeatMode': oneOf('restart', 'reverse'), 'android:valueType': oneOf('floatType', 'intType', 'colorType', 'pathType'),
      'android:interpolator': interpolator,
    },
  },
};

/** Properties an objectAnimator may animate on a <path>, with the value type and format they take (AnimatedVectorDrawable's table). */
const PATH_PROPERTIES: Record<string, { type: string; format: Format }> = {
  pathData: { type: 'pathType', format: pathData },
  strokeWidth: { type: 'floatType', format: nonNegative },
  strokeAlpha: { type: 'floatType', format: unit },
  fillAlpha: { type: 'floatType', format: unit },
  trimPathStart: { type: 'floatType', format: unit },
  trimPathEnd: { type: 'floatType', format: unit },
  trimPathOffset: { type: 'floatType', format: unit },
  strokeColor: { type: 'colorType', format: color },
  fillColor: { type: 'colorType', format: color },
};

/** An attribute's value, or null when absent (xmldom's getAttribute gives "" for an absent one). */
export const attr = (e: XElement, n: string): string | null => (e.hasAttribute(n) ? e.getAttribute(n) : null);
const elements = (n: XElement): XElement[] => Array.from(n.childNodes as unknown as ArrayLike<XElement>).filter((c) => c.nodeType === 1);
const attrs = (e: XElement) => Array.from(e.attributes as unknown as ArrayLike<{ name: string; value: string }>);

/**
 * Problems of an Android drawable file: elements or attributes Android does not document where
 * they are, values of the wrong format, namespaces other than Android's and AAPT's, targets that
 * name no path or paths named twice, animators of properties a path does not have or with values
 * of another type, text content. Empty when the file is as Android documents it.
 */
export function androidProblems(doc: XDocument): string[] {
  const out: string[] = [];
  const root = doc.documentElement as unknown as XElement;
  const names = new Map<string, number>();
  const targets: XElement[] = [];
  const walk = (e: XElement, parent: string, at: string) => {
    const tag = e.tagName;
    const where = `${at}/${tag}`;
    const spec = SCHEMA[tag];
    if (!spec) {
      out.push(`${where}: element Android does not document`);
      return;
    }
    if (!spec.parents.includes(parent)) out.push(`${where}: not allowed inside <${parent}>`);
    for (const { name: a, value } of attrs(e)) {
      if (a === 'xmlns:android') { if (value !== ANDROID_NS) out.push(`${where}: xmlns:android="${value}"`); continue; }
      if (a === 'xmlns:aapt') { if (value !== AAPT_NS) out.push(`${where}: xmlns:aapt="${value}"`); continue; }
      const f = spec.attrs[a];
      if (!f) out.push(`${where}: attribute ${a} not documented for <${tag}>`);
      else if (!f(value)) out.push(`${where}: ${a}="${value.slice(0, 40)}" is not in the documented format`);
    }
    if (tag === 'aapt:attr') {
      const want = parent === 'animated-vector' ? 'android:drawable' : 'android:animation';
      if (e.getAttribute('name') !== want) out.push(`${where}: name should be ${want} inside <${parent}>`);
      const kids = elements(e);
      if (kids.length !== 1) out.push(`${where}: holds ${kids.length} elements, expected one resource`);
      else if (want === 'android:drawable' && kids[0].tagName !== 'vector') out.push(`${where}: the drawable is <${kids[0].tagName}>`);
      else if (want === 'android:animation' && !['set', 'objectAnimator'].includes(kids[0].tagName)) out.push(`${where}: the animation is <${kids[0].tagName}>`);
    }
    if (tag === 'path' && e.hasAttribute('android:name')) names.set(e.getAttribute('android:name')!, (names.get(e.getAttribute('android:name')!) ?? 0) + 1);
    if (tag === 'path' && !e.hasAttribute('android:pathData')) out.push(`${where}: no pathData`);
    if (tag === 'target') targets.push(e);
    for (const c of Array.from(e.childNodes as unknown as ArrayLike<{ nodeType: number; nodeValue: string | null }>)) {
      if (c.nodeType === 3 && c.nodeValue!.trim() !== '') out.push(`${where}: text content`);
    }
    elements(e).forEach((c, i) => walk(c, tag, `${where}[${i}]`));
  };
  walk(root, '#document', '');
  for (const [n, count] of names) {
    if (!name(n)) out.push(`path name "${n}" is not an identifier`);
    if (count > 1) out.push(`path name "${n}" used ${count} times`);
  }
  for (const t of targets) {
    const n = t.getAttribute('android:name') ?? '';
    if (!names.has(n)) out.push(`target "${n}" names no path`);
    for (const a of Array.from(t.getElementsByTagName('objectAnimator') as unknown as ArrayLike<XElement>)) {
      const p = PATH_PROPERTIES[a.getAttribute('android:propertyName') ?? ''];
      if (!p) { out.push(`target "${n}": property ${a.getAttribute('android:propertyName')} of no path`); continue; }
      if (a.getAttribute('android:valueType') !== p.type) out.push(`target "${n}": ${a.getAttribute('android:propertyName')} needs valueType ${p.type}`);
      for (const v of ['android:valueFrom', 'android:valueTo']) if (!p.format(a.getAttribute(v) ?? '')) out.push(`target "${n}": ${v} of ${a.getAttribute('android:propertyName')} not in its format`);
    }
  }
  return out;
}

/** A node of Android path data as PathParser makes them: one per command letter, with its numbers. */
export interface PathNode {
  type: string;
  params: number[];
}

/** Android path data as PathParser's nodes (a command letter and every number up to the next letter). */
export function pathNodes(d: string): PathNode[] {
  const out: PathNode[] = [];
  for (const tok of d.match(/[A-Za-z]|-?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?/g) ?? []) {
    if (/^[A-Za-z]$/.test(tok)) out.push({ type: tok, params: [] });
    else if (out.length === 0) throw new Error(`number before any command in ${d.slice(0, 40)}`);
    else out[out.length - 1].params.push(Number(tok));
  }
  return out;
}

/** PathParser.canMorph: the same number of nodes, and node by node the same command and the same number of numbers. */
export function canMorph(a: string, b: string): boolean {
  const p = pathNodes(a), q = pathNodes(b);
  return p.length === q.length && p.every((n, i) => n.type === q[i].type && n.params.length === q[i].params.length);
}

/** PathParser.interpolatePathDataNodes: number by number, from + (to − from) × fraction. */
export function interpolatePath(a: string, b: string, f: number): string {
  const p = pathNodes(a), q = pathNodes(b);
  return p.map((n, i) => n.type + n.params.map((x, k) => x + (q[i].params[k] - x) * f).join(' ')).join('');
}

/** One animator on the file's timeline (ms), with its values and repetition. */
export interface Timed {
  property: string;
  from: string;
  to: string;
  start: number;
  duration: number;
  repeatCount: number;
  repeatMode: string;
  interpolator: string | null;
}

/** The animators of a target's animation with their start times, as AnimatorSet plays them (together: all at its start; sequentially: one after another). */
export function timeline(animation: XElement): { animators: Timed[]; end: number } {
  const animators: Timed[] = [];
  const visit = (e: XElement, start: number): number => {
    if (e.tagName === 'objectAnimator') {
      const duration = Number(attr(e, 'android:duration') ?? 300);
      const offset = Number(attr(e, 'android:startOffset') ?? 0);
      const repeatCount = Number(attr(e, 'android:repeatCount') ?? 0);
      animators.push({
        property: attr(e, 'android:propertyName')!, from: attr(e, 'android:valueFrom')!, to: attr(e, 'android:valueTo')!,
        start: start + offset, duration, repeatCount, repeatMode: attr(e, 'android:repeatMode') ?? 'restart', interpolator: attr(e, 'android:interpolator'),
      });
      return start + offset + (repeatCount < 0 ? Infinity : duration * (repeatCount + 1));
    }
    const sequential = attr(e, 'android:ordering') === 'sequentially';
    let t = start, end = start;
    for (const c of elements(e)) {
      const e2 = visit(c, sequential ? t : start);
      if (sequential) t = e2;
      end = Math.max(end, e2);
    }
    return sequential ? t : end;
  };
  const end = visit(animation, 0);
  return { animators, end };
}

/**
 * The value of `property` at time `ms` as the animators set it (linear interpolators): the last
 * animator that has started holds its value (between its valueFrom and valueTo while it runs,
 * with its repeats; its valueTo after). Numbers as a list (path data: every number in order).
 */
export function valueAt(animators: Timed[], property: string, ms: number): { from: string; to: string; f: number } | null {
  const own = animators.filter((a) => a.property === property && a.start <= ms).sort((a, b) => a.start - b.start);
  if (own.length === 0) return null;
  const a = own[own.length - 1];
  const runs = a.repeatCount < 0 ? Infinity : a.repeatCount + 1;
  const local = ms - a.start;
  if (a.duration === 0 || local >= a.duration * runs) return { from: a.from, to: a.to, f: a.repeatMode === 'reverse' && runs % 2 === 0 ? 0 : 1 };
  const k = Math.floor(local / a.duration);
  let f = (local - k * a.duration) / a.duration;
  if (a.repeatMode === 'reverse' && k % 2 === 1) f = 1 - f;
  return { from: a.from, to: a.to, f };
}

/** A drawn path of the SVG vector-drawable-svg makes: its subpaths in output pixels and its paint. */
export interface SvgPath {
  subpaths: Subpath[];
  fill: string | null;
  fillRule: string | null;
  stroke: string | null;
  strokeWidthPx: number | null;
  cap: string | null;
  join: string | null;
  opacity: number | null;
}

/**
 * Converts a VectorDrawable with vector-drawable-svg and reads the SVG back: every path's points
 * mapped through its groups' translate() and the viewBox onto the width × height (px = dp).
 */
export function drawnBySvg(vectorXml: string): { width: number; height: number; paths: SvgPath[] } {
  const svg = parseXmlStrict(vd2svg.transform(vectorXml));
  const root = svg.documentElement as unknown as XElement;
  const width = Number(attr(root, 'width')), height = Number(attr(root, 'height'));
  const [, , vw, vh] = attr(root, 'viewBox')!.split(/[ ,]+/).map(Number);
  const sx = width / vw, sy = height / vh;
  const paths: SvgPath[] = [];
  const walk = (e: XElement, dx: number, dy: number) => {
    let x = dx, y = dy;
    const t = attr(e, 'transform');
    if (t) {
      const m = /^translate\(\s*(-?[\d.]+)\s*,\s*(-?[\d.]+)\s*\)$/.exec(t);
      if (!m) throw new Error(`transform ${t}: only translate() expected`);
      x += Number(m[1]);
      y += Number(m[2]);
    }
    if (e.tagName === 'path') {
      const mapped = subpaths(attr(e, 'd') ?? '').map(({ pts, closed }) => ({ closed, pts: pts.map((v, i) => (i % 2 ? (v + y) * sy : (v + x) * sx)) }));
      const sw = attr(e, 'stroke-width');
      const op = attr(e, 'stroke-opacity');
      paths.push({
        subpaths: mapped, fill: attr(e, 'fill'), fillRule: attr(e, 'fill-rule'), stroke: attr(e, 'stroke'),
        strokeWidthPx: sw === null ? null : Number(sw) * sx, cap: attr(e, 'stroke-linecap'), join: attr(e, 'stroke-linejoin'), opacity: op === null ? null : Number(op),
      });
    }
    elements(e).forEach((c) => walk(c, x, y));
  };
  walk(root, 0, 0);
  return { width, height, paths };
}
