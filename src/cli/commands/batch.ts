// `shapeblend batch MANIFEST.json`: many blends in parallel worker threads, each written
// atomically, up-to-date outputs skipped, failures reported without stopping the others; every
// entry's files checked before the first runs; a pair over --pair-timeout stopped.
// Reference: Node.js worker_threads; `shapeblend batch --help` (src/cli/usage.ts).

import { readdirSync, unlinkSync } from 'node:fs';
import { availableParallelism } from 'node:os';
import { dirname, join } from 'node:path';
import { Worker } from 'node:worker_threads';
import { UsageError } from '../cli-error.js';
import { integerFlag, parseCommandArgs, secondsFlag, stringFlag, type Command, onePositional } from '../command.js';
import { readInputFile } from '../input/read-input-file.js';
import { tempPrefix } from '../io.js';
import { outputTarget } from '../output-target.js';
import { timeoutMessage } from '../timed-blend.js';
import type { WorkerSettings } from '../batch/batch-worker.js';
import { checkJobs } from '../batch/check-jobs.js';
import { parseManifest, type BatchJob } from '../batch/manifest.js';
import { Progress, type ProgressMode } from '../batch/progress.js';
import { removeStaleTemporaries } from '../batch/stale-temporaries.js';
import type { PairResult } from '../batch/run-pair.js';
import { printUsage } from '../usage.js';

/** Runs `batch`; see `shapeblend batch --help`. */
export const runBatch: Command = async (argv, ctx) => {
  const { values, positionals } = parseCommandArgs('batch', argv, {
    jobs: { type: 'string', short: 'j' },
    force: { type: 'boolean', short: 'f' },
    progress: { type: 'string' },
    'pair-timeout': { type: 'string' },
    'allow-outside': { type: 'boolean' },
  });
  if (values.help) {
    printUsage('batch');
    return 0;
  }
  const file = onePositional('batch', positionals, 'MANIFEST.json');
  const cpus = availableParallelism();
  const jobsFlag = integerFlag('jobs', stringFlag(values, 'jobs'), cpus, 1, 256);
  const progressFlag = stringFlag(values, 'progress') ?? 'auto';
  if (!['auto', 'bar', 'lines'].includes(progressFlag)) throw new UsageError(`--progress "${progressFlag}": expected auto, bar or lines`);
  const mode: ProgressMode = progressFlag === 'auto' ? (process.stderr.isTTY ? 'bar' : 'lines') : (progressFlag as ProgressMode);
  const force = values.force === true;
  const timeout = secondsFlag('pair-timeout', stringFlag(values, 'pair-timeout'));

  const shown = file;
  const parsed = parseManifest(readInputFile(shown, shown).toString('utf8'), shown, shown);
  // Every entry's files are checked before the first entry runs.
  const { jobs, bad: refused } = checkJobs(parsed.jobs, file, shown, values['allow-outside'] === true);
  const bad = [...parsed.bad, ...refused].sort((a, b) => a.index - b.index);
  const total = jobs.length + bad.length;
  const start = Date.now();
  // What a killed earlier run left of its atomic writes (see stale-temporaries.ts).
  const stale = removeStaleTemporaries(jobs, start);
  if (stale.length > 0) {
    ctx.warn(`removed ${stale.length} temporary file${stale.length > 1 ? 's' : ''} left by an interrupted earlier run: ${stale.slice(0, 3).join(', ')}${stale.length > 3 ? ', …' : ''}`);
  }
  const progress = new Progress(total, mode, process.stdout, process.stderr, ctx.warn);
  const failures: Array<{ index: number; text: string; exitCode: 2 | 3 }> = [];
  const entryName = (index: number, out: string | null) => `${out ?? '(no out)'} (entry ${index + 1}, $[${index}])`;

  for (const b of bad) {
    const text = `${entryName(b.index, b.out)}: [${b.error.code}] ${b.error.message}`;
    failures.push({ index: b.index, text, exitCode: 2 });
    progress.report({ index: b.index, status: 'failed', ms: 0, warnings: [], exitCode: 2, code: b.error.code, message: b.error.message }, b.out ?? '(no out)', text);
  }

  const results = await runPool(jobs, Math.max(1, Math.min(jobsFlag, jobs.length)), { force, debug: ctx.debug }, timeout, (job, r) => {
    let text: string | undefined;
    if (r.status === 'failed') {
      text = `${entryName(job.index, job.out)}: [${r.code}] ${r.message}${r.stack ? `\n${r.stack}` : ''}`;
      failures.push({ index: job.index, text, exitCode: r.exitCode });
    }
    progress.report(r, job.out, text);
  });
  progress.finish();

  const written = results.filter((r) => r.status === 'written').length;
  const skipped = results.filter((r) => r.status === 'skipped').length;
  const secs = ((Date.now() - start) / 1000).toFixed(1);
  process.stdout.write(`batch: ${total} ${total === 1 ? 'entry' : 'entries'}: ${written} written, ${skipped} up to date, ${failures.length} failed (${secs} s)\n`);
  if (failures.length > 0) {
    failures.sort((a, b) => a.index - b.index);
    process.stderr.write(`failed:\n${failures.map((f) => `  ${f.text.split('\n')[0]}`).join('\n')}\n`);
    return failures.some((f) => f.exitCode === 3) ? 3 : 2;
  }
  return 0;
};

