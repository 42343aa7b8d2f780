/**
 * The open ends shared by every tangent rule but natural (catmull-rom, cardinal, kochanek-bartels, finite-difference,
 * akima, monotone), run by `kernel.ts` after the interior tangents.
 * @module
 */
import type { TangentProblem } from './types.ts';

/**
 * Writes the "natural" end tangent: the tangent at one end of a single segment that makes the second derivative
 * vanish there, given the tangent at the segment's other end.
 *
 * m_end = 3·(x_far − x_end)/(2·h) − m_far/2 at the start (docs/formulas.md F11, splines `_natural_tangent`); at the
 * finish, x_far and x_end swap roles and the sign of the chord flips: m_end = 3·(x_end − x_far)/(2·h) − m_far/2.
 *
 * @param atStart true for the first knot (segment 0), false for the last knot (segment n−2).
 * @param out destination array, written at the end knot (0 or n−1).
 * @param farTangent the array holding the other end's tangent, read at the far knot (1 or n−2).
 */
export function writeNaturalEnd(
  problem: TangentProblem,
  atStart: boolean,
  out: Float64Array,
  farTangent: Float64Array,
): void {
  const { dimension: d, count: n, points, knots } = problem;
  const end = atStart ? 0 : n - 1;
  const far = atStart ? 1 : n - 2;
  const h = atStart ? knots[1]! - knots[0]! : knots[n - 1]! - knots[n - 2]!;
  for (let k = 0; k < d; k++) {
    const chord = atStart ? points[far * d + k]! - points[end * d + k]! : points[end * d + k]! - points[far * d + k]!;
    out[end * d + k] = (3 * chord) / (2 * h) - farTangent[far * d + k]! / 2;
  }
}

/**
 * Fills the two end tangents of an open spline from `problem.ends`, after the interior ones are known.
 * - `'clamped'`: the given vectors.
 * - Two points (any other kind): both ends are natural at once, which gives the straight chord: m = (x₁ − x₀)/h.
 * - `'default'`: `ownDefault()` when the rule has its own default ends (monotone's shape-preserving slopes, Akima's
 *   padding), else as `'natural'`.
 * - `'natural'`: {@link writeNaturalEnd} on both ends.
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
