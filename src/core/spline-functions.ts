/**
 * Free functions over a spline — any `HermiteSpline`, or the light value that `interpolate` returns — for bundles
 * that import only what they use: each is the `HermiteSpline` method of the same name, bit for bit, on the spline's
 * data, without the class and its other methods (see "Small bundles" in the README).
 * @module
 */
import { checkOrder, describe, finiteNumber, outVector } from '../base/validate.ts';
import { evaluate, type SplineData, sampleUniform } from './spline-data.ts';
import { type SplineHandle, splineDataOf } from './spline-handle.ts';

/**
 * The validated data of a spline given by the user.
 * @throws TypeError naming `name` when `value` is not a spline (a `HermiteSpline` or a value from `interpolate`).
 */
export function readSplineData(value: unknown, name = 'spline'): SplineData {
  const data = splineDataOf(value);
  if (data === undefined) {
    throw new TypeError(`${name} must be a HermiteSpline or a spline from interpolate(), got ${describe(value)}`);
  }
  return data;
}

/**
 * The point at spline parameter u: `spline.point(u, out)` (docs/formulas.md F1, nested multiplication; O(log n) for
 * the segment search). Exact up to rounding.
 * @example
 * ```ts
 * point(interpolate([[0, 0], [2, 2]]), 0.5); // Float64Array [1, 1]
 * ```
 */
export function point(spline: SplineHandle, u: number, out?: Float64Array): Float64Array {
  const data = readSplineData(spline);
  return evaluate(data, finiteNumber(u, 'u'), 0, outVector(out, data.dimension));
}

/**
 * The `order`-th derivative d^k P/du^k at u (not normalized): `spline.derivative(u, order, out)`.
 * @example
 * ```ts
 * derivative(interpolate([[0, 0], [2, 2]]), 0.5); // Float64Array [2, 2]
 * ```
 */
export function derivative(spline: SplineHandle, u: number, order = 1, out?: Float64Array): Float64Array {
  const data = readSplineData(spline);
  return evaluate(data, finiteNumber(u, 'u'), checkOrder(order), outVector(out, data.dimension));
}

/**
 * `count` ≥ 2 points evenly spaced in u over the domain, both ends included, flat: `spline.sample(count, out)`, each
 * bit-identical to `point(u_j)`. O(count + segments), no allocation per point.
 * @throws RangeError naming `count` when it is not an integer ≥ 2.
 * @example
 * ```ts
 * sample(interpolate([[0, 0], [1, 2], [3, 1]], { method: 'catmull-rom', alpha: 0.5 }), 100); // 200 numbers
 * ```
 */
export function sample(spline: SplineHandle, count: number, out?: Float64Array): Float64Array {
  const data = readSplineData(spline);
  if (typeof count !== 'number' || !Number.isInteger(count) || count < 2) {
    throw new RangeError(`count must be an integer ≥ 2, got ${describe(count)}`);
  }
  return sampleUniform(data, count, outVector(out, count * data.dimension));
}
