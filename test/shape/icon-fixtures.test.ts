// The committed icon fixtures (@mdi/svg, bootstrap-icons): provenance, reproducibility, the
// normalisation of scripts/extract-icons.mjs (closing subpaths, joining <path>s) checked against
// the verbatim source paths, and what buildShape makes of each icon.
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { describe, expect, test } from 'vitest';
import { parsePath } from '../../src/svg/parse-path.js';
import { shapeFromPathData } from '../../src/svg/shape-from-path-data.js';
import { containsPoint } from '../../src/shape/contains-point.js';
import { flattenContour } from '../../src/shape/flatten-contour.js';
import { isHole } from '../../src/shape/is-hole.js';
import type { CubicContour } from '../../src/shape/types.js';
import { FIXTURES, loadIcons } from './load-fixtures.js';
import { pointInsideHole } from './hole-probe.js';

/** [contours, holes] per icon, read off the icons' pictures. */
const EXPECTED: Record<string, [number, number]> = {
  'mdi/heart': [1, 0], 'mdi/star': [1, 0], 'mdi/home': [1, 0], 'mdi/account': [2, 0],
  'mdi/cog': [2, 1], 'mdi/bell': [2, 0], 'mdi/cloud': [1, 0], 'mdi/lock': [3, 2],
  'mdi/email': [2, 1], 'mdi/pac-man': [2, 0], 'mdi/key': [2, 1], 'mdi/magnify': [2, 1],
  'mdi/music-note': [1, 0], 'mdi/ghost': [3, 2], 'mdi/paw': [5, 0], 'mdi/crown': [2, 0],
  'bi/heart-fill': [1, 0], 'bi/star-fill': [1, 0], 'bi/house-fill': [2, 0], 'bi/gear-fill': [2, 1],
  'bi/bell-fill': [2, 0], 'bi/cloud-fill': [1, 0], 'bi/lock-fill': [2, 1], 'bi/person-fill': [2, 0],
  'bi/camera-fill': [4, 2], 'bi/key-fill': [2, 1], 'bi/suit-club-fill': [1, 0],
  'bi/suit-spade-fill': [1, 0], 'bi/moon-fill': [1, 0], 'bi/droplet-fill': [2, 1],
  'bi/lightning-fill': [1, 0], 'bi/envelope-fill': [4, 0],
};

/** What SVG fill does to an open subpath: close it with a straight segment. */
function closeForFill(c: CubicContour): CubicContour {
  if (c.closed) return c;
  const p = c.points, n = p.length;
  const [ax, ay, bx, by] = [p[n - 2], p[n - 1], p[0], p[1]];
  const tail = ax === bx && ay === by ? [] : [ax + (bx - ax) / 3, ay + (by - ay) / 3, ax + (2 * (bx - ax)) / 3, ay + (2 * (by - ay)) / 3, bx, by];
  return { closed: true, points: [...p, ...tail] };
}

const icons = loadIcons();

describe('icon fixtures', () => {
  test('re-running scripts/extract-icons.mjs reproduces the committed JSON byte for byte', () => {
    const out = mkdtempSync(join(tmpdir(), 'icons-'));
    const r = spawnSync(process.execPath, [resolve(FIXTURES, '../../scripts/extract-icons.mjs'), '--out', out], { encoding: 'utf8' });
    expect(r.status, r.stderr).toBe(0);
    expect(readFileSync(join(out, 'icons.json'), 'utf8')).toBe(readFileSync(resolve(FIXTURES, 'icons', 'icons.json'), 'utf8'));
  });

  test('icons.json lists about 30 distinct icons with source, licence, viewBox and fill rule', () => {
    expect(icons.length).toBeGreaterThanOrEqual(30);
    expect(new Set(icons.map((i) => i.name)).size).toBe(icons.length);
    expect(icons.map((i) => i.name).sort()).toEqual(Object.keys(EXPECTED).sort());
    for (const i of icons) {
      expect(i.source).toMatch(/^(@mdi\/svg|bootstrap-icons)@\d+\.\d+\.\d+$/);
      expect(i.license).toBe(i.source.startsWith('@mdi') ? 'Apache-2.0' : 'MIT');
      expect(i.viewBox).toHaveLength(4);
      expect(['nonzero', 'evenodd']).toContain(i.fillRule);
      expect(i.sourcePaths.length).toBeGreaterThan(0);
    }
    expect(icons.some((i) => i.fillRule === 'evenodd')).toBe(true);
  });

  for (const icon of icons) {
    test(`${icon.name}: parses into closed contours with finite coordinates within the viewBox`, () => {
      const s = shapeFromPathData(icon.d, icon.fillRule);
      expect(s.fillRule).toBe(icon.fillRule);
      const [vx, vy, vw, vh] = icon.viewBox;
      const slack = 0.01 * Math.max(vw, vh);
      for (const c of s.contours) {
        expect(c.closed).toBe(true);
        expect(c.points.every(Number.isFinite)).toBe(true);
        expect(Number.isFinite(c.area) && c.area !== 0).toBe(true);
        const v = flattenContour(c, 1e-3).vertices;
        for (let k = 0; k < v.length; k += 2) {
          expect(v[k]).toBeGreaterThanOrEqual(vx - slack);
          expect(v[k]).toBeLessThanOrEqual(vx + vw + slack);
          expect(v[k + 1]).toBeGreaterThanOrEqual(vy - slack);
          expect(v[k + 1]).toBeLessThanOrEqual(vy + vh + slack);
        }
      }
    });

    test(`${icon.name}: ${EXPECTED[icon.name]?.[0]} contours, ${EXPECTED[icon.name]?.[1]} holes, each drawn as a hole`, () => {
      const s = shapeFromPathData(icon.d, icon.fillRule);
      expect([s.contours.length, s.contours.filter(isHole).length]).toEqual(EXPECTED[icon.name]);
      s.contours.forEach((c, i) => {
        if (!isHole(c)) return;
        const [x, y] = pointInsideHole(s, i);
        expect(containsPoint(s.contours, x, y, s.fillRule), `hole ${i}`).toBe(false);
        expect(containsPoint(s.contours[c.parent], x, y), `hole ${i}`).toBe(true);
      });
    });

    test(`${icon.name}: the combined d fills exactly what its source <path>s fill`, () => {
      // Oracle: each verbatim source path, its open subpaths closed as SVG fill closes them,
      // filled on its own; the union of those fills must equal the fill of the combined d.
      const combined = parsePath(icon.d);
      const sources = icon.sourcePaths.map((d) => parsePath(d).map(closeForFill));
      const [vx, vy, vw, vh] = icon.viewBox;
      const tol = 1e-4 * Math.max(vw, vh);
      const flat = (cs: readonly CubicContour[]) => cs.map((c) => flattenContour(c, tol));
      const combinedFlat = flat(combined);
      const sourcesFlat = sources.map(flat);
      const N = 48;
      let mismatches = 0;
      for (let gy = 0; gy < N; gy++) {
        for (let gx = 0; gx < N; gx++) {
          const x = vx + ((gx + 0.5123) / N) * vw, y = vy + ((gy + 0.4871) / N) * vh;
          const a = containsPoint(combinedFlat, x, y, icon.fillRule);
          const b = sourcesFlat.some((p) => containsPoint(p, x, y, icon.fillRule));
          if (a !== b) mismatches++;
        }
      }
      expect(mismatches).toBe(0);
    });
  }
});
