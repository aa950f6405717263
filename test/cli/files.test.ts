// Output files of the built CLI: symbolic links written through (the link stays), FIFOs and
// devices written in place (never replaced), /dev/full an error, no output ever overwriting an
// input, batch outputs kept inside the manifest's folder and checked before any entry runs, and
// --pair-timeout. Every test works in a fresh folder under os.tmpdir(); the only devices touched
// are /dev/full and /dev/null, and /dev/stdout only as a child process's own stdout.
import { execFileSync, spawn, spawnSync } from 'node:child_process';
import {
  chmodSync, closeSync, existsSync, linkSync, lstatSync, mkdirSync, openSync, readdirSync, readFileSync, readlinkSync, realpathSync, statSync,
  symlinkSync, writeFileSync,
} from 'node:fs';
import { createServer } from 'node:net';
import { join } from 'node:path';
import { beforeAll, describe, expect, test } from 'vitest';
import { decodeDocument } from '../../src/format/decode.js';
import { cli, cliAsync, cliMain, ensureBuilt, fixtures, tempDir as anyTempDir } from './run-cli.js';

beforeAll(ensureBuilt, 120_000);

/** The document of `blend square.svg triangle.svg` (on stdout). */
let squareTriangle = '';
beforeAll(() => {
  const r = cli(['blend', 'square.svg', 'triangle.svg']);
  expect(r.status).toBe(0);
  squareTriangle = r.stdout;
});

/** A fresh temporary folder, by its real path (messages name real paths). */
const tempDir = () => realpathSync(anyTempDir());

/**
 * Whether the built CLI writes through a symbolic link rather than replacing it. ensureBuilt()
 * builds only a missing dist/: a dist/ from before these rules would replace /dev/null,
 * /dev/full or /dev/stdout itself (as root), so the tests that touch devices run only when a
 * harmless probe in a temporary folder shows the current rules.
 */
let currentBuild = false;
beforeAll(() => {
  const dir = tempDir();
  writeFileSync(join(dir, 'target.json'), '');
  symlinkSync('target.json', join(dir, 'probe.json'));
  cli(['blend', 'square.svg', 'triangle.svg', '-o', join(dir, 'probe.json')]);
  currentBuild = lstatSync(join(dir, 'probe.json')).isSymbolicLink();
});
function requireCurrentBuild(): void {
  if (!currentBuild) throw new Error('dist/ is older than src/cli (its CLI replaces symbolic links): run `npm run build`; no device was touched');
}

/** A temporary folder with copies of the fixtures square.svg, triangle.svg and ring.svg. */
function withInputs(): string {
  const dir = tempDir();
  for (const f of ['square.svg', 'triangle.svg', 'ring.svg']) writeFileSync(join(dir, f), readFileSync(join(fixtures, f)));
  return dir;
}

/** The bytes of files, to compare after a refused run. */
function snapshot(dir: string, files: readonly string[]): Map<string, Buffer> {
  return new Map(files.map((f) => [f, readFileSync(join(dir, f))]));
}
function expectUnchanged(dir: string, before: Map<string, Buffer>): void {
  for (const [f, bytes] of before) expect(readFileSync(join(dir, f)).equals(bytes), `${f} is byte-identical`).toBe(true);
}

/** No temporary file of an atomic write left in `dir`. */
function expectNoTemporaryFiles(dir: string): void {
  expect(readdirSync(dir).filter((f) => f.endsWith('.tmp'))).toEqual([]);
}

/**
 * A pair that takes tens of seconds (16 contours of 300 segments each, two different wobbles),
 * for the time limit's tests: they stop it after a second or so.
 */
function slowSvg(seed: number, wobble: number): string {
  let state = seed;
  const random = () => ((state = (state * 1103515245 + 12345) % 2147483648) / 2147483648);
  const paths: string[] = [];
  for (let c = 0; c < 16; c++) {
    const cx = (c % 4) * 120 + 60, cy = Math.floor(c / 4) * 120 + 60;
    const pts: string[] = [];
    for (let i = 0; i < 300; i++) {
      const a = (2 * Math.PI * i) / 300;
      const r = 40 + wobble * Math.sin(a * 7 + seed) + (random() - 0.5) * 4;
      pts.push(`${(cx + r * Math.cos(a)).toFixed(2)} ${(cy + r * Math.sin(a)).toFixed(2)}`);
    }
    paths.push(`<path d="M${pts[0]} ${pts.slice(1).map((p) => `L${p}`).join(' ')}Z"/>`);
  }
  return `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 500 500">${paths.join('')}</svg>`;
}

