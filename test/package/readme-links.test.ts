// README.md is also the package's page on npm, where relative paths resolve nowhere: every
// image must be an absolute URL, the package's own figures served by jsDelivr from the tarball
// of this very version (so they must ship), and every link absolute, an existing heading's
// anchor, or a file of the GitHub repository that exists. The checker is tried on small texts
// first, so that a pass on the README means something.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, test } from 'vitest';
import { packageJson, packedFileList, root } from './pack.js';
import { headingAnchors, linkProblems, references, type LinkRules } from './readme-links.js';

const pkg = packageJson();
const repository = 'https://github.com/shapeblend/shapeblend';

describe('the link checker', () => {
  const rules: LinkRules = { name: 'shapeblend', version: '1.2.3', packed: new Set(['docs/figures/a.png', 'README.md']), repository, checkout: root };
  const check = (md: string) => linkProblems(md, 'X.md', rules);

  test('finds inline, reference and HTML images and links, with their lines, and skips code', () => {
    const md = [
      '# Title',
      '![a](https://x.test/a.png "t") and [b](#title)',
      '```md',
      '![not](me.png)',
      '```',
      'Inline `![nor](me.png)` and [![badge](https://b.test/b.svg)](https://b.test/)',
      '<img alt="c" src="c.png"> <a href="d.md">d</a>',
      '[ref]: ./e.md',
    ].join('\n');
    expect(references(md)).toEqual([
      { line: 2, kind: 'image', url: 'https://x.test/a.png' },
      { line: 2, kind: 'link', url: '#title' },
      { line: 6, kind: 'image', url: 'https://b.test/b.svg' },
      { line: 6, kind: 'link', url: 'https://b.test/' },
      { line: 7, kind: 'image', url: 'c.png' },
      { line: 7, kind: 'link', url: 'd.md' },
      { line: 8, kind: 'link', url: './e.md' },
    ]);
  });

  test('accepts this version on jsDelivr for a packed file, other absolute URLs, anchors of headings and existing repository files', () => {
    expect(check([
      '# How it works',
      '## How it works',
      '![f](https://cdn.jsdelivr.net/npm/shapeblend@1.2.3/docs/figures/a.png)',
      '[badge](https://img.shields.io/npm/v/shapeblend) [h](#how-it-works) [h2](#how-it-works-1)',
      `[design](${repository}/blob/main/docs/design.md) [tests](${repository}/tree/main/test) [mail](mailto:a@b.test)`,
    ].join('\n'))).toEqual([]);
    expect([...headingAnchors('# A `b`, c!\n# A b c')]).toEqual(['a-b-c', 'a-b-c-1']);
  });

  test('refuses relative images and links, another version, unpacked files, missing headings and missing repository files', () => {
    expect(check([
      '![rel](docs/figures/a.png)',
      '![old](https://cdn.jsdelivr.net/npm/shapeblend@1.2.2/docs/figures/a.png)',
      '![gone](https://cdn.jsdelivr.net/npm/shapeblend@1.2.3/docs/figures/b.png)',
      '[rel](docs/design.md) [nowhere](#nowhere)',
      `[missing](${repository}/blob/main/docs/missing.md)`,
    ].join('\n'))).toEqual([
      'X.md:1: image docs/figures/a.png: a relative image does not show on npm; use https://cdn.jsdelivr.net/npm/shapeblend@1.2.3/docs/figures/a.png',
      "X.md:2: image https://cdn.jsdelivr.net/npm/shapeblend@1.2.2/docs/figures/a.png: names version 1.2.2, but package.json's version is 1.2.3",
      'X.md:3: image https://cdn.jsdelivr.net/npm/shapeblend@1.2.3/docs/figures/b.png: docs/figures/b.png is not in the packed tarball (add it to package.json "files")',
      `X.md:4: link docs/design.md: a relative link does not resolve on npm; use ${repository}/blob/main/docs/design.md`,
      'X.md:4: link #nowhere: no heading has the anchor #nowhere',
      `X.md:5: link ${repository}/blob/main/docs/missing.md: docs/missing.md does not exist in the repository`,
    ]);
  });
});

describe('README.md', () => {
  test("package.json's repository and homepage are the GitHub repository the README's links name", () => {
    expect(pkg.repository).toEqual({ type: 'git', url: `git+${repository}.git` });
    expect(pkg.homepage).toBe(`${repository}#readme`);
    expect(pkg.bugs).toEqual({ url: `${repository}/issues` });
  });

  test('every image and link works on the npm page: figures from jsDelivr at this version and in the tarball', () => {
    const readme = readFileSync(join(root, 'README.md'), 'utf8');
    const packed = new Set(packedFileList());
    expect(packed.has('README.md')).toBe(true);
    expect(references(readme).filter((r) => r.kind === 'image').length, 'the README shows its figures').toBeGreaterThan(0);
    expect(linkProblems(readme, 'README.md', { name: pkg.name, version: pkg.version, packed, repository, checkout: root })).toEqual([]);
  }, 60_000);
});
