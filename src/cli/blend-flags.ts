// The blend options as command-line flags and as manifest JSON: one table, its help text, parsing.
// Reference: src/blend/blend-options.ts (the options, their defaults and validation).

import { DEFAULT_LEAN, DEFAULT_VANISH_SPAN, DEFAULT_WORK_PARAMS, resolveBlendOptions, type Anchor, type BlendOptions } from '../blend/blend-options.js';
import { DEFAULT_SOFT_KNOT_FRACTION } from '../geom/tolerance.js';
import { InputError, UsageError } from './cli-error.js';

type Kind = 'number' | 'integer' | 'band' | 'path' | 'fill-rule' | 'paint' | 'anchor' | 'off-switch';

interface FlagSpec {
  /** Long flag name without dashes. */
  readonly flag: string;
  /** Key of BlendOptions. */
  readonly key: keyof BlendOptions;
  readonly kind: Kind;
  readonly value: string;
  readonly meaning: string;
  readonly default: string;
}

/** Every blend option, in the order of `--help`. */
export const BLEND_FLAGS: readonly FlagSpec[] = [
  { flag: 'stretch', key: 'stretch', kind: 'number', value: 'C', default: String(DEFAULT_WORK_PARAMS.stretch), meaning: 'stretching stiffness c_s ≥ 0 (paper §4, eq. 18); higher keeps corresponding pieces the same length' },
  { flag: 'bend', key: 'bend', kind: 'number', value: 'C', default: String(DEFAULT_WORK_PARAMS.bend), meaning: 'bending stiffness c_b ≥ 0 (eq. 19); higher keeps corresponding pieces the same curvature' },
  { flag: 'kink', key: 'kink', kind: 'number', value: 'C', default: String(DEFAULT_WORK_PARAMS.kink), meaning: 'kinking stiffness c_k ≥ 0 (eq. 20); higher avoids angles flipping through zero' },
  { flag: 'kink-exponent', key: 'kinkExponent', kind: 'number', value: 'E', default: String(DEFAULT_WORK_PARAMS.kinkExponent), meaning: 'kinking exponent e_k > 0 (eq. 20)' },
  { flag: 'travel', key: 'travel', kind: 'number', value: 'C', default: String(DEFAULT_WORK_PARAMS.travel), meaning: 'travel stiffness c_t ≥ 0: prefers correspondences that move points least (0 = the paper\'s model)' },
  { flag: 'soft-knots', key: 'softKnots', kind: 'number', value: 'F', default: String(DEFAULT_SOFT_KNOT_FRACTION), meaning: 'soft-knot spacing as a fraction of the larger bounding-box extent (paper §5); 0 = none' },
  { flag: 'max-run', key: 'maxRun', kind: 'integer', value: 'K', default: '3', meaning: 'longest run of the multi-span moves (1,k), (k,1), 1–8; 1 = the paper\'s unit moves' },
  { flag: 'band', key: 'band', kind: 'band', value: 'F', default: 'none', meaning: 'search band as a fraction of arc length (paper §7.1): faster, not exact; "none" = exact search' },
  { flag: 'path', key: 'path', kind: 'path', value: 'P', default: 'linear', meaning: 'vertex path the player uses: "linear" (the paper\'s) or "intrinsic" (SG93)' },
  { flag: 'precision', key: 'precision', kind: 'integer', value: 'N', default: 'auto', meaning: 'decimal places kept in the document, 0–15; auto = 6 minus the digits of the shapes\' extent' },
  { flag: 'anchor', key: 'anchors', kind: 'anchor', value: 'X1,Y1:X2,Y2', default: 'none', meaning: 'pin point (X1,Y1) of FROM to point (X2,Y2) of TO; repeatable; negative values need --anchor=…' },
  { flag: 'vanish-span', key: 'vanishSpan', kind: 'number', value: 'S', default: String(DEFAULT_VANISH_SPAN), meaning: 'share of the timeline, in (0, 1], in which a part with no partner vanishes (from the start) or appears (until the end); 1 = over the whole blend' },
  { flag: 'lean', key: 'lean', kind: 'number', value: 'F', default: String(DEFAULT_LEAN), meaning: 'knot removal: drop every knot that moves neither end nor the frames at t = 1/4, 1/2, 3/4 by more than F times the shapes\' extent, in [0, 0.01]; 0 keeps every knot' },
  { flag: 'no-guard', key: 'guard', kind: 'off-switch', value: '', default: 'guard on', meaning: 'turn off the quality guard, which tries a few alternatives (other pairings, vanish spans, finer soft knots, travel, kink, stretch, the intrinsic path) when frames cross or collapse between clean ends' },
  { flag: 'no-centre-lines', key: 'centreLines', kind: 'off-switch', value: '', default: 'centre lines on', meaning: 'keep every document of filled inputs a fill: the guard does not blend filled line icons (bands of one width) by their centre lines as a stroke document when their filled blend lets the line weight drift' },
  { flag: 'paint', key: 'paint', kind: 'paint', value: 'P', default: 'fill', meaning: 'how the outlines are painted: "fill" (every subpath closed, as a renderer fills it) or "stroke" (centre lines; open subpaths stay open)' },
  { flag: 'fill-rule', key: 'fillRule', kind: 'fill-rule', value: 'R', default: 'nonzero', meaning: 'fill rule of raw path data (--from-d/--to-d): "nonzero" or "evenodd"; SVG files use their own fill-rule' },
];

