// The plugin's blends, off the main thread and with a time limit. blend() is synchronous: in
// Vite's process it would hold the dev server's event loop for as long as it runs (every other
// request waits), and only another thread can stop it. So each morph's loading and blending runs
// in a worker thread (src/vite/morph-worker.ts); a task still running after its limit has its
// worker terminated and fails as `morph-timeout`, and a worker past its heap limit fails the task
// as `morph-memory`. A few workers are kept (at most one core fewer than the machine has, and
// 1 to 4) and reused; tasks wait in order for a free one. Idle workers do not keep the process
// alive, so a build exits when it is done.
// Running from the TypeScript sources (this repository's own tests, where no compiled
// morph-worker.js sits next to this file), the task runs in this thread, without a time limit.
// Reference: Node.js worker_threads, Worker#terminate, resourceLimits (https://nodejs.org/api/worker_threads.html).

import { existsSync } from 'node:fs';
import { availableParallelism } from 'node:os';
import { fileURLToPath } from 'node:url';
import { Worker } from 'node:worker_threads';
import { blendTask, type BlendTask, type BlendTaskResult } from './blend-task.js';
import { ShapeblendImportError } from './import-error.js';

/** What the worker answers for a task. */
export type WorkerReply =
  | { readonly ok: true; readonly json: string; readonly warnings: readonly string[] }
  | { readonly ok: false; readonly importError: { readonly code: string; readonly message: string; readonly importer: string | null; readonly file: string | null; readonly option: string | null } }
  | { readonly ok: false; readonly internal: { readonly message: string; readonly stack?: string } };

/** A worker's heap limit: a blend within the library's limits needs far less. */
export const WORKER_HEAP_MB = 512;

interface Pending {
  readonly task: BlendTask;
  readonly seconds: number | null;
  readonly resolve: (r: BlendTaskResult) => void;
  readonly reject: (e: unknown) => void;
}

/** One worker thread and the task it runs. */
class Slot {
  private worker: Worker | null = null;
  private ready = false;
  private current: Pending | null = null;
  private timer: NodeJS.Timeout | undefined;

  constructor(private readonly entry: URL, private readonly done: () => void) {}

  get idle(): boolean {
    return this.current === null;
  }

  run(p: Pending): void {
    this.current = p;
    if (this.worker === null) this.start();
    this.worker!.ref();
    if (this.ready) this.send();
  }

  private start(): void {
    const worker = new Worker(this.entry, { resourceLimits: { maxOldGenerationSizeMb: WORKER_HEAP_MB } });
    this.worker = worker;
    this.ready = false;
    worker.on('message', (m: 'ready' | WorkerReply) => {
      if (worker !== this.worker) return;
      if (m === 'ready') {
        this.ready = true;
        if (this.current) this.send();
        else worker.unref();
        return;
      }
      const p = this.current;
      this.finish(false);
      if (!p) return;
      if (m.ok) p.resolve({ json: m.json, warnings: m.warnings });
      else if ('importError' in m) {
        const e = m.importError;
        p.reject(new ShapeblendImportError(e.code, e.message, { importer: e.importer, file: e.file, option: e.option }));
      } else {
        const err = new Error(m.internal.message);
        if (m.internal.stack) err.stack = m.internal.stack;
        p.reject(err);
      }
    });
    worker.on('error', (e: Error & { code?: string }) => {
      if (worker !== this.worker) return;
      const p = this.current;
      this.finish(true);
      if (!p) return;
      if (e.code === 'ERR_WORKER_OUT_OF_MEMORY') {
        p.reject(new ShapeblendImportError('morph-memory', `${p.task.where}: stopped: loading and blending ${p.task.from.shown} and ${p.task.to.shown} took more than the limit of ${WORKER_HEAP_MB} MB of memory`, { importer: p.task.importer, file: null, option: null }));
      } else p.reject(e);
    });
    worker.on('exit', (code) => {
      if (worker !== this.worker) return;
      const p = this.current;
      this.finish(true);
      p?.reject(new Error(`the morph's worker thread exited with code ${code}`));
    });
  }

  /** Posts the current task; its time is counted from here (the worker's start-up is not charged). */
  private send(): void {
    const p = this.current!;
    this.worker!.postMessage(p.task);
    if (p.seconds !== null) {
      this.timer = setTimeout(() => {
        this.finish(true);
        p.reject(new ShapeblendImportError('morph-timeout', `${p.task.where}: stopped after the time limit of ${p.seconds} s for loading and blending ${p.task.from.shown} and ${p.task.to.shown} (shapeblend({ timeout }))`, { importer: p.task.importer, file: null, option: null }));
      }, p.seconds * 1000);
    }
  }

  /** Ends the current task; `discard` terminates the worker (a fresh one starts for the next task). */
  private finish(discard: boolean): void {
    clearTimeout(this.timer);
    this.timer = undefined;
    this.current = null;
    if (discard && this.worker) {
      const w = this.worker;
      this.worker = null;
      this.ready = false;
      void w.terminate();
    } else this.worker?.unref();
    this.done();
  }
}

/** Workers and the tasks waiting for one. */
class BlendPool {
  private readonly slots: Slot[];
  private readonly queue: Pending[] = [];

  constructor(entry: URL, size: number) {
    this.slots = Array.from({ length: size }, () => new Slot(entry, () => this.pump()));
  }

  run(task: BlendTask, seconds: number | null): Promise<BlendTaskResult> {
    return new Promise((resolve, reject) => {
      this.queue.push({ task, seconds, resolve, reject });
      this.pump();
    });
  }

  private pump(): void {
    for (const slot of this.slots) {
      if (this.queue.length === 0) return;
      if (slot.idle) slot.run(this.queue.shift()!);
    }
  }
}

const WORKER_ENTRY = new URL('./morph-worker.js', import.meta.url);
let pool: BlendPool | null | undefined;

/**
 * Loads and blends a task in a worker thread, stopped after `seconds` (null: no limit).
 * @throws ShapeblendImportError `morph-timeout`, `morph-memory`, or the task's own error
 */
export function runBlendTask(task: BlendTask, seconds: number | null): Promise<BlendTaskResult> {
  if (pool === undefined) {
    const compiled = WORKER_ENTRY.protocol === 'file:' && existsSync(fileURLToPath(WORKER_ENTRY));
    pool = compiled ? new BlendPool(WORKER_ENTRY, Math.max(1, Math.min(4, availableParallelism() - 1))) : null;
  }
  if (pool === null) return blendTask(task);
  return pool.run(task, seconds);
}
