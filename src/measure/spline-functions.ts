/**
 * Free measurement functions over a spline (a `HermiteSpline` or a value from `interpolate`), for small bundles:
 * each is the `HermiteSpline` method of the same name, bit for bit. See the methods for the algorithms.
 * @module
 */
import { describe, outVector } from '../base/validate.ts';
import { readSplineData } from '../core/spline-functions.ts';
import type { SplineHandle } from '../core/spline-handle.ts';
import {
  parameterAtLength as dataParameterAtLength,
  pointAtLength as dataPointAtLength,
  sampleByLength as dataSampleByLength,
  splineLength,
} from './arc-length.ts';
import { type Bounds, bounds as dataBounds } from './bounds.ts';
import { curvature as dataCurvature } from './curvature.ts';
import { nearest as dataNearest, type NearestResult } from './nearest.ts';

/**
 * The arc length of the whole curve within `accuracy` (absolute, default `DEFAULT_ACCURACY`): `spline.length()`.
 * Adaptive Gauss–Legendre with an a-priori error bound (Trefethen, ATAP Thm 19.3); memoized per spline.
 * @example
 * ```ts
 * length(interpolate([[0, 0], [3, 4]])); // 5
 * ```
 */
export function length(spline: SplineHandle, accuracy?: number): number {
  return splineLength(readSplineData(spline), accuracy);
}

/**
 * The parameter u whose arc length from u_0 is s (clamped to [0, length]), |lengthAt(u) − s| ≤ accuracy:
 * `spline.parameterAtLength(s, accuracy)`.
 * @example
 * ```ts
 * parameterAtLength(interpolate([[0, 0], [3, 4]]), 2.5); // 0.5
 * ```
 */
export function parameterAtLength(spline: SplineHandle, s: number, accuracy?: number): number {
  return dataParameterAtLength(readSplineData(spline), s, accuracy);
}

/**
 * The point at arc length s from the start: `spline.pointAtLength(s, out, accuracy)`.
 * @example
 * ```ts
 * pointAtLength(interpolate([[0, 0], [3, 4]]), 2.5); // Float64Array [1.5, 2]
 * ```
 */
export function pointAtLength(spline: SplineHandle, s: number, out?: Float64Array, accuracy?: number): Float64Array {
  const data = readSplineData(spline);
  return dataPointAtLength(data, s, outVector(out, data.dimension), accuracy);
}

/**
 * `count` ≥ 2 points evenly spaced in arc length, both ends included, flat: `spline.sampleByLength(count, out,
 * accuracy)`; each spacing is L/(count − 1) within 2·accuracy. O(count + segments).
 * @throws RangeError naming `count` when it is not an integer ≥ 2.
 * @example
 * ```ts
 * sampleByLength(interpolate([[0, 0], [1, 2], [3, 1]]), 11); // 22 numbers, 10 equal arcs
 * ```
 */
export function sampleByLength(
  spline: SplineHandle,
  count: number,
  out?: Float64Array,
  accuracy?: number,
): Float64Array {
  const data = readSplineData(spline);
  if (typeof count !== 'number' || !Number.isInteger(count) || count < 2) {
    throw new RangeError(`count must be an integer ≥ 2, got ${describe(count)}`);
  }
  return dataSampleByLength(data, count, outVector(out, count * data.dimension), accuracy);
}

/**
 * The exact nearest point of the curve to `q`, `{ u, point, distance, segment, t }`: `spline.nearest(q, out)`
 * (docs/formulas.md F19: all roots of a quintic per candidate segment, culled by a box tree; within a few ulps of
 * the segment scale).
 * @example
 * ```ts
 * nearest(interpolate([[0, 0], [2, 0]]), [1, 1]).distance; // 1
 * ```
 */
export function nearest(spline: SplineHandle, q: ArrayLike<number>, out?: NearestResult): NearestResult {
  return dataNearest(readSplineData(spline), q, out);
}

/**
 * The exact axis-aligned bounds `{ min, max }` over the domain: `spline.bounds()` (end points and the roots of the
 * derivative, a quadratic per segment and coordinate).
 * @example
 * ```ts
 * bounds(interpolate([[0, 0], [1, 1], [2, 0]])).max; // Float64Array [2, 1.125]
 * ```
 */
export function bounds(spline: SplineHandle): Bounds {
  return dataBounds(readSplineData(spline));
}

/**
 * Curvature at u: signed in 2D, κ = (x′y″ − y′x″)/|P′|³; |P″⊥|/|P′|² in higher dimensions; 0 in 1D; never NaN
 * (`spline.curvature(u)`).
 * @example
 * ```ts
 * curvature(interpolate([[0, 0], [1, 1], [2, 0]]), 1); // negative: turning clockwise
 * ```
 */
export function curvature(spline: SplineHandle, u: number): number {
  return dataCurvature(readSplineData(spline), u);
}
