// Where writing an output path lands: a new file, an existing regular file (through symbolic
// links), the target of a dangling link, or a stream (FIFO, character device, socket, an open
// descriptor such as /dev/stdout); and file identities, so that no output overwrites an input.
// Reference: POSIX lstat(2), readlink(2), realpath(3); path_resolution(7) (symbolic links in the
// middle of a path are followed by the kernel, relative link targets resolve against the folder
// that holds the link).

import { lstatSync, readlinkSync, realpathSync, statSync, type Stats } from 'node:fs';
import { basename, dirname, isAbsolute, join, resolve } from 'node:path';
import { fileErrorReason, InputError } from './cli-error.js';

/** What writing a path does. */
export type OutputTarget =
  /** No file there yet: a new file at `path` (absolute, symbolic links resolved); its missing folders are created. */
  | { readonly kind: 'new'; readonly path: string }
  /** An existing regular file, at `path` after every symbolic link; `mode` its permission bits. */
  | { readonly kind: 'file'; readonly path: string; readonly mode: number; readonly id: string }
  /** A dangling symbolic link: a new file at its target `path`, whose folder exists. */
  | { readonly kind: 'dangling'; readonly path: string }
  /**
   * Not a file to replace: a FIFO, a character device, a socket, or a link into /proc (an open
   * descriptor: /dev/stdout, /dev/fd/N). Written directly, never renamed over; `id` is
   * "dev:ino" when known, null for a character device (a terminal, /dev/null).
   */
  | {
    readonly kind: 'stream'; readonly what: 'FIFO' | 'character device' | 'socket' | 'descriptor'; readonly id: string | null;
    /** For a descriptor of this process (/dev/stdout → /proc/self/fd/1): its number. */
    readonly fd?: number;
  };

/** Longest chain of symbolic links followed (Linux's limit, MAXSYMLINKS). */
const MAX_LINKS = 40;

const idOf = (st: Stats) => `${st.dev}:${st.ino}`;

function exists(p: string): boolean {
  try {
    lstatSync(p);
    return true;
  } catch {
    return false;
  }
}

function unwritable(shown: string, reason: string, cause?: unknown): InputError {
  return new InputError('file-unwritable', `${shown}: cannot write: ${reason}`, cause === undefined ? undefined : { cause });
}

/** `name` inside the real (symbolic links resolved) folder `dir`, without normalising `name`. */
function inRealDir(dir: string, name: string): string {
  const real = realpathSync.native(dir);
  return real.endsWith('/') ? `${real}${name}` : `${real}/${name}`;
}

/**
 * The real absolute path of a path that may not exist yet: its deepest existing folder as the
 * kernel resolves it (realpath(3): symbolic links followed, ".." after them taken physically),
 * then the missing rest, normalised as the folders made for it would be.
 */
export function realPathOfMissing(p: string): string {
  let dir = p;
  const rest: string[] = [];
  for (;;) {
    try {
      return resolve(realpathSync.native(dir), ...rest);
    } catch {
      const parent = dirname(dir);
      if (parent === dir) return resolve(p, ...rest);
      rest.unshift(basename(dir));
      dir = parent;
    }
  }
}

/** Whether a path can only name a folder: it ends with a slash, or its last part is "." or "..". */
export function namesFolder(file: string): boolean {
  const last = file.slice(file.lastIndexOf('/') + 1);
  return last === '' || last === '.' || last === '..';
}

/**
 * Resolves what writing `file` would do, following symbolic links one at a time as the kernel
 * does (a relative target against the link's real folder).
 *
 * @param shown the name used in messages
 * @throws InputError `file-unwritable` for a folder (or a name ending in "/"), a block device, a loop of links, a dangling
 *   link whose target's folder does not exist, or a path that cannot be looked at
 */
export function outputTarget(file: string, shown = file): OutputTarget {
  // "sub/" (or "sub/.") names a folder, which path.resolve would quietly turn into a file "sub".
  if (namesFolder(file)) throw unwritable(shown, 'the name ends with "/" (or "." / ".."), so it names a folder; an output is a file: give its name, e.g. "sub/out.json"');
  let p = file;
  let links = 0;
  for (;;) {
    let st: Stats;
    try {
      st = lstatSync(p);
    } catch (e) {
      if ((e as NodeJS.ErrnoException).code !== 'ENOENT') throw unwritable(shown, fileErrorReason(e), e);
      if (links === 0) {
        const path = realPathOfMissing(p);
        // "sub/../a.json" with no "sub" yet: the folders made for it lead to "a.json", which
        // may exist (a file, a link): then that is what is written.
        if (exists(path)) return outputTarget(path, shown);
        return { kind: 'new', path };
      }
      let dirOk = false;
      try {
        dirOk = statSync(dirname(p)).isDirectory();
      } catch { /* missing */ }
      if (!dirOk) throw unwritable(shown, `a symbolic link to ${p}, whose folder does not exist`);
      return { kind: 'dangling', path: inRealDir(dirname(p), basename(p)) };
    }
    if (st.isSymbolicLink()) {
      const dir = realpathSync.native(dirname(p));
      // A link in /proc is a descriptor (/dev/stdout → /proc/self/fd/1 → pipe:[…]): write to it.
      if (dir === '/proc' || dir.startsWith('/proc/')) {
        let id: string | null = null;
        try {
          const open = statSync(file);
          if (!open.isCharacterDevice()) id = idOf(open);
        } catch { /* a descriptor that names nothing statable */ }
        const own = /^\/proc\/(\d+)(?:\/task\/\d+)?\/fd$/.exec(dir);
        const fd = own && Number(own[1]) === process.pid && /^\d+$/.test(basename(p)) ? Number(basename(p)) : undefined;
        return { kind: 'stream', what: 'descriptor', id, ...(fd !== undefined ? { fd } : {}) };
      }
      if (++links > MAX_LINKS) throw unwritable(shown, 'too many levels of symbolic links');
      const target = readlinkSync(p);
      p = isAbsolute(target) ? target : inRealDir(dirname(p), target);
      continue;
    }
    if (st.isFile()) return { kind: 'file', path: inRealDir(dirname(p), basename(p)), mode: st.mode & 0o7777, id: idOf(st) };
    if (st.isFIFO()) return { kind: 'stream', what: 'FIFO', id: idOf(st) };
    if (st.isCharacterDevice()) return { kind: 'stream', what: 'character device', id: null };
    if (st.isSocket()) return { kind: 'stream', what: 'socket', id: idOf(st) };
    if (st.isDirectory()) throw unwritable(shown, links > 0 ? `a symbolic link to the folder ${p}` : 'is a directory');
    throw unwritable(shown, 'a block device (only files, FIFOs and character devices are written)');
  }
}

/**
 * A key that two names of the same file share: "dev:ino" of what the path names after every
 * symbolic link when it exists, else "path:" and its real path as outputTarget resolves it.
 * Undefined for a character device (a terminal, /dev/null: writing to one overwrites nothing).
 */
export function fileKey(file: string): string | undefined {
  try {
    const st = statSync(file);
    if (st.isCharacterDevice()) return undefined;
    return idOf(st);
  } catch {
    try {
      const t = outputTarget(file);
      return t.kind === 'stream' ? (t.id ?? undefined) : `path:${t.path}`;
    } catch {
      return `path:${realPathOfMissing(file)}`;
    }
  }
}

/** The key of an output, from its target (see fileKey). */
export function targetKey(t: OutputTarget): string | undefined {
  switch (t.kind) {
    case 'file': return t.id;
    case 'stream': return t.id ?? undefined;
    default: return `path:${t.path}`;
  }
}
