// The two shape arguments of `blend` (and the one of `outline`): positionals or raw path data flags.
// Reference: src/cli/input/load-input.ts (what an input can be).

import type { FillRule } from '../shape/types.js';
import { UsageError } from './cli-error.js';
import { readStdin } from './io.js';
import { loadInput, parseInputSpec, type LoadedInput } from './input/load-input.js';

/** One input as written on the command line: a positional, or the value of a path data flag. */
export type InputArg = { readonly arg: string } | { readonly d: string; readonly flag: string };

/**
 * Loads the inputs, reading stdin at most once (`stdin`: how; by default process.stdin, bounded).
 * @throws UsageError when two inputs both ask for stdin; InputError from loading
 */
export async function loadInputArgs(args: readonly InputArg[], fillRule: FillRule, stdin: () => Promise<string> = readStdin): Promise<LoadedInput[]> {
  const stdinUsers = args.filter(isStdin);
  if (stdinUsers.length > 1) throw new UsageError('only one input can be read from stdin ("-")');
  const out: LoadedInput[] = [];
  for (const a of args) {
    if ('arg' in a) {
      out.push(await loadInput(parseInputSpec(a.arg), a.arg, stdin));
    } else {
      const d = a.d === '-' ? await stdin() : a.d;
      out.push(await loadInput({ kind: 'path-data', d, label: a.d === '-' ? `${a.flag} (stdin)` : a.flag, fillRule }, a.flag, stdin));
    }
  }
  return out;
}

function isStdin(a: InputArg): boolean {
  return 'arg' in a ? a.arg === '-' : a.d === '-';
}

/** Whether any of the inputs is read from stdin. */
export function usesStdin(args: readonly InputArg[]): boolean {
  return args.some(isStdin);
}
