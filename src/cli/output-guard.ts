// The rule that no output overwrites an input (or another output of the same command): checked
// before any work is done.
// Reference: src/cli/output-target.ts (file keys: device and inode, or the real path).

import { realpathSync } from 'node:fs';
import { resolve } from 'node:path';
import { CliError } from './cli-error.js';
import { fileKey, outputTarget, targetKey } from './output-target.js';

/** A file of a command line, with how messages name it (e.g. `-o a.json`, `FROM square.svg`). */
export interface NamedFile {
  readonly name: string;
  readonly file: string;
}

function real(file: string): string {
  try {
    return realpathSync.native(file);
  } catch {
    return resolve(file);
  }
}

/** Why two names are one file, when the names alone do not show it. */
function why(output: string, outputPath: string | undefined, input: string): string {
  if (resolve(output) === resolve(input)) return '';
  const a = outputPath ?? real(output);
  const b = real(input);
  return a === b ? ` (both are ${b})` : ` (${a} and ${b} are hard links to one file)`;
}

/**
 * Refuses to write an output that is one of the inputs, or the same file as an earlier output,
 * whatever the names (symbolic links, `..`, hard links: the same device and inode). Also checks
 * that each output can be written at all (see outputTarget), so that nothing is computed for an
 * output that cannot be.
 *
 * @throws CliError exit 1, `output-is-input`, naming both files; InputError `file-unwritable`
 */
export function refuseOverwritingInputs(outputs: readonly NamedFile[], inputs: readonly NamedFile[]): void {
  const seen: Array<{ key: string; f: NamedFile; role: string }> = [];
  for (const f of inputs) {
    const key = fileKey(f.file);
    if (key !== undefined) seen.push({ key, f, role: 'the input' });
  }
  for (const o of outputs) {
    const target = outputTarget(o.file);
    const key = targetKey(target);
    if (key === undefined) continue;
    const hit = seen.find((s) => s.key === key);
    if (hit) {
      const where = why(o.file, target.kind === 'stream' ? undefined : target.path, hit.f.file);
      throw new CliError(1, 'output-is-input', `${o.name} is the same file as ${hit.role} ${hit.f.name}${where}: an output never overwrites ${hit.role === 'the input' ? 'an input' : 'another output'}; choose another output file`);
    }
    seen.push({ key, f: o, role: 'the output' });
  }
}
