// The coefficients of the work model: how stiff the wire is against stretching, bending and
// kinking (Sederberg & Greenwood 1995, §4, eqs. 18–20).

/**
 * Coefficients of the three work terms. All are dimensionless, because lengths are divided by
 * the blend's common scale before any work is computed (docs/design.md §3.2): the same
 * values mean the same thing for a 16-unit icon and a 2048-unit glyph.
 */
export interface WorkParams {
  /** Stretching stiffness c_s in W_s = c_s·(L2 − L1)²/(L1 + L2). Paper's good range 0.01–16. */
  readonly stretch: number;
  /** Bending stiffness c_b in W_b = c_b·(α2 − α1)²/(L1 + L2). */
  readonly bend: number;
  /** Kinking stiffness c_k in W_k = c_k·|θ2 − θ1|^e_k. */
  readonly kink: number;
  /** Kinking exponent e_k. The paper reports good results for 1e-5 ≤ e_k ≤ 10. */
  readonly kinkExponent: number;
  /**
   * Travel stiffness c_t (ours, not the paper's): W_t = c_t·d̄²·(L1 + L2)/2 for an edge whose
   * end points lie d̄ apart on average, positions taken relative to each contour's centroid and
   * divided by its RMS radius. The paper's three terms are intrinsic (blind to where a point
   * is), so a nearly symmetric contour (I, O, 8, S) matches itself upside down at almost no
   * cost and the linear blend then collapses through a point; this term prefers the
   * correspondence that moves points least. 0 gives the paper's model.
   */
  readonly travel: number;
}

/**
 * Defaults: c_s = 1, c_b = 1, c_k = 4, e_k = 1, the settings the paper reports as working well
 * (end of §4: "c_b = 1, c_k = 4, e_k = 1 with 0.01 ≤ c_s ≤ 16"), and c_t = 0.5.
 */
export const DEFAULT_WORK_PARAMS: WorkParams = Object.freeze({ stretch: 1, bend: 1, kink: 4, kinkExponent: 1, travel: 0.5 });

/**
 * Largest work coefficient (and kink exponent): the paper's useful range is 0.01–16; far larger
 * ones make the work of ordinary pairs overflow to +∞, and no pairing is left to choose.
 */
export const MAX_WORK_COEFFICIENT = 1e6;
export const MAX_KINK_EXPONENT = 8;

/**
 * Fills in defaults and checks every coefficient is a number from 0 to MAX_WORK_COEFFICIENT
 * (the exponent in (0, MAX_KINK_EXPONENT]).
 * @throws RangeError naming the offending coefficient and its value.
 */
export function resolveWorkParams(p: Partial<WorkParams> = {}): WorkParams {
  const r = { ...DEFAULT_WORK_PARAMS, ...stripUndefined(p) };
  for (const key of ['stretch', 'bend', 'kink', 'travel'] as const) {
    const v = r[key];
    if (typeof v !== 'number' || !(v >= 0 && v <= MAX_WORK_COEFFICIENT)) {
      throw new RangeError(`work coefficient "${key}" must be a number from 0 to ${MAX_WORK_COEFFICIENT}, got ${String(v)}`);
    }
  }
  if (typeof r.kinkExponent !== 'number' || !(r.kinkExponent > 0 && r.kinkExponent <= MAX_KINK_EXPONENT)) {
    throw new RangeError(`work coefficient "kinkExponent" must be a number in (0, ${MAX_KINK_EXPONENT}], got ${String(r.kinkExponent)}`);
  }
  return r;
}

function stripUndefined<T extends object>(o: T): Partial<T> {
  const out: Partial<T> = {};
  for (const [k, v] of Object.entries(o)) if (v !== undefined) (out as Record<string, unknown>)[k] = v;
  return out;
}
