// `shapeblend export` on the built CLI: stdout and --out write the library's text, --out FILE.css
// the stylesheet alone, the output rules hold (never over the input, folders made, no temporary
// files left), bad flags are usage errors and bad documents the decoder's errors; the README's
// snippet (examples/snippets/export.sh) runs as written.
import { chmodSync, existsSync, mkdirSync, readdirSync, readFileSync, rmSync, statSync, writeFileSync, copyFileSync } from 'node:fs';
import { spawnSync } from 'node:child_process';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { toAnimatedVectorDrawable, toCssKeyframes, toLottie, toSkia, toSmil, toVectorDrawable } from '../../src/export/index.js';
import { decodeSequence } from '../../src/format/decode-sequence.js';
import type { BlendDocumentV1 } from '../../src/format/types.js';
import { cli, cliMain, ensureBuilt, root, tempDir } from './run-cli.js';

beforeAll(ensureBuilt, 120_000);

const golden = join(root, 'test/fixtures/format/v1');
const docFile = join(golden, 'stroke-x-to-check.json');
const doc = JSON.parse(readFileSync(docFile, 'utf8')) as BlendDocumentV1;
const temps: string[] = [];
const temp = () => {
  const d = tempDir();
  temps.push(d);
  return d;
};
afterAll(() => {
  for (const d of temps) rmSync(d, { recursive: true, force: true });
});

describe('shapeblend export: what it writes', () => {
  test('stdout is the library\'s text for each engine (CSS: the standalone SVG), and --out writes the same', () => {
    const want = { css: toCssKeyframes(doc).svg, smil: toSmil(doc).svg, lottie: toLottie(doc).json };
    const dir = temp();
    for (const [to, text] of Object.entries(want)) {
      const r = cli(['export', docFile, '--to', to]);
      expect(r.status, r.stderr).toBe(0);
      expect(r.stderr).toBe('');
      expect(r.stdout).toBe(text);
      const out = join(dir, `a-${to}.out`);
      const w = cli(['export', docFile, '--to', to, '--out', out]);
      expect(w.status, w.stderr).toBe(0);
      expect(w.stdout).toBe('');
      expect(readFileSync(out, 'utf8')).toBe(text);
    }
    expect(JSON.parse(want.lottie).layers[0].ty).toBe(4);
    expect(readdirSync(dir).filter((f) => f.endsWith('.tmp'))).toEqual([]);
  });

  test('--out FILE.css writes the stylesheet alone; -o, --output and "-" work too; DOC.json "-" reads stdin', () => {
    const dir = temp();
    const css = join(dir, 'sub', 'dir', 'morph.css'); // missing folders are made
    expect(cli(['export', docFile, '--to', 'css', '--out', css]).status).toBe(0);
    expect(readFileSync(css, 'utf8')).toBe(toCssKeyframes(doc).css);
    expect(readFileSync(css, 'utf8')).toMatch(/^\/\* shapeblend: \d+ keyframes/);
    const o = join(dir, 'o.svg');
    expect(cli(['export', docFile, '--to', 'smil', '-o', o]).status).toBe(0);
    expect(readFileSync(o, 'utf8')).toBe(toSmil(doc).svg);
    expect(cli(['export', docFile, '--to', 'smil', '--output', '-']).stdout).toBe(toSmil(doc).svg);
    const piped = cli(['export', '-', '--to', 'lottie', '--frames', '5', '--fps', '30'], { input: readFileSync(docFile, 'utf8') });
    expect(piped.status, piped.stderr).toBe(0);
    expect(piped.stdout).toBe(toLottie(doc, { frames: 5, frameRate: 30 }).json);
  });

  test('the flags reach the library: frames, duration, easing, iterations, direction, colour, name, width', () => {
    const r = cli(['export', docFile, '--to', 'css', '--frames', '4', '--duration', '2500', '--easing', 'easeIn', '--iterations', '3',
      '--direction', 'normal', '--color', '#123456', '--name', 'x-morph', '--width', '36']);
    expect(r.status, r.stderr).toBe(0);
    const want = toCssKeyframes(doc, { frames: 4, duration: 2500, easing: 'easeIn', iterations: 3, alternate: false, color: '#123456', name: 'x-morph', width: 36 }).svg;
    expect(r.stdout).toBe(want);
    expect(r.stdout).toContain('x-morph-0 2500ms linear 0s 3 normal both');
    expect(r.stdout).toContain('width="36"');
  });

  test('--frames that leave the animation beyond --tolerance: a warning (not with --quiet), the output still written', () => {
    const r = cli(['export', join(golden, 'glyph-B-to-D.json'), '--to', 'smil', '--frames', '3']);
    expect(r.status).toBe(0);
    expect(r.stderr).toMatch(/^shapeblend: warning: --frames 3: between keyframes the smil animation strays up to [\d.]+ px from the true frames \(more than --tolerance 0\.25\)/);
    expect(r.stdout).toContain('<animate attributeName="d"');
    expect(cli(['export', join(golden, 'glyph-B-to-D.json'), '--to', 'smil', '--frames', '3', '--quiet']).stderr).toBe('');
    expect(cli(['export', join(golden, 'glyph-B-to-D.json'), '--to', 'smil']).stderr).toBe('');
  });
});

