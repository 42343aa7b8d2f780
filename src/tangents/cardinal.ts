/**
 * Cardinal-spline tangents (docs/formulas.md F8): the non-uniform Catmull–Rom tangent (F5) scaled by 1 − τ,
 *
 *   m_i = (1 − τ_i)·(h_i·v_{i−1} + h_{i−1}·v_i) / (h_{i−1} + h_i)
 *
 * with h_i = u_{i+1} − u_i and v_i = (x_{i+1} − x_i)/h_i. On uniform knots this is (1 − τ_i)(x_{i+1} − x_{i−1})/2,
 * the classic cardinal spline; non-uniformly it is what the Python package `splines` 0.3.3 computes for
 * `KochanekBartels` with T = τ, C = B = 0, which is the non-uniform form docs/formulas.md F8 prefers.
 * Convention: τ = 0 is Catmull–Rom and τ = 1 gives zero tangents (Kochanek–Bartels "tension"; d3-shape, vtk.js),
 * not three.js's multiplier (where 0.5 is Catmull–Rom). Source: Kochanek & Bartels 1984, eq. 4,
 * doi 10.1145/800031.808575.
 * @module
 */
import { numberInRange, readPerPoint } from '../base/validate.ts';
import { type KnotWeights, localTangents, THREE_POINT_ENDS } from './kernel.ts';
import type { TangentProblem, TangentRule, Tangents } from './types.ts';

/**
 * Checks a per-point parameter array handed to a pure tangent function: `count` finite values in [lo, hi].
 * @throws RangeError naming `name` and the index, e.g. `tension[3] must be in [-1, 1], got 2`.
 * @internal
 */
export function checkPerPoint(values: Float64Array, name: string, count: number, lo: number, hi: number): void {
  if (values.length !== count)
    throw new RangeError(`${name} must hold ${count} values, one per point, got ${values.length}`);
  for (let i = 0; i < count; i++) numberInRange(values[i], `${name}[${i}]`, lo, hi);
}

/**
 * Reads the option `key` as one number or one number per point, in [lo, hi]; absent (`undefined`) means `fallback`.
 * @throws TypeError / RangeError naming the option and the index, e.g. `bias[2] must be in [-1, 1], got 1.5`.
 * @internal
 */
export function perPointOption(
  options: Readonly<Record<string, unknown>>,
  key: string,
  count: number,
  lo: number,
  hi: number,
  fallback = 0,
): Float64Array {
  const value = options[key];
  return value === undefined ? new Float64Array(count).fill(fallback) : readPerPoint(value, key, count, lo, hi);
}

/**
 * Cardinal tangents dP/du, m_i = (1 − τ_i)·F5 (docs/formulas.md F8). C1: `inTangents` and `outTangents` are the same
 * array.
 *
 * - `tension`: one τ per point, any finite value. τ = 0 is Catmull–Rom, 0 < τ < 1 shortens the tangents, τ = 1 makes
 *   them zero (a curve that stops at each knot), τ < 0 lengthens them (more overshoot), and τ > 1 reverses them (the
 *   curve backs up and forms a loop at the knot). On an open spline τ_0 and τ_{n−1} are read but do not matter.
 * - Ends, closed splines and minimum points as {@link catmullRomTangents}; the natural end tangents follow from the
 *   scaled interior ones.
 * - Accuracy: within a few ulps of |1 − τ_i|·(|w₀·v_{i−1}| + |w₁·v_i|); at τ = 0 the result is bit-identical to
 *   {@link catmullRomTangents}.
 *
 * @throws RangeError if `tension` does not hold one finite value per point, or as {@link catmullRomTangents}.
 * @example
 * const t = cardinalTangents(
 *   { dimension: 1, count: 3, points: Float64Array.of(0, 1, 4), knots: Float64Array.of(0, 1, 2), closed: false,
 *     ends: { kind: 'natural' } },
 *   Float64Array.of(0, 0.5, 0),
 * );
 * t.outTangents[1]; // 1 = (1 − 0.5)·(4 − 0)/2
 */
export function cardinalTangents(problem: TangentProblem, tension: Float64Array): Tangents {
  checkPerPoint(tension, 'tension', problem.count, -Infinity, Infinity);
  const weights: KnotWeights = (i, hPrev, hNext, w) => {
    const s = 1 - tension[i]!;
    const sum = hPrev + hNext;
    w[0] = (s * hNext) / sum;
    w[1] = (s * hPrev) / sum;
  };
  return localTangents(problem, cardinalRule, weights, true);
}

/**
 * The `'cardinal'` rule: {@link cardinalTangents} with the option `tension` (one number or one per point, any finite
 * value, default 0). At least 2 points open, 3 closed.
 * @throws TypeError / RangeError naming `tension` and the index for a non-number, NaN, ±Infinity or a wrong length.
 * @example
 * cardinalRule.tangents(problem, { tension: 0.5 }).outTangents;
 */
export const cardinalRule: TangentRule = {
  method: 'cardinal',
  minPoints: 2,
  minPointsClosed: 3,
  options: ['tension'],
  ends: THREE_POINT_ENDS,
  tangents: (problem, options) =>
    cardinalTangents(problem, perPointOption(options, 'tension', problem.count, -Infinity, Infinity)),
};
