// Issue 26, item 1, at the command line: a document that needs the intrinsic vertex path (Carbon's
// locked → unlocked blended as fills, --no-centre-lines: the quality guard sends the shackle to
// it; with centre lines, the default, the pair is a stroke document, docs/design.md §6.9) is written
// with a warning on stderr by `blend` and `batch`, naming the file, the contours, the option and
// the entry; `inspect` reports each contour's vertex path, and its frame analysis samples the
// frames the player draws with that path (the oracle: areas of pathAt(doc, t, { intrinsic })
// frames, computed here from the path data; the linear path's areas differ, so the check tells).
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { beforeAll, expect, test } from 'vitest';
import type { BlendDocumentV1 } from '../../src/format/types.js';
import { pathAt } from '../../src/player/index.js';
import { intrinsic } from '../../src/player/intrinsic.js';
import { CARBON } from '../helpers/intrinsic-docs.js';
import { cli, cliAsync, ensureBuilt, tempDir } from './run-cli.js';

beforeAll(ensureBuilt, 120_000);

const LOCKED = join(CARBON, 'locked.svg');
const UNLOCKED = join(CARBON, 'unlocked.svg');
const NOTICE = 'needs the intrinsic vertex path (contour 0 of 5, chosen by the quality guard): pathAt, drawAt and createPlayer need option intrinsic from shapeblend/player/intrinsic (the React and Vue components and <shape-blend> load it themselves)';

let dir = '';
let doc: BlendDocumentV1;
beforeAll(() => {
  dir = tempDir();
  const r = cli(['blend', LOCKED, UNLOCKED, '--no-centre-lines', '-o', 'lock.json'], { cwd: dir });
  expect(r.status, r.stderr).toBe(0);
  doc = JSON.parse(readFileSync(join(dir, 'lock.json'), 'utf8')) as BlendDocumentV1;
  writeFileSync(join(dir, 'stderr.txt'), r.stderr);
}, 120_000);

test('blend warns on stderr when the document it writes needs the intrinsic path, and only then', () => {
  expect(doc.options.path).toBe('linear');
  expect(doc.contours.map((c) => c.path)).toEqual(['intrinsic', 'linear', 'linear', 'linear', 'linear']);
  expect(readFileSync(join(dir, 'stderr.txt'), 'utf8')).toBe(`shapeblend: warning: lock.json: ${NOTICE}\n`);
  const toStdout = cli(['blend', LOCKED, UNLOCKED, '--no-centre-lines'], { cwd: dir });
  expect(toStdout.stderr).toBe(`shapeblend: warning: the document: ${NOTICE}\n`);
  expect(JSON.parse(toStdout.stdout)).toEqual(doc);
  const asked = cli(['blend', 'square.svg', 'circle.svg', '--path', 'intrinsic'], { cwd: join(import.meta.dirname, '../fixtures/cli') });
  expect(asked.stderr).toMatch(/^shapeblend: warning: the document: needs the intrinsic vertex path \(every contour, as asked\): /);
  const linear = cli(['blend', 'square.svg', 'circle.svg'], { cwd: join(import.meta.dirname, '../fixtures/cli') });
  expect(linear.status).toBe(0);
  expect(linear.stderr).toBe('');
}, 120_000);

test('batch warns for each output that needs it, naming the output', async () => {
  const b = tempDir();
  writeFileSync(join(b, 'manifest.json'), JSON.stringify([
    { from: LOCKED, to: UNLOCKED, out: 'lock.json', options: { centreLines: false } },
    { from: join(import.meta.dirname, '../fixtures/cli/square.svg'), to: join(import.meta.dirname, '../fixtures/cli/circle.svg'), out: 'plain.json' },
  ]));
  const r = await cliAsync(['batch', 'manifest.json', '--jobs', '1'], { cwd: b });
  expect(r.status, r.stderr).toBe(0);
  const warnings = r.stderr.split('\n').filter((l) => l.includes('warning'));
  expect(warnings).toEqual([`shapeblend: warning: lock.json: ${NOTICE}`]);
  expect(JSON.parse(readFileSync(join(b, 'lock.json'), 'utf8'))).toEqual(doc);
}, 120_000);

test('inspect names each contour\'s vertex path and what its frames were sampled on', () => {
  const r = cli(['inspect', 'lock.json'], { cwd: dir });
  expect(r.status, r.stderr).toBe(0);
  expect(r.stdout).toContain('vertex paths: 1 of 5 contours intrinsic (options.path is linear: the quality guard chose it); a player needs option intrinsic from shapeblend/player/intrinsic');
  const header = r.stdout.split('\n').find((l) => l.trim().startsWith('#'))!;
  const col = header.indexOf('path');
  expect(col).toBeGreaterThan(0);
  const rows = r.stdout.split('\n').filter((l) => /^ {2}\d /.test(l)).map((l) => l.slice(col).split(/\s+/)[0]);
  expect(rows).toEqual(['intrinsic', 'linear', 'linear', 'linear', 'linear']);
  expect(r.stdout).toMatch(/^quality: 19 frames, .*, each contour on its own vertex path \(1 intrinsic, 4 linear\)$/m);
  expect(r.stdout).not.toContain('linear vertex path');
});

/** |Σ signed area| of the contours in SVG path data of M, C and Z commands (cubics sampled at 64 points each). */
function pathArea(d: string): number {
  let area = 0;
  for (const sub of d.split('M').slice(1)) {
    const n = sub.replace(/[CZ]/g, ' ').trim().split(/\s+/).map(Number);
    let [x0, y0] = n;
    let qx = x0, qy = y0;
    for (let i = 2; i + 5 < n.length; i += 6) {
      const [a, b, c, e, x, y] = n.slice(i, i + 6);
      for (let k = 1; k <= 64; k++) {
        const s = k / 64, r = 1 - s;
        const px = r * r * r * x0 + 3 * r * r * s * a + 3 * r * s * s * c + s * s * s * x;
        const py = r * r * r * y0 + 3 * r * r * s * b + 3 * r * s * s * e + s * s * s * y;
        area += (qx * py - px * qy) / 2;
        qx = px;
        qy = py;
      }
      x0 = x;
      y0 = y;
    }
    area += (qx * n[1] - n[0] * qy) / 2;
  }
  return Math.abs(area);
}

test('inspect --json samples the frames the player draws: areas of pathAt(doc, t, { intrinsic }), not of the linear path', () => {
  const r = cli(['inspect', 'lock.json', '--json'], { cwd: dir });
  expect(r.status, r.stderr).toBe(0);
  const report = JSON.parse(r.stdout) as { contours: Array<{ path: string }>; quality: { perFrame: Array<{ t: number; areaRatio: number }> } };
  expect(report.contours.map((c) => c.path)).toEqual(['intrinsic', 'linear', 'linear', 'linear', 'linear']);
  const reference = Math.min(pathArea(pathAt(doc, 0, { intrinsic })), pathArea(pathAt(doc, 1, { intrinsic })));
  let linearGap = 0;
  for (const f of report.quality.perFrame) {
    const drawn = pathArea(pathAt(doc, f.t, { intrinsic })) / reference;
    expect(Math.abs(f.areaRatio - drawn), `t = ${f.t}`).toBeLessThan(1e-3);
    linearGap = Math.max(linearGap, Math.abs(pathArea(pathAt(doc, f.t, { path: 'linear' })) / reference - drawn));
  }
  // (Five times the agreement asked above; the still common ink, the same on either path, is
  // part of the reference area.)
  expect(linearGap).toBeGreaterThan(5e-3);
});
