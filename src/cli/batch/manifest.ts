// The batch manifest: a JSON array of {from, to, out, options?, meta?}, checked entry by entry.
// Reference: `shapeblend batch --help` (src/cli/usage.ts).

import { resolve, dirname } from 'node:path';
import type { BlendOptions } from '../../blend/blend-options.js';
import { blendOptionsFromJson } from '../blend-flags.js';
import type { TextChoices } from '../blend-inputs.js';
import { isTextChoice, textChoice } from '../text-flags.js';
import { CliError, InputError } from '../cli-error.js';
import { namesFolder } from '../output-target.js';

/** One blend to run, with paths resolved against the manifest's folder. */
export interface BatchJob {
  /** 0-based position in the manifest. */
  readonly index: number;
  /** from / to as written in the manifest (for messages), and the folder they are relative to. */
  readonly from: string;
  readonly to: string;
  readonly baseDir: string;
  /** out / meta as written, and resolved. */
  readonly out: string;
  readonly outPath: string;
  readonly meta: string | null;
  readonly metaPath: string | null;
  readonly options: BlendOptions;
  /** Two texts' pairing and alignment ("pairing", "align" in `options`). */
  readonly text: TextChoices;
  /** Blend the files' coordinates as they are, without mapping the second viewBox onto the first's. */
  readonly rawCoordinates: boolean;
}

/** An entry that cannot run, with the reason. */
export interface BadEntry {
  readonly index: number;
  readonly out: string | null;
  readonly error: CliError;
}

const KEYS = new Set(['from', 'to', 'out', 'options', 'meta', 'rawCoordinates']);

/**
 * Parses a manifest. The whole manifest fails only when it is not JSON or not an array; a bad
 * entry becomes a BadEntry so that the others still run. What the entries name on disk (outputs
 * inside the folder, no output an input or another output) is checkJobs' (check-jobs.ts).
 *
 * @param text the manifest's content
 * @param file its path (the base for relative paths) and `shown` its name in messages
 * @throws InputError `manifest-json` or `manifest-structure`
 */
export function parseManifest(text: string, file: string, shown: string): { jobs: BatchJob[]; bad: BadEntry[] } {
  let value: unknown;
  try {
    value = JSON.parse(text.charCodeAt(0) === 0xfeff ? text.slice(1) : text);
  } catch (e) {
    throw new InputError('manifest-json', `${shown}: not valid JSON: ${(e as Error).message}`, { cause: e });
  }
  if (!Array.isArray(value)) {
    throw new InputError('manifest-structure', `${shown}: $: expected a JSON array of { "from", "to", "out" } entries`);
  }
  const baseDir = dirname(resolve(file));
  const jobs: BatchJob[] = [];
  const bad: BadEntry[] = [];
  value.forEach((entry: unknown, index) => {
    const at = `$[${index}]`;
    const fail = (path: string, msg: string, out: string | null = null) => {
      bad.push({ index, out, error: new InputError('manifest-entry', `${shown}: ${path}: ${msg}`) });
    };
    if (entry === null || typeof entry !== 'object' || Array.isArray(entry)) return fail(at, 'expected an object { "from", "to", "out" }');
    const e = entry as Record<string, unknown>;
    const out = typeof e.out === 'string' ? e.out : null;
    for (const k of Object.keys(e)) if (!KEYS.has(k)) return fail(`${at}.${k}`, `unknown field (known: ${[...KEYS].join(', ')})`, out);
    for (const k of ['from', 'to', 'out'] as const) {
      if (typeof e[k] !== 'string' || e[k] === '') return fail(`${at}.${k}`, e[k] === undefined ? 'missing' : 'expected a non-empty string (a file path)', out);
    }
    if (e.from === '-' || e.to === '-') return fail(`${at}.${e.from === '-' ? 'from' : 'to'}`, 'stdin ("-") cannot be used in a manifest', out);
    if (e.meta !== undefined && (typeof e.meta !== 'string' || e.meta === '')) return fail(`${at}.meta`, 'expected a file path', out);
    // A trailing slash means a folder: resolve() would drop it and write a file of that name.
    for (const k of ['out', 'meta'] as const) {
      if (typeof e[k] === 'string' && namesFolder(e[k])) return fail(`${at}.${k}`, `"${e[k]}" names a folder (it ends with "/"); "${k}" is the file to write, e.g. "${e[k].replace(/\/*$/, '')}/${k === 'out' ? 'blend' : 'blend.meta'}.json"`, out);
    }
    if (e.rawCoordinates !== undefined && typeof e.rawCoordinates !== 'boolean') return fail(`${at}.rawCoordinates`, 'expected true or false', out);
    const outPath = resolve(baseDir, e.out as string);
    const metaPath = typeof e.meta === 'string' ? resolve(baseDir, e.meta) : null;
    let options: BlendOptions;
    const text: Record<string, string> = {};
    try {
      // blendText's own two options are taken out first: the rest are blend()'s.
      let blendPart = e.options;
      if (blendPart !== null && typeof blendPart === 'object' && !Array.isArray(blendPart)) {
        const rest: Record<string, unknown> = {};
        for (const [k, v] of Object.entries(blendPart)) {
          if (isTextChoice(k)) text[k] = textChoice(k, v, (msg) => new InputError('manifest-option', `${shown}: ${at}.options.${k}: ${msg}`));
          else rest[k] = v;
        }
        blendPart = rest;
      }
      options = blendOptionsFromJson(blendPart, `${at}.options`, shown);
    } catch (err) {
      if (err instanceof CliError) {
        bad.push({ index, out, error: err });
        return;
      }
      throw err;
    }
    jobs.push({
      index, from: e.from as string, to: e.to as string, baseDir, out: e.out as string, outPath,
      meta: typeof e.meta === 'string' ? e.meta : null, metaPath, options, text, rawCoordinates: e.rawCoordinates === true,
    });
  });
  return { jobs, bad };
}
