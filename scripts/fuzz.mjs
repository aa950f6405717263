// The long fuzzing run: `npm run fuzz` (or node scripts/fuzz.mjs [--cases 100000] [--seed N]
// [--from K]). Not part of `npm test`, which runs a few thousand cases of the same generators
// (test/fuzz/fuzz.test.ts).
//
// A worker process (test/fuzz/long-run.ts, bundled by esbuild) runs the seeded cases in turn and
// prints one line per case; this driver watches it. A case that prints nothing for HANG_MS is a
// hang: the worker is killed and restarted after it. At the end: how many cases gave a result,
// a typed error, a violation (an untyped error, a NaN, a document the decoder refuses) or hung,
// the slowest case and the largest resident memory, per target. Violations and hangs are listed
// with their case number, to rerun with --from K --cases 1. Exit code 1 if any.
import { spawn } from 'node:child_process';
import { mkdirSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { createInterface } from 'node:readline';
import { parseArgs } from 'node:util';
import { build } from 'esbuild';

const root = resolve(import.meta.dirname, '..');
const { values } = parseArgs({ options: { cases: { type: 'string', default: '100000' }, seed: { type: 'string', default: '20261219' }, from: { type: 'string', default: '0' } } });
const CASES = Number(values.cases);
const SEED = Number(values.seed);
const FROM = Number(values.from);
/** A case that prints nothing for this long is a hang (the work limits bound every case far below it). */
const HANG_MS = 60_000;

const out = join(root, 'bench/.out');
mkdirSync(out, { recursive: true });
const worker = join(out, 'fuzz-long-run.mjs');
await build({ entryPoints: [join(root, 'test/fuzz/long-run.ts')], bundle: true, platform: 'node', format: 'esm', packages: 'external', outfile: worker, logLevel: 'error' });

const stats = new Map();
const bad = [];
let done = 0;
let maxRss = 0;
const t0 = Date.now();

/** Runs cases from … end in one worker; resolves with the next case to run (end when all ran). */
function runFrom(from, end) {
  return new Promise((done_) => {
    const child = spawn(process.execPath, ['--max-old-space-size=4096', worker, String(from), String(end), String(SEED)], { cwd: root, stdio: ['ignore', 'pipe', 'inherit'] });
    let next = from;
    let timer;
    const arm = () => {
      clearTimeout(timer);
      timer = setTimeout(() => {
        bad.push({ i: next, kind: 'hang', what: `no result within ${HANG_MS / 1000} s` });
        tally('hang', { kind: 'hang', ms: HANG_MS });
        child.kill('SIGKILL');
      }, HANG_MS);
    };
    arm();
    createInterface({ input: child.stdout }).on('line', (line) => {
      const r = JSON.parse(line);
      arm();
      next = r.i + 1;
      maxRss = Math.max(maxRss, r.rss);
      tally(r.target, r);
      if (r.kind === 'violation') bad.push(r);
      if (++done % 5000 === 0) process.stderr.write(`${done} cases, ${((Date.now() - t0) / 1000).toFixed(0)} s\n`);
    });
    child.on('exit', (code) => {
      clearTimeout(timer);
      // Killed as hung: go on after the hung case. Crashed (out of memory): the same.
      if (next < end && code !== 0) {
        if (!bad.some((b) => b.i === next)) bad.push({ i: next, kind: 'crash', what: `worker exited with ${code}` });
        next++;
      }
      done_(next);
    });
  });
}

function tally(target, r) {
  const s = stats.get(target) ?? { cases: 0, result: 0, typed: 0, violation: 0, hang: 0, maxMs: 0 };
  s.cases++;
  s[r.kind] = (s[r.kind] ?? 0) + 1;
  s.maxMs = Math.max(s.maxMs, r.ms ?? 0);
  stats.set(target, s);
}

let next = FROM;
const end = FROM + CASES;
while (next < end) next = await runFrom(next, end);

const rows = [...stats].map(([t, s]) => `| ${t} | ${s.cases} | ${s.result} | ${s.typed} | ${s.violation} | ${s.hang} | ${s.maxMs} |`);
const total = [...stats.values()].reduce((a, s) => ({ cases: a.cases + s.cases, violation: a.violation + s.violation, hang: a.hang + s.hang }), { cases: 0, violation: 0, hang: 0 });
console.log(`Fuzzing, ${total.cases} cases from ${FROM} (seed ${SEED}), ${((Date.now() - t0) / 60000).toFixed(1)} min; largest resident memory of a worker ${maxRss} MB\n`);
console.log('| target | cases | results | typed errors | violations | hangs | slowest ms |\n|---|--:|--:|--:|--:|--:|--:|');
console.log(rows.join('\n'));
console.log(`\n${total.violation} violations (untyped errors, NaN, refused documents), ${total.hang} hangs`);
for (const b of bad.slice(0, 30)) console.log(`- case ${b.i} (${b.target ?? b.kind}): ${b.what}`);
mkdirSync(join(root, 'bench/results'), { recursive: true });
writeFileSync(join(root, 'bench/results/fuzz.json'), `${JSON.stringify({ cases: total.cases, from: FROM, seed: SEED, maxRssMb: maxRss, targets: Object.fromEntries(stats), bad }, null, 2)}\n`);
if (bad.length > 0) process.exitCode = 1;