/**
 * Runs the jobs on `size` worker threads, each taking the next job when it is done. A worker that
 * dies fails its job (internal error) and is replaced. With a time limit (`seconds`), a job still
 * running after it is failed (`pair-timeout`) and its worker is terminated and replaced; the
 * others go on. The limit counts from when the job is handed to a ready worker.
 * @returns the results, in completion order
 */
function runPool(
  jobs: readonly BatchJob[], size: number, settings: WorkerSettings, seconds: number | undefined,
  onResult: (job: BatchJob, r: PairResult) => void,
): Promise<PairResult[]> {
  const results: PairResult[] = [];
  if (jobs.length === 0) return Promise.resolve(results);
  const workerUrl = new URL('../batch/batch-worker.js', import.meta.url);
  let next = 0;
  let live = 0;
  return new Promise((resolve) => {
    const finish = (job: BatchJob, r: PairResult) => {
      results.push(r);
      onResult(job, r);
    };
    const doneIfIdle = () => {
      if (live === 0 && next >= jobs.length) resolve(results);
    };
    const startWorker = () => {
      if (next >= jobs.length) return doneIfIdle();
      const worker = new Worker(workerUrl, { workerData: settings });
      live++;
      let current: BatchJob | undefined;
      let timer: NodeJS.Timeout | undefined;
      let retired = false;
      /** Takes this worker out of the pool (once); false if it already was. */
      const retire = () => {
        if (retired) return false;
        retired = true;
        live--;
        clearTimeout(timer);
        return true;
      };
      const feed = () => {
        clearTimeout(timer);
        if (next < jobs.length) {
          const job = jobs[next++];
          current = job;
          worker.postMessage(job);
          if (seconds !== undefined) timer = setTimeout(() => timedOut(job), seconds * 1000);
        } else {
          current = undefined;
          retire();
          void worker.terminate();
          doneIfIdle();
        }
      };
      const timedOut = (job: BatchJob) => {
        if (current !== job || !retire()) return;
        current = undefined;
        // A thread stuck in a system call would not end: it no longer keeps the pool waiting.
        worker.unref();
        void worker.terminate().then(() => removeTemporaryFiles(job), () => removeTemporaryFiles(job));
        finish(job, {
          index: job.index, status: 'failed', ms: seconds! * 1000, warnings: [], exitCode: 2, code: 'pair-timeout',
          message: timeoutMessage(job.from, job.to, seconds!),
        });
        startWorker();
      };
      let ready = false;
      const died = (reason: string) => {
        // A worker that dies before it is ready fails the next job, so that a broken worker
        // cannot be restarted forever.
        const job = current ?? (!ready && !retired && next < jobs.length ? jobs[next++] : undefined);
        current = undefined;
        if (!retire()) return;
        if (job) finish(job, { index: job.index, status: 'failed', ms: 0, warnings: [], exitCode: 3, code: 'internal', message: `internal error: the worker thread ${reason}` });
        startWorker();
      };
      worker.on('message', (m: 'ready' | PairResult) => {
        if (retired) return;
        if (m === 'ready') {
          ready = true;
          return feed();
        }
        if (current) finish(current, m);
        feed();
      });
      worker.on('error', (e) => died(`failed: ${e.message}`));
      worker.on('exit', (code) => died(`exited with code ${code}`));
    };
    for (let i = 0; i < size; i++) startWorker();
  });
}

/** Removes what a terminated worker may have left of its job's atomic writes. */
function removeTemporaryFiles(job: BatchJob): void {
  for (const p of [job.outPath, job.metaPath]) {
    if (p === null) continue;
    try {
      const target = outputTarget(p);
      if (target.kind === 'stream') continue;
      const dir = dirname(target.path);
      const prefix = tempPrefix(target.path);
      for (const f of readdirSync(dir)) if (f.startsWith(prefix) && f.endsWith('.tmp')) unlinkSync(join(dir, f));
    } catch { /* nothing there */ }
  }
}
