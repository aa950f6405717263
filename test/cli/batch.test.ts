// `shapeblend batch`, run as the built CLI on a copy of test/fixtures/cli/batch: parallel workers,
// a broken entry that does not stop the others, atomic writes, up-to-date skipping, progress.
import { existsSync, readdirSync, readFileSync, utimesSync, writeFileSync } from 'node:fs';
import { spawnSync } from 'node:child_process';
import { join } from 'node:path';
import { beforeAll, describe, expect, test } from 'vitest';
import { decodeDocument } from '../../src/format/decode.js';
import { cli, cliAsync, cliMain, ensureBuilt, fixtures, tempDir, tinosWoff, courierWoff } from './run-cli.js';

beforeAll(ensureBuilt, 120_000);

const batchFixtures = join(fixtures, 'batch');
const OUTS = ['out/square-triangle.json', 'out/triangle-ring.json', 'out/ring-square.json'];

describe('shapeblend batch MANIFEST.json', () => {
  test('a broken entry is reported with its file and reason; the others are still written; exit code 2', async () => {
    const dir = tempDir(batchFixtures);
    const r = await cliAsync(['batch', 'manifest.json', '--jobs', '2'], { cwd: dir });
    expect(r.status).toBe(2);
    for (const o of OUTS) expect(decodeDocument(readFileSync(join(dir, o), 'utf8')).format).toBe('shapeblend');
    expect(existsSync(join(dir, 'out/broken-square.json'))).toBe(false);
    expect(r.stderr).toMatch(/FAILED +out\/broken-square\.json \(entry 3, \$\[2\]\): \[svg-path-syntax\] bad-path\.svg:3:3: <path id="broken"> \(element 3\), attribute d, offset 17/);
    expect(r.stdout).toMatch(/^batch: 4 entries: 3 written, 0 up to date, 1 failed \(\d+\.\d s\)$/m);
    for (const o of OUTS) expect(r.stdout).toContain(`written  ${o}`);
    expect(r.stderr).not.toMatch(/\n\s+at /); // no stack trace
    // Atomic writes leave no temporary files behind.
    expect(readdirSync(join(dir, 'out')).filter((f) => f.endsWith('.tmp'))).toEqual([]);
    const meta = JSON.parse(readFileSync(join(dir, 'out/ring-square.meta.json'), 'utf8'));
    expect(meta).toMatchObject({ format: 'shapeblend-meta', document: 'out/ring-square.json', from: { input: 'ring.svg', viewBox: [0, 0, 24, 24] } });
  });

  test('outputs are byte-identical to `shapeblend blend` with the same options, whatever --jobs', async () => {
    const one = tempDir(batchFixtures);
    const two = tempDir(batchFixtures);
    await Promise.all([cliAsync(['batch', 'manifest.json', '-j', '1'], { cwd: one }), cliAsync(['batch', 'manifest.json', '-j', '3'], { cwd: two })]);
    for (const o of OUTS) expect(readFileSync(join(one, o), 'utf8')).toBe(readFileSync(join(two, o), 'utf8'));
    const direct = cli(['blend', 'triangle.svg', 'ring.svg', '--stretch', '2', '--soft-knots', '0.1'], { cwd: one });
    expect(readFileSync(join(one, 'out/triangle-ring.json'), 'utf8')).toBe(direct.stdout);
  });

  test('outputs newer than both inputs are skipped; a touched input, changed options or --force rebuild', () => {
    const dir = tempDir(batchFixtures);
    cli(['batch', 'manifest.json'], { cwd: dir });
    const again = cli(['batch', 'manifest.json'], { cwd: dir });
    expect(again.stdout).toMatch(/3 up to date/);
    expect(again.stdout).toContain('skipped  out/square-triangle.json  (up to date)');

    // Inputs an hour old, outputs 50 minutes, then triangle.svg (input of entries 1 and 2) edited
    // half an hour ago.
    const ago = (min: number) => new Date(Date.now() - min * 60_000);
    for (const f of ['square.svg', 'triangle.svg', 'ring.svg', 'bad-path.svg']) utimesSync(join(dir, f), ago(60), ago(60));
    for (const f of [...OUTS, 'out/ring-square.meta.json']) utimesSync(join(dir, f), ago(50), ago(50));
    utimesSync(join(dir, 'triangle.svg'), ago(30), ago(30));
    const touched = cli(['batch', 'manifest.json'], { cwd: dir });
    expect(touched.stdout).toMatch(/2 written, 1 up to date, 1 failed/);
    expect(touched.stdout).toContain('skipped  out/ring-square.json');

    const manifest = JSON.parse(readFileSync(join(dir, 'manifest.json'), 'utf8'));
    manifest[3].options = { kink: 2 };
    writeFileSync(join(dir, 'manifest.json'), JSON.stringify(manifest));
    const changed = cli(['batch', 'manifest.json'], { cwd: dir });
    expect(changed.stdout).toMatch(/1 written, 2 up to date, 1 failed/);
    expect(decodeDocument(readFileSync(join(dir, 'out/ring-square.json'), 'utf8')).options.kink).toBe(2);

    // The quality guard may keep an alternative (here: c_k = 1); its document records the changed
    // option, and is still up to date for the requested one. An alternative the CLI does not know
    // means a rebuild, never a wrong skip.
    const stFile = join(dir, 'out/square-triangle.json');
    const guarded = JSON.parse(readFileSync(stFile, 'utf8'));
    guarded.options.kink = 1;
    guarded.quality = { ...guarded.quality, tried: [{ change: 'kink c_k = 1', clean: true, minAreaRatio: 1 }], chosen: 'kink c_k = 1' };
    writeFileSync(stFile, JSON.stringify(guarded));
    expect(cli(['batch', 'manifest.json'], { cwd: dir }).stdout).toContain('skipped  out/square-triangle.json');
    guarded.quality.chosen = 'something new';
    writeFileSync(stFile, JSON.stringify(guarded));
    expect(cli(['batch', 'manifest.json'], { cwd: dir }).stdout).toContain('written  out/square-triangle.json');
    manifest[0].options = { guard: false };
    writeFileSync(join(dir, 'manifest.json'), JSON.stringify(manifest));
    expect(cli(['batch', 'manifest.json'], { cwd: dir }).stdout).toContain('written  out/square-triangle.json');
    expect(decodeDocument(readFileSync(stFile, 'utf8')).options.guard).toBe(false);

    const forced = cli(['batch', 'manifest.json', '--force'], { cwd: dir });
    expect(forced.stdout).toMatch(/3 written, 0 up to date, 1 failed/);
  });

  test('entries can name font glyphs; bad entries fail with their JSON path, the rest run', () => {
    const dir = tempDir();
    writeFileSync(join(dir, 'square.svg'), readFileSync(join(batchFixtures, 'square.svg')));
    writeFileSync(join(dir, 'm.json'), JSON.stringify([
      { from: `${tinosWoff}:a`, to: `${courierWoff}:a`, out: 'glyphs/a.json' },
      { from: 'square.svg', to: 'square.svg', out: 'bad-option.json', options: { strech: 2 } },
      { from: 'square.svg', out: 'missing-to.json' },
      { from: 'square.svg', to: 'nope.svg', out: 'missing-file.json' },
      { from: 'square.svg', to: `${tinosWoff}:U+10FFFF`, out: 'no-glyph.json' },
      { from: 'square.svg', to: 'square.svg', out: 'glyphs/a.json' },
    ]));
    const r = cli(['batch', 'm.json'], { cwd: dir });
    expect(r.status).toBe(2);
    expect(decodeDocument(readFileSync(join(dir, 'glyphs/a.json'), 'utf8')).contours.length).toBeGreaterThan(1);
    expect(r.stderr).toContain('m.json: $[1].options.strech: unknown option');
    expect(r.stderr).toContain('m.json: $[2].to: missing');
    expect(r.stderr).toContain('[file-unreadable] nope.svg: cannot read: no such file');
    expect(r.stderr).toMatch(/\[font-no-glyph\] .*tinos-latin-400-normal\.woff: the font has no glyph for U\+10FFFF/);
    expect(r.stderr).toContain('$[5].out: the same file as an output of entry $[0]');
    expect(r.stdout).toMatch(/6 entries: 1 written, 0 up to date, 5 failed/);
  });

  test('a manifest that is not JSON, or not an array, is bad input (exit 2); a missing one too', () => {
    const dir = tempDir();
    writeFileSync(join(dir, 'bad.json'), '[{"from": "a.svg",');
    const r = cli(['batch', 'bad.json'], { cwd: dir });
    expect(r.status).toBe(2);
    expect(r.stderr).toMatch(/^shapeblend: error \[manifest-json\]: bad\.json: not valid JSON/);
    writeFileSync(join(dir, 'obj.json'), '{"from": "a.svg"}');
    expect(cli(['batch', 'obj.json'], { cwd: dir }).stderr).toMatch(/\[manifest-structure\]: obj\.json: \$: expected a JSON array/);
    expect(cli(['batch', 'none.json'], { cwd: dir }).status).toBe(2);
    expect(cli(['batch'], { cwd: dir }).status).toBe(1);
    expect(cli(['batch', 'obj.json', '--jobs', '0'], { cwd: dir }).status).toBe(1);
  });

  test('an empty manifest succeeds with a summary', () => {
    const dir = tempDir();
    writeFileSync(join(dir, 'empty.json'), '[]');
    const r = cli(['batch', 'empty.json'], { cwd: dir });
    expect(r.status).toBe(0);
    expect(r.stdout).toBe('batch: 0 entries: 0 written, 0 up to date, 0 failed (0.0 s)\n');
  });

  test('progress: a bar redrawn on stderr (--progress bar, as on a terminal), no per-entry lines', () => {
    const dir = tempDir(batchFixtures);
    const r = cli(['batch', 'manifest.json', '--progress', 'bar'], { cwd: dir });
    expect(r.stderr).toContain('\r\x1b[2K');
    expect(r.stderr).toMatch(/\] 4\/4 {2}3 written, 0 up to date, 1 failed/);
    expect(r.stdout).not.toContain('written  out/');
    expect(r.stdout).toMatch(/4 entries: 3 written/);
  });

  test.runIf(existsSync('/usr/bin/script'))('on a real terminal (script(1)) the bar is the default', () => {
    const dir = tempDir(batchFixtures);
    const r = spawnSync('/usr/bin/script', ['-qec', `${process.execPath} ${cliMain} batch manifest.json`, '/dev/null'], { cwd: dir, encoding: 'utf8' });
    expect(r.stdout).toContain('\x1b[2K');
    expect(r.stdout).toMatch(/4\/4/);
    expect(r.status).toBe(2);
  });
});
