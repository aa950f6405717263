// shapeblend/vite without Vite: the plugin module imports no bundler and none of the core (its
// static imports stay inside src/vite and node:), so it runs under plain Rolldown (Rollup's API;
// Rollup itself is not installed here) and gives the same document, both files watched.
import { readFileSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { rolldown } from 'rolldown';
import { afterAll, describe, expect, test } from 'vitest';
import type { BlendDocumentV1 } from '../../src/format/types.js';
import shapeblend from '../../src/vite/index.js';
import { cliBlend, evaluate, fonts, icons, removeTemps, repo, tempDir, writeProject } from './helpers.js';

afterAll(removeTemps);

/** Static value imports of a module's text (type-only imports and dynamic import() excluded). */
function staticImports(text: string): string[] {
  const out: string[] = [];
  for (const m of text.matchAll(/^\s*(?:import|export)\s+(type\s+)?(?:[^'";]*?\s+from\s+)?['"]([^'"]+)['"]/gm)) {
    if (!m[1] && !/^\s*(?:import|export)\s*\{\s*type\s/.test(m[0])) out.push(m[2]);
  }
  return out;
}

describe('the plugin module', () => {
  test('loads only node: builtins and src/vite modules that do the same; the core comes in through one dynamic import', () => {
    const src = join(repo, 'src');
    const seen = new Set<string>();
    const packages = new Set<string>();
    const visit = (file: string) => {
      if (seen.has(file)) return;
      seen.add(file);
      for (const spec of staticImports(readFileSync(file, 'utf8'))) {
        if (spec.startsWith('.')) visit(resolve(dirname(file), spec).replace(/\.js$/, '.ts'));
        else packages.add(spec);
      }
    };
    const entry = join(src, 'vite/index.ts');
    visit(entry);
    // The text syntax (FONT:"TEXT") is the CLI's own parser, a module that imports nothing.
    expect([...seen].map((f) => relative(src, f)).sort()).toEqual(['cli/input/text-spec.ts', 'vite/fence.ts', 'vite/import-error.ts', 'vite/index.ts', 'vite/specifier.ts']);
    expect(staticImports(readFileSync(join(src, 'cli/input/text-spec.ts'), 'utf8'))).toEqual([]);
    expect([...packages].filter((p) => !p.startsWith('node:'))).toEqual([]);
    expect(readFileSync(entry, 'utf8')).toMatch(/import\('\.\/morph\.js'\)/);
    // The test of the test: the morph module does pull in the core and the CLI's loaders.
    expect(staticImports(readFileSync(join(src, 'vite/morph.ts'), 'utf8'))).toEqual(expect.arrayContaining(['./blend-task.js', '../blend/blend-options.js']));
    expect(staticImports(readFileSync(join(src, 'vite/blend-task.ts'), 'utf8'))).toEqual(expect.arrayContaining(['../cli/input/load-input.js']));
  });
});

describe('under plain Rolldown', () => {
  test('a morph import gives the CLI\'s document, and both files are watch files', async () => {
    const root = tempDir('rolldown');
    writeProject(root, {
      'cat.svg': { copy: join(icons, 'bell.svg') },
      'dog.svg': { copy: join(icons, 'cloud-fill.svg') },
      'a.woff': { copy: fonts.courier },
      'b.woff': { copy: fonts.tinos },
      'main.js': "export { default as icon } from './cat.svg?to=./dog.svg&travel=0.25&morph';\nexport { default as glyph } from './a.woff:e?to=./b.woff:e&morph';\n",
    });
    const bundle = await rolldown({ input: join(root, 'main.js'), cwd: root, logLevel: 'silent', plugins: [shapeblend({ cacheDir: false })] });
    const { output } = await bundle.generate({ format: 'es' });
    const docs = (await evaluate(output[0].code)) as Record<string, BlendDocumentV1>;
    const watched = await bundle.watchFiles;
    await bundle.close();
    expect(docs.icon).toEqual(cliBlend([join(root, 'cat.svg'), join(root, 'dog.svg'), '--travel', '0.25']));
    expect(docs.glyph).toEqual(cliBlend([`${join(root, 'a.woff')}:e`, `${join(root, 'b.woff')}:e`]));
    expect(watched).toEqual(expect.arrayContaining(['cat.svg', 'dog.svg', 'a.woff', 'b.woff'].map((f) => join(root, f))));
  });
});
