// The tarball npm would publish, checked as a registry user receives it: publint (strict) and
// arethetypeswrong find nothing; every source map and declaration map points at source files
// that ship beside it, at lines and columns those files have; the React entry keeps its
// 'use client' directive first; the licence and changelog are there and agree with package.json.
import { spawnSync } from 'node:child_process';
import { closeSync, openSync, readdirSync, readFileSync } from 'node:fs';
import { join, posix } from 'node:path';
import { publint } from 'publint';
import { formatMessage } from 'publint/utils';
import ts from 'typescript';
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { exportEntries, pack, packageJson, removePacked, root, unpack, type Packed } from './pack.js';

let packed: Packed | undefined;
let dir = '';
let files = new Set<string>();
const pkg = packageJson();

beforeAll(() => {
  packed = pack();
  dir = unpack(packed);
  files = new Set(packed.files);
}, 120_000);

afterAll(() => removePacked(packed));

const read = (file: string) => readFileSync(join(dir, file), 'utf8');

describe('linters on the packed tarball', () => {
  test('publint --strict reports nothing (no error, warning or suggestion)', async () => {
    const data = readFileSync(packed!.tarball);
    const tarball = data.buffer.slice(data.byteOffset, data.byteOffset + data.byteLength) as ArrayBuffer;
    const { messages, pkg: linted } = await publint({ pack: { tarball }, strict: true, level: 'suggestion' });
    expect(messages.map((m) => `${m.type} ${m.code}: ${formatMessage(m, linted, { color: false })}`)).toEqual([]);
  });

  // Profile node16: every entry must resolve, with types, for TypeScript's node16 ESM and CJS modes
  // and for bundlers; node10 (moduleResolution "node", which ignores exports) is not supported. The
  // one rule left out is cjs-resolves-to-esm: a require() reaching this ESM-only build is what
  // Node's require(esm) loads (20.19+, 22.12+), and the 'default' condition exists for it; any
  // other problem in CJS mode (a missing file, missing types) still fails here.
  test('arethetypeswrong (profile node16, require(esm) allowed) finds no problem in any entry', () => {
    const attw = join(root, 'node_modules/.bin/attw');
    // Into a file: attw exits right after writing, which cuts a long report short on a pipe.
    const out = join(packed!.work, 'attw.json');
    const fd = openSync(out, 'w');
    const r = spawnSync(attw, [packed!.tarball, '--format', 'json', '--profile', 'node16', '--ignore-rules', 'cjs-resolves-to-esm'], { stdio: ['ignore', fd, 'pipe'], encoding: 'utf8' });
    closeSync(fd);
    const report = JSON.parse(readFileSync(out, 'utf8')) as { analysis: { entrypoints: Record<string, unknown>; problems: Array<{ kind: string; entrypoint: string; resolutionKind?: string }> } };
    const counted = report.analysis.problems.filter((p) => p.resolutionKind !== 'node10' && !(p.kind === 'CJSResolvesToESM' && p.resolutionKind === 'node16-cjs'));
    expect(counted.map((p) => `${p.entrypoint} ${p.resolutionKind ?? ''}: ${p.kind}`)).toEqual([]);
    expect(r.status, r.stderr).toBe(0);
    // attw analysed the entries package.json declares, not fewer.
    expect(Object.keys(report.analysis.entrypoints).sort()).toEqual(Object.keys(pkg.exports).sort());
  });
});

const BASE64 = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/';

/** Decodes a source map's `mappings` into segments [generated line, generated column, source, source line, source column]. */
function decodeMappings(mappings: string): number[][] {
  const out: number[][] = [];
  let source = 0, line = 0, column = 0;
  mappings.split(';').forEach((text, genLine) => {
    let genColumn = 0;
    for (const segment of text.split(',')) {
      if (segment === '') continue;
      const fields: number[] = [];
      let value = 0, shift = 0;
      for (const ch of segment) {
        const digit = BASE64.indexOf(ch);
        if (digit < 0) throw new Error(`mappings: '${ch}' is not a base64 digit`);
        value += (digit & 31) << shift;
        if (digit & 32) shift += 5;
        else {
          fields.push(value & 1 ? -(value >>> 1) : value >>> 1);
          value = 0;
          shift = 0;
        }
      }
      genColumn += fields[0];
      if (fields.length >= 4) {
        source += fields[1];
        line += fields[2];
        column += fields[3];
        out.push([genLine, genColumn, source, line, column]);
      }
    }
  });
  return out;
}

