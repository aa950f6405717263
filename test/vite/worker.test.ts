// The dev server's blends run off its event loop, with a time limit (issue 25, item 8): the plugin
// as the package ships it (src compiled, see compiled.ts) blends in a worker thread, so a costly
// morph leaves Vite answering other requests, and a morph past `timeout` fails as morph-timeout.
import { createServer as createHttpServer, get, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import { join } from 'node:path';
import { createServer, type ViteDevServer } from 'vite';
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { compiledPlugin } from './compiled.js';
import { icons, removeTemps, tempDir, writeProject } from './helpers.js';

/** GET `path`: status, body, and when it ended (performance.now()). */
function request(port: number, path: string): Promise<{ status: number; body: string; at: number }> {
  return new Promise((resolve, reject) => {
    get({ host: '127.0.0.1', port, path }, (res) => {
      let body = '';
      res.setEncoding('utf8');
      res.on('data', (c: string) => (body += c));
      res.on('end', () => resolve({ status: res.statusCode ?? 0, body, at: performance.now() }));
    }).on('error', reject);
  });
}

describe('the dev server blends in a worker thread', () => {
  let compiled: Awaited<ReturnType<typeof compiledPlugin>> | undefined;
  let vite: ViteDevServer | undefined;
  let http: Server | undefined;
  let port = 0;
  beforeAll(async () => {
    compiled = await compiledPlugin();
    const root = tempDir('worker');
    writeProject(root, {
      'index.html': '<!doctype html><title>page</title><p>page</p>\n',
      'lock.svg': { copy: join(icons, 'lock.svg') },
      'bell.svg': { copy: join(icons, 'bell.svg') },
    });
    vite = await createServer({
      root,
      configFile: false,
      logLevel: 'silent',
      appType: 'spa',
      cacheDir: join(root, 'node_modules/.vite'),
      optimizeDeps: { noDiscovery: true, include: [] },
      server: { middlewareMode: true, hmr: false, ws: false },
      // The costly options are the configuration's (the project's own): a URL may use them.
      plugins: [compiled.plugin.default({ cacheDir: false, options: { softKnots: 0.002, maxRun: 8 }, timeout: 0.6 })],
    });
    http = createHttpServer(vite.middlewares);
    await new Promise<void>((r) => http!.listen(0, '127.0.0.1', r));
    port = (http.address() as AddressInfo).port;
    // The core loads once in this thread (options are checked here) and once in the worker.
    const warm = await request(port, '/lock.svg?to=./bell.svg&softKnots=0&no-guard&import&morph');
    expect(warm.status, warm.body.slice(0, 300)).toBe(200);
    expect((await request(port, '/index.html')).status).toBe(200);
  });
  afterAll(async () => {
    await new Promise((r) => http?.close(r));
    await vite?.close();
    compiled?.remove();
    removeTemps();
  });

  test('a costly blend does not block a concurrent request: /index.html is answered while the morph is still blending', async () => {
    const started = performance.now();
    let morphDone = Number.POSITIVE_INFINITY;
    const morph = request(port, '/lock.svg?to=./bell.svg&import&morph').then((r) => ((morphDone = r.at), r));
    // Well inside the blend (it takes 1–2 s at these options, stopped at 0.6 s; in the event loop it would hold
    // every other request until it ended).
    await new Promise((r) => setTimeout(r, 150));
    const page = await request(port, '/index.html');
    const stillBlending = morphDone === Number.POSITIVE_INFINITY;
    const m = await morph;
    console.log(`index.html answered ${(page.at - started - 150).toFixed(0)} ms after it was asked; the morph ended after ${(m.at - started).toFixed(0)} ms (status ${m.status})`);
    expect(page.status).toBe(200);
    expect(page.body).toContain('<p>page</p>');
    expect(stillBlending, 'the page was answered before the morph ended').toBe(true);
    expect(page.at).toBeLessThan(m.at);
  });

  test('a blend past its time limit fails as morph-timeout naming the limit', async () => {
    let error: (Error & { code?: string }) | undefined;
    await vite!.transformRequest('/lock.svg?to=./bell.svg&stretch=2&morph').catch((e: Error) => (error = e));
    expect(error?.code).toBe('morph-timeout');
    expect(error?.message).toContain('stopped after the time limit of 0.6 s for loading and blending lock.svg and bell.svg (shapeblend({ timeout }))');
  });

  test('after a timed-out blend (its worker terminated) the next morph blends in a fresh worker', async () => {
    const next = await vite!.transformRequest('/lock.svg?to=./bell.svg&softKnots=0&no-guard&stretch=3&morph');
    expect(next?.code).toMatch(/^export default/);
  });
});
