// Batch worker thread: runs the entries the main thread sends, one at a time. It says "ready"
// once loaded, so that a pair's time limit (--pair-timeout) does not count the thread's start.
// Reference: Node.js worker_threads (https://nodejs.org/api/worker_threads.html).

import { parentPort, workerData } from 'node:worker_threads';
import type { BatchJob } from './manifest.js';
import { runPair } from './run-pair.js';

/** Settings of the whole batch, passed as workerData. */
export interface WorkerSettings {
  readonly force: boolean;
  readonly debug: boolean;
}

const settings = workerData as WorkerSettings;
if (!parentPort) throw new Error('batch-worker.js runs as a worker thread');
const port = parentPort;
port.on('message', (job: BatchJob) => {
  void runPair(job, settings.force, settings.debug).then((r) => port.postMessage(r));
});
port.postMessage('ready');
