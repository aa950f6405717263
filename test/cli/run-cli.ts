// Runs the BUILT CLI (dist/cli/main.js) under plain node, as users and build scripts do: this is
// what catches CommonJS default-import traps (docs/design.md §10.6) that tsc and vitest miss.
import { execFileSync, spawn, spawnSync } from 'node:child_process';
import { cpSync, existsSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { afterAll } from 'vitest';

export const root = resolve(import.meta.dirname, '../..');
export const fixtures = resolve(root, 'test/fixtures/cli');
// SHAPEBLEND_TEST_DIST runs another build (one made with tsc --outDir while dist/ is in use).
export const cliMain = join(process.env.SHAPEBLEND_TEST_DIST ? resolve(process.env.SHAPEBLEND_TEST_DIST) : join(root, 'dist'), 'cli/main.js');
export const tinosWoff = join(root, 'node_modules/@fontsource/tinos/files/tinos-latin-400-normal.woff');
export const courierWoff = join(root, 'node_modules/@fontsource/courier-prime/files/courier-prime-latin-400-normal.woff');

/** Builds dist/ if it is missing (`npm test` builds before vitest runs). */
export function ensureBuilt(): void {
  if (!existsSync(cliMain)) execFileSync('npm', ['run', 'build'], { cwd: root, stdio: 'pipe' });
}

export interface CliResult {
  readonly status: number | null;
  readonly stdout: string;
  readonly stderr: string;
}

/** Runs `node dist/cli/main.js …args` synchronously. */
export function cli(args: readonly string[], opts: { input?: string; cwd?: string; env?: NodeJS.ProcessEnv } = {}): CliResult {
  const r = spawnSync(process.execPath, [cliMain, ...args], {
    cwd: opts.cwd ?? fixtures,
    input: opts.input ?? '',
    encoding: 'utf8',
    env: { ...process.env, ...opts.env },
    maxBuffer: 256 * 1024 * 1024,
  });
  return { status: r.status, stdout: r.stdout, stderr: r.stderr };
}

/** Runs the CLI asynchronously (for the parallel batch tests, so vitest's worker is not blocked). */
export function cliAsync(args: readonly string[], opts: { cwd?: string } = {}): Promise<CliResult> {
  return new Promise((resolvePromise, reject) => {
    const p = spawn(process.execPath, [cliMain, ...args], { cwd: opts.cwd ?? fixtures, stdio: ['ignore', 'pipe', 'pipe'] });
    let stdout = '', stderr = '';
    p.stdout.setEncoding('utf8').on('data', (d: string) => { stdout += d; });
    p.stderr.setEncoding('utf8').on('data', (d: string) => { stderr += d; });
    p.on('error', reject);
    p.on('close', (status) => resolvePromise({ status, stdout, stderr }));
  });
}

/**
 * The temporary folders made by {@link tempDir}: removed after the test file that imports this
 * module (the hook is registered while the file is collected, so it belongs to the file's suite).
 */
const made: string[] = [];
afterAll(() => {
  for (const d of made.splice(0)) rmSync(d, { recursive: true, force: true });
});

/** A fresh temporary folder, optionally a copy of a fixture folder (removed after the test file). */
export function tempDir(copyOf?: string): string {
  const dir = mkdtempSync(join(tmpdir(), 'shapeblend-cli-'));
  made.push(dir);
  if (copyOf) cpSync(copyOf, dir, { recursive: true });
  return dir;
}
