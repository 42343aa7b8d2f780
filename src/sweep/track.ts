/**
 * Scalar tracks along a path: the `roll` of frames and the `scale` of a sweep, given as one number, one value per
 * knot of the path (interpolated by a 1-D Hermite spline over the path's knots), or a function of the path
 * parameter u.
 * @module
 */

import { arrayLike, describe, finiteNumber, oneOf } from '../base/validate.ts';
import { createSplineData, evaluate, type SplineData } from '../core/spline-data.ts';
import { TANGENT_METHODS, TANGENT_RULES, type TangentMethod } from '../tangents/index.ts';
import { interpolateData } from '../tangents/interpolate.ts';

/**
 * A scalar quantity along a path, as a function of the path parameter u:
 * - a number: constant;
 * - one number per knot of the path (n values for an open path; n for a closed one, or n + 1 where the last is the
 *   value at u_N, which may differ from the first: for roll, a net winding), interpolated by a 1-D
 *   `HermiteSpline` over the path's own knots with the track's tangent rule (default `'catmull-rom'`, with
 *   natural ends on an open path and periodic on a closed one; a rule that needs more points than there are falls
 *   back to `'natural'`). Outside [u_0, u_N] an open path's track is held at its end values; a closed one wraps, the
 *   winding (last − first) added once per turn;
 * - a function `(u) => value`, called once per sample; it must return a finite number.
 */
export type PathTrack = number | ArrayLike<number> | ((u: number) => number);

/** The evaluated track: the value at a path parameter u. */
export type TrackFunction = (u: number) => number;

/** How a track is read: its option name, whether a closed path may wind (n + 1 values) and its smallest value. */
export interface TrackRules {
  /** Name for error messages, e.g. `options.roll`. */
  readonly name: string;
  /** Whether a closed path accepts n + 1 values (roll: a net twist); otherwise only n periodic values. */
  readonly winding: boolean;
  /** The smallest value accepted (scale: 0); −∞ when unbounded. */
  readonly min: number;
}

/** Reads the `…Method` option of a track: a tangent method name, default `'catmull-rom'`. */
export function readTrackMethod(value: unknown, name: string): TangentMethod {
  return value === undefined ? 'catmull-rom' : oneOf(value, name, TANGENT_METHODS);
}

function checkValue(value: number, rules: TrackRules, where: string): number {
  if (!(value >= rules.min)) throw new RangeError(`${where} must be ≥ ${rules.min}, got ${describe(value)}`);
  return value;
}

/**
 * Builds the function of u described by a {@link PathTrack} over `path`'s knots.
 * @throws TypeError / RangeError naming the option, the index and the value: a non-finite entry, a value below
 *   `rules.min`, or the wrong number of values.
 */
export function readTrack(
  value: unknown,
  path: SplineData,
  rules: TrackRules,
  method: TangentMethod = 'catmull-rom',
): TrackFunction {
  const { name } = rules;
  if (typeof value === 'number') {
    const c = checkValue(finiteNumber(value, name), rules, name);
    return () => c;
  }
  if (typeof value === 'function') {
    const f = value as (u: number) => unknown;
    return (u) => {
      const y = f(u);
      if (typeof y !== 'number' || !Number.isFinite(y)) {
        throw new RangeError(`${name}(${u}) must return a finite number, got ${describe(y)}`);
      }
      return checkValue(y, rules, `${name}(${u})`);
    };
  }
  const list = arrayLike(value, name) as ArrayLike<unknown>;
  const n = path.count;
  const ok = list.length === n || (path.closed && rules.winding && list.length === n + 1);
  if (!ok) {
    const want = path.closed && rules.winding ? `${n} or ${n + 1}` : `${n}`;
    throw new RangeError(`${name} must be one number or ${want} numbers (one per knot), got ${list.length}`);
  }
  const values = Float64Array.from({ length: list.length }, (_, i) =>
    checkValue(finiteNumber(list[i], `${name}[${i}]`), rules, `${name}[${i}]`),
  );
  const { knots, closed } = path;
  const u0 = knots[0]!;
  const uN = knots[knots.length - 1]!;
  const period = uN - u0;
  const winding = closed && values.length === n + 1 ? values[n]! - values[0]! : 0;
  const points = Array.from({ length: n }, (_, i) => [values[i]! - (winding * (knots[i]! - u0)) / period]);
  const rule = TANGENT_RULES[method];
  const enough = n >= (closed ? rule.minPointsClosed : rule.minPoints);
  const r = interpolateData(points, { method: enough ? method : 'natural', knots, closed });
  const spline = createSplineData(1, closed, r.knots, r.points, r.tangents.inTangents, r.tangents.outTangents);
  const out = new Float64Array(1);
  if (closed) return (u) => evaluate(spline, u, 0, out)[0]! + (winding * (u - u0)) / period;
  return (u) => evaluate(spline, Math.min(uN, Math.max(u0, u)), 0, out)[0]!;
}
