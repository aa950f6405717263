// SVG basic shapes (rect, circle, ellipse, line, polyline, polygon) as equivalent path data.
// Reference: W3C, SVG 2 (Candidate Recommendation), 2018, §10 "Basic Shapes" (the equivalent paths
// of §10.2–10.7, rx/ry "auto" and clamping of §10.2).

/** An attribute value that cannot be used; `attribute` names it. */
export class AttributeError extends Error {
  readonly attribute: string;
  constructor(attribute: string, message: string) {
    super(message);
    this.name = 'AttributeError';
    this.attribute = attribute;
  }
}

/** The result for one element: path data, or null when the element draws nothing (and why). */
export type ElementPath = { d: string } | { d: null; reason: string };

const LENGTH = /^\s*([+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?)(px)?\s*$/;

/**
 * A length attribute in user units: a number, optionally with `px`. Other units (%, em, mm…)
 * depend on the viewport or the font and are refused.
 * @throws AttributeError
 */
export function parseLength(attrs: Readonly<Record<string, string>>, name: string, fallback: number): number {
  const raw = attrs[name];
  if (raw === undefined) return fallback;
  const m = LENGTH.exec(raw);
  if (!m) {
    const unit = /[a-z%]+\s*$/i.exec(raw)?.[0]?.trim();
    throw new AttributeError(name, unit && /^[+-]?[\d.]/.test(raw.trim())
      ? `${name}="${raw}": unit "${unit}" is not supported (use user units or px)`
      : `${name}="${raw}" is not a length`);
  }
  const v = Number(m[1]);
  if (!Number.isFinite(v)) throw new AttributeError(name, `${name}="${raw}" is not finite`);
  return v;
}

/** rx or ry: a length, or "auto" / absent (undefined). */
function radius(attrs: Readonly<Record<string, string>>, name: string): number | undefined {
  const raw = attrs[name];
  if (raw === undefined || raw.trim() === 'auto') return undefined;
  const v = parseLength(attrs, name, 0);
  if (v < 0) throw new AttributeError(name, `${name}="${raw}" is negative`);
  return v;
}

function nonNegative(attrs: Readonly<Record<string, string>>, name: string): number {
  const v = parseLength(attrs, name, 0);
  if (v < 0) throw new AttributeError(name, `${name}="${attrs[name]}" is negative`);
  return v;
}

const f = (x: number) => String(x);

/**
 * The path data equivalent to a basic shape element (SVG 2 §10):
 *
 *   rect      M x+rx,y H x+w−rx A rx,ry 0 0 1 x+w,y+ry V y+h−ry A … Z (no arcs when rx or ry is 0);
 *             rx/ry: a missing one equals the other, both clamped to half the width/height
 *   circle    four quarter arcs from (cx+r, cy), clockwise on screen
 *   ellipse   the same with rx, ry (a missing one equals the other)
 *   line      M x1,y1 L x2,y2 (open)
 *   polyline  M p0 L p1 … (open); polygon the same with Z
 *
 * A zero width, height or radius draws nothing (SVG: "disables rendering"); negative ones are
 * errors.
 *
 * @param tag local element name
 * @param attrs the element's attributes
 * @returns path data, or null with the reason the element draws nothing
 * @throws AttributeError for a bad attribute value
 */
export function shapeElementPath(tag: string, attrs: Readonly<Record<string, string>>): ElementPath {
  switch (tag) {
    case 'path': {
      const d = attrs.d ?? '';
      return d.trim() === '' ? { d: null, reason: 'no path data (d is empty or missing)' } : { d };
    }
    case 'rect': return rectPath(attrs);
    case 'circle': {
      const r = nonNegative(attrs, 'r');
      return ellipsePath(parseLength(attrs, 'cx', 0), parseLength(attrs, 'cy', 0), r, r);
    }
    case 'ellipse': {
      let rx = radius(attrs, 'rx');
      let ry = radius(attrs, 'ry');
      rx ??= ry ?? 0;
      ry ??= rx;
      return ellipsePath(parseLength(attrs, 'cx', 0), parseLength(attrs, 'cy', 0), rx, ry);
    }
    case 'line': {
      const [x1, y1, x2, y2] = ['x1', 'y1', 'x2', 'y2'].map((k) => parseLength(attrs, k, 0));
      return { d: `M${f(x1)} ${f(y1)}L${f(x2)} ${f(y2)}` };
    }
    case 'polyline': case 'polygon': {
      const pts = parsePoints(attrs.points ?? '');
      if (pts.length < 4) return { d: null, reason: 'fewer than two points' };
      let d = `M${f(pts[0])} ${f(pts[1])}`;
      for (let k = 2; k < pts.length; k += 2) d += `L${f(pts[k])} ${f(pts[k + 1])}`;
      return { d: tag === 'polygon' ? `${d}Z` : d };
    }
    default: throw new Error(`not a shape element: ${tag}`);
  }
}

function rectPath(attrs: Readonly<Record<string, string>>): ElementPath {
  const x = parseLength(attrs, 'x', 0);
  const y = parseLength(attrs, 'y', 0);
  const w = nonNegative(attrs, 'width');
  const h = nonNegative(attrs, 'height');
  if (w === 0 || h === 0) return { d: null, reason: 'zero width or height' };
  let rx = radius(attrs, 'rx');
  let ry = radius(attrs, 'ry');
  rx ??= ry ?? 0;
  ry ??= rx;
  rx = Math.min(rx, w / 2);
  ry = Math.min(ry, h / 2);
  if (rx === 0 || ry === 0) return { d: `M${f(x)} ${f(y)}H${f(x + w)}V${f(y + h)}H${f(x)}Z` };
  const arc = (ex: number, ey: number) => `A${f(rx!)} ${f(ry!)} 0 0 1 ${f(ex)} ${f(ey)}`;
  return {
    d: `M${f(x + rx)} ${f(y)}H${f(x + w - rx)}${arc(x + w, y + ry)}V${f(y + h - ry)}${arc(x + w - rx, y + h)}`
      + `H${f(x + rx)}${arc(x, y + h - ry)}V${f(y + ry)}${arc(x + rx, y)}Z`,
  };
}

function ellipsePath(cx: number, cy: number, rx: number, ry: number): ElementPath {
  if (!(rx > 0) || !(ry > 0)) return { d: null, reason: 'zero radius' };
  const arc = (ex: number, ey: number) => `A${f(rx)} ${f(ry)} 0 0 1 ${f(ex)} ${f(ey)}`;
  return { d: `M${f(cx + rx)} ${f(cy)}${arc(cx, cy + ry)}${arc(cx - rx, cy)}${arc(cx, cy - ry)}${arc(cx + rx, cy)}Z` };
}

const POINT_NUMBER = /[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?/y;

/**
 * The `points` attribute of polyline/polygon: numbers separated by commas and/or whitespace.
 * An odd count drops the last number (SVG 2 §10.6).
 * @throws AttributeError for anything that is not a number
 */
function parsePoints(text: string): number[] {
  const out: number[] = [];
  let i = 0;
  const skip = (comma: boolean) => {
    while (i < text.length && /\s/.test(text[i])) i++;
    if (comma && text[i] === ',') {
      i++;
      while (i < text.length && /\s/.test(text[i])) i++;
    }
  };
  skip(false);
  while (i < text.length) {
    POINT_NUMBER.lastIndex = i;
    const m = POINT_NUMBER.exec(text);
    if (!m) throw new AttributeError('points', `points: expected a number at offset ${i}, got "${text.slice(i, i + 12)}"`);
    const v = Number(m[0]);
    if (!Number.isFinite(v)) throw new AttributeError('points', `points: ${m[0]} at offset ${i} is not finite`);
    out.push(v);
    i += m[0].length;
    skip(true);
  }
  if (out.length % 2 === 1) out.pop();
  return out;
}
