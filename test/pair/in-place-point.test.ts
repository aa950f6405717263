// The in-place collapse point (src/pair/in-place-point.ts) against the plain grid search it
// replaces: every inside point scored exactly, the least first in scan order. The bounded search
// scores few of them; the point must be the same, on real icons' contours and random polygons.
import fc from 'fast-check';
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { bestGridPoint, ClearanceField } from '../../src/pair/grid-search.js';
import { inPlacePoint } from '../../src/pair/in-place-point.js';
import { prepareContour, type PreparedContour } from '../../src/prepare/prepare-contour.js';
import { buildShape } from '../../src/shape/build-shape.js';
import { flattenContour } from '../../src/shape/flatten-contour.js';
import { WindingRows } from '../../src/shape/winding-number.js';
import { parsePath } from '../../src/svg/parse-path.js';

/** The search as it was written before its bound: every grid point inside `own` scored. */
function reference(own: PreparedContour, avoid: readonly PreparedContour[]): [number, number] | null {
  const b = own.bounds;
  const size = Math.max(b.maxX - b.minX, b.maxY - b.minY);
  if (!(size > 0)) return null;
  const tol = size * 1e-3;
  const self = flattenContour(own.cubics, tol);
  const field = new ClearanceField([self]);
  const inSelf = new WindingRows(self);
  const inOthers = avoid.map((c) => new WindingRows(flattenContour(c.cubics, tol)));
  const cx = (b.minX + b.maxX) / 2, cy = (b.minY + b.maxY) / 2;
  return bestGridPoint(b, (x, y) => {
    if (inSelf.at(x, y) === 0) return null;
    const covered = inOthers.some((o) => o.at(x, y) !== 0);
    return -(field.at(x, y) - (covered ? 2 * size : 0)) + 0.01 * Math.hypot(x - cx, y - cy);
  });
}

const prepared = (d: string): PreparedContour[] => buildShape(parsePath(d, { closeSubpaths: true }), 'nonzero').contours.map((c, i) => prepareContour(c, i, 0));
const icon = (f: string) => {
  const svg = readFileSync(resolve('node_modules', f), 'utf8');
  return [...svg.matchAll(/ d="([^"]+)"/g)].map((m) => m[1]).join(' ');
};

describe('inPlacePoint', () => {
  const files = [
    '@mdi/svg/svg/rabbit.svg', '@mdi/svg/svg/turtle.svg', '@mdi/svg/svg/cat.svg', '@mdi/svg/svg/bell-off.svg',
    'bootstrap-icons/icons/wifi-off.svg', '@material-symbols/svg-400/outlined/menu.svg', '@material-symbols/svg-400/outlined/close.svg',
    '@fortawesome/fontawesome-free/svgs/solid/horse.svg', 'heroicons/24/solid/key.svg',
  ];
  it('is the plain search\'s point for every contour of real icons, against nothing, its own shape and the next icon (a toggle\'s other end)', () => {
    const shapes = files.map((f) => prepared(icon(f)));
    let compared = 0;
    shapes.forEach((s, k) => {
      const next = shapes[(k + 1) % shapes.length].filter((c) => c.depth === 0);
      for (const c of s) {
        for (const avoid of [[], s.filter((o) => o !== c && o.depth === 0), next]) {
          expect(inPlacePoint(c, avoid)).toEqual(reference(c, avoid));
          compared++;
        }
      }
    });
    expect(compared).toBeGreaterThan(60);
  });

  it('random polygons, degenerate ones included, avoiding random others (seeded property)', () => {
    const coord = fc.oneof(fc.integer({ min: 0, max: 8 }).map((k) => k * 50), fc.double({ min: 0, max: 400, noNaN: true }));
    const ring = fc.array(fc.tuple(coord, coord), { minLength: 3, maxLength: 8 }).map((ps) => `M${ps.map(([x, y]) => `${x} ${y}`).join('L')}Z`);
    fc.assert(fc.property(ring, fc.array(ring, { maxLength: 3 }), (own, others) => {
      const [c] = prepared(own);
      const avoid = others.flatMap(prepared);
      expect(inPlacePoint(c, avoid)).toEqual(reference(c, avoid));
    }), { seed: 20261224, numRuns: 150 });
  });

  it('asked again, gives the same point, and a caller that changes the point it got does not change the next', () => {
    const [c] = prepared(icon('@mdi/svg/svg/rabbit.svg'));
    const p = inPlacePoint(c)!;
    const q = [p[0], p[1]];
    p[0] = NaN;
    expect(inPlacePoint(c)).toEqual(q);
  });
});
