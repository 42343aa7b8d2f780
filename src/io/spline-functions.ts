/**
 * Free SVG and JSON writers over a spline (a `HermiteSpline` or a value from `interpolate`), for small bundles: the
 * `HermiteSpline` methods `toSVGPath` and `toJSON`, bit for bit.
 * @module
 */
import { readSplineData } from '../core/spline-functions.ts';
import type { SplineHandle } from '../core/spline-handle.ts';
import { type SplineJSON, splineToJSON } from './json.ts';
import { toSVGPath as dataToSVGPath, type SVGPathOptions } from './svg-write.ts';

/**
 * Exact SVG path data `M x y C … [Z]` for a 2D spline, one cubic per segment (docs/formulas.md F2):
 * `spline.toSVGPath(options)`. `digits` limits the fractional digits (default: the shortest exact decimal).
 * @throws RangeError if the spline is not 2-D.
 * @example
 * ```ts
 * toSVGPath(interpolate([[0, 0], [3, 0]])); // 'M 0 0 C 1 0 2 0 3 0'
 * ```
 */
export function toSVGPath(spline: SplineHandle, options?: SVGPathOptions): string {
  return dataToSVGPath(readSplineData(spline), options);
}

/**
 * The versioned, lossless JSON form of the spline (`{ format: 'hermite-spline', version: 1, … }`), which
 * `HermiteSpline.fromJSON` reads: `spline.toJSON()`.
 * @example
 * ```ts
 * JSON.stringify(toSplineJSON(interpolate([[0, 0], [1, 1]])));
 * ```
 */
export function toSplineJSON(spline: SplineHandle): SplineJSON {
  return splineToJSON(readSplineData(spline));
}
