/**
 * The link from a facade object to its validated {@link SplineData}, for the layers below the facades (sweeps,
 * document writers) that take a `HermiteSpline` from the user but must not import the class. The facade registers
 * each instance's data once, in its constructor; a lookup is one `WeakMap` read, and an object that was never
 * registered (a look-alike, a plain object) has no data, so it is rejected with a clear error.
 * @module
 */
import type { SplineData } from './spline-data.ts';

/**
 * What the layers below the facades see of a spline given by the user: a `HermiteSpline` (the only kind of object
 * that has registered data). The two properties are there for type checking and error messages; the data itself is
 * found by identity (`splineDataOf`, internal).
 * @example
 * ```ts
 * const path: SplineHandle = HermiteSpline.interpolate([[0, 0, 0], [0, 0, 1]]);
 * ```
 */
export interface SplineHandle {
  /** Coordinates per point. */
  readonly dimension: number;
  /** Whether the last segment joins the last point back to the first. */
  readonly closed: boolean;
}

const registry = new WeakMap<object, SplineData>();

/** Records `data` as the validated data of `owner` (called once, by the facade's constructor). */
export function attachSplineData(owner: SplineHandle, data: SplineData): void {
  registry.set(owner, data);
}

/** The data registered for `value`, or `undefined` for anything that is not a facade spline. */
export function splineDataOf(value: unknown): SplineData | undefined {
  return typeof value === 'object' && value !== null ? registry.get(value) : undefined;
}
