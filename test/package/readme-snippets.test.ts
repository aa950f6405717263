// The README shows each way in (the element, the Vite plugin, the recipes, the exports) with a
// snippet that is a real file under examples/snippets, run by its own test: the element's in
// test/element/shape-blend.e2e.test.ts, the Vite ones in test/vite/app.e2e.test.ts, the GSAP
// recipe in test/recipes/recipes.e2e.test.ts, the export and sequence commands in test/cli/export.test.ts, the no-bundler page in
// test/element/browser-build.e2e.test.ts, the text snippet in test/text/readme-text.test.ts.
// Here: every block marked `<!-- snippet: FILE -->`, in the README or a page of docs/, is that file
// verbatim, and every snippet is shown somewhere (the README shows the Vite config). Edited on one
// side only, or dropped from every page, it fails.
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, test } from 'vitest';
import { markedSnippets } from '../helpers/snippets.js';

const repo = resolve(import.meta.dirname, '../..');
const readme = readFileSync(resolve(repo, 'README.md'), 'utf8');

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

/** The documentation's pages (docs/, the site's sources), each with its text. */
function docsPages(): Array<{ page: string; text: string }> {
  const out: Array<{ page: string; text: string }> = [];
  const walk = (dir: string) => {
    for (const name of readdirSync(resolve(repo, dir), { withFileTypes: true })) {
      const rel = `${dir}/${name.name}`;
      if (name.isDirectory()) {
        // Generated pages (the API reference) and the site's own folder hold no quoted snippet.
        if (!['api', '.vitepress', 'public', 'figures'].includes(name.name)) walk(rel);
      } else if (name.name.endsWith('.md')) out.push({ page: rel, text: readFileSync(resolve(repo, rel), 'utf8') });
    }
  };
  walk('docs');
  return out;
}

/** The snippets the README itself shows (the Vite config: one of its three ways in). */
const README_SHOWS = ['examples/snippets/vite.config.ts'];

describe('README and documentation snippets', () => {
  const pages = [{ page: 'README.md', text: readme }, ...docsPages()];
  const marked = pages.flatMap((p) => markedSnippets(p.text).map((m) => ({ ...m, page: p.page })));

  test('the marker parser reads a block, and not an unmarked one', () => {
    const md = 'x\n<!-- snippet: a/b.ts -->\n```ts\nconst a = 1;\n\nexport {};\n```\n\n```ts\nno\n```\n';
    expect(markedSnippets(md)).toEqual([{ file: 'a/b.ts', lang: 'ts', body: 'const a = 1;\n\nexport {};\n' }]);
  });

  test('every way in is shown with its snippet, in the README or a page of docs/, and only tested files are marked', () => {
    expect([...new Set(marked.map((m) => m.file))].sort()).toEqual(Object.keys(REQUIRED).sort());
    for (const f of README_SHOWS) expect(markedSnippets(readme).map((m) => m.file), `README shows ${f}`).toContain(f);
  });

  test.each(Object.entries(REQUIRED))('%s is quoted verbatim, as %s, wherever it is quoted', (file, lang) => {
    const path = resolve(repo, file);
    expect(existsSync(path), `${file} exists`).toBe(true);
    const quotes = marked.filter((m) => m.file === file);
    expect(quotes.length).toBeGreaterThanOrEqual(1);
    for (const q of quotes) {
      expect(q.body, q.page).toBe(readFileSync(path, 'utf8'));
      expect(q.lang, q.page).toBe(lang);
    }
  });
});
