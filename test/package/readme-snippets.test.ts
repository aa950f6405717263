// The README shows each way in (the element, the Vite plugin, the recipes, the exports) with a
// snippet that is a real file under examples/snippets, run by its own test: the element's in
// test/element/shape-blend.e2e.test.ts, the Vite ones in test/vite/app.e2e.test.ts, the GSAP
// recipe in test/recipes/recipes.e2e.test.ts, the export and sequence commands in test/cli/export.test.ts, the no-bundler page in
// test/element/browser-build.e2e.test.ts, the text snippet in test/text/readme-text.test.ts.
// Here: every block marked `<!-- snippet: FILE -->` is that file verbatim, and every snippet that
// the README must show is shown. Edited on one side only, or dropped from the README, it fails.
import { existsSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, test } from 'vitest';

const repo = resolve(import.meta.dirname, '../..');
const readme = readFileSync(resolve(repo, 'README.md'), 'utf8');

/** The README's marked blocks: the file named by the marker, the block's language and body. */
export function markedSnippets(md: string): Array<{ file: string; lang: string; body: string }> {
  const out: Array<{ file: string; lang: string; body: string }> = [];
  const re = /^<!-- snippet: (\S+) -->\n```([^\n`]*)\n([\s\S]*?)^```$/gm;
  for (let m = re.exec(md); m; m = re.exec(md)) out.push({ file: m[1], lang: m[2].trim(), body: m[3] });
  return out;
}

const REQUIRED: Record<string, string> = {
  'examples/snippets/element.html': 'html',
  'examples/snippets/vite.config.ts': 'ts',
  'examples/snippets/vite-usage.ts': 'ts',
  'examples/snippets/recipe-gsap.ts': 'ts',
  'examples/snippets/export.sh': 'sh',
  'examples/snippets/sequence.sh': 'sh',
  'examples/snippets/no-bundler.html': 'html',
  'examples/snippets/text.ts': 'ts',
};

describe('README snippets', () => {
  const marked = markedSnippets(readme);

  test('the marker parser reads a block, and not an unmarked one', () => {
    const md = 'x\n<!-- snippet: a/b.ts -->\n```ts\nconst a = 1;\n\nexport {};\n```\n\n```ts\nno\n```\n';
    expect(markedSnippets(md)).toEqual([{ file: 'a/b.ts', lang: 'ts', body: 'const a = 1;\n\nexport {};\n' }]);
  });

  test('every way in is shown with its snippet', () => {
    expect(marked.map((m) => m.file).sort()).toEqual(Object.keys(REQUIRED).sort());
  });

  test.each(Object.entries(REQUIRED))('%s is quoted verbatim, as %s', (file, lang) => {
    const path = resolve(repo, file);
    expect(existsSync(path), `${file} exists`).toBe(true);
    const quotes = marked.filter((m) => m.file === file);
    expect(quotes).toHaveLength(1);
    expect(quotes[0].body).toBe(readFileSync(path, 'utf8'));
    expect(quotes[0].lang).toBe(lang);
  });
});
