// Worker thread of `blend --pair-timeout`: blends the two loaded inputs it is sent, so that the
// main thread can stop it when the time limit passes.
// Reference: Node.js worker_threads (https://nodejs.org/api/worker_threads.html);
// src/cli/timed-blend.ts (the main thread's side).

import { parentPort } from 'node:worker_threads';
import { blendInputs } from './blend-inputs.js';
import { CliError } from './cli-error.js';
import type { BlendReply, BlendTask } from './timed-blend.js';

if (!parentPort) throw new Error('blend-worker.js runs as a worker thread');
const port = parentPort;
port.once('message', (task: BlendTask) => {
  let reply: BlendReply;
  try {
    reply = { ok: true, doc: blendInputs(task.from, task.to, task.options, task.rawCoordinates) };
  } catch (e) {
    const err = e instanceof Error ? e : new Error(String(e));
    reply = {
      ok: false, exitCode: e instanceof CliError ? e.exitCode : 3, code: e instanceof CliError ? e.code : 'internal',
      message: err.message, stack: err.stack,
    };
  }
  port.postMessage(reply);
});
port.postMessage('ready');
