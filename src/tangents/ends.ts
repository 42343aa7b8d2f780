/**
 * The open ends: those shared by every tangent rule but natural (catmull-rom, cardinal, kochanek-bartels,
 * finite-difference, akima, monotone), run by `kernel.ts` after the interior tangents, and the end rows of the natural
 * rule's C2 system (SciPy's `bc_type` per end, docs/formulas.md F11).
 * @module
 */
import { solveTridiagonal } from '../math/tridiagonal.ts';
import type { EndCondition, ResolvedEnds, TangentProblem } from './types.ts';

const NATURAL: EndCondition = { kind: 'natural' };
const NOT_A_KNOT: EndCondition = { kind: 'not-a-knot' };

/**
 * The condition at each end of parsed `ends` (open splines): `'default'` and `'natural'` give x″ = 0 at both ends,
 * `'clamped'` the two given first derivatives, `'not-a-knot'` not-a-knot at both, `'per-end'` its own two.
 */
export function endConditions(ends: ResolvedEnds): readonly [EndCondition, EndCondition] {
  switch (ends.kind) {
    case 'per-end':
      return [ends.start, ends.end];
    case 'clamped':
      return [
        { kind: 'derivative', order: 1, value: ends.start },
        { kind: 'derivative', order: 1, value: ends.end },
      ];
    case 'not-a-knot':
      return [NOT_A_KNOT, NOT_A_KNOT];
    default:
      return [NATURAL, NATURAL];
  }
}

/**
 * Writes row 0 (`atStart`) or row n−1 of the open C2 system for one end condition, exactly as SciPy 1.17
 * `CubicSpline.__init__` does (docs/formulas.md F11), with h_i the knot intervals and δ_i the chord slopes:
 * - first derivative a: m₀ = a;
 * - second derivative s (natural: s = 0): 2h₀·m₀ + h₀·m₁ = 3(x₁ − x₀) − ½·s·h₀² at the start,
 *   h·m_{n−2} + 2h·m_{n−1} = 3(x_{n−1} − x_{n−2}) + ½·s·h² at the end (h = h_{n−2});
 * - not-a-knot (x‴ continuous at knot 1), d = h₀ + h₁: h₁·m₀ + d·m₁ = ((h₀ + 2d)·h₁·δ₀ + h₀²·δ₁)/d, mirrored at the
 *   end. Needs n ≥ 3; the caller replaces it by m = δ₀ when n = 2 and handles SciPy's n = 3 parabola.
 */
export function writeEndRow(
  problem: TangentProblem,
  atStart: boolean,
  c: EndCondition,
  h: Float64Array,
  slope: Float64Array,
  lower: Float64Array,
  diag: Float64Array,
  upper: Float64Array,
  rhs: Float64Array,
): void {
  const { dimension: d, count: n, points } = problem;
  const e = n - 1;
  const row = atStart ? 0 : e;
  // The off-diagonal entry of the row: upper[0] at the start, lower[n−1] at the end.
  const off = atStart ? upper : lower;
  if (c.kind === 'derivative' && c.order === 1) {
    diag[row] = 1;
    off[row] = 0;
    for (let k = 0; k < d; k++) rhs[row * d + k] = c.value[k]!;
  } else if (c.kind === 'not-a-knot') {
    if (atStart) {
      const h0 = h[0]!;
      const h1 = h[1]!;
      const ds = h0 + h1;
      diag[0] = h1;
      upper[0] = ds;
      for (let k = 0; k < d; k++) rhs[k] = ((h0 + 2 * ds) * h1 * slope[k]! + h0 * h0 * slope[d + k]!) / ds;
    } else {
      const hl = h[e - 1]!;
      const hm = h[e - 2]!;
      const de = hm + hl;
      diag[e] = hm;
      lower[e] = de;
      for (let k = 0; k < d; k++) {
        rhs[e * d + k] = (hl * hl * slope[(e - 2) * d + k]! + (2 * de + hl) * hm * slope[(e - 1) * d + k]!) / de;
      }
    }
  } else {
    const hs = h[atStart ? 0 : e - 1]!;
    diag[row] = 2 * hs;
    off[row] = hs;
    const a = atStart ? 0 : e - 1;
    for (let k = 0; k < d; k++) {
      const chord = 3 * (points[(a + 1) * d + k]! - points[a * d + k]!);
      if (c.kind === 'natural') rhs[row * d + k] = chord;
      else rhs[row * d + k] = (atStart ? -0.5 : 0.5) * c.value[k]! * (hs * hs) + chord;
    }
  }
}

/**
 * Writes the "natural" end tangent: the tangent at one end of a single segment that makes the second derivative
 * vanish there (or equal a given `second`), given the tangent at the segment's other end.
 *
 * m_end = 3·(x_far − x_end)/(2·h) − m_far/2 at the start (docs/formulas.md F11, splines `_natural_tangent`); at the
 * finish, x_far and x_end swap roles and the sign of the chord flips: m_end = 3·(x_end − x_far)/(2·h) − m_far/2.
 * With a second derivative s at that end (x″(0) = 6(x₁ − x₀)/h² − (4m₀ + 2m₁)/h on the segment), the start gets
 * − s·h/4 and the finish + s·h/4.
 *
 * @param atStart true for the first knot (segment 0), false for the last knot (segment n−2).
 * @param out destination array, written at the end knot (0 or n−1).
 * @param farTangent the array holding the other end's tangent, read at the far knot (1 or n−2).
 * @param second the second derivative at the end, per unit of u (default: none, x″ = 0).
 */
