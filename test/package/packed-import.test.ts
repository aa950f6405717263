// The built package, packed as npm would publish it and installed into a fresh project, must
// import under plain Node ESM (catches CommonJS named-import traps that tsc and vitest miss),
// and every entry of package.json's exports must load both ways a consumer can write it:
// `import` and `require()` (one ESM build; require() of ES modules is unflagged from Node
// 20.19 and 22.12, process.features.require_module says so), with the names its declarations
// promise. The components' peer dependencies are installed into the consumer from npm's cache.
import { execFileSync, spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { build } from 'esbuild';
import ts from 'typescript';
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { exportEntries, pack, packageJson, removePacked, root, type ExportEntry, type Packed } from './pack.js';

let packed: Packed | undefined;
let project = '';
const all: ExportEntry[] = exportEntries();
/** The entries Node can load (code and JSON; a types-only entry has nothing to run). */
const entries = all.filter((e) => e.kind !== 'types');

/** Each peer dependency at the version this repository's own tests run (so npm finds it in its cache). */
function peerSpecs(): string[] {
  const peers = Object.keys((packageJson().peerDependencies as Record<string, string> | undefined) ?? {});
  return peers.map((name) => `${name}@${JSON.parse(readFileSync(join(root, 'node_modules', name, 'package.json'), 'utf8')).version}`);
}

beforeAll(() => {
  packed = pack();
  project = join(packed.work, 'consumer');
  mkdirSync(project);
  writeFileSync(join(project, 'package.json'), JSON.stringify({ name: 'consumer', private: true, type: 'module' }));
  execFileSync('npm', ['install', '--no-audit', '--no-fund', '--prefer-offline', packed.tarball, ...peerSpecs()], { cwd: project, stdio: 'pipe' });
}, 240_000);

afterAll(() => removePacked(packed));

function runNode(code: string): string {
  return execFileSync(process.execPath, ['--input-type=module', '-e', code], { cwd: project, encoding: 'utf8' });
}

describe('packed package under plain Node ESM', () => {
  test('the root entry is the product: blend and sequences, analysis, the documents and their errors, nothing more', () => {
    const out = runNode(`
      import * as sb from 'shapeblend';
      const doc = sb.blend('M0 0H10V10H0Z', 'M0 0H20V5H0Z');
      console.log(JSON.stringify({ names: Object.keys(sb).sort(), clean: sb.analyzeBlend(doc).clean, again: sb.decodeDocument(JSON.stringify(doc)).contours.length }));
    `);
    const r = JSON.parse(out);
    expect(r.names).toEqual(['BlendInputError', 'DEFAULT_DOCUMENT_LIMITS', 'FORMAT_NAME', 'FORMAT_VERSION', 'FormatError', 'MAX_SEQUENCE_STEPS', 'SEQUENCE_FORMAT_NAME', 'SEQUENCE_FORMAT_VERSION', 'SvgPathError', 'analyzeBlend', 'analyzeFrame', 'blend', 'blendSequence', 'decodeDocument', 'decodeSequence', 'warmUp']);
    expect(r.clean).toBe(true);
    expect(r.again).toBe(1);
  });

  test('shapeblend/kernel imports and parses, converts, searches and plans', () => {
    const out = runNode(`
      import * as k from 'shapeblend/kernel';
      const contours = k.parsePath('M0 0 H10 V10 H0 Z M2 2 A3 3 0 0 1 8 2 Q 5 5 2 2 Z');
      const { spline } = k.splineFromCubics(contours[0]);
      const { plan, doc } = k.blendWithPlan('M0 0H10V10H0Z', 'M0 0H20V5H0Z');
      console.log(JSON.stringify({ n: contours.length, knots: spline.knots.length, kink: k.kinkWork(0, 1, k.DEFAULT_WORK_PARAMS), pairs: plan.pairs.length, same: JSON.stringify(k.encodeBlend(plan).contours) === JSON.stringify(doc.contours) }));
    `);
    const r = JSON.parse(out);
    expect(r.n).toBe(2);
    expect(r.knots).toBeGreaterThan(8);
    expect(r.kink).toBe(4);
    expect(r.pairs).toBe(1);
    expect(r.same).toBe(true);
  });

  test('shapeblend/player, shapeblend/player/decode and shapeblend/player/fast import under plain Node and draw a decoded stroke document', () => {
    const out = runNode(`
      import { blend } from 'shapeblend';
      import * as player from 'shapeblend/player';
      import { decodeDrawable, FormatError } from 'shapeblend/player/decode';
      import { pathAtFast } from 'shapeblend/player/fast';
      const doc = decodeDrawable(JSON.stringify(blend('M0 0L10 0', 'M0 0L5 5L10 0', { paint: 'stroke', stroke: { width: [1, 3] } })));
      const widths = [];
      player.createPlayer(doc, (d, t, w) => widths.push(w), { autoplay: false, reducedMotion: false, easing: 'linear', scheduler: { request: () => 0, cancel() {}, now: () => 0 } }).seek(0.5);
      let code = '';
      try { decodeDrawable('{'); } catch (e) { code = e instanceof FormatError && e instanceof player.FormatError ? e.code : 'other'; }
      const same = [0, 0.25, 0.5, 1].every((t) => pathAtFast(doc, t) === player.pathAt(doc, t));
      console.log(JSON.stringify({ names: Object.keys(player).sort(), d: player.pathAt(doc, 1), widths, code, same }));
    `);
    const r = JSON.parse(out);
    expect(r.same).toBe(true);
    expect(r.names).toEqual(['FormatError', 'createPlayer', 'drawAt', 'easings', 'pathAt']);
    expect(r.d.startsWith('M0 0C')).toBe(true);
    expect(r.widths).toEqual([1, 2]);
    expect(r.code).toBe('not-json');
  });

  test('the tarball ships type declarations that a strict TypeScript consumer compiles against', () => {
    expect(existsSync(join(project, 'node_modules/shapeblend/dist/index.d.ts'))).toBe(true);
    writeFileSync(join(project, 'main.ts'), [
      "import { blend, type BlendDocument, type BlendOptions } from 'shapeblend';",
      "const options: BlendOptions = { stretch: 2, path: 'linear' };",
      "const doc: BlendDocument = blend('M0 0H10V10H0Z', 'M0 0H20V5H0Z', options);",
      'const n: number = doc.contours[0].from.knots.length;',
      'console.log(n);',
    ].join('\n'));
    writeFileSync(join(project, 'tsconfig.json'), JSON.stringify({
      compilerOptions: { strict: true, module: 'nodenext', moduleResolution: 'nodenext', target: 'es2022', noEmit: true, skipLibCheck: false, types: [] },
      files: ['main.ts'],
    }));
    // The repository's own compiler; the consumer has no @types packages of our dependencies.
    const tsc = join(root, 'node_modules/typescript/bin/tsc');
    const out = (() => {
      try {
        return execFileSync(process.execPath, [tsc, '-p', project], { cwd: project, encoding: 'utf8' });
      } catch (e) {
        return String((e as { stdout?: string }).stdout ?? e);
      }
    })();
    expect(out).toBe('');
  });
});

/** What loading one specifier gave: the namespace's (or JSON value's) keys, the JSON value, or the error. */
interface Loaded {
  ok: boolean;
  names?: string[];
  value?: unknown;
  sameValues?: boolean;
  code?: string;
  error?: string;
}

// Both probes load every specifier in a fresh process of the consumer project, outside vitest.
const IMPORT_PROBE = `
const specs = JSON.parse(process.argv[2]);
const out = {};
for (const { specifier, json } of specs) {
  try {
    const ns = json ? await import(specifier, { with: { type: 'json' } }) : await import(specifier);
    out[specifier] = json ? { ok: true, names: Object.keys(ns), value: ns.default } : { ok: true, names: Object.keys(ns).sort() };
  } catch (e) {
    out[specifier] = { ok: false, code: e.code, error: String(e) };
  }
}
console.log(JSON.stringify(out));
`;

const REQUIRE_PROBE = `
const specs = JSON.parse(process.argv[2]);
(async () => {
  const out = {};
  for (const { specifier, json } of specs) {
    try {
      const m = require(specifier);
      if (json) out[specifier] = { ok: true, value: m };
      else {
        const ns = await import(specifier);
        out[specifier] = { ok: true, names: Object.keys(m).sort(), sameValues: Object.keys(ns).every((k) => m[k] === ns[k]) };
      }
    } catch (e) {
      out[specifier] = { ok: false, code: e.code, error: String(e) };
    }
  }
  console.log(JSON.stringify({ requireModule: process.features.require_module === true, out }));
})();
`;

function probe(file: string, source: string): { stdout: string; stderr: string } {
  writeFileSync(join(project, file), source);
  const specs = JSON.stringify(entries.map(({ specifier, kind }) => ({ specifier, json: kind === 'json' })));
  const r = spawnSync(process.execPath, [file, specs], { cwd: project, encoding: 'utf8' });
  if (r.status !== 0) throw new Error(`node ${file} exited with ${r.status}: ${r.stderr}`);
  return { stdout: r.stdout, stderr: r.stderr };
}

/** The value exports each JS entry's declarations promise, read with the TypeScript compiler as a nodenext consumer resolves them. */
function declaredValueExports(specifiers: string[]): Record<string, string[]> {
  const file = join(project, 'declared-exports.ts');
  writeFileSync(file, specifiers.map((s, i) => `import * as e${i} from '${s}';\nexport { e${i} };`).join('\n'));
  const program = ts.createProgram([file], { module: ts.ModuleKind.NodeNext, moduleResolution: ts.ModuleResolutionKind.NodeNext, target: ts.ScriptTarget.ES2022, noEmit: true, types: [] });
  const checker = program.getTypeChecker();
  const out: Record<string, string[]> = {};
  for (const statement of program.getSourceFile(file)!.statements) {
    if (!ts.isImportDeclaration(statement) || !ts.isStringLiteral(statement.moduleSpecifier)) continue;
    const spec = statement.moduleSpecifier.text;
    const moduleSymbol = checker.getSymbolAtLocation(statement.moduleSpecifier);
    if (!moduleSymbol) throw new Error(`TypeScript (nodenext) finds no declarations for '${spec}'`);
    out[spec] = checker
      .getExportsOfModule(moduleSymbol)
      .filter((s) => ((s.flags & ts.SymbolFlags.Alias ? checker.getAliasedSymbol(s) : s).flags & ts.SymbolFlags.Value) !== 0)
      .map((s) => s.name)
      .sort();
  }
  return out;
}

describe('every entry of package.json exports, installed from the tarball', () => {
  let imported: Record<string, Loaded> = {};
  let required: { requireModule: boolean; out: Record<string, Loaded> } = { requireModule: false, out: {} };
  let requireStderr = '';

  beforeAll(() => {
    imported = JSON.parse(probe('import-probe.mjs', IMPORT_PROBE).stdout);
    const r = probe('require-probe.cjs', REQUIRE_PROBE);
    required = JSON.parse(r.stdout);
    requireStderr = r.stderr;
  }, 60_000);

  test('the manifest lists the entries this package promises, each with types first and a default last', () => {
    const subpaths = all.map((e) => e.subpath);
    for (const s of ['.', './kernel', './player', './player/decode', './player/intrinsic', './player/fast', './player/batch', './react', './vue', './element', './element/define', './export', './text', './vite', './vite/client', './schema/blend-v1.schema.json', './package.json']) {
      expect(subpaths, s).toContain(s);
    }
    for (const e of entries.filter((x) => x.kind === 'code')) {
      const conditions = Object.keys(e.targets);
      expect(conditions[0], `${e.subpath}: "types" first`).toBe('types');
      expect(conditions.at(-1), `${e.subpath}: "default" last`).toBe('default');
      expect(e.targets.import, `${e.subpath}: import and default are the one ESM build`).toBe(e.targets.default);
      expect(e.targets.types, `${e.subpath}: declarations beside the code`).toBe(e.runtime.replace(/\.js$/, '.d.ts'));
    }
  });

  test.each(entries.map((e) => [e.specifier, e] as const))('%s imports under plain Node ESM', (specifier, entry) => {
    const r = imported[specifier];
    expect(r, `${specifier}: ${r?.error}`).toMatchObject({ ok: true });
    if (entry.kind === 'json') expect(r.value).toEqual(JSON.parse(readFileSync(join(root, entry.runtime), 'utf8')));
    else expect(r.names!.length, `${specifier} exports something`).toBeGreaterThan(0);
  });

  test.each(entries.map((e) => [e.specifier, e] as const))('%s loads with require() as the same module', (specifier, entry) => {
    const r = required.out[specifier];
    if (!required.requireModule) {
      // A Node without require(esm) (before 20.19, or 22.0–22.11 without the flag): JSON still loads, ESM refuses clearly.
      if (entry.kind === 'json') expect(r).toMatchObject({ ok: true });
      else expect(r.code, specifier).toBe('ERR_REQUIRE_ESM');
      return;
    }
    if (specifier.endsWith('/text')) {
      // The text entry waits at import for its WOFF2 decoder (WebAssembly) to compile: a top-level
      // await, which require(esm) refuses by name. README: CommonJS code imports it with import().
      expect(r.code, specifier).toBe('ERR_REQUIRE_ASYNC_MODULE');
      return;
    }
    expect(r, `${specifier}: ${r?.error}`).toMatchObject({ ok: true });
    if (entry.kind === 'json') {
      expect(r.value).toEqual(JSON.parse(readFileSync(join(root, entry.runtime), 'utf8')));
    } else {
      // require() gives the values import() gives, the very same objects: one module instance, no
      // dual-package copy. For a module with a default export Node adds __esModule: true (so that
      // transpiled CommonJS reads .default), and only then.
      expect(r.sameValues, specifier).toBe(true);
      expect(r.names!.filter((n) => n !== '__esModule')).toEqual(imported[specifier].names);
      expect(r.names!.includes('__esModule'), `${specifier}: __esModule only beside a default export`).toBe(imported[specifier].names!.includes('default'));
    }
  });

  test('the runtime names of every code entry are the value exports its declarations promise', () => {
    const code = entries.filter((e) => e.kind === 'code' && imported[e.specifier]?.ok);
    const declared = declaredValueExports(code.map((e) => e.specifier));
    for (const e of code) expect(imported[e.specifier].names, e.specifier).toEqual(declared[e.specifier]);
    expect(code.length).toBe(entries.filter((e) => e.kind === 'code').length);
  });

  test.each(all.filter((e) => e.kind === 'types').map((e) => [e.specifier, e] as const))('%s resolves as a types reference to the packed declarations', (specifier, entry) => {
    // What `/// <reference types="…" />` or compilerOptions.types finds, under nodenext and bundler resolution.
    const from = join(project, 'main.ts');
    for (const moduleResolution of [ts.ModuleResolutionKind.NodeNext, ts.ModuleResolutionKind.Bundler]) {
      const options = { module: moduleResolution === ts.ModuleResolutionKind.Bundler ? ts.ModuleKind.ESNext : ts.ModuleKind.NodeNext, moduleResolution };
      const r = ts.resolveTypeReferenceDirective(specifier, from, options, ts.sys).resolvedTypeReferenceDirective;
      expect(r?.resolvedFileName, `${specifier} (${ts.ModuleResolutionKind[moduleResolution]})`).toBe(join(project, 'node_modules', packageJson().name, entry.targets.types));
    }
  });

  test('require() of the package prints no warning on this Node', () => {
    if (required.requireModule) expect(requireStderr).toBe('');
  });

  test('a bundler keeps a bare import only of the modules "sideEffects" names', async () => {
    const pkg = packageJson();
    const declared = pkg.sideEffects;
    expect(Array.isArray(declared), 'sideEffects lists the modules with side effects').toBe(true);
    const listed = new Set((declared as string[]).map((f) => f.replace(/^\.\//, '')));
    for (const f of listed) expect(existsSync(join(project, 'node_modules', pkg.name, f)), `${f} ships`).toBe(true);
    const external = ['dependencies', 'optionalDependencies', 'peerDependencies'].flatMap((k) => Object.keys((pkg[k] as Record<string, string> | undefined) ?? {}));
    const kept: string[] = [];
    for (const e of entries.filter((x) => x.kind === 'code')) {
      // esbuild reads "sideEffects" as webpack and Rollup do: a module it does not name is dropped when nothing of it is used.
      const r = await build({ stdin: { contents: `import '${e.specifier}';`, resolveDir: project }, absWorkingDir: project, bundle: true, write: false, minify: true, format: 'esm', platform: 'node', external, logLevel: 'silent' });
      // What Node's resolution picks here ("node" before "default": shapeblend/text's Node entry).
      if (r.outputFiles[0].text.trim() !== '') kept.push((e.targets.node ?? e.runtime).replace(/^\.\//, ''));
    }
    // The sources are listed too, for bundles of src/ (the repository's own scripts).
    expect(kept.sort()).toEqual([...listed].filter((f) => !f.startsWith('src/')).sort());
  });
});

describe('a TypeScript CommonJS consumer (issue 26 item 7)', () => {
  /** tsc (this repository's TypeScript) on a CommonJS project with `module` set as given. */
  function tsc(module: 'nodenext' | 'node16'): { status: number | null; out: string; dir: string } {
    const dir = join(project, `ts-cjs-${module}`);
    mkdirSync(dir, { recursive: true });
    writeFileSync(join(dir, 'package.json'), JSON.stringify({ name: `ts-cjs-${module}`, private: true, type: 'commonjs' }));
    writeFileSync(join(dir, 'tsconfig.json'), JSON.stringify({ compilerOptions: { module, moduleResolution: module, target: 'es2022', strict: true, outDir: 'out', skipLibCheck: true } }));
    writeFileSync(join(dir, 'index.ts'), [
      "import { blend } from 'shapeblend';",
      "import { pathAt } from 'shapeblend/player';",
      "const d: string = pathAt(blend('M0 0H10V10H0Z', 'M0 0H20V5H0Z'), 0.5);",
      'console.log(d.slice(0, 1));',
      '',
    ].join('\n'));
    const r = spawnSync(process.execPath, [join(root, 'node_modules/typescript/bin/tsc'), '-p', dir], { encoding: 'utf8' });
    return { status: r.status, out: r.stdout + r.stderr, dir };
  }

  test('under "module": "nodenext" it type-checks, compiles to require() and runs (require(esm), Node 20.19+)', () => {
    const r = tsc('nodenext');
    expect(r.out).toBe('');
    expect(r.status).toBe(0);
    const compiled = readFileSync(join(r.dir, 'out/index.js'), 'utf8');
    expect(compiled).toMatch(/require\("shapeblend"\)/);
    expect(execFileSync(process.execPath, [join(r.dir, 'out/index.js')], { encoding: 'utf8' }).trim()).toBe('M');
  });

  test('under "module": "node16" TypeScript refuses it (TS1479), as the README says', () => {
    const r = tsc('node16');
    expect(r.status).not.toBe(0);
    expect(r.out).toMatch(/TS1479/);
  });

  test('engines names the Node versions whose require() loads ES modules', () => {
    expect(packageJson().engines).toEqual({ node: '^20.19.0 || >=22.12.0' });
  });
});
