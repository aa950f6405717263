// shapeblend/vite: a Vite (and Rollup, Rolldown) plugin that blends two outlines at build time.
//
//   import doc from './cat.svg?to=./dog.svg&stretch=2&morph';
//
// becomes a module `export default <the blend document>`: the bundle gets the document, and the
// page draws it with shapeblend/player; the core never reaches the browser. Both inputs are read
// by the command line's loader (SVG files, elements by #id, font glyphs as FONT.woff:G, texts as
// FONT.woff:"TEXT", two of which blend letter by letter) and blended as `shapeblend blend` blends
// them; both files are watched, and each document is cached by the hash of the files' bytes, the
// options and the package version (a bounded cache: least recently used entries are evicted past
// its limits).
// What a morph may read is fenced (src/vite/fence.ts): folders compared after links are resolved,
// and Vite's server.fs.deny applied, in dev and in builds alike. Each morph's reading and blending
// runs in a worker thread with a time limit (src/vite/blend-pool.ts), and a dev server's URL that
// no module imports may not ask for costlier options than DEV_QUERY_BOUNDS (src/vite/morph.ts).
//
// This module imports no bundler (the plugin's types are structural, so it fits Vite's and
// Rollup's plugin types alike) and none of the core: the core is loaded by the first morph import.
// Types of the imports: shapeblend/vite/client (src/vite/client.d.ts).

import { existsSync, readFileSync } from 'node:fs';
import { dirname, extname, isAbsolute, join, relative, resolve, sep } from 'node:path';
import type { BlendOptions } from '../blend/blend-options.js';
import { denyList, isInside, realPath, type DenyList } from './fence.js';
import { ShapeblendImportError } from './import-error.js';
import type { MorphJob } from './morph.js';
import { canonicalId, isMorphSpecifier, isTextPick, MorphSpecifierError, parseMorphSpecifier } from './specifier.js';
import { parseQuotedText, TextSpecError } from '../cli/input/text-spec.js';

export { ShapeblendImportError, type ShapeblendImportErrorCode } from './import-error.js';

/** The plugin's configuration. */
export interface ShapeblendPluginOptions {
  /**
   * blend() options for every morph import, and for two texts blendText's `pairing` and
   * `align`; an import's query overrides them one by one.
   */
  readonly options?: BlendOptions & { readonly pairing?: 'position' | 'lcs'; readonly align?: 'start' | 'center' | 'end' };
  /**
   * The files a morph may read: folders (absolute, or relative to the root) and regular
   * expressions tested on absolute paths, both compared with the file's real path (symbolic
   * links resolved). Default: Vite's `server.fs.allow` (the workspace around the root), or the
   * working directory under plain Rollup (Rolldown: its `cwd`). A file elsewhere is an
   * `outside-include` error, and under Vite a file that Vite's `server.fs.deny` matches (.env,
   * keys, .git/, …) is an `fs-deny` error wherever it is, so a dev server's URL cannot make the
   * plugin read a file that Vite would not serve.
   */
  readonly include?: string | RegExp | ReadonlyArray<string | RegExp>;
  /**
   * Where documents are cached: a folder (relative to the root), or false for no cache.
   * Default `<Vite's cacheDir>/shapeblend` (node_modules/.vite/shapeblend), or
   * node_modules/.vite/shapeblend in that working directory under plain Rollup or Rolldown.
   */
  readonly cacheDir?: string | false;
  /**
   * Blend the files' coordinates as they are, instead of mapping the second SVG's viewBox onto
   * the first's (the CLI's --raw-coordinates) [false]. An import's `rawCoordinates` overrides it.
   */
  readonly rawCoordinates?: boolean;
  /**
   * Seconds one morph's loading and blending may take before its worker thread is stopped and
   * the import fails as `morph-timeout`, or false for no limit [30].
   */
  readonly timeout?: number | false;
  /** How much the cache may hold: entries [1000] and bytes of all entries [100 MiB]. */
  readonly cacheLimit?: { readonly entries?: number; readonly bytes?: number };
}

