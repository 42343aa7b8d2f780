/**
 * The inverse of arc length for many targets at once: {@link parametersAtLengths}, the batch form of
 * `parameterAtLength` with the same error budget (arc-length.ts), in one monotone pass like `sampleByLength`.
 * @module
 */
import { DEFAULT_ACCURACY } from '../base/constants.ts';
import { arrayLike, describe, finiteEntries, outVector } from '../base/validate.ts';
import type { SplineData } from '../core/spline-data.ts';
import { beginLengthWalk, checkAccuracy } from './arc-length.ts';

/**
 * The spline parameters u_j at the arc lengths s_j = lengths[j] from u_0, written to `out[j]`: for each j, u_j with
 * |s(u_j) − s_j| ≤ accuracy, s(u) = ∫_{u_0}^{u} |dP/du| du, exactly the contract of `parameterAtLength(s_j)`.
 *
 * Targets are clamped to [0, L] as `parameterAtLength` clamps them: s_j ≤ 0 gives u_0 and s_j ≥ L gives u_N, both
 * exactly. Inside, the segment is the last one whose start (the memoized table entry) is ≤ s_j, as
 * `parameterAtLength` chooses it (the same walk, `arc-length-walk.ts`), so a target at a knot's table entry gives that
 * knot's u exactly; then safeguarded Newton with the exact derivative |dP/dt|, warm-started from the previous
 * target's t in the same segment (the increments integrated adaptively from there, as in `sampleByLength`). Because
 * the targets are non-decreasing the walk over the table and the segments is one monotone pass: O(count + segments)
 * with no allocation per target, typically one short GL-4 integral per target when targets are dense. Repeated targets cost nothing extra.
 * @see `sampleByLength` (the same walk for evenly spaced targets); kurbo `ParamCurveArclen::inv_arclen`.
 * @param lengths arc lengths, length units: finite and non-decreasing (lengths[i] ≥ lengths[i − 1]); any values,
 *   clamped to [0, L].
 * @param out Float64Array of length ≥ lengths.length; a new one when omitted.
 * @param accuracy absolute bound in arc length per target (finite, > 0): |s(u_j) − clamp(s_j)| ≤ accuracy, down to
 *   the rounding floor ≈ 10⁻¹⁴·L. In u the error is about accuracy/|dP/du|. Results agree with
 *   `parameterAtLength(s_j, accuracy)` to within that bound in arc length (not bit for bit: the warm start takes
 *   different Newton steps).
 * @returns `out`, each u_j in [u_0, u_N], non-decreasing (by construction, as `parameterAtLength`, for accuracy ≥
 *   about 7·10⁻¹²·L); on a zero-length stretch some u in it;
 *   never NaN. An empty list gives an empty (or untouched) `out`.
 * @throws TypeError naming `lengths` (not an array) or `out` (not a Float64Array long enough); TypeError /
 *   RangeError naming `lengths[i]` and its value if it is not a finite number or is less than `lengths[i − 1]`;
 *   TypeError / RangeError naming `accuracy`. Everything is checked before anything is written.
 * @example
 * ```ts
 * const data = dataOf(spline);
 * const L = splineLength(data);
 * parametersAtLengths(data, [0, 0.25 * L, 0.5 * L, L]); // the u at each quarter of the length
 * ```
 */
export function parametersAtLengths(
  data: SplineData,
  lengths: ArrayLike<number>,
  out?: Float64Array,
  accuracy: number = DEFAULT_ACCURACY,
): Float64Array {
  const list = arrayLike(lengths, 'lengths') as ArrayLike<number>;
  const n = list.length;
  finiteEntries(list, 'lengths');
  let previous = Number.NEGATIVE_INFINITY;
  for (let i = 0; i < n; i++) {
    const s = list[i]!;
    if (s < previous) {
      throw new RangeError(
        `lengths must be non-decreasing: lengths[${i}] = ${describe(s)} is less than lengths[${i - 1}] = ${describe(previous)}`,
      );
    }
    previous = s;
  }
  out = outVector(out, n);
  const a = checkAccuracy(accuracy);
  if (n === 0) return out;
  const walk = beginLengthWalk(data, a);
  for (let j = 0; j < n; j++) out[j] = walk.seek(list[j]!).parameter();
  walk.release();
  return out;
}
