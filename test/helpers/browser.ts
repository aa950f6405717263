// Browser tests drive Debian's Chromium through playwright-core. On a machine without it, a
// newcomer's `npm test` must still pass: those suites are skipped (scripts/run-tests.mjs prints
// a one-line notice naming the install command). With CI set they are required: a missing
// Chromium then fails them with a message that says so. Also what every browser suite needs:
// a built page served from a folder, and a record of what went wrong in it.
import { existsSync, readFileSync, statSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import { extname, resolve, sep } from 'node:path';
import type { Page } from 'playwright-core';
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

const CONTENT_TYPES: Record<string, string> = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript; charset=utf-8', '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8', '.json': 'application/json', '.svg': 'image/svg+xml', '.png': 'image/png', '.wasm': 'application/wasm',
};

/** A folder served over HTTP on 127.0.0.1 (see {@link serveFolder}). */
export interface ServedFolder {
  readonly server: Server;
  /** `http://127.0.0.1:PORT/` */
  readonly url: string;
  close(): Promise<void>;
}

/**
 * Serves the files of `dir` on 127.0.0.1 at a free port, as a built page needs them: GET of a
 * file (`/` is index.html); anything else, a folder, or a path leading out of `dir` is 404.
 */
export async function serveFolder(dir: string): Promise<ServedFolder> {
  const root = resolve(dir);
  const server = createServer((req, res) => {
    const path = decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname);
    const file = resolve(root, `.${path === '/' ? '/index.html' : path}`);
    if (!file.startsWith(root + sep) || !existsSync(file) || !statSync(file).isFile()) {
      res.writeHead(404).end('not found');
      return;
    }
    res.writeHead(200, { 'content-type': CONTENT_TYPES[extname(file)] ?? 'application/octet-stream' }).end(readFileSync(file));
  });
  await new Promise<void>((ok) => server.listen(0, '127.0.0.1', ok));
  const { port } = server.address() as AddressInfo;
  return { server, url: `http://127.0.0.1:${port}/`, close: () => new Promise<void>((ok) => server.close(() => ok())) };
}

/**
 * Records in `into` what goes wrong in a page: console errors (and warnings, if asked),
 * uncaught errors, failed requests; a suite then expects the list to stay empty.
 */
export function recordPageProblems(page: Page, into: string[], options: { warnings?: boolean; requests?: boolean } = {}): void {
  page.on('console', (m) => {
    if (m.type() === 'error' || (options.warnings && m.type() === 'warning')) into.push(`console ${m.type()}: ${m.text()}`);
  });
  page.on('pageerror', (e) => into.push(`page: ${e.message}`));
  if (options.requests !== false) page.on('requestfailed', (r) => into.push(`request failed: ${r.url()}`));
}

/** Fraction of a PNG's pixels that differ from its most common colour (decoded in the page). */
export async function inkFraction(page: Page, png: Buffer): Promise<number> {
  return page.evaluate(async (b64) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.naturalWidth;
    c.height = img.naturalHeight;
    const g = c.getContext('2d')!;
    g.drawImage(img, 0, 0);
    const { data } = g.getImageData(0, 0, c.width, c.height);
    const counts = new Map<number, number>();
    for (let i = 0; i < data.length; i += 4) {
      const key = (data[i] << 16) | (data[i + 1] << 8) | data[i + 2];
      counts.set(key, (counts.get(key) ?? 0) + 1);
    }
    let bg = 0, most = -1;
    for (const [k, n] of counts) if (n > most) [bg, most] = [k, n];
    const br = bg >> 16, bgG = (bg >> 8) & 255, bb = bg & 255;
    let ink = 0;
    for (let i = 0; i < data.length; i += 4) {
      if (Math.abs(data[i] - br) + Math.abs(data[i + 1] - bgG) + Math.abs(data[i + 2] - bb) > 48) ink++;
    }
    return ink / (data.length / 4);
  }, png.toString('base64'));
}
