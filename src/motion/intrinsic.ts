// The intrinsic vertex path (Sederberg, Gao, Wang & Mu, "2-D Shape Blending: An Intrinsic
// Solution to the Vertex Path Problem", SIGGRAPH 93) on the B-spline control polygon
// (docs/design.md §7.2): edge lengths and exterior angles are interpolated instead of positions.

import type { VertexPathFn } from './vertex-path-fn.js';

const { atan2, hypot, cos, sin, max, abs, PI, round } = Math;

/** Scratch of a frame, grown on demand: never allocated per frame once warm. */
let buf = new Float64Array(0);

/**
 * What does not depend on t, per pair of keys (keyed by the first key's array, checked against
 * the second's): per edge its length and direction in key A, its length in B and its rotation
 * A → B with the whole turns given back; the largest length change; the whole-shape turns. A
 * document's frames reuse it (keys must not change after their first frame, as the player's
 * documents must not).
 */
const keys = new WeakMap<object, { pb: object; closed: boolean; b: Float64Array; w: Float64Array; turns: number }>();

/**
 * The intrinsic vertex path: control points at t ∈ (0, 1) into `out`. Import it from
 * `shapeblend/player/intrinsic` and pass it as the `intrinsic` option.
 *
 * Vertices V_i (a closed polygon's repeated last point dropped), edge lengths L_i and directions
 * β_i of each key; exterior angles φ_i = wrap(β_i − β_{i−1}) are interpolated linearly WITHOUT
 * re-wrapping (so, with both keys turning the same way, the turning number is kept), β₀ along
 * the shorter rotation, lengths linearly. A zero-length edge borrows the other key's direction,
 * else its predecessor's. Closed polygons are closed by SG93's least-squares length tweak:
 * minimise Σ S_i²/ΔL_i² subject to Σ (L_i + S_i)(cos β_i, sin β_i) = 0, whose Lagrange
 * solution is S_i = −½ΔL_i²(λ₁cos β_i + λ₂sin β_i) with [E F; F G][λ₁ λ₂]ᵀ = [U V]ᵀ, U, V =
 * 2Σ L_i (cos β_i, sin β_i); ΔL_i = max(|L_iᴬ − L_iᴮ|, 10⁻⁴·max) (all 1 if the lengths agree);
 * skipped when EG − F² vanishes (parallel edges). Lengths are clamped at 0. The polygon is laid
 * out from V₀, then moved so its vertex centroid follows the straight path of the keys'.
 */
export const intrinsic: VertexPathFn = (out, pa, pb, t, closed) => {
  const N = pa.length / 2 - +closed;
  const E = closed ? N : N - 1;
  let m = keys.get(pa);
  if (!m || m.pb !== pb || m.closed !== closed) keys.set(pa, (m = { pb, closed, ...edges(pa, pb, N, E, closed) }));
  const { b, w, turns } = m;
  if (buf.length < 3 * N) buf = new Float64Array(3 * N);
  // q[3i…3i+2] = the edge's direction at t, its cosine and sine.
  const q = buf;
  const s = 1 - t;
  let e = 0, f = 0, g = 0, u = 0, v = 0;
  for (let i = 0; i < E; i++) {
    const d = (q[3 * i] = b[4 * i + 2] + t * (b[4 * i + 3] - turns));
    q[3 * i + 1] = cos(d);
    q[3 * i + 2] = sin(d);
  }
  if (closed) {
    for (let i = 0; i < E; i++) {
      const c = q[3 * i + 1], n = q[3 * i + 2], wi = w[i], l = s * b[4 * i] + t * b[4 * i + 1];
      e += wi * c * c;
      f += wi * c * n;
      g += wi * n * n;
      u += 2 * l * c;
      v += 2 * l * n;
    }
  }
  const det = e * g - f * f;
  const ok = det > 1e-12 * (e + g) ** 2;
  const l1 = ok ? (u * g - f * v) / det : 0;
  const l2 = ok ? (e * v - f * u) / det : 0;
  let x = s * pa[0] + t * pb[0], y = s * pa[1] + t * pb[1], dx = 0, dy = 0;
  for (let i = 0; i < N; i++) {
    out[2 * i] = x;
    out[2 * i + 1] = y;
    dx += s * pa[2 * i] + t * pb[2 * i] - x;
    dy += s * pa[2 * i + 1] + t * pb[2 * i + 1] - y;
    if (i < E) {
      const c = q[3 * i + 1], n = q[3 * i + 2];
      const l = max(0, s * b[4 * i] + t * b[4 * i + 1] - 0.5 * w[i] * (l1 * c + l2 * n));
      x += l * c;
      y += l * n;
    }
  }
  for (let i = 0; i < 2 * N; i++) out[i] += (i & 1 ? dy : dx) / N;
  if (closed) {
    out[2 * N] = out[0];
    out[2 * N + 1] = out[1];
  }
};

