/**
 * Kochanek–Bartels (TCB) tangents, time-based non-uniform form (docs/formulas.md F9).
 *
 * Per point, tension T, continuity C and bias B in [−1, 1] give
 *   a = (1−T)(1+C)(1+B),  b = (1−T)(1−C)(1−B),  c = (1−T)(1−C)(1+B),  d = (1−T)(1+C)(1−B),
 * and with h_i = u_{i+1} − u_i, v_i = (x_{i+1} − x_i)/h_i:
 *   out_i = (a·h_i·v_{i−1} + b·h_{i−1}·v_i) / (h_{i−1} + h_i)   (starts segment i)
 *   in_i  = (c·h_i·v_{i−1} + d·h_{i−1}·v_i) / (h_{i−1} + h_i)   (ends segment i−1)
 * On unit knots this is KB 1984 eqs. 8–9: out = ½[a(x_i − x_{i−1}) + b(x_{i+1} − x_i)], in = ½[c(…) + d(…)].
 * (0, 0, 0) is Catmull–Rom (F5); (T, 0, 0) is cardinal with τ = T; C ≠ 0 makes in ≠ out (a C1 break) and C = −1
 * a corner. The non-uniform form is the Python package `splines` 0.3.3 (`KochanekBartels._calculate_tangents`),
 * not KB §4's frame-count adjustment (F10), which only rescales and never changes direction.
 * Source: Kochanek & Bartels, "Interpolating splines with local tension, continuity, and bias control",
 * SIGGRAPH 1984, doi 10.1145/800031.808575.
 * @module
 */
import { checkPerPoint, perPointOption } from './cardinal.ts';
import { type KnotWeights, localTangents, THREE_POINT_ENDS } from './kernel.ts';
import type { TangentProblem, TangentRule, Tangents } from './types.ts';

/**
 * Kochanek–Bartels tangents dP/du (docs/formulas.md F9): `outTangents[i]` starts segment i with coefficients a, b;
 * `inTangents[i]` ends segment i−1 with c, d. The two arrays are always distinct.
 *
 * - `tension`, `continuity`, `bias`: one value per point, each in [−1, 1]. On an open spline the values of points 0
 *   and n−1 are range-checked but do not matter. T = 1 gives zero tangents, T = −1 doubles them; C = −1 (with
 *   T = B = 0) gives the corner in_i = 2h_i·v_{i−1}/(h_{i−1}+h_i), out_i = 2h_{i−1}·v_i/(h_{i−1}+h_i), each along its
 *   own chord; B = 1 takes the direction from the previous chord alone, B = −1 from the next.
 * - Open ends: natural (second derivative zero; the start uses `inTangents[1]`, the finish `outTangents[n−2]`) or
 *   clamped, as {@link catmullRomTangents}; two points give the straight chord.
 * - Closed splines: every knot uses its own T, C, B, with neighbours wrapped.
 * - Accuracy: within a few ulps of the magnitudes of the two terms; at (0, 0, 0) bit-identical to
 *   {@link catmullRomTangents}.
 *
 * @throws RangeError if an array does not hold one value per point or a value is outside [−1, 1], naming it and the
 *   index (e.g. `continuity[2] must be in [-1, 1], got 1.5`), or as {@link catmullRomTangents}.
 * @example
 * const zero = new Float64Array(3);
 * const t = kochanekBartelsTangents(
 *   { dimension: 1, count: 3, points: Float64Array.of(0, 1, 3), knots: Float64Array.of(0, 1, 2), closed: false,
 *     ends: { kind: 'natural' } },
 *   zero, Float64Array.of(0, -1, 0), zero,
 * );
 * [t.inTangents[1], t.outTangents[1]]; // [1, 2]: the two chords, a corner at point 1
 */
export function kochanekBartelsTangents(
  problem: TangentProblem,
  tension: Float64Array,
  continuity: Float64Array,
  bias: Float64Array,
): Tangents {
  const n = problem.count;
  checkPerPoint(tension, 'tension', n, -1, 1);
  checkPerPoint(continuity, 'continuity', n, -1, 1);
  checkPerPoint(bias, 'bias', n, -1, 1);
  const weights: KnotWeights = (i, hPrev, hNext, w) => {
    const t = 1 - tension[i]!;
    const cp = 1 + continuity[i]!;
    const cm = 1 - continuity[i]!;
    const bp = 1 + bias[i]!;
    const bm = 1 - bias[i]!;
    const sum = hPrev + hNext;
    w[0] = (t * cp * bp * hNext) / sum; // a
    w[1] = (t * cm * bm * hPrev) / sum; // b
    w[2] = (t * cm * bp * hNext) / sum; // c
    w[3] = (t * cp * bm * hPrev) / sum; // d
  };
  return localTangents(problem, kochanekBartelsRule, weights, false);
}

/**
 * The `'kochanek-bartels'` rule: {@link kochanekBartelsTangents} with the options `tension`, `continuity` and `bias`,
 * each one number or one per point in [−1, 1] (docs/design.md §5), default 0. At least 2 points open, 3 closed.
 * @throws TypeError / RangeError naming the option and the index, e.g. `tension[3] must be in [-1, 1], got 2`.
 * @example
 * kochanekBartelsRule.tangents(problem, { tension: 0.2, continuity: [0, -1, 0], bias: 0 }).inTangents;
 */
export const kochanekBartelsRule: TangentRule = {
  method: 'kochanek-bartels',
  minPoints: 2,
  minPointsClosed: 3,
  options: ['tension', 'continuity', 'bias'],
  ends: THREE_POINT_ENDS,
  tangents: (problem, options) =>
    kochanekBartelsTangents(
      problem,
      perPointOption(options, 'tension', problem.count, -1, 1),
      perPointOption(options, 'continuity', problem.count, -1, 1),
      perPointOption(options, 'bias', problem.count, -1, 1),
    ),
};
