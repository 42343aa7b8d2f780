/**
 * The `natural` tangent rule: the C2 cubic spline (docs/formulas.md F11), equal to SciPy 1.17 `CubicSpline`.
 *
 * With h_i = u_{i+1} − u_i and chord slopes δ_i = (x_{i+1} − x_i)/h_i, C2 continuity at an interior knot i is
 *   h_i·m_{i−1} + 2(h_{i−1} + h_i)·m_i + h_{i−1}·m_{i+1} = 3(h_i·δ_{i−1} + h_{i−1}·δ_i),
 * a tridiagonal system solved once for all coordinates by `math/tridiagonal.ts`. End rows (open splines), one
 * condition per end as SciPy's `bc_type=(start, end)` (`ends.ts` `writeEndRow`):
 * - natural (x″ = 0; also the default): 2h₀·m₀ + h₀·m₁ = 3(x₁ − x₀), h·m_{n−2} + 2h·m_{n−1} = 3(x_{n−1} − x_{n−2});
 * - second derivative s (`{ derivative: 2, value: s }`, SciPy `(2, s)`): the natural row with − ½·s·h₀² on the
 *   right at the start and + ½·s·h² at the end;
 * - clamped (a tangent vector or `{ derivative: 1, value }`, SciPy `(1, a)`): m₀ (or m_{n−1}) given;
 * - not-a-knot (x‴ continuous at knots 1 and n−2), with d = u₂ − u₀:
 *   h₁·m₀ + d·m₁ = ((h₀ + 2d)·h₁·δ₀ + h₀²·δ₁)/d, mirrored at the end. As in SciPy, a not-a-knot end of two points
 *   is m = δ₀, and three points with not-a-knot at both ends give the parabola through them (m₀ + m₁ = 2δ₀,
 *   m₁ + m₂ = 2δ₁).
 * Closed splines are periodic: the same row for every knot with indices mod n (h_{−1} = u_n − u_{n−1}, δ_{−1} the
 * chord from point n−1 back to point 0), a cyclic tridiagonal system. This equals SciPy's `bc_type='periodic'` on
 * the points with point 0 appended at knot u_n, including SciPy's 3-sample case (our n = 2).
 * @see scipy/interpolate/_cubic.py `CubicSpline.__init__` (SciPy 1.17.1); de Boor, *A Practical Guide to Splines*,
 *   ch. IV. Note: python `splines` 0.3.3 `Natural` has a wrong start row on non-uniform grids; SciPy is the truth.
 * @module
 */

import { solveCyclicTridiagonal, solveTridiagonal } from '../math/tridiagonal.ts';
import { endConditions, writeEndRow } from './ends.ts';
import { checkProblem, chords, eachInteriorKnot } from './kernel.ts';
import type { EndCondition, ResolvedEnds, TangentProblem, TangentRule, Tangents } from './types.ts';

const NATURAL_ENDS: readonly ResolvedEnds['kind'][] = ['default', 'natural', 'clamped', 'not-a-knot'];

/**
 * Computes the C2 spline's tangents dP/du (per unit of the knot parameter), coordinate by coordinate.
 *
 * Formula: the tridiagonal system in this module's header (docs/formulas.md F11). Ends: `'default'` and `'natural'` give
 * x″ = 0, `'clamped'` the given vectors, `'not-a-knot'` SciPy's not-a-knot, `'per-end'` one of these or a given
 * second derivative at each end (SciPy's `bc_type=(start, end)`); `closed` gives periodic ends.
 *
 * @param problem n ≥ 2 points (open or closed), strictly increasing knots (n, or n + 1 when closed), any dimension.
 * @returns C1 tangents: `inTangents` and `outTangents` are the same `Float64Array` of n·dimension values.
 * @throws RangeError for fewer than 2 points, wrong array lengths, non-increasing knots or an end kind other than the
 *   five above (`kernel.ts` `checkProblem`).
 * Degenerate input: two points give the straight chord when neither end gives a derivative; a closed pair gives the C2 loop
 * m = (h₀δ₁ + h₁δ₀)/(h₀ + h₁) at both knots. Coincident points are fine (the knots, not the points, must differ).
 * Cost O(n·dimension); the system is strictly diagonally dominant (natural, clamped, periodic) or has positive
 * pivots (not-a-knot). Against exact rational solves (spacing ratios ≤ 60) the error was ≤ 2e-15 relative, ≤ 7e-14
 * for not-a-knot; SciPy itself is off by up to 1e-13 on periodic ends (its condensed solve), so compare at 1e-12.
 * @example
 * const knots = Float64Array.of(0, 1, 3);
 * const points = Float64Array.of(0, 1, 0); // one coordinate
 * naturalTangents({ dimension: 1, count: 3, points, knots, closed: false, ends: { kind: 'natural' } }).outTangents;
 * // Float64Array [1.25, 0.5, -1], as scipy.interpolate.CubicSpline([0, 1, 3], [0, 1, 0], bc_type='natural')
 */
