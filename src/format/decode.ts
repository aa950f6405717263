// Validating decoder of blend documents: untrusted JSON in, a document the player can draw at
// every t (no NaN, no crash), or a FormatError naming what is wrong and where.
// Dependency-free: the player uses it.

import { FormatError } from './format-error.js';
import { checkDrawable } from './check-drawable.js';
import { checkSize, type DocumentLimits } from './check-size.js';
import type { BlendDocumentV1, ContourPairV1, WorkV1 } from './types.js';
import { FORMAT_NAME, FORMAT_VERSION } from './version.js';

/** Largest magnitude of a number a document holds (checkDrawable's bound: no frame overflows). */
const MAX_NUMBER = 1e15;

/** Longest free text a document holds (the generator, the quality guard's change descriptions). */
const MAX_TEXT = 1000;

/**
 * Checks a parsed (or string) blend document and returns it typed.
 *
 * Checked, beyond the JSON shape of format version 1: every number finite; knot vectors
 * non-decreasing, n + 4 knots for n ≥ 4 control points, a non-empty domain; both ends of a
 * contour with equal lengths; closed contours closed exactly at both ends. These make every
 * frame drawable: the interpolated knots of any t are a convex combination of two
 * non-decreasing vectors with non-empty domains, so they are non-decreasing with a non-empty
 * domain too, and every Bézier extraction divides by a positive span width.
 *
 * Size: at most `limits.contours` contours (2,000) and `limits.numbers` knots and coordinates
 * (120,000: 20,000 control points, a frame in well under 100 ms), checked first ('too-large').
 * Every number within ±1e15, stroke widths from 0 to 1e15; the free text (generator, the quality
 * record's change descriptions) at most 1,000 characters with no control characters or unpaired
 * surrogates; every named value from its list.
 *
 * @param input a JSON string or the value JSON.parse returned
 * @param limits size limits (DEFAULT_DOCUMENT_LIMITS)
 * @throws FormatError with `code` and a JSON `path`
 */
export function decodeDocument(input: unknown, limits: DocumentLimits = {}): BlendDocumentV1 {
  const doc = parsedJson(input);
  if (!isObject(doc)) throw new FormatError('not-a-document', '$', 'a blend document is a JSON object');
  if (doc.format !== FORMAT_NAME) {
    throw new FormatError('not-a-document', '$.format', `expected "${FORMAT_NAME}", got ${show(doc.format)}`);
  }
  if (doc.version !== FORMAT_VERSION) {
    throw new FormatError('unsupported-version', '$.version', `this reader knows format version ${FORMAT_VERSION}, got ${show(doc.version)}`);
  }
  checkSize(doc, limits);
  text(doc.generator, '$.generator');
  if (!isObject(doc.options)) throw new FormatError('bad-structure', '$.options', 'expected an object');
  if (doc.options.path !== undefined && doc.options.path !== 'linear' && doc.options.path !== 'intrinsic') {
    throw new FormatError('bad-value', '$.options.path', `expected "linear" or "intrinsic", got ${show(doc.options.path)}`);
  }
  if (doc.options.paint !== undefined && doc.options.paint !== 'fill' && doc.options.paint !== 'stroke') {
    throw new FormatError('bad-value', '$.options.paint', `expected "fill" or "stroke", got ${show(doc.options.paint)}`);
  }
  const span = doc.options.vanishSpan;
  if (span !== undefined && !(typeof span === 'number' && span > 0 && span <= 1)) {
    throw new FormatError('bad-value', '$.options.vanishSpan', `expected a number in (0, 1], got ${show(span)}`);
  }
  const lean = doc.options.lean;
  if (lean !== undefined && !(typeof lean === 'number' && lean >= 0 && lean <= 0.01)) {
    throw new FormatError('bad-value', '$.options.lean', `expected a number in [0, 0.01], got ${show(lean)}`);
  }
  if (doc.fillRule !== 'nonzero' && doc.fillRule !== 'evenodd') {
    throw new FormatError('bad-value', '$.fillRule', `expected "nonzero" or "evenodd", got ${show(doc.fillRule)}`);
  }
  work(doc.work, '$.work');
  if (doc.stroke !== undefined) stroke(doc.stroke);
  if (doc.viewBox !== undefined) viewBox(doc.viewBox);
  if (doc.quality !== undefined) quality(doc.quality);
  if (!Array.isArray(doc.contours)) throw new FormatError('bad-structure', '$.contours', 'expected an array');
  if (doc.text !== undefined) textRecord(doc.text, doc.contours.length);
  doc.contours.forEach((c: unknown, i: number) => contour(c, `$.contours[${i}]`));
  // The drawing-critical checks (numbers, knot order, lengths) are the player's own.
  checkDrawable(doc);
  doc.contours.forEach((c, i) => {
    for (const end of ['from', 'to'] as const) {
      const p = c[end].points;
      if (c.closed && (p[0] !== p[p.length - 2] || p[1] !== p[p.length - 1])) {
        throw new FormatError('bad-value', `$.contours[${i}].${end}.points`, 'a closed contour must end where it starts');
      }
    }
  });
  return doc;
}

