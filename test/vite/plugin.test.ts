// shapeblend/vite in real Vite builds of temp projects: a morph import is the document the CLI
// writes for the same files and options (the built CLI, in its own process, is the oracle); the
// query wins over the plugin's options; the cache is keyed by content (a second build blends
// nothing and reads the stored document; a changed file blends again); both inputs are watched;
// bad imports fail naming the importer, the file and the option.
import { readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import type { BlendDocumentV1 } from '../../src/format/types.js';
import shapeblend, { ShapeblendImportError, type MorphPluginContext } from '../../src/vite/index.js';
import { stats } from '../../src/vite/morph.js';
import { buildEntry, cliBlend, evaluate, fonts, icons, rejection, removeTemps, repo, tempDir, writeProject } from './helpers.js';

afterAll(removeTemps);

const cat = { copy: join(icons, 'heart.svg') };
const dog = { copy: join(icons, 'star-fill.svg') };

describe('a morph import builds to the document the CLI writes', () => {
  let root = '';
  let docs: Record<string, BlendDocumentV1> = {};
  beforeAll(async () => {
    root = tempDir('build');
    writeProject(root, {
      'icons/cat.svg': cat,
      'icons/dog.svg': dog,
      'icons/shapes.svg': { copy: join(repo, 'test/fixtures/cli/shapes.svg') },
      'fonts/a.woff': { copy: fonts.courier },
      'fonts/b.woff': { copy: fonts.tinos },
      'main.js': [
        "export { default as typed } from './icons/cat.svg?to=./icons/dog.svg&morph';",
        "export { default as untyped } from './icons/cat.svg?morph=./icons/dog.svg';",
        "export { default as tuned } from './icons/cat.svg?to=./icons/dog.svg&stretch=2&kink-exponent=2&morph';",
        "export { default as glyph } from './fonts/a.woff:a?to=./fonts/b.woff:U+0061&morph';",
        "export { default as element } from './icons/shapes.svg#dot?to=./icons/shapes.svg%23tri&no-guard&morph';",
      ].join('\n'),
    });
    const code = await buildEntry(root, shapeblend({ options: { travel: 1, stretch: 5 }, cacheDir: false }));
    docs = (await evaluate(code)) as Record<string, BlendDocumentV1>;
  });

  test('an SVG file into another, with the plugin\'s options', () => {
    expect(docs.typed).toEqual(cliBlend([join(root, 'icons/cat.svg'), join(root, 'icons/dog.svg'), '--travel', '1', '--stretch', '5']));
    expect(docs.typed.options.travel).toBe(1);
  });

  test('"?morph=TO" is the same import as "?to=TO&morph"', () => {
    expect(docs.untyped).toEqual(docs.typed);
  });

  test('the query\'s options win over the plugin\'s, one by one (CLI flag names work too)', () => {
    const want = cliBlend([join(root, 'icons/cat.svg'), join(root, 'icons/dog.svg'), '--travel', '1', '--stretch', '2', '--kink-exponent', '2']);
    expect(docs.tuned).toEqual(want);
    expect([docs.tuned.options.stretch, docs.tuned.options.kinkExponent, docs.tuned.options.travel]).toEqual([2, 2, 1]);
    expect(docs.tuned).not.toEqual(docs.typed);
  });

  test('font glyphs as the CLI names them (FONT.woff:G, FONT.woff:U+0061)', () => {
    expect(docs.glyph).toEqual(cliBlend([`${join(root, 'fonts/a.woff')}:a`, `${join(root, 'fonts/b.woff')}:U+0061`, '--travel', '1', '--stretch', '5']));
  });

  test('one element of an SVG file by #id (written # before the query, %23 inside it)', () => {
    const want = cliBlend([`${join(root, 'icons/shapes.svg')}#dot`, `${join(root, 'icons/shapes.svg')}#tri`, '--travel', '1', '--stretch', '5', '--no-guard']);
    expect(docs.element).toEqual(want);
    expect(docs.element.options.guard).toBe(false);
  });
});

describe('the cache', () => {
  test('a second build blends nothing and reads the stored documents; changed bytes blend again', async () => {
    const root = tempDir('cache');
    const cacheDir = join(tempDir('cache-dir'), 'morphs');
    writeProject(root, {
      'cat.svg': cat,
      'dog.svg': dog,
      'main.js': "export { default as a } from './cat.svg?to=./dog.svg&morph';\nexport { default as b } from './dog.svg?to=./cat.svg&travel=1&morph';\n",
    });
    const run = async () => (await evaluate(await buildEntry(root, shapeblend({ cacheDir })))) as Record<string, BlendDocumentV1>;

    const before = stats.blends;
    const first = await run();
    expect(stats.blends - before, 'the first build blends both').toBe(2);
    const entries = readdirSync(cacheDir).filter((f) => f.endsWith('.json'));
    expect(entries).toHaveLength(2);
    const stored = entries.map((f) => JSON.parse(readFileSync(join(cacheDir, f), 'utf8')) as BlendDocumentV1);
    expect(stored).toContainEqual(first.a);
    expect(stored).toContainEqual(first.b);

    const second = await run();
    expect(stats.blends - before, 'the second build is a cache hit for both').toBe(2);
    expect(second).toEqual(first);

    // What the second build returns is the stored file: a doctored entry comes back as it is.
    const entryOfA = entries[stored.findIndex((d) => JSON.stringify(d) === JSON.stringify(first.a))];
    writeFileSync(join(cacheDir, entryOfA), JSON.stringify({ ...first.a, generator: 'doctored in the cache' }));
    expect((await run()).a.generator).toBe('doctored in the cache');
    expect(stats.blends - before).toBe(2);

    // The key is the bytes: the same shape with one more comment blends both pairs again.
    writeFileSync(join(root, 'dog.svg'), `${readFileSync(join(root, 'dog.svg'), 'utf8')}<!-- edited -->\n`);
    const third = await run();
    expect(stats.blends - before).toBe(4);
    expect(third.a).toEqual(first.a);
    expect(readdirSync(cacheDir).filter((f) => f.endsWith('.json'))).toHaveLength(4);
  });

  test('by default under Vite\'s cacheDir/shapeblend; cacheDir: false stores nothing', async () => {
    const root = tempDir('cache-default');
    const viteCache = tempDir('vite-cache');
    writeProject(root, { 'cat.svg': cat, 'dog.svg': dog, 'main.js': "export { default } from './cat.svg?to=./dog.svg&morph';\n" });
    await buildEntry(root, shapeblend(), { cacheDir: viteCache });
    expect(readdirSync(join(viteCache, 'shapeblend')).filter((f) => f.endsWith('.json'))).toHaveLength(1);
    const none = tempDir('vite-cache-none');
    const before = stats.blends;
    await buildEntry(root, shapeblend({ cacheDir: false }), { cacheDir: none });
    await buildEntry(root, shapeblend({ cacheDir: false }), { cacheDir: none });
    expect(stats.blends - before).toBe(2);
    expect(readdirSync(none)).not.toContain('shapeblend');
  });
});

describe('watch files', () => {
  test('load() adds both inputs, as absolute paths, to the watch files (also when the blend fails)', async () => {
    const root = tempDir('watch');
    writeProject(root, { 'a/cat.svg': cat, 'b/dog.svg': dog, 'b/bad.svg': { copy: join(repo, 'test/fixtures/cli/bad-xml.svg') } });
    const watched: string[] = [];
    const ctx: MorphPluginContext = {
      resolve: async () => null,
      addWatchFile: (f) => void watched.push(f),
      warn: () => {},
      error: (e) => {
        throw e;
      },
    };
    const plugin = shapeblend({ cacheDir: false });
    plugin.configResolved({ root });
    const importer = join(root, 'a/main.js');
    const id = await plugin.resolveId.call(ctx, './cat.svg?to=../b/dog.svg&morph', importer);
    expect(id).not.toBeNull();
    const loaded = await plugin.load.call(ctx, id!);
    expect(loaded?.code).toMatch(/^export default/);
    expect(watched).toEqual([join(root, 'a/cat.svg'), join(root, 'b/dog.svg')]);

    watched.length = 0;
    const bad = await plugin.resolveId.call(ctx, './cat.svg?to=../b/bad.svg&morph', importer);
    await expect(plugin.load.call(ctx, bad!)).rejects.toThrow(/bad\.svg/);
    expect(watched).toEqual([join(root, 'a/cat.svg'), join(root, 'b/bad.svg')]);
  });
});

describe('errors name the importer, the file and the option', () => {
  let root = '';
  beforeAll(() => {
    root = tempDir('errors');
    writeProject(root, {
      'src/cat.svg': cat,
      'src/dog.svg': dog,
      'src/bad.svg': { copy: join(repo, 'test/fixtures/cli/bad-xml.svg') },
      'src/a.woff': { copy: fonts.courier },
      'src/notes.txt': 'not a shape\n',
      'other/far.svg': dog,
    });
  });

  /** Builds src/main.js with one import line; the build's error. */
  async function fails(line: string, config: Parameters<typeof shapeblend>[0] = {}): Promise<Error & Record<string, unknown>> {
    writeFileSync(join(root, 'src/main.js'), `${line}\n`);
    writeFileSync(join(root, 'main.js'), "export * from './src/main.js';\n");
    return rejection(buildEntry(root, shapeblend({ cacheDir: false, ...config })));
  }
  const importerOf = (spec: string) => `src/main.js imports "${spec}"`;

  test('a missing file', async () => {
    const spec = './cat.svg?to=./missing.svg&morph';
    const e = await fails(`export { default } from '${spec}';`);
    expect(e.message).toContain(importerOf(spec));
    expect(e.message).toContain('src/missing.svg: cannot read: no such file');
  });

  test('an SVG file that is not well-formed XML: the file, line and column', async () => {
    const spec = './cat.svg?to=./bad.svg&morph';
    const e = await fails(`export { default } from '${spec}';`);
    expect(e.message).toContain(importerOf(spec));
    expect(e.message).toMatch(/src\/bad\.svg:\d+:\d+/);
  });

  test('a query option that is not a number, out of range, or unknown', async () => {
    for (const [q, what] of [['stretch=abc', /query option "stretch": "abc" is not a number/], ['stretch=-1', /query option "stretch": .*stretch.*-1/], ['strech=1', /query option "strech": not a blend option/], ['paint=outline', /query option "paint": .*"fill" or "stroke"/]] as const) {
      const spec = `./cat.svg?to=./dog.svg&${q}&morph`;
      const e = await fails(`export { default } from '${spec}';`);
      expect(e.message, q).toContain(importerOf(spec));
      expect(e.message, q).toMatch(what);
    }
  });

  test('an option of the plugin\'s configuration, named as options.<name>', async () => {
    const spec = './cat.svg?to=./dog.svg&morph';
    const e = await fails(`export { default } from '${spec}';`, { options: { strech: 1 } as never });
    expect(e.message).toContain(importerOf(spec));
    expect(e.message).toContain("the plugin's options.strech");
    expect(e.message).toContain('did you mean "stretch"');
  });

  test('a font without a glyph, a glyph the font lacks, a file that is neither SVG nor font', async () => {
    let e = await fails("export { default } from './a.woff?to=./dog.svg&morph';");
    expect(e.message).toContain(importerOf('./a.woff?to=./dog.svg&morph'));
    expect(e.message).toContain('names a glyph after a colon');
    e = await fails("export { default } from './a.woff:U+4E2D?to=./a.woff:a&morph';");
    expect(e.message).toMatch(/src\/a\.woff.*U\+4E2D/);
    e = await fails("export { default } from './cat.svg?to=./notes.txt&morph';");
    expect(e.message).toContain('src/notes.txt: a morph reads SVG files and fonts');
  });

  test('no shape to morph into, or two', async () => {
    let e = await fails("export { default } from './cat.svg?morph';");
    expect(e.message).toContain(importerOf('./cat.svg?morph'));
    expect(e.message).toContain('names no shape to morph into');
    e = await fails("export { default } from './cat.svg?morph=./dog.svg&to=./dog.svg';");
    expect(e.message).toContain('names 2 shapes to morph into');
  });

  test('a file outside `include` is refused before it is read', async () => {
    const spec = './cat.svg?to=../other/far.svg&morph';
    const e = await fails(`export { default } from '${spec}';`, { include: ['src'] });
    expect(e.message).toContain(importerOf(spec));
    expect(e.message).toContain(`${join(root, 'other/far.svg')} is outside the folders the plugin may read (${join(root, 'src')})`);
  });

  test('the error is a ShapeblendImportError with code, importer, file and option', async () => {
    const ctx: MorphPluginContext = { resolve: async () => null, addWatchFile: () => {}, warn: () => {}, error: (e) => { throw e; } };
    const plugin = shapeblend({ cacheDir: false });
    plugin.configResolved({ root });
    const importer = join(root, 'src/main.js');
    const load = async (spec: string) => {
      const id = await plugin.resolveId.call(ctx, spec, importer);
      return plugin.load.call(ctx, id!).then(() => null, (err: unknown) => err);
    };
    const missing = await load('./cat.svg?to=./missing.svg&morph');
    expect(missing).toBeInstanceOf(ShapeblendImportError);
    expect(missing).toMatchObject({ code: 'file-unreadable', importer, file: join(root, 'src/missing.svg'), option: null });
    expect(await load('./cat.svg?to=./dog.svg&band=wide&morph')).toMatchObject({ code: 'bad-option', importer, file: null, option: 'band' });
    expect(await load('./cat.svg?to=./bad.svg&morph')).toMatchObject({ code: 'xml', file: join(root, 'src/bad.svg') });
  });

  test('a configuration that is not one throws at once', () => {
    expect(() => shapeblend({ option: {} } as never)).toThrow(/unknown setting "option"/);
    expect(() => shapeblend({ include: [3] } as never)).toThrow(/"include" must be/);
  });
});
