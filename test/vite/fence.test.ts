// The plugin's fence holds as Vite's own file serving holds (issue 25, item 7): a symbolic link
// inside the project that points out of it is outside, and Vite's server.fs.deny (.git/, .env,
// keys) refuses a file inside the project, in the dev server and in builds; an input is read with
// a size bound, and only if it is a regular file.
import { execFileSync } from 'node:child_process';
import { mkdirSync, symlinkSync, truncateSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import type { ViteDevServer } from 'vite';
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { canonicalId } from '../../src/vite/specifier.js';
import { denyList } from '../../src/vite/fence.js';
import shapeblend, { ShapeblendImportError } from '../../src/vite/index.js';
import { MAX_INPUT_BYTES, readBoundedFile } from '../../src/vite/read-bounded.js';
import { buildEntry, icons, rejection, removeTemps, tempDir, writeProject, middlewareServer } from './helpers.js';

afterAll(removeTemps);

const cat = { copy: join(icons, 'heart.svg') };
const dog = { copy: join(icons, 'star-fill.svg') };

/** A project with a link pointing out of it, a link into .git/, a .git/ folder and an oversized SVG. */
function project(): { root: string; outside: string } {
  const outside = tempDir('outside');
  writeProject(outside, { 'secret.svg': dog });
  const root = tempDir('fence');
  writeProject(root, { 'cat.svg': cat, 'dog.svg': dog, '.git/hidden.svg': dog });
  symlinkSync(join(outside, 'secret.svg'), join(root, 'link.svg'));
  symlinkSync(join(root, '.git/hidden.svg'), join(root, 'git-link.svg'));
  mkdirSync(join(root, 'linked-folder-parent'));
  symlinkSync(outside, join(root, 'linked-folder-parent/out'), 'dir');
  // Sparse: 1 byte past the limit costs no disk.
  writeFileSync(join(root, 'big.svg'), '');
  truncateSync(join(root, 'big.svg'), MAX_INPUT_BYTES + 1);
  return { root, outside };
}

describe('the fence in the dev server', () => {
  let server: ViteDevServer | undefined;
  let root = '';
  let outside = '';
  beforeAll(async () => {
    ({ root, outside } = project());
    server = await middlewareServer(root, shapeblend({ cacheDir: false }));
  });
  afterAll(async () => {
    await server?.close();
  });

  /** The error of serving a morph URL from cat.svg into `to` (no module imports it). */
  async function refusal(to: string): Promise<Error & Record<string, unknown>> {
    const url = `/cat.svg?to=${encodeURIComponent(to)}&morph`;
    return rejection(server!.transformRequest(url));
  }

  test('a symlink inside the project pointing out of it is refused (outside-include), as Vite refuses to serve it', async () => {
    // Vite itself: the link resolves outside server.fs.allow.
    expect(server!.config.server.fs.allow.some((d) => join(outside, 'secret.svg').startsWith(d))).toBe(false);
    const e = await refusal('./link.svg');
    expect(e.code).toBe('outside-include');
    expect(e.message).toContain(`${join(root, 'link.svg')} (a link to ${join(outside, 'secret.svg')}) is outside the folders the plugin may read`);
    // A linked folder on the way is resolved too.
    expect((await refusal('./linked-folder-parent/out/secret.svg')).code).toBe('outside-include');
  });

  test('a file in .git/ is denied by Vite\'s server.fs.deny (fs-deny), also through a link, also as a canonical id', async () => {
    let e = await refusal('./.git/hidden.svg');
    expect(e.code).toBe('fs-deny');
    expect(e.message).toContain(`${join(root, '.git/hidden.svg')} is denied by Vite's server.fs.deny (`);
    expect(e.message).toContain('**/.git/**');
    e = await refusal('./git-link.svg');
    expect(e.code).toBe('fs-deny');
    const id = canonicalId(join(root, 'cat.svg'), '', join(root, '.git/hidden.svg'), '', []);
    e = await rejection(server!.transformRequest(id));
    expect(e.code).toBe('fs-deny');
  });

  test('a plain file inside the project is still served', async () => {
    const r = await server!.transformRequest('/cat.svg?to=./dog.svg&morph');
    expect(r?.code).toMatch(/^export default/);
  });

  test('an input past the size limit is refused before it is parsed (input-too-large)', async () => {
    const e = await refusal('./big.svg');
    expect(e.code).toBe('input-too-large');
    expect(e.message).toContain(`big.svg: ${MAX_INPUT_BYTES + 1} bytes, over the input limit of 32 MiB (${MAX_INPUT_BYTES} bytes)`);
  });
});

describe('the fence in builds', () => {
  let root = '';
  beforeAll(() => {
    ({ root } = project());
  });
  async function fails(spec: string): Promise<Error & Record<string, unknown>> {
    writeFileSync(join(root, 'main.js'), `export { default } from '${spec}';\n`);
    return rejection(buildEntry(root, shapeblend({ cacheDir: false })));
  }

  test('vite build refuses a symlink pointing out of the project, and .git/, as the dev server does', async () => {
    let e = await fails('./cat.svg?to=./link.svg&morph');
    expect(e.message).toContain('(a link to');
    expect(e.message).toContain('is outside the folders the plugin may read');
    e = await fails('./cat.svg?to=./.git/hidden.svg&morph');
    expect(e.message).toContain("is denied by Vite's server.fs.deny");
    e = await fails('./git-link.svg?to=./dog.svg&morph');
    expect(e.message).toContain("is denied by Vite's server.fs.deny");
  });

  test('an explicit include that holds the link\'s target lets it through (the fence is on real paths)', async () => {
    const { root: r2, outside } = project();
    writeFileSync(join(r2, 'main.js'), "export { default } from './cat.svg?to=./link.svg&morph';\n");
    const code = await buildEntry(r2, shapeblend({ cacheDir: false, include: [r2, outside] }));
    expect(code).toContain('JSON.parse');
  });
});

describe('Vite\'s deny list as the fence applies it', () => {
  const defaults = ['.env', '.env.*', '*.{crt,pem,key,p12,pfx,cer,der}', '.npmrc', '.yarnrc.yml', '**/.git/**'];
  test('Vite\'s own matcher when the configuration has one (fsDenyGlob)', () => {
    const seen: string[] = [];
    const d = denyList({ server: { fs: { deny: ['x'] } }, fsDenyGlob: (f: string) => (seen.push(f), f.endsWith('/no.svg')) });
    expect(d.denies('/p/no.svg')).toBe(true);
    expect(d.denies('/p/yes.svg')).toBe(false);
    expect(seen).toEqual(['/p/no.svg', '/p/yes.svg']);
  });
  test('without it, the patterns as Vite compiles them (any depth, any case, dot files)', () => {
    const d = denyList({ server: { fs: { deny: defaults } } });
    for (const f of ['/p/.git/a.svg', '/p/sub/.GIT/b/c.svg', '/p/.env', '/p/a/.env.local', '/p/k.PEM']) expect(d.denies(f), f).toBe(true);
    for (const f of ['/p/a.svg', '/p/git/a.svg', '/p/env.svg']) expect(d.denies(f), f).toBe(false);
    expect(denyList(undefined).denies('/p/.git/a.svg')).toBe(false);
  });
});

describe('the bounded reader of morph inputs', () => {
  test('a FIFO, a device and a folder are refused without waiting (input-not-regular, as in the CLI); a file past the limit is input-too-large', () => {
    const dir = tempDir('read');
    const fifo = join(dir, 'pipe.svg');
    execFileSync('mkfifo', [fifo]);
    const code = (f: () => unknown) => {
      try {
        f();
      } catch (e) {
        return (e as { code?: string }).code;
      }
      return 'read';
    };
    expect(code(() => readBoundedFile(fifo, 'pipe.svg'))).toBe('input-not-regular');
    expect(code(() => readBoundedFile('/dev/zero', '/dev/zero'))).toBe('input-not-regular');
    expect(code(() => readBoundedFile(dir, 'dir'))).toBe('input-not-regular');
    writeFileSync(join(dir, 'a.svg'), 'x'.repeat(100));
    expect(readBoundedFile(join(dir, 'a.svg'), 'a.svg', 100).length).toBe(100);
    expect(code(() => readBoundedFile(join(dir, 'a.svg'), 'a.svg', 99))).toBe('input-too-large');
    expect(code(() => readBoundedFile(join(dir, 'none.svg'), 'none.svg'))).toBe('file-unreadable');
  });

  test('errors are ShapeblendImportErrors through the plugin', async () => {
    const { root } = project();
    writeFileSync(join(root, 'main.js'), "export { default } from './cat.svg?to=./big.svg&morph';\n");
    const e = await rejection(buildEntry(root, shapeblend({ cacheDir: false })));
    expect(e.message).toContain('big.svg: 33554433 bytes, over the input limit of 32 MiB');
    expect(ShapeblendImportError.name).toBe('ShapeblendImportError');
  });
});
