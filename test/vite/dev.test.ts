// shapeblend/vite in Vite's dev server: the morph module is served from its URL (which names both
// inputs, so it loads without its importer), its module graph imports both files, and editing the
// target re-runs the morph: the next request gives the document of the edited file.
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import type { ViteDevServer } from 'vite';
import { afterAll, beforeAll, describe, expect, test, vi } from 'vitest';
import type { BlendDocumentV1 } from '../../src/format/types.js';
import shapeblend from '../../src/vite/index.js';
import { stats } from '../../src/vite/morph.js';
import { cliBlend, icons, removeTemps, tempDir, writeProject, middlewareServer } from './helpers.js';

/** The document a served morph module holds (its code is `export default JSON.parse("…")`). */
function docOf(code: string): BlendDocumentV1 {
  const m = /JSON\.parse\(("(?:[^"\\]|\\.)*")\)/.exec(code);
  if (!m) throw new Error(`not a morph module: ${code.slice(0, 200)}`);
  return JSON.parse(JSON.parse(m[1]) as string) as BlendDocumentV1;
}

describe('the dev server', () => {
  let server: ViteDevServer | undefined;
  let root = '';
  beforeAll(async () => {
    root = tempDir('dev');
    writeProject(root, {
      'cat.svg': { copy: join(icons, 'heart.svg') },
      'dog.svg': { copy: join(icons, 'star-fill.svg') },
      'main.js': "import doc from './cat.svg?to=./dog.svg&travel=1&morph';\nexport default doc;\n",
    });
    server = await middlewareServer(root, shapeblend({ cacheDir: false }));
  });
  afterAll(async () => {
    await server?.close();
    removeTemps();
  });

  test('serves the morph, imports both files in the module graph, and re-runs the morph when the target is edited', async () => {
    const s = server!;
    const main = await s.transformRequest('/main.js');
    const url = /from\s+"([^"]+)"/.exec(main!.code)?.[1];
    expect(url, main!.code).toMatch(/^\/cat\.svg\?.*morph/);
    const first = docOf((await s.transformRequest(url!))!.code);
    expect(first).toEqual(cliBlend([join(root, 'cat.svg'), join(root, 'dog.svg'), '--travel', '1']));

    const mod = await s.moduleGraph.getModuleByUrl(url!);
    expect(mod, 'the morph module is in the graph').toBeDefined();
    const imported = [...mod!.importedModules].map((m) => m.file);
    expect(imported).toEqual(expect.arrayContaining([join(root, 'cat.svg'), join(root, 'dog.svg')]));

    // The target is edited: the cat now morphs into the lock.
    const before = stats.blends;
    writeFileSync(join(root, 'dog.svg'), readFileSync(join(icons, 'lock-fill.svg')));
    s.watcher.emit('change', join(root, 'dog.svg'));
    await vi.waitFor(() => expect(mod!.transformResult).toBeNull(), { timeout: 10_000, interval: 20 });
    const second = docOf((await s.transformRequest(url!))!.code);
    expect(stats.blends - before).toBe(1);
    expect(second).toEqual(cliBlend([join(root, 'cat.svg'), join(root, 'dog.svg'), '--travel', '1']));
    expect(second).not.toEqual(first);
  });
});
