// Gauss–Legendre quadrature rules on [−1, 1], computed once to full double precision.
// Reference: G. H. Golub & J. H. Welsch, "Calculation of Gauss quadrature rules", Math. Comp. 23
// (1969); here by Newton's method on the Legendre recurrence (Numerical Recipes, 3rd ed., §4.6.1).

/** Nodes x_i ∈ (−1, 1), ascending, and positive weights w_i of an n-point rule. */
export interface QuadratureRule {
  readonly nodes: readonly number[];
  readonly weights: readonly number[];
}

const cache = new Map<number, QuadratureRule>();

/**
 * The n-point Gauss–Legendre rule: ∫₋₁¹ f(x) dx ≈ Σ w_i f(x_i), exact for polynomials of degree
 * ≤ 2n − 1.
 *
 * Nodes are the roots of the Legendre polynomial P_n, found by Newton's method from the
 * Chebyshev-like start x ≈ cos(π(i − ¼)/(n + ½)); weights w_i = 2 / ((1 − x_i²)·P_n′(x_i)²).
 * Symmetric pairs are mirrored, so the rule is exactly symmetric.
 *
 * @param n - number of points, an integer ≥ 1
 * @returns a shared, cached rule (do not mutate)
 * @throws RangeError if n is not a positive integer
 * @see G. H. Golub & J. H. Welsch, "Calculation of Gauss quadrature rules", Mathematics of
 *      Computation 23(106):221–230, 1969.
 */
export function gaussLegendre(n: number): QuadratureRule {
  if (!Number.isInteger(n) || n < 1) throw new RangeError(`gaussLegendre: n must be a positive integer, got ${n}`);
  const hit = cache.get(n);
  if (hit) return hit;
  const nodes = new Array<number>(n);
  const weights = new Array<number>(n);
  const half = Math.floor((n + 1) / 2);
  for (let i = 0; i < half; i++) {
    let x = Math.cos((Math.PI * (i + 0.75)) / (n + 0.5));
    let dp = 0;
    for (let iter = 0; iter < 100; iter++) {
      // Legendre recurrence: (k+1) P_{k+1} = (2k+1) x P_k − k P_{k−1}.
      let p0 = 1;
      let p1 = x;
      for (let k = 1; k < n; k++) {
        const p2 = ((2 * k + 1) * x * p1 - k * p0) / (k + 1);
        p0 = p1;
        p1 = p2;
      }
      const pn = n === 1 ? x : p1;
      const pnm1 = n === 1 ? 1 : p0;
      dp = (n * (x * pn - pnm1)) / (x * x - 1);
      const dx = pn / dp;
      x -= dx;
      if (Math.abs(dx) <= 1e-17) break;
    }
    const w = 2 / ((1 - x * x) * dp * dp);
    nodes[i] = -x;
    nodes[n - 1 - i] = x;
    weights[i] = w;
    weights[n - 1 - i] = w;
  }
  if (n % 2 === 1) nodes[(n - 1) / 2] = 0;
  const rule: QuadratureRule = { nodes, weights };
  cache.set(n, rule);
  return rule;
}
