// The frame blend() works in: both shapes scaled by one power of two so that their larger extent
// lies in [512, 1024), moved near the origin when they sit far from it, and mapped back when the
// document is written. The core's tolerances then mean the same whatever the input's units.

import type { CubicContour } from '../shape/types.js';
import { BlendInputError } from '../shape/blend-input-error.js';

/** A similarity map: canonical = (user − offset) · scale; user = canonical / scale + offset. */
export interface CanonicalFrame {
  readonly scale: number;
  readonly offset: readonly [number, number];
}

/** The identity frame. */
export const IDENTITY_FRAME: CanonicalFrame = { scale: 1, offset: [0, 0] };

/**
 * Largest magnitude of a coordinate blend() accepts: a tenth of the largest a document holds
 * (the player refuses values beyond ±1e15, where a double no longer holds every integer's
 * neighbours), since the B-spline control points of a contour can reach beyond its Bézier ones.
 */
export const MAX_COORDINATE = 1e14;

/** Largest magnitude of a coordinate a document holds (the player's bound). */
export const MAX_DOCUMENT_COORDINATE = 1e15;

/**
 * Smallest extent (the larger side of both shapes' control-point box) blend() accepts: the
 * document keeps at most 15 decimals, six significant digits of a shape this small.
 */
export const MIN_EXTENT = 1e-9;

/**
 * A shape whose centre is farther from the origin than this many times its extent is moved to
 * the origin in the canonical frame (its coordinates' own precision is then already coarser
 * than a millionth of its size, so the move costs nothing that was there).
 */
const FAR = 2 ** 20;

/**
 * The canonical frame of two shapes' contours, after checking every coordinate is a finite
 * number within ±MAX_COORDINATE and the shapes are not smaller than MIN_EXTENT (a shape of a
 * single point, extent 0, keeps the identity scale).
 * @throws BlendInputError ('not-finite', 'out-of-range', 'too-small') naming the input, the
 *   contour and the point
 */
export function canonicalFrame(a: readonly CubicContour[], b: readonly CubicContour[]): CanonicalFrame {
  let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity, far = 0;
  for (const [which, contours] of [['from', a], ['to', b]] as const) {
    contours.forEach((c, k) => {
      const p = c.points;
      for (let i = 0; i < p.length; i++) {
        const v = p[i];
        const where = `${which}.contours[${k}].points[${i}]`;
        if (typeof v !== 'number' || !Number.isFinite(v)) throw new BlendInputError('not-finite', where, `expected a finite number, got ${String(v)}`);
        if (Math.abs(v) > MAX_COORDINATE) {
          throw new BlendInputError('out-of-range', where, `coordinate ${v} is beyond ±${MAX_COORDINATE.toExponential()}, the largest a blend document holds: scale the input down`);
        }
        if (i % 2) {
          minY = Math.min(minY, v);
          maxY = Math.max(maxY, v);
        } else {
          minX = Math.min(minX, v);
          maxX = Math.max(maxX, v);
        }
        far = Math.max(far, Math.abs(v));
      }
    });
  }
  const extent = Math.max(maxX - minX, maxY - minY);
  if (!(extent > 0)) return IDENTITY_FRAME;
  if (extent < MIN_EXTENT) {
    throw new BlendInputError('too-small', 'from', `the shapes are ${extent.toPrecision(3)} in size, below ${MIN_EXTENT.toExponential()}, the smallest a blend document holds (15 decimals): scale the input up`);
  }
  // 2^k · extent in [512, 1024): exact in binary floating point.
  const scale = 2 ** (9 - Math.floor(Math.log2(extent)));
  const offset: [number, number] = far > FAR * extent ? [(minX + maxX) / 2, (minY + maxY) / 2] : [0, 0];
  return { scale, offset };
}

/** The contours in the canonical frame. */
export function toCanonical<C extends CubicContour>(contours: readonly C[], f: CanonicalFrame): CubicContour[] {
  if (isIdentity(f)) return [...contours];
  return contours.map((c) => ({ closed: c.closed, points: pointsToCanonical(c.points, f) }));
}

/** A point of the caller's frame in the canonical frame. */
export function pointToCanonical(p: readonly [number, number], f: CanonicalFrame): [number, number] {
  return [(p[0] - f.offset[0]) * f.scale, (p[1] - f.offset[1]) * f.scale];
}

/** Whether a frame maps every point to itself. */
export function isIdentity(f: CanonicalFrame): boolean {
  return f.scale === 1 && f.offset[0] === 0 && f.offset[1] === 0;
}

/** Interleaved coordinates of the caller's frame in the canonical frame. */
export function pointsToCanonical(points: readonly number[], f: CanonicalFrame): number[] {
  return points.map((v, i) => (v - f.offset[i % 2]) * f.scale);
}

/** Interleaved canonical coordinates back in the caller's frame. */
export function fromCanonical(points: readonly number[], f: CanonicalFrame): number[] {
  if (isIdentity(f)) return [...points];
  return points.map((v, i) => v / f.scale + f.offset[i % 2]);
}
