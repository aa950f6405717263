// What a dev server's URL may cost (issue 25, item 8): a URL that no module of the project imports
// may not ask for costlier options than DEV_QUERY_BOUNDS (the plugin's own options raise them; an
// import in the project's code is not bounded), and the cache stays within its bounds in entries
// and bytes however many distinct queries arrive, evicting the least recently used.
import { existsSync, readdirSync, statSync, utimesSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import type { ViteDevServer } from 'vite';
import { afterAll, describe, expect, test } from 'vitest';
import { pruneCache } from '../../src/vite/cache.js';
import shapeblend, { type ShapeblendPluginOptions } from '../../src/vite/index.js';
import { DEV_QUERY_BOUNDS, stats } from '../../src/vite/morph.js';
import { icons, rejection, removeTemps, tempDir, writeProject, middlewareServer } from './helpers.js';

const servers: ViteDevServer[] = [];
afterAll(async () => {
  await Promise.all(servers.map((s) => s.close()));
  removeTemps();
});

/** A dev server (middleware mode) of a project with cat.svg, dog.svg and `main.js`. */
async function devServer(config: ShapeblendPluginOptions, main = 'export {};\n'): Promise<{ server: ViteDevServer; root: string }> {
  const root = tempDir('bounds');
  writeProject(root, { 'cat.svg': { copy: join(icons, 'heart.svg') }, 'dog.svg': { copy: join(icons, 'star-fill.svg') }, 'main.js': main });
  const server = await middlewareServer(root, shapeblend(config));
  servers.push(server);
  return { server, root };
}

describe('costly query options in a dev URL that no module imports', () => {
  test('softKnots=0.002&maxRun=8 (2 s of blending) and more than 8 anchors are refused as costly-query, before anything is blended', async () => {
    const { server } = await devServer({ cacheDir: false });
    const before = stats.blends;
    let e = await rejection(server.transformRequest('/cat.svg?to=./dog.svg&softKnots=0.002&maxRun=8&morph'));
    expect(e.code).toBe('costly-query');
    expect(e.option).toBe('softKnots');
    expect(e.message).toContain(`query option "softKnots": 0.002 is below ${DEV_QUERY_BOUNDS.minSoftKnots}, more work than a dev server's URL that no module imports may ask for`);
    e = await rejection(server.transformRequest('/cat.svg?to=./dog.svg&max-run=8&morph'));
    expect([e.code, e.option]).toEqual(['costly-query', 'max-run']);
    expect(e.message).toContain('8 is above 4');
    const anchors = Array.from({ length: 9 }, (_, i) => `anchor=${i},0:${i},0`).join('&');
    e = await rejection(server.transformRequest(`/cat.svg?to=./dog.svg&${anchors}&morph`));
    expect([e.code, e.option]).toEqual(['costly-query', 'anchor']);
    expect(stats.blends).toBe(before);
  });

  test('the same options imported by the project\'s code, or within the plugin\'s own options, are blended', async () => {
    // maxRun 8 without soft knots is refused in a URL but cheap to blend.
    const spec = './cat.svg?to=./dog.svg&maxRun=8&softKnots=0&no-guard&morph';
    const { server } = await devServer({ cacheDir: false }, `import doc from '${spec}';\nexport default doc;\n`);
    const main = await server.transformRequest('/main.js');
    const url = /from\s+"([^"]+)"/.exec(main!.code)![1];
    expect((await server.transformRequest(url))?.code).toMatch(/^export default/);

    const configured = await devServer({ cacheDir: false, options: { maxRun: 8 } });
    expect((await configured.server.transformRequest('/cat.svg?to=./dog.svg&maxRun=8&softKnots=0&no-guard&morph'))?.code).toMatch(/^export default/);
  });
});

