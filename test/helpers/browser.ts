// Browser tests drive Debian's Chromium through playwright-core. On a machine without it, a
// newcomer's `npm test` must still pass: those suites are skipped (scripts/run-tests.mjs prints
// a one-line notice naming the install command). With CI set they are required: a missing
// Chromium then fails them with a message that says so.
import { existsSync } from 'node:fs';
import { describe } from 'vitest';

/** Debian's Chromium; SHAPEBLEND_CHROMIUM overrides it (pointing it at a missing file shows the skip). */
export const CHROMIUM = process.env.SHAPEBLEND_CHROMIUM || '/usr/bin/chromium';
export const CHROMIUM_ARGS = ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'];
export const INSTALL_CHROMIUM = 'apt-get install -y chromium';

/** True when the browser suites run: Chromium is there, or CI requires them (and then fails without it). */
export const browserTestsRun: boolean = existsSync(CHROMIUM) || !!process.env.CI;

/** `describe` for a suite that needs Chromium; `describe.skip` where it is missing outside CI. */
export const describeBrowser: typeof describe = browserTestsRun ? describe : (describe.skip as typeof describe);

/** Throws the error a required but missing Chromium gives (call first in a browser suite's setup). */
export function requireChromium(what: string): void {
  if (!existsSync(CHROMIUM)) throw new Error(`${what} needs Chromium at ${CHROMIUM} (${INSTALL_CHROMIUM}); it is missing`);
}