export function naturalTangents(problem: TangentProblem): Tangents {
  checkProblem(problem, naturalRule);
  const { dimension: d, count: n, closed } = problem;
  const { h, slope } = chords(problem);
  const lower = new Float64Array(n);
  const diag = new Float64Array(n);
  const upper = new Float64Array(n);
  const m = new Float64Array(n * d); // right-hand sides, then the solution in place
  eachInteriorKnot(problem, (i, prev) => {
    const hp = h[prev]!;
    const hi = h[i]!;
    lower[i] = hi;
    diag[i] = 2 * (hp + hi);
    upper[i] = hp;
    for (let k = 0; k < d; k++) m[i * d + k] = 3 * (hi * slope[prev * d + k]! + hp * slope[i * d + k]!);
  });
  if (closed) {
    solveCyclicTridiagonal(m, lower, diag, upper, m, d);
  } else {
    openEndRows(problem, h, slope, lower, diag, upper, m);
    solveTridiagonal(m, lower, diag, upper, m, d);
  }
  return { inTangents: m, outTangents: m };
}

/**
 * Writes rows 0 and n−1 of the open system (SciPy's `bc_type` handling per end, including its n = 2 and n = 3
 * cases): with two points a not-a-knot end becomes m = δ₀ (SciPy's `(1, slope[0])`); with three points and
 * not-a-knot at both ends, the parabola through them.
 */
function openEndRows(
  problem: TangentProblem,
  h: Float64Array,
  slope: Float64Array,
  lower: Float64Array,
  diag: Float64Array,
  upper: Float64Array,
  rhs: Float64Array,
): void {
  const { dimension: d, count: n } = problem;
  const e = n - 1;
  let [start, end] = endConditions(problem.ends);
  if (n === 3 && start.kind === 'not-a-knot' && end.kind === 'not-a-knot') {
    diag[0] = upper[0] = lower[e] = diag[e] = 1;
    for (let k = 0; k < d; k++) {
      rhs[k] = 2 * slope[k]!;
      rhs[e * d + k] = 2 * slope[d + k]!;
    }
    return;
  }
  if (n === 2) {
    const chord: EndCondition = { kind: 'derivative', order: 1, value: slope.subarray(0, d) };
    if (start.kind === 'not-a-knot') start = chord;
    if (end.kind === 'not-a-knot') end = chord;
  }
  writeEndRow(problem, true, start, h, slope, lower, diag, upper, rhs);
  writeEndRow(problem, false, end, h, slope, lower, diag, upper, rhs);
}

/**
 * The `natural` rule for `HermiteSpline.interpolate`: C2 tangents by {@link naturalTangents}. No extra options.
 * minPoints 2 (two points give the chord, as SciPy); minPointsClosed 2: a closed pair is a non-singular periodic
 * system (matrix (h₀ + h₁)·[2 1; 1 2]) and SciPy accepts it as 3 periodic samples. One closed point would be a
 * constant, not a curve.
 * @example
 * naturalRule.tangents(problem, {}); // same as naturalTangents(problem)
 */
export const naturalRule: TangentRule = {
  method: 'natural',
  minPoints: 2,
  minPointsClosed: 2,
  options: [],
  ends: NATURAL_ENDS,
  tangents: (problem) => naturalTangents(problem),
};
