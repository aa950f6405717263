// One batch entry: skip it when its output is up to date, else load, blend and write (atomically).
// Reference: `shapeblend batch --help` (src/cli/usage.ts).

import { statSync } from 'node:fs';
import { resolveBlendOptions } from '../../blend/blend-options.js';
import { optionsAfterChange } from '../../blend/quality-guard.js';
import { decodeDocument } from '../../format/decode.js';
import { GENERATOR } from '../../format/generator.js';
import type { BlendDocumentV1, BlendOptionsV1 } from '../../format/types.js';
import { blendInputs, blendMeta } from '../blend-inputs.js';
import { CliError, InputError } from '../cli-error.js';
import { loadInput, parseInputSpec, type InputSpec } from '../input/load-input.js';
import { writeOutputFile } from '../io.js';
import type { BatchJob } from './manifest.js';
import { intrinsicNotice } from '../intrinsic-notice.js';
import { readInputFile } from '../input/read-input-file.js';

/** What became of one entry (structured-cloneable: it crosses the worker boundary). */
export type PairResult =
  | { readonly index: number; readonly status: 'written' | 'skipped'; readonly ms: number; readonly warnings: readonly string[] }
  | {
    readonly index: number; readonly status: 'failed'; readonly ms: number; readonly warnings: readonly string[];
    readonly exitCode: 2 | 3; readonly code: string; readonly message: string; readonly stack?: string;
  };

/**
 * Runs one entry. Never throws: a failure is a result naming the file and the reason.
 * @param force rebuild even when the output is up to date
 * @param debug keep the stack of failures
 */
export async function runPair(job: BatchJob, force: boolean, debug: boolean): Promise<PairResult> {
  const start = Date.now();
  const warnings: string[] = [];
  try {
    const specs = [parseInputSpec(job.from, job.baseDir), parseInputSpec(job.to, job.baseDir)];
    const textKey = Object.keys(job.text)[0];
    if (textKey !== undefined && !specs.every((s) => s.kind === 'text')) {
      throw new InputError('manifest-option', `$[${job.index}].options.${textKey}: is for two texts blended letter by letter ("FONT.ttf:\"TEXT\"" as both "from" and "to")`);
    }
    if (!force && isUpToDate(job, specs)) return { index: job.index, status: 'skipped', ms: Date.now() - start, warnings };
    const noStdin = () => Promise.reject(new Error('no stdin in batch'));
    const from = await loadInput(specs[0], job.from, noStdin);
    const to = await loadInput(specs[1], job.to, noStdin);
    warnings.push(...from.warnings, ...to.warnings);
    const doc = blendInputs(from, to, job.options, job.rawCoordinates, job.text);
    await writeOutputFile(job.outPath, `${JSON.stringify(doc)}\n`, job.out);
    const notice = intrinsicNotice(doc);
    if (notice) warnings.push(notice);
    if (job.metaPath) await writeOutputFile(job.metaPath, `${JSON.stringify(blendMeta(from, to, doc, job.out), null, 2)}\n`, job.meta ?? job.metaPath);
    return { index: job.index, status: 'written', ms: Date.now() - start, warnings };
  } catch (e) {
    const ms = Date.now() - start;
    if (e instanceof CliError) {
      return { index: job.index, status: 'failed', ms, warnings, exitCode: e.exitCode === 3 ? 3 : 2, code: e.code, message: e.message, stack: debug ? e.stack : undefined };
    }
    const err = e instanceof Error ? e : new Error(String(e));
    return { index: job.index, status: 'failed', ms, warnings, exitCode: 3, code: 'internal', message: `internal error: ${err.message}`, stack: debug ? err.stack : undefined };
  }
}

/**
 * Up to date: the output (and the meta file, if asked for) is newer than every input file, and
 * the document was written by this version with the same options (so editing an entry's
 * options or upgrading shapeblend rebuilds it).
 */
function isUpToDate(job: BatchJob, specs: readonly InputSpec[]): boolean {
  const mtime = (p: string) => {
    try {
      return statSync(p).mtimeMs;
    } catch {
      return NaN;
    }
  };
  const outputs = [job.outPath, ...(job.metaPath ? [job.metaPath] : [])].map(mtime);
  const oldest = Math.min(...outputs);
  if (!Number.isFinite(oldest)) return false;
  for (const s of specs) {
    if (s.kind !== 'svg' && s.kind !== 'glyph' && s.kind !== 'text') return false;
    const t = mtime(s.file);
    if (!Number.isFinite(t) || !(oldest > t)) return false;
  }
  try {
    const doc = decodeDocument(readInputFile(job.outPath, job.out).toString('utf8'));
    return doc.generator === GENERATOR && sameOptions(doc.options, doc.quality?.chosen ?? null, job) && sameTexts(doc.text, specs, job);
  } catch {
    return false;
  }
}

/**
 * Whether a document's texts answer the entry's: the same two texts paired and aligned the same
 * way, or no texts for an entry of other inputs.
 */
function sameTexts(have: BlendDocumentV1['text'], specs: readonly InputSpec[], job: BatchJob): boolean {
  const [a, b] = specs;
  if (a.kind !== 'text' || b.kind !== 'text') return have === undefined;
  if (have === undefined || (have.align ?? 'start') !== (job.text.align ?? 'start')) return false;
  return have.from === a.text.normalize('NFC') && have.to === b.text.normalize('NFC') && have.pairing === (job.text.pairing ?? 'position');
}

/**
 * Whether a document's options answer the entry's: the requested ones, or — when the core's
 * quality guard kept an alternative (`quality.chosen`) — the requested ones with that
 * alternative applied (optionsAfterChange). An alternative the core does not know means
 * "rebuild" (never a wrong skip).
 */
function sameOptions(have: BlendOptionsV1, chosen: string | null, job: BatchJob): boolean {
  let want = resolveBlendOptions(job.options);
  if (chosen !== null) {
    const changed = optionsAfterChange(want, chosen);
    if (!changed) return false;
    want = changed;
  }
  const same = (a: unknown, b: unknown) => JSON.stringify(a) === JSON.stringify(b);
  return have.stretch === want.work.stretch && have.bend === want.work.bend && have.kink === want.work.kink
    && have.kinkExponent === want.work.kinkExponent && have.travel === want.work.travel
    && have.softKnots === want.softKnots && have.maxRun === want.maxRun && have.band === want.band && have.path === want.path
    && (want.precision === undefined || have.precision === want.precision) && have.guard === want.guard
    && (have.vanishSpan ?? 1) === want.vanishSpan && (have.lean ?? 0) === want.lean
    && same(have.anchors, want.anchors.map((a) => ({ from: [a.from[0], a.from[1]], to: [a.to[0], a.to[1]] })));
}
