/**
 * Three-point finite-difference tangents: the mean of the two adjacent chord velocities,
 *
 *   m_i = ½·(v_{i−1} + v_i),   v_i = (x_{i+1} − x_i)/h_i,   h_i = u_{i+1} − u_i
 *
 * as in the "Finite difference" section of Wikipedia's *Cubic Hermite spline* article,
 * m_k = (p_{k+1} − p_k)/(2(t_{k+1} − t_k)) + (p_k − p_{k−1})/(2(t_k − t_{k−1})). Blender's AUTO handles without
 * smoothing use the same mean slope (docs/formulas.md F17).
 *
 * Compared with Catmull–Rom (docs/formulas.md F5), which weights each chord velocity by the *opposite* interval,
 * m_i = (h_i·v_{i−1} + h_{i−1}·v_i)/(h_{i−1} + h_i), this rule weights both equally. On uniform knots the two agree,
 * (x_{i+1} − x_{i−1})/(2h). On non-uniform knots finite-difference minus Catmull–Rom is
 * (h_{i−1} − h_i)(v_{i−1} − v_i)/(2(h_{i−1} + h_i)): relative to Catmull–Rom, finite-difference gives more weight to
 * the chord velocity of the *longer* interval, and it does not reproduce quadratics, which Catmull–Rom does exactly.
 * Nor is it the "three-point secant"
 * (x_{i+1} − x_{i−1})/(u_{i+1} − u_{i−1}) = (h_{i−1}·v_{i−1} + h_i·v_i)/(h_{i−1} + h_i).
 * @module
 */
import { type KnotWeights, localTangents, THREE_POINT_ENDS } from './kernel.ts';
import type { TangentProblem, TangentRule, Tangents } from './types.ts';

const meanWeights: KnotWeights = (_i, _hPrev, _hNext, w) => {
  w[0] = 0.5;
  w[1] = 0.5;
};

/**
 * Finite-difference tangents dP/du, m_i = ½(v_{i−1} + v_i), the mean of the adjacent chord velocities. C1:
 * `inTangents` and `outTangents` are the same array.
 *
 * - Equal to {@link catmullRomTangents} on uniform knots (bit-identical when the two intervals are equal as floats);
 *   on non-uniform knots it exceeds it by (h_{i−1} − h_i)(v_{i−1} − v_i)/(2(h_{i−1} + h_i)) and is not exact for
 *   quadratics.
 * - Ends, closed splines and minimum points as {@link catmullRomTangents} (natural or clamped ends; two points give
 *   the straight chord).
 * - Units: length per unit of u. Accuracy: within a few ulps of ½(|v_{i−1}| + |v_i|).
 *
 * @throws RangeError as {@link catmullRomTangents}.
 * @example
 * const t = finiteDifferenceTangents({
 *   dimension: 1, count: 3, points: Float64Array.of(0, 1, 5), knots: Float64Array.of(0, 1, 3),
 *   closed: false, ends: { kind: 'natural' },
 * });
 * t.outTangents[1]; // 1.5 = (1 + 2)/2, where Catmull–Rom gives 4/3
 */
export function finiteDifferenceTangents(problem: TangentProblem): Tangents {
  return localTangents(problem, finiteDifferenceRule, meanWeights, true);
}

/**
 * The `'finite-difference'` rule: {@link finiteDifferenceTangents}. No options of its own. At least 2 points open,
 * 3 closed.
 * @example
 * finiteDifferenceRule.tangents(problem, {}).outTangents;
 */
export const finiteDifferenceRule: TangentRule = {
  method: 'finite-difference',
  minPoints: 2,
  minPointsClosed: 3,
  options: [],
  ends: THREE_POINT_ENDS,
  tangents: (problem) => finiteDifferenceTangents(problem),
};
