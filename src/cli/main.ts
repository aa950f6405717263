#!/usr/bin/env node
// The `shapeblend` executable (package.json "bin"): runs the CLI on the process's arguments.
// Reference: docs/design.md §10.4.

import { main } from './run-cli.js';

process.stdout.on('error', (e: NodeJS.ErrnoException) => {
  if (e.code === 'EPIPE') process.exit(0); // the reader went away (e.g. `| head`)
  throw e;
});

main(process.argv.slice(2)).then((code) => {
  process.exitCode = code;
});
