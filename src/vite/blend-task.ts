// The part of a morph that runs in the worker thread: both inputs loaded by the command line's
// loader and blended as `shapeblend blend` blends them. It reads the inputs itself (the loaders
// take file names), after the plugin has checked them against its fence and their size.
// Reference: src/cli/input/load-input.ts, src/cli/blend-inputs.ts.

import type { BlendOptions } from '../blend/blend-options.js';
import { blendInputs, type TextChoices } from '../cli/blend-inputs.js';
import { CliError } from '../cli/cli-error.js';
import { loadInput, parseInputSpec, type LoadedInput } from '../cli/input/load-input.js';
import { intrinsicNotice } from '../cli/intrinsic-notice.js';
import type { BlendDocumentV1 } from '../format/types.js';
import { ShapeblendImportError } from './import-error.js';

/** One input of a morph. */
export interface MorphInput {
  /** Absolute path of the file (links resolved: the file the fence let through). */
  readonly file: string;
  /** '#id', ':glyph', ':"text"' or ''. */
  readonly pick: string;
  /** The file as messages name it (relative to the project's root). */
  readonly shown: string;
}

/** Who a morph's errors name. */
export interface ErrorSite {
  readonly where: string;
  readonly importer: string | null;
}

/** A CLI error while reading `input` as this import's error, naming the file. */
export function inputError(site: ErrorSite, e: unknown, input: MorphInput | null): unknown {
  if (!(e instanceof CliError)) return e;
  // A usage error of the loaders is a font named without a glyph (a text's own errors are checked
  // before, see index.ts), or an option two texts cannot take (--paint stroke).
  const code = e.code === 'usage' ? (/--(paint|anchor|pairing|align)\b/.test(e.message) ? 'bad-option' : 'font-no-glyph') : e.code;
  // The loaders speak the command line's language; the import's query says it this way.
  const msg = e.message.replace(/--paint (fill|stroke)/g, 'paint=$1').replace(/--paint/g, 'paint=').replace(/--anchor\b/g, 'anchor=');
  return new ShapeblendImportError(code, `${site.where}: ${msg}`, { importer: site.importer, file: input?.file ?? null, option: null }, { cause: e });
}

function noStdin(): Promise<string> {
  return Promise.reject(new Error('a morph import has no standard input'));
}

async function load(site: ErrorSite, input: MorphInput): Promise<LoadedInput> {
  try {
    const spec = parseInputSpec(input.file + input.pick);
    return await loadInput(spec, input.shown + input.pick, noStdin);
  } catch (e) {
    throw inputError(site, e, input);
  }
}

/** What the worker thread is given: everything structured-cloneable. */
export interface BlendTask {
  readonly from: MorphInput;
  readonly to: MorphInput;
  readonly options: BlendOptions;
  readonly rawCoordinates: boolean;
  /** Two texts' pairing and alignment. */
  readonly text: TextChoices;
  readonly where: string;
  readonly importer: string | null;
}

/** What a blend task gives back. */
export interface BlendTaskResult {
  readonly json: string;
  readonly warnings: readonly string[];
}

/**
 * Loads both inputs and blends them (in the worker thread; in this one when no worker can be
 * started, see blend-pool.ts).
 * @throws ShapeblendImportError for the inputs' and the blend's errors
 */
export async function blendTask(task: BlendTask): Promise<BlendTaskResult> {
  const from = await load(task, task.from);
  const to = await load(task, task.to);
  let json: string;
  let doc: BlendDocumentV1;
  try {
    doc = blendInputs(from, to, task.options, task.rawCoordinates, task.text);
    json = JSON.stringify(doc);
  } catch (e) {
    throw inputError(task, e, null);
  }
  return { json, warnings: [...from.warnings, ...to.warnings, ...noticeOf(doc)] };
}

/** The intrinsic-path warning of a document, if it needs one (also for a document from the cache). */
export function noticeOf(doc: BlendDocumentV1): string[] {
  const n = intrinsicNotice(doc);
  return n ? [n] : [];
}
