// Helpers of the shapeblend/vite tests: temp projects, a library build of one entry with the
// plugin, the module's document read back, and the CLI as the oracle of what a morph must give.
import { execFileSync } from 'node:child_process';
import { copyFileSync, mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { build, createServer, type Plugin, type ViteDevServer } from 'vite';
import type { BlendDocumentV1 } from '../../src/format/types.js';

export const repo = resolve(import.meta.dirname, '../..');
export const icons = join(repo, 'examples/icon-morphs/icons');
export const fonts = {
  courier: join(repo, 'node_modules/@fontsource/courier-prime/files/courier-prime-latin-400-normal.woff'),
  tinos: join(repo, 'node_modules/@fontsource/tinos/files/tinos-latin-400-normal.woff'),
};

/** A temp folder (removed by `removeTemps`). */
const temps: string[] = [];
export function tempDir(prefix: string): string {
  const d = mkdtempSync(join(tmpdir(), `shapeblend-vite-${prefix}-`));
  temps.push(d);
  return d;
}
export function removeTemps(): void {
  for (const d of temps.splice(0)) rmSync(d, { recursive: true, force: true });
}

/** Writes files (name → text, or `{ copy: path }`) into `dir`. */
export function writeProject(dir: string, files: Record<string, string | { copy: string }>): void {
  for (const [name, content] of Object.entries(files)) {
    const file = join(dir, name);
    mkdirSync(dirname(file), { recursive: true });
    if (typeof content === 'string') writeFileSync(file, content);
    else copyFileSync(content.copy, file);
  }
}

/**
 * Builds `root/main.js` as an ES library with the plugin (not minified, not written) and returns
 * the entry chunk's code.
 */
export async function buildEntry(root: string, plugin: unknown, extra: { cacheDir?: string } = {}): Promise<string> {
  const out = await build({
    root,
    configFile: false,
    logLevel: 'silent',
    cacheDir: extra.cacheDir ?? join(root, 'node_modules/.vite'),
    plugins: [plugin as Plugin],
    build: { write: false, minify: false, lib: { entry: join(root, 'main.js'), formats: ['es'], fileName: 'main' }, reportCompressedSize: false },
  });
  const outputs = Array.isArray(out) ? out : [out];
  for (const o of outputs) {
    if (!('output' in o)) continue;
    for (const chunk of o.output) if (chunk.type === 'chunk' && chunk.isEntry) return chunk.code;
  }
  throw new Error('the build produced no entry chunk');
}

/** The named exports of built ES module code, by importing it. */
export async function evaluate(code: string): Promise<Record<string, unknown>> {
  return (await import(`data:text/javascript;base64,${Buffer.from(code).toString('base64')}`)) as Record<string, unknown>;
}

/** The blend document `shapeblend blend` writes for these arguments (the built CLI, in its own process). */
export function cliBlend(args: readonly string[]): BlendDocumentV1 {
  const out = execFileSync(process.execPath, [join(repo, 'dist/cli/main.js'), 'blend', ...args], { encoding: 'utf8', cwd: repo });
  return JSON.parse(out) as BlendDocumentV1;
}

/** The error a promise rejects with (fails if it resolves). */
export async function rejection(p: Promise<unknown>): Promise<Error & Record<string, unknown>> {
  try {
    await p;
  } catch (e) {
    return e as Error & Record<string, unknown>;
  }
  throw new Error('expected the build to fail, and it succeeded');
}

/** A Vite dev server in middleware mode (no port, no HMR socket) over `root`, with `plugin`. */
export function middlewareServer(root: string, plugin: unknown): Promise<ViteDevServer> {
  return createServer({
    root,
    configFile: false,
    logLevel: 'silent',
    appType: 'custom',
    cacheDir: join(root, 'node_modules/.vite'),
    optimizeDeps: { noDiscovery: true, include: [] },
    server: { middlewareMode: true, hmr: false, ws: false },
    plugins: [plugin as Plugin],
  });
}
