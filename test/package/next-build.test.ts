// Issue 26 in a real Next.js App Router build (next 16, Turbopack), with the packed package:
// a server-rendered page (a Server Component) renders <ShapeBlend> from shapeblend/react with
// documents the CLI wrote (Carbon's locked → unlocked as fills, --no-centre-lines, which needs the
// intrinsic vertex path)
// imported as .json and passed straight in. Before, `next build` failed twice over: its type
// check (`Type 'string' is not assignable to type '"shapeblend"'`, item 3) and prerendering
// (`FormatError: $.contours[0].path: needs option intrinsic`, item 1; a Server Component cannot
// pass the `intrinsic` function to a client component). Now the build, its type check included,
// succeeds, and the prerendered HTML holds the stand-in frames staticFrame promises: exact at
// progress 0 and 1, the nearer end in between.
import { execFileSync, spawnSync } from 'node:child_process';
import { cpSync, existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { afterAll, beforeAll, expect, test } from 'vitest';
import type { BlendDocumentV1 } from '../../src/format/types.js';
import { pathAt } from '../../src/player/index.js';
import { intrinsic } from '../../src/player/intrinsic.js';
import { CARBON } from '../helpers/intrinsic-docs.js';
import { pack, removePacked, root, unpack, type Packed } from './pack.js';

let packed: Packed | undefined;
/** Inside the repository, so that next, react and typescript resolve from its node_modules and Turbopack's root (the folder of package-lock.json) holds the app. */
let app = '';
let result: { status: number | null; stdout: string; stderr: string } = { status: null, stdout: '', stderr: '' };
let lock: BlendDocumentV1;

const PAGE = `import { ShapeBlend, type BlendDocument } from 'shapeblend/react';
import lock from './lock.json';
import square from './square.json';

// The strict type still refuses a JSON import (so the check below is about the loose one): an
// unused @ts-expect-error would fail the build's type check.
// @ts-expect-error Type 'string' is not assignable to type '"shapeblend"'
const strict: BlendDocument = lock;
void strict;

// A Server Component: the documents are JSON imports, passed as they are (no intrinsic function).
export default function Page() {
  return (
    <main>
      <ShapeBlend data={lock} progress={0} id="at-0" aria-label="locked" />
      <ShapeBlend data={lock} progress={0.4} id="at-04" aria-label="unlocking" />
      <ShapeBlend data={lock} progress={1} id="at-1" aria-label="unlocked" />
      <ShapeBlend data={lock} duration={400} loop alternate id="playing" />
      <ShapeBlend data={[square, lock]} progress={0.5} id="chain" />
    </main>
  );
}
`;

const LAYOUT = `export const metadata = { title: 'shapeblend in Next.js' };
export default function RootLayout({ children }: { children: React.ReactNode }) {
  return (
    <html lang="en">
      <body>{children}</body>
    </html>
  );
}
`;

beforeAll(() => {
  packed = pack();
  const pkg = unpack(packed);
  app = mkdtempSync(join(root, '.next-build-test-'));
  mkdirSync(join(app, 'node_modules'));
  cpSync(pkg, join(app, 'node_modules/shapeblend'), { recursive: true });
  mkdirSync(join(app, 'app'));
  const cli = join(root, 'dist/cli/main.js');
  execFileSync(process.execPath, [cli, 'blend', join(CARBON, 'locked.svg'), join(CARBON, 'unlocked.svg'), '--no-centre-lines', '-o', join(app, 'app/lock.json'), '--quiet'], { stdio: 'pipe' });
  execFileSync(process.execPath, [cli, 'blend', '--from-d', 'M4 4H28V28H4Z', join(CARBON, 'locked.svg'), '-o', join(app, 'app/square.json'), '--quiet'], { stdio: 'pipe' });
  lock = JSON.parse(readFileSync(join(app, 'app/lock.json'), 'utf8')) as BlendDocumentV1;
  writeFileSync(join(app, 'package.json'), JSON.stringify({ name: 'shapeblend-next-app', private: true, type: 'module' }));
  writeFileSync(join(app, 'next.config.mjs'), `export default { turbopack: { root: ${JSON.stringify(root)} } };\n`);
  writeFileSync(join(app, 'tsconfig.json'), JSON.stringify({
    compilerOptions: {
      target: 'ES2022', lib: ['dom', 'dom.iterable', 'esnext'], allowJs: false, skipLibCheck: true, strict: true, noEmit: true,
      esModuleInterop: true, module: 'esnext', moduleResolution: 'bundler', resolveJsonModule: true, isolatedModules: true,
      jsx: 'react-jsx', incremental: false, plugins: [{ name: 'next' }],
    },
    include: ['next-env.d.ts', '**/*.ts', '**/*.tsx'],
    exclude: ['node_modules'],
  }, null, 2));
  writeFileSync(join(app, 'app/layout.tsx'), LAYOUT);
  writeFileSync(join(app, 'app/page.tsx'), PAGE);
  const r = spawnSync(process.execPath, [join(root, 'node_modules/next/dist/bin/next'), 'build'], {
    cwd: app,
    encoding: 'utf8',
    env: { ...process.env, NEXT_TELEMETRY_DISABLED: '1', NODE_ENV: 'production', CI: '1' },
    timeout: 240_000,
  });
  result = { status: r.status, stdout: r.stdout, stderr: r.stderr };
}, 300_000);

afterAll(() => {
  removePacked(packed);
  if (app) rmSync(app, { recursive: true, force: true });
});

test('the CLI-made document needs the intrinsic path (the case that used to fail)', () => {
  expect(lock.options.path).toBe('linear');
  expect(lock.contours.some((c) => c.path === 'intrinsic')).toBe(true);
});

test('next build succeeds, its type check included', () => {
  const out = `${result.stdout}\n${result.stderr}`;
  expect(result.status, out).toBe(0);
  expect(out).toMatch(/Finished TypeScript/);
  expect(out).not.toMatch(/Type error|FormatError/);
});

test('the prerendered page holds the static frames: exact at 0 and 1, the nearer end at 0.4', () => {
  const html = readFileSync(join(app, '.next/server/app/index.html'), 'utf8');
  const dOf = (id: string) => new RegExp(`<svg[^>]*id="${id}"[^>]*>(?:<title>.*?</title>)?<path[^>]* d="([^"]*)"`).exec(html)?.[1];
  expect(dOf('at-0')).toBe(pathAt(lock, 0, { intrinsic }));
  expect(dOf('at-1')).toBe(pathAt(lock, 1, { intrinsic }));
  expect(dOf('at-04')).toBe(pathAt(lock, 0, { intrinsic }));
  expect(dOf('playing')).toBe(pathAt(lock, 0, { intrinsic }));
  expect(dOf('chain')).toBe(pathAt(lock, 0, { intrinsic }));
  expect(existsSync(join(app, '.next/server/app/index.html'))).toBe(true);
});
