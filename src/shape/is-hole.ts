// Whether a contour of a shape is a hole: the parity of its nesting depth.

import type { Contour } from './types.js';

/**
 * Whether a contour of a shape is a hole: its nesting depth is odd (1, 3, …).
 *
 * Under 'evenodd' this is exactly what gets drawn unfilled. Under 'nonzero' it is the
 * geometric nesting only; the hole is drawn unfilled when it winds opposite to its parent.
 *
 * @param contour - a contour of a shape made by `buildShape`
 * @returns true for odd depth
 */
export function isHole(contour: Contour): boolean {
  return (contour.depth & 1) === 1;
}
