// What every CLI command gets and returns, and argument parsing shared by the commands.
// Reference: Node.js, util.parseArgs (https://nodejs.org/api/util.html#utilparseargsconfig).

import { parseArgs, type ParseArgsConfig } from 'node:util';
import { UsageError } from './cli-error.js';

/** Services of the running program, handed to each command. */
export interface CommandContext {
  /** Prints a warning on stderr (unless --quiet). */
  warn(message: string): void;
  /** Prints a line of information on stderr (progress, summaries that are not the output). */
  note(message: string): void;
  /** Whether --debug was given. */
  readonly debug: boolean;
}

/** A command: runs with its own arguments (after the command name) and returns an exit code. */
export type Command = (argv: readonly string[], ctx: CommandContext) => Promise<number>;

/** Flags every command accepts. */
export const COMMON_FLAGS = {
  help: { type: 'boolean', short: 'h' },
  quiet: { type: 'boolean' },
  debug: { type: 'boolean' },
} as const;

/** Flag values by long name, and the positionals. */
export interface ParsedArgs {
  readonly values: Readonly<Record<string, string | boolean | string[] | undefined>>;
  readonly positionals: readonly string[];
}

/**
 * `parseArgs` in strict mode with positionals; its errors become UsageErrors that point to the
 * command's --help.
 */
export function parseCommandArgs(
  command: string, argv: readonly string[], options: NonNullable<ParseArgsConfig['options']>,
): ParsedArgs {
  try {
    const r = parseArgs({ args: [...argv], options: { ...COMMON_FLAGS, ...options }, allowPositionals: true, strict: true });
    return { values: r.values as ParsedArgs['values'], positionals: r.positionals };
  } catch (e) {
    const msg = (e as Error).message.replace(/\s+/g, ' ').trim();
    throw new UsageError(`${msg} (see "shapeblend ${command} --help")`, { cause: e });
  }
}

/**
 * An integer flag value within [min, max].
 * @throws UsageError
 */
export function integerFlag(name: string, value: string | undefined, fallback: number, min: number, max: number): number {
  if (value === undefined) return fallback;
  const n = /^\s*\d+\s*$/.test(value) ? Number(value) : NaN;
  if (!Number.isInteger(n) || n < min || n > max) throw new UsageError(`--${name} "${value}": expected an integer from ${min} to ${max}`);
  return n;
}

/**
 * A positive number flag value.
 * @throws UsageError
 */
export function positiveFlag(name: string, value: string | undefined, fallback: number): number {
  if (value === undefined) return fallback;
  const n = /^\s*(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?\s*$/.test(value) ? Number(value) : NaN;
  if (!(n > 0) || !Number.isFinite(n)) throw new UsageError(`--${name} "${value}": expected a positive number`);
  return n;
}

/** A string flag's value (the last one if repeated). */
export function stringFlag(values: ParsedArgs['values'], name: string): string | undefined {
  const v = values[name];
  if (Array.isArray(v)) return v[v.length - 1];
  return typeof v === 'string' ? v : undefined;
}

/**
 * The one positional argument of a command that takes exactly one file (inspect, render, batch).
 * @throws UsageError naming what is missing or superfluous
 */
export function onePositional(command: string, positionals: readonly string[], noun: string): string {
  if (positionals.length !== 1) {
    throw new UsageError(positionals.length === 0 ? `missing ${noun} (see "shapeblend ${command} --help")` : `unexpected argument "${positionals[1]}" (${command} takes one ${noun})`);
  }
  return positionals[0];
}

/** Longest time limit in seconds (setTimeout's largest delay, 2^31 − 1 ms, about 24 days). */
const MAX_SECONDS = Math.floor((2 ** 31 - 1) / 1000);

/**
 * A time limit in seconds, or undefined when the flag is not given.
 * @throws UsageError unless a positive number of seconds up to about 24 days
 */
export function secondsFlag(name: string, value: string | undefined): number | undefined {
  if (value === undefined) return undefined;
  const s = positiveFlag(name, value, 0);
  if (s > MAX_SECONDS) throw new UsageError(`--${name} "${value}": at most ${MAX_SECONDS} seconds`);
  return s;
}
