/**
 * The `natural` tangent rule: the C2 cubic spline (formulas.md F11), equal to SciPy 1.17 `CubicSpline`.
 *
 * With h_i = u_{i+1} − u_i and chord slopes δ_i = (x_{i+1} − x_i)/h_i, C2 continuity at an interior knot i is
 *   h_i·m_{i−1} + 2(h_{i−1} + h_i)·m_i + h_{i−1}·m_{i+1} = 3(h_i·δ_{i−1} + h_{i−1}·δ_i),
 * a tridiagonal system solved once for all coordinates by `math/tridiagonal.ts`. End rows (open splines):
 * - natural (x″ = 0; also the default): 2h₀·m₀ + h₀·m₁ = 3(x₁ − x₀), h·m_{n−2} + 2h·m_{n−1} = 3(x_{n−1} − x_{n−2});
 * - clamped: m₀ and m_{n−1} given;
 * - not-a-knot (x‴ continuous at knots 1 and n−2), with d = u₂ − u₀:
 *   h₁·m₀ + d·m₁ = ((h₀ + 2d)·h₁·δ₀ + h₀²·δ₁)/d, mirrored at the end. As in SciPy, two points give the straight
 *   line (m = δ₀) and three points give the parabola through them (m₀ + m₁ = 2δ₀, m₁ + m₂ = 2δ₁).
 * Closed splines are periodic: the same row for every knot with indices mod n (h_{−1} = u_n − u_{n−1}, δ_{−1} the
 * chord from point n−1 back to point 0), a cyclic tridiagonal system. This equals SciPy's `bc_type='periodic'` on
 * the points with point 0 appended at knot u_n, including SciPy's 3-sample case (our n = 2).
 * @see scipy/interpolate/_cubic.py `CubicSpline.__init__` (SciPy 1.17.1); de Boor, *A Practical Guide to Splines*,
 *   ch. IV. Note: python `splines` 0.3.3 `Natural` has a wrong start row on non-uniform grids; SciPy is the truth.
 * @module
 */

import { oneOf } from '../base/validate.ts';
import { solveCyclicTridiagonal, solveTridiagonal } from '../math/tridiagonal.ts';
import { chords } from './ends.ts';
import type { ResolvedEnds, TangentProblem, TangentRule, Tangents } from './types.ts';

const NATURAL_ENDS: readonly ResolvedEnds['kind'][] = ['default', 'natural', 'clamped', 'not-a-knot'];

/**
 * Computes the C2 spline's tangents dP/du (per unit of the knot parameter), coordinate by coordinate.
 *
 * Formula: the tridiagonal system in this module's header (formulas.md F11). Ends: `'default'` and `'natural'` give
 * x″ = 0, `'clamped'` the given vectors, `'not-a-knot'` SciPy's not-a-knot; `closed` gives periodic ends.
 *
 * @param problem n ≥ 2 points (open or closed), strictly increasing knots (n, or n + 1 when closed), any dimension.
 * @returns C1 tangents: `inTangents` and `outTangents` are the same `Float64Array` of n·dimension values.
 * @throws RangeError for fewer than 2 points or an end kind other than the four above.
 * Degenerate input: two points give the straight chord (any open end but clamped); a closed pair gives the C2 loop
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
  const { dimension: d, count: n, closed, ends } = problem;
  if (n < 2) throw new RangeError(`points must hold at least 2 points for method 'natural', got ${n}`);
  if (!closed) oneOf(ends.kind, "ends for method 'natural'", NATURAL_ENDS);
  const segments = closed ? n : n - 1;
  const { h, slope } = chords(problem);
  const lower = new Float64Array(n);
  const diag = new Float64Array(n);
  const upper = new Float64Array(n);
  const m = new Float64Array(n * d); // right-hand sides, then the solution in place
  for (let i = closed ? 0 : 1; i < segments; i++) {
    const prev = (i - 1 + segments) % segments;
    const hp = h[prev]!;
    const hi = h[i]!;
    lower[i] = hi;
    diag[i] = 2 * (hp + hi);
    upper[i] = hp;
    for (let k = 0; k < d; k++) m[i * d + k] = 3 * (hi * slope[prev * d + k]! + hp * slope[i * d + k]!);
  }
  if (closed) {
    solveCyclicTridiagonal(m, lower, diag, upper, m, d);
  } else {
    openEndRows(problem, h, slope, lower, diag, upper, m);
    solveTridiagonal(m, lower, diag, upper, m, d);
  }
  return { inTangents: m, outTangents: m };
}

/** Writes rows 0 and n−1 of the open system (SciPy's `bc_type` handling, including its n = 2 and n = 3 cases). */
function openEndRows(
  problem: TangentProblem,
  h: Float64Array,
  slope: Float64Array,
  lower: Float64Array,
  diag: Float64Array,
  upper: Float64Array,
  rhs: Float64Array,
): void {
  const { dimension: d, count: n, points, ends } = problem;
  const e = n - 1;
  const kind = ends.kind;
  if (kind === 'clamped' || (kind === 'not-a-knot' && n === 2)) {
    diag[0] = diag[e] = 1;
    upper[0] = lower[e] = 0;
    for (let k = 0; k < d; k++) {
      rhs[k] = ends.kind === 'clamped' ? ends.start[k]! : slope[k]!;
      rhs[e * d + k] = ends.kind === 'clamped' ? ends.end[k]! : slope[k]!;
    }
  } else if (kind === 'not-a-knot' && n === 3) {
    diag[0] = upper[0] = lower[e] = diag[e] = 1;
    for (let k = 0; k < d; k++) {
      rhs[k] = 2 * slope[k]!;
      rhs[e * d + k] = 2 * slope[d + k]!;
    }
  } else if (kind === 'not-a-knot') {
    const h0 = h[0]!;
    const h1 = h[1]!;
    const ds = h0 + h1;
    const hl = h[e - 1]!;
    const hm = h[e - 2]!;
    const de = hm + hl;
    diag[0] = h1;
    upper[0] = ds;
    diag[e] = hm;
    lower[e] = de;
    for (let k = 0; k < d; k++) {
      rhs[k] = ((h0 + 2 * ds) * h1 * slope[k]! + h0 * h0 * slope[d + k]!) / ds;
      rhs[e * d + k] = (hl * hl * slope[(e - 2) * d + k]! + (2 * de + hl) * hm * slope[(e - 1) * d + k]!) / de;
    }
  } else {
    const h0 = h[0]!;
    const hl = h[e - 1]!;
    diag[0] = 2 * h0;
    upper[0] = h0;
    diag[e] = 2 * hl;
    lower[e] = hl;
    for (let k = 0; k < d; k++) {
      rhs[k] = 3 * (points[d + k]! - points[k]!);
      rhs[e * d + k] = 3 * (points[e * d + k]! - points[(e - 1) * d + k]!);
    }
  }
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
