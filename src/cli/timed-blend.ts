// `--pair-timeout`: reading and blending a pair with a time limit. Both run in a worker thread
// that is terminated when the limit passes (loading and blend() are synchronous: only another
// thread can stop them); stdin, read on the main thread's event loop, is charged to the same limit.
// The worker never blocks in a system call (read-input-file.ts refuses FIFOs and devices before
// opening them for good; the SVG normaliser reads no file), so terminating it always ends it.
// Reference: Node.js worker_threads, Worker#terminate (https://nodejs.org/api/worker_threads.html).

import { Worker } from 'node:worker_threads';
import type { BlendOptions } from '../blend/blend-options.js';
import type { BlendDocumentV1 } from '../format/types.js';
import type { FillRule } from '../shape/types.js';
import { blendInputs, type TextChoices } from './blend-inputs.js';
import { CliError } from './cli-error.js';
import type { LoadedInput } from './input/load-input.js';
import { type InputArg, loadInputArgs, usesStdin } from './input-args.js';
import { readStdin } from './io.js';

/** What the worker is sent (structured-cloneable). */
export interface BlendTask {
  readonly args: readonly InputArg[];
  /** Standard input, already read, when an argument is "-". */
  readonly stdin: string | null;
  readonly fillRule: FillRule;
  readonly options: BlendOptions;
  readonly rawCoordinates: boolean;
  /** How two texts' letters pair and line up (--pairing, --align). */
  readonly text: TextChoices;
}

/** What a loaded input is to the caller once blended: its name and frame (the shape stays in the worker). */
export type InputSummary = Pick<LoadedInput, 'label' | 'viewBox'>;

/** A pair read and blended. */
export interface TimedBlendResult {
  readonly doc: BlendDocumentV1;
  readonly from: InputSummary;
  readonly to: InputSummary;
}

/** What the worker answers. */
export type BlendReply =
  | { readonly warnings: readonly string[] }
  | { readonly ok: true; readonly result: TimedBlendResult }
  | { readonly ok: false; readonly exitCode: 1 | 2 | 3; readonly code: string; readonly message: string; readonly stack?: string };

/** The message of a pair stopped by its time limit (batch and blend say the same). */
export function timeoutMessage(from: string, to: string, seconds: number): string {
  return `${from} → ${to}: stopped after the time limit of ${seconds} s (--pair-timeout)`;
}

/** How a command-line input is named before it is loaded (as its label will be). */
function argName(a: InputArg): string {
  return 'arg' in a ? (a.arg === '-' ? '<stdin>' : a.arg) : a.d === '-' ? `${a.flag} (stdin)` : a.flag;
}

/**
 * Loads and blends a pair in this thread (no time limit).
 * @param warn gets the inputs' warnings once they are loaded, before the blend (which may fail)
 */
export async function loadAndBlend(
  args: readonly InputArg[], fillRule: FillRule, options: BlendOptions, rawCoordinates: boolean,
  warn: (warnings: readonly string[]) => void, stdin: () => Promise<string> = readStdin, text: TextChoices = {},
): Promise<TimedBlendResult> {
  const [from, to] = await loadInputArgs(args, fillRule, stdin);
  warn([...from.warnings, ...to.warnings]);
  return { doc: blendInputs(from, to, options, rawCoordinates, text), from: summary(from), to: summary(to) };
}

function summary(input: LoadedInput): InputSummary {
  return { label: input.label, viewBox: input.viewBox };
}

/**
 * Reads the two inputs and blends them: in this thread when `seconds` is undefined, else in a
 * worker thread stopped after `seconds`. The limit covers reading stdin (from the start), then
 * loading the files and blending (counted from when the worker is ready, so its start-up is not
 * charged).
 * @param warn called with each warning of the inputs once they are loaded
 * @throws CliError exit 2 `pair-timeout` naming the pair and the limit; what loading and blendInputs throw
 */
export async function timedBlend(
  args: readonly InputArg[], fillRule: FillRule, options: BlendOptions, rawCoordinates: boolean, seconds: number | undefined,
  warn: (message: string) => void, text: TextChoices = {},
): Promise<TimedBlendResult> {
  const warnAll = (ws: readonly string[]) => { for (const w of ws) warn(w); };
  if (seconds === undefined) return loadAndBlend(args, fillRule, options, rawCoordinates, warnAll, readStdin, text);
  const [fromName, toName] = args.map(argName);
  const timeout = () => new CliError(2, 'pair-timeout', timeoutMessage(fromName, toName, seconds));
  const started = Date.now();
  let stdin: string | null = null;
  if (usesStdin(args)) {
    let timer: NodeJS.Timeout | undefined;
    try {
      stdin = await Promise.race([
        readStdin(),
        new Promise<never>((_, reject) => { timer = setTimeout(() => reject(timeout()), seconds * 1000); }),
      ]);
    } catch (e) {
      // A writer that never finishes must not keep the process alive.
      if ((e as CliError).code === 'pair-timeout') process.stdin.destroy();
      throw e;
    } finally {
      clearTimeout(timer);
    }
  }
  const left = Math.max(0, seconds * 1000 - (Date.now() - started));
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
        timer = setTimeout(() => settle(() => reject(timeout())), left);
        worker.postMessage({ args, stdin, fillRule, options, rawCoordinates, text } satisfies BlendTask);
      } else if ('warnings' in m) {
        warnAll(m.warnings);
      } else if (m.ok) {
        settle(() => resolve(m.result));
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
