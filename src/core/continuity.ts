/**
 * Continuity at a join: classifying it (G0, G1, C1, C2) and enforcing it. Terms as in the TechNote and
 * docs/design.md §3: G0 positions meet; G1 tangent directions agree; C1 tangents are equal; C2 second derivatives too.
 * @module
 */

import { nextIndex, previousIndex } from '../base/cyclic.ts';
import { describe } from '../base/validate.ts';
import { sumSquaresNorm } from '../math/vector.ts';
import { evaluateSegment, type SplineData } from './spline-data.ts';

/** A continuity class, strongest last: `'G0' < 'G1' < 'C1' < 'C2'`. */
export type Continuity = 'G0' | 'G1' | 'C1' | 'C2';

/** The continuity classes, weakest first. */
export const CONTINUITIES: readonly Continuity[] = ['G0', 'G1', 'C1', 'C2'];

/**
 * Default relative tolerance of `HermiteSpline.continuityAt`: 1e-9 leaves room for the rounding of tangents computed by a
 * solve (≈ 1e-15 relative per operation, amplified by the condition of the tridiagonal system) while still catching
 * any join a person could see.
 */
export const DEFAULT_CONTINUITY_TOLERANCE = 1e-9;

/** Checks that knot `i` is a join: interior on an open spline, any knot on a closed one. */
export function checkJoinIndex(data: SplineData, i: unknown, name = 'i'): number {
  const lo = data.closed ? 0 : 1;
  const hi = data.closed ? data.count - 1 : data.count - 2;
  if (typeof i !== 'number' || !Number.isInteger(i))
    throw new TypeError(`${name} must be an integer knot index, got ${describe(i)}`);
  if (i < lo || i > hi) {
    const why = data.closed ? '' : ' (the two end knots of an open spline are not joins)';
    throw new RangeError(`${name} must be a join in [${lo}, ${hi}]${why}, got ${i}`);
  }
  return i;
}

/**
 * Classifies the join at knot `i`, comparing the one-sided derivatives of segments i−1 (at its end) and i.
 * - C1 when |in − out| ≤ tolerance·max(|in|, |out|) (two zero tangents count as equal);
 * - C2 when also |x″₋ − x″₊| ≤ tolerance·max(|x″₋|, |x″₊|, |out|/h_min), the last term a scale floor so that
 *   second derivatives that both vanish, up to rounding, count as equal;
 * - G1 when both tangents are non-zero and |in/|in| − out/|out|| ≤ tolerance (same direction, any lengths);
 * - G0 otherwise (a corner, or a cusp where one tangent is zero).
 * The tolerance is relative and dimensionless, so the result is the same at any coordinate scale.
 */
export function classifyJoin(data: SplineData, i: number, tolerance = DEFAULT_CONTINUITY_TOLERANCE): Continuity {
  const { dimension: d, inTangents, outTangents, knots, count } = data;
  const o = i * d;
  const a = sumSquaresNorm(inTangents, o, d);
  const b = sumSquaresNorm(outTangents, o, d);
  let diff = 0;
  for (let k = 0; k < d; k++) diff += (inTangents[o + k]! - outTangents[o + k]!) ** 2;
  if (Math.sqrt(diff) <= tolerance * Math.max(a, b)) {
    const left = previousIndex(i, count);
    const hl = knots[left + 1]! - knots[left]!;
    const hr = knots[i + 1]! - knots[i]!;
    const l = new Float64Array(d);
    const r = new Float64Array(d);
    evaluateSegment(data, left, 1, 2, l);
    evaluateSegment(data, i, 0, 2, r);
    let d2 = 0;
    for (let k = 0; k < d; k++) d2 += (l[k]! - r[k]!) ** 2;
    const scale = Math.max(sumSquaresNorm(l, 0, d), sumSquaresNorm(r, 0, d), b / Math.min(hl, hr));
    return Math.sqrt(d2) <= tolerance * scale ? 'C2' : 'C1';
  }
  if (a === 0 || b === 0) return 'G0';
  let dir = 0;
  for (let k = 0; k < d; k++) dir += (inTangents[o + k]! / a - outTangents[o + k]! / b) ** 2;
  return Math.sqrt(dir) <= tolerance ? 'G1' : 'G0';
}

/**
 * Returns new tangent arrays with the join at knot `i` raised to `kind`:
 * - `'G0'`: unchanged (every join already meets in position);
 * - `'G1'`: the in-tangent is turned onto the out-tangent's direction, keeping both lengths: in ← |in|·out/|out|.
 *   This is the TechNote's α: the in-tangent is α times the out-tangent, α = |in|/|out| > 0. If either tangent is
 *   zero there is no direction to align, and the tangents are returned unchanged;
 * - `'C1'`: in ← out (the out-tangent, which starts segment i, is the one kept);
 * - `'C2'`: one tangent m = in = out is re-solved from the neighbours so that the second derivatives match:
 *   2(h_{i−1} + h_i)·m = 3(h_i·δ_{i−1} + h_{i−1}·δ_i) − h_i·out_{i−1} − h_{i−1}·in_{i+1}, with δ the chord velocities
 *   (the row of the natural-spline system, docs/formulas.md F11). Only knot i changes.
 */
export function enforceJoin(
  data: SplineData,
  i: number,
  kind: Continuity,
): { inTangents: Float64Array; outTangents: Float64Array } {
  const { dimension: d, points, knots, count } = data;
  const inTangents = data.inTangents.slice();
  const outTangents = data.outTangents.slice();
  const o = i * d;
  if (kind === 'G1') {
    const a = sumSquaresNorm(inTangents, o, d);
    const b = sumSquaresNorm(outTangents, o, d);
    if (a > 0 && b > 0) for (let k = 0; k < d; k++) inTangents[o + k] = (a / b) * outTangents[o + k]!;
  } else if (kind === 'C1') {
    for (let k = 0; k < d; k++) inTangents[o + k] = outTangents[o + k]!;
  } else if (kind === 'C2') {
    const prev = previousIndex(i, count);
    const next = nextIndex(i, count);
    const hl = knots[prev + 1]! - knots[prev]!;
    const hr = knots[i + 1]! - knots[i]!;
    for (let k = 0; k < d; k++) {
      const dl = (points[o + k]! - points[prev * d + k]!) / hl;
      const dr = (points[next * d + k]! - points[o + k]!) / hr;
      const m =
        (3 * (hr * dl + hl * dr) - hr * outTangents[prev * d + k]! - hl * inTangents[next * d + k]!) / (2 * (hl + hr));
      inTangents[o + k] = outTangents[o + k] = m;
    }
  }
  return { inTangents, outTangents };
}
