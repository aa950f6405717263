// The checks of a manifest's entries that look at the file system, all made before the first
// entry runs: every output is a regular file (or nothing yet) inside the manifest's folder, and
// no output is an input of any entry, the manifest itself, or another entry's output.
// Reference: src/cli/output-target.ts (what a path names after its symbolic links);
// `shapeblend batch --help` (src/cli/usage.ts).

import { realpathSync, statSync } from 'node:fs';
import { isAbsolute, relative, sep } from 'node:path';
import { CliError, InputError } from '../cli-error.js';
import { parseInputSpec } from '../input/load-input.js';
import { fileKey, outputTarget, targetKey } from '../output-target.js';
import type { BadEntry, BatchJob } from './manifest.js';

/** Whether `p` is strictly inside the folder `dir` (both real, absolute paths). */
function inside(dir: string, p: string): boolean {
  const rel = relative(dir, p);
  return rel !== '' && !isAbsolute(rel) && rel !== '..' && !rel.startsWith(`..${sep}`);
}

function typeOf(file: string): string | null {
  try {
    const st = statSync(file);
    if (st.isFile()) return null;
    return st.isFIFO() ? 'a FIFO' : st.isCharacterDevice() ? 'a character device' : st.isSocket() ? 'a socket' : st.isDirectory() ? 'a folder' : 'not a regular file';
  } catch {
    return null; // missing: the entry reports it when it runs
  }
}

/**
 * Splits the jobs into those that may run and the entries refused, each refusal naming the
 * manifest, the entry's JSON path and the reason.
 *
 * - `out` / `meta` absolute, or resolving (after `..` and symbolic links, a link as output
 *   included) outside the manifest's folder: `output-outside`, unless `allowOutside`;
 * - an output that is not a regular file (a FIFO, a device, a socket): `output-not-regular`
 *   (a worker blocked on one could not be stopped);
 * - an input that exists and is not a regular file: `input-not-regular`, for the same reason;
 * - an output that is an input of any entry, or the manifest: `output-is-input`;
 * - an output that is another output (of this entry or an earlier one): `manifest-entry`.
 *
 * @param manifest the manifest's path, `shown` its name in messages
 */
export function checkJobs(jobs: readonly BatchJob[], manifest: string, shown: string, allowOutside: boolean): { jobs: BatchJob[]; bad: BadEntry[] } {
  const refuse = (code: string, job: BatchJob, field: string, msg: string): BadEntry => ({ index: job.index, out: job.out, error: new InputError(code, `${shown}: $[${job.index}].${field}: ${msg}`) });

  // Every input of every entry, by file key.
  const inputs = new Map<string, string>();
  const manifestKey = fileKey(manifest);
  const inputBad = new Map<number, BadEntry>();
  for (const job of jobs) {
    for (const field of ['from', 'to'] as const) {
      let file: string;
      try {
        const spec = parseInputSpec(job[field], job.baseDir);
        if (spec.kind !== 'svg' && spec.kind !== 'glyph' && spec.kind !== 'text') continue;
        file = spec.file;
      } catch (e) {
        if (e instanceof CliError) continue; // reported when the entry runs
        throw e;
      }
      const type = typeOf(file);
      if (type !== null && !inputBad.has(job.index)) {
        inputBad.set(job.index, refuse('input-not-regular', job, field, `"${job[field]}" is ${type}: batch reads regular files only`));
      }
      const key = fileKey(file);
      if (key !== undefined && !inputs.has(key)) inputs.set(key, `$[${job.index}].${field} ("${job[field]}")`);
    }
  }

  const ok: BatchJob[] = [];
  const bad: BadEntry[] = [];
  const outputs = new Map<string, number>();
  for (const job of jobs) {
    const problem = inputBad.get(job.index) ?? checkOutputs(job);
    if (problem) bad.push(problem);
    else ok.push(job);
  }
  return { jobs: ok, bad };

  function checkOutputs(job: BatchJob): BadEntry | undefined {
    const base = realpathSync.native(job.baseDir);
    const keys: string[] = [];
    const fields = [['out', job.out, job.outPath], ...(job.meta !== null && job.metaPath !== null ? [['meta', job.meta, job.metaPath]] : [])] as const;
    for (const [field, raw, path] of fields) {
      if (!allowOutside && isAbsolute(raw)) {
        return refuse('output-outside', job, field, `"${raw}" is an absolute path: outputs are relative to the manifest's folder and stay inside it (--allow-outside allows others)`);
      }
      let target;
      try {
        target = outputTarget(path, raw);
      } catch (e) {
        if (e instanceof CliError) return { index: job.index, out: job.out, error: new InputError(e.code, `${shown}: $[${job.index}].${field}: ${e.message}`, { cause: e }) };
        throw e;
      }
      if (target.kind === 'stream') return refuse('output-not-regular', job, field, `"${raw}" is a ${target.what}: batch writes regular files only`);
      if (!allowOutside && !inside(base, target.path)) {
        return refuse('output-outside', job, field, `"${raw}" resolves to ${target.path}, outside the manifest's folder ${base} (--allow-outside allows it)`);
      }
      const key = targetKey(target)!;
      if (key === manifestKey) return refuse('output-is-input', job, field, `"${raw}" is the manifest itself: an output never overwrites an input`);
      const input = inputs.get(key);
      if (input !== undefined) return refuse('output-is-input', job, field, `"${raw}" is the same file as the input ${input}: an output never overwrites an input`);
      const first = outputs.get(key);
      if (first !== undefined) return refuse('manifest-entry', job, field, `the same file as an output of entry $[${first}]`);
      if (keys.includes(key)) return refuse('manifest-entry', job, field, 'the same file as the entry\'s "out"');
      keys.push(key);
    }
    for (const k of keys) outputs.set(k, job.index);
    return undefined;
  }
}
