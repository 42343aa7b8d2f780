/**
 * The approximation facades (docs/approximation.md): `offset`, `strokeOutline`, `fitPoints` and `simplify`, each a
 * thin wrapper of a pure function of `approximate/` that returns `HermitePath`s and `HermiteSpline`s. Every result is
 * within its `tolerance` of its target as a proven bound (Hausdorff distance, both directions), certified cubic by
 * cubic by `approximate/certify.ts`.
 * @module
 */

import { type FitPointsOptions, fitPointsData } from './approximate/fit-points.ts';
import { type OffsetCusp, offsetData } from './approximate/offset.ts';
import { simplifyData } from './approximate/simplify.ts';
import { type StrokeOptions, strokeOutlineData } from './approximate/stroke.ts';
import { DEFAULT_TOLERANCE } from './base/constants.ts';
import { describe, knownKeys } from './base/validate.ts';
import type { SplineData } from './core/spline-data.ts';
import { HermitePath, pathDataOf } from './hermite-path.ts';
import { createPathData } from './path/path-data.ts';
import { dataOf, HermiteSpline } from './spline.ts';

/** Options of {@link offset}: `tolerance` > 0, in the spline's length units (default 0.25). */
export interface OffsetOptions {
  tolerance?: number;
}

/** What {@link offsetReport} returns: the offset path and where it has cusps and gaps. */
export interface OffsetReport {
  /** The offset, one subpath per continuous run (fill rule 'nonzero'). */
  path: HermitePath;
  /** The offset's cusps (1 − d·κ = 0): each a G0 knot `knot` of subpath `subpath`, at source segment/t. */
  cusps: OffsetCusp[];
  /** Where the normal jumps (G0 knots, zeros of p′ that reverse it): a subpath ends there. */
  jumps: { segment: number; t: number }[];
  /** The largest certified distance bound over all cubics (≤ tolerance). */
  bound: number;
}

function options(value: unknown, name: string, known: readonly string[]): Record<string, unknown> {
  if (value === undefined) return {};
  if (value === null || typeof value !== 'object')
    throw new TypeError(`${name} must be an object, got ${describe(value)}`);
  knownKeys(value, name, known);
  return value as Record<string, unknown>;
}

function splineOf(value: unknown, name: string): SplineData {
  if (!(value instanceof HermiteSpline)) throw new TypeError(`${name} must be a HermiteSpline, got ${describe(value)}`);
  return dataOf(value);
}

function wrap(subpaths: SplineData[]): HermitePath {
  return HermitePath.fromData(createPathData(subpaths, 'nonzero'));
}

/**
 * {@link offset} with its report: the cusps of the offset and the jumps of the normal (docs/approximation.md §2).
 * @example
 * ```ts
 * const { path, cusps } = offsetReport(spline, 0.5, { tolerance: 1e-3 });
 * ```
 */
export function offsetReport(spline: HermiteSpline, distance: number, opts?: OffsetOptions): OffsetReport {
  const o = options(opts, 'options', ['tolerance']);
  const r = offsetData(splineOf(spline, 'spline'), distance, (o.tolerance ?? DEFAULT_TOLERANCE) as number);
  return { path: wrap(r.subpaths), cusps: r.cusps, jumps: r.jumps, bound: r.bound };
}

/**
 * The offset curve of a planar spline at signed `distance` d: cubics within `tolerance` (Hausdorff, both directions,
 * proven; docs/approximation.md §1–2) of the set p(t) + d·n(t), n = the unit tangent turned +90° ((−y′, x′)/|p′|, left
 * of travel in a y-up frame). It is split at the offset's cusps (1 − d·κ = 0, κ = (x′y″ − y′x″)/|p′|³), which are
 * G0 knots ({@link offsetReport} lists them), and starts a new subpath where the normal jumps (G0 knots of the source,
 * zeros of p′ that reverse the direction). Loops are kept, not trimmed. At most MAX_APPROXIMATION_SEGMENTS cubics.
 * @throws TypeError if `spline` is not a HermiteSpline; RangeError for a non-planar spline, a non-finite distance, or
 *   a tolerance that is not a number > 0 (NaN included) or below 1e-12 × the coordinate scale.
 * @example
 * ```ts
 * const circle = HermiteSpline.interpolate(points, { closed: true });
 * const outer = offset(circle, 0.1, { tolerance: 1e-4 }); // one closed subpath
 * ```
 */
