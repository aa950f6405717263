// The plugin as the package ships it: src/ compiled file by file to JavaScript (esbuild, one
// file in, one out, the same layout as dist/), so that dist/vite/morph-worker.js sits next to
// blend-pool.js and the plugin blends in its worker threads. Imported from src/ (as the other
// tests do), the plugin finds no compiled worker and blends in the test's own thread.
// The copy lives in a temp folder with a link to this repository's node_modules.
import { mkdirSync, mkdtempSync, readdirSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { build } from 'esbuild';
import type * as Plugin from '../../src/vite/index.js';
import { repo } from './helpers.js';

function sources(dir: string): string[] {
  return readdirSync(dir, { withFileTypes: true }).flatMap((e) => {
    const p = join(dir, e.name);
    if (e.isDirectory()) return sources(p);
    return /\.tsx?$/.test(e.name) && !/\.d\.ts$|\.test\.tsx?$/.test(e.name) ? [p] : [];
  });
}

/** The compiled plugin module and the folder to remove afterwards. */
export async function compiledPlugin(): Promise<{ plugin: typeof Plugin; dir: string; remove: () => void }> {
  const dir = mkdtempSync(join(tmpdir(), 'shapeblend-vite-compiled-'));
  const out = join(dir, 'dist');
  mkdirSync(out);
  await build({ entryPoints: sources(join(repo, 'src')), outdir: out, outbase: join(repo, 'src'), format: 'esm', platform: 'node', target: 'node20', jsx: 'automatic', logLevel: 'error' });
  // ESM by its package.json (node_modules/ would end the lookup before the repository's), and
  // the packages found through the link.
  writeFileSync(join(dir, 'package.json'), '{ "type": "module", "version": "0.0.0-test" }\n');
  symlinkSync(join(repo, 'node_modules'), join(dir, 'node_modules'), 'dir');
  const plugin = (await import(pathToFileURL(join(out, 'vite/index.js')).href)) as typeof Plugin;
  return { plugin, dir, remove: () => rmSync(dir, { recursive: true, force: true }) };
}
