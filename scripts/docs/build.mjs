// `npm run docs`: the documentation site (VitePress) in docs/, with its generated parts made first.
//
//   docs/api/                  the API reference: TypeDoc + typedoc-plugin-markdown, from the TSDoc
//                              comments of every entry point in package.json "exports"
//   docs/cli.md                the CLI reference: `shapeblend help` and `shapeblend help COMMAND` for
//                              every command it lists, from the built CLI (dist/cli/main.js)
//   docs/public/gallery/*.json the gallery's blend documents, made by scripts/docs/gallery.ts
//                              (bundled from the package's TypeScript source with esbuild)
//   docs/public/shape-blend.js the element's browser build (dist/browser/shape-blend.js), which
//                              docs/gallery.md loads with a plain <script type="module">
//
// then `vitepress build docs` into docs/.vitepress/dist (VitePress fails on a dead link). All of
// these are generated: none is committed.
//
// dist/ comes from `npm run build`, run here when dist/ is missing or older than src/. Options:
//   --dev           generate, then serve the site with `vitepress dev` instead of building it
//   --no-build      never run `npm run build`; fail if dist/ is missing (the tests pass it, so
//                   that they do not rebuild dist/ under the other suites)
//   --docs DIR      the site's source folder (default docs/), e.g. a copy with extra pages
//   --out DIR       VitePress's output folder (default DIR/.vitepress/dist)
//   --base PATH     the site's base path (default $DOCS_BASE or /), e.g. /shapeblend/ for a
//                   GitHub Pages project site
//   --only-generate generate the parts above and stop (no VitePress)
//   --port N, --host H  where --dev serves (VitePress's defaults: 5173, localhost)
import { spawnSync } from 'node:child_process';
import { copyFileSync, existsSync, readdirSync, readFileSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { join, relative, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { build as esbuild } from 'esbuild';
import { Application } from 'typedoc';

const root = resolve(import.meta.dirname, '../..');
const argv = process.argv.slice(2);
const flag = (name) => argv.includes(name);
const value = (name) => {
  const at = argv.indexOf(name);
  if (at < 0) return undefined;
  const v = argv[at + 1];
  if (v === undefined || v.startsWith('--')) fail(`${name} needs a value`);
  return v;
};
const VALUED = ['--docs', '--out', '--base', '--port', '--host'];
const KNOWN = new Set(['--dev', '--no-build', '--only-generate', ...VALUED]);
for (const [i, a] of argv.entries()) {
  if (a.startsWith('--') && !KNOWN.has(a)) fail(`unknown option ${a} (known: ${[...KNOWN].join(', ')})`);
  if (!a.startsWith('--') && !VALUED.includes(argv[i - 1])) fail(`unexpected argument ${a}`);
}
const docs = resolve(value('--docs') ?? join(root, 'docs'));
const outDir = value('--out') ? resolve(value('--out')) : undefined;
const base = value('--base') ?? process.env.DOCS_BASE ?? '/';
if (!/^\/(.*\/)?$/.test(base)) fail(`the base path must start and end with "/", got ${JSON.stringify(base)}`);

function fail(message) {
  console.error(`npm run docs: ${message}`);
  process.exit(1);
}

function run(cmd, args, options = {}) {
  const r = spawnSync(cmd, args, { cwd: root, stdio: 'inherit', ...options });
  if (r.error) fail(`${cmd} ${args.join(' ')}: ${r.error.message}`);
  if (r.status !== 0) fail(`${cmd} ${args.join(' ')} exited with ${r.status ?? r.signal}`);
  return r;
}

const timings = [];
async function step(name, fn) {
  const t0 = performance.now();
  const r = await fn();
  timings.push(`${name} ${((performance.now() - t0) / 1000).toFixed(1)} s`);
  return r;
}

// ---- dist/: the built CLI and browser build ---------------------------------------------------

const CLI = join(root, 'dist/cli/main.js');
const BROWSER = join(root, 'dist/browser/shape-blend.js');

/** The newest modification time of a file under dir (0 for an empty or missing dir). */
function newest(dir) {
  if (!existsSync(dir)) return 0;
  let t = 0;
  for (const e of readdirSync(dir, { withFileTypes: true, recursive: true })) {
    if (e.isFile()) t = Math.max(t, statSync(join(e.parentPath, e.name)).mtimeMs);
  }
  return t;
}

await step('dist', () => {
  const missing = [CLI, BROWSER].filter((f) => !existsSync(f));
  const stale = missing.length === 0 && newest(join(root, 'src')) > Math.min(statSync(CLI).mtimeMs, statSync(BROWSER).mtimeMs);
  if (flag('--no-build')) {
    if (missing.length) fail(`${missing.map((f) => relative(root, f)).join(' and ')} missing: run \`npm run build\` first (--no-build was given)`);
    if (stale) console.warn('npm run docs: note: dist/ is older than src/; the CLI page and the element are from the last `npm run build`');
    return;
  }
  if (missing.length || stale) {
    console.log(`npm run docs: ${missing.length ? `${missing.map((f) => relative(root, f)).join(' and ')} missing` : 'dist/ older than src/'}: running npm run build`);
    run('npm', ['run', 'build', '--silent']);
  }
});

// ---- (a) the API reference ------------------------------------------------------------------------

/**
 * The public entry points, from package.json "exports": each subpath's declarations
 * (./dist/X.d.ts) map back to the source file src/X.ts. Subpaths without a source module
 * (./vite/client is a hand-written .d.ts, the schema and package.json are files) are left out.
 */
function entryPoints() {
  const pkg = JSON.parse(readFileSync(join(root, 'package.json'), 'utf8'));
  const out = [];
  for (const [subpath, target] of Object.entries(pkg.exports)) {
    const types = typeof target === 'object' ? target.types : undefined;
    const m = typeof types === 'string' ? /^\.\/dist\/(.+)\.d\.ts$/.exec(types) : null;
    if (!m) continue;
    const src = join(root, 'src', `${m[1]}.ts`);
    if (!existsSync(src)) fail(`package.json exports "${subpath}" has types ${types}, but ${relative(root, src)} does not exist`);
    out.push({ subpath, name: subpath === '.' ? pkg.name : `${pkg.name}/${subpath.slice(2)}`, src });
  }
  return out;
}

await step('api', async () => {
  const entries = entryPoints();
  const apiDir = join(docs, 'api');
  rmSync(apiDir, { recursive: true, force: true });
  const app = await Application.bootstrapWithPlugins({
    entryPoints: entries.map((e) => e.src),
    tsconfig: join(root, 'tsconfig.build.json'),
    plugin: ['typedoc-plugin-markdown'],
    out: apiDir,
    readme: 'none',
    name: 'API reference',
    entryFileName: 'index',
    excludePrivate: true,
    excludeInternal: true,
    // Members a class inherits from the DOM (HTMLElement's hundreds) are the platform's, not ours.
    excludeExternals: true,
    // Source links to the repository's files on GitHub (the site holds no src/).
    sourceLinkTemplate: 'https://github.com/shapeblend/shapeblend/blob/{gitRevision}/{path}#L{line}',
    gitRevision: 'main',
    // Plain TSDoc in this repo uses words like @keyframes in prose: warnings, not errors.
    logLevel: 'Warn',
    hidePageHeader: true,
    hideBreadcrumbs: false,
    useCodeBlocks: true,
    parametersFormat: 'table',
    interfacePropertiesFormat: 'table',
    classPropertiesFormat: 'table',
    enumMembersFormat: 'table',
    typeDeclarationFormat: 'table',
    sanitizeComments: true,
  });
  // Modules are named as one imports them (shapeblend/player), not by their file (player/index).
  const byFile = new Map(entries.map((e) => [e.src, e.name]));
  app.converter.on('resolveBegin', (context) => {
    for (const mod of context.project.children ?? []) {
      const file = mod.sources?.[0]?.fullFileName;
      const name = file && byFile.get(resolve(file));
      if (name) mod.name = name;
    }
  });
  const project = await app.convert();
  if (!project || app.logger.hasErrors()) fail('TypeDoc could not convert the entry points (errors above)');
  app.validate(project);
  if (app.logger.hasErrors()) fail('TypeDoc validation failed (errors above)');
  await app.generateOutputs(project);
  if (app.logger.hasErrors()) fail('TypeDoc could not write the API reference (errors above)');
  const names = new Set((project.children ?? []).map((m) => m.name));
  const lost = entries.filter((e) => !names.has(e.name));
  if (lost.length) fail(`TypeDoc gave no module for ${lost.map((e) => e.name).join(', ')}`);
});

// ---- (b) the CLI reference ------------------------------------------------------------------------

/** `shapeblend ARGS`'s standard output; a non-zero exit fails the build. */
function cli(...args) {
  const r = spawnSync(process.execPath, [CLI, ...args], { cwd: root, encoding: 'utf8', env: { ...process.env, NO_COLOR: '1', FORCE_COLOR: '0' } });
  if (r.status !== 0) fail(`shapeblend ${args.join(' ')} exited with ${r.status ?? r.signal}: ${r.stderr}`);
  return r.stdout.replace(/\s+$/, '') + '\n';
}

/** The commands `shapeblend help` lists in its usage lines ("  shapeblend NAME …"), in its order. */
function helpCommands(help) {
  const names = [];
  for (const m of help.matchAll(/^ {2}shapeblend ([a-z][a-z-]*)\b/gm)) if (m[1] !== 'help' && !names.includes(m[1])) names.push(m[1]);
  return names;
}

/** A fence long enough for the text (help text has no backticks now, but could). */
function fenced(text) {
  const longest = Math.max(2, ...[...text.matchAll(/`+/g)].map((m) => m[0].length));
  const fence = '`'.repeat(longest + 1);
  return `${fence}text\n${text}${fence}\n`;
}

await step('cli', () => {
  const overview = cli('help');
  const commands = helpCommands(overview);
  if (commands.length === 0) fail('`shapeblend help` lists no commands (its usage lines changed?)');
  const page = [
    '---',
    'outline: [2, 2]',
    '---',
    '',
    '<!-- Generated by scripts/docs/build.mjs (npm run docs) from `shapeblend help`: edit the CLI\'s help text (src/cli), not this page. -->',
    '',
    '# CLI reference',
    '',
    'The `shapeblend` command, installed with the package (`npx shapeblend …`). This page is its own',
    'help, as `shapeblend help` and `shapeblend help COMMAND` print it.',
    '',
    '## Overview',
    '',
    fenced(overview),
    ...commands.flatMap((c) => [`## ${c}`, '', fenced(cli('help', c))]),
  ].join('\n');
  writeFileSync(join(docs, 'cli.md'), page);
});

// ---- (c) the gallery's documents and the element --------------------------------------------------

await step('gallery', async () => {
  const bundle = join(root, 'bench/.out/docs-gallery.mjs');
  await esbuild({
    entryPoints: [join(root, 'scripts/docs/gallery.ts')], bundle: true, platform: 'node', format: 'esm', target: 'node20',
    outfile: bundle, packages: 'external', logLevel: 'error',
  });
  const { writeGallery } = await import(`${pathToFileURL(bundle).href}?t=${Date.now()}`);
  const wrote = writeGallery(join(docs, 'public/gallery'), root);
  for (const w of wrote) console.log(`  public/gallery/${w.file}: ${w.made}`);
  copyFileSync(BROWSER, join(docs, 'public/shape-blend.js'));
});

// ---- (d) the site ------------------------------------------------------------------------------------

const vitepress = join(root, 'node_modules/vitepress/bin/vitepress.js');
const env = { ...process.env, DOCS_BASE: base, DOCS_REPO: root };
if (flag('--only-generate')) {
  console.log(`npm run docs: generated (${timings.join(', ')})`);
} else if (flag('--dev')) {
  console.log(`npm run docs: generated (${timings.join(', ')}); serving ${relative(root, docs) || '.'}`);
  const serve = [...(value('--port') ? ['--port', value('--port')] : []), ...(value('--host') ? ['--host', value('--host')] : [])];
  run(process.execPath, [vitepress, 'dev', docs, ...serve], { env });
} else {
  await step('vitepress', () => run(process.execPath, [vitepress, 'build', docs, ...(outDir ? ['--outDir', outDir] : [])], { env }));
  console.log(`npm run docs: built ${relative(root, outDir ?? join(docs, '.vitepress/dist'))} (${timings.join(', ')})`);
}
