// parsePath on real-world path data: icons from @mdi/svg (Material Design Icons, compact
// absolute/relative mixes with arcs) and bootstrap-icons (relative commands, compact flags).

import { readdirSync, readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import svgPathParser from 'svg-path-parser';
import { describe, expect, test } from 'vitest';
import { contoursToPathData, parsePath } from '../../src/svg/index.js';
import { expectSameContours } from './svg-test-utils.js';

const require = createRequire(import.meta.url);

/** Every `d` attribute of every `count`-th icon (deterministic spread over the alphabet). */
function iconPaths(pkgDir: string, count: number): { name: string; d: string; viewBox: number[] }[] {
  const files = readdirSync(pkgDir).filter((f) => f.endsWith('.svg')).sort();
  const step = Math.max(1, Math.floor(files.length / count));
  const out: { name: string; d: string; viewBox: number[] }[] = [];
  for (let i = 0; i < files.length && out.length < count; i += step) {
    const text = readFileSync(join(pkgDir, files[i]), 'utf8');
    const viewBox = (/viewBox="([^"]*)"/.exec(text)?.[1] ?? '0 0 24 24').split(/[\s,]+/).map(Number);
    for (const m of text.matchAll(/\sd="([^"]*)"/g)) out.push({ name: files[i], d: m[1], viewBox });
  }
  return out;
}

const mdiDir = join(dirname(require.resolve('@mdi/svg/package.json')), 'svg');
const bootstrapDir = join(dirname(require.resolve('bootstrap-icons/package.json')), 'icons');

describe.each([
  ['@mdi/svg', mdiDir],
  ['bootstrap-icons', bootstrapDir],
])('real icons from %s', (_pkg, dir) => {
  const icons = iconPaths(dir, 120);

  test('at least 100 path strings found', () => {
    expect(icons.length).toBeGreaterThanOrEqual(100);
  });

  test('all parse; finite, well-formed, closed contours close exactly, geometry near the viewBox', () => {
    let closed = 0;
    for (const { name, d, viewBox } of icons) {
      const contours = parsePath(d);
      expect(contours.length, name).toBeGreaterThan(0);
      const [vx, vy, vw, vh] = viewBox;
      const margin = 0.5 * Math.max(vw, vh);
      for (const c of contours) {
        const p = c.points;
        expect((p.length - 2) % 6, name).toBe(0);
        expect(p.length, name).toBeGreaterThanOrEqual(8);
        expect(p.every(Number.isFinite), name).toBe(true);
        // On-curve points (start and segment ends) lie in or near the viewBox.
        for (let k = 0; k < p.length; k += 6) {
          const x = p[k], y = p[k + 1];
          expect(x >= vx - margin && x <= vx + vw + margin && y >= vy - margin && y <= vy + vh + margin, name).toBe(true);
        }
        if (c.closed) {
          closed++;
          expect(p[p.length - 2] === p[0] && p[p.length - 1] === p[1], name).toBe(true);
        }
      }
    }
    // Filled outlines; @mdi/svg often leaves subpaths open (the fill closes them), so only a
    // sanity bound on how many carry Z.
    expect(closed).toBeGreaterThan(50);
  });

  test('every command end point agrees with svg-path-parser\'s own makeAbsolute (independent absolutisation)', () => {
    for (const { name, d } of icons) {
      const ours = parsePath(d).flatMap((c) => c.points.filter((_, i) => i % 6 < 2)); // on-curve points
      const onCurve: [number, number][] = [];
      for (let k = 0; k < ours.length; k += 2) onCurve.push([ours[k], ours[k + 1]]);
      for (const cmd of svgPathParser.makeAbsolute(svgPathParser.parseSVG(d))) {
        if (cmd.code === 'M' || cmd.code === 'Z') continue;
        const near = onCurve.some(([x, y]) => Math.abs(x - cmd.x) < 1e-9 && Math.abs(y - cmd.y) < 1e-9);
        const zeroLength = cmd.x === cmd.x0 && cmd.y === cmd.y0;
        expect(near || zeroLength, `${name}: ${cmd.code} to (${cmd.x}, ${cmd.y})`).toBe(true);
      }
    }
  });

  test('parse → serialise → parse round trip is exact', () => {
    for (const { d } of icons) {
      const once = parsePath(d);
      expectSameContours(parsePath(contoursToPathData(once)), once);
    }
  });
});
