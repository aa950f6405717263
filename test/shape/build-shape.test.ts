// Tests of buildShape on synthetic nestings: depth, parent, holes, touching and open contours.
import { describe, expect, test } from 'vitest';
import fc from 'fast-check';
import { buildShape } from '../../src/shape/build-shape.js';
import { isHole } from '../../src/shape/is-hole.js';
import { signedArea } from '../../src/shape/signed-area.js';
import type { CubicContour } from '../../src/shape/types.js';
import { circleContour, rectContour } from './contour-builders.js';

describe('buildShape', () => {
  // Four nested rings, alternating orientation as fonts do, plus a separate blob.
  const nested: CubicContour[] = [
    rectContour(0, 0, 100, 100, true),
    rectContour(10, 10, 90, 90, false),
    circleContour(50, 50, 30),
    rectContour(40, 40, 60, 60, false),
    circleContour(200, 50, 20),
  ];

  test('buildShape(nested rings) gives depths 0, 1, 2, 3 and innermost parents', () => {
    const s = buildShape(nested, 'evenodd');
    expect(s.fillRule).toBe('evenodd');
    expect(s.contours.map((c) => c.depth)).toEqual([0, 1, 2, 3, 0]);
    expect(s.contours.map((c) => c.parent)).toEqual([-1, 0, 1, 2, -1]);
    expect(s.contours.map(isHole)).toEqual([false, true, false, true, false]);
    s.contours.forEach((c, i) => expect(c.area).toBe(signedArea(nested[i])));
    expect(s.contours[0].points).toBe(nested[0].points);
  });

  test('buildShape defaults to the nonzero fill rule', () => {
    expect(buildShape([rectContour(0, 0, 1, 1)]).fillRule).toBe('nonzero');
  });

  test('buildShape is independent of contour order (depth follows the contour)', () => {
    fc.assert(fc.property(fc.shuffledSubarray([0, 1, 2, 3, 4], { minLength: 5, maxLength: 5 }), (perm) => {
      const s = buildShape(perm.map((i) => nested[i]));
      const depthOf = [0, 1, 2, 3, 0];
      perm.forEach((orig, k) => {
        expect(s.contours[k].depth).toBe(depthOf[orig]);
        const p = s.contours[k].parent;
        expect(p < 0 ? -1 : perm[p]).toBe([-1, 0, 1, 2, -1][orig]);
      });
    }));
  });

  test('buildShape: contours that share an edge do not contain each other', () => {
    const s = buildShape([rectContour(0, 0, 10, 10), rectContour(10, 0, 20, 10), rectContour(20, 0, 40, 10)]);
    expect(s.contours.map((c) => c.depth)).toEqual([0, 0, 0]);
  });

  test('buildShape: a hole touching its outline along part of an edge is still a hole', () => {
    // Inner rectangle shares its bottom edge partly with the outer's bottom edge.
    const s = buildShape([rectContour(0, 0, 100, 50), rectContour(20, 0, 60, 30, false)]);
    expect(s.contours.map((c) => c.depth)).toEqual([0, 1]);
    expect(s.contours[1].parent).toBe(0);
  });

  test('buildShape: a duplicated contour contains neither copy', () => {
    const c = circleContour(0, 0, 10);
    expect(buildShape([c, c]).contours.map((x) => x.depth)).toEqual([0, 0]);
  });

  test('buildShape: open contours get area 0, depth 0, parent −1, and contain nothing', () => {
    const open: CubicContour = { closed: false, points: rectContour(-50, -50, 150, 150).points };
    const s = buildShape([open, circleContour(50, 50, 10)]);
    expect(s.contours[0]).toMatchObject({ closed: false, area: 0, depth: 0, parent: -1 });
    expect(s.contours[1]).toMatchObject({ depth: 0, parent: -1 });
    const inside: CubicContour = { closed: false, points: [50, 50, 51, 50, 52, 50, 53, 50] };
    expect(buildShape([circleContour(50, 50, 10), inside]).contours[1]).toMatchObject({ depth: 0, parent: -1 });
  });

  test('buildShape of no contours is an empty shape', () => {
    expect(buildShape([])).toEqual({ contours: [], fillRule: 'nonzero' });
  });
});
