// The common frame of the demo's icons: every icon file is scaled into a 1000-unit box.

import { parsePath } from '../src/svg/parse-path.js';
import { contoursToPathData } from '../src/svg/serialize.js';

/** Icons are blended in a common 1000-unit box (mdi draws in 24 units, Bootstrap in 16). */
export const ICON_UNITS = 1000;

/** Path data scaled (and moved) so that `viewBox` becomes [0, 0, units, units] (its larger side). */
export function scaleToUnits(d: string, viewBox: readonly number[], units = ICON_UNITS): string {
  const [x, y, w, h] = viewBox;
  const s = units / Math.max(w, h);
  return contoursToPathData(parsePath(d).map((c) => ({
    closed: c.closed,
    points: c.points.map((v, i) => Math.round((i % 2 ? v - y : v - x) * s * 1000) / 1000),
  })));
}
