// The documentation site (VitePress), built by `npm run docs` (scripts/docs/build.mjs), which first
// generates api/ (TypeDoc), cli.md (`shapeblend help`), public/gallery/ and public/shape-blend.js.
//
// Links: VitePress fails the build on a dead link between pages (kept on). The pages also cite
// the repository's own files (../src/…, ../test/…, ../README.md), which are not part of the site:
// a markdown-it rule rewrites every relative link that leaves the site's folder to that file on
// GitHub, and fails the build when the file is not in the repository, so those links stay checked.
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, relative, resolve, sep } from 'node:path';
import { defineConfig, type DefaultTheme, type MarkdownRenderer } from 'vitepress';

const site = resolve(import.meta.dirname, '..');
// The repository; the site's pages link to its files as docs/ pages would (../src/…). A copy of
// the site elsewhere (scripts/docs/build.mjs --docs DIR) is given it by DOCS_REPO.
const repoRoot = resolve(process.env.DOCS_REPO || join(site, '..'));
const siteInRepo = join(repoRoot, 'docs');
const REPO = 'https://github.com/shapeblend/shapeblend';
const BRANCH = 'main';
const base = process.env.DOCS_BASE || '/';

// ---- links to repository files outside the site ----------------------------------------------

const EXTERNAL = /^[a-z][a-z0-9+.-]*:|^\/\//i;

/**
 * Rewrites relative links from a page to a file outside the site's folder (`../src/x.ts#L3`) to
 * that file on GitHub (blob for a file, tree for a folder). A link to a file that does not exist
 * throws: the build fails naming the page and the link, as VitePress does for a dead page link.
 */
