/**
 * Non-uniform Catmull–Rom tangents (docs/formulas.md F5), the first of the three-point rules of `kernel.ts`.
 *
 * With h_i = u_{i+1} − u_i and chord velocities v_i = (x_{i+1} − x_i)/h_i, the tangent at knot i is
 *
 *   m_i = (h_i·v_{i−1} + h_{i−1}·v_i) / (h_{i−1} + h_i)
 *
 * Each chord velocity is weighted by the *opposite* interval. This is the derivative at u_i of the quadratic through
 * x_{i−1}, x_i, x_{i+1} (so quadratics are reproduced exactly), it is the tangent of the Barry–Goldman pyramid, and it
 * is what the Python package `splines` 0.3.3 computes (`CatmullRom._calculate_tangent`). On uniform knots it is
 * (x_{i+1} − x_{i−1})/2. Source: Catmull & Rom 1974; Barry & Goldman, SIGGRAPH 1988, doi 10.1145/54852.378511.
 * @module
 */
import { type KnotWeights, localTangents, THREE_POINT_ENDS } from './kernel.ts';
import type { TangentProblem, TangentRule, Tangents } from './types.ts';

const catmullRomWeights: KnotWeights = (_i, hPrev, hNext, w) => {
  const sum = hPrev + hNext;
  w[0] = hNext / sum;
  w[1] = hPrev / sum;
};

/**
 * Non-uniform Catmull–Rom tangents dP/du: m_i = (h_i·v_{i−1} + h_{i−1}·v_i)/(h_{i−1} + h_i) (docs/formulas.md F5,
 * `splines.CatmullRom`). C1: `inTangents` and `outTangents` are the same array.
 *
 * - Open splines: interior knots by the formula; ends from `problem.ends` (`'default'`/`'natural'`: second derivative
 *   zero at the end, docs/formulas.md F11; `'clamped'`: the given tangents). Two points give the straight chord.
 * - Closed splines: every knot is interior; point 0's previous neighbour is point n−1 across h_{n−1} = u_n − u_{n−1}.
 * - Units: length per unit of u. Repeated points give zero chord velocities, never NaN.
 * - Accuracy: each component is a two-term weighted sum, within a few ulps of |w₀·v_{i−1}| + |w₁·v_i|.
 *
 * @throws RangeError for fewer than 2 points (3 closed), wrong array lengths, non-increasing knots, or `not-a-knot`.
 * @example
 * const t = catmullRomTangents({
 *   dimension: 1, count: 3, points: Float64Array.of(0, 1, 5), knots: Float64Array.of(0, 1, 3),
 *   closed: false, ends: { kind: 'natural' },
 * });
 * t.outTangents[1]; // 4/3, the slope at u = 1 of the parabola through the three points
 */
export function catmullRomTangents(problem: TangentProblem): Tangents {
  return localTangents(problem, catmullRomRule, catmullRomWeights, true);
}

/**
 * The `'catmull-rom'` rule: {@link catmullRomTangents}. No options of its own. At least 2 points open, 3 closed
 * (two closed points would give zero tangents and a curve that retraces its chord).
 * @example
 * catmullRomRule.tangents(problem, {}).outTangents;
 */
export const catmullRomRule: TangentRule = {
  method: 'catmull-rom',
  minPoints: 2,
  minPointsClosed: 3,
  options: [],
  ends: THREE_POINT_ENDS,
  tangents: (problem) => catmullRomTangents(problem),
};
