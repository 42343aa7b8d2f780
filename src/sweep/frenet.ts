/**
 * Frenet frames along a 3-D spline, for comparison with rotation-minimizing frames and for teaching: T = P′/|P′|,
 * B = P′ × P″/|P′ × P″|, N = B × T, with documented limits where they are undefined.
 * @see do Carmo, *Differential Geometry of Curves and Surfaces*, §1-5 (the Frenet trihedron).
 * @module
 */

import { evaluateSegment, type Location, locate, type SplineData, segmentJet } from '../core/spline-data.ts';
import type { SplineHandle } from '../core/spline-handle.ts';
import { cross3, dot3, leastAlignedNormal, norm3, normalize3 } from '../math/vector.ts';
import { completeFrames, type Frames, readParameters, readSpline } from './frames.ts';
import { firstDirection, reflectStep } from './transport.ts';
import { coefficientScale, DERIVATIVE_NOISE } from './vector.ts';

/**
 * Below this sine of the angle between the tangent-giving derivative and the next one, their cross product is
 * treated as zero: its direction carries a relative error of about ε/sine, so 10⁻⁹ keeps a used binormal within
 * ≈ 2·10⁻⁷ rad of exact, and smaller sines are resolved by the next derivative order instead (an inflection).
 */
export const FRENET_PARALLEL = 1e-9;

const jet = new Float64Array(9);
const crossScratch = new Float64Array(3);
const inflection = new Float64Array(3);

/**
 * The Frenet tangent and binormal of segment s at local t (one-sided: the left limit when `left`), into T[o..] and
 * B[o..]. Returns 2 when both are defined, 1 when only T is (locally straight), 0 when neither (a constant segment).
 */
function frenetAt(data: SplineData, s: number, t: number, left: boolean, T: Float64Array, B: Float64Array, o: number) {
  segmentJet(data, s, t, jet);
  const noise = DERIVATIVE_NOISE * coefficientScale(data, s);
  const norms = [norm3(jet, 0), norm3(jet, 3), norm3(jet, 6)];
  let a = 0;
  while (a < 3 && !(norms[a]! > noise)) a++;
  if (a === 3) return 0;
  const signA = left && a === 1 ? -1 : 1;
  for (let k = 0; k < 3; k++) T[o + k] = (signA * jet[3 * a + k]!) / norms[a]!;
  for (let b = a + 1; b < 3; b++) {
    if (!(norms[b]! > noise)) continue;
    cross3(crossScratch, 0, jet, 3 * a, jet, 3 * b);
    const perp = norm3(crossScratch, 0) / norms[a]!;
    if (!(perp > Math.max(FRENET_PARALLEL * norms[b]!, noise))) continue;
    let sign = 1;
    if (a === 0 && b === 2) {
      // An inflection (P″ ∥ P′): P′ × P″ ≈ δ·(P′ × P‴) at offset δ from it. Take the side that P″'s normal part
      // shows when it is above the noise, else the one-sided limit of the evaluation (right, or left at the end).
      cross3(inflection, 0, jet, 0, jet, 3);
      if (norm3(inflection, 0) / norms[0]! > noise) sign = Math.sign(dot3(inflection, 0, crossScratch, 0)) || 1;
      else if (left) sign = -1;
    }
    for (let k = 0; k < 3; k++) B[o + k] = sign * crossScratch[k]!;
    // B ⊥ T exactly, up to rounding: remove the along-T part left by rounding, then normalize.
    const along = dot3(B, o, T, o);
    for (let k = 0; k < 3; k++) B[o + k] = B[o + k]! - along * T[o + k]!;
    normalize3(B, o);
    return 2;
  }
  return 1;
}