describe('shapeblend export: errors', () => {
  const usage: Array<[string[], RegExp]> = [
    [['export', docFile], /missing --to css\|smil\|lottie/],
    [['export', docFile, '--to', 'gif'], /--to "gif": expected css, smil, lottie/],
    [['export', '--to', 'css'], /missing DOC\.json/],
    [['export', docFile, docFile, '--to', 'css'], /unexpected argument/],
    [['export', docFile, '--to', 'css', '--frames', '1'], /--frames "1": expected an integer from 2 to 100000/],
    [['export', docFile, '--to', 'css', '--duration', '0'], /--duration "0": expected a positive number/],
    [['export', docFile, '--to', 'css', '--easing', 'bounce'], /--easing "bounce": expected linear, easeIn, easeOut, easeInOut/],
    [['export', docFile, '--to', 'css', '--direction', 'up'], /--direction "up": expected alternate or normal/],
    [['export', docFile, '--to', 'css', '--fps', '30'], /--fps is for --to lottie/],
    [['export', docFile, '--to', 'lottie', '--color', 'red'], /--color "red": expected a colour as #rgb or #rrggbb \(Lottie\)/],
    [['export', docFile, '--to', 'css', '--name', '9lives'], /--name: expected a CSS identifier/],
    [['export', docFile, '--to', 'css', '--out', 'a.svg', '--output', 'b.svg'], /give the output once/],
    [['export', docFile, '--to', 'css', '--bogus'], /Unknown option '--bogus'/],
  ];
  for (const [args, message] of usage) {
    test(`usage error, exit 1: ${args.slice(1).map((a) => (a === docFile ? 'DOC.json' : a)).join(' ')}`, () => {
      const r = cli(args);
      expect(r.stderr).toMatch(/^shapeblend: usage error: /);
      expect(r.stderr).toMatch(message);
      expect(r.stdout).toBe('');
      expect(r.status).toBe(1);
    });
  }

  test('bad documents: the decoder\'s errors with the file and the place, exit 2, nothing written', () => {
    const dir = temp();
    const out = join(dir, 'never.svg');
    const notDoc = cli(['export', join(golden, 'cases.json'), '--to', 'css', '--out', out]);
    expect(notDoc.status).toBe(2);
    expect(notDoc.stderr).toMatch(/^shapeblend: error \[format-not-a-document\]: .*cases\.json: \$\.format: /);
    const svg = cli(['export', join(root, 'test/fixtures/cli/square.svg'), '--to', 'smil', '--out', out]);
    expect(svg.status).toBe(2);
    expect(svg.stderr).toMatch(/^shapeblend: error \[format-not-json\]: .*square\.svg: \$: not valid JSON/);
    const missing = cli(['export', join(dir, 'nope.json'), '--to', 'lottie', '--out', out]);
    expect(missing.status).toBe(2);
    expect(missing.stderr).toMatch(/error \[file-unreadable\]: .*nope\.json: cannot read: no such file/);
    const broken = structuredClone(doc);
    broken.contours[1].from.knots[2] = -5;
    writeFileSync(join(dir, 'broken.json'), JSON.stringify(broken));
    const bad = cli(['export', join(dir, 'broken.json'), '--to', 'css', '--out', out]);
    expect(bad.status).toBe(2);
    expect(bad.stderr).toMatch(/^shapeblend: error \[format-[a-z-]+\]: .*broken\.json: \$\.contours\[1\]\.from\.knots/);
    writeFileSync(join(dir, 'empty.json'), JSON.stringify({ ...doc, contours: [] }));
    const empty = cli(['export', join(dir, 'empty.json'), '--to', 'css', '--out', out]);
    expect(empty.status).toBe(2);
    expect(empty.stderr).toBe(`shapeblend: error [export-empty-document]: ${join(dir, 'empty.json')}: $.contours: the document has no contours: nothing to animate\n`);
    expect(existsSync(out)).toBe(false);
  });

  test('an output is never the input, whatever its name (a symbolic link too): exit 1 before any work', () => {
    const dir = temp();
    const input = join(dir, 'doc.json');
    copyFileSync(docFile, input);
    const before = readFileSync(input, 'utf8');
    const same = cli(['export', input, '--to', 'css', '--out', join(dir, '.', 'doc.json')]);
    expect(same.status).toBe(1);
    expect(same.stderr).toMatch(/^shapeblend: usage error: --out .*doc\.json is the same file as the input .*doc\.json \(DOC\.json\)/);
    spawnSync('ln', ['-s', input, join(dir, 'link.json')]);
    const link = cli(['export', input, '--to', 'lottie', '--out', join(dir, 'link.json')]);
    expect(link.status).toBe(1);
    expect(link.stderr).toMatch(/--out .*link\.json is the same file as the input .*doc\.json \(DOC\.json\) \(both are .*doc\.json\)/);
    expect(readFileSync(input, 'utf8')).toBe(before);
    const folder = cli(['export', input, '--to', 'css', '--out', dir]);
    expect(folder.status).toBe(2);
    expect(folder.stderr).toMatch(/error \[file-unwritable\]: .*: cannot write: is a directory/);
  });
});

describe('shapeblend export: help', () => {
  test('export --help documents every flag with its default; help export is the same; the main help lists export', () => {
    const r = cli(['export', '--help']);
    expect(r.status).toBe(0);
    expect(r.stdout).toMatch(/^Usage: shapeblend export DOC\.json --to css\|smil\|lottie\|vectordrawable\|avd\|skia/);
    for (const flag of ['--to', '--out', '--frames', '--tolerance', '--duration', '--step-durations', '--easing', '--iterations', '--direction', '--color', '--name', '--width', '--fps']) expect(r.stdout, flag).toContain(`  ${flag} `.replace('  --out ', '  -o, --out '));
    for (const d of ['[default: 0.25]', '[default: 1000]', '[default: linear]', '[default: infinite]', '[default: alternate]', '[default: 60]']) expect(r.stdout).toContain(d);
    expect(Math.max(...r.stdout.split('\n').map((l) => l.length))).toBeLessThanOrEqual(100);
    expect(cli(['help', 'export']).stdout).toBe(r.stdout);
    expect(cli(['--help']).stdout).toMatch(/\n {2}shapeblend export DOC\.json --to ENGINE {2,}\S/);
  });
});

/** Runs examples/snippets/NAME with `sh -e` in `dir`, the built CLI on PATH as `shapeblend`. */
function runSnippet(name: string, dir: string): { status: number | null; stderr: string } {
  const bin = join(dir, 'bin');
  mkdirSync(bin);
  writeFileSync(join(bin, 'shapeblend'), `#!/bin/sh\nexec "${process.execPath}" "${cliMain}" "$@"\n`);
  chmodSync(join(bin, 'shapeblend'), 0o755);
  return spawnSync('sh', ['-e', join(root, 'examples/snippets', name)], { cwd: dir, encoding: 'utf8', env: { ...process.env, PATH: `${bin}:${process.env.PATH}` } });
}

describe('the README snippet examples/snippets/export.sh', () => {
  test('runs as written (shapeblend on PATH) and writes what the library makes', () => {
    const dir = temp();
    copyFileSync(join(golden, 'square-to-circle.json'), join(dir, 'square-to-circle.json'));
    const r = runSnippet('export.sh', dir);
    expect(r.status, r.stderr).toBe(0);
    const square = JSON.parse(readFileSync(join(dir, 'square-to-circle.json'), 'utf8')) as BlendDocumentV1;
    expect(readFileSync(join(dir, 'morph.svg'), 'utf8')).toBe(toCssKeyframes(square).svg);
    expect(readFileSync(join(dir, 'morph.css'), 'utf8')).toBe(toCssKeyframes(square).css);
    expect(readFileSync(join(dir, 'morph-smil.svg'), 'utf8')).toBe(toSmil(square).svg);
    expect(readFileSync(join(dir, 'morph.json'), 'utf8')).toBe(toLottie(square, { easing: 'easeInOut' }).json);
    expect(statSync(join(dir, 'morph.json')).size).toBeGreaterThan(1000);
    expect(readFileSync(join(dir, 'morph_avd.xml'), 'utf8')).toBe(toAnimatedVectorDrawable(square).xml);
    expect(readFileSync(join(dir, 'morph_still.xml'), 'utf8')).toBe(toVectorDrawable(square).xml);
    expect(readFileSync(join(dir, 'morph.ts'), 'utf8')).toBe(toSkia(square).module);
  });
});

describe('the README snippet examples/snippets/sequence.sh', () => {
  test('runs as written: three icons blended as a loop, then exported; the exports are the library\'s of that sequence', () => {
    const dir = temp();
    for (const n of ['weather-sunny', 'weather-night', 'weather-cloudy']) copyFileSync(join(root, 'node_modules/@mdi/svg/svg', `${n}.svg`), join(dir, `${n}.svg`));
    const r = runSnippet('sequence.sh', dir);
    expect(r.status, r.stderr).toBe(0);
    const seq = decodeSequence(readFileSync(join(dir, 'weather.json'), 'utf8'));
    expect(seq.loop).toBe(true);
    expect(seq.steps).toHaveLength(3);
    // Each step is the blend of its two files, as `shapeblend blend A B` writes it.
    const pair = cli(['blend', join(dir, 'weather-night.svg'), join(dir, 'weather-cloudy.svg')]);
    expect(pair.status, pair.stderr).toBe(0);
    expect(JSON.stringify(seq.steps[1])).toBe(JSON.stringify(JSON.parse(pair.stdout)));
    const steps = [{ duration: 600 }, { duration: 600 }, { duration: 900 }];
    expect(readFileSync(join(dir, 'weather.svg'), 'utf8')).toBe(toCssKeyframes(seq, { steps }).svg);
    expect(readFileSync(join(dir, 'weather.svg'), 'utf8')).toMatch(/animation: shapeblend 2100ms/);
    expect(readFileSync(join(dir, 'weather_avd.xml'), 'utf8')).toBe(toAnimatedVectorDrawable(seq).xml);
  });

  test('a sequence refuses --meta and --pair-timeout, and the step durations must match its steps', () => {
    const dir = temp();
    const f = (n: string) => join(root, 'node_modules/@mdi/svg/svg', `${n}.svg`);
    expect(cli(['blend', f('wifi'), f('bell'), f('wifi-off'), '--meta', join(dir, 'm.json')]).stderr).toMatch(/--meta records one pair/);
    expect(cli(['blend', f('wifi'), f('bell'), '--loop', '--pair-timeout', '5']).stderr).toMatch(/--pair-timeout bounds one pair/);
    const out = join(dir, 's.json');
    expect(cli(['blend', f('wifi'), f('bell'), '--loop', '-o', out]).status).toBe(0);
    const bad = cli(['export', out, '--to', 'css', '--step-durations', '100']);
    expect(bad.status).toBe(1);
    expect(bad.stderr).toMatch(/--step-durations: expected 2 entries, one per step/);
  });
});