function contour(c: unknown, path: string): asserts c is ContourPairV1 {
  if (!isObject(c)) throw new FormatError('bad-structure', path, 'expected a contour object');
  if (typeof c.closed !== 'boolean') throw new FormatError('bad-value', `${path}.closed`, `expected true or false, got ${show(c.closed)}`);
  if (!Number.isInteger(c.depth) || (c.depth as number) < 0) throw new FormatError('bad-value', `${path}.depth`, `expected an integer ≥ 0, got ${show(c.depth)}`);
  if (c.path !== 'linear' && c.path !== 'intrinsic') throw new FormatError('bad-value', `${path}.path`, `expected "linear" or "intrinsic", got ${show(c.path)}`);
  if (!isObject(c.source)) throw new FormatError('bad-structure', `${path}.source`, 'expected { from, to }');
  for (const end of ['from', 'to'] as const) {
    const v = c.source[end];
    if (v !== null && !(Number.isInteger(v) && (v as number) >= 0)) throw new FormatError('bad-value', `${path}.source.${end}`, `expected an index or null, got ${show(v)}`);
  }
  work(c.work, `${path}.work`);
  if (c.ink !== undefined && c.ink !== 'shared' && c.ink !== 'from' && c.ink !== 'to') throw new FormatError('bad-value', `${path}.ink`, `expected "shared", "from" or "to" (or no field), got ${show(c.ink)}`);
  if (c.time !== undefined) {
    const w = c.time;
    if (!Array.isArray(w) || w.length !== 2) throw new FormatError('bad-structure', `${path}.time`, 'expected [t0, t1]');
    if (!w.every((x) => typeof x === 'number' && x >= 0 && x <= 1) || !(w[0] < w[1])) {
      throw new FormatError('bad-value', `${path}.time`, `expected 0 ≤ t0 < t1 ≤ 1, got ${show(w)}`);
    }
  }
  if (c.search !== undefined) {
    const q = c.search;
    if (!isObject(q)) throw new FormatError('bad-structure', `${path}.search`, 'expected { starts, tried, maxRun }');
    for (const k of Object.keys(q)) {
      if (k !== 'starts' && k !== 'tried' && k !== 'maxRun') throw new FormatError('bad-structure', `${path}.search.${k}`, 'unknown field');
    }
    for (const k of ['starts', 'tried', 'maxRun'] as const) {
      if (!Number.isInteger(q[k]) || (q[k] as number) < 1) throw new FormatError('bad-value', `${path}.search.${k}`, `expected an integer ≥ 1, got ${show(q[k])}`);
    }
    if ((q.tried as number) > (q.starts as number)) throw new FormatError('bad-value', `${path}.search.tried`, `expected at most starts (${show(q.starts)}), got ${show(q.tried)}`);
  }
}

function viewBox(v: unknown): void {
  if (!Array.isArray(v) || v.length !== 4) throw new FormatError('bad-structure', '$.viewBox', 'expected [x, y, width, height]');
  v.forEach((x: unknown, i: number) => {
    if (typeof x !== 'number' || !(Math.abs(x) <= MAX_NUMBER)) throw new FormatError('bad-value', `$.viewBox[${i}]`, `expected a number within ±1e15, got ${show(x)}`);
  });
  if (!(v[2] > 0 && v[3] > 0)) throw new FormatError('bad-value', '$.viewBox', `expected a positive width and height, got ${show(v[2])} and ${show(v[3])}`);
}

