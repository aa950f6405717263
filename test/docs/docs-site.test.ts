// The documentation site (issue 26 item 8): `npm run docs` builds it, and what it builds holds
// together. One build (scripts/docs/build.mjs, into a temporary folder, under a base path that is
// not "/" so that a link written without the base shows up), then:
//   - the build succeeds: VitePress fails on a dead link between pages, the site's markdown-it
//     rule on a link to a repository file that does not exist (docs/.vitepress/config.ts);
//   - every internal href and src in the built HTML is a built file, and its #anchor an id there;
//   - every code block in a docs page marked `<!-- snippet: FILE -->` is that file verbatim;
//   - the API reference has a page per entry point in package.json "exports", naming known exports;
//   - the CLI page has a section for every command `shapeblend help` lists;
//   - the gallery shows every gallery document, each one the decoder accepts, and loads the element.
// It needs dist/ (`npm run build`, which `npm test` runs first) and does not rebuild it, so as not
// to replace dist/ under the suites running beside it.
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readdirSync, readFileSync, rmSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, posix, relative, resolve, sep } from 'node:path';
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { decodeDocument } from '../../src/format/index.js';
import { decodeSequence } from '../../src/format/decode-sequence.js';
import { markedSnippets } from '../helpers/snippets.js';

const repo = resolve(import.meta.dirname, '../..');
const docs = join(repo, 'docs');
const BASE = '/sb-docs-test/';
const CLI = join(repo, 'dist/cli/main.js');

let out = '';
let build: { status: number | null; output: string } = { status: null, output: '' };

beforeAll(() => {
  out = mkdtempSync(join(tmpdir(), 'shapeblend-docs-'));
  const r = spawnSync(process.execPath, [join(repo, 'scripts/docs/build.mjs'), '--no-build', '--base', BASE, '--out', out], {
    cwd: repo, encoding: 'utf8', timeout: 280_000, env: { ...process.env, NO_COLOR: '1', FORCE_COLOR: '0' },
  });
  const output = `${r.stdout ?? ''}${r.stderr ?? ''}`;
  build = { status: r.status, output: r.error ? `${r.error.message}\n${output}` : output };
}, 300_000);

afterAll(() => {
  if (out) rmSync(out, { recursive: true, force: true });
});

/** The build's output, kept to what a reader needs to see why it failed (TypeDoc's warnings dropped). */
function buildLog(): string {
  const lines = build.output.split('\n').filter((l) => l.trim() && !/\[warning\]|^\s*\d*\s{4,}/.test(l));
  return lines.slice(-40).join('\n');
}

/** Fails every check after the first with one clear line when the site did not build. */
function requireBuild(): void {
  if (build.status !== 0) throw new Error(`the docs site did not build (npm run docs exited with ${build.status}), so this cannot be checked`);
}

function files(dir: string, ext: string): string[] {
  return readdirSync(dir, { recursive: true, withFileTypes: true })
    .filter((e) => e.isFile() && e.name.endsWith(ext))
    .map((e) => join(e.parentPath, e.name));
}

