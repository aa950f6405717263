// The plugin's content-addressed cache: a blend document stored under the SHA-256 of everything
// that decides it (both files' bytes, what is picked from them, the options, the package version),
// so a second build, or a build in another checkout of the same files, blends nothing.
// Files are written atomically (a temporary file renamed over the entry): a build stopped midway
// leaves no half-written document that a later build would read.
// The cache is bounded in entries and bytes: each write evicts the least recently used entries
// (a read touches its entry's modification time) past the limits, so a dev server asked for one
// new query after another keeps a bounded folder.

import { createHash, randomBytes } from 'node:crypto';
import { mkdirSync, readdirSync, readFileSync, renameSync, rmSync, statSync, utimesSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';

/** Raised whenever the meaning of a cache entry changes (its key or its content). */
const CACHE_FORMAT = 1;

/** How much the cache may hold. */
export interface CacheLimit {
  /** Most entries [1000]. */
  readonly entries: number;
  /** Most bytes of all entries together [100 MiB]. */
  readonly bytes: number;
}

export const DEFAULT_CACHE_LIMIT: CacheLimit = { entries: 1000, bytes: 100 * 1024 * 1024 };

/** Temporary files older than this are a stopped build's leftovers, removed by the next write. */
const STALE_TMP_MS = 60 * 60 * 1000;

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
export function readCached(dir: string, key: string, limit: CacheLimit = DEFAULT_CACHE_LIMIT): string | null {
  const file = cacheFile(dir, key);
  let text: string;
  try {
    // An entry larger than the whole cache may be is not one this plugin wrote.
    if (statSync(file).size > limit.bytes) return null;
    text = readFileSync(file, 'utf8');
  } catch {
    return null;
  }
  try {
    // Recently used: the eviction keeps it over entries not read for longer.
    const now = new Date();
    utimesSync(file, now, now);
  } catch {
    // A read-only cache still serves its entries.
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
export function writeCached(dir: string, key: string, text: string, limit: CacheLimit = DEFAULT_CACHE_LIMIT): Error | null {
  const file = cacheFile(dir, key);
  const tmp = `${file}.${process.pid}.${randomBytes(4).toString('hex')}.tmp`;
  // A document larger than the whole cache is not stored (it would evict everything, itself too).
  if (Buffer.byteLength(text) > limit.bytes) return null;
  try {
    mkdirSync(dir, { recursive: true });
    writeFileSync(tmp, text);
    renameSync(tmp, file);
    pruneCache(dir, limit, key);
    return null;
  } catch (e) {
    rmSync(tmp, { force: true });
    return e instanceof Error ? e : new Error(String(e));
  }
}

/** Entry files are the hex SHA-256 of their key and ".json"; temporaries add ".<pid>.<hex>.tmp". */
const ENTRY = /^[0-9a-f]{64}\.json$/;
const TEMPORARY = /^[0-9a-f]{64}\.json\.\d+\.[0-9a-f]{8}\.tmp$/;

/**
 * Evicts the least recently used entries (oldest modification time) until at most
 * `limit.entries` entries of at most `limit.bytes` bytes together remain, keeping `keep` (the
 * entry just written), and removes temporaries of this cache's naming older than an hour (left by
 * a killed build). Files of any other name are not touched. Best effort: an entry another process
 * removed meanwhile is skipped.
 */
export function pruneCache(dir: string, limit: CacheLimit, keep?: string): void {
  let names: string[];
  try {
    names = readdirSync(dir);
  } catch {
    return;
  }
  const now = Date.now();
  const entries: Array<{ name: string; size: number; used: number }> = [];
  for (const name of names) {
    const entry = ENTRY.test(name);
    if (!entry && !TEMPORARY.test(name)) continue;
    let st;
    try {
      st = statSync(join(dir, name));
    } catch {
      continue;
    }
    if (!st.isFile()) continue;
    if (!entry) {
      if (now - st.mtimeMs > STALE_TMP_MS) rmSync(join(dir, name), { force: true });
      continue;
    }
    entries.push({ name, size: st.size, used: st.mtimeMs });
  }
  let count = entries.length;
  let bytes = entries.reduce((sum, e) => sum + e.size, 0);
  if (count <= limit.entries && bytes <= limit.bytes) return;
  // Oldest first; the entry just written goes last whatever its time (a coarse clock may tie).
  const kept = keep !== undefined ? `${keep}.json` : '';
  entries.sort((a, b) => (a.name === kept ? 1 : 0) - (b.name === kept ? 1 : 0) || a.used - b.used || (a.name < b.name ? -1 : 1));
  for (const e of entries) {
    if (count <= limit.entries && bytes <= limit.bytes) break;
    if (e.name === kept) break;
    try {
      rmSync(join(dir, e.name), { force: true });
    } catch {
      continue;
    }
    count--;
    bytes -= e.size;
  }
}
