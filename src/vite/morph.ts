// One morph import, done: the options of the query and of the plugin's configuration merged and
// checked, both inputs read by the command line's loader (SVG files, elements by id, font glyphs),
// blended as `shapeblend blend` blends them, and the document's text, from the cache when the
// same bytes and options were blended before.
// The inputs' bytes are read here with a size bound (for the cache key); loading and blending
// run in a worker thread with a time limit (src/vite/blend-pool.ts), so the dev server's event
// loop keeps answering while a morph is blended, and a morph that runs too long is stopped.
// Loaded by the plugin on the first morph import only: this is where the core comes in.
// Reference: src/cli/input/load-input.ts, src/cli/blend-inputs.ts, src/cli/blend-flags.ts.

import { DEFAULT_SOFT_KNOT_FRACTION } from '../geom/tolerance.js';
import { resolveBlendOptions, type BlendOptions } from '../blend/blend-options.js';
import { BLEND_FLAGS, parseAnchor } from '../cli/blend-flags.js';
import type { TextChoices } from '../cli/blend-inputs.js';
import { isTextChoice, textChoice } from '../cli/text-flags.js';
import { isTextPick } from './specifier.js';
import { parseQuotedText } from '../cli/input/text-spec.js';
import { graphemes } from '../text/graphemes.js';
import { runBlendTask } from './blend-pool.js';
import { inputError, noticeOf, type BlendTask, type ErrorSite, type MorphInput } from './blend-task.js';
import { cacheKey, DEFAULT_CACHE_LIMIT, readCached, writeCached, type CacheLimit } from './cache.js';
import { readBoundedFile } from './read-bounded.js';
import { ShapeblendImportError } from './import-error.js';
import type { BlendDocumentV1 } from '../format/types.js';

export type { MorphInput } from './blend-task.js';

/** What the plugin asks for. */
export interface MorphJob {
  readonly from: MorphInput;
  readonly to: MorphInput;
  /** The import's query options, as written. */
  readonly query: ReadonlyArray<readonly [string, string]>;
  /** The plugin configuration's `options` (blend()'s, and blendText's pairing and align). */
  readonly config: (BlendOptions & TextChoices) | undefined;
  /** The plugin configuration's `rawCoordinates`. */
  readonly rawCoordinates: boolean;
  /** Where documents are cached, or null for no cache. */
  readonly cacheDir: string | null;
  readonly version: string;
  /** The importing module, for errors. */
  readonly importer: string | null;
  /** "src/main.ts imports \"./a.svg?to=./b.svg&morph\"": how messages begin. */
  readonly where: string;
  /**
   * True for a dev server's URL that no module of the project imports (anyone who can reach
   * the server can write one): its query may not make the blend costlier than DEV_QUERY_BOUNDS.
   */
  readonly bounded?: boolean;
  /** Seconds a blend (loading both inputs and blending) may take, or null for no limit [30]. */
  readonly timeout?: number | null;
  /** How much the cache may hold (each bound missing: DEFAULT_CACHE_LIMIT's). */
  readonly cacheLimit?: Partial<CacheLimit>;
}

/** What a morph gives the plugin. */
export interface MorphResult {
  /** The blend document as JSON text. */
  readonly json: string;
  /** True when it came from the cache (nothing was blended). */
  readonly cached: boolean;
  /** Non-fatal observations of the loaders and the cache, each a sentence. */
  readonly warnings: readonly string[];
}

/** Counts blends actually run (not cache hits) in this process: for tests and diagnostics. */
export const stats = { blends: 0 };

