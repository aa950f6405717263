// `blend --jobs N` for texts: the distinct letter pairs of a text blend (or of a sequence of
// texts) solved in N worker threads, each taking the next pair when it is done, before the
// document is put together in this thread (blendTextSolved). Solving a pair is deterministic
// and its solution plain data, so the document is the one a single thread writes, byte for
// byte. The first failure stops every worker and is reported as the error it was in the
// worker (a BlendInputError, a TextError), so the caller names it as it names its own.
// Running from the TypeScript sources (this repository's tests, where no compiled
// letter-worker.js sits next to this file), the pairs are solved in this thread.
// Reference: Node.js worker_threads (https://nodejs.org/api/worker_threads.html);
// src/cli/commands/batch.ts (the pool of the batch command), src/text/blend-text.ts.

import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { Worker } from 'node:worker_threads';
import type { BlendOptions } from '../blend/blend-options.js';
import { BlendInputError, type BlendInputErrorCode } from '../shape/blend-input-error.js';
import { solveLetter, type LetterJob, type SolvedLetter } from '../text/blend-text.js';
import { TextError, type TextErrorCode } from '../text/text-error.js';

/** What a worker is sent: one letter pair (structured-cloneable). */
export interface LetterTask {
  readonly index: number;
  readonly job: LetterJob;
  readonly options: BlendOptions;
}

/** What a worker answers. */
export type LetterReply =
  | { readonly ok: true; readonly index: number; readonly solved: SolvedLetter }
  | {
    readonly ok: false; readonly index: number; readonly name: string; readonly message: string; readonly stack?: string;
    /** A BlendInputError's or TextError's code, and the former's path or the latter's letter. */
    readonly code?: string; readonly path?: string; readonly letter?: number | null;
  };

/** An error as a worker sends it. */
export function replyOfError(index: number, e: unknown): LetterReply {
  const err = e instanceof Error ? e : new Error(String(e));
  return {
    ok: false, index, name: err.name, message: err.message, stack: err.stack,
    ...(e instanceof BlendInputError ? { code: e.code, path: e.path } : e instanceof TextError ? { code: e.code, letter: e.letter } : {}),
  };
}

/** The error a worker reported, rebuilt as its own class (so the caller's handling is the same). */
export function errorOfReply(m: Extract<LetterReply, { ok: false }>): Error {
  let e: Error;
  if (m.name === 'BlendInputError' && m.code !== undefined && m.path !== undefined) {
    const detail = m.message.startsWith(`${m.path}: `) ? m.message.slice(m.path.length + 2) : m.message;
    e = new BlendInputError(m.code as BlendInputErrorCode, m.path, detail);
  } else if (m.name === 'TextError' && m.code !== undefined) {
    e = new TextError(m.code as TextErrorCode, m.message, m.letter ?? null);
  } else if (m.name === 'RangeError') {
    e = new RangeError(m.message);
  } else {
    e = new Error(m.message);
  }
  if (m.stack) e.stack = m.stack;
  return e;
}

const WORKER_ENTRY = new URL('./letter-worker.js', import.meta.url);

/**
 * Solves every letter pair of `jobs` (letterJobs) in at most `size` worker threads.
 * @param options the text blend's blend() options (solveLetter's)
 * @returns the solutions by their jobs' keys, for blendTextSolved
 * @throws BlendInputError, TextError, RangeError as solveLetter throws them in the worker; Error
 *   when a worker thread fails or exits
 */
export function solveLetters(jobs: readonly LetterJob[], options: BlendOptions, size: number): Promise<Map<string, SolvedLetter>> {
  const solved = new Map<string, SolvedLetter>();
  if (jobs.length === 0) return Promise.resolve(solved);
  if (!(WORKER_ENTRY.protocol === 'file:' && existsSync(fileURLToPath(WORKER_ENTRY)))) {
    for (const job of jobs) solved.set(job.key, solveLetter(job, options));
    return Promise.resolve(solved);
  }
  return new Promise((resolve, reject) => {
    const workers: Worker[] = [];
    let next = 0;
    let done = 0;
    let settled = false;
    const settle = (f: () => void) => {
      if (settled) return;
      settled = true;
      for (const w of workers) void w.terminate();
      f();
    };
    const feed = (w: Worker) => {
      if (next >= jobs.length) return;
      const index = next++;
      w.postMessage({ index, job: jobs[index], options } satisfies LetterTask);
    };
    for (let k = 0; k < Math.max(1, Math.min(size, jobs.length)); k++) {
      const w = new Worker(WORKER_ENTRY);
      workers.push(w);
      w.on('message', (m: LetterReply) => {
        if (settled) return;
        if (!m.ok) return settle(() => reject(errorOfReply(m)));
        solved.set(jobs[m.index].key, m.solved);
        if (++done === jobs.length) return settle(() => resolve(solved));
        feed(w);
      });
      w.on('error', (e) => settle(() => reject(new Error(`a letter pair's worker thread failed: ${e.message}`, { cause: e }))));
      w.on('exit', (code) => settle(() => reject(new Error(`a letter pair's worker thread exited with code ${code}`))));
      feed(w);
    }
  });
}
