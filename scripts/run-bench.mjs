// `npm run bench`: bundles each bench/*.bench.ts with esbuild and runs it under plain Node,
// one after the other (never in parallel: the machines are small and shared). Every benchmark
// prints its own tables, with each figure as a ratio against a baseline measured in the same
// run, and writes bench/results/<name>.json. Not part of `npm test`.
import { execFileSync } from 'node:child_process';
import { mkdirSync, readdirSync } from 'node:fs';
import { join, resolve } from 'node:path';

const root = resolve(import.meta.dirname, '..');
const only = process.argv[2];
const files = readdirSync(join(root, 'bench')).filter((f) => f.endsWith('.bench.ts') && (!only || f.includes(only))).sort();
// Inside the repository so the bundles resolve node_modules (packages stay external).
const out = join(root, 'bench/.out');
mkdirSync(out, { recursive: true });
const esbuild = join(root, 'node_modules/.bin/esbuild');
for (const f of files) {
  const bundle = join(out, f.replace(/\.ts$/, '.mjs'));
  execFileSync(esbuild, [join(root, 'bench', f), '--bundle', '--platform=node', '--format=esm', `--outfile=${bundle}`, '--log-level=error', '--packages=external'], { stdio: 'inherit' });
  console.log(`\n## ${f}\n`);
  try {
    execFileSync(process.execPath, ['--expose-gc', bundle], { stdio: 'inherit', cwd: root });
  } catch {
    console.error(`benchmark ${f} failed`);
    process.exitCode = 1;
  }
}
// The frame-rate and cold-start benches drive headless Chromium (bench/player-fps.mjs,
// bench/cold-start.mjs), so they are plain scripts.
for (const name of ['cold-start', 'player-fps']) {
  if (only && only !== name) continue;
  console.log(`\n## ${name}.mjs\n`);
  try {
    execFileSync(process.execPath, [join(root, `bench/${name}.mjs`)], { stdio: 'inherit', cwd: root });
  } catch {
    console.error(`benchmark ${name}.mjs failed`);
    process.exitCode = 1;
  }
}
