// Worker thread of `blend --pair-timeout`: reads the two inputs it is sent and blends them, so
// that the main thread can stop it when the time limit passes.
// Reference: Node.js worker_threads (https://nodejs.org/api/worker_threads.html);
// src/cli/timed-blend.ts (the main thread's side).

import { parentPort } from 'node:worker_threads';
import { CliError } from './cli-error.js';
import { loadAndBlend, type BlendReply, type BlendTask } from './timed-blend.js';

if (!parentPort) throw new Error('blend-worker.js runs as a worker thread');
const port = parentPort;
port.once('message', (task: BlendTask) => {
  // The main thread has read stdin (charged to the limit): the worker gets its text.
  const stdin = () => (task.stdin === null ? Promise.reject(new Error('no stdin in the worker')) : Promise.resolve(task.stdin));
  const warn = (warnings: readonly string[]) => port.postMessage({ warnings } satisfies BlendReply);
  void loadAndBlend(task.args, task.fillRule, task.options, task.rawCoordinates, warn, stdin, task.text).then(
    (result): BlendReply => ({ ok: true, result }),
    (e: unknown): BlendReply => {
      const err = e instanceof Error ? e : new Error(String(e));
      return {
        ok: false, exitCode: e instanceof CliError ? e.exitCode : 3, code: e instanceof CliError ? e.code : 'internal',
        message: err.message, stack: err.stack,
      };
    },
  ).then((reply) => port.postMessage(reply));
});
port.postMessage('ready');
