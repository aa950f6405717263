// The plugin's content-addressed cache: a blend document stored under the SHA-256 of everything
// that decides it (both files' bytes, what is picked from them, the options, the package version),
// so a second build, or a build in another checkout of the same files, blends nothing.
// Files are written atomically (a temporary file renamed over the entry): a build stopped midway
// leaves no half-written document that a later build would read.

import { createHash, randomBytes } from 'node:crypto';
import { mkdirSync, readFileSync, renameSync, rmSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';

/** Raised whenever the meaning of a cache entry changes (its key or its content). */
const CACHE_FORMAT = 1;

/** What the key is computed from. */
export interface CacheKeyParts {
  /** The package's version (a new version may blend differently). */
  readonly version: string;
  readonly from: { readonly bytes: Uint8Array; readonly pick: string };
  readonly to: { readonly bytes: Uint8Array; readonly pick: string };
  /** The merged blend options (plugin configuration and query). */
  readonly options: unknown;
  readonly rawCoordinates: boolean;
}

/** JSON with object keys sorted, so that equal options give equal text whatever their order. */
function stableJson(v: unknown): string {
  if (Array.isArray(v)) return `[${v.map(stableJson).join(',')}]`;
  if (v !== null && typeof v === 'object') {
    const entries = Object.entries(v as Record<string, unknown>).filter(([, x]) => x !== undefined).sort(([a], [b]) => (a < b ? -1 : a > b ? 1 : 0));
    return `{${entries.map(([k, x]) => `${JSON.stringify(k)}:${stableJson(x)}`).join(',')}}`;
  }
  return JSON.stringify(v) ?? 'null';
}

/** The entry's name: hex SHA-256 of the parts (the files' bytes hashed, not their names). */
export function cacheKey(p: CacheKeyParts): string {
  const h = createHash('sha256');
  const fileHash = (b: Uint8Array) => createHash('sha256').update(b).digest('hex');
  h.update(stableJson({
    format: CACHE_FORMAT,
    version: p.version,
    from: { sha256: fileHash(p.from.bytes), pick: p.from.pick },
    to: { sha256: fileHash(p.to.bytes), pick: p.to.pick },
    options: p.options,
    rawCoordinates: p.rawCoordinates,
  }));
  return h.digest('hex');
}

/** The file of an entry. */
export function cacheFile(dir: string, key: string): string {
  return join(dir, `${key}.json`);
}

/**
 * The document text stored under `key`, or null when there is none or it does not parse as a
 * JSON object (then it is recomputed and overwritten).
 */
export function readCached(dir: string, key: string): string | null {
  let text: string;
  try {
    text = readFileSync(cacheFile(dir, key), 'utf8');
  } catch {
    return null;
  }
  try {
    const v: unknown = JSON.parse(text);
    return v !== null && typeof v === 'object' && !Array.isArray(v) ? text : null;
  } catch {
    return null;
  }
}

/**
 * Stores a document's text under `key`. A cache that cannot be written (a read-only folder) only
 * costs the next build its time: the failure is returned for a warning, never thrown.
 */
export function writeCached(dir: string, key: string, text: string): Error | null {
  const file = cacheFile(dir, key);
  const tmp = `${file}.${process.pid}.${randomBytes(4).toString('hex')}.tmp`;
  try {
    mkdirSync(dir, { recursive: true });
    writeFileSync(tmp, text);
    renameSync(tmp, file);
    return null;
  } catch (e) {
    rmSync(tmp, { force: true });
    return e instanceof Error ? e : new Error(String(e));
  }
}