function stroke(s: unknown): void {
  if (!isObject(s)) throw new FormatError('bad-structure', '$.stroke', 'expected { width: [w0, w1], cap, join }');
  const w = s.width;
  if (!Array.isArray(w) || w.length !== 2) throw new FormatError('bad-structure', '$.stroke.width', 'expected [width at t = 0, width at t = 1]');
  w.forEach((x: unknown, i: number) => {
    // Bounded like every number of a document (checkDrawable): a width of 1e308 made the
    // exports write Infinity.
    if (typeof x !== 'number' || !(x >= 0 && x <= MAX_NUMBER)) throw new FormatError('bad-value', `$.stroke.width[${i}]`, `expected a number from 0 to 1e15, got ${show(x)}`);
  });
  if (s.cap !== 'butt' && s.cap !== 'round' && s.cap !== 'square') throw new FormatError('bad-value', '$.stroke.cap', `expected "butt", "round" or "square", got ${show(s.cap)}`);
  if (s.join !== 'miter' && s.join !== 'round' && s.join !== 'bevel') throw new FormatError('bad-value', '$.stroke.join', `expected "miter", "round" or "bevel", got ${show(s.join)}`);
}

function work(w: unknown, path: string): asserts w is WorkV1 {
  if (!isObject(w)) throw new FormatError('bad-structure', path, 'expected { stretch, bend, kink, travel, total }');
  for (const k of ['stretch', 'bend', 'kink', 'travel', 'total'] as const) {
    if (typeof w[k] !== 'number' || !Number.isFinite(w[k])) throw new FormatError('bad-value', `${path}.${k}`, `expected a finite number, got ${show(w[k])}`);
  }
}

/**
 * The quality guard's record: only read back for reports (the CLI's inspect prints its strings),
 * so its types are checked and its strings kept to text that prints as itself.
 */
function quality(q: unknown): void {
  const path = '$.quality';
  if (!isObject(q)) throw new FormatError('bad-structure', path, 'expected an object');
  const verdict = (v: Record<string, unknown>, at: string) => {
    if (typeof v.clean !== 'boolean') throw new FormatError('bad-value', `${at}.clean`, `expected true or false, got ${show(v.clean)}`);
    const r = v.minAreaRatio;
    if (r !== null && !(typeof r === 'number' && Number.isFinite(r))) throw new FormatError('bad-value', `${at}.minAreaRatio`, `expected a finite number or null, got ${show(r)}`);
  };
  verdict(q, path);
  if (q.holesKeepWinding !== undefined && typeof q.holesKeepWinding !== 'boolean') throw new FormatError('bad-value', `${path}.holesKeepWinding`, `expected true or false, got ${show(q.holesKeepWinding)}`);
  if (!Array.isArray(q.tried)) throw new FormatError('bad-structure', `${path}.tried`, 'expected an array');
  q.tried.forEach((t: unknown, i: number) => {
    const at = `${path}.tried[${i}]`;
    if (!isObject(t)) throw new FormatError('bad-structure', at, 'expected { change, clean, minAreaRatio }');
    text(t.change, `${at}.change`);
    verdict(t, at);
  });
  if (q.skipped !== undefined) {
    if (!Array.isArray(q.skipped)) throw new FormatError('bad-structure', `${path}.skipped`, 'expected an array');
    q.skipped.forEach((s: unknown, i: number) => text(s, `${path}.skipped[${i}]`));
  }
  if (q.chosen !== null) text(q.chosen, `${path}.chosen`);
  if (q.fillRule !== undefined && q.fillRule !== 'nonzero' && q.fillRule !== 'evenodd') {
    throw new FormatError('bad-value', `${path}.fillRule`, `expected "nonzero" or "evenodd", got ${show(q.fillRule)}`);
  }
  if (q.ink !== undefined) {
    if (!isObject(q.ink)) throw new FormatError('bad-structure', `${path}.ink`, 'expected { sharedKept, weightDrift }');
    for (const k of ['sharedKept', 'weightDrift'] as const) {
      const v = q.ink[k];
      if (v !== null && !(typeof v === 'number' && Number.isFinite(v))) throw new FormatError('bad-value', `${path}.ink.${k}`, `expected a finite number or null, got ${show(v)}`);
    }
  }
}