describe('blend -o: what the output path names', () => {
  test('-o through a symlink writes the target and keeps the link', () => {
    const dir = tempDir();
    mkdirSync(join(dir, 'real'));
    writeFileSync(join(dir, 'real/doc.json'), 'old\n');
    symlinkSync('real/doc.json', join(dir, 'link.json'));
    // A chain: a link to the link, through a linked folder.
    symlinkSync('real', join(dir, 'folder'));
    symlinkSync('../link.json', join(dir, 'real/chain.json'));
    const r = cli(['blend', 'square.svg', 'triangle.svg', '-o', join(dir, 'link.json')]);
    expect(r.stderr).toBe('');
    expect(r.status).toBe(0);
    expect(lstatSync(join(dir, 'link.json')).isSymbolicLink()).toBe(true);
    expect(readlinkSync(join(dir, 'link.json'))).toBe('real/doc.json');
    expect(readFileSync(join(dir, 'real/doc.json'), 'utf8')).toBe(squareTriangle);
    writeFileSync(join(dir, 'real/doc.json'), 'old\n');
    expect(cli(['blend', 'square.svg', 'triangle.svg', '-o', join(dir, 'folder/chain.json')]).status).toBe(0);
    expect(lstatSync(join(dir, 'real/chain.json')).isSymbolicLink()).toBe(true);
    expect(lstatSync(join(dir, 'link.json')).isSymbolicLink()).toBe(true);
    expect(readFileSync(join(dir, 'real/doc.json'), 'utf8')).toBe(squareTriangle);
    // The temporary file went beside the target (and is gone), not beside the links.
    expectNoTemporaryFiles(dir);
    expectNoTemporaryFiles(join(dir, 'real'));
  });

  test('-o a dangling symlink creates its target; a target whose folder is missing is an error', () => {
    const dir = tempDir();
    symlinkSync('made.json', join(dir, 'dangling.json'));
    const r = cli(['blend', 'square.svg', 'triangle.svg', '-o', join(dir, 'dangling.json')]);
    expect(r.status).toBe(0);
    expect(lstatSync(join(dir, 'dangling.json')).isSymbolicLink()).toBe(true);
    expect(readFileSync(join(dir, 'made.json'), 'utf8')).toBe(squareTriangle);

    symlinkSync('no-such-folder/x.json', join(dir, 'nowhere.json'));
    const bad = cli(['blend', 'square.svg', 'triangle.svg', '-o', join(dir, 'nowhere.json')]);
    expect(bad.status).toBe(2);
    expect(bad.stderr).toBe(`shapeblend: error [file-unwritable]: ${join(dir, 'nowhere.json')}: cannot write: a symbolic link to ${join(dir, 'no-such-folder/x.json')}, whose folder does not exist\n`);
    expect(existsSync(join(dir, 'no-such-folder'))).toBe(false);
    expect(lstatSync(join(dir, 'nowhere.json')).isSymbolicLink()).toBe(true);
  });

  test('-o a FIFO writes into it (read concurrently) and it stays a FIFO', async () => {
    const dir = tempDir();
    const fifo = join(dir, 'doc.fifo');
    execFileSync('mkfifo', [fifo]);
    const reader = new Promise<string>((resolve, reject) => {
      const p = spawn('cat', [fifo], { stdio: ['ignore', 'pipe', 'inherit'] });
      let text = '';
      p.stdout.setEncoding('utf8').on('data', (d: string) => { text += d; });
      p.on('error', reject);
      p.on('close', () => resolve(text));
    });
    const [r, text] = await Promise.all([cliAsync(['blend', 'square.svg', 'triangle.svg', '-o', fifo]), reader]);
    expect(r.stderr).toBe('');
    expect(r.status).toBe(0);
    expect(text).toBe(squareTriangle);
    expect(lstatSync(fifo).isFIFO()).toBe(true);
    expect(readdirSync(dir)).toEqual(['doc.fifo']);
  });

  test('-o /dev/full is a typed error naming the file (exit 2), and /dev/full stays the device', () => {
    requireCurrentBuild();
    const before = statSync('/dev/full');
    const r = cli(['blend', 'square.svg', 'triangle.svg', '-o', '/dev/full']);
    expect(r.status).toBe(2);
    expect(r.stderr).toBe('shapeblend: error [file-unwritable]: /dev/full: cannot write (character device): no space left on the device\n');
    expect(r.stdout).toBe('');
    const after = lstatSync('/dev/full');
    expect(after.isCharacterDevice()).toBe(true);
    expect([after.ino, after.rdev]).toEqual([before.ino, before.rdev]);
    // render writes through the same code.
    const doc = join(tempDir(), 'doc.json');
    writeFileSync(doc, squareTriangle);
    expect(cli(['render', doc, '-o', '/dev/full']).stderr).toMatch(/\[file-unwritable\]: \/dev\/full: cannot write \(character device\): no space left/);
  });

  test('-o /dev/null is written, not replaced (exit 0)', () => {
    requireCurrentBuild();
    const before = statSync('/dev/null');
    const r = cli(['blend', 'square.svg', 'triangle.svg', '-o', '/dev/null']);
    expect(r.status).toBe(0);
    expect(r.stdout).toBe('');
    const after = lstatSync('/dev/null');
    expect(after.isCharacterDevice()).toBe(true);
    expect([after.ino, after.rdev]).toEqual([before.ino, before.rdev]);
  });

  test('-o /dev/stdout writes the child\'s stdout (a pipe), as -o - does, and replaces nothing', () => {
    requireCurrentBuild();
    const before = lstatSync('/dev/stdout');
    const r = cli(['blend', 'square.svg', 'triangle.svg', '-o', '/dev/stdout']);
    expect(r.stderr).toBe('');
    expect(r.status).toBe(0);
    expect(r.stdout).toBe(squareTriangle);
    expect(cli(['blend', 'square.svg', 'triangle.svg', '-o', '-']).stdout).toBe(squareTriangle);
    const after = lstatSync('/dev/stdout');
    expect([after.isSymbolicLink(), after.ino, after.mode]).toEqual([before.isSymbolicLink(), before.ino, before.mode]);
  });

  test('-o /dev/stdout with stdout redirected to a file appends to that file, which is not replaced', () => {
    requireCurrentBuild();
    const dir = tempDir();
    const file = join(dir, 'log.txt');
    writeFileSync(file, 'earlier line\n');
    const ino = statSync(file).ino;
    const fd = openSync(file, 'a'); // as the shell's >> opens it
    try {
      const r = spawnSync(process.execPath, [cliMain, 'blend', 'square.svg', 'triangle.svg', '-o', '/dev/stdout'], { cwd: fixtures, stdio: ['ignore', fd, 'pipe'], encoding: 'utf8' });
      expect(r.stderr).toBe('');
      expect(r.status).toBe(0);
    } finally {
      closeSync(fd);
    }
    expect(readFileSync(file, 'utf8')).toBe(`earlier line\n${squareTriangle}`);
    expect(statSync(file).ino).toBe(ino);
  });

  test('-o a socket or a folder is an error naming it; neither is replaced', async () => {
    const dir = tempDir();
    const sock = join(dir, 's.sock');
    const server = createServer();
    await new Promise<void>((resolve) => server.listen(sock, resolve));
    try {
      const r = await cliAsync(['blend', 'square.svg', 'triangle.svg', '-o', sock]);
      expect(r.status).toBe(2);
      expect(r.stderr).toBe(`shapeblend: error [file-unwritable]: ${sock}: cannot write (socket): a socket cannot be opened as a file\n`);
      expect(lstatSync(sock).isSocket()).toBe(true);
    } finally {
      server.close();
    }
    mkdirSync(join(dir, 'folder'));
    const r = cli(['blend', 'square.svg', 'triangle.svg', '-o', join(dir, 'folder')]);
    expect(r.status).toBe(2);
    expect(r.stderr).toBe(`shapeblend: error [file-unwritable]: ${join(dir, 'folder')}: cannot write: is a directory\n`);
    expect(readdirSync(join(dir, 'folder'))).toEqual([]);
  });

  test('-o a regular file still replaces it atomically and keeps its permission bits', () => {
    const dir = tempDir();
    const file = join(dir, 'doc.json');
    writeFileSync(file, 'old\n');
    chmodSync(file, 0o640);
    const r = cli(['blend', 'square.svg', 'triangle.svg', '-o', file]);
    expect(r.status).toBe(0);
    expect(readFileSync(file, 'utf8')).toBe(squareTriangle);
    expect(statSync(file).mode & 0o777).toBe(0o640);
    expectNoTemporaryFiles(dir);
    // Missing folders are still made.
    expect(cli(['blend', 'square.svg', 'triangle.svg', '-o', join(dir, 'a/b/doc.json')]).status).toBe(0);
    expect(readFileSync(join(dir, 'a/b/doc.json'), 'utf8')).toBe(squareTriangle);
  });
});

