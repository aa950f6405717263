// The CLI program: dispatches to a command, reports errors with exit codes.
// Reference: docs/design.md §10.4 (a thin shell over the public API; exit codes 0/1/2/3).

import { CliError, EXIT, UsageError } from './cli-error.js';
import type { Command, CommandContext } from './command.js';
import { COMMANDS, printUsage, VERSION } from './usage.js';

/** Loads a command's module on demand (a `--version` does not pay for opentype.js). */
const LOADERS: Record<(typeof COMMANDS)[number], () => Promise<Command>> = {
  blend: async () => (await import('./commands/blend.js')).runBlend,
  batch: async () => (await import('./commands/batch.js')).runBatch,
  inspect: async () => (await import('./commands/inspect.js')).runInspect,
  render: async () => (await import('./commands/render.js')).runRender,
  outline: async () => (await import('./commands/outline.js')).runOutline,
  export: async () => (await import('./commands/export.js')).runExport,
};

/**
 * Runs the CLI on `argv` (without node and the script) and returns the exit code.
 * Never throws: every error is printed on stderr, with its stack only under --debug.
 */
export async function main(argv: readonly string[]): Promise<number> {
  const debug = argv.includes('--debug');
  const quiet = argv.includes('--quiet');
  const ctx: CommandContext = {
    debug,
    warn: (m) => { if (!quiet) process.stderr.write(`shapeblend: warning: ${m}\n`); },
    note: (m) => { process.stderr.write(`${m}\n`); },
  };
  try {
    const [first, ...rest] = argv;
    if (first === undefined) {
      printUsage();
      return EXIT.usage;
    }
    if (first === '--version' || first === '-v' || first === '-V') {
      process.stdout.write(`shapeblend ${VERSION}\n`);
      return EXIT.ok;
    }
    if (first === '--help' || first === '-h') {
      printUsage();
      return EXIT.ok;
    }
    if (first === 'help') {
      const topic = rest[0];
      if (topic !== undefined && !(COMMANDS as readonly string[]).includes(topic)) throw new UsageError(`no command "${topic}" (commands: ${COMMANDS.join(', ')})`);
      printUsage(topic);
      return EXIT.ok;
    }
    if (!(COMMANDS as readonly string[]).includes(first)) {
      throw new UsageError(first.startsWith('-')
        ? `expected a command before ${first} (commands: ${COMMANDS.join(', ')}; see "shapeblend --help")`
        : `no command "${first}" (commands: ${COMMANDS.join(', ')}; see "shapeblend --help")`);
    }
    const command = await LOADERS[first as (typeof COMMANDS)[number]]();
    return await command(rest, ctx);
  } catch (e) {
    return report(e, debug);
  }
}

/** Prints an error and returns its exit code. */
export function report(e: unknown, debug: boolean): number {
  if (e instanceof CliError) {
    const label = e.exitCode === EXIT.usage ? 'usage error' : `error [${e.code}]`;
    process.stderr.write(`shapeblend: ${label}: ${e.message}\n`);
    if (debug && e.stack) process.stderr.write(`${stackOf(e)}\n`);
    return e.exitCode;
  }
  const err = e instanceof Error ? e : new Error(String(e));
  process.stderr.write(`shapeblend: internal error: ${err.message}\n`);
  process.stderr.write(debug ? `${stackOf(err)}\n` : 'This is a bug in shapeblend; run again with --debug for the stack trace and report it.\n');
  return EXIT.internal;
}

function stackOf(e: Error): string {
  let s = e.stack ?? String(e);
  let cause = (e as { cause?: unknown }).cause;
  while (cause instanceof Error) {
    s += `\nCaused by: ${cause.stack ?? cause.message}`;
    cause = (cause as { cause?: unknown }).cause;
  }
  return s;
}