/** The keys' edges (b[4i…4i+3] = length A, length B, direction A, rotation A → B), their largest length change and the whole turns. */
function edges(pa: ArrayLike<number>, pb: ArrayLike<number>, N: number, E: number, closed: boolean) {
  const b = new Float64Array(4 * E);
  let dmax = 0, prevA = 0, prevB = 0, rot = 0;
  for (let i = 0; i < E; i++) {
    const o = 4 * i;
    const j = 2 * ((i + 1) % N);
    const ax = pa[j] - pa[2 * i], ay = pa[j + 1] - pa[2 * i + 1];
    const bx = pb[j] - pb[2 * i], by = pb[j + 1] - pb[2 * i + 1];
    const la = (b[o] = hypot(ax, ay));
    const lb = (b[o + 1] = hypot(bx, by));
    const da = (b[o + 2] = la ? atan2(ay, ax) : lb ? atan2(by, bx) : prevA);
    const db = lb ? atan2(by, bx) : la ? da : prevB;
    // The edge's rotation from A to B, unwrapped along the contour: neighbouring edges rotate
    // alike, so no stretch of the outline spins a whole turn against the rest.
    rot = b[o + 3] = i ? rot + wrap(db - da - rot) : wrap(db - da);
    prevA = da;
    prevB = db;
    dmax = max(dmax, abs(la - lb));
  }
  if (closed && E > 1) {
    // Round the loop the rotation must come back to where it began: both keys turn once, the
    // same way. Where it gains k whole turns instead, some vertex turns from near +π in one key
    // to near −π in the other and would pass through a cusp; one turn is given back at each of
    // the k vertices whose turn would go furthest past ±π, which then straighten on the way
    // (the closing vertex among them, which moves no edge).
    let close = wrap(b[3] - rot);
    let k = round((rot + close - b[3]) / (2 * PI));
    while (k) {
      const sg = k > 0 ? 1 : -1;
      // Vertex i's turn goes from φᴬ to φᴬ + its rotation step: scored by how far that end lies beyond ±π.
      const end = (i: number, step: number) => (wrap(b[4 * i + 2] - b[4 * ((i + E - 1) % E) + 2]) + step) * sg;
      let best = 0, bestEnd = end(0, close);
      for (let i = 1; i < E; i++) {
        const x = end(i, b[4 * i + 3] - b[4 * i - 1]);
        if (x > bestEnd) (bestEnd = x), (best = i);
      }
      if (!best) close -= 2 * PI * sg;
      else for (let i = best; i < E; i++) b[4 * i + 3] -= 2 * PI * sg;
      k -= sg;
    }
  }
  // The whole-shape rotation: whole turns taken off so the length-weighted mean lies in [−π, π].
  let sw = 0, sr = 0;
  for (let o = 0; o < 4 * E; o += 4) (sw += b[o] + b[o + 1]), (sr += (b[o] + b[o + 1]) * b[o + 3]);
  // Each edge's weight in the closing tweak, ΔL_i² (see intrinsic).
  const w = new Float64Array(E);
  for (let i = 0; i < E; i++) w[i] = (dmax ? max(abs(b[4 * i] - b[4 * i + 1]), 1e-4 * dmax) : 1) ** 2;
  return { b, w, turns: 2 * PI * round(sw ? sr / sw / (2 * PI) : 0) };
}

/** Angle wrapped to [−π, π]. */
function wrap(a: number): number {
  return a - 2 * PI * round(a / (2 * PI));
}
