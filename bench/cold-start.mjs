// How long does the first blend() take in a fresh Web Worker of headless Chromium? Not a test.
// `npm run bench` runs it (scripts/run-bench.mjs; `npm run bench cold-start` alone), or by hand:
// node bench/cold-start.mjs [--workers 7] [--options '{"guard":false}'] (blend options, to see
// where a cold call's time goes; the recorded results are of the defaults)
// The core (src/index.ts) is bundled for the browser by esbuild, as an app would ship it, and
// loaded into each new worker from a blob URL: a fresh isolate, nothing compiled or warmed. In
// it: the script's evaluation, the first blend() of a glyph pair (Courier Prime → Tinos "a",
// with the guard, as shipped), a second blend() of the same pair (warm), and the first blend()
// of each of five other glyph pairs after it (warm code, new input). Median over the workers.
// As many other fresh workers, taken in turn with those (so both see the same load), call
// warmUp() first: its own time, then the first blend() of the same pair after it.
import { mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { loadavg, tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { parseArgs } from 'node:util';
import { build } from 'esbuild';
import { chromium } from 'playwright-core';

const root = resolve(import.meta.dirname, '..');
const { values } = parseArgs({ options: { workers: { type: 'string', default: '7' }, options: { type: 'string', default: '{}' } } });
const OPTIONS = JSON.parse(values.options);
const WORKERS = Number(values.workers);

const core = await build({ entryPoints: [join(root, 'src/index.ts')], bundle: true, platform: 'browser', format: 'iife', globalName: 'SB', minify: true, write: false, logLevel: 'error' });
const coreJs = core.outputFiles[0].text;
const glyphs = (f) => JSON.parse(readFileSync(join(root, 'test/fixtures/glyphs', f), 'utf8')).glyphs;
const [courier, tinos] = [glyphs('courier-prime.json'), glyphs('tinos.json')];
const pair = (c) => [courier.find((g) => g.char === c).d, tinos.find((g) => g.char === c).d];
const FIRST = 'a';
const OTHERS = ['B', 'g', 'M', 'e', '8'];
const input = { first: pair(FIRST), others: OTHERS.map(pair), options: OPTIONS };

// Runs inside the worker after the core's script: times everything with the worker's clock.
const probe = `
self.onmessage = (e) => {
  const { first, others, options } = e.data;
  const time = (f) => { const s = performance.now(); f(); return performance.now() - s; };
  const firstMs = time(() => SB.blend(first[0], first[1], options));
  const secondMs = time(() => SB.blend(first[0], first[1], options));
  const othersMs = others.map(([a, b]) => time(() => SB.blend(a, b, options)));
  self.postMessage({ evalMs: self.__evalMs, firstMs, secondMs, othersMs });
};`;
// The same, in a worker that calls warmUp() before its first blend().
const warmProbe = `
self.onmessage = (e) => {
  const { first, options } = e.data;
  const time = (f) => { const s = performance.now(); f(); return performance.now() - s; };
  const warmUpMs = time(() => SB.warmUp());
  const firstMs = time(() => SB.blend(first[0], first[1], options));
  self.postMessage({ evalMs: self.__evalMs, warmUpMs, firstMs });
};`;

const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
const profile = mkdtempSync(join(tmpdir(), 'shapeblend-cold-'));
const context = await chromium.launchPersistentContext(profile, {
  executablePath: '/usr/bin/chromium',
  headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
try {
  const page = context.pages()[0] ?? (await context.newPage());
  await page.setContent('<!doctype html><html><head><link rel="icon" href="data:,"></head><body></body></html>');
  const runs = [], warmUpRuns = [];
  for (let w = 0; w < 2 * WORKERS; w++) {
    const warm = w % 2 === 1;
    // A distinct script per worker (a comment with its number), so no compiled code is reused.
    const script = `self.__t0 = performance.now();\n${coreJs}\nself.__evalMs = performance.now() - self.__t0;\n${warm ? warmProbe : probe}\n// worker ${w} ${Date.now()}`;
    (warm ? warmUpRuns : runs).push(await page.evaluate(({ script, input }) => new Promise((done, fail) => {
      const url = URL.createObjectURL(new Blob([script], { type: 'text/javascript' }));
      const worker = new Worker(url);
      worker.onmessage = (e) => { worker.terminate(); URL.revokeObjectURL(url); done(e.data); };
      worker.onerror = (e) => fail(new Error(e.message));
      worker.postMessage(input);
    }), { script, input }));
  }
  const r = {
    workers: WORKERS,
    coreBytes: coreJs.length,
    evalMs: median(runs.map((x) => x.evalMs)),
    firstBlendMs: median(runs.map((x) => x.firstMs)),
    firstBlendMax: Math.max(...runs.map((x) => x.firstMs)),
    secondBlendMs: median(runs.map((x) => x.secondMs)),
    nextPairsMs: OTHERS.map((c, i) => [c, median(runs.map((x) => x.othersMs[i]))]),
    warmUpWorkers: warmUpRuns.length,
    warmUpMs: median(warmUpRuns.map((x) => x.warmUpMs)),
    warmUpMax: Math.max(...warmUpRuns.map((x) => x.warmUpMs)),
    firstBlendAfterWarmUpMs: median(warmUpRuns.map((x) => x.firstMs)),
    firstBlendAfterWarmUpMax: Math.max(...warmUpRuns.map((x) => x.firstMs)),
    load: loadavg()[0],
  };
  console.log(`First blend() in a fresh worker of headless Chromium (${WORKERS} workers and ${WORKERS} more with warmUp(), median; the core bundled for the browser, ${(r.coreBytes / 1024).toFixed(0)} KB minified)\n`);
  console.log('| step | ms |\n|---|--:|');
  console.log(`| evaluate the core's script | ${r.evalMs.toFixed(1)} |`);
  console.log(`| first blend(), Courier Prime → Tinos "${FIRST}" (max ${r.firstBlendMax.toFixed(0)}) | ${r.firstBlendMs.toFixed(1)} |`);
  console.log(`| the same pair again | ${r.secondBlendMs.toFixed(1)} |`);
  for (const [c, ms] of r.nextPairsMs) console.log(`| then the first blend() of "${c}" | ${ms.toFixed(1)} |`);
  console.log(`| other workers: warmUp() first (max ${r.warmUpMax.toFixed(0)}) | ${r.warmUpMs.toFixed(1)} |`);
  console.log(`| then the first blend() of "${FIRST}" (max ${r.firstBlendAfterWarmUpMax.toFixed(0)}) | ${r.firstBlendAfterWarmUpMs.toFixed(1)} |`);
  console.log(`\ntarget: first blend() ≤ 100 ms → ${r.firstBlendMs <= 100 ? 'met' : 'not met'} (load average ${r.load.toFixed(2)})\n`);
  if (Object.keys(OPTIONS).length === 0) {
    mkdirSync(join(root, 'bench/results'), { recursive: true });
    writeFileSync(join(root, 'bench/results/cold-start.json'), `${JSON.stringify({ ...r, runs, warmUpRuns }, null, 2)}\n`);
  } else console.log(`(options ${JSON.stringify(OPTIONS)}: not recorded)`);
} finally {
  await context.close();
  rmSync(profile, { recursive: true, force: true });
}
