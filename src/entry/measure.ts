/**
 * `hermite/measure`: free measurement functions over a spline: arc length, inverse arc length, nearest point, bounds,
 * curvature. The same bindings as the root `hermite` exports under these names, for applications that import by area;
 * both entries tree-shake alike.
 * @module
 */
export type { Bounds, Extrema } from '../measure/bounds.ts';
export type { NearestResult } from '../measure/nearest.ts';
export {
  bounds,
  curvature,
  length,
  nearest,
  parameterAtLength,
  pointAtLength,
  sampleByLength,
} from '../measure/spline-functions.ts';
