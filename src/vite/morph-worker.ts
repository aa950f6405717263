// Worker thread of the plugin's blends: loads and blends each task it is sent, one at a time, and
// answers with the document's text or the error (a ShapeblendImportError's fields, or an
// unexpected error's message and stack). It stays up between tasks (the core loads once); the
// main thread terminates it when a task passes its time limit.
// Reference: Node.js worker_threads (https://nodejs.org/api/worker_threads.html); src/vite/blend-pool.ts.

import { parentPort } from 'node:worker_threads';
import { blendTask, type BlendTask } from './blend-task.js';
import { ShapeblendImportError } from './import-error.js';
import type { WorkerReply } from './blend-pool.js';

if (!parentPort) throw new Error('morph-worker.js runs as a worker thread');
const port = parentPort;
port.on('message', (task: BlendTask) => {
  blendTask(task).then(
    (r): WorkerReply => ({ ok: true, json: r.json, warnings: r.warnings }),
    (e: unknown): WorkerReply => {
      if (e instanceof ShapeblendImportError) return { ok: false, importError: { code: e.code, message: e.message, importer: e.importer, file: e.file, option: e.option } };
      const err = e instanceof Error ? e : new Error(String(e));
      return { ok: false, internal: { message: err.message, stack: err.stack } };
    },
  ).then((reply) => port.postMessage(reply));
});
port.postMessage('ready');
