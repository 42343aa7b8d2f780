/**
 * The public entry for spline intersections: argument checks and the default accuracy around `intersectData`
 * (intersections.ts, where the method is described).
 * @module
 */

import { describe, finiteNumber, knownKeys } from '../base/validate.ts';
import type { SplineData } from '../core/spline-data.ts';
import { type SplineHandle, splineDataOf } from '../core/spline-handle.ts';
import type { Intersection } from './intersect-results.ts';
import { intersectData } from './intersections.ts';

/** Options of `intersections`. */
export interface IntersectionOptions {
  /**
   * Absolute accuracy, in the units of the points (> 0). Default: 1e-9 × the largest side of the box of both curves'
   * control points (so the default scales with the input; an explicit value is used as given, raised only to the
   * floor 2^−44·M, M the coordinates' magnitude).
   */
  accuracy?: number;
}

/** Relative default accuracy (times the size of the input). */
export const DEFAULT_INTERSECTION_ACCURACY = 1e-9;

/** The data of a spline argument, checked. @throws TypeError if it is not a HermiteSpline. */
export function intersectionArgument(value: unknown, name: string): SplineData {
  const data = splineDataOf(value);
  if (data === undefined) throw new TypeError(`${name} must be a HermiteSpline, got ${describe(value)}`);
  if (data.dimension < 2) {
    throw new RangeError(`${name} must have dimension ≥ 2 to intersect, got dimension ${data.dimension}`);
  }
  return data;
}

/** The largest side of the box of the control points of the given data. */
function sizeOf(list: readonly SplineData[]): number {
  let size = 0;
  for (const data of list) {
    const d = data.dimension;
    const c = data.coefficients;
    for (let k = 0; k < d; k++) {
      let lo = Number.POSITIVE_INFINITY;
      let hi = Number.NEGATIVE_INFINITY;
      for (let j = 4 * k; j < c.length; j += 4 * d) {
        const b1 = c[j]! + c[j + 1]! / 3;
        const b2 = b1 + (c[j + 1]! + c[j + 2]!) / 3;
        const b3 = c[j]! + c[j + 1]! + c[j + 2]! + c[j + 3]!;
        lo = Math.min(lo, c[j]!, b1, b2, b3);
        hi = Math.max(hi, c[j]!, b1, b2, b3);
      }
      size = Math.max(size, hi - lo);
    }
  }
  return size;
}

/**
 * The `accuracy` option, checked, or its default for the given curves.
 * @throws TypeError / RangeError naming `options.accuracy` (not a number, NaN, ±∞, ≤ 0) or an unknown option.
 */
export function intersectionAccuracy(options: unknown, list: readonly SplineData[]): number {
  if (options !== undefined && (typeof options !== 'object' || options === null)) {
    throw new TypeError(`options must be an object, got ${describe(options)}`);
  }
  const o = (options ?? {}) as IntersectionOptions;
  knownKeys(o, 'options', ['accuracy']);
  if (o.accuracy === undefined) {
    const size = sizeOf(list);
    return DEFAULT_INTERSECTION_ACCURACY * (size > 0 ? size : 1);
  }
  const acc = finiteNumber(o.accuracy, 'options.accuracy');
  if (!(acc > 0)) throw new RangeError(`options.accuracy must be > 0, got ${describe(acc)}`);
  return acc;
}

/**
 * Every intersection of the splines `a` and `b`, or the self-intersections of `a` when `b` is omitted, each once,
 * sorted by ua (docs/formulas.md F22).
 *
 * - `ua`, `ub` are spline parameters; `point` = a(ua), within `accuracy` of the true intersection, and so is b(ub).
 * - `kind`: `'crossing'` where each curve passes from one side of the other to the other; `'touching'` for a
 *   tangential contact, and for contacts at an end of an open curve (shared end points, an end on the other curve);
 *   `'overlap-start'` / `'overlap-end'` for the two ends of a stretch where the curves coincide within accuracy.
 * - Two results closer than accuracy (in space and in parameter on both curves) are one intersection, except the two
 *   ends of an overlap. Intersections at knots and shared end points come once. With `b` omitted, ua < ub, and the
 *   shared knots of consecutive segments are not intersections.
 * - Any dimension ≥ 2: in 2-D the curves must truly meet (up to rounding); in 3-D and more, "meet" means "come closer
 *   than accuracy", and `point` is a(ua) at the closest approach.
 * - Accuracy: absolute (length units). Where the curves cross at an angle θ, the point is certified within accuracy
 *   (boxes below accuracy/2, then Newton, which converges quadratically: typically ~1e-15 relative). At a tangential
 *   touch with relative curvature κ (1/R, R the curvature scale), the curves stay within accuracy of each other over
 *   a stretch of half-length √(2·accuracy·R), so the enclosure only places the contact to √(2·accuracy·R) along the
 *   tangent (relative to R: √(2·accuracy/R), i.e. ill-conditioned like ε^½); the Newton polish on the squared
 *   distance then usually lands far closer (tested in test/measure/intersections.test.ts).
 * - Scale: explicit accuracies are honoured down to 2^−44·M (M the coordinates' magnitude), the rounding floor of
 *   doubles; the default is relative (1e-9 × the size of the input), so 1e-7 … 1e7 work alike.
 * @param a a `HermiteSpline` of dimension ≥ 2.
 * @param b a `HermiteSpline` of the same dimension, or undefined for self-intersections.
 * @throws TypeError if a or b is not a HermiteSpline; RangeError for dimension < 2, mixed dimensions, or a bad accuracy.
 * @example
 * ```ts
 * const line = HermiteSpline.interpolate([[-2, 0], [2, 0]]);
 * const circle = HermiteSpline.interpolate([[1, 0], [0, 1], [-1, 0], [0, -1]], { closed: true });
 * intersections(line, circle, { accuracy: 1e-9 }).map((r) => r.kind); // ['crossing', 'crossing']
 * ```
 */
export function intersections(a: SplineHandle, b?: SplineHandle, options?: IntersectionOptions): Intersection[] {
  const da = intersectionArgument(a, 'a');
  const db = b === undefined ? undefined : intersectionArgument(b, 'b');
  if (db && db.dimension !== da.dimension) {
    throw new RangeError(`b must have the dimension of a (${da.dimension}), got dimension ${db.dimension}`);
  }
  const accuracy = intersectionAccuracy(options, db ? [da, db] : [da]);
  return intersectData(da, db, accuracy);
}