describe('the cache is bounded', () => {
  const entries = (dir: string) => readdirSync(dir).filter((n) => n.endsWith('.json'));

  test('after 6 distinct queries with cacheLimit { entries: 3 } the cache holds 3 entries, the newest', async () => {
    const { server, root } = await devServer({ cacheDir: 'cache', cacheLimit: { entries: 3 } });
    const dir = join(root, 'cache');
    const seen: string[][] = [];
    for (let i = 1; i <= 6; i++) {
      await server.transformRequest(`/cat.svg?to=./dog.svg&softKnots=0&no-guard&stretch=${i}&morph`);
      seen.push(entries(dir));
    }
    expect(seen.map((s) => s.length)).toEqual([1, 2, 3, 3, 3, 3]);
    // The newest entry (just written) is always kept.
    const newest = seen[5].find((n) => !seen[4].includes(n));
    expect(newest).toBeDefined();
  });

  test('cacheLimit { bytes } bounds the bytes of all entries together', async () => {
    const { server, root } = await devServer({ cacheDir: 'cache', cacheLimit: { bytes: 1 } });
    await server.transformRequest('/cat.svg?to=./dog.svg&softKnots=0&no-guard&morph');
    // A document larger than the whole cache is not stored.
    expect(existsSync(join(root, 'cache')) ? entries(join(root, 'cache')) : []).toEqual([]);
    const size = (await devServer({ cacheDir: 'cache' }));
    await size.server.transformRequest('/cat.svg?to=./dog.svg&softKnots=0&no-guard&morph');
    const bytes = statSync(join(size.root, 'cache', entries(join(size.root, 'cache'))[0])).size;
    const limited = await devServer({ cacheDir: 'cache', cacheLimit: { bytes: Math.floor(bytes * 2.5) } });
    for (let i = 1; i <= 5; i++) await limited.server.transformRequest(`/cat.svg?to=./dog.svg&softKnots=0&no-guard&travel=${i / 10}&morph`);
    const dir = join(limited.root, 'cache');
    const total = entries(dir).reduce((sum, n) => sum + statSync(join(dir, n)).size, 0);
    expect(total).toBeLessThanOrEqual(Math.floor(bytes * 2.5));
    expect(entries(dir).length).toBeGreaterThanOrEqual(1);
  });

  test('eviction takes the least recently used first, keeps the entry just written, and removes stale temporaries of its own naming only', () => {
    const dir = tempDir('prune');
    const key = (c: string) => c.repeat(64);
    const at = (name: string, minutesAgo: number) => {
      writeFileSync(join(dir, name), '{}');
      const t = new Date(Date.now() - minutesAgo * 60_000);
      utimesSync(join(dir, name), t, t);
    };
    at(`${key('a')}.json`, 50); // least recently used
    at(`${key('b')}.json`, 10);
    at(`${key('c')}.json`, 40);
    at(`${key('d')}.json`, 90); // just written, whatever its time says
    at(`${key('e')}.json.123.0badc0de.tmp`, 120); // a killed build's temporary
    at(`${key('f')}.json.123.0badc0de.tmp`, 1); // another build's temporary, still being written
    at('notes.txt', 500);
    pruneCache(dir, { entries: 2, bytes: 1_000_000 }, key('d'));
    expect(readdirSync(dir).sort()).toEqual([`${key('b')}.json`, `${key('d')}.json`, `${key('f')}.json.123.0badc0de.tmp`, 'notes.txt']);
  });
});

describe('a cache read counts as a use', () => {
  test('readCached moves the entry\'s modification time to now, so that eviction keeps it over older ones', async () => {
    const { readCached, writeCached } = await import('../../src/vite/cache.js');
    const dir = tempDir('touch');
    const key = '1'.repeat(64);
    expect(writeCached(dir, key, '{"a":1}')).toBeNull();
    const old = new Date(Date.now() - 3_600_000);
    utimesSync(join(dir, `${key}.json`), old, old);
    expect(readCached(dir, key)).toBe('{"a":1}');
    expect(statSync(join(dir, `${key}.json`)).mtimeMs).toBeGreaterThan(old.getTime() + 1_000_000);
  });
});
