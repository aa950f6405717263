// The `shapeblend` bin of the packed package, installed into a fresh project as a user's build
// would have it: the shebang, the bin link, and the runtime dependencies (opentype.js,
// fast-xml-parser, @resvg/resvg-js) resolved from the install, not from this repository.
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdtempSync, readdirSync, readFileSync, writeFileSync, mkdirSync, copyFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { ensureBuilt, fixtures, root, tinosWoff } from './run-cli.js';

let project = '';
let work = '';

beforeAll(() => {
  ensureBuilt();
  work = mkdtempSync(join(tmpdir(), 'shapeblend-bin-'));
  execFileSync('npm', ['pack', '--pack-destination', work], { cwd: root, stdio: 'pipe' });
  const tgz = readdirSync(work).find((f) => f.endsWith('.tgz'));
  if (!tgz) throw new Error('npm pack produced no tarball');
  project = join(work, 'site');
  mkdirSync(project);
  writeFileSync(join(project, 'package.json'), JSON.stringify({ name: 'site', private: true, type: 'module' }));
  execFileSync('npm', ['install', '--no-audit', '--no-fund', '--prefer-offline', join(work, tgz)], { cwd: project, stdio: 'pipe' });
}, 240_000);

afterAll(() => {
  if (work) rmSync(work, { recursive: true, force: true });
});

function bin(args: string[]) {
  return spawnSync(join(project, 'node_modules/.bin/shapeblend'), args, { cwd: project, encoding: 'utf8' });
}

describe('the installed shapeblend bin', () => {
  test('runs through its shebang and bin link', () => {
    const version = JSON.parse(readFileSync(join(root, 'package.json'), 'utf8')).version;
    const r = bin(['--version']);
    expect(r.stderr).toBe('');
    expect(r.stdout).toBe(`shapeblend ${version}\n`);
  });

  test('blends an SVG file with a font glyph and renders a PNG with the installed dependencies', () => {
    copyFileSync(join(fixtures, 'ring.svg'), join(project, 'ring.svg'));
    const b = bin(['blend', 'ring.svg', `${tinosWoff}:o`, '-o', 'ring-o.json']);
    expect(b.stderr).toBe('');
    expect(b.status).toBe(0);
    const r = bin(['render', 'ring-o.json', '-o', 'ring-o.png', '--frames', '3']);
    expect(r.stderr).toBe('');
    expect(r.status).toBe(0);
    expect(readFileSync(join(project, 'ring-o.png')).subarray(1, 4).toString()).toBe('PNG');
  });

  test('reads a .woff2 glyph with the installed dependencies (the WOFF2 decoder is a dependency, not a dev one): the .woff\'s outline', () => {
    const woff2 = bin(['outline', `${tinosWoff.replace(/\.woff$/, '.woff2')}:a`]);
    expect(woff2.stderr).toBe('');
    expect(woff2.status).toBe(0);
    const woff = bin(['outline', `${tinosWoff}:a`]);
    expect(woff.status).toBe(0);
    expect(woff2.stdout).toBe(woff.stdout);
    expect(woff2.stdout.length).toBeGreaterThan(20);
  });
});
