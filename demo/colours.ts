// Colours of the inspector and the README figures: corresponding knots and lattice cells.

/** Colour of corresponding knot k of n: a hue walk along the contour, so neighbours differ. */
export function linkColour(k: number, n: number): string {
  return hslHex((300 * k) / Math.max(1, n - 1), 0.85, 0.45);
}

/** #rrggbb of an HSL colour (h in degrees, s and l in [0, 1]); hex so that every renderer reads it. */
export function hslHex(h: number, s: number, l: number): string {
  const a = s * Math.min(l, 1 - l);
  const f = (n: number) => {
    const k = (n + h / 30) % 12;
    const v = l - a * Math.max(-1, Math.min(k - 3, 9 - k, 1));
    return Math.round(255 * v).toString(16).padStart(2, '0');
  };
  return `#${f(0)}${f(8)}${f(4)}`;
}

/**
 * A light-to-dark ramp for the lattice's cells (ColorBrewer OrRd, 5 stops), x ∈ [0, 1].
 * @see C. A. Brewer, ColorBrewer 2.0, colorbrewer2.org (OrRd sequential scheme).
 */
export function heatColour(x: number): string {
  const stops = [[255, 247, 236], [253, 212, 158], [252, 141, 89], [215, 48, 31], [127, 0, 0]];
  const u = Math.min(Math.max(x, 0), 1) * (stops.length - 1);
  const i = Math.min(stops.length - 2, Math.floor(u));
  const f = u - i;
  const c = stops[i].map((v, k) => Math.round(v + f * (stops[i + 1][k] - v)));
  return `#${c.map((v) => v.toString(16).padStart(2, '0')).join('')}`;
}

/**
 * Maps a lattice's cell works to [0, 1] on a log scale between the 2nd and 98th percentiles, so
 * one huge cell does not wash out the rest.
 */
export function heatScale(heat: readonly number[]): (w: number) => number {
  const logs = heat.map((w) => Math.log10(w + 1e-6)).sort((a, b) => a - b);
  const lo = logs[Math.floor(0.02 * (logs.length - 1))] ?? 0;
  const hi = logs[Math.floor(0.98 * (logs.length - 1))] ?? 1;
  const span = hi - lo || 1;
  return (w) => (Math.log10(w + 1e-6) - lo) / span;
}
