/**
 * `interpolate`: the free-function form of `HermiteSpline.interpolate`, for small bundles. It returns a light spline
 * value that the free functions (`sample`, `length`, `nearest`, `toSVGPath`, …), the frames and the sweeps accept.
 * @module
 */
import { createSplineData } from '../core/spline-data.ts';
import { attachSplineData, type SplineHandle } from '../core/spline-handle.ts';
import { checkFinite } from '../core/spline-options.ts';
import { type InterpolateOptions, interpolateData } from './interpolate.ts';

/**
 * Interpolates the points with tangents chosen by a rule, exactly as `HermiteSpline.interpolate(points, options)`
 * (docs/design.md §4, docs/formulas.md F5–F14), but returns a light, immutable spline value instead of the class,
 * so that a bundler keeps only the functions used on it. Every free function and `HermiteSpline.from` take it.
 * @throws TypeError / RangeError for bad points or options, naming the option, the index and the value.
 * @example
 * ```ts
 * const s = interpolate([[0, 0], [1, 2], [3, 3], [4, 0]], { method: 'catmull-rom', alpha: 0.5 });
 * const polyline = sample(s, 100); // Float64Array of 200 numbers
 * ```
 */
export function interpolate(points: ArrayLike<ArrayLike<number>>, options: InterpolateOptions = {}): SplineHandle {
  const r = interpolateData(points, options);
  const { inTangents, outTangents } = r.tangents;
  const data = checkFinite(createSplineData(r.dimension, r.closed, r.knots, r.points, inTangents, outTangents));
  const spline: SplineHandle = Object.freeze({ dimension: data.dimension, closed: data.closed });
  attachSplineData(spline, data);
  return spline;
}
