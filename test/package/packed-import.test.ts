// The built package, packed as npm would publish it and installed into a fresh project, must
// import under plain Node ESM (catches CommonJS named-import traps that tsc and vitest miss).
import { execFileSync } from 'node:child_process';
import { mkdtempSync, writeFileSync, readdirSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { beforeAll, describe, expect, test } from 'vitest';

const root = resolve(import.meta.dirname, '../..');
let project = '';

beforeAll(() => {
  if (!existsSync(join(root, 'dist/index.js'))) {
    execFileSync('npm', ['run', 'build'], { cwd: root, stdio: 'pipe' });
  }
  const work = mkdtempSync(join(tmpdir(), 'shapeblend-pack-'));
  execFileSync('npm', ['pack', '--pack-destination', work], { cwd: root, stdio: 'pipe' });
  const tgz = readdirSync(work).find((f) => f.endsWith('.tgz'));
  if (!tgz) throw new Error('npm pack produced no tarball');
  project = join(work, 'consumer');
  execFileSync('mkdir', ['-p', project]);
  writeFileSync(join(project, 'package.json'), JSON.stringify({ name: 'consumer', private: true, type: 'module' }));
  execFileSync('npm', ['install', '--no-audit', '--no-fund', '--prefer-offline', join(work, tgz)], { cwd: project, stdio: 'pipe' });
}, 180_000);

function runNode(code: string): string {
  return execFileSync(process.execPath, ['--input-type=module', '-e', code], { cwd: project, encoding: 'utf8' });
}

describe('packed package under plain Node ESM', () => {
  test('the root entry is the product: blend, analysis, the document and its errors, nothing more', () => {
    const out = runNode(`
      import * as sb from 'shapeblend';
      const doc = sb.blend('M0 0H10V10H0Z', 'M0 0H20V5H0Z');
      console.log(JSON.stringify({ names: Object.keys(sb).sort(), clean: sb.analyzeBlend(doc).clean, again: sb.decodeDocument(JSON.stringify(doc)).contours.length }));
    `);
    const r = JSON.parse(out);
    expect(r.names).toEqual(['BlendInputError', 'DEFAULT_DOCUMENT_LIMITS', 'FORMAT_NAME', 'FORMAT_VERSION', 'FormatError', 'SvgPathError', 'analyzeBlend', 'analyzeFrame', 'blend', 'decodeDocument']);
    expect(r.clean).toBe(true);
    expect(r.again).toBe(1);
  });

  test('shapeblend/kernel imports and parses, converts, searches and plans', () => {
    const out = runNode(`
      import * as k from 'shapeblend/kernel';
      const contours = k.parsePath('M0 0 H10 V10 H0 Z M2 2 A3 3 0 0 1 8 2 Q 5 5 2 2 Z');
      const { spline } = k.splineFromCubics(contours[0]);
      const { plan, doc } = k.blendWithPlan('M0 0H10V10H0Z', 'M0 0H20V5H0Z');
      console.log(JSON.stringify({ n: contours.length, knots: spline.knots.length, kink: k.kinkWork(0, 1, k.DEFAULT_WORK_PARAMS), pairs: plan.pairs.length, same: JSON.stringify(k.encodeBlend(plan).contours) === JSON.stringify(doc.contours) }));
    `);
    const r = JSON.parse(out);
    expect(r.n).toBe(2);
    expect(r.knots).toBeGreaterThan(8);
    expect(r.kink).toBe(4);
    expect(r.pairs).toBe(1);
    expect(r.same).toBe(true);
  });

  test('shapeblend/player, shapeblend/player/decode and shapeblend/player/fast import under plain Node and draw a decoded stroke document', () => {
    const out = runNode(`
      import { blend } from 'shapeblend';
      import * as player from 'shapeblend/player';
      import { decodeDrawable, FormatError } from 'shapeblend/player/decode';
      import { pathAtFast } from 'shapeblend/player/fast';
      const doc = decodeDrawable(JSON.stringify(blend('M0 0L10 0', 'M0 0L5 5L10 0', { paint: 'stroke', stroke: { width: [1, 3] } })));
      const widths = [];
      player.createPlayer(doc, (d, t, w) => widths.push(w), { autoplay: false, reducedMotion: false, easing: 'linear', scheduler: { request: () => 0, cancel() {}, now: () => 0 } }).seek(0.5);
      let code = '';
      try { decodeDrawable('{'); } catch (e) { code = e instanceof FormatError && e instanceof player.FormatError ? e.code : 'other'; }
      const same = [0, 0.25, 0.5, 1].every((t) => pathAtFast(doc, t) === player.pathAt(doc, t));
      console.log(JSON.stringify({ names: Object.keys(player).sort(), d: player.pathAt(doc, 1), widths, code, same }));
    `);
    const r = JSON.parse(out);
    expect(r.same).toBe(true);
    expect(r.names).toEqual(['FormatError', 'createPlayer', 'drawAt', 'easings', 'pathAt']);
    expect(r.d.startsWith('M0 0C')).toBe(true);
    expect(r.widths).toEqual([1, 2]);
    expect(r.code).toBe('not-json');
  });

  test('the tarball ships type declarations that a strict TypeScript consumer compiles against', () => {
    expect(existsSync(join(project, 'node_modules/shapeblend/dist/index.d.ts'))).toBe(true);
    writeFileSync(join(project, 'main.ts'), [
      "import { blend, type BlendDocument, type BlendOptions } from 'shapeblend';",
      "const options: BlendOptions = { stretch: 2, path: 'linear' };",
      "const doc: BlendDocument = blend('M0 0H10V10H0Z', 'M0 0H20V5H0Z', options);",
      'const n: number = doc.contours[0].from.knots.length;',
      'console.log(n);',
    ].join('\n'));
    writeFileSync(join(project, 'tsconfig.json'), JSON.stringify({
      compilerOptions: { strict: true, module: 'nodenext', moduleResolution: 'nodenext', target: 'es2022', noEmit: true, skipLibCheck: false, types: [] },
      files: ['main.ts'],
    }));
    // The repository's own compiler; the consumer has no @types packages of our dependencies.
    const tsc = join(root, 'node_modules/typescript/bin/tsc');
    const out = (() => {
      try {
        return execFileSync(process.execPath, [tsc, '-p', project], { cwd: project, encoding: 'utf8' });
      } catch (e) {
        return String((e as { stdout?: string }).stdout ?? e);
      }
    })();
    expect(out).toBe('');
  });
});