const FLAGS = new Map(BLEND_FLAGS.flatMap((f) => [[f.key as string, f], [f.flag, f]] as const));
const NUMBER = /^\s*[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?\s*$/;
const RAW_KEYS = new Set(['rawCoordinates', 'raw-coordinates']);

/** The options of an import's query, each remembered with the key it was written as. */
interface QueryOptions {
  readonly options: Record<string, unknown>;
  readonly rawCoordinates: boolean | undefined;
  /** Two texts' pairing and alignment (pairing=lcs, align=center). */
  readonly text: TextChoices;
  /** Option name (`stretch`, `anchors`) → key as written in the query (`stretch`, `anchor`). */
  readonly written: ReadonlyMap<string, string>;
}

/**
 * The query's options: blend() option names or the CLI's flag names, values as the command
 * line takes them (numbers, `band=none`, `guard=false` or `no-guard`, `anchor=x1,y1:x2,y2`
 * repeated, `rawCoordinates`).
 */
function queryOptions(job: MorphJob): QueryOptions {
  const options: Record<string, unknown> = {};
  const written = new Map<string, string>();
  let raw: boolean | undefined;
  const text: Record<string, string> = {};
  const fail = (key: string, code: string, msg: string) => new ShapeblendImportError(code, `${job.where}: query option "${key}": ${msg}`, { importer: job.importer, file: null, option: key });
  const bool = (key: string, v: string) => {
    if (v === '' || v === 'true') return true;
    if (v === 'false') return false;
    throw fail(key, 'bad-option', `"${v}" is not true or false`);
  };
  for (const [key, v] of job.query) {
    if (RAW_KEYS.has(key)) {
      raw = bool(key, v);
      continue;
    }
    if (isTextChoice(key)) {
      if (written.has(key)) throw fail(key, 'bad-option', 'given twice');
      written.set(key, key);
      text[key] = textChoice(key, v, (msg) => fail(key, 'bad-option', `"${v}": ${msg}`));
      continue;
    }
    const f = FLAGS.get(key);
    if (!f) {
      const known = [...BLEND_FLAGS.map((x) => x.key), 'rawCoordinates', 'pairing', 'align'].filter((k, i, a) => a.indexOf(k) === i);
      throw fail(key, 'unknown-option', `not a blend option (options: ${known.join(', ')}; the CLI's flag names work too)`);
    }
    if (f.kind === 'anchor') {
      const a = parseAnchor(v);
      if (!a) throw fail(key, 'bad-option', `"${v}" is not x1,y1:x2,y2`);
      options.anchors = [...((options.anchors as unknown[] | undefined) ?? []), a];
      written.set('anchors', key);
      continue;
    }
    if (written.has(f.key)) throw fail(key, 'bad-option', 'given twice');
    written.set(f.key, key);
    switch (f.kind) {
      case 'off-switch':
        options[f.key] = key === f.flag ? !bool(key, v) : bool(key, v);
        break;
      case 'number': case 'integer':
        if (!NUMBER.test(v)) throw fail(key, 'bad-option', `"${v}" is not a number`);
        options[f.key] = Number(v);
        break;
      case 'band':
        if (v !== 'none' && !NUMBER.test(v)) throw fail(key, 'bad-option', `"${v}" is not a number or "none"`);
        options[f.key] = v === 'none' ? null : Number(v);
        break;
      default:
        options[f.key] = v; // path, paint, fill rule: the core checks the value and names the choices
    }
  }
  return { options, rawCoordinates: raw, text, written };
}

/**
 * The merged options (the query wins over the configuration), checked by the core.
 * @throws ShapeblendImportError naming the query key or `options.<name>` of the configuration
 */
function mergedOptions(job: MorphJob, q: QueryOptions): BlendOptions {
  const { pairing: _p, align: _a, ...config } = job.config ?? {};
  const merged = { ...config, ...q.options } as BlendOptions;
  try {
    resolveBlendOptions(merged);
  } catch (e) {
    if (!(e instanceof RangeError || e instanceof TypeError)) throw e;
    const path = (e as { path?: unknown }).path;
    const name = typeof path === 'string' && path.startsWith('options.') ? path.slice('options.'.length).replace(/[[.].*$/, '') : null;
    const code = (e as { code?: unknown }).code;
    const detail = typeof path === 'string' && e.message.startsWith(`${path}: `) ? e.message.slice(path.length + 2) : e.message;
    const inQuery = name !== null ? q.written.get(name) : undefined;
    const option = inQuery ?? (name !== null ? `options.${name}` : 'options');
    const where = inQuery !== undefined ? `query option "${inQuery}"` : `the plugin's ${option} (shapeblend({ options }) in the config)`;
    throw new ShapeblendImportError(typeof code === 'string' ? code : 'bad-option', `${job.where}: ${where}: ${detail}`, { importer: job.importer, file: null, option }, { cause: e });
  }
  return merged;
}

/**
 * The texts' pairing and alignment: the query's, else the configuration's; given only when both
 * inputs are texts.
 * @throws ShapeblendImportError `bad-option` naming the query key or `options.<name>`
 */
function textChoices(job: MorphJob, q: QueryOptions): TextChoices {
  const out: Record<string, string> = {};
  const texts = isTextPick(job.from.pick) && isTextPick(job.to.pick);
  for (const key of ['pairing', 'align'] as const) {
    const inQuery = q.text[key];
    const value = inQuery ?? job.config?.[key];
    if (value === undefined) continue;
    const option = inQuery !== undefined ? key : `options.${key}`;
    const where = inQuery !== undefined ? `query option "${key}"` : `the plugin's options.${key} (shapeblend({ options }) in the config)`;
    const fail = (msg: string) => new ShapeblendImportError('bad-option', `${job.where}: ${where}: ${msg}`, { importer: job.importer, file: null, option });
    out[key] = textChoice(key, value, (msg) => fail(`${JSON.stringify(value)}: ${msg}`));
    // The configuration's choice applies to the imports of two texts; a query's must be one.
    if (!texts && inQuery !== undefined) throw fail('is for two texts blended letter by letter (FONT:"TEXT" before and after the "?")');
  }
  return texts ? out : {};
}

/**
 * What a query that no module imports may cost in dev: blend() work grows with the number of
 * soft knots (1 / softKnots per contour) and the longest multi-span move (maxRun), and each
 * anchor splits the search. At these bounds an icon pair blends in about 0.3 s on one core; at
 * softKnots 0.002 and maxRun 8 it takes 1–2 s. The plugin's own options raise the bounds to
 * their values (the configuration is the project's, not the URL's). A text's letter pairs are
 * blended one by one, each as a glyph pair (about 0.1 to 0.5 s): a text may have 16 letters.
 */
export const DEV_QUERY_BOUNDS = { minSoftKnots: 0.02, maxRun: 4, anchors: 8, letters: 16 } as const;

/**
 * Refuses a dev URL's query that asks for more work than DEV_QUERY_BOUNDS (or the plugin's
 * options) allow.
 * @throws ShapeblendImportError `costly-query` naming the query key and the bound
 */
function checkQueryCost(job: MorphJob, q: QueryOptions): void {
  const config = job.config ?? {};
  const o = q.options as BlendOptions;
  const fail = (name: string, msg: string) => {
    const key = q.written.get(name) ?? name;
    return new ShapeblendImportError('costly-query', `${job.where}: query option "${key}": ${msg}, more work than a dev server's URL that no module imports may ask for; import it from the project's code, or set it in shapeblend({ options })`, { importer: job.importer, file: null, option: key });
  };
  if (typeof o.softKnots === 'number' && o.softKnots !== 0) {
    const configured = typeof config.softKnots === 'number' && config.softKnots > 0 ? config.softKnots : DEFAULT_SOFT_KNOT_FRACTION;
    const floor = Math.min(DEV_QUERY_BOUNDS.minSoftKnots, configured);
    if (o.softKnots < floor) throw fail('softKnots', `${o.softKnots} is below ${floor}`);
  }
  if (typeof o.maxRun === 'number') {
    const ceiling = Math.max(DEV_QUERY_BOUNDS.maxRun, typeof config.maxRun === 'number' ? config.maxRun : 0);
    if (o.maxRun > ceiling) throw fail('maxRun', `${o.maxRun} is above ${ceiling}`);
  }
  if (Array.isArray(o.anchors)) {
    const ceiling = Math.max(DEV_QUERY_BOUNDS.anchors, Array.isArray(config.anchors) ? config.anchors.length : 0);
    if (o.anchors.length > ceiling) throw fail('anchors', `${o.anchors.length} anchors are more than ${ceiling}`);
  }
  for (const [key, input] of [['from', job.from], ['to', job.to]] as const) {
    if (!isTextPick(input.pick)) continue;
    const n = graphemes(parseQuotedText(input.pick.slice(1))).length;
    if (n > DEV_QUERY_BOUNDS.letters) {
      throw new ShapeblendImportError('costly-query', `${job.where}: ${input.shown}${input.pick}: ${n} letters are more than ${DEV_QUERY_BOUNDS.letters}, more work than a dev server's URL that no module imports may ask for; import it from the project's code`, { importer: job.importer, file: input.file, option: key });
    }
  }
}

function bytesOf(site: ErrorSite, input: MorphInput): Buffer {
  try {
    return readBoundedFile(input.file, input.shown);
  } catch (e) {
    throw inputError(site, e, input);
  }
}

/** The time limit of a blend when the plugin's configuration gives none, in seconds. */
export const DEFAULT_TIMEOUT = 30;

/**
 * Runs one morph import.
 * @throws ShapeblendImportError naming the importer, and the file or the option at fault
 */
export async function morph(job: MorphJob): Promise<MorphResult> {
  const q = queryOptions(job);
  const options = mergedOptions(job, q);
  const text = textChoices(job, q);
  if (job.bounded) checkQueryCost(job, q);
  const rawCoordinates = q.rawCoordinates ?? job.rawCoordinates;
  const limit: CacheLimit = { entries: job.cacheLimit?.entries ?? DEFAULT_CACHE_LIMIT.entries, bytes: job.cacheLimit?.bytes ?? DEFAULT_CACHE_LIMIT.bytes };
  const fromBytes = bytesOf(job, job.from);
  const toBytes = bytesOf(job, job.to);
  const key = cacheKey({
    version: job.version,
    from: { bytes: fromBytes, pick: job.from.pick },
    to: { bytes: toBytes, pick: job.to.pick },
    options: { ...options, ...text },
    rawCoordinates,
  });
  if (job.cacheDir !== null) {
    const hit = readCached(job.cacheDir, key, limit);
    if (hit !== null) return { json: hit, cached: true, warnings: noticeOf(JSON.parse(hit) as BlendDocumentV1) };
  }
  stats.blends++;
  const task: BlendTask = { from: job.from, to: job.to, options, rawCoordinates, text, where: job.where, importer: job.importer };
  const { json, warnings: found } = await runBlendTask(task, job.timeout === undefined ? DEFAULT_TIMEOUT : job.timeout);
  const warnings = [...found];
  // Stored only if the files did not change while they were read (else the key would lie).
  const same = (input: MorphInput, bytes: Buffer) => {
    try {
      return readBoundedFile(input.file, input.shown).equals(bytes);
    } catch {
      return false;
    }
  };
  if (job.cacheDir !== null && same(job.from, fromBytes) && same(job.to, toBytes)) {
    const failed = writeCached(job.cacheDir, key, json, limit);
    if (failed) warnings.push(`the cache ${job.cacheDir} could not be written (${failed.message}); the next build blends again`);
  }
  return { json, cached: false, warnings };
}
