// CLI conventions (docs/design.md §10.4), on the built CLI: --help and --version, exit codes
// 0/1/2/3, errors that name the file and the place in it, no stack traces unless --debug.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { afterEach, beforeAll, describe, expect, test, vi } from 'vitest';
import { BLEND_FLAGS } from '../../src/cli/blend-flags.js';
import { InputError } from '../../src/cli/cli-error.js';
import { report } from '../../src/cli/run-cli.js';
import { cli, ensureBuilt, root, tinosWoff } from './run-cli.js';

beforeAll(ensureBuilt, 120_000);

const version = JSON.parse(readFileSync(join(root, 'package.json'), 'utf8')).version as string;

describe('--help and --version', () => {
  test('--version prints the package version', () => {
    for (const flag of ['--version', '-v']) {
      const r = cli([flag]);
      expect(r.status).toBe(0);
      expect(r.stdout).toBe(`shapeblend ${version}\n`);
    }
  });

  test('--help lists the commands; no arguments prints it with exit code 1', () => {
    const r = cli(['--help']);
    expect(r.status).toBe(0);
    for (const c of ['blend', 'batch', 'inspect', 'render', 'outline']) expect(r.stdout).toMatch(new RegExp(`shapeblend ${c} `));
    const none = cli([]);
    expect(none.status).toBe(1);
    expect(none.stdout).toBe(r.stdout);
  });

  test('blend --help documents every blend option with its default and meaning', () => {
    const r = cli(['blend', '--help']);
    expect(r.status).toBe(0);
    const lines = r.stdout.split('\n');
    /** The flag's line and its continuation lines, joined. */
    const block = (flag: string) => {
      const i = lines.findIndex((l) => l.startsWith(`  --${flag} `));
      if (i < 0) return undefined;
      let j = i + 1;
      while (j < lines.length && /^ {8,}\S/.test(lines[j])) j++;
      return lines.slice(i, j).map((l) => l.trim()).join(' ');
    };
    for (const f of BLEND_FLAGS) {
      const text = block(f.flag);
      expect(text, f.flag).toBeDefined();
      expect(text).toContain(`[default: ${f.default}]`);
      expect(text!.length).toBeGreaterThan(40);
    }
    expect(block('stretch')).toMatch(/^--stretch C .*\[default: 1\]$/);
    expect(block('kink')).toMatch(/^--kink C .*\[default: 4\]$/);
    expect(block('soft-knots')).toMatch(/^--soft-knots F .*\[default: 0\.1\]$/);
    expect(block('lean')).toMatch(/^--lean F .*\[default: 0\.001\]$/);
    expect(block('travel')).toMatch(/^--travel C .*\[default: 0\.5\]$/);
    expect(Math.max(...lines.map((l) => l.length))).toBeLessThanOrEqual(100);
  });

  test('every command has --help, and `help COMMAND` is the same text', () => {
    for (const c of ['blend', 'batch', 'inspect', 'render', 'outline']) {
      const a = cli([c, '--help']);
      expect(a.status).toBe(0);
      expect(a.stdout).toMatch(new RegExp(`^Usage: shapeblend ${c} `));
      expect(cli(['help', c]).stdout).toBe(a.stdout);
    }
    expect(cli(['help', 'nope']).status).toBe(1);
  });
});

