// One morph import, done: the options of the query and of the plugin's configuration merged and
// checked, both inputs read by the command line's loader (SVG files, elements by id, font glyphs),
// blended as `shapeblend blend` blends them, and the document's text, from the cache when the
// same bytes and options were blended before.
// Loaded by the plugin on the first morph import only: this is where the core comes in.
// Reference: src/cli/input/load-input.ts, src/cli/blend-inputs.ts, src/cli/blend-flags.ts.

import { readFileSync } from 'node:fs';
import { resolveBlendOptions, type BlendOptions } from '../blend/blend-options.js';
import { BLEND_FLAGS, parseAnchor } from '../cli/blend-flags.js';
import { blendInputs } from '../cli/blend-inputs.js';
import { CliError } from '../cli/cli-error.js';
import { loadInput, parseInputSpec, readInputFile, type LoadedInput } from '../cli/input/load-input.js';
import { cacheKey, readCached, writeCached } from './cache.js';
import { ShapeblendImportError } from './import-error.js';
import { intrinsicNotice } from '../cli/intrinsic-notice.js';
import type { BlendDocumentV1 } from '../format/types.js';

/** One input of a morph. */
export interface MorphInput {
  /** Absolute path of the file. */
  readonly file: string;
  /** '#id', ':glyph' or ''. */
  readonly pick: string;
  /** The file as messages name it (relative to the project's root). */
  readonly shown: string;
}

/** What the plugin asks for. */
export interface MorphJob {
  readonly from: MorphInput;
  readonly to: MorphInput;
  /** The import's query options, as written. */
  readonly query: ReadonlyArray<readonly [string, string]>;
  /** The plugin configuration's `options`. */
  readonly config: BlendOptions | undefined;
  /** The plugin configuration's `rawCoordinates`. */
  readonly rawCoordinates: boolean;
  /** Where documents are cached, or null for no cache. */
  readonly cacheDir: string | null;
  readonly version: string;
  /** The importing module, for errors. */
  readonly importer: string | null;
  /** "src/main.ts imports \"./a.svg?to=./b.svg&morph\"": how messages begin. */
  readonly where: string;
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
    const f = FLAGS.get(key);
    if (!f) {
      const known = [...BLEND_FLAGS.map((x) => x.key), 'rawCoordinates'].filter((k, i, a) => a.indexOf(k) === i);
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
  return { options, rawCoordinates: raw, written };
}

/**
 * The merged options (the query wins over the configuration), checked by the core.
 * @throws ShapeblendImportError naming the query key or `options.<name>` of the configuration
 */
function mergedOptions(job: MorphJob, q: QueryOptions): BlendOptions {
  const config = job.config ?? {};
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

/** A CLI error while reading `input` as this import's error, naming the file. */
function inputError(job: MorphJob, e: unknown, input: MorphInput | null): unknown {
  if (!(e instanceof CliError)) return e;
  const code = e.code === 'usage' ? 'font-no-glyph' : e.code;
  // The loaders speak the command line's language; the import's query says it this way.
  const msg = e.message.replace(/--paint (fill|stroke)/g, 'paint=$1').replace(/--paint/g, 'paint=');
  return new ShapeblendImportError(code, `${job.where}: ${msg}`, { importer: job.importer, file: input?.file ?? null, option: null }, { cause: e });
}

function noStdin(): Promise<string> {
  return Promise.reject(new Error('a morph import has no standard input'));
}

async function load(job: MorphJob, input: MorphInput): Promise<LoadedInput> {
  try {
    const spec = parseInputSpec(input.file + input.pick);
    return await loadInput(spec, input.shown + input.pick, noStdin);
  } catch (e) {
    throw inputError(job, e, input);
  }
}

function bytesOf(job: MorphJob, input: MorphInput): Buffer {
  try {
    return readInputFile(input.file, input.shown);
  } catch (e) {
    throw inputError(job, e, input);
  }
}

/**
 * Runs one morph import.
 * @throws ShapeblendImportError naming the importer, and the file or the option at fault
 */
export async function morph(job: MorphJob): Promise<MorphResult> {
  const q = queryOptions(job);
  const options = mergedOptions(job, q);
  const rawCoordinates = q.rawCoordinates ?? job.rawCoordinates;
  const fromBytes = bytesOf(job, job.from);
  const toBytes = bytesOf(job, job.to);
  const key = cacheKey({
    version: job.version,
    from: { bytes: fromBytes, pick: job.from.pick },
    to: { bytes: toBytes, pick: job.to.pick },
    options,
    rawCoordinates,
  });
  if (job.cacheDir !== null) {
    const hit = readCached(job.cacheDir, key);
    if (hit !== null) return { json: hit, cached: true, warnings: noticeOf(JSON.parse(hit) as BlendDocumentV1) };
  }
  const from = await load(job, job.from);
  const to = await load(job, job.to);
  let json: string;
  let doc: BlendDocumentV1;
  try {
    stats.blends++;
    doc = blendInputs(from, to, options, rawCoordinates);
    json = JSON.stringify(doc);
  } catch (e) {
    throw inputError(job, e, null);
  }
  const warnings = [...from.warnings, ...to.warnings, ...noticeOf(doc)];
  // Stored only if the files did not change while they were read (else the key would lie).
  const same = (input: MorphInput, bytes: Buffer) => {
    try {
      return readFileSync(input.file).equals(bytes);
    } catch {
      return false;
    }
  };
  if (job.cacheDir !== null && same(job.from, fromBytes) && same(job.to, toBytes)) {
    const failed = writeCached(job.cacheDir, key, json);
    if (failed) warnings.push(`the cache ${job.cacheDir} could not be written (${failed.message}); the next build blends again`);
  }
  return { json, cached: false, warnings };
}

/** The intrinsic-path warning of a document, if it needs one (also for a document from the cache). */
function noticeOf(doc: BlendDocumentV1): string[] {
  const n = intrinsicNotice(doc);
  return n ? [n] : [];
}