/** The flags for `node:util` parseArgs. */
export function blendFlagOptions(): Record<string, { type: 'string' | 'boolean'; multiple?: boolean }> {
  const out: Record<string, { type: 'string' | 'boolean'; multiple?: boolean }> = {};
  for (const f of BLEND_FLAGS) {
    out[f.flag] = f.kind === 'anchor' ? { type: 'string', multiple: true } : f.kind === 'off-switch' ? { type: 'boolean' } : { type: 'string' };
  }
  return out;
}

/** Help lines for the blend options: flag, then its meaning and default wrapped at 100 columns. */
export function blendFlagHelp(): string {
  const left = BLEND_FLAGS.map((f) => `  --${f.flag} ${f.value}`.trimEnd());
  const width = Math.max(...left.map((l) => l.length)) + 2;
  return BLEND_FLAGS.map((f, i) => {
    const lines: string[] = [];
    let line = left[i].padEnd(width);
    for (const word of `${f.meaning} [default: ${f.default}]`.split(' ')) {
      if (line.length + word.length > 100 && line.trim().length > 0 && line.length > width) {
        lines.push(line.trimEnd());
        line = ' '.repeat(width);
      }
      line += `${word} `;
    }
    lines.push(line.trimEnd());
    return lines.join('\n');
  }).join('\n');
}