/** What the plugin uses of a bundler's plugin context (Vite's, Rollup's and Rolldown's have it). */
export interface MorphPluginContext {
  resolve(source: string, importer?: string, options?: { skipSelf?: boolean }): Promise<{ id: string; external?: boolean | string } | null>;
  addWatchFile(id: string): void;
  warn(message: string): void;
  error(error: Error | string): never;
  getModuleInfo?(id: string): { readonly importers: readonly string[] } | null;
}

/** What the plugin reads of Vite's resolved configuration. */
export interface MorphViteConfig {
  readonly root: string;
  readonly cacheDir?: string;
  /** 'serve' for the dev server (its URLs are anyone's who reaches it), 'build' for a build. */
  readonly command?: string;
  readonly server?: { readonly fs?: { readonly allow?: readonly string[]; readonly deny?: readonly string[] } };
  /** Vite's compiled matcher of server.fs.deny (present, untyped, on Vite's resolved configuration). */
  readonly fsDenyGlob?: unknown;
}

/** The plugin object (a Vite plugin and a Rollup plugin). */
export interface ShapeblendPlugin {
  readonly name: 'shapeblend';
  readonly enforce: 'pre';
  configResolved(config: MorphViteConfig): void;
  buildStart(options: { readonly cwd?: string }): void;
  resolveId(this: MorphPluginContext, source: string, importer: string | undefined): Promise<string | null>;
  load(this: MorphPluginContext, id: string): Promise<{ code: string; map: { mappings: '' }; moduleType: 'js' } | null>;
  outputOptions(options: MorphOutputOptions): MorphOutputOptions;
}

/** What the plugin reads and sets of a bundler's output options (Vite's, Rollup's, Rolldown's). */
export interface MorphOutputOptions {
  readonly chunkFileNames?: string | ((chunk: MorphChunkInfo) => string);
  readonly [key: string]: unknown;
}

/** What the plugin reads of a chunk when it names it. */
export interface MorphChunkInfo {
  readonly facadeModuleId?: string | null;
  readonly moduleIds?: readonly string[];
  readonly [key: string]: unknown;
}

/**
 * The [name] of a chunk that is one morph (a dynamic import of it): the two inputs' file names
 * and picks, as `cat-to-dog` or `Courier-a-to-Tinos-a`, letters, digits, - and _ only. A
 * bundler names a chunk after its module id, which holds both inputs' absolute paths: that name
 * leaked the build machine's folders and changed from one checkout to another.
 */
export function morphChunkName(id: string): string | null {
  if (!isMorphSpecifier(id)) return null;
  let spec;
  try {
    spec = parseMorphSpecifier(id);
  } catch {
    return null;
  }
  const part = (p: { file: string; pick: string }) => {
    const base = p.file.slice(Math.max(p.file.lastIndexOf('/'), p.file.lastIndexOf('\\')) + 1).replace(/\.[^.]*$/, '');
    // A text's quotes are not part of its name: Courier-Hello.
    const pick = isTextPick(p.pick) ? p.pick.slice(2, p.pick.endsWith('"') ? -1 : undefined) : p.pick.slice(1);
    return (base + (p.pick ? `-${pick}` : '')).replace(/[^A-Za-z0-9_-]+/g, '_').slice(0, 40);
  };
  return `${part(spec.from)}-to-${part(spec.to)}`;
}

/** Extensions a morph input may have: SVG files and the fonts the CLI reads. */
const INPUT_EXTENSIONS = new Set(['.svg', '.otf', '.ttf', '.woff', '.woff2', '.ttc', '.otc']);

/** The package's version (part of every cache key): src/vite and dist/vite are two levels down. */
function packageVersion(): string {
  try {
    const pkg = JSON.parse(readFileSync(new URL('../../package.json', import.meta.url), 'utf8')) as { version?: unknown };
    return typeof pkg.version === 'string' ? pkg.version : 'unknown';
  } catch {
    return 'unknown';
  }
}

