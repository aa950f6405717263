// docs/recipes.md quotes every recipe in examples/snippets verbatim: each recipe-* file is the
// body of one fenced block, so the page shows exactly the code that is type-checked and run in
// Chromium (recipes.e2e.test.ts). A recipe added without a quote, or edited on one side only, fails.
import { readdirSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, test } from 'vitest';

const repo = resolve(import.meta.dirname, '../..');
const page = readFileSync(resolve(repo, 'docs/recipes.md'), 'utf8');
const recipes = readdirSync(resolve(repo, 'examples/snippets')).filter((f) => f.startsWith('recipe-')).sort();

/** The fenced blocks of a Markdown text: their info string and body (without the closing newline). */
function fencedBlocks(md: string): Array<{ lang: string; body: string }> {
  const blocks: Array<{ lang: string; body: string }> = [];
  const re = /^```([^\n`]*)\n([\s\S]*?)\n```$/gm;
  for (let m = re.exec(md); m; m = re.exec(md)) blocks.push({ lang: m[1].trim(), body: m[2] });
  return blocks;
}
const LANG: Record<string, string> = { ts: 'ts', tsx: 'tsx', svelte: 'svelte' };

describe('docs/recipes.md', () => {
  const blocks = fencedBlocks(page);

  test('there are recipes for Motion, react-spring, GSAP, anime.js and Svelte', () => {
    expect(recipes).toEqual(['recipe-anime.ts', 'recipe-gsap.ts', 'recipe-motion.tsx', 'recipe-react-spring.tsx', 'recipe-svelte.svelte', 'recipe-svelte.ts']);
  });

  test('quotes the React Native Skia recipe (examples/snippets/skia-morph.tsx) verbatim', () => {
    const text = readFileSync(resolve(repo, 'examples/snippets/skia-morph.tsx'), 'utf8');
    const quotes = blocks.filter((b) => b.body === text.slice(0, -1));
    expect(quotes).toHaveLength(1);
    expect(quotes[0].lang).toBe('tsx');
  });

  test.each(recipes)('quotes %s verbatim in one fenced block of its language', (file) => {
    const text = readFileSync(resolve(repo, 'examples/snippets', file), 'utf8');
    expect(text.endsWith('\n'), `${file} ends with a newline`).toBe(true);
    const quotes = blocks.filter((b) => b.body === text.slice(0, -1));
    expect(quotes.length, `fenced blocks of docs/recipes.md equal to ${file}`).toBe(1);
    expect(quotes[0].lang).toBe(LANG[file.slice(file.lastIndexOf('.') + 1)]);
  });
});
