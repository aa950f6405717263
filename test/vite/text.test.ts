// shapeblend/vite with text inputs (issue 23): './a.woff:"Hello"?to=./b.woff:"World"&morph'
// builds to the document shapeblend/text's blendText writes; pairing= and align= reach it; a
// text's quotes, spaces, "#", "?" and "&" survive the specifier (percent-decoded once, before the
// "?" as after it) and the dev server's URL; errors name the importer, the font and the character.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import type { ViteDevServer } from 'vite';
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import type { BlendDocumentV1 } from '../../src/format/types.js';
import { blendText, shapeFromText } from '../../src/text/node.js';
import shapeblend, { morphChunkName, ShapeblendImportError, type MorphPluginContext } from '../../src/vite/index.js';
import { DEV_QUERY_BOUNDS, stats } from '../../src/vite/morph.js';
import { buildEntry, evaluate, fonts, icons, middlewareServer, removeTemps, tempDir, writeProject } from './helpers.js';

afterAll(removeTemps);

const bytes = { a: readFileSync(fonts.courier), b: readFileSync(fonts.tinos) };
/** A text as shapeblend/text lays it out: the oracle of the plugin's documents. */
const laid = (font: 'a' | 'b', text: string) => shapeFromText(bytes[font], text, { name: `fonts/${font}.woff` });

describe('a morph import of two texts builds to the document blendText writes', () => {
  let docs: Record<string, BlendDocumentV1> = {};
  beforeAll(async () => {
    const root = tempDir('text');
    writeProject(root, {
      'fonts/a.woff': { copy: fonts.courier },
      'fonts/b.woff': { copy: fonts.tinos },
      // In the JavaScript source, \\ is one backslash of the text's escapes.
      'main.js': [
        'export { default as words } from \'./fonts/a.woff:"lo"?to=./fonts/b.woff:"ol"&morph\';',
        'export { default as lcs } from \'./fonts/a.woff:"Sign"?to=./fonts/a.woff:"Sing"&pairing=lcs&align=center&no-guard&morph\';',
        'export { default as marks } from \'./fonts/a.woff:"a #%3F"?to=./fonts/b.woff:"%26 \\\\"%23"&no-guard&morph\';',
        'export { default as mixed } from \'./fonts/a.woff:"o"?to=./fonts/b.woff:c&no-guard&morph\';',
      ].join('\n'),
    });
    docs = (await evaluate(await buildEntry(root, shapeblend({ cacheDir: false })))) as Record<string, BlendDocumentV1>;
  }, 60_000);

  test('FONT:"TEXT" before and after the "?": letter by letter, the texts recorded', () => {
    expect(docs.words).toEqual(JSON.parse(JSON.stringify(blendText(laid('a', 'lo'), laid('b', 'ol')))));
    expect(docs.words.text).toMatchObject({ from: 'lo', to: 'ol', pairing: 'position' });
  });

  test('pairing=lcs and align=center in the query reach blendText', () => {
    expect(docs.lcs).toEqual(JSON.parse(JSON.stringify(blendText(laid('a', 'Sign'), laid('a', 'Sing'), { pairing: 'lcs', align: 'center', guard: false }))));
  });

  test('a space, "#", "?" (%3F), "&" (%26), a quote (\\") and "#" (%23 in the query) survive the specifier', () => {
    expect(docs.marks.text).toMatchObject({ from: 'a #?', to: '& "#' });
    expect(docs.marks).toEqual(JSON.parse(JSON.stringify(blendText(laid('a', 'a #?'), laid('b', '& "#'), { guard: false }))));
  });

  test('a text and a glyph blend as two whole shapes (no letter pairs)', () => {
    expect(docs.mixed.text).toBeUndefined();
    expect(docs.mixed.contours.length).toBeGreaterThan(0);
  });

  test('a morph chunk of texts is named after the fonts and the texts, without the quotes', () => {
    expect(morphChunkName('/p/fonts/a.woff?morph&from=%2Fp%2Ffonts%2Fa.woff%3A%22lo%22&to=%2Fp%2Ffonts%2Fb.woff%3A%22ol%22')).toBe('a-lo-to-b-ol');
  });
});