function checkConfig(config: ShapeblendPluginOptions): void {
  if (config === null || typeof config !== 'object' || Array.isArray(config)) throw new TypeError('shapeblend(): expected an object { options?, include?, cacheDir?, rawCoordinates?, timeout?, cacheLimit? }');
  const known = ['options', 'include', 'cacheDir', 'rawCoordinates', 'timeout', 'cacheLimit'];
  for (const k of Object.keys(config)) if (!known.includes(k)) throw new TypeError(`shapeblend(): unknown setting "${k}" (settings: ${known.join(', ')}; blend options go in "options")`);
  const o = config.options;
  if (o !== undefined && (o === null || typeof o !== 'object' || Array.isArray(o))) throw new TypeError('shapeblend(): "options" must be an object of blend() options');
  const inc = config.include;
  if (inc !== undefined && !(Array.isArray(inc) ? inc : [inc]).every((x) => typeof x === 'string' || x instanceof RegExp)) {
    throw new TypeError('shapeblend(): "include" must be a folder, a RegExp, or an array of them');
  }
  if (config.cacheDir !== undefined && config.cacheDir !== false && typeof config.cacheDir !== 'string') throw new TypeError('shapeblend(): "cacheDir" must be a folder or false');
  if (config.rawCoordinates !== undefined && typeof config.rawCoordinates !== 'boolean') throw new TypeError('shapeblend(): "rawCoordinates" must be true or false');
  const t = config.timeout;
  if (t !== undefined && t !== false && !(typeof t === 'number' && t > 0 && t <= 2_147_483)) throw new TypeError('shapeblend(): "timeout" must be a number of seconds > 0 (at most 2147483), or false for none');
  const cl = config.cacheLimit;
  if (cl !== undefined) {
    if (cl === null || typeof cl !== 'object' || Array.isArray(cl)) throw new TypeError('shapeblend(): "cacheLimit" must be an object { entries?, bytes? }');
    for (const k of Object.keys(cl)) if (k !== 'entries' && k !== 'bytes') throw new TypeError(`shapeblend(): unknown cacheLimit setting "${k}" (settings: entries, bytes)`);
    for (const k of ['entries', 'bytes'] as const) {
      const v = cl[k];
      if (v !== undefined && !(Number.isSafeInteger(v) && v >= 1)) throw new TypeError(`shapeblend(): "cacheLimit.${k}" must be a whole number ≥ 1`);
    }
  }
}

