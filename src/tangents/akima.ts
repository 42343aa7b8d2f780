/**
 * The `akima` and `makima` tangent rules (formulas.md F14), equal to SciPy 1.17 `Akima1DInterpolator` with
 * `method='akima'` and `method='makima'`.
 *
 * Per coordinate, with chord slopes δ_i = (x_{i+1} − x_i)/h_i, the tangent at knot i uses δ_{i−2}, δ_{i−1}, δ_i, δ_{i+1}:
 *   m_i = (w₁·δ_{i−1} + w₂·δ_i)/(w₁ + w₂),
 *   akima:  w₁ = |δ_{i+1} − δ_i|,                      w₂ = |δ_{i−1} − δ_{i−2}|;
 *   makima: w₁ = |δ_{i+1} − δ_i| + ½|δ_{i+1} + δ_i|,   w₂ = |δ_{i−1} − δ_{i−2}| + ½|δ_{i−1} + δ_{i−2}|.
 * Guard (SciPy's `break_mult`): where w₁ + w₂ ≤ 1e-9·max_j(w₁ + w₂) over the knots of that coordinate, the slope is
 * undefined (δ_{i−2} = δ_{i−1} and δ_i = δ_{i+1}) and m_i = (δ_{i−2} + δ_{i+1})/2, SciPy's fill value (equal to
 * (δ_{i−1} + δ_i)/2 when the weights vanish exactly).
 * Open ends pad the slopes by linear extrapolation: δ_{−1} = 2δ₀ − δ₁, δ_{−2} = 2δ_{−1} − δ₀, and likewise
 * δ_{n−1} = 2δ_{n−2} − δ_{n−3}, δ_n = 2δ_{n−1} − δ_{n−2}. Two points give the chord, as in SciPy.
 * Closed splines wrap the slopes cyclically (δ_{j mod n}) instead of padding.
 * @see scipy/interpolate/_cubic.py `Akima1DInterpolator.__init__` (SciPy 1.17.1); H. Akima, J. ACM 17(4):589–602
 *   (1970), doi 10.1145/321607.321609; C. Moler, "Makima piecewise cubic interpolation", MathWorks blog (2019).
 * @module
 */
import { oneOf } from '../base/validate.ts';
import { fillLocalEnds } from './ends.ts';
import type { ResolvedEnds, TangentProblem, TangentRule, Tangents } from './types.ts';

const AKIMA_ENDS: readonly ResolvedEnds['kind'][] = ['default', 'natural', 'clamped'];

/** SciPy's relative cutoff below which the Akima weights count as zero (`break_mult = 1e-9`). */
const BREAK_MULT = 1e-9;

/**
 * Computes Akima (`modified = false`) or modified Akima (`modified = true`) tangents dP/du, coordinate by coordinate.
 *
 * Formula: this module's header. Ends:
 * - `'default'`: Akima's slope padding (SciPy);
 * - `'clamped'`: the given vectors replace the two end tangents (the interior ones are unchanged);
 * - `'natural'`: x″ = 0 at the ends from the neighbouring tangent, m₀ = 3(x₁ − x₀)/(2h₀) − m₁/2 (`ends.ts`);
 * - `closed`: the slopes wrap around (no padding); every knot uses the interior formula.
 * The guard's maximum is taken per coordinate, so each coordinate equals a 1-D SciPy call on that coordinate.
 * (SciPy given a 2-D `y` takes one maximum over all columns; the two differ only where the guard is close to
 * deciding, i.e. for a coordinate whose weights are all below 1e-9 of another coordinate's.)
 *
 * @param problem n ≥ 2 points, strictly increasing knots (n, or n + 1 when closed), any dimension.
 * @param modified false for Akima (1970), true for makima (Moler 2019), which avoids overshoot on flat runs.
 * @returns C1 tangents: `inTangents` and `outTangents` are the same `Float64Array` of n·dimension values.
 * @throws RangeError for fewer than 2 points or an unsupported end kind (`'not-a-knot'`).
 * Degenerate input: collinear points give the line's slope exactly; all-equal weights fall back to the mean above;
 * a closed pair gives the knot-independent mean (δ₀ + δ₁)/2. Never NaN for finite input (division only by a positive
 * w₁ + w₂). Cost O(n·dimension); agrees with SciPy to a few ulps.
 * @example
 * const problem = {
 *   dimension: 1, count: 5, closed: false, ends: { kind: 'default' } as const,
 *   knots: Float64Array.of(0, 1, 2, 3, 4), points: Float64Array.of(0, 0, 1, 1, 1),
 * };
 * akimaTangents(problem, false).outTangents; // Float64Array [-0.5, 0.5, 0, 0, 0], as SciPy
 */
