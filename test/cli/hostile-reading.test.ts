// Files that are not what they claim (issue 25, items 1, 3, 9 and 10): devices, FIFOs, endless
// stdin, oversized files, <image> references that the usvg normaliser would follow, stale
// temporaries of a killed batch, a folder given as an output, XML errors that would echo a
// file's bytes, a read-only file system. Each run of the CLI is a subprocess with a hang guard
// (it is killed after GUARD_MS) and an address-space cap, so that a regression fails the test
// instead of blocking the worker or eating the machine's memory.
import { spawn, spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, openSync, closeSync, readdirSync, readFileSync, truncateSync, utimesSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import fc from 'fast-check';
import { XMLParser } from 'fast-xml-parser';
import { beforeAll, describe, expect, test } from 'vitest';
import { InputError } from '../../src/cli/cli-error.js';
import { selfContainedSvg } from '../../src/cli/input/normalize-svg.js';
import { MAX_FONT_BYTES, MAX_INPUT_BYTES, readInputFile } from '../../src/cli/input/read-input-file.js';
import { endlessStreamCase, endlessStreams, hostileFileCase, hostileFiles, hostileFileSet } from '../fuzz/hostile-files.js';
import { cliMain, ensureBuilt, fixtures, tempDir } from './run-cli.js';

/** A run still going after this long is a hang (a fixed run takes well under 2 s). */
const GUARD_MS = 15_000;

interface Run {
  readonly status: number | null;
  readonly stdout: string;
  readonly stderr: string;
  /** Whether the guard had to kill it. */
  readonly killed: boolean;
}

/**
 * Runs the built CLI under a 4 GB address-space limit, killed after GUARD_MS.
 * @param stdin 'zero': an endless stream (/dev/zero); 'open': a pipe never written nor closed;
 *   a string: that text; default: nothing (closed at once)
 */
function run(args: readonly string[], opts: { cwd?: string; stdin?: 'zero' | 'open' | string } = {}): Promise<Run> {
  return new Promise((resolve, reject) => {
    const quoted = [process.execPath, cliMain, ...args].map((a) => `'${a.replace(/'/g, `'\\''`)}'`).join(' ');
    const zero = opts.stdin === 'zero' ? openSync('/dev/zero', 'r') : undefined;
    const p = spawn('sh', ['-c', `ulimit -v 4000000; exec ${quoted}`], {
      cwd: opts.cwd ?? fixtures, stdio: [zero ?? 'pipe', 'pipe', 'pipe'],
    });
    if (zero !== undefined) closeSync(zero);
    let stdout = '', stderr = '', killed = false;
    const timer = setTimeout(() => { killed = true; p.kill('SIGKILL'); }, GUARD_MS);
    p.stdout!.setEncoding('utf8').on('data', (d: string) => { stdout += d; });
    p.stderr!.setEncoding('utf8').on('data', (d: string) => { stderr += d; });
    if (p.stdin) {
      p.stdin.on('error', () => { /* the CLI may exit before reading */ });
      if (typeof opts.stdin === 'string' && opts.stdin !== 'open') p.stdin.end(opts.stdin);
      else if (opts.stdin !== 'open') p.stdin.end();
    }
    p.on('error', reject);
    p.on('close', (status) => {
      clearTimeout(timer);
      p.stdin?.destroy();
      resolve({ status, stdout, stderr, killed });
    });
  });
}

function mkfifo(path: string): void {
  const r = spawnSync('mkfifo', [path]);
  if (r.status !== 0) throw new Error(`mkfifo ${path} failed: ${r.stderr}`);
}

const SQUARE = join(fixtures, 'square.svg');
const CIRCLE = join(fixtures, 'circle.svg');

/** An SVG that goes through the normaliser (a <style>) and references `href` from an <image>. */
function imageSvg(href: string, extra = ''): string {
  return [
    '<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink" viewBox="0 0 24 24">',
    '<style>.on { fill: #123 }</style>',
    '<rect class="on" x="2" y="2" width="20" height="20"/>',
    `<image xlink:href="${href}" width="24" height="24"/>`,
    `<image href="${href}" width="24" height="24"/>`,
    extra,
    '</svg>',
  ].join('');
}

let dir: string;
let fifo: string;

beforeAll(() => {
  ensureBuilt();
  dir = tempDir();
  fifo = join(dir, 'no-writer.fifo');
  mkfifo(fifo);
});

describe('the usvg normaliser reads no file but its input (issue 25, item 1)', () => {
  test('<image href> to /dev/zero and to a FIFO with no writer: blend ends with the square, the images skipped (was: 15 GB, or a hang)', async () => {
    const svg = join(dir, 'image-refs.svg');
    writeFileSync(svg, imageSvg('/dev/zero', `<image href="${fifo}" width="1" height="1"/><filter id="f"><feImage href="${fifo}"/></filter>`));
    const r = await run(['blend', svg, SQUARE]);
    expect(r.killed).toBe(false);
    expect(r.status).toBe(0);
    expect(r.stderr).toMatch(/image-refs\.svg: read through resvg's normaliser, which applied CSS in <style>/);
    expect(r.stderr).toMatch(/image-refs\.svg: <image> elements were skipped: the normaliser reads no file but the input/);
    expect(JSON.parse(r.stdout).format).toBe('shapeblend');
  }, 30_000);

  test('batch --pair-timeout 3 with an <image href> to a FIFO: the pair is written and batch exits (was: reported failed, never exited)', async () => {
    const d = tempDir();
    writeFileSync(join(d, 'a.svg'), imageSvg(fifo));
    writeFileSync(join(d, 'm.json'), JSON.stringify([{ from: 'a.svg', to: SQUARE, out: 'a.json' }]));
    const r = await run(['batch', 'm.json', '--pair-timeout', '3', '-j', '1'], { cwd: d });
    expect(r.killed).toBe(false);
    expect(r.status).toBe(0);
    expect(existsSync(join(d, 'a.json'))).toBe(true);
  }, 30_000);

  test('what resvg is given has no <image> / <feImage> (any prefix), no reference out of the document, no DOCTYPE whose entities could make markup', () => {
    const text = [
      '<?xml version="1.0"?><?xml-stylesheet href="/dev/zero"?>',
      '<!DOCTYPE svg [<!ENTITY img "&#60;image href=\'/dev/zero\'/&#62;"><!ENTITY ns "http://www.w3.org/2000/svg">]>',
      '<svg xmlns="&ns;" xmlns:s="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink">',
      '<!-- <image href="/dev/zero"/> --><style><![CDATA[.a > b { fill: red }]]></style>',
      '<s:image href="/dev/zero"/><image xlink:href="file:///dev/zero"><title>x</title></image>',
      '<filter id="f"><feImage xlink:href="/dev/urandom"/></filter>',
      '<use href="other.svg#x"/><use xlink:href=" #local"/><a href="/etc/passwd"><rect width="1" height="1" title="a &quot;q&quot; &lt;b&gt;"/></a>',
      '&img;</svg>',
    ].join('');
    const safe = selfContainedSvg(text)!;
    const tree = new XMLParser({ preserveOrder: true, ignoreAttributes: false, attributeNamePrefix: '', trimValues: false }).parse(safe) as unknown[];
    const tags: string[] = [];
    const hrefs: string[] = [];
    const walk = (nodes: unknown[]) => {
      for (const n of nodes as Array<Record<string, unknown>>) {
        const tag = Object.keys(n).find((k) => k !== ':@')!;
        if (tag.startsWith('#')) continue;
        tags.push(tag);
        for (const [k, v] of Object.entries((n[':@'] ?? {}) as Record<string, string>)) if (/href$/i.test(k)) hrefs.push(v);
        walk(n[tag] as unknown[]);
      }
    };
    walk(tree);
    expect(tags).toEqual(['svg', 'style', 'filter', 'use', 'use', 'a', 'rect']);
    expect(hrefs).toEqual([' #local']);
    expect(safe).not.toMatch(/DOCTYPE|ENTITY|<\?|<!--|\/dev\/|passwd/);
    // The entity's markup stays text; CSS and attribute values keep their meaning.
    expect(safe).toContain('&amp;img;');
    expect(safe).toContain('.a &gt; b { fill: red }');
    expect(safe).toContain('title="a &quot;q&quot; &lt;b&gt;"');
  });
});

describe('input files are bounded: regular files only, at most a limit of bytes (issue 25, item 3)', () => {
  test('blend a.svg /dev/zero, /dev/urandom, a FIFO with no writer, a folder: exit 2 naming the file and what it is (was: 8.4 GB in 30 s, or a hang)', async () => {
    await Promise.all(([['/dev/zero', 'a character device'], ['/dev/urandom', 'a character device'], [fifo, 'a FIFO'], [dir, 'a folder']] as const).map(async ([input, what]) => {
      const r = await run(['blend', SQUARE, input]);
      expect(r.killed).toBe(false);
      expect(r.status).toBe(2);
      expect(r.stderr).toContain(`error [input-not-regular]: ${input}: cannot read: it is ${what}, not a regular file`);
    }));
  }, 60_000);

  test('export, inspect and batch of /dev/zero, and a font glyph from /dev/zero: exit 2, input-not-regular', async () => {
    mkfifo(`${fifo}.ttf`);
    await Promise.all([['export', '/dev/zero', '--to', 'css'], ['inspect', '/dev/zero'], ['batch', '/dev/zero'], ['outline', `${fifo}.ttf:A`]].map(async (args) => {
      const r = await run(args);
      expect(r.killed).toBe(false);
      expect(r.status).toBe(2);
      expect(r.stderr).toMatch(/error \[input-not-regular\]: .*: cannot read: it is a (character device|FIFO)/);
    }));
  }, 60_000);

  test('a 600 MB SVG exits 2 naming the input limit (was: exit 3, "Cannot create a string longer than 0x1fffffe8")', async () => {
    const big = join(dir, 'big.svg');
    writeFileSync(big, '<svg xmlns="http://www.w3.org/2000/svg">');
    truncateSync(big, 600_000_000); // sparse: no 600 MB written
    const r = await run(['blend', big, SQUARE]);
    expect(r.killed).toBe(false);
    expect(r.status).toBe(2);
    expect(r.stderr).toContain(`error [input-too-large]: ${big}: 600000000 bytes, over the input limit of 16 MiB (${MAX_INPUT_BYTES} bytes)`);
  }, 30_000);

  test('a font over its own limit, a blend document over the input limit: input-too-large', async () => {
    const font = join(dir, 'huge.ttf');
    writeFileSync(font, '');
    truncateSync(font, MAX_FONT_BYTES + 1);
    const doc = join(dir, 'huge.json');
    writeFileSync(doc, '');
    truncateSync(doc, MAX_INPUT_BYTES + 1);
    const [f, d] = await Promise.all([run(['outline', `${font}:A`]), run(['inspect', doc])]);
    expect(f.status).toBe(2);
    expect(f.stderr).toContain(`huge.ttf: ${MAX_FONT_BYTES + 1} bytes, over the input limit of 32 MiB`);
    expect(d.status).toBe(2);
    expect(d.stderr).toContain(`huge.json: ${MAX_INPUT_BYTES + 1} bytes, over the input limit of 16 MiB`);
  }, 30_000);

  test('--from-d - and "-" with an endless stdin (< /dev/zero): exit 2 past the input limit (was: unbounded memory)', async () => {
    await Promise.all([['blend', '--from-d', '-', SQUARE], ['blend', '-', SQUARE], ['inspect', '-']].map(async (args) => {
      const r = await run(args, { stdin: 'zero' });
      expect(r.killed).toBe(false);
      expect(r.status).toBe(2);
      expect(r.stderr).toContain(`error [input-too-large]: <stdin>: more bytes than the input limit of 16 MiB (${MAX_INPUT_BYTES} bytes)`);
    }));
  }, 60_000);

  test('--pair-timeout bounds reading: stdin that never ends stops the pair at the limit (was: waited for ever)', async () => {
    const r = await run(['blend', '-', SQUARE, '--pair-timeout', '1'], { stdin: 'open' });
    expect(r.killed).toBe(false);
    expect(r.status).toBe(2);
    expect(r.stderr).toContain('error [pair-timeout]: <stdin> → ');
    expect(r.stderr).toContain('stopped after the time limit of 1 s (--pair-timeout)');
  }, 30_000);

  test('--pair-timeout: blend reads its inputs in the worker, with their warnings and meta as before', async () => {
    const svg = join(dir, 'styled.svg');
    writeFileSync(svg, imageSvg('/dev/zero'));
    const meta = join(dir, 'styled.meta.json');
    const r = await run(['blend', svg, CIRCLE, '--pair-timeout', '20', '--meta', meta]);
    expect(r.status).toBe(0);
    expect(r.stderr).toMatch(/styled\.svg: read through resvg's normaliser/);
    const m = JSON.parse(readFileSync(meta, 'utf8'));
    expect(m.from.input).toBe(svg);
    expect(m.from.viewBox).toEqual([0, 0, 24, 24]);
  }, 30_000);

  test('batch --pair-timeout: batch exits after a timed-out pair', async () => {
    const d = tempDir();
    writeFileSync(join(d, 'm.json'), JSON.stringify([
      { from: SQUARE, to: CIRCLE, out: 'slow.json' },
    ]));
    // 1 ms: no pair is read and blended in that time.
    const r = await run(['batch', 'm.json', '--pair-timeout', '0.001', '-j', '1'], { cwd: d });
    expect(r.killed).toBe(false);
    expect(r.status).toBe(2);
    expect(r.stderr).toContain('[pair-timeout]');
  }, 30_000);

  test('readInputFile refuses before reading: a FIFO does not block, a device is never read', () => {
    const refuse = (f: string) => { try { readInputFile(f, 'x'); } catch (e) { return e; } return null; };
    for (const f of [fifo, '/dev/zero', '/dev/null', dir]) {
      const e = refuse(f);
      expect(e).toBeInstanceOf(InputError);
      expect((e as InputError).code).toBe('input-not-regular');
    }
    expect((refuse(join(dir, 'missing')) as InputError).code).toBe('file-unreadable');
    const small = join(dir, 'small.txt');
    writeFileSync(small, 'abc');
    expect(readInputFile(small, 'small.txt', 3).toString()).toBe('abc');
    expect(refuse(small)).toBe(null);
    expect(() => readInputFile(small, 'small.txt', 2)).toThrow(/small\.txt: 3 bytes, over the input limit of 2 bytes/);
  });
});

describe('batch removes the stale temporaries of its own naming, and nothing else (issue 25, item 9)', () => {
  test('temporaries a killed run left (dead pid, older than the run) are removed; others with similar names are kept (was: kept for ever)', async () => {
    const d = tempDir();
    writeFileSync(join(d, 'm.json'), JSON.stringify([{ from: SQUARE, to: CIRCLE, out: 'out/a.json', meta: 'out/a.meta.json' }]));
    mkdirSync(join(d, 'out'));
    const dead = 999999999; // above any pid_max: no such process
    const old = new Date(Date.now() - 3600_000);
    const stale = [`.a.json.${dead}.0123abcd.tmp`, `.a.meta.json.${dead}.deadbeef.tmp`];
    const kept = [
      `.a.json.${process.pid}.0123abcd.tmp`, // a running process (this test's): maybe mid-write
      `.a.json.${dead}.0123abcd.tmp.bak`, `.a.json.${dead}.0123abc.tmp`, `.a.json.${dead}.0123ABCD.tmp`,
      `a.json.${dead}.0123abcd.tmp`, `.b.json.${dead}.0123abcd.tmp`, `.a.json.x${dead}.0123abcd.tmp`,
      `.a.json.${dead}.fresh000.tmp`.replace('fresh000', 'fe5e0000'), // fresh: written after the run started
    ];
    for (const f of [...stale, ...kept]) writeFileSync(join(d, 'out', f), 'partial');
    for (const f of [...stale, ...kept.slice(0, -1)]) utimesSync(join(d, 'out', f), old, old);
    const future = new Date(Date.now() + 3600_000);
    utimesSync(join(d, 'out', kept[kept.length - 1]), future, future);
    mkdirSync(join(d, 'out', `.a.json.${dead}.00000000.tmp`)); // a folder of that name: not a file
    const r = await run(['batch', 'm.json', '-j', '1'], { cwd: d });
    expect(r.status).toBe(0);
    expect(r.stderr).toContain('removed 2 temporary files left by an interrupted earlier run');
    expect(readdirSync(join(d, 'out')).sort()).toEqual([...kept, 'a.json', 'a.meta.json', `.a.json.${dead}.00000000.tmp`].sort());
  }, 30_000);
});

describe('smaller CLI items (issue 25, item 10)', () => {
  test('a manifest "out": "sub/" is refused as a folder (was: wrote a file named "sub")', async () => {
    const d = tempDir();
    writeFileSync(join(d, 'm.json'), JSON.stringify([{ from: SQUARE, to: CIRCLE, out: 'sub/' }, { from: SQUARE, to: CIRCLE, out: 'ok.json', meta: 'meta/' }]));
    const r = await run(['batch', 'm.json', '-j', '1'], { cwd: d });
    expect(r.status).toBe(2);
    expect(r.stderr).toContain('m.json: $[0].out: "sub/" names a folder (it ends with "/"); "out" is the file to write, e.g. "sub/blend.json"');
    expect(r.stderr).toContain('m.json: $[1].meta: "meta/" names a folder');
    expect(readdirSync(d).sort()).toEqual(['m.json']);
  }, 30_000);

  test('-o sub/ is refused as a folder (was: wrote a file named "sub")', async () => {
    const d = tempDir();
    const r = await run(['blend', SQUARE, CIRCLE, '-o', 'sub/'], { cwd: d });
    expect(r.status).toBe(2);
    expect(r.stderr).toContain('error [file-unwritable]: sub/: cannot write: the name ends with "/"');
    expect(readdirSync(d)).toEqual([]);
  }, 30_000);

  test('an XML error names the file and the position, never the file\'s bytes (was: "char \'r\' is not expected" for a password file)', async () => {
    const cases: Array<[string, RegExp]> = [
      ['root:x:0:0:hunter2:/root:/bin/bash\n', /secret\.svg:1:1: not well-formed XML: a character that is not allowed here$/m],
      ['<svg xmlns="http://www.w3.org/2000/svg"><hunter2></svg>', /secret\.svg:1:\d+: not well-formed XML: a closing tag does not match the open tag \(opened at 1:\d+\)$/m],
      ['<svg hunter2="1" hunter2="2"/>', /secret\.svg:1:\d+: not well-formed XML: an attribute is repeated$/m],
      ['<svg><hunter2 a="1></svg>', /secret\.svg:1:\d+: not well-formed XML: an attribute value is not closed$/m],
      ['<svg><hunter2!/></svg>', /secret\.svg:1:\d+: not well-formed XML: a tag has an invalid name$/m],
      ['<svg></hunter2>', /secret\.svg:1:\d+: not well-formed XML: a closing tag does not match the open tag \(opened at 1:1\)$/m],
    ];
    await Promise.all(cases.map(async ([text, message], i) => {
      const f = join(tempDir(), 'secret.svg');
      writeFileSync(f, text);
      const r = await run(['blend', f, SQUARE]);
      expect(r.status, `case ${i}`).toBe(2);
      expect(r.stderr).toMatch(message);
      expect(r.stderr).not.toMatch(/hunter2|'r'|root:/);
    }));
  }, 60_000);

  // A read-only mount needs a mount namespace (unshare, Linux); skipped where it cannot be made.
  const canUnshare = spawnSync('unshare', ['-rm', 'true']).status === 0;
  test.skipIf(!canUnshare)('-o on a read-only file system says so, with the folder it could not create (was: "no such file")', () => {
    const ro = tempDir();
    const script = [
      `mount -t tmpfs -o ro tmpfs '${ro}'`,
      `'${process.execPath}' '${cliMain}' blend '${SQUARE}' '${CIRCLE}' -o '${ro}/sub/out.json'`,
      `'${process.execPath}' '${cliMain}' blend '${SQUARE}' '${CIRCLE}' -o '${ro}/out.json'`,
      'true',
    ].join('; ');
    const r = spawnSync('unshare', ['-rm', 'sh', '-c', script], { encoding: 'utf8', timeout: GUARD_MS });
    expect(r.stderr).toContain(`${ro}/sub/out.json: cannot write: cannot create the folder ${ro}/sub: read-only file system`);
    expect(r.stderr).toContain(`${ro}/out.json: cannot write: read-only file system`);
    expect(r.stderr).not.toContain('no such file');
  }, 30_000);
});

describe('the fuzz class "files that are not what they claim" (test/fuzz/hostile-files.ts)', () => {
  test('a few hundred seeded cases: devices, FIFOs, links, oversized files, SVGs referencing them; no violation', () => {
    const set = hostileFileSet(tempDir());
    fc.assert(fc.property(hostileFiles(set), (c) => {
      const o = hostileFileCase(c);
      if (o.kind === 'violation') throw new Error(o.what);
    }), { numRuns: 300, seed: 25 });
  }, 20_000);

  test('endless and long streams read as stdin: refused past the limit, whole below it', async () => {
    await fc.assert(fc.asyncProperty(endlessStreams, async (s) => {
      const o = await endlessStreamCase(s);
      if (o.kind === 'violation') throw new Error(o.what);
    }), { numRuns: 20, seed: 25 });
  }, 20_000);
});
