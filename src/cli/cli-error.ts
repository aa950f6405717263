// The CLI's typed errors and exit codes: usage mistakes, bad input, internal failures.
// Reference: docs/design.md §10.4 (exit codes 0 ok, 1 usage, 2 invalid input, 3 internal).

import { FormatError } from '../format/format-error.js';
import { SvgPathError } from '../svg/svg-path-error.js';

/** Process exit codes of every command. */
export const EXIT = { ok: 0, usage: 1, input: 2, internal: 3 } as const;

/** An error the CLI reports in one message, without a stack trace (unless --debug). */
export class CliError extends Error {
  /** Exit code the process ends with. */
  readonly exitCode: 1 | 2 | 3;
  /** Stable machine-readable reason, e.g. `svg-path-syntax`, `xml`, `font-no-glyph`. */
  readonly code: string;

  /**
   * @param exitCode 1 usage, 2 bad input, 3 internal
   * @param code stable reason, kebab-case
   * @param message full sentence naming the file and where in it
   */
  constructor(exitCode: 1 | 2 | 3, code: string, message: string, options?: ErrorOptions) {
    super(message, options);
    this.name = 'CliError';
    this.exitCode = exitCode;
    this.code = code;
  }
}

/** A mistake in the command line itself (exit code 1). */
export class UsageError extends CliError {
  constructor(message: string, options?: ErrorOptions) {
    super(1, 'usage', message, options);
    this.name = 'UsageError';
  }
}

/** Input that cannot be used: a missing file, bad SVG, bad path data, bad JSON (exit code 2). */
export class InputError extends CliError {
  constructor(code: string, message: string, options?: ErrorOptions) {
    super(2, code, message, options);
    this.name = 'InputError';
  }
}

/**
 * Turns an error from the core into an InputError that says where it happened.
 *
 * - SvgPathError → `svg-path-<code>`, with "<where>, offset N: …";
 * - FormatError → `format-<code>`, with "<where>: <JSON path>: …";
 * - a CliError passes through; anything else is returned unchanged (an internal failure).
 *
 * @param e the caught value
 * @param where e.g. `a.svg:4:3 <path id="p">, attribute d` or `--from-d`
 * @returns a new error, or `e` itself
 */
export function locateError(e: unknown, where: string): unknown {
  if (e instanceof CliError) return e;
  if (e instanceof SvgPathError) {
    return new InputError(`svg-path-${e.code}`, `${where}, offset ${e.offset}: ${e.message}`, { cause: e });
  }
  if (e instanceof FormatError) {
    return new InputError(`format-${e.code}`, `${where}: ${e.message}`, { cause: e });
  }
  return e;
}

/** Message of a failed system call on a file, e.g. "no such file". */
export function fileErrorReason(e: unknown): string {
  const code = (e as NodeJS.ErrnoException | undefined)?.code;
  switch (code) {
    case 'ENOENT': return 'no such file';
    case 'EACCES': case 'EPERM': return 'permission denied';
    case 'EISDIR': return 'is a directory';
    case 'ENOTDIR': return 'a part of the path is not a directory';
    case 'ENOSPC': return 'no space left on the device';
    case 'EROFS': return 'read-only file system';
    case 'EPIPE': return 'the reading end was closed';
    case 'ELOOP': return 'too many levels of symbolic links';
    case 'ENXIO': return 'no reader, or no such device';
    default: return (e as Error | undefined)?.message ?? String(e);
  }
}