/**
 * A text blend's record (TextV1): both texts, the pairing, and letter pairs whose contour
 * counts add up to the document's contours; each letter index a whole number or null, never
 * both null.
 */
function textRecord(t: unknown, contours: number): void {
  const path = '$.text';
  if (!isObject(t)) throw new FormatError('bad-structure', path, 'expected { from, to, pairing, letters }');
  text(t.from, `${path}.from`);
  text(t.to, `${path}.to`);
  if (t.pairing !== 'position' && t.pairing !== 'lcs') throw new FormatError('bad-value', `${path}.pairing`, `expected "position" or "lcs", got ${show(t.pairing)}`);
  if (t.align !== undefined && t.align !== 'center' && t.align !== 'end') throw new FormatError('bad-value', `${path}.align`, `expected "center" or "end" (absent: start), got ${show(t.align)}`);
  if (!Array.isArray(t.letters)) throw new FormatError('bad-structure', `${path}.letters`, 'expected an array');
  let sum = 0;
  const index = (v: unknown) => v === null || (typeof v === 'number' && Number.isInteger(v) && v >= 0);
  t.letters.forEach((l: unknown, i: number) => {
    const at = `${path}.letters[${i}]`;
    if (!isObject(l)) throw new FormatError('bad-structure', at, 'expected { from, to, contours }');
    for (const k of ['from', 'to'] as const) if (!index(l[k])) throw new FormatError('bad-value', `${at}.${k}`, `expected a letter index or null, got ${show(l[k])}`);
    if (l.from === null && l.to === null) throw new FormatError('bad-value', at, 'a letter pair names a letter of at least one text');
    if (!(typeof l.contours === 'number' && Number.isInteger(l.contours) && l.contours >= 0)) throw new FormatError('bad-value', `${at}.contours`, `expected a count of contours, got ${show(l.contours)}`);
    sum += l.contours;
  });
  if (sum !== contours) throw new FormatError('bad-value', `${path}.letters`, `its letter pairs hold ${sum} contours, the document ${contours}`);
}

/**
 * Free text of a document: a string of at most MAX_TEXT characters with no control characters
 * (C0, DEL, C1) and no unpaired surrogates, so that a report prints it as itself (no terminal
 * escape sequences) and any XML or HTML writer can hold it once escaped.
 */
function text(v: unknown, path: string): void {
  if (typeof v !== 'string') throw new FormatError('bad-value', path, `expected a string, got ${show(v)}`);
  if (v.length > MAX_TEXT) throw new FormatError('bad-value', path, `a string of ${v.length} characters, more than ${MAX_TEXT}`);
  const bad = /[\u0000-\u001f\u007f-\u009f]|[\ud800-\udbff](?![\udc00-\udfff])|(?<![\ud800-\udbff])[\udc00-\udfff]/.exec(v);
  if (bad) throw new FormatError('bad-value', path, `a control character or unpaired surrogate (U+${bad[0].charCodeAt(0).toString(16).toUpperCase().padStart(4, '0')}) at character ${bad.index}`);
}

/**
 * A decoder's input as a value: a string parsed as JSON, anything else as it is.
 * @throws FormatError 'not-json' at $
 */
export function parsedJson(input: unknown): unknown {
  if (typeof input !== 'string') return input;
  try {
    return JSON.parse(input);
  } catch (e) {
    throw new FormatError('not-json', '$', `not valid JSON (${(e as Error).message})`);
  }
}

function isObject(v: unknown): v is Record<string, unknown> {
  return typeof v === 'object' && v !== null && !Array.isArray(v);
}

function show(v: unknown): string {
  if (typeof v === 'string') return JSON.stringify(v.length > 40 ? `${v.slice(0, 40)}…` : v);
  if (Array.isArray(v)) return 'an array';
  if (v === null) return 'null';
  if (typeof v === 'object') return 'an object';
  return String(v);
}