export function offset(spline: HermiteSpline, distance: number, opts?: OffsetOptions): HermitePath {
  return offsetReport(spline, distance, opts).path;
}

/**
 * The outline of a stroke, as SVG strokes (SVG 2 §13.5): closed subpaths under 'nonzero' whose filled area is the
 * stroke of `width` (docs/approximation.md §5). Joins `'miter'` (default; bevel past `miterLimit`, default 4),
 * `'round'`, `'bevel'` at G0 knots and at reversals inside a segment; caps `'butt'` (default), `'round'`,
 * `'square'`; closed subpaths get no caps. Each boundary piece is within `tolerance` of its exact curve.
 * @throws TypeError for a wrong argument type; RangeError for width ≤ 0, miterLimit < 1, unknown join/cap, or a bad
 *   tolerance.
 * @example
 * ```ts
 * const outline = strokeOutline(spline, { width: 2, join: 'round', cap: 'square', tolerance: 0.01 });
 * ```
 */
export function strokeOutline(splineOrPath: HermiteSpline | HermitePath, opts: StrokeOptions): HermitePath {
  const o = options(opts, 'options', ['width', 'join', 'cap', 'miterLimit', 'tolerance']);
  const st = { ...o, tolerance: o.tolerance ?? DEFAULT_TOLERANCE } as StrokeOptions;
  const sources =
    splineOrPath instanceof HermitePath ? pathDataOf(splineOrPath).subpaths : [splineOf(splineOrPath, 'splineOrPath')];
  return wrap(sources.flatMap((s) => strokeOutlineData(s, st)));
}

/**
 * The fewest G1 cubics found within `tolerance` of the polyline through `points` (Hausdorff, both directions,
 * proven; docs/approximation.md §3). Knots are input points; with `corners` (true: turns over 60°, or an angle in
 * radians) sharp turns stay G0 knots. At most MAX_FIT_POINTS points.
 * @throws TypeError / RangeError for bad points (naming the index), fewer than 2 distinct points, a bad tolerance or
 *   corner angle.
 * @example
 * ```ts
 * const curve = fitPoints(stroke, { tolerance: 0.5, corners: true });
 * ```
 */
export function fitPoints(points: ArrayLike<ArrayLike<number>>, opts?: FitPointsOptions): HermiteSpline {
  const o = options(opts, 'options', ['tolerance', 'corners']);
  const fit = { ...o, tolerance: o.tolerance ?? DEFAULT_TOLERANCE } as FitPointsOptions;
  return HermiteSpline.fromData(fitPointsData(points, fit));
}

/**
 * Fewer cubics within `tolerance` of a planar spline or of every subpath of a path (Hausdorff, both directions,
 * proven; docs/approximation.md §4): the same kind back; the knots kept are source knots, with their tangent
 * directions; end points, G0 corners and closure are kept.
 * @throws TypeError for a wrong argument; RangeError for a non-planar spline or a bad tolerance.
 * @example
 * ```ts
 * const lighter = simplify(dense, { tolerance: 0.1 });
 * ```
 */
export function simplify<T extends HermiteSpline | HermitePath>(splineOrPath: T, opts?: { tolerance?: number }): T {
  const o = options(opts, 'options', ['tolerance']);
  const tol = (o.tolerance ?? DEFAULT_TOLERANCE) as number;
  if (splineOrPath instanceof HermitePath) {
    const data = pathDataOf(splineOrPath);
    return HermitePath.fromData(
      createPathData(
        data.subpaths.map((s) => simplifyData(s, tol)),
        data.fillRule,
      ),
    ) as T;
  }
  return HermiteSpline.fromData(simplifyData(splineOf(splineOrPath, 'splineOrPath'), tol)) as T;
}
