// File and stream helpers of the CLI: stdin once, output files, stdout.
// Reference: POSIX rename(2) (atomic replacement within one file system); src/cli/output-target.ts
// (what a path names once its symbolic links are followed).

import { chmodSync, closeSync, mkdirSync, openSync, renameSync, statSync, unlinkSync, writeFileSync, writeSync } from 'node:fs';
import { basename, dirname, join } from 'node:path';
import { randomBytes } from 'node:crypto';
import { fileErrorReason, InputError } from './cli-error.js';
import { outputTarget, type OutputTarget } from './output-target.js';
import { MAX_INPUT_BYTES, readStreamText } from './input/read-input-file.js';

let stdinText: Promise<string> | undefined;

/**
 * The whole of standard input as UTF-8 text; read once, the same promise after that.
 * @throws InputError `input-too-large` past MAX_INPUT_BYTES (an endless `< /dev/zero` included)
 */
export function readStdin(): Promise<string> {
  stdinText ??= readStreamText(process.stdin, '<stdin>', MAX_INPUT_BYTES);
  return stdinText;
}

/** Prefix of the temporary files of writeOutputFile beside `file` (so a stopped worker's can be found). */
export function tempPrefix(file: string): string {
  return `.${basename(file)}.${process.pid}.`;
}

/**
 * The exact names of writeOutputFile's temporary files beside `file`, from any process:
 * `.NAME.PID.XXXXXXXX.tmp` (8 hex digits); group 1 is the writer's process id.
 */
export function tempNamePattern(file: string): RegExp {
  const name = `.${basename(file)}.`.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');
  return new RegExp(`^${name}([1-9][0-9]{0,9})\\.[0-9a-f]{8}\\.tmp$`);
}

/**
 * Writes an output file:
 *
 * - a regular file, or a path with nothing there yet: atomically — the data goes to a temporary
 *   file beside it, which is then renamed over it, so a reader sees the old file or the new one,
 *   never a part (an existing file keeps its permission bits; missing parent folders are created);
 * - a symbolic link: written through to its final target in the same way (the temporary file
 *   beside the target), so the link stays a link; a dangling link creates its target, if the
 *   target's folder exists;
 * - a FIFO, a character device (/dev/null, a terminal), a socket or an open descriptor
 *   (/dev/fd/N): opened and written directly, never replaced; /dev/stdout and /dev/stderr (links
 *   to this process's descriptors 1 and 2) are written to process.stdout and process.stderr.
 *
 * @param shown the name used in messages
 * @throws InputError `file-unwritable`, naming the file and the reason (a full device, a folder, …)
 */
export async function writeOutputFile(file: string, data: string | Uint8Array, shown = file): Promise<void> {
  const target = outputTarget(file, shown);
  if (target.kind !== 'stream') return writeAtomic(target.path, data, shown, target.kind === 'new', target.kind === 'file' ? target.mode : undefined);
  // This process's own stdout or stderr (/dev/stdout): its stream, whatever it is (a pipe, a
  // socket, a terminal, a file opened for appending), in order with anything else written to it.
  if (target.fd === 1 || target.fd === 2) {
    try {
      await writeStream(target.fd === 1 ? process.stdout : process.stderr, data);
    } catch (e) {
      throw new InputError('file-unwritable', `${shown}: cannot write: ${fileErrorReason(e)}`, { cause: e });
    }
    return;
  }
  writeDirect(file, data, shown, target);
}

function writeAtomic(file: string, data: string | Uint8Array, shown: string, createDirs: boolean, mode: number | undefined): void {
  const dir = dirname(file);
  const tmp = join(dir, `${tempPrefix(file)}${randomBytes(4).toString('hex')}.tmp`);
  try {
    if (createDirs) makeFolders(dir, shown);
    writeFileSync(tmp, data, { flag: 'wx' });
    if (mode !== undefined) chmodSync(tmp, mode);
    renameSync(tmp, file);
  } catch (e) {
    if (e instanceof InputError) throw e;
    try { unlinkSync(tmp); } catch { /* never created */ }
    throw new InputError('file-unwritable', `${shown}: cannot write: ${fileErrorReason(e)}`, { cause: e });
  }
}

/**
 * Creates `dir` and its missing parents one at a time. mkdirSync's recursive mode reports a
 * folder it could not create on a read-only file system as ENOENT ("no such file"): made one by
 * one, each failure is the system's true reason (EROFS, EACCES), said with the folder's name.
 */
function makeFolders(dir: string, shown: string): void {
  const missing: string[] = [];
  for (let d = dir; ;) {
    try {
      statSync(d);
      break;
    } catch (e) {
      if ((e as NodeJS.ErrnoException).code !== 'ENOENT') break; // mkdir below says why
      const parent = dirname(d);
      if (parent === d) break;
      missing.push(d);
      d = parent;
    }
  }
  for (const d of missing.reverse()) {
    try {
      mkdirSync(d);
    } catch (e) {
      if ((e as NodeJS.ErrnoException).code === 'EEXIST') continue; // made meanwhile
      throw new InputError('file-unwritable', `${shown}: cannot write: cannot create the folder ${d}: ${fileErrorReason(e)}`, { cause: e });
    }
  }
}

function writeDirect(file: string, data: string | Uint8Array, shown: string, target: Extract<OutputTarget, { kind: 'stream' }>): void {
  let fd: number | undefined;
  try {
    // A descriptor may be a file the shell opened for appending (>>): never truncate it.
    fd = openSync(file, target.what === 'descriptor' ? 'a' : 'w');
    const bytes = typeof data === 'string' ? Buffer.from(data, 'utf8') : data;
    for (let at = 0; at < bytes.length;) at += writeSync(fd, bytes, at, bytes.length - at);
  } catch (e) {
    const code = (e as NodeJS.ErrnoException).code;
    const reason = code === 'ENXIO' && target.what === 'socket' ? 'a socket cannot be opened as a file' : fileErrorReason(e);
    throw new InputError('file-unwritable', `${shown}: cannot write (${target.what}): ${reason}`, { cause: e });
  } finally {
    if (fd !== undefined) {
      try { closeSync(fd); } catch { /* already failed */ }
    }
  }
}

function writeStream(stream: NodeJS.WritableStream, data: string | Uint8Array): Promise<void> {
  return new Promise((resolve, reject) => {
    stream.write(data, (err) => (err ? reject(err) : resolve()));
  });
}

/** Writes to stdout and resolves once the data is handed to the OS. */
export function writeStdout(data: string | Uint8Array): Promise<void> {
  return writeStream(process.stdout, data);
}

/** Writes `data` to `out` (see writeOutputFile) or to stdout when `out` is "-" or undefined. */
export async function writeOutput(out: string | undefined, data: string | Uint8Array): Promise<void> {
  if (out === undefined || out === '-') await writeStdout(data);
  else await writeOutputFile(out, data);
}
