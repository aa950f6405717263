// The plugin's fence: which files a morph may read. A dev server's URL names the inputs, so the
// fence is what stops a request from reading any file on the machine. It holds as Vite's own file
// serving holds: paths are compared after symbolic links are resolved (a link inside the project
// that points out is outside), and Vite's `server.fs.deny` (.env, keys, .git/, …) refuses a file
// even inside the allowed folders, matched by the same matcher Vite serves files with.
// Reference: Vite's server.fs.allow / server.fs.deny (https://vite.dev/config/server-options.html#server-fs-deny)
// and isFileLoadingAllowed in vite/src/node/server/middlewares/static.ts, which tests the
// resolved (real) path with `config.fsDenyGlob`, a picomatch matcher built from the deny list.
// Node only, nothing of the core (the plugin module loads this before any morph).

import { realpathSync } from 'node:fs';
import * as path from 'node:path';

/** The real path of a file (links resolved), or the path itself when it does not exist. */
export function realPath(file: string): string {
  try {
    return realpathSync.native(file);
  } catch {
    return file;
  }
}

/** A path as Vite's matchers see it: forward slashes. */
function slashed(file: string): string {
  return file.split(path.sep).join('/');
}

/** Whether `file` is `folder` or inside it (both absolute, normalised). */
export function isInside(folder: string, file: string): boolean {
  return file === folder || file.startsWith(folder.endsWith(path.sep) ? folder : folder + path.sep);
}

/** What the fence reads of Vite's resolved configuration. */
export interface DenySource {
  readonly server?: { readonly fs?: { readonly deny?: readonly string[] } };
  /** Vite's matcher of `server.fs.deny` (on every resolved configuration since Vite 2.9; not typed). */
  readonly fsDenyGlob?: unknown;
}

/** A test of files against the deny list, and the list for messages. */
export interface DenyList {
  readonly patterns: readonly string[];
  /** True when the file (absolute) is denied. */
  readonly denies: (file: string) => boolean;
}

/**
 * Vite's deny list as a test. Vite's own matcher (`fsDenyGlob`) when the configuration has one;
 * else the patterns as Vite compiles them (a pattern without "/" matches at any depth,
 * case-insensitively, dot files included) through Node's path.matchesGlob; when Node has none
 * either, every file is denied rather than the list ignored.
 */
export function denyList(config: DenySource | undefined): DenyList {
  const patterns = config?.server?.fs?.deny ?? [];
  if (typeof config?.fsDenyGlob === 'function') {
    const glob = config.fsDenyGlob as (file: string) => unknown;
    return { patterns, denies: (file) => Boolean(glob(slashed(file).replace(/\/$/, ''))) };
  }
  if (patterns.length === 0) return { patterns, denies: () => false };
  const matchesGlob = (path as { matchesGlob?: (p: string, pattern: string) => boolean }).matchesGlob;
  if (typeof matchesGlob !== 'function') return { patterns, denies: () => true };
  const globs = patterns.map((p) => (p.includes('/') ? p : `**/${p}`).toLowerCase());
  return { patterns, denies: (file) => { const f = slashed(file).toLowerCase(); return globs.some((g) => matchesGlob(f, g)); } };
}