describe('exit codes and error messages', () => {
  const usage: Array<[string[], RegExp]> = [
    [['frob'], /no command "frob"/],
    [['blend', 'square.svg'], /missing TO/],
    // Three inputs are a sequence; what a sequence cannot take is still a usage error.
    [['blend', 'a.svg', 'b.svg', 'c.svg', '--meta', 'm.json'], /--meta records one pair/],
    [['blend', ...Array.from({ length: 66 }, (_, i) => `s${i}.svg`)], /66 inputs make 65 steps, more than a sequence may hold \(64\)/],
    [['blend', 'square.svg', 'ring.svg', '--bogus'], /Unknown option '--bogus'/],
    [['blend', 'square.svg', 'ring.svg', '--stretch', 'lots'], /--stretch "lots": not a number/],
    [['blend', 'square.svg', 'ring.svg', '--stretch=-1'], /--stretch must be a number from 0 to 1000000, got -1/],
    [['blend', 'square.svg', 'ring.svg', '--max-run', '2.5'], /--max-run "2\.5": not an integer/],
    [['blend', 'square.svg', 'ring.svg', '--path', 'curvy'], /--path "curvy": expected "linear" or "intrinsic"/],
    [['blend', 'square.svg', 'ring.svg', '--anchor', '1,2'], /--anchor #1 "1,2": expected X1,Y1:X2,Y2/],
    [['blend', '--from-d', '-', '-'], /only one input can be read from stdin/],
    [['blend', `${tinosWoff}`, 'ring.svg'], /a font input names a glyph after a colon/],
  ];
  for (const [args, message] of usage) {
    test(`usage error, exit 1: ${args.join(' ')}`, () => {
      const r = cli(args);
      expect(r.stderr).toMatch(/^shapeblend: usage error: /);
      expect(r.stderr).toMatch(message);
      expect(r.status).toBe(1);
    });
  }

  const input: Array<[string[], string, RegExp]> = [
    [['blend', 'missing.svg', 'ring.svg'], 'file-unreadable', /missing\.svg: cannot read: no such file/],
    [['blend', 'square.svg', 'ring.svg', 'missing.svg', '--loop'], 'file-unreadable', /missing\.svg: cannot read: no such file/],
    [['blend', 'bad-xml.svg', 'ring.svg'], 'xml', /bad-xml\.svg:4:3: not well-formed XML: a closing tag does not match the open tag \(opened at 3:5\)/],
    [['blend', 'bad-path.svg', 'ring.svg'], 'svg-path-syntax', /bad-path\.svg:3:3: <path id="broken"> \(element 3\), attribute d, offset 17: Invalid SVG path data/],
    [['blend', 'bad-transform.svg', 'ring.svg'], 'svg-transform', /bad-transform\.svg:2:3: <g> \(element 2\), attribute transform="translate\(2 2\) scale\(1, 2, 3\)": scale takes 1 or 2 arguments, got 3 at offset 15/],
    [['blend', 'shapes.svg#nope', 'ring.svg'], 'svg-id-not-found', /shapes\.svg: no element with id="nope" \(ids in the file: all, rounded/],
    [['blend', 'strokes-only.svg', 'ring.svg'], 'paint-mismatch', /strokes-only\.svg is drawn with strokes \(no filled shape\) and ring\.svg with fills/],
    [['blend', 'ring.svg', 'batch/manifest.json'], 'xml', /manifest\.json:1:1: not well-formed XML/],
    [['blend', '--from-d', 'M0 0 L 5', 'ring.svg'], 'svg-path-syntax', /--from-d, offset 8: Invalid SVG path data/],
    [['blend', `${tinosWoff}:U+10FFFF`, 'ring.svg'], 'font-no-glyph', /tinos-latin-400-normal\.woff: the font has no glyph for U\+10FFFF/],
    [['blend', `${tinosWoff}: `, 'ring.svg'], 'font-empty-glyph', /glyph U\+0020 " " \(space\) has no outline/],
    [['blend', 'truncated.woff2:A', 'ring.svg'], 'font-parse', /truncated\.woff2: cannot read the font: the WOFF2 header says the file is \d+ bytes, it has 4096 \(truncated\?\)/],
    [['blend', 'ring.svg', 'ring.svg', '--anchor', '12,2:12,6'], 'blend', /ring\.svg → ring\.svg: options\.anchors\[0\]: joins contour 0 of "from", a closed outline \(depth 0\), to contour 1 of "to", a closed hole/],
    [['inspect', 'ring.svg'], 'format-not-json', /ring\.svg: \$: not valid JSON/],
  ];
  for (const [args, code, message] of input) {
    test(`bad input, exit 2 [${code}]: ${args.join(' ').replace(/\/\S*node_modules\S*\//, '…/')}`, () => {
      const r = cli(args);
      expect(r.stderr.startsWith(`shapeblend: error [${code}]: `), r.stderr).toBe(true);
      expect(r.stderr).toMatch(message);
      expect(r.stderr).not.toMatch(/\n\s+at /);
      expect(r.status).toBe(2);
    });
  }

  test('--debug adds the stack trace', () => {
    const r = cli(['blend', 'bad-path.svg', 'ring.svg', '--debug']);
    expect(r.status).toBe(2);
    expect(r.stderr).toMatch(/\n\s+at /);
    expect(r.stderr).toMatch(/Caused by: SvgPathError/);
  });
});

describe('report(error) (in-process)', () => {
  afterEach(() => vi.restoreAllMocks());

  test('an unexpected error is internal: exit 3, a one-line message, the stack only with debug', () => {
    const written: string[] = [];
    vi.spyOn(process.stderr, 'write').mockImplementation((s: string | Uint8Array) => { written.push(String(s)); return true; });
    expect(report(new TypeError('x is undefined'), false)).toBe(3);
    expect(written.join('')).toBe('shapeblend: internal error: x is undefined\nThis is a bug in shapeblend; run again with --debug for the stack trace and report it.\n');
    written.length = 0;
    expect(report(new TypeError('x is undefined'), true)).toBe(3);
    expect(written.join('')).toMatch(/^shapeblend: internal error: x is undefined\nTypeError: x is undefined\n\s+at /);
    written.length = 0;
    expect(report(new InputError('xml', 'a.svg:1:1: bad'), false)).toBe(2);
    expect(written.join('')).toBe('shapeblend: error [xml]: a.svg:1:1: bad\n');
  });
});