describe('the dev server serves a text morph from its URL', () => {
  let server: ViteDevServer | undefined;
  let root = '';
  beforeAll(async () => {
    root = tempDir('text-dev');
    writeProject(root, {
      'a.woff': { copy: fonts.courier },
      'main.js': 'import doc from \'./a.woff:"o #"?to=./a.woff:"%3F %26"&no-guard&morph\';\nexport default doc;\n',
    });
    server = await middlewareServer(root, shapeblend({ cacheDir: false }));
  });
  afterAll(async () => {
    await server?.close();
  });

  test('the URL holds the texts percent-encoded (no raw quote, space or "#"), and loads to their document', async () => {
    const s = server!;
    const main = await s.transformRequest('/main.js');
    const url = /from\s+"([^"]+)"/.exec(main!.code)?.[1];
    expect(url, main!.code).toMatch(/^\/a\.woff\?.*morph/);
    expect(url).not.toMatch(/[" #]/);
    const code = (await s.transformRequest(url!))!.code;
    const m = /JSON\.parse\(("(?:[^"\\]|\\.)*")\)/.exec(code);
    const doc = JSON.parse(JSON.parse(m![1]) as string) as BlendDocumentV1;
    expect(doc.text).toMatchObject({ from: 'o #', to: '? &' });
    expect(doc).toEqual(JSON.parse(JSON.stringify(blendText(laid('a', 'o #'), laid('a', '? &'), { guard: false }))));
  });

  test(`a URL that no module imports may not ask for a text of more than ${DEV_QUERY_BOUNDS.letters} letters: costly-query, nothing blended`, async () => {
    const before = stats.blends;
    const long = 'o'.repeat(DEV_QUERY_BOUNDS.letters + 1);
    // As a browser sends it: the quotes before the "?" as %22.
    const e = await server!.transformRequest(`/a.woff:%22${long}%22?to=./a.woff:%22o%22&no-guard&morph`).then(() => null, (err: unknown) => err as ShapeblendImportError);
    expect(e?.code).toBe('costly-query');
    expect(e?.option).toBe('from');
    expect(e?.message).toContain(`a.woff:"${long}": ${DEV_QUERY_BOUNDS.letters + 1} letters are more than ${DEV_QUERY_BOUNDS.letters}`);
    expect(stats.blends).toBe(before);
  });
});

describe('text errors name the importer, the font and the character', () => {
  let root = '';
  beforeAll(() => {
    root = tempDir('text-errors');
    writeProject(root, {
      'src/a.woff': { copy: fonts.courier },
      'src/cat.svg': { copy: join(icons, 'heart.svg') },
      'src/dog.svg': { copy: join(icons, 'star-fill.svg') },
    });
  });

  /** The error of loading `spec` imported by src/main.js, through the plugin's hooks (as in plugin.test.ts). */
  async function fails(spec: string): Promise<ShapeblendImportError> {
    const ctx: MorphPluginContext = { resolve: async () => null, addWatchFile: () => {}, warn: () => {}, error: (e) => { throw e; } };
    const plugin = shapeblend({ cacheDir: false });
    plugin.configResolved({ root });
    const id = await plugin.resolveId.call(ctx, spec, join(root, 'src/main.js'));
    const e = await plugin.load.call(ctx, id!).then(() => null, (err: unknown) => err);
    expect(e).toBeInstanceOf(ShapeblendImportError);
    return e as ShapeblendImportError;
  }

  test('a character the font lacks: [text-no-glyph] naming the font, the code point and the letter', async () => {
    const spec = './a.woff:"ab中"?to=./a.woff:"a"&morph';
    const e = await fails(spec);
    expect(e.code).toBe('text-no-glyph');
    expect(e.message).toContain(`src/main.js imports "${spec}": src/a.woff: the font has no glyph for U+4E2D "中" (letter 3 of "ab中")`);
    expect(e.file).toBe(join(root, 'src/a.woff'));
  });

  test('an unknown escape, and a raw "&" that cut the text short: [text-spec] naming the character', async () => {
    let e = await fails('./a.woff:"a\\qb"?to=./a.woff:"a"&morph');
    expect(e.code).toBe('text-spec');
    expect(e.message).toContain('src/a.woff:"a\\qb": the backslash at character 3 before "q" is not an escape');
    e = await fails('./a.woff:"a"?to=./a.woff:"a&b"&morph');
    expect(e.code).toBe('text-spec');
    expect(e.message).toMatch(/src\/a\.woff:"a: the text opened at character 1 has no closing quote.*%26/);
  });

  test('an empty text: [text-empty]; pairing= for two SVG files, or paint=stroke for texts: [bad-option]', async () => {
    expect((await fails('./a.woff:""?to=./a.woff:"a"&morph')).code).toBe('text-empty');
    const e = await fails('./cat.svg?to=./dog.svg&pairing=lcs&morph');
    expect(e.code).toBe('bad-option');
    expect(e.option).toBe('pairing');
    expect(e.message).toContain('query option "pairing": is for two texts');
    const s = await fails('./a.woff:"a"?to=./a.woff:"b"&paint=stroke&morph');
    expect(s.code).toBe('bad-option');
    expect(s.message).toContain('paint=stroke: text is filled');
  });
});