describe('an output never overwrites an input', () => {
  const INPUTS = ['square.svg', 'triangle.svg', 'ring.svg'];

  test('-o equal to the input is refused and the input is unchanged', () => {
    const dir = withInputs();
    const before = snapshot(dir, INPUTS);
    for (const [out, input, role] of [['square.svg', 'square.svg', 'FROM'], ['triangle.svg', 'triangle.svg', 'TO'], [join(dir, 'square.svg'), 'square.svg', 'FROM']]) {
      const r = cli(['blend', 'square.svg', 'triangle.svg', '-o', out], { cwd: dir });
      expect(r.status, out).toBe(1);
      expect(r.stderr).toMatch(new RegExp(`^shapeblend: usage error: -o ${out.replace(/[.*+?^${}()|[\]\\/]/g, '\\$&')} is the same file as the input ${input.replace('.', '\\.')} \\(${role}\\)`));
      expect(r.stderr).toContain('an output never overwrites an input');
      expect(r.stdout).toBe('');
    }
    expectUnchanged(dir, before);
    expectNoTemporaryFiles(dir);
  });

  test('-o naming the input through a symlink, a "..", or a hard link is refused and the input is unchanged', () => {
    const dir = withInputs();
    symlinkSync('square.svg', join(dir, 'alias.svg'));
    linkSync(join(dir, 'triangle.svg'), join(dir, 'hard.svg'));
    mkdirSync(join(dir, 'sub'));
    const before = snapshot(dir, INPUTS);
    const cases: Array<[string, RegExp]> = [
      ['alias.svg', /-o alias\.svg is the same file as the input square\.svg \(FROM\) \(both are .*\/square\.svg\)/],
      ['sub/../square.svg', /-o sub\/\.\.\/square\.svg is the same file as the input square\.svg \(FROM\)/],
      ['missing/../alias.svg', /-o missing\/\.\.\/alias\.svg is the same file as the input square\.svg \(FROM\) \(both are .*\/square\.svg\)/],
      ['hard.svg', /-o hard\.svg is the same file as the input triangle\.svg \(TO\) \(.*\/hard\.svg and .*\/triangle\.svg are hard links to one file\)/],
    ];
    for (const [out, message] of cases) {
      const r = cli(['blend', 'square.svg', 'triangle.svg', '-o', out], { cwd: dir });
      expect(r.status, out).toBe(1);
      expect(r.stderr).toMatch(message);
    }
    expectUnchanged(dir, before);
    expect(lstatSync(join(dir, 'alias.svg')).isSymbolicLink()).toBe(true);
    expect(existsSync(join(dir, 'missing'))).toBe(false);
  });

  test('--meta equal to an input, or to -o, is refused before any work', () => {
    const dir = withInputs();
    const before = snapshot(dir, INPUTS);
    const meta = cli(['blend', 'square.svg', 'triangle.svg', '-o', 'doc.json', '--meta', 'triangle.svg'], { cwd: dir });
    expect(meta.status).toBe(1);
    expect(meta.stderr).toMatch(/--meta triangle\.svg is the same file as the input triangle\.svg \(TO\)/);
    const same = cli(['blend', 'square.svg', 'triangle.svg', '-o', 'doc.json', '--meta', './doc.json'], { cwd: dir });
    expect(same.status).toBe(1);
    expect(same.stderr).toMatch(/--meta \.\/doc\.json is the same file as the output -o doc\.json: an output never overwrites another output/);
    // Refused before the blend: not even -o was written.
    expect(existsSync(join(dir, 'doc.json'))).toBe(false);
    expectUnchanged(dir, before);
  });

  test('an input read from a font or an #id is an input too; stdin and raw path data are not files', () => {
    const dir = withInputs();
    const before = snapshot(dir, INPUTS);
    const r = cli(['blend', 'square.svg#nope', 'triangle.svg', '-o', 'square.svg'], { cwd: dir });
    expect(r.status).toBe(1);
    expect(r.stderr).toMatch(/-o square\.svg is the same file as the input square\.svg#nope \(FROM\)/);
    expectUnchanged(dir, before);
    const d = cli(['blend', '--from-d', 'M0 0H10V10H0Z', '-', '-o', 'doc.json'], { cwd: dir, input: readFileSync(join(dir, 'square.svg'), 'utf8') });
    expect(d.status).toBe(0);
  });

  test('render -o equal to its document is refused and the document is unchanged', () => {
    const dir = tempDir();
    writeFileSync(join(dir, 'doc.json'), squareTriangle);
    symlinkSync('doc.json', join(dir, 'link.svg'));
    const before = snapshot(dir, ['doc.json']);
    for (const out of ['doc.json', 'link.svg']) {
      const r = cli(['render', 'doc.json', '-o', out], { cwd: dir });
      expect(r.status, out).toBe(1);
      expect(r.stderr).toMatch(new RegExp(`^shapeblend: usage error: -o ${out.replace('.', '\\.')} is the same file as the input doc\\.json \\(DOC\\.json\\)`));
    }
    expectUnchanged(dir, before);
    expect(cli(['render', 'doc.json', '-o', 'sheet.svg'], { cwd: dir }).status).toBe(0);
    expect(readFileSync(join(dir, 'sheet.svg'), 'utf8')).toMatch(/^<svg /);
  });
});

describe('batch: outputs inside the manifest folder, never an input, checked before any entry runs', () => {
  /** root/a/b/ holds the manifest and its inputs; root/etc is outside it. */
  function nested(): { root: string; dir: string } {
    const root = tempDir();
    const dir = join(root, 'a/b');
    mkdirSync(dir, { recursive: true });
    mkdirSync(join(root, 'etc'));
    for (const f of ['square.svg', 'triangle.svg', 'ring.svg']) writeFileSync(join(dir, f), readFileSync(join(fixtures, f)));
    return { root, dir };
  }
  const ok = { from: 'square.svg', to: 'triangle.svg' };

  test('batch out escaping the manifest folder is refused', () => {
    const { root, dir } = nested();
    symlinkSync('../../etc', join(dir, 'linked'));
    symlinkSync('../../etc/via-link.json', join(dir, 'link-out.json'));
    writeFileSync(join(dir, 'm.json'), JSON.stringify([
      { ...ok, out: 'out/fine.json' },
      { ...ok, out: '../../etc/x.json' },
      { ...ok, out: join(root, 'etc/absolute.json') },
      { ...ok, out: join(dir, 'out/absolute-inside.json') },
      { ...ok, out: 'linked/through-folder.json' },
      { ...ok, out: 'link-out.json' },
      { ...ok, out: 'out/fine.meta-doc.json', meta: '../meta.json' },
      { ...ok, out: 'out/../../b/out/fine2.json' },
    ]));
    const r = cli(['batch', 'm.json'], { cwd: dir });
    expect(r.status).toBe(2);
    expect(r.stdout).toMatch(/8 entries: 2 written, 0 up to date, 6 failed/);
    expect(readFileSync(join(dir, 'out/fine.json'), 'utf8')).toBe(squareTriangle);
    expect(readFileSync(join(dir, 'out/fine2.json'), 'utf8')).toBe(squareTriangle);
    const e = r.stderr;
    expect(e).toContain(`FAILED   ../../etc/x.json (entry 2, $[1]): [output-outside] m.json: $[1].out: "../../etc/x.json" resolves to ${join(root, 'etc/x.json')}, outside the manifest's folder ${dir} (--allow-outside allows it)`);
    expect(e).toContain(`[output-outside] m.json: $[2].out: "${join(root, 'etc/absolute.json')}" is an absolute path`);
    expect(e).toContain(`[output-outside] m.json: $[3].out: "${join(dir, 'out/absolute-inside.json')}" is an absolute path`);
    expect(e).toContain(`[output-outside] m.json: $[4].out: "linked/through-folder.json" resolves to ${join(root, 'etc/through-folder.json')}, outside`);
    expect(e).toContain(`[output-outside] m.json: $[5].out: "link-out.json" resolves to ${join(root, 'etc/via-link.json')}, outside`);
    expect(e).toContain(`[output-outside] m.json: $[6].meta: "../meta.json" resolves to ${join(root, 'a/meta.json')}, outside`);
    // Nothing was written outside the folder, and the refused entries wrote nothing inside it.
    expect(readdirSync(join(root, 'etc'))).toEqual([]);
    expect(readdirSync(join(root, 'a')).sort()).toEqual(['b']);
    expect(readdirSync(join(dir, 'out')).sort()).toEqual(['fine.json', 'fine2.json']);
    expect(lstatSync(join(dir, 'link-out.json')).isSymbolicLink()).toBe(true);
  });

  test('batch --allow-outside writes outside the folder (an absolute path, "..", a linked folder)', () => {
    const { root, dir } = nested();
    symlinkSync('../../etc', join(dir, 'linked'));
    writeFileSync(join(dir, 'm.json'), JSON.stringify([
      { ...ok, out: '../../etc/x.json' },
      { ...ok, out: join(root, 'etc/absolute.json') },
      { ...ok, out: 'linked/through-folder.json' },
    ]));
    const r = cli(['batch', 'm.json', '--allow-outside'], { cwd: dir });
    expect(r.stderr).toBe('');
    expect(r.status).toBe(0);
    expect(readdirSync(join(root, 'etc')).sort()).toEqual(['absolute.json', 'through-folder.json', 'x.json']);
    for (const f of readdirSync(join(root, 'etc'))) expect(readFileSync(join(root, 'etc', f), 'utf8')).toBe(`${squareTriangle}`);
    expect(lstatSync(join(dir, 'linked')).isSymbolicLink()).toBe(true);
  });

  test('batch out equal to an input of any entry, or to the manifest, is refused and those files are unchanged', () => {
    const { dir } = nested();
    symlinkSync('ring.svg', join(dir, 'ring-alias.svg'));
    const manifest = JSON.stringify([
      { from: 'square.svg', to: 'triangle.svg', out: 'square.svg' },
      { from: 'square.svg', to: 'triangle.svg', out: './sub/../triangle.svg' },
      // ring.svg is an input of a later entry only: every entry is checked before the first runs.
      { from: 'square.svg', to: 'triangle.svg', out: 'ring-alias.svg' },
      { from: 'square.svg', to: 'triangle.svg', out: 'out/doc.json', meta: 'm.json' },
      { from: 'square.svg', to: 'triangle.svg', out: 'm.json' },
      { from: 'square.svg', to: 'triangle.svg', out: 'out/doc.json', meta: 'out/doc.json' },
      { from: 'ring.svg', to: 'square.svg', out: 'out/ring-square.json' },
    ]);
    writeFileSync(join(dir, 'm.json'), manifest);
    const before = snapshot(dir, ['square.svg', 'triangle.svg', 'ring.svg', 'm.json']);
    const r = cli(['batch', 'm.json', '--jobs', '1'], { cwd: dir });
    expect(r.status).toBe(2);
    expect(r.stdout).toMatch(/7 entries: 1 written, 0 up to date, 6 failed/);
    const e = r.stderr;
    expect(e).toContain('FAILED   square.svg (entry 1, $[0]): [output-is-input] m.json: $[0].out: "square.svg" is the same file as the input $[0].from ("square.svg"): an output never overwrites an input');
    expect(e).toContain('[output-is-input] m.json: $[1].out: "./sub/../triangle.svg" is the same file as the input $[0].to ("triangle.svg")');
    expect(e).toContain('[output-is-input] m.json: $[2].out: "ring-alias.svg" is the same file as the input $[6].from ("ring.svg")');
    expect(e).toContain('[output-is-input] m.json: $[3].meta: "m.json" is the manifest itself');
    expect(e).toContain('[output-is-input] m.json: $[4].out: "m.json" is the manifest itself');
    expect(e).toContain('[manifest-entry] m.json: $[5].meta: the same file as the entry\'s "out"');
    expectUnchanged(dir, before);
    expect(lstatSync(join(dir, 'ring-alias.svg')).isSymbolicLink()).toBe(true);
    expect(existsSync(join(dir, 'sub'))).toBe(false);
    expect(readdirSync(join(dir, 'out'))).toEqual(['ring-square.json']);
  });

  test('batch out through a symlink inside the folder writes the target and keeps the link', () => {
    const { dir } = nested();
    mkdirSync(join(dir, 'docs'));
    writeFileSync(join(dir, 'docs/target.json'), 'old\n');
    symlinkSync('docs/target.json', join(dir, 'link.json'));
    writeFileSync(join(dir, 'm.json'), JSON.stringify([{ ...ok, out: 'link.json' }]));
    const r = cli(['batch', 'm.json'], { cwd: dir });
    expect(r.status).toBe(0);
    expect(lstatSync(join(dir, 'link.json')).isSymbolicLink()).toBe(true);
    expect(readFileSync(join(dir, 'docs/target.json'), 'utf8')).toBe(squareTriangle);
    expectNoTemporaryFiles(join(dir, 'docs'));
  });

  test('batch refuses an out that is a FIFO or a device, and an input FIFO, without blocking', () => {
    const { dir } = nested();
    execFileSync('mkfifo', [join(dir, 'out.fifo'), join(dir, 'in.svg')]);
    symlinkSync('/dev/null', join(dir, 'null.json'));
    writeFileSync(join(dir, 'm.json'), JSON.stringify([
      { ...ok, out: 'out.fifo' },
      { ...ok, out: 'null.json' },
      { from: 'in.svg', to: 'triangle.svg', out: 'from-fifo.json' },
      { ...ok, out: 'fine.json' },
    ]));
    const r = cli(['batch', 'm.json', '--allow-outside'], { cwd: dir });
    expect(r.status).toBe(2);
    expect(r.stderr).toContain('[output-not-regular] m.json: $[0].out: "out.fifo" is a FIFO: batch writes regular files only');
    expect(r.stderr).toContain('[output-not-regular] m.json: $[1].out: "null.json" is a character device: batch writes regular files only');
    expect(r.stderr).toContain('[input-not-regular] m.json: $[2].from: "in.svg" is a FIFO: batch reads regular files only');
    expect(readFileSync(join(dir, 'fine.json'), 'utf8')).toBe(squareTriangle);
    expect(lstatSync(join(dir, 'out.fifo')).isFIFO()).toBe(true);
    expect(lstatSync(join(dir, 'null.json')).isSymbolicLink()).toBe(true);
  });
});

describe('--pair-timeout', () => {
  test('batch --pair-timeout fails the slow pair, naming it and the limit; the others are written', async () => {
    const dir = tempDir();
    for (const f of ['square.svg', 'triangle.svg', 'ring.svg']) writeFileSync(join(dir, f), readFileSync(join(fixtures, f)));
    writeFileSync(join(dir, 'slow-a.svg'), slowSvg(1, 10));
    writeFileSync(join(dir, 'slow-b.svg'), slowSvg(2, 15));
    writeFileSync(join(dir, 'm.json'), JSON.stringify([
      { from: 'square.svg', to: 'triangle.svg', out: 'out/first.json' },
      { from: 'slow-a.svg', to: 'slow-b.svg', out: 'out/slow.json', meta: 'out/slow.meta.json' },
      { from: 'square.svg', to: 'triangle.svg', out: 'out/after.json' },
      { from: 'ring.svg', to: 'square.svg', out: 'out/ring-square.json' },
    ]));
    const start = Date.now();
    const r = await cliAsync(['batch', 'm.json', '--jobs', '1', '--pair-timeout', '3'], { cwd: dir });
    expect(Date.now() - start).toBeLessThan(25_000); // the slow pair alone takes longer
    expect(r.status).toBe(2);
    expect(r.stdout).toMatch(/4 entries: 3 written, 0 up to date, 1 failed/);
    expect(r.stderr).toContain('FAILED   out/slow.json (entry 2, $[1]): [pair-timeout] slow-a.svg → slow-b.svg: stopped after the time limit of 3 s (--pair-timeout)');
    for (const f of ['first', 'after']) expect(readFileSync(join(dir, `out/${f}.json`), 'utf8')).toBe(squareTriangle);
    expect(decodeDocument(readFileSync(join(dir, 'out/ring-square.json'), 'utf8')).format).toBe('shapeblend');
    expect(readdirSync(join(dir, 'out')).sort()).toEqual(['after.json', 'first.json', 'ring-square.json']);
  }, 60_000);

  test('blend --pair-timeout stops a slow pair (exit 2, naming the pair and the limit); a fast one gives the same document', async () => {
    const dir = tempDir();
    writeFileSync(join(dir, 'slow-a.svg'), slowSvg(1, 10));
    writeFileSync(join(dir, 'slow-b.svg'), slowSvg(2, 15));
    const start = Date.now();
    const r = await cliAsync(['blend', 'slow-a.svg', 'slow-b.svg', '-o', 'doc.json', '--pair-timeout', '1'], { cwd: dir });
    expect(Date.now() - start).toBeLessThan(20_000);
    expect(r.status).toBe(2);
    expect(r.stderr).toBe('shapeblend: error [pair-timeout]: slow-a.svg → slow-b.svg: stopped after the time limit of 1 s (--pair-timeout)\n');
    expect(readdirSync(dir).sort()).toEqual(['slow-a.svg', 'slow-b.svg']);
    const fast = cli(['blend', 'square.svg', 'triangle.svg', '--pair-timeout', '60']);
    expect(fast.status).toBe(0);
    expect(fast.stdout).toBe(squareTriangle);
  }, 60_000);

  test('--pair-timeout takes a positive number of seconds (usage error, exit 1)', () => {
    for (const cmd of [['blend', 'square.svg', 'triangle.svg'], ['batch', 'batch/manifest.json']]) {
      for (const v of ['0', '-1', 'soon', '1e9']) {
        const r = cli([...cmd, `--pair-timeout=${v}`]);
        expect(r.status, `${cmd[0]} ${v}`).toBe(1);
        expect(r.stderr).toMatch(/^shapeblend: usage error: --pair-timeout "/);
      }
    }
  });

  test('help documents --pair-timeout, --allow-outside and the output rules', () => {
    const blendHelp = cli(['blend', '--help']).stdout;
    expect(blendHelp).toMatch(/--pair-timeout S {4}stop reading and blending after S seconds/);
    expect(blendHelp).toMatch(/Output files \(-o, --meta, a manifest's "out" and "meta"\):/);
    expect(blendHelp).toContain('A symbolic link is written through to its target');
    const batchHelp = cli(['batch', '--help']).stdout;
    expect(batchHelp).toMatch(/--pair-timeout S {4}stop an entry still reading or blending after S seconds/);
    expect(batchHelp).toMatch(/--allow-outside {5}allow outputs outside the manifest's folder/);
    const added = batchHelp.slice(batchHelp.indexOf('Before the first entry runs'));
    expect(Math.max(...`${blendHelp}\n${added}`.split('\n').map((l) => l.length))).toBeLessThanOrEqual(100);
  });
});