/** The path part of a module id (no query, no hash). */
function cleanId(id: string): string {
  return id.replace(/[?#].*$/s, '');
}

/**
 * The Vite (or Rollup) plugin: `import doc from './a.svg?to=./b.svg&morph'` becomes the blend
 * document of the two (see docs/guide/vite.md).
 * @throws TypeError for a configuration that is not one (its blend options are checked by the first morph)
 */
export default function shapeblend(config: ShapeblendPluginOptions = {}): ShapeblendPlugin {
  checkConfig(config);
  let root = process.cwd();
  let underVite = false;
  let viteCacheDir: string | undefined;
  let viteAllow: readonly string[] | undefined;
  let deny: DenyList = denyList(undefined);
  let serving = false;
  const version = packageVersion();
  /** Who imported each morph id, and how they wrote it (for messages). */
  const importers = new Map<string, { importer: string; source: string }>();
  /** Morph ids that a module of the project imports (not only a URL asked for). */
  const imported = new Set<string>();
  let core: Promise<typeof import('./morph.js')> | undefined;

  const shown = (file: string) => {
    const r = relative(root, file);
    return r !== '' && !r.startsWith('..') && !isAbsolute(r) ? r.split(sep).join('/') : file;
  };
  const fence = (): ReadonlyArray<string | RegExp> => {
    const inc = config.include;
    if (inc !== undefined) return (Array.isArray(inc) ? inc : [inc]).map((x) => (typeof x === 'string' ? resolve(root, x) : x));
    return viteAllow && viteAllow.length > 0 ? viteAllow.map((d) => resolve(d)) : [root];
  };
  /** Whether the fence lets the file through: its real path (links resolved) inside a real folder of it. */
  const allowed = (real: string) => fence().some((f) => (typeof f === 'string' ? isInside(realPath(f), real) : f.test(real)));
  const cacheDir = (): string | null => {
    if (config.cacheDir === false) return null;
    if (typeof config.cacheDir === 'string') return resolve(root, config.cacheDir);
    return viteCacheDir !== undefined ? join(viteCacheDir, 'shapeblend') : join(root, 'node_modules', '.vite', 'shapeblend');
  };
  const whereOf = (id: string, ctx: MorphPluginContext) => {
    const known = importers.get(id);
    const importer = known?.importer ?? ctx.getModuleInfo?.(id)?.importers[0] ?? null;
    const what = known?.source ?? shown(cleanId(id)) + id.slice(cleanId(id).length);
    return { importer, where: importer !== null ? `${shown(cleanId(importer))} imports "${what}"` : `the import "${what}"` };
  };

  /** An input's file: relative to the importer (or the root), else through the bundler's resolver (aliases, packages). */
  async function resolveFile(ctx: MorphPluginContext, file: string, importer: string | undefined): Promise<string> {
    const base = importer && !importer.startsWith('\0') && isAbsolute(cleanId(importer)) ? dirname(cleanId(importer)) : root;
    if (file.startsWith('./') || file.startsWith('../') || file === '.' || file === '..') return resolve(base, file);
    if (isAbsolute(file)) {
      // Vite reads "/src/a.svg" from the root; a path that exists as it is stays as it is.
      const fromRoot = join(root, file);
      return !existsSync(file) && existsSync(fromRoot) ? fromRoot : file;
    }
    const r = await ctx.resolve(file, importer, { skipSelf: true });
    if (r && !r.external) return cleanId(r.id);
    return resolve(base, file);
  }

  return {
    name: 'shapeblend',
    enforce: 'pre',

    configResolved(c) {
      underVite = true;
      root = c.root;
      viteCacheDir = c.cacheDir;
      viteAllow = c.server?.fs?.allow;
      deny = denyList(c);
      serving = c.command === 'serve';
    },

    buildStart(options) {
      // Plain Rolldown has a working directory option (Rollup has none: there it is the process's).
      if (!underVite && typeof options?.cwd === 'string') root = resolve(options.cwd);
    },

    outputOptions(options) {
      // A morph's chunk is named after its inputs' file names, not its module id (see morphChunkName).
      const given = options.chunkFileNames;
      return {
        ...options,
        chunkFileNames: (chunk) => {
          const pattern = typeof given === 'function' ? given(chunk) : given ?? '[name]-[hash].js';
          const id = chunk.facadeModuleId ?? (chunk.moduleIds?.length === 1 ? chunk.moduleIds[0] : null);
          const name = id ? morphChunkName(id) : null;
          return name === null ? pattern : pattern.replace(/\[name\]/g, name);
        },
      };
    },

    async resolveId(source, importer) {
      if (!isMorphSpecifier(source)) return null;
      let spec;
      try {
        spec = parseMorphSpecifier(source);
      } catch (e) {
        if (!(e instanceof MorphSpecifierError)) throw e;
        const by = importer ? `${shown(cleanId(importer))} imports "${source}"` : `the import "${source}"`;
        return this.error(new ShapeblendImportError(e.code, `${by}: ${e.message}`, { importer: importer ?? null, file: null, option: e.option }));
      }
      if (spec.canonical) return canonicalId(spec.from.file, spec.from.pick, spec.to.file, spec.to.pick, spec.options);
      const fromFile = await resolveFile(this, spec.from.file, importer);
      const toFile = await resolveFile(this, spec.to.file, importer);
      const id = canonicalId(fromFile, spec.from.pick, toFile, spec.to.pick, spec.options);
      if (importer && !importers.has(id)) importers.set(id, { importer: cleanId(importer), source });
      // Vite resolves a dev server's URL with the root's index.html as its importer: such a
      // request is anyone's, not an import of the project's code.
      if (importer && !(serving && importer === join(root, 'index.html'))) imported.add(id);
      return id;
    },

    async load(id) {
      if (!isMorphSpecifier(id)) return null;
      const { importer, where } = whereOf(id, this);
      const fail = (code: string, message: string, file: string | null, option: string | null) =>
        this.error(new ShapeblendImportError(code, `${where}: ${message}`, { importer, file, option }));
      let spec;
      try {
        spec = parseMorphSpecifier(id);
      } catch (e) {
        if (!(e instanceof MorphSpecifierError)) throw e;
        return fail(e.code, e.message, null, e.option);
      }
      const written = [spec.from, spec.to].map((p) => ({ file: resolve(p.file), pick: p.pick, shown: shown(resolve(p.file)) }));
      // A text that does not read is the import's to fix, named before any file is read.
      for (const input of written) {
        if (!isTextPick(input.pick)) continue;
        try {
          parseQuotedText(input.pick.slice(1));
        } catch (e) {
          if (!(e instanceof TextSpecError)) throw e;
          return fail('text-spec', `${input.shown}${input.pick}: ${e.message}, counting the opening quote as character 1 (in an import, a text writes "?", "&", "#" and "%" as %3F, %26, %23 and %25)`, input.file, null);
        }
      }
      for (const input of written) {
        // Watched first: an input that fails now is rebuilt when it is fixed.
        this.addWatchFile(input.file);
      }
      // The fence judges the file that would be read: links resolved, so that a link inside the
      // project pointing out of it is outside, as Vite's own file serving has it.
      const inputs = written.map((input) => ({ ...input, file: realPath(input.file) }));
      for (const [i, input] of inputs.entries()) {
        const named = written[i].file;
        for (const f of new Set([named, input.file])) {
          if (!INPUT_EXTENSIONS.has(extname(f).toLowerCase())) {
            return fail('morph-bad-input', `${f === named ? input.shown : `${input.shown} (a link to ${f})`}: a morph reads SVG files and fonts (${[...INPUT_EXTENSIONS].join(', ')}), not "${extname(f) || 'no extension'}"`, named, null);
          }
        }
        if (!allowed(input.file)) {
          const fences = fence().map((f) => String(f)).join(', ');
          const what = input.file === named ? named : `${named} (a link to ${input.file})`;
          return fail('outside-include', `${what} is outside the folders the plugin may read (${fences}); add it to shapeblend({ include })`, named, null);
        }
        if (deny.denies(named) || deny.denies(input.file)) {
          const what = input.file === named ? named : `${named} (a link to ${input.file})`;
          return fail('fs-deny', `${what} is denied by Vite's server.fs.deny (${deny.patterns.join(', ')}); the plugin reads no file that Vite would refuse to serve`, named, null);
        }
      }
      core ??= import('./morph.js');
      const { morph } = await core;
      const job: MorphJob = {
        from: inputs[0],
        to: inputs[1],
        query: spec.options,
        config: config.options,
        rawCoordinates: config.rawCoordinates ?? false,
        cacheDir: cacheDir(),
        version,
        importer,
        where,
        // A dev server's URL that no module of the project imports is anyone's to write.
        bounded: serving && !imported.has(id),
        timeout: config.timeout === false ? null : (config.timeout ?? undefined),
        cacheLimit: config.cacheLimit,
      };
      let result;
      try {
        result = await morph(job);
      } catch (e) {
        if (e instanceof ShapeblendImportError) return this.error(e);
        return fail('internal', `blending failed unexpectedly (please report it with both files): ${e instanceof Error ? e.message : String(e)}`, null, null);
      }
      for (const w of result.warnings) this.warn(`${where}: ${w}`);
      return { code: `export default /* @__PURE__ */ JSON.parse(${JSON.stringify(result.json)});\n`, map: { mappings: '' }, moduleType: 'js' };
    },
  };
}

export { shapeblend };
