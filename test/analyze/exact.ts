// Test-only exact arithmetic on doubles with BigInt: the oracle for the orientation predicate
// and the segment tests (every finite double is an integer multiple of 2^-1074).

/** x · 2^1074 as an exact BigInt. */
export function scaled(x: number): bigint {
  if (x === 0) return 0n;
  const view = new DataView(new ArrayBuffer(8));
  view.setFloat64(0, x);
  const hi = view.getUint32(0), lo = view.getUint32(4);
  const exponentBits = (hi >>> 20) & 0x7ff;
  let mantissa = (BigInt(hi & 0xfffff) << 32n) | BigInt(lo);
  let shift: number;
  if (exponentBits === 0) {
    shift = 0; // subnormal: x = mantissa · 2^-1074
  } else {
    mantissa |= 1n << 52n;
    shift = exponentBits - 1075 + 1074;
  }
  const v = mantissa << BigInt(shift);
  return hi >>> 31 ? -v : v;
}

/** The exact sign of (a − c) × (b − c). */
export function exactOrientSign(ax: number, ay: number, bx: number, by: number, cx: number, cy: number): -1 | 0 | 1 {
  const [Ax, Ay, Bx, By, Cx, Cy] = [ax, ay, bx, by, cx, cy].map(scaled);
  const d = (Ax - Cx) * (By - Cy) - (Ay - Cy) * (Bx - Cx);
  return d > 0n ? 1 : d < 0n ? -1 : 0;
}

/** Exact: do the closed segments ab and cd share a point? */
export function exactSegmentsMeet(s: readonly number[]): boolean {
  const [ax, ay, bx, by, cx, cy, dx, dy] = s;
  const o1 = exactOrientSign(ax, ay, bx, by, cx, cy), o2 = exactOrientSign(ax, ay, bx, by, dx, dy);
  const o3 = exactOrientSign(cx, cy, dx, dy, ax, ay), o4 = exactOrientSign(cx, cy, dx, dy, bx, by);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  const on = (px: number, py: number, qx: number, qy: number, rx: number, ry: number) =>
    Math.min(px, qx) <= rx && rx <= Math.max(px, qx) && Math.min(py, qy) <= ry && ry <= Math.max(py, qy);
  return (o1 === 0 && on(ax, ay, bx, by, cx, cy)) || (o2 === 0 && on(ax, ay, bx, by, dx, dy)) ||
    (o3 === 0 && on(cx, cy, dx, dy, ax, ay)) || (o4 === 0 && on(cx, cy, dx, dy, bx, by));
}

/** Exact: do ab and cd cross properly (each strictly separates the other's end points)? */
export function exactProperCrossing(s: readonly number[]): boolean {
  const [ax, ay, bx, by, cx, cy, dx, dy] = s;
  return exactOrientSign(ax, ay, bx, by, cx, cy) * exactOrientSign(ax, ay, bx, by, dx, dy) < 0 &&
    exactOrientSign(cx, cy, dx, dy, ax, ay) * exactOrientSign(cx, cy, dx, dy, bx, by) < 0;
}
