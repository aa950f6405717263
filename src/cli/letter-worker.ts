// Worker thread of `blend --jobs N` for texts: solves each letter pair it is sent (solveLetter)
// and answers with the solution or the error, until the main thread terminates it.
// Reference: src/cli/letter-pool.ts (the main thread's side).

import { parentPort } from 'node:worker_threads';
import { solveLetter } from '../text/blend-text.js';
import { replyOfError, type LetterReply, type LetterTask } from './letter-pool.js';

if (!parentPort) throw new Error('letter-worker.js runs as a worker thread');
const port = parentPort;
port.on('message', (task: LetterTask) => {
  let reply: LetterReply;
  try {
    reply = { ok: true, index: task.index, solved: solveLetter(task.job, task.options) };
  } catch (e) {
    reply = replyOfError(task.index, e);
  }
  port.postMessage(reply);
});
