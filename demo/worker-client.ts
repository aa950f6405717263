// The page's side of the blend worker: one request in flight at a time, and only the latest
// wish queued behind it, so dragging a slider never piles up stale searches.

import type { BlendInsight, InsightOptions, InsightShape } from './blend-insight.js';
import type { WorkerRequest, WorkerResponse } from './blend-worker.js';
import type { TextRequest } from './text-insight.js';

/** What to blend: two outlines (no kind, as before text mode), or two words in fonts. */
export type BlendJob =
  | { readonly kind?: 'shapes'; readonly from: InsightShape; readonly to: InsightShape; readonly options: InsightOptions }
  | ({ readonly kind: 'text' } & TextRequest);

/** The message for a job: only what the worker reads, not what else the page's job carries. */
function requestOf(id: number, job: BlendJob): WorkerRequest {
  if (job.kind === 'text') return { id, kind: 'text', from: job.from, to: job.to, options: job.options, pairing: job.pairing, align: job.align };
  return { id, kind: 'shapes', from: job.from, to: job.to, options: job.options };
}

/**
 * Callbacks of the client, given back the job object that was requested (so it may carry
 * anything else the page needs). `onResult` only ever sees the answer to the latest job.
 */
export interface BlendClientEvents<J extends BlendJob> {
  onBusy(job: J): void;
  onResult(insight: BlendInsight, job: J, wallMs: number): void;
  onError(message: string, job: J): void;
}

export interface BlendClient<J extends BlendJob> {
  /** Asks for a blend; replaces any job that has not started yet. */
  request(job: J): void;
  readonly busy: boolean;
}

/** Starts the worker (a module worker, bundled by Vite). */
export function createBlendClient<J extends BlendJob>(events: BlendClientEvents<J>): BlendClient<J> {
  const worker = new Worker(new URL('./blend-worker.ts', import.meta.url), { type: 'module' });
  let nextId = 1;
  let inFlight: { id: number; job: J; started: number } | null = null;
  let pending: J | null = null;

  const send = (job: J) => {
    const id = nextId++;
    inFlight = { id, job, started: performance.now() };
    worker.postMessage(requestOf(id, job));
    events.onBusy(job);
  };

  worker.addEventListener('message', (e: MessageEvent<WorkerResponse>) => {
    const done = inFlight;
    if (!done || e.data.id !== done.id) return;
    inFlight = null;
    if (pending) {
      // A newer wish arrived while this one was computed: it wins, this answer is dropped.
      const job = pending;
      pending = null;
      send(job);
      return;
    }
    if (e.data.ok) events.onResult(e.data.insight, done.job, performance.now() - done.started);
    else events.onError(e.data.error, done.job);
  });
  worker.addEventListener('error', (e) => {
    const done = inFlight;
    inFlight = null;
    e.preventDefault();
    if (done) events.onError(`the blend worker failed: ${e.message || 'unknown error'}`, done.job);
  });

  return {
    request(job) {
      if (inFlight) pending = job;
      else send(job);
    },
    get busy() {
      return inFlight !== null;
    },
  };
}