const decodeHtml = (s: string) => s.replace(/&amp;/g, '&').replace(/&quot;/g, '"').replace(/&#39;/g, "'").replace(/&lt;/g, '<').replace(/&gt;/g, '>');

/** The ids of a built page (heading anchors, the API reference's member anchors). */
const idsCache = new Map<string, Set<string>>();
function idsOf(file: string): Set<string> {
  let ids = idsCache.get(file);
  if (!ids) {
    ids = new Set([...readFileSync(file, 'utf8').matchAll(/\sid="([^"]*)"/g)].map((m) => decodeHtml(m[1])));
    idsCache.set(file, ids);
  }
  return ids;
}

/** The built file a site path (below the base, no query or hash) is served from, or null. */
function builtFile(path: string): string | null {
  const p = decodeURIComponent(path);
  const candidates = p === '' || p.endsWith('/') ? [`${p}index.html`] : [p, `${p}.html`];
  for (const c of candidates) {
    const f = join(out, ...c.split('/'));
    if (existsSync(f) && statSync(f).isFile()) return f;
  }
  return null;
}

describe('the docs site', () => {
  test('builds with npm run docs (VitePress fails on dead links)', () => {
    expect(build.status, `npm run docs failed:\n${buildLog()}`).toBe(0);
    expect(existsSync(join(out, 'index.html'))).toBe(true);
  });

  test('every internal link and asset in the built HTML resolves to a built file (and its anchor to an id)', () => {
    requireBuild();
    const broken: string[] = [];
    const pages = files(out, '.html');
    expect(pages.length).toBeGreaterThan(20);
    let checked = 0;
    for (const page of pages) {
      const html = readFileSync(page, 'utf8');
      const from = relative(out, page).split(sep).join('/');
      for (const m of html.matchAll(/\s(href|src)="([^"]*)"/g)) {
        const url = decodeHtml(m[2]);
        if (/^[a-z][a-z0-9+.-]*:|^\/\//i.test(url)) continue; // another site, mailto:, data:
        const [, pathPart = '', hash = ''] = /^([^?#]*)(?:\?[^#]*)?(?:#(.*))?$/.exec(url) ?? [];
        let sitePath: string;
        if (pathPart === '') sitePath = from; // "#anchor" on this page
        else if (pathPart.startsWith('/')) {
          if (!pathPart.startsWith(BASE)) {
            broken.push(`${from}: ${url} (not under the base path ${BASE})`);
            continue;
          }
          sitePath = pathPart.slice(BASE.length);
        } else sitePath = posix.normalize(posix.join(posix.dirname(from), pathPart));
        checked++;
        const file = builtFile(sitePath);
        if (!file) broken.push(`${from}: ${url} (no such file in the built site)`);
        else if (hash && file.endsWith('.html') && !idsOf(file).has(decodeURIComponent(hash))) broken.push(`${from}: ${url} (no id "${decodeURIComponent(hash)}" on that page)`);
      }
    }
    expect(checked).toBeGreaterThan(1000);
    expect(broken, `${broken.length} broken links:\n${broken.slice(0, 60).join('\n')}`).toEqual([]);
  });

  test('every code block marked <!-- snippet: FILE --> in a docs page is that file verbatim', () => {
    const pages = files(docs, '.md').filter((f) => !relative(docs, f).split(sep).some((p) => p === 'api' || p.startsWith('.')));
    const marked = pages.flatMap((page) => markedSnippets(readFileSync(page, 'utf8')).map((s) => ({ page: relative(repo, page), ...s })));
    expect(marked.length, 'the docs quote at least one snippet file').toBeGreaterThan(0);
    for (const s of marked) {
      const path = resolve(repo, s.file);
      expect(existsSync(path), `${s.page}: ${s.file} exists`).toBe(true);
      expect(s.body, `${s.page}: the block marked ${s.file} is that file verbatim`).toBe(readFileSync(path, 'utf8'));
    }
  });

  test('the API reference has a page per entry point in package.json "exports", naming known exports', () => {
    requireBuild();
    const pkg = JSON.parse(readFileSync(join(repo, 'package.json'), 'utf8')) as { exports: Record<string, unknown> };
    const modules = Object.entries(pkg.exports)
      .filter(([, t]) => typeof t === 'object' && t !== null && /^\.\/dist\/.+\.d\.ts$/.test(String((t as { types?: string }).types)))
      .map(([subpath]) => (subpath === '.' ? 'shapeblend' : `shapeblend/${subpath.slice(2)}`));
    expect(modules).toEqual(expect.arrayContaining(['shapeblend', 'shapeblend/kernel', 'shapeblend/player', 'shapeblend/text', 'shapeblend/react', 'shapeblend/vue', 'shapeblend/element', 'shapeblend/export', 'shapeblend/vite']));
    for (const m of modules) {
      expect(existsSync(join(docs, 'api', m, 'index.md')), `docs/api/${m}/index.md`).toBe(true);
      expect(existsSync(join(out, 'api', m, 'index.html')), `api/${m}/index.html is built`).toBe(true);
    }
    const KNOWN: Array<[string, string]> = [
      ['shapeblend', 'functions/blend'], ['shapeblend', 'functions/blendSequence'], ['shapeblend', 'classes/FormatError'],
      ['shapeblend/player', 'functions/pathAt'], ['shapeblend/text', 'functions/shapeFromText'],
      ['shapeblend/react', 'functions/ShapeBlend'], ['shapeblend/vue', 'variables/ShapeBlend'], ['shapeblend/element', 'classes/ShapeBlendElement'],
    ];
    for (const [m, member] of KNOWN) {
      const index = readFileSync(join(docs, 'api', m, 'index.md'), 'utf8');
      expect(index, `the ${m} page lists ${member}`).toContain(`(${member}.md)`);
      expect(existsSync(join(out, 'api', m, `${member}.html`)), `api/${m}/${member}.html is built`).toBe(true);
    }
    // The TSDoc text itself is there, not only the signatures.
    expect(readFileSync(join(docs, 'api/shapeblend/functions/blend.md'), 'utf8')).toMatch(/least-work/i);
  });

  test('the CLI page has a section for every command of `shapeblend help`, with its help text', () => {
    requireBuild();
    const help = spawnSync(process.execPath, [CLI, 'help'], { encoding: 'utf8' });
    expect(help.status).toBe(0);
    const commands = [...new Set([...help.stdout.matchAll(/^ {2}shapeblend ([a-z][a-z-]*)\b/gm)].map((m) => m[1]).filter((c) => c !== 'help'))];
    expect(commands).toEqual(expect.arrayContaining(['blend', 'batch', 'inspect', 'render', 'outline', 'export']));
    const page = readFileSync(join(docs, 'cli.md'), 'utf8');
    const html = readFileSync(join(out, 'cli.html'), 'utf8');
    for (const c of commands) {
      expect(page, `docs/cli.md has a section for ${c}`).toMatch(new RegExp(`^## ${c}$`, 'm'));
      expect(idsOf(join(out, 'cli.html')).has(c), `cli.html has the anchor #${c}`).toBe(true);
      const usage = spawnSync(process.execPath, [CLI, 'help', c], { encoding: 'utf8' }).stdout.split('\n')[0];
      expect(page, `docs/cli.md quotes \`shapeblend help ${c}\``).toContain(usage);
    }
    expect(html).toContain('Exit codes');
  });

  test('the gallery shows every gallery document, each a document the decoder accepts, with the element loaded', () => {
    requireBuild();
    const html = readFileSync(join(out, 'gallery.html'), 'utf8');
    expect(html, 'the page loads the browser build with the base path').toMatch(new RegExp(`<script type="module" src="${BASE}shape-blend\\.js"`));
    expect(existsSync(join(out, 'shape-blend.js'))).toBe(true);
    const shown = [...html.matchAll(/<shape-blend\b[^>]*\ssrc="([^"]*)"/g)].map((m) => decodeHtml(m[1]));
    const made = readdirSync(join(docs, 'public/gallery')).filter((f) => f.endsWith('.json')).sort();
    expect(made.length).toBeGreaterThanOrEqual(5);
    expect(shown.map((s) => s.replace(`${BASE}gallery/`, '')).sort(), 'every document is shown once, under the base path').toEqual(made);
    for (const src of shown) {
      const file = join(out, src.slice(BASE.length));
      expect(existsSync(file), `${src} is built`).toBe(true);
      const doc = JSON.parse(readFileSync(file, 'utf8')) as { format?: string };
      if (doc.format === 'shapeblend-sequence') expect(() => decodeSequence(doc), src).not.toThrow();
      else expect(() => decodeDocument(doc), src).not.toThrow();
    }
  });
});
