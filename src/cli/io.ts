// File and stream helpers of the CLI: stdin once, atomic output files, stdout.
// Reference: POSIX rename(2) (atomic replacement within one file system).

import { mkdirSync, renameSync, unlinkSync, writeFileSync } from 'node:fs';
import { basename, dirname, join } from 'node:path';
import { randomBytes } from 'node:crypto';
import { fileErrorReason, InputError } from './cli-error.js';

let stdinText: Promise<string> | undefined;

/** The whole of standard input as UTF-8 text; read once, the same promise after that. */
export function readStdin(): Promise<string> {
  stdinText ??= new Promise<string>((resolve, reject) => {
    const chunks: Buffer[] = [];
    process.stdin.on('data', (c: Buffer) => chunks.push(c));
    process.stdin.on('end', () => resolve(Buffer.concat(chunks).toString('utf8')));
    process.stdin.on('error', reject);
  });
  return stdinText;
}

/**
 * Writes a file atomically: the data goes to a temporary file beside it, which is then renamed
 * over the target, so a reader sees the old file or the new one, never a part. Creates missing
 * parent folders.
 * @throws InputError `file-unwritable`, naming the file and the reason
 */
export function writeFileAtomic(file: string, data: string | Uint8Array, shown = file): void {
  const dir = dirname(file);
  const tmp = join(dir, `.${basename(file)}.${process.pid}.${randomBytes(4).toString('hex')}.tmp`);
  try {
    mkdirSync(dir, { recursive: true });
    writeFileSync(tmp, data);
    renameSync(tmp, file);
  } catch (e) {
    try { unlinkSync(tmp); } catch { /* never created */ }
    throw new InputError('file-unwritable', `${shown}: cannot write: ${fileErrorReason(e)}`, { cause: e });
  }
}

/** Writes to stdout and resolves once the data is handed to the OS. */
export function writeStdout(data: string | Uint8Array): Promise<void> {
  return new Promise((resolve, reject) => {
    process.stdout.write(data, (err) => (err ? reject(err) : resolve()));
  });
}

/** Writes `data` to `out` (a file, atomically) or to stdout when `out` is "-" or undefined. */
export async function writeOutput(out: string | undefined, data: string | Uint8Array): Promise<void> {
  if (out === undefined || out === '-') await writeStdout(data);
  else writeFileAtomic(out, data);
}