/**
 * Frenet frames {T, N, B} of a 3-D path at the parameters `us`: T = P′/|P′|, B = (P′ × P″)/|P′ × P″|, N = B × T
 * (right-handed, B = T × N). N points to the centre of curvature; on a helix, to the axis. The frame turns about T
 * at the torsion τ = (P′ × P″)·P‴/|P′ × P″|² per unit of length, and flips at inflections.
 *
 * Where a quantity vanishes, the limit along the curve from the evaluation side (the segment starting at u; the last
 * one at u_N) is used, and only where no limit exists a fallback:
 * - zero speed (a cusp, a zero tangent): T from P″ (or P‴), signed as the one-sided motion; B from the next
 *   derivative pair, (P″ × P‴) at a cusp;
 * - an isolated zero of the curvature (P″ ∥ P′ or P″ = 0, an inflection): B from P′ × P‴, on the side of the offset;
 * - locally straight (every derivative parallel to T: a straight segment, or where the sines fall below
 *   {@link FRENET_PARALLEL}): the previous frame in `us` order is carried by parallel transport (one double
 *   reflection step, as in `rotationMinimizingFrames`); samples before the first defined frame are transported
 *   backwards from it; an entirely straight path takes the RMF initial-normal rule at us[0] (the coordinate axis least
 *   aligned with T, orthogonalized), so its Frenet and RMF frames coincide;
 * - a constant segment (no direction at all): T of the previous sample (or the first defined direction).
 * Accuracy: orthonormal to a few ε; B within ≈ ε/sin of exact, sin the angle between P′ and P″ (≤ 2·10⁻⁷ rad).
 * Cost O(us.length), one knot search each.
 * @param path a 3-D `HermiteSpline`, open or closed.
 * @param us finite parameters in any order (at least one); open paths extrapolate and closed paths wrap.
 * @returns flat `Float64Array`s of 3·us.length numbers. Never NaN.
 * @throws TypeError / RangeError for a path that is not a 3-D spline or a non-finite parameter.
 * @example
 * ```ts
 * const helix = HermiteSpline.interpolate(
 *   Array.from({ length: 33 }, (_, i) => [Math.cos(i / 4), Math.sin(i / 4), i / 16]), { method: 'natural' });
 * frenetFrames(helix, [8]).normals; // ≈ towards the axis: (−cos 2, −sin 2, 0)
 * ```
 */
export function frenetFrames(path: SplineHandle, us: ArrayLike<number>): Frames {
  return frenetFramesOf(readSpline(path, 'path', 3), readParameters(us, 'us', false));
}

/** {@link frenetFrames} on validated data and parameters. */
export function frenetFramesOf(data: SplineData, list: Float64Array): Frames {
  const m = list.length;
  const tangents = new Float64Array(3 * m);
  const normals = new Float64Array(3 * m);
  const binormals = new Float64Array(3 * m);
  const positions = new Float64Array(3 * m);
  const status = new Uint8Array(m);
  const where: Location = { segment: 0, t: 0 };
  for (let j = 0; j < m; j++) {
    locate(data, list[j]!, where);
    status[j] = frenetAt(data, where.segment, where.t, where.t >= 1, tangents, binormals, 3 * j);
    evaluateSegment(data, where.segment, where.t, 0, positions, 3 * j);
  }
  // Tangents where the segment is constant: carried from the previous sample, or the first defined direction.
  let previous = -1;
  for (let j = 0; j < m; j++) {
    if (status[j] !== 0) previous = j;
    else if (previous >= 0) tangents.copyWithin(3 * j, 3 * previous, 3 * previous + 3);
    else {
      const first = status.findIndex((s) => s !== 0);
      if (first >= 0) tangents.copyWithin(3 * j, 3 * first, 3 * first + 3);
      else firstDirection(data, list[0]!, tangents.subarray(3 * j, 3 * j + 3));
    }
  }
  let seed = status.indexOf(2);
  if (seed < 0) {
    seed = 0;
    leastAlignedNormal(normals, 0, tangents, 0);
  } else cross3(normals, 3 * seed, binormals, 3 * seed, tangents, 3 * seed);
  const x = new Float64Array(3);
  const t = new Float64Array(3);
  const r = new Float64Array(3);
  const carry = (from: number, to: number) => {
    x.set(positions.subarray(3 * from, 3 * from + 3));
    t.set(tangents.subarray(3 * from, 3 * from + 3));
    r.set(normals.subarray(3 * from, 3 * from + 3));
    reflectStep(x, t, r, positions.subarray(3 * to, 3 * to + 3), tangents.subarray(3 * to, 3 * to + 3));
    normals.set(r, 3 * to);
  };
  for (let j = seed - 1; j >= 0; j--) carry(j + 1, j);
  for (let j = seed + 1; j < m; j++) {
    if (status[j] === 2) cross3(normals, 3 * j, binormals, 3 * j, tangents, 3 * j);
    else carry(j - 1, j);
  }
  return completeFrames(tangents, normals);
}