const NUMBER = /^\s*[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?\s*$/;

/**
 * Parses an anchor "x1,y1:x2,y2" (spaces allowed around the numbers).
 * @returns the anchor, or null if the text does not have that form
 */
export function parseAnchor(text: string): Anchor | null {
  const halves = text.split(':');
  if (halves.length !== 2) return null;
  const pts = halves.map((h) => h.split(','));
  if (pts.some((p) => p.length !== 2 || p.some((v) => !NUMBER.test(v)))) return null;
  const [a, b] = pts.map((p) => p.map(Number));
  if (![...a, ...b].every(Number.isFinite)) return null;
  return { from: [a[0], a[1]], to: [b[0], b[1]] };
}

/** Rewrites the core's option names in a RangeError message as flag names. */
function asFlags(message: string): string {
  let m = message;
  for (const f of BLEND_FLAGS) {
    m = m.replaceAll(`option "${f.key}"`, `--${f.flag}`).replaceAll(`work coefficient "${f.key}"`, `--${f.flag}`);
  }
  return m.replace(/option "anchors\[(\d+)\]\.(from|to)"/g, (_, i, end) => `--anchor #${Number(i) + 1} (${end})`);
}

/**
 * BlendOptions from parsed flags; checked by the core's own validation.
 * @throws UsageError naming the flag and the value
 */
export function blendOptionsFromFlags(values: Readonly<Record<string, string | boolean | string[] | undefined>>): BlendOptions {
  const o: Record<string, unknown> = {};
  for (const f of BLEND_FLAGS) {
    const raw = values[f.flag];
    if (f.kind === 'off-switch') {
      if (raw === true) o[f.key] = false;
      continue;
    }
    if (raw === undefined || typeof raw === 'boolean') continue;
    if (f.kind === 'anchor') {
      const list = Array.isArray(raw) ? raw : [raw];
      o.anchors = list.map((t, i) => {
        const a = parseAnchor(t);
        if (!a) throw new UsageError(`--anchor #${i + 1} "${t}": expected X1,Y1:X2,Y2, e.g. --anchor 10,0:12,3 (negative numbers: --anchor=-5,0:5,0)`);
        return a;
      });
      continue;
    }
    const v = Array.isArray(raw) ? raw[raw.length - 1] : raw;
    o[f.key] = parseFlagValue(f, v, (msg) => new UsageError(`--${f.flag} "${v}": ${msg}`));
  }
  try {
    resolveBlendOptions(o as BlendOptions);
  } catch (e) {
    if (e instanceof RangeError || e instanceof TypeError) throw new UsageError(asFlags(e.message));
    throw e;
  }
  return o as BlendOptions;
}

function parseFlagValue(f: FlagSpec, v: string, fail: (msg: string) => Error): unknown {
  switch (f.kind) {
    case 'number': case 'integer': {
      if (!NUMBER.test(v)) throw fail('not a number');
      const n = Number(v);
      if (f.kind === 'integer' && !Number.isInteger(n)) throw fail('not an integer');
      return n;
    }
    case 'band':
      if (v === 'none') return null;
      if (!NUMBER.test(v)) throw fail('not a number or "none"');
      return Number(v);
    case 'path':
      if (v !== 'linear' && v !== 'intrinsic') throw fail('expected "linear" or "intrinsic"');
      return v;
    case 'fill-rule':
      if (v !== 'nonzero' && v !== 'evenodd') throw fail('expected "nonzero" or "evenodd"');
      return v;
    case 'paint':
      if (v !== 'fill' && v !== 'stroke') throw fail('expected "fill" or "stroke"');
      return v;
    default:
      throw new Error(`unhandled flag kind ${f.kind}`);
  }
}

const KEYS = new Set<string>(BLEND_FLAGS.map((f) => f.key));

/**
 * BlendOptions from a manifest entry's `options` object (the `blend()` option names; anchors as
 * [{from: [x, y], to: [x, y]}] or "x1,y1:x2,y2" strings).
 * @param path JSON path of the object, for messages (e.g. `$[3].options`)
 * @throws InputError `manifest-option` naming the JSON path
 */
export function blendOptionsFromJson(value: unknown, path: string, where: string): BlendOptions {
  if (value === undefined) return {};
  const fail = (p: string, msg: string) => new InputError('manifest-option', `${where}: ${p}: ${msg}`);
  if (value === null || typeof value !== 'object' || Array.isArray(value)) throw fail(path, 'expected an object of blend options');
  const o: Record<string, unknown> = {};
  for (const [k, v] of Object.entries(value as Record<string, unknown>)) {
    if (!KEYS.has(k)) throw fail(`${path}.${k}`, `unknown option (known: ${[...KEYS].join(', ')})`);
    if (k === 'anchors') {
      if (!Array.isArray(v)) throw fail(`${path}.anchors`, 'expected an array');
      o.anchors = v.map((a, i) => {
        if (typeof a === 'string') {
          const p = parseAnchor(a);
          if (!p) throw fail(`${path}.anchors[${i}]`, `"${a}" is not "x1,y1:x2,y2"`);
          return p;
        }
        return a;
      });
    } else {
      o[k] = v;
    }
  }
  try {
    resolveBlendOptions(o as BlendOptions);
  } catch (e) {
    if (e instanceof RangeError || e instanceof TypeError) {
      const msg = e.message.replace(/(?:option|work coefficient) "([^"]+)"/, (_, k) => `${path}.${k}`);
      throw new InputError('manifest-option', `${where}: ${msg}`);
    }
    throw e;
  }
  return o as BlendOptions;
}
