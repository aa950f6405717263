// Shared by the packaging suites: the package packed as `npm publish` would upload it (npm pack
// of the built dist/ into a temporary folder), its file list, and package.json's export map
// read as data, so that every suite covers each entry the manifest declares, new ones included.
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';

export const root = resolve(import.meta.dirname, '../..');

export interface PackageJson {
  name: string;
  version: string;
  exports: Record<string, string | Record<string, string>>;
  files: string[];
  [field: string]: unknown;
}

export function packageJson(): PackageJson {
  return JSON.parse(readFileSync(join(root, 'package.json'), 'utf8')) as PackageJson;
}

/** One export of package.json: its subpath, the specifier a consumer writes, and its targets by condition. */
export interface ExportEntry {
  subpath: string;
  specifier: string;
  /** Condition → target; a plain string target is listed under 'default'. */
  targets: Record<string, string>;
  /** code: a module with types; json: a JSON file; types: declarations only (a "types" target and no code, like vite/client). */
  kind: 'code' | 'json' | 'types';
  /** The file Node loads for import and require (the 'default' target); '' for a types-only entry. */
  runtime: string;
}

export function exportEntries(pkg: PackageJson = packageJson()): ExportEntry[] {
  return Object.entries(pkg.exports).map(([subpath, value]) => {
    if (subpath.includes('*')) throw new Error(`package.json exports["${subpath}"]: the packaging tests do not expand subpath patterns`);
    const targets = typeof value === 'string' ? { default: value } : { ...value };
    const specifier = subpath === '.' ? pkg.name : `${pkg.name}/${subpath.slice(2)}`;
    const conditions = Object.keys(targets);
    if (conditions.length === 1 && conditions[0] === 'types') return { subpath, specifier, targets, kind: 'types', runtime: '' };
    const runtime = targets.default;
    if (!runtime) throw new Error(`package.json exports["${subpath}"] has no "default" target (conditions: ${conditions.join(', ')})`);
    return { subpath, specifier, targets, kind: runtime.endsWith('.json') ? 'json' : 'code', runtime };
  });
}

export interface Packed {
  /** The temporary folder holding the tarball; remove it with removePacked. */
  work: string;
  tarball: string;
  /** Paths inside the package, as npm pack lists them ('dist/index.js', 'package.json', …). */
  files: string[];
}

/** The JSON `npm pack --json` prints: one record per packed package. */
interface PackRecord {
  filename: string;
  files: Array<{ path: string }>;
}

function parsePackJson(out: string): PackRecord {
  const records = JSON.parse(out) as PackRecord[];
  if (records.length !== 1) throw new Error(`npm pack --json listed ${records.length} packages, expected 1`);
  return records[0];
}

function requireBuilt(): void {
  // A clean tree: build once (nothing to lose, dist/ is absent). npm test builds before any suite runs.
  if (!existsSync(join(root, 'dist/index.js'))) execFileSync('npm', ['run', 'build'], { cwd: root, stdio: 'pipe' });
}

/** Packs the built package into a fresh temporary folder. */
export function pack(): Packed {
  requireBuilt();
  const work = mkdtempSync(join(tmpdir(), 'shapeblend-pack-'));
  const record = parsePackJson(execFileSync('npm', ['pack', '--json', '--pack-destination', work], { cwd: root, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] }));
  const tarball = join(work, record.filename);
  if (!existsSync(tarball)) throw new Error(`npm pack did not write ${tarball}`);
  return { work, tarball, files: record.files.map((f) => f.path) };
}

/** What `npm pack --dry-run --json` would put in the tarball, without writing one. */
export function packedFileList(): string[] {
  const out = execFileSync('npm', ['pack', '--dry-run', '--json'], { cwd: root, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
  return parsePackJson(out).files.map((f) => f.path);
}

/** Unpacks the tarball (npm's layout: everything under package/) and returns that folder. */
export function unpack(packed: Packed): string {
  const into = join(packed.work, 'unpacked');
  mkdirSync(into, { recursive: true });
  execFileSync('tar', ['-xzf', packed.tarball, '-C', into]);
  return join(into, 'package');
}

export function removePacked(packed: Packed | undefined): void {
  if (packed) rmSync(packed.work, { recursive: true, force: true });
}
