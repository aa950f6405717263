// Reproducible Vite output (issue 26 item 6): a morph imported with import() becomes a chunk of
// its own, which the bundler named after its module id, and that id holds both inputs' absolute
// paths: `bell.svg_morph_from__2Ftmp_2F…_2Fsrc_2Ficons_2Fbell.svg_to__2F…-pAxDKiwQ.js`, leaking the
// build machine's folders and changing from one checkout to another. Now the chunk is named after
// the inputs' file names. The same project is built from two folders and compared.
import { join } from 'node:path';
import { build, type Plugin } from 'vite';
import { afterAll, describe, expect, test } from 'vitest';
import shapeblend, { morphChunkName } from '../../src/vite/index.js';
import { canonicalId } from '../../src/vite/specifier.js';
import { fonts, icons, removeTemps, tempDir, writeProject } from './helpers.js';

afterAll(removeTemps);

/**
 * Builds the project at `root` as an app (an HTML entry, minified as Vite does by default) and
 * returns its files by name. (Unminified, the bundler writes each module's id into the chunk as a
 * comment and a variable name, and a morph's id holds both inputs' absolute paths: see the note
 * in docs/design.md §11.2.)
 */
async function buildFiles(root: string): Promise<Map<string, string>> {
  const out = await build({
    root, configFile: false, logLevel: 'silent', cacheDir: join(root, 'node_modules/.vite'),
    plugins: [shapeblend({ cacheDir: false }) as unknown as Plugin],
    build: { write: false, reportCompressedSize: false },
  });
  const files = new Map<string, string>();
  for (const o of Array.isArray(out) ? out : [out]) {
    if (!('output' in o)) continue;
    for (const f of o.output) files.set(f.fileName, f.type === 'chunk' ? f.code : String(f.source));
  }
  return files;
}

const project = {
  'index.html': '<script type="module" src="/src/main.js"></script>\n',
  'src/main.js': [
    "import('./icons/cat.svg?to=./icons/dog.svg&morph').then((m) => { document.title = m.default.format; });",
    "import('./fonts/a.woff:e?to=./fonts/b.woff:U+0065&morph').then((m) => { document.body.dataset.n = String(m.default.contours.length); });",
    '',
  ].join('\n'),
  'src/icons/cat.svg': { copy: join(icons, 'bell.svg') },
  'src/icons/dog.svg': { copy: join(icons, 'cloud-fill.svg') },
  'src/fonts/a.woff': { copy: fonts.courier },
  'src/fonts/b.woff': { copy: fonts.tinos },
};

describe('a morph chunk is named after its inputs', () => {
  test('morphChunkName: file names without folders or extensions, picks kept, nothing but letters, digits, - and _', () => {
    expect(morphChunkName(canonicalId('/home/me/app/src/cat.svg', '', '/home/me/app/src/dog.svg', '', [['stretch', '2']]))).toBe('cat-to-dog');
    expect(morphChunkName(canonicalId('/x/Courier.woff', ':a', '/y/Tinos.ttf', ':U+0061', []))).toBe('Courier-a-to-Tinos-U_0061');
    expect(morphChunkName(canonicalId('/x/sprite.svg', '#cat', '/x/sprite.svg', '#dog face', []))).toBe('sprite-cat-to-sprite-dog_face');
    expect(morphChunkName('/x/plain.js')).toBeNull();
  });

  test('built from two folders, the morph chunks have the same names and bytes, and no name or code holds either folder', async () => {
    const a = tempDir('repro-a'), b = tempDir('repro-b-longer-name');
    writeProject(a, project);
    writeProject(b, project);
    const [fa, fb] = [await buildFiles(a), await buildFiles(b)];
    const morphs = (m: Map<string, string>) => [...m.keys()].filter((n) => /-to-/.test(n)).sort();
    expect(morphs(fa)).toHaveLength(2);
    expect(morphs(fa)).toEqual(morphs(fb));
    expect(morphs(fa).map((n) => n.replace(/-[\w-]{8}\.js$/, ''))).toEqual(['assets/a-e-to-b-U_0065', 'assets/cat-to-dog']);
    for (const n of morphs(fa)) expect(fa.get(n)).toBe(fb.get(n));
    for (const [m, dir] of [[fa, a], [fb, b]] as const) {
      for (const [name, text] of m) {
        expect(name).not.toContain(dir.replace(/\//g, '_'));
        expect(name).not.toMatch(/_2F/);
        expect(text).not.toContain(dir);
      }
    }
    // The entry's code (which names the morph chunks) is the same too. (Its file name's hash is
    // not: Vite 8 hashes an entry differently in another folder even with no morph in it.)
    const entry = (m: Map<string, string>) => [...m.entries()].find(([n]) => /^assets\/index-/.test(n))![1];
    expect(entry(fa)).toBe(entry(fb));
  }, 60_000);
});
