// The player's size budget: 2 KB minified and gzipped (esbuild --minify, gzip -9), the number
// the project promises; and it must import nothing at run time.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { gzipSync } from 'node:zlib';
import { build } from 'esbuild';
import { expect, test } from 'vitest';

const root = resolve(import.meta.dirname, '../..');

async function gzipped(entry: string): Promise<{ bytes: number; imports: string[] }> {
  const r = await build({ entryPoints: [resolve(root, entry)], bundle: true, minify: true, format: 'esm', target: 'es2022', write: false, metafile: true, logLevel: 'error' });
  const imports = Object.values(r.metafile.outputs).flatMap((o) => o.imports.map((i) => i.path));
  return { bytes: gzipSync(Buffer.from(r.outputFiles[0].contents), { level: 9 }).length, imports };
}

test('shapeblend/player stays within 2048 bytes gzipped and has no dependencies', async () => {
  const { bytes, imports } = await gzipped('src/player/index.ts');
  console.log(`player: ${bytes} bytes gzipped`);
  expect(imports).toEqual([]);
  expect(bytes).toBeLessThanOrEqual(2048);
});

test('shapeblend/player/intrinsic stays within 1024 bytes gzipped', async () => {
  const { bytes, imports } = await gzipped('src/player/intrinsic.ts');
  expect(imports).toEqual([]);
  expect(bytes).toBeLessThanOrEqual(1024);
});

test('shapeblend/player/decode stays within 1024 bytes gzipped', async () => {
  const { bytes, imports } = await gzipped('src/player/decode.ts');
  expect(imports).toEqual([]);
  expect(bytes).toBeLessThanOrEqual(1024);
});

test('shapeblend/player/fast (the byte writer with its own copy of the drawing code) stays within 2048 bytes gzipped', async () => {
  const { bytes, imports } = await gzipped('src/player/fast.ts');
  expect(imports).toEqual([]);
  expect(bytes).toBeLessThanOrEqual(2048);
});

test('shapeblend/player/sequence stays within 2048 bytes gzipped alone, and adds at most 400 beside the player', async () => {
  const alone = await gzipped('src/player/sequence.ts');
  expect(alone.imports).toEqual([]);
  expect(alone.bytes).toBeLessThanOrEqual(2048);
  // An app that plays both single documents and sequences: the shared drawing code counts once.
  const r = await build({ stdin: { contents: "export * from './src/player/index.ts'; export * from './src/player/sequence.ts';", resolveDir: root, loader: 'ts' }, bundle: true, minify: true, format: 'esm', target: 'es2022', write: false, logLevel: 'error' });
  const both = gzipSync(Buffer.from(r.outputFiles[0].contents), { level: 9 }).length;
  const player = (await gzipped('src/player/index.ts')).bytes;
  console.log(`player/sequence: ${alone.bytes} bytes alone, ${both - player} beside the player`);
  expect(both - player).toBeLessThanOrEqual(400);
});

test('the package exports the player, its decoder, its intrinsic path and its fast writer', () => {
  const pkg = JSON.parse(readFileSync(resolve(root, 'package.json'), 'utf8'));
  expect(pkg.exports['./player/decode'].import).toBe('./dist/player/decode.js');
  expect(pkg.exports['./player'].import).toBe('./dist/player/index.js');
  expect(pkg.exports['./player/intrinsic'].import).toBe('./dist/player/intrinsic.js');
  expect(pkg.exports['./player/fast'].import).toBe('./dist/player/fast.js');
  expect(pkg.exports['./player/sequence'].import).toBe('./dist/player/sequence.js');
});
