// `--pair-timeout`: a blend with a time limit. The blend runs in a worker thread that is
// terminated when the limit passes (blend() is synchronous: only another thread can stop it).
// Reference: Node.js worker_threads, Worker#terminate (https://nodejs.org/api/worker_threads.html).

import { Worker } from 'node:worker_threads';
import type { BlendOptions } from '../blend/blend-options.js';
import type { BlendDocumentV1 } from '../format/types.js';
import { blendInputs } from './blend-inputs.js';
import { CliError } from './cli-error.js';
import type { LoadedInput } from './input/load-input.js';

/** What the worker is sent (structured-cloneable). */
export interface BlendTask {
  readonly from: LoadedInput;
  readonly to: LoadedInput;
  readonly options: BlendOptions;
  readonly rawCoordinates: boolean;
}

/** What the worker answers. */
export type BlendReply =
  | { readonly ok: true; readonly doc: BlendDocumentV1 }
  | { readonly ok: false; readonly exitCode: 1 | 2 | 3; readonly code: string; readonly message: string; readonly stack?: string };

/** The message of a pair stopped by its time limit (batch and blend say the same). */
export function timeoutMessage(from: string, to: string, seconds: number): string {
  return `${from} → ${to}: stopped after the time limit of ${seconds} s (--pair-timeout)`;
}

/**
 * blendInputs, in this thread when `seconds` is undefined, else in a worker thread stopped
 * after `seconds` (counted from when the worker is ready, so its start-up is not charged).
 * @throws CliError exit 2 `pair-timeout` naming the pair and the limit; what blendInputs throws
 */
export function timedBlend(from: LoadedInput, to: LoadedInput, options: BlendOptions, rawCoordinates: boolean, seconds: number | undefined): Promise<BlendDocumentV1> {
  if (seconds === undefined) return Promise.resolve().then(() => blendInputs(from, to, options, rawCoordinates));
  return new Promise((resolve, reject) => {
    const worker = new Worker(new URL('./blend-worker.js', import.meta.url));
    let timer: NodeJS.Timeout | undefined;
    let settled = false;
    const settle = (f: () => void) => {
      if (settled) return;
      settled = true;
      clearTimeout(timer);
      void worker.terminate();
      f();
    };
    worker.on('message', (m: 'ready' | BlendReply) => {
      if (m === 'ready') {
        timer = setTimeout(() => settle(() => reject(new CliError(2, 'pair-timeout', timeoutMessage(from.label, to.label, seconds)))), seconds * 1000);
        worker.postMessage({ from, to, options, rawCoordinates } satisfies BlendTask);
      } else if (m.ok) {
        settle(() => resolve(m.doc));
      } else {
        const err = m.exitCode === 3 ? new Error(m.message) : new CliError(m.exitCode, m.code, m.message);
        if (m.stack) err.stack = m.stack;
        settle(() => reject(err));
      }
    });
    worker.on('error', (e) => settle(() => reject(e)));
    worker.on('exit', (code) => settle(() => reject(new Error(`the blend's worker thread exited with code ${code}`))));
  });
}