function repoLinks(md: MarkdownRenderer): void {
  md.core.ruler.push('shapeblend_repo_links', (state) => {
    const env = state.env as { path?: string; realPath?: string; relativePath?: string };
    const page = env.realPath ?? env.path;
    if (!page) return;
    const visit = (tokens: typeof state.tokens) => {
      for (const token of tokens) {
        if (token.children) visit(token.children);
        if (token.type !== 'link_open') continue;
        const href = token.attrGet('href');
        if (!href || href.startsWith('#') || href.startsWith('/') || EXTERNAL.test(href)) continue;
        const [path, hash = ''] = href.split(/(?=[?#])/, 2);
        const inSite = resolve(dirname(page), decodeURIComponent(path));
        if (inSite === site || inSite.startsWith(site + sep)) continue;
        const target = resolve(siteInRepo, relative(site, inSite));
        const rel = relative(repoRoot, target);
        if (rel.startsWith('..')) throw new Error(`${env.relativePath}: the link ${href} leaves the repository`);
        if (!existsSync(target)) throw new Error(`${env.relativePath}: dead link ${href} (no ${rel} in the repository)`);
        const kind = statSync(target).isDirectory() ? 'tree' : 'blob';
        token.attrSet('href', `${REPO}/${kind}/${BRANCH}/${rel.split(sep).join('/')}${hash}`);
      }
    };
    visit(state.tokens);
  });
}

// ---- stray angle brackets ---------------------------------------------------------------------

/** The HTML elements the pages may write inline; a lowercase tag not among them is text. */
const HTML_TAGS = new Set(('a abbr b bdi bdo br cite code data del dfn em i img input ins kbd label mark q s samp small span ' +
  'strong sub sup time u var wbr video audio source picture svg path details summary div p figure figcaption table ' +
  'thead tbody tr td th ul ol li pre blockquote hr h1 h2 h3 h4 h5 h6 iframe button select option textarea canvas ' +
  'template slot script style noscript').split(' '));

/**
 * Pages are compiled as Vue templates, so an inline "<name>" that markdown-it reads as an HTML
 * tag but that is only prose (design.md's "(\"<change>, shared ink kept still\")") would be an
 * element without its end tag, and the build would fail. Such a tag is turned back into text:
 * known HTML elements, custom elements (a dash in the name) and Vue components (capitalised) stay.
 */
function proseTags(md: MarkdownRenderer): void {
  md.core.ruler.push('shapeblend_prose_tags', (state) => {
    const visit = (tokens: typeof state.tokens) => {
      for (const token of tokens) {
        if (token.children) visit(token.children);
        if (token.type !== 'html_inline') continue;
        const m = /^<\/?([A-Za-z][\w-]*)/.exec(token.content);
        if (!m || HTML_TAGS.has(m[1]) || m[1].includes('-') || /^[A-Z]/.test(m[1])) continue;
        token.type = 'text';
      }
    };
    visit(state.tokens);
  });
}

// ---- sidebar ------------------------------------------------------------------------------------------

/** The page's first "# " heading (its title), or the fallback when the page is missing or has none. */
function titleOf(file: string, fallback: string): string {
  const path = join(site, file);
  if (!existsSync(path)) return fallback;
  const h1 = /^# (.+)$/m.exec(readFileSync(path, 'utf8'));
  return h1 ? h1[1].replace(/`/g, '').trim() : fallback;
}

const page = (file: string, fallback: string): DefaultTheme.SidebarItem => ({
  text: titleOf(file, fallback),
  link: `/${file.replace(/(^|\/)index\.md$/, '$1').replace(/\.md$/, '')}`,
});

const GUIDE: DefaultTheme.SidebarItem[] = [
  page('guide/getting-started.md', 'Getting started'),
  page('guide/react-vue.md', 'React and Vue'),
  page('guide/element.md', 'A custom element'),
  page('guide/vite.md', 'Vite and Rollup'),
  page('guide/animation-libraries.md', 'With animation libraries'),
  page('guide/exports.md', 'Exports'),
  page('guide/sequences.md', 'Sequences'),
  page('guide/text.md', 'Text'),
  page('guide/command-line.md', 'Command line'),
  page('guide/quality.md', 'How good, how fast'),
  page('guide/how-it-works.md', 'How it works'),
  page('guide/limits.md', 'Accuracy and limits'),
];

/**
 * The API reference's sidebar, read from what TypeDoc wrote: one entry per module (api/<module>/
 * index.md, named as it is imported, e.g. shapeblend/player). The module pages list their
 * members; listing all of them here too would put some 250 links into every page of the site.
 */
function apiSidebar(): DefaultTheme.SidebarItem[] {
  const api = join(site, 'api');
  if (!existsSync(api)) return [{ text: 'API reference (run npm run docs to generate it)', link: '/api/' }];
  const modules: DefaultTheme.SidebarItem[] = [];
  const walk = (dir: string) => {
    const here = relative(api, dir).split(sep).join('/');
    if (here && existsSync(join(dir, 'index.md'))) modules.push({ text: here, link: `/api/${here}/` });
    for (const d of readdirSync(dir).sort()) if (statSync(join(dir, d)).isDirectory()) walk(join(dir, d));
  };
  walk(api);
  modules.sort((a, b) => (a.text! < b.text! ? -1 : 1));
  return [{ text: 'API reference', link: '/api/', items: modules }];
}

const MAIN: DefaultTheme.SidebarItem[] = [
  { text: 'Guide', items: GUIDE },
  {
    text: 'Reference',
    items: [
      page('format.md', 'The blend document'),
      { text: 'API reference', link: '/api/' },
      page('cli.md', 'CLI reference'),
    ],
  },
  {
    text: 'More',
    items: [
      page('recipes.md', 'Recipes'),
      page('gallery.md', 'Gallery'),
      page('design.md', 'Design'),
    ],
  },
];

export default defineConfig({
  title: 'shapeblend',
  description: 'Least-work shape blending of 2-D outlines (Sederberg & Greenwood): morph any two vector outlines into each other.',
  base,
  lang: 'en',
  // README.md is the package's front page on npm and GitHub, not a page of the site.
  srcExclude: ['README.md', '**/README.md'],
  lastUpdated: false,
  markdown: {
    config: (md) => {
      repoLinks(md);
      proseTags(md);
    },
    // design.md's maths is plain Unicode text; no KaTeX needed.
  },
  vite: {
    // The one large chunk is the local search index (design.md and the API reference), which the
    // page loads only when the search box opens.
    build: { chunkSizeWarningLimit: 1500 },
  },
  vue: {
    // <shape-blend> is the package's custom element (gallery.md), not a Vue component.
    template: { compilerOptions: { isCustomElement: (tag) => tag === 'shape-blend' } },
  },
  themeConfig: {
    nav: [
      { text: 'Guide', link: '/guide/getting-started', activeMatch: '^/guide/' },
      { text: 'Format', link: '/format' },
      { text: 'API', link: '/api/', activeMatch: '^/api/' },
      { text: 'CLI', link: '/cli' },
      { text: 'Recipes', link: '/recipes' },
      { text: 'Gallery', link: '/gallery' },
      { text: 'Design', link: '/design' },
    ],
    sidebar: {
      '/api/': apiSidebar(),
      '/': MAIN,
    },
    outline: { level: [2, 3] },
    socialLinks: [{ icon: 'github', link: REPO }],
    search: { provider: 'local' },
  },
  // The gallery loads the element's browser build as a page without a bundler would: a plain
  // module script (the site's base path in front, which VitePress does not add to head tags).
  transformPageData(pageData) {
    if (pageData.relativePath !== 'gallery.md') return;
    const head = (pageData.frontmatter.head ??= []) as unknown[];
    head.push(['script', { type: 'module', src: `${base}shape-blend.js` }]);
  },
});