export function writeNaturalEnd(
  problem: TangentProblem,
  atStart: boolean,
  out: Float64Array,
  farTangent: Float64Array,
  second?: Float64Array,
): void {
  const { dimension: d, count: n, points, knots } = problem;
  const end = atStart ? 0 : n - 1;
  const far = atStart ? 1 : n - 2;
  const h = atStart ? knots[1]! - knots[0]! : knots[n - 1]! - knots[n - 2]!;
  for (let k = 0; k < d; k++) {
    const chord = atStart ? points[far * d + k]! - points[end * d + k]! : points[end * d + k]! - points[far * d + k]!;
    const m = (3 * chord) / (2 * h) - farTangent[far * d + k]! / 2;
    out[end * d + k] = second === undefined ? m : m + (atStart ? -0.25 : 0.25) * second[k]! * h;
  }
}

/**
 * The end tangent at one end from its condition (`'per-end'` ends of a local rule, n ≥ 3): the given first
 * derivative, or {@link writeNaturalEnd} with x″ = 0 or the given second derivative. `'not-a-knot'` never reaches
 * here (`kernel.ts` `checkProblem` rejects it for the local rules).
 */
function writeLocalEnd(
  problem: TangentProblem,
  atStart: boolean,
  c: EndCondition,
  out: Float64Array,
  farTangent: Float64Array,
): void {
  if (c.kind === 'derivative' && c.order === 1) {
    out.set(c.value, atStart ? 0 : (problem.count - 1) * problem.dimension);
  } else {
    writeNaturalEnd(problem, atStart, out, farTangent, c.kind === 'derivative' ? c.value : undefined);
  }
}

/**
 * The one segment of a two-point spline from its two end conditions: the 2 × 2 system of {@link writeEndRow}
 * (the conditions couple; natural at both ends gives the chord), into `out` (2·dimension values).
 */
function solveOnePiece(problem: TangentProblem, ends: readonly [EndCondition, EndCondition], out: Float64Array) {
  const d = problem.dimension;
  const h = Float64Array.of(problem.knots[1]! - problem.knots[0]!);
  const slope = new Float64Array(d);
  for (let k = 0; k < d; k++) slope[k] = (problem.points[d + k]! - problem.points[k]!) / h[0]!;
  const lower = new Float64Array(2);
  const diag = new Float64Array(2);
  const upper = new Float64Array(2);
  writeEndRow(problem, true, ends[0], h, slope, lower, diag, upper, out);
  writeEndRow(problem, false, ends[1], h, slope, lower, diag, upper, out);
  solveTridiagonal(out, lower, diag, upper, out, d);
}

/**
 * Fills the two end tangents of an open spline from `problem.ends`, after the interior ones are known.
 * - `'clamped'`: the given vectors.
 * - Two points (any other kind): both ends are natural at once, which gives the straight chord: m = (x₁ − x₀)/h.
 * - `'default'`: `ownDefault()` when the rule has its own default ends (monotone's shape-preserving slopes, Akima's
 *   padding), else as `'natural'`.
 * - `'natural'`: {@link writeNaturalEnd} on both ends.
 * - `'per-end'`: each end by its condition (a first derivative, x″ = 0 or a given x″); two points solve the 2 × 2
 *   system of the two conditions.
 * `inTangents` and `outTangents` may be the same array (C1 rules). The kind was checked against the rule
 * (`kernel.ts` `checkProblem`): `'not-a-knot'`, which only the natural rule supports, never reaches here.
 */
export function fillLocalEnds(
  problem: TangentProblem,
  inTangents: Float64Array,
  outTangents: Float64Array,
  ownDefault?: () => void,
): void {
  const { dimension: d, count: n, points, knots, ends } = problem;
  const last = (n - 1) * d;
  // Phantom-point ends are the rule's own formula at the end knots, written by `kernel.ts` `localTangents`.
  if (ends.kind === 'reflect' || ends.kind === 'duplicate') return;
  if (ends.kind === 'per-end') {
    const both = endConditions(ends);
    if (n === 2) {
      solveOnePiece(problem, both, outTangents);
    } else {
      writeLocalEnd(problem, true, both[0], outTangents, inTangents);
      writeLocalEnd(problem, false, both[1], inTangents, outTangents);
    }
    for (let k = 0; k < d; k++) {
      inTangents[k] = outTangents[k]!;
      inTangents[last + k] = outTangents[last + k] = n === 2 ? outTangents[last + k]! : inTangents[last + k]!;
    }
    return;
  }
  if (ends.kind === 'clamped') {
    for (let k = 0; k < d; k++) {
      inTangents[k] = outTangents[k] = ends.start[k]!;
      inTangents[last + k] = outTangents[last + k] = ends.end[k]!;
    }
    return;
  }
  if (n === 2) {
    const h = knots[1]! - knots[0]!;
    for (let k = 0; k < d; k++) {
      const v = (points[d + k]! - points[k]!) / h;
      inTangents[k] = outTangents[k] = inTangents[d + k] = outTangents[d + k] = v;
    }
    return;
  }
  if (ends.kind === 'default' && ownDefault !== undefined) {
    ownDefault();
    return;
  }
  // The start's far end is the in-tangent of knot 1; the finish's far end is the out-tangent of knot n−2.
  writeNaturalEnd(problem, true, outTangents, inTangents);
  writeNaturalEnd(problem, false, inTangents, outTangents);
  for (let k = 0; k < d; k++) {
    inTangents[k] = outTangents[k]!;
    outTangents[last + k] = inTangents[last + k]!;
  }
}