describe('source maps and declaration maps', () => {
  const maps = () => [...files].filter((f) => f.endsWith('.js.map') || f.endsWith('.d.ts.map'));

  test('every built module and declaration ships with its map, and names it', () => {
    const built = [...files].filter((f) => f.startsWith('dist/') && (f.endsWith('.js') || f.endsWith('.d.ts')));
    expect(built.length).toBeGreaterThan(50);
    for (const file of built) {
      expect(files.has(`${file}.map`), `${file}.map is packed`).toBe(true);
      const last = read(file).trimEnd().split('\n').at(-1);
      expect(last, file).toBe(`//# sourceMappingURL=${posix.basename(file)}.map`);
    }
    // One map per built file: a module and its declaration each (the browser build, dist/browser, has no declarations).
    expect(maps().length).toBe(built.length);
  });

  test('every map points at source files in the tarball, at lines and columns they have', () => {
    const mapped = new Set<string>();
    for (const file of maps()) {
      const map = JSON.parse(read(file)) as { version: number; file: string; sources: string[]; mappings: string };
      expect(map.version, file).toBe(3);
      expect(map.file, file).toBe(posix.basename(file).replace(/\.map$/, ''));
      const sources = map.sources.map((s) => posix.join(posix.dirname(file), s));
      const lines: string[][] = [];
      for (const s of sources) {
        expect(files.has(s), `${file} → ${s} is packed`).toBe(true);
        mapped.add(s);
        lines.push(read(s).split('\n'));
      }
      const generated = read(file.replace(/\.map$/, '')).split('\n');
      const segments = decodeMappings(map.mappings);
      // A declaration file of a module without exports (`export {};`) has nothing to map.
      const declaresNothing = generated.filter((l) => l !== '' && !l.startsWith('#!') && !l.startsWith('//# sourceMappingURL=')).join('\n') === 'export {};';
      if (file.endsWith('.js.map') || !declaresNothing) expect(segments.length, `${file} maps something`).toBeGreaterThan(0);
      for (const [genLine, genColumn, source, line, column] of segments) {
        const where = `${file} segment ${genLine}:${genColumn} → ${source}:${line}:${column}`;
        expect(genColumn <= generated[genLine].length, where).toBe(true);
        expect(line < lines[source].length && column <= lines[source][line].length, where).toBe(true);
      }
    }
    // src/ ships exactly the modules the build compiled (beside the hand-written declaration files
    // it read, one of them an export): no tests, nothing else.
    expect([...files].filter((f) => f.startsWith('src/') && !f.endsWith('.d.ts')).sort()).toEqual([...mapped].sort());
    for (const e of exportEntries(pkg)) if (e.kind === 'types') expect(files.has(e.targets.types.replace(/^\.\//, '')), e.targets.types).toBe(true);
    expect([...files].filter((f) => /\.test\.tsx?$/.test(f))).toEqual([]);
  });
});

describe('what else ships', () => {
  test("dist/react/index.js keeps 'use client' as its first statement", () => {
    const file = 'dist/react/index.js';
    const source = ts.createSourceFile(file, read(file), ts.ScriptTarget.ES2022, false, ts.ScriptKind.JS);
    const first = source.statements[0];
    expect(first && ts.isExpressionStatement(first) && ts.isStringLiteral(first.expression) ? first.expression.text : first?.getText(source)).toBe('use client');
  });

  test('the MIT licence ships and package.json says MIT', () => {
    expect(pkg.license).toBe('MIT');
    const licence = read('LICENSE');
    expect(licence.split('\n')[0]).toBe('MIT License');
    expect(licence).toMatch(/^Copyright \(c\) 2026 the shapeblend authors$/m);
    expect(licence).toContain('THE SOFTWARE IS PROVIDED "AS IS", WITHOUT WARRANTY OF ANY KIND');
  });

  test("the changelog ships and its newest release is package.json's version", () => {
    const changelog = read('CHANGELOG.md');
    const releases = [...changelog.matchAll(/^## \[([^\]]+)\]/gm)].map((m) => m[1]);
    expect(releases.filter((r) => r !== 'Unreleased')[0]).toBe(pkg.version);
    expect(changelog).toContain('https://keepachangelog.com/');
  });

  test('the bin ships and starts with a shebang', () => {
    const bin = (pkg.bin as Record<string, string>).shapeblend.replace(/^\.\//, '');
    expect(files.has(bin)).toBe(true);
    expect(read(bin).startsWith('#!/usr/bin/env node\n')).toBe(true);
  });

  test('the README figures and the schema ship; the repository-only files do not', () => {
    const pngs = readdirPngs();
    expect(pngs.length).toBeGreaterThan(0);
    for (const f of pngs) expect(files.has(f), f).toBe(true);
    expect(files.has('schema/blend-v1.schema.json')).toBe(true);
    for (const f of files) expect(/^(dist|src|schema|docs)\/|^(package\.json|README\.md|CHANGELOG\.md|LICENSE)$/.test(f), f).toBe(true);
  });
});

/** The PNG figures in docs/figures of this checkout (what the README shows). */
function readdirPngs(): string[] {
  return readdirSync(join(root, 'docs/figures')).filter((f) => f.endsWith('.png')).map((f) => `docs/figures/${f}`);
}
