/**
 * The `monotone` tangent rule: PCHIP (formulas.md F13), equal to SciPy 1.17 `PchipInterpolator`.
 *
 * With h_i = u_{i+1} − u_i and chord slopes δ_i = (x_{i+1} − x_i)/h_i, per coordinate:
 * - interior knot i: m_i = 0 if δ_{i−1} = 0, δ_i = 0 or sign δ_{i−1} ≠ sign δ_i (a local extremum or flat piece);
 *   otherwise the weighted harmonic mean (Fritsch–Butland 1984)
 *     (w₁ + w₂)/m_i = w₁/δ_{i−1} + w₂/δ_i,  w₁ = 2h_i + h_{i−1},  w₂ = h_i + 2h_{i−1};
 * - ends (`'default'`, SciPy's `_edge_case`, after Moler, *Numerical Computing with MATLAB* §3.6 `pchiptx`):
 *     m₀ = ((2h₀ + h₁)·δ₀ − h₀·δ₁)/(h₀ + h₁); m₀ ← 0 if sign m₀ ≠ sign δ₀;
 *     else m₀ ← 3δ₀ if sign δ₀ ≠ sign δ₁ and |m₀| > 3|δ₀|  (mirrored at the last knot);
 * - two points: the straight chord, m = δ₀, as SciPy does.
 * Every m_i lies in the Fritsch–Carlson monotonicity region of both adjacent segments, so monotone data gives a
 * monotone interpolant (per coordinate).
 * @see scipy/interpolate/_cubic.py `PchipInterpolator._find_derivatives`, `_edge_case` (SciPy 1.17.1);
 *   F. N. Fritsch, J. Butland, SIAM J. Sci. Stat. Comput. 5(2):300–304 (1984), doi 10.1137/0905021;
 *   F. N. Fritsch, R. E. Carlson, SIAM J. Numer. Anal. 17(2):238–246 (1980), doi 10.1137/0717021.
 * @module
 */
import { oneOf } from '../base/validate.ts';
import { chords, fillLocalEnds } from './ends.ts';
import type { ResolvedEnds, TangentProblem, TangentRule, Tangents } from './types.ts';

const MONOTONE_ENDS: readonly ResolvedEnds['kind'][] = ['default', 'natural', 'clamped'];

/** SciPy's one-sided three-point end slope, limited to preserve shape (`PchipInterpolator._edge_case`). */
function edgeSlope(h0: number, h1: number, m0: number, m1: number): number {
  const t = ((2 * h0 + h1) * m0 - h0 * m1) / (h0 + h1);
  if (Math.sign(t) !== Math.sign(m0)) return 0;
  if (Math.sign(m0) !== Math.sign(m1) && Math.abs(t) > 3 * Math.abs(m0)) return 3 * m0;
  return t;
}

/**
 * Computes PCHIP tangents dP/du (per unit of the knot parameter), coordinate by coordinate.
 *
 * Formula: this module's header (Fritsch–Butland interior, SciPy `_edge_case` ends). Ends:
 * - `'default'`: SciPy's end rule (shape preserving);
 * - `'clamped'`: the given vectors (monotonicity is then up to the caller);
 * - `'natural'`: x″ = 0 at the ends from the neighbouring tangent, m₀ = 3(x₁ − x₀)/(2h₀) − m₁/2
 *   (`ends.ts` `writeNaturalEnd`). This can leave the Fritsch–Carlson region and break monotonicity of the end segments.
 * - `closed`: the interior formula at every knot, indices mod n (h_{−1} = u_n − u_{n−1}, δ_{−1} from point n−1 back to
 *   point 0). SciPy has no periodic PCHIP; this is the natural cyclic extension.
 *
 * @param problem n ≥ 2 points, strictly increasing knots (n, or n + 1 when closed), any dimension.
 * @returns C1 tangents: `inTangents` and `outTangents` are the same `Float64Array` of n·dimension values.
 * @throws RangeError for fewer than 2 points or an unsupported end kind (`'not-a-knot'`).
 * Degenerate input: repeated values give zero tangents there (flat pieces stay flat); a closed pair gives zero
 * tangents (its two chords always have opposite signs or are zero). Never NaN for finite input: divisions are by
 * non-zero slopes, and overflow of w/δ for subnormal δ gives m = 0, as in SciPy.
 * Cost O(n·dimension); agrees with SciPy to a few ulps (the same operations in the same order).
 * @example
 * const problem = {
 *   dimension: 1, count: 4, closed: false, ends: { kind: 'default' } as const,
 *   knots: Float64Array.of(0, 1, 2, 3), points: Float64Array.of(0, 1, 1, 2),
 * };
 * monotoneTangents(problem).outTangents; // Float64Array [1.5, 0, 0, 1.5], as scipy.interpolate.PchipInterpolator
 */
export function monotoneTangents(problem: TangentProblem): Tangents {
  const { dimension: d, count: n, closed, ends } = problem;
  if (n < 2) throw new RangeError(`points must hold at least 2 points for method 'monotone', got ${n}`);
  if (!closed) oneOf(ends.kind, "ends for method 'monotone'", MONOTONE_ENDS);
  const segments = closed ? n : n - 1;
  const { h, slope } = chords(problem);
  const m = new Float64Array(n * d);
  for (let i = closed ? 0 : 1; i < segments; i++) {
    const prev = (i - 1 + segments) % segments;
    const w1 = 2 * h[i]! + h[prev]!;
    const w2 = h[i]! + 2 * h[prev]!;
    for (let k = 0; k < d; k++) {
      const a = slope[prev * d + k]!;
      const b = slope[i * d + k]!;
      m[i * d + k] = a === 0 || b === 0 || Math.sign(a) !== Math.sign(b) ? 0 : 1 / ((w1 / a + w2 / b) / (w1 + w2));
    }
  }
  if (!closed) {
    if (ends.kind !== 'default') {
      fillLocalEnds(problem, m, m);
    } else if (n === 2) {
      for (let k = 0; k < d; k++) m[k] = m[d + k] = slope[k]!;
    } else {
      const e = n - 1;
      for (let k = 0; k < d; k++) {
        m[k] = edgeSlope(h[0]!, h[1]!, slope[k]!, slope[d + k]!);
        m[e * d + k] = edgeSlope(h[e - 1]!, h[e - 2]!, slope[(e - 1) * d + k]!, slope[(e - 2) * d + k]!);
      }
    }
  }
  return { inTangents: m, outTangents: m };
}

/**
 * The `monotone` rule for `HermiteSpline.interpolate`: PCHIP tangents by {@link monotoneTangents}. No extra options.
 * minPoints 2 (two points give the chord, as SciPy); minPointsClosed 2 (the cyclic formula needs two chords per knot,
 * which a closed pair has; its tangents are zero).
 * @example
 * monotoneRule.tangents(problem, {}); // same as monotoneTangents(problem)
 */
export const monotoneRule: TangentRule = {
  method: 'monotone',
  minPoints: 2,
  minPointsClosed: 2,
  options: [],
  ends: MONOTONE_ENDS,
  tangents: (problem) => monotoneTangents(problem),
};
