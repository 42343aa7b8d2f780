/**
 * The options of the `HermiteSpline` constructor — points with explicit tangents dP/du — validated into
 * {@link SplineData}: the one place where user-given points, tangents and knots are checked, for the facade and for
 * the readers (JSON documents) that build splines below it.
 * @module
 */
import { MAX_COORDINATE } from '../base/constants.ts';
import { arrayLike, describe, knownKeys, readKnots, readPoints } from '../base/validate.ts';
import { createSplineData, type SplineData } from './spline-data.ts';

/** Options of the `HermiteSpline` constructor: points with explicit tangents dP/du. */
export interface HermiteSplineOptions {
  /** The points, all of one dimension ≥ 1; at least 2. */
  readonly points: ArrayLike<ArrayLike<number>>;
  /** One tangent per point; every join is then C1. Give this, or both `inTangents` and `outTangents`. */
  readonly tangents?: ArrayLike<ArrayLike<number>>;
  /** Incoming tangents, one per point (the end of segment i−1). */
  readonly inTangents?: ArrayLike<ArrayLike<number>>;
  /** Outgoing tangents, one per point (the start of segment i). */
  readonly outTangents?: ArrayLike<ArrayLike<number>>;
  /** Strictly increasing knots: one per point, one more when closed. Default 0, 1, 2, …. */
  readonly knots?: ArrayLike<number>;
  /** Whether a last segment joins the last point back to the first. Default false. */
  readonly closed?: boolean;
}

const CONSTRUCTOR_OPTIONS = ['points', 'tangents', 'inTangents', 'outTangents', 'knots', 'closed'];

/**
 * Rejects data whose power coefficients overflow (finite input can still do so, e.g. tangents of 1e308 over a knot
 * interval of 10), or exceed {@link MAX_COORDINATE} in magnitude (the range in which every measurement is right,
 * docs/design.md §5), so that no evaluation can return NaN or Infinity silently.
 * @throws RangeError naming the segment and the coefficient.
 */
export function checkFinite(data: SplineData): SplineData {
  const c = data.coefficients;
  for (let j = 0; j < c.length; j++) {
    const x = c[j]!;
    if (Math.abs(x) <= MAX_COORDINATE) continue;
    const segment = Math.floor(j / (4 * data.dimension));
    if (!Number.isFinite(x)) {
      throw new RangeError(
        `segment ${segment} overflows: its points, tangents and knot interval give a non-finite coefficient (${x})`,
      );
    }
    throw new RangeError(
      `segment ${segment} has a power coefficient ${x} beyond ±MAX_COORDINATE = ${MAX_COORDINATE}: its points or tangents (times the knot interval) are too large to measure reliably`,
    );
  }
  return data;
}

/**
 * Checks that `data` is well-formed {@link SplineData} (for `HermiteSpline.fromData`): an object with an integer
 * `dimension` ≥ 1, `count` ≥ 2, a boolean `closed`, Float64Array `knots` (count, or count + 1 closed; finite and
 * strictly increasing), `points`, `inTangents`, `outTangents` (count·dimension) and `coefficients` (4·dimension per
 * segment), then {@link checkFinite}.
 * @throws TypeError / RangeError naming the field and the value.
 */
export function checkSplineData(data: unknown): SplineData {
  if (typeof data !== 'object' || data === null) {
    throw new TypeError(`data must be SplineData (an object), got ${describe(data)}`);
  }
  const d = data as Partial<Record<keyof SplineData, unknown>>;
  const { dimension, count, closed } = d;
  if (typeof dimension !== 'number' || !Number.isInteger(dimension) || dimension < 1) {
    throw new TypeError(`data must be SplineData: data.dimension must be an integer ≥ 1, got ${describe(dimension)}`);
  }
  if (typeof count !== 'number' || !Number.isInteger(count) || count < 2) {
    throw new TypeError(`data must be SplineData: data.count must be an integer ≥ 2, got ${describe(count)}`);
  }
  if (typeof closed !== 'boolean') {
    throw new TypeError(`data must be SplineData: data.closed must be a boolean, got ${describe(closed)}`);
  }
  const segments = closed ? count : count - 1;
  const lengths: [keyof SplineData, number][] = [
    ['knots', segments + 1],
    ['points', count * dimension],
    ['inTangents', count * dimension],
    ['outTangents', count * dimension],
    ['coefficients', 4 * segments * dimension],
  ];
  for (const [key, length] of lengths) {
    const v = d[key];
    if (!(v instanceof Float64Array) || v.length !== length) {
      throw new TypeError(
        `data must be SplineData: data.${key} must be a Float64Array of length ${length}, got ${describe(v)}`,
      );
    }
  }
  readKnots(d.knots as Float64Array, 'data.knots', segments + 1);
  return checkFinite(data as SplineData);
}

/**
 * Validates constructor options into spline data: every point and tangent finite, one dimension, at least 2
 * points, strictly increasing knots (default 0, 1, 2, …; one more when closed), the coefficients finite.
 * @throws TypeError / RangeError naming the argument, the index and the value (docs/design.md §5).
 * @example
 * ```ts
 * splineDataFromOptions({ points: [[0, 0], [2, 0]], tangents: [[2, 0], [2, 0]] }).coefficients; // 2-D, 1 segment
 * ```
 */
export function splineDataFromOptions(options: HermiteSplineOptions): SplineData {
  if (options === null || typeof options !== 'object') {
    throw new TypeError(`options must be an object, got ${describe(options)}`);
  }
  knownKeys(options, 'options', CONSTRUCTOR_OPTIONS);
  if (options.closed !== undefined && typeof options.closed !== 'boolean') {
    throw new TypeError(`options.closed must be a boolean, got ${describe(options.closed)}`);
  }
  const closed = options.closed === true;
  const { data: points, count, dimension } = readPoints(options.points, 'points', 2);
  const tangents = (value: unknown, name: string): Float64Array => {
    const list = arrayLike(value, name);
    if (list.length !== count)
      throw new RangeError(`${name} must hold ${count} tangents, one per point, got ${list.length}`);
    return readPoints(list, name, count, `${count} points`, dimension).data;
  };
  const split = options.inTangents !== undefined || options.outTangents !== undefined;
  if (options.tangents !== undefined && split) {
    throw new TypeError('give either tangents, or inTangents and outTangents, not both');
  }
  let inTangents: Float64Array;
  let outTangents: Float64Array;
  if (options.tangents !== undefined) {
    inTangents = outTangents = tangents(options.tangents, 'tangents');
  } else if (options.inTangents !== undefined && options.outTangents !== undefined) {
    inTangents = tangents(options.inTangents, 'inTangents');
    outTangents = tangents(options.outTangents, 'outTangents');
  } else {
    throw new TypeError('tangents are required: give tangents, or both inTangents and outTangents');
  }
  const knotCount = closed ? count + 1 : count;
  const knots =
    options.knots === undefined
      ? Float64Array.from({ length: knotCount }, (_, i) => i)
      : readKnots(options.knots, 'knots', knotCount);
  return checkFinite(createSplineData(dimension, closed, knots, points, inTangents, outTangents));
}