export function akimaTangents(problem: TangentProblem, modified: boolean): Tangents {
  const { dimension: d, count: n, points, knots, closed, ends } = problem;
  const method = modified ? 'makima' : 'akima';
  if (n < 2) throw new RangeError(`points must hold at least 2 points for method '${method}', got ${n}`);
  if (!closed) oneOf(ends.kind, `ends for method '${method}'`, AKIMA_ENDS);
  const segments = closed ? n : n - 1;
  const m = new Float64Array(n * d);
  // p[j] = δ_{j−2}, j = 0 … n + 2 (padded or wrapped); w[i] = w₁ + w₂ at knot i; f2[i] = w₂.
  const p = new Float64Array(n + 3);
  const w = new Float64Array(n);
  const f2 = new Float64Array(n);
  for (let k = 0; k < d; k++) {
    if (closed) {
      for (let j = 0; j < n + 3; j++) {
        const s = (j - 2 + 2 * n) % n;
        const next = ((s + 1) % n) * d;
        p[j] = (points[next + k]! - points[s * d + k]!) / (knots[s + 1]! - knots[s]!);
      }
    } else {
      for (let s = 0; s < segments; s++) {
        p[s + 2] = (points[(s + 1) * d + k]! - points[s * d + k]!) / (knots[s + 1]! - knots[s]!);
      }
      if (n === 2) {
        m[k] = m[d + k] = p[2]!;
        continue;
      }
      p[1] = 2 * p[2]! - p[3]!;
      p[0] = 2 * p[1]! - p[2]!;
      p[n + 1] = 2 * p[n]! - p[n - 1]!;
      p[n + 2] = 2 * p[n + 1]! - p[n]!;
    }
    let max = 0;
    for (let i = 0; i < n; i++) {
      let a = Math.abs(p[i + 3]! - p[i + 2]!);
      let b = Math.abs(p[i + 1]! - p[i]!);
      if (modified) {
        a += 0.5 * Math.abs(p[i + 3]! + p[i + 2]!);
        b += 0.5 * Math.abs(p[i + 1]! + p[i]!);
      }
      f2[i] = b;
      w[i] = a + b;
      if (w[i]! > max) max = w[i]!;
    }
    const cutoff = BREAK_MULT * max;
    for (let i = 0; i < n; i++) {
      const wi = w[i]!;
      m[i * d + k] = wi > cutoff ? p[i + 1]! + (f2[i]! / wi) * (p[i + 2]! - p[i + 1]!) : 0.5 * (p[i + 3]! + p[i]!);
    }
  }
  if (!closed && ends.kind !== 'default') fillLocalEnds(problem, m, m);
  return { inTangents: m, outTangents: m };
}

/**
 * The `akima` rule for `HermiteSpline.interpolate`: {@link akimaTangents} with `modified = false`. No extra options.
 * minPoints 2 (SciPy's chord for two points); minPointsClosed 2 (the wrapped slopes of a closed pair are well defined).
 * @example
 * akimaRule.tangents(problem, {}); // same as akimaTangents(problem, false)
 */
export const akimaRule: TangentRule = {
  method: 'akima',
  minPoints: 2,
  minPointsClosed: 2,
  options: [],
  ends: AKIMA_ENDS,
  tangents: (problem) => akimaTangents(problem, false),
};

/**
 * The `makima` rule for `HermiteSpline.interpolate`: {@link akimaTangents} with `modified = true`. No extra options.
 * minPoints 2, minPointsClosed 2, as {@link akimaRule}.
 * @example
 * makimaRule.tangents(problem, {}); // same as akimaTangents(problem, true)
 */
export const makimaRule: TangentRule = {
  method: 'makima',
  minPoints: 2,
  minPointsClosed: 2,
  options: [],
  ends: AKIMA_ENDS,
  tangents: (problem) => akimaTangents(problem, true),
};
