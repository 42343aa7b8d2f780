/**
 * Non-uniform Catmull–Rom tangents (docs/formulas.md F5), and the three-point kernel shared by the local rules
 * (catmull-rom, cardinal, kochanek-bartels, finite-difference).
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
import { describe } from '../base/validate.ts';
import { fillLocalEnds } from './ends.ts';
import type { TangentProblem, TangentRule, Tangents } from './types.ts';

/**
 * The weights of one knot, written into `w`: `out_i = w[0]·v_{i−1} + w[1]·v_i` and `in_i = w[2]·v_{i−1} + w[3]·v_i`.
 * `hPrev` = h_{i−1} and `hNext` = h_i are the intervals before and after knot `i` (wrapped on closed splines).
 * @internal
 */
export type KnotWeights = (i: number, hPrev: number, hNext: number, w: Float64Array) => void;

/**
 * Checks the shape of a {@link TangentProblem} for a local rule: at least 2 points open and 3 closed, `points` and
 * `knots` of the right lengths, finite strictly increasing knots, and an `ends` kind the local rules support.
 * Coordinates are assumed finite (the caller validates them).
 * @throws RangeError naming the argument, the index and the value.
 * @internal
 */
export function checkLocalProblem(problem: TangentProblem, method: string): void {
  const { dimension: d, count: n, points, knots, closed, ends } = problem;
  const min = closed ? 3 : 2;
  if (!Number.isInteger(d) || d < 1) throw new RangeError(`dimension must be an integer ≥ 1, got ${describe(d)}`);
  if (!Number.isInteger(n) || n < min) {
    const shape = closed ? 'a closed' : 'an open';
    throw new RangeError(`points must hold at least ${min} points for method '${method}' on ${shape} spline, got ${n}`);
  }
  if (points.length !== n * d) throw new RangeError(`points must hold ${n * d} coordinates, got ${points.length}`);
  const m = closed ? n + 1 : n;
  if (knots.length !== m) throw new RangeError(`knots must hold ${m} values, got ${knots.length}`);
  for (let i = 0; i < m; i++) {
    if (!Number.isFinite(knots[i]!)) throw new RangeError(`knots[${i}] must be a finite number, got ${knots[i]}`);
    if (i > 0 && !(knots[i]! > knots[i - 1]!)) {
      throw new RangeError(`knots[${i}] = ${knots[i]} must be greater than knots[${i - 1}] = ${knots[i - 1]}`);
    }
  }
  if (closed) return;
  if (ends.kind === 'clamped') {
    for (const [name, v] of [['start', ends.start] as const, ['end', ends.end] as const]) {
      if (v.length !== d) throw new RangeError(`ends ${name} tangent must have ${d} coordinates, got ${v.length}`);
    }
  } else if (ends.kind !== 'default' && ends.kind !== 'natural') {
    throw new RangeError(`ends '${ends.kind}' is not supported by method '${method}'; use 'natural' or two tangents`);
  }
}

/**
 * The kernel of every local rule: computes `out_i` and `in_i` from the two chord velocities around each knot with
 * the rule's {@link KnotWeights}, at every knot of a closed spline and at the interior knots of an open one, then
 * fills the two open ends with {@link fillLocalEnds} (natural, or clamped to the given tangents).
 * @param c1 true when `in_i = out_i` (only `w[0]`, `w[1]` are read, and both results are the same array).
 * @internal
 */
export function localTangents(problem: TangentProblem, method: string, weights: KnotWeights, c1: boolean): Tangents {
  checkLocalProblem(problem, method);
  const { dimension: d, count: n, points, knots, closed } = problem;
  const outTangents = new Float64Array(n * d);
  const inTangents = c1 ? outTangents : new Float64Array(n * d);
  const w = new Float64Array(4);
  for (let i = closed ? 0 : 1; i < (closed ? n : n - 1); i++) {
    const prev = i === 0 ? n - 1 : i - 1;
    const next = i === n - 1 ? 0 : i + 1;
    const hPrev = i === 0 ? knots[n]! - knots[n - 1]! : knots[i]! - knots[i - 1]!;
    const hNext = knots[i + 1]! - knots[i]!;
    weights(i, hPrev, hNext, w);
    for (let k = 0; k < d; k++) {
      const x = points[i * d + k]!;
      const vPrev = (x - points[prev * d + k]!) / hPrev;
      const vNext = (points[next * d + k]! - x) / hNext;
      outTangents[i * d + k] = w[0]! * vPrev + w[1]! * vNext;
      if (!c1) inTangents[i * d + k] = w[2]! * vPrev + w[3]! * vNext;
    }
  }
  if (!closed) fillLocalEnds(problem, inTangents, outTangents);
  return { inTangents, outTangents };
}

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
  return localTangents(problem, 'catmull-rom', catmullRomWeights, true);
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
  ends: ['default', 'natural', 'clamped'],
  tangents: (problem) => catmullRomTangents(problem),
};
