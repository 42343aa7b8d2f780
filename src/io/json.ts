/**
 * The JSON form of one spline, `'hermite-spline'` version 1: {@link splineToJSON} writes it and
 * {@link splineOptionsFromJSON} reads it back into validated constructor options. Lossless: `JSON.stringify` writes
 * every double in its shortest round-trip form, so points, tangents and knots come back bit for bit (only −0 reads
 * back as 0, since JSON has no −0). This module does not import `spline.ts`, so `HermiteSpline` can use it; the
 * document functions and `splineFromJSON` live in `json-document.ts`.
 * @module
 */

import { MAX_COORDINATE } from '../base/constants.ts';
import { nextIndex } from '../base/cyclic.ts';
import type { SplineData } from '../core/spline-data.ts';
import { splineDataFromOptions } from '../core/spline-options.ts';
import {
  HermiteJSONRangeError,
  indexPath,
  JSON_LIMITS,
  type JSONObject,
  JSONReader,
  keyPath,
  parseJSONText,
} from './json-read.ts';

/** The `format` of one spline's JSON form. */
export const SPLINE_FORMAT = 'hermite-spline';

/** The `version` of the spline and document formats this library writes and reads. */
export const JSON_VERSION = 1;

/**
 * One spline as JSON, `'hermite-spline'` version 1. Every number is a finite double; every vector has `dimension`
 * coordinates. The tangents are dP/du, as in the `HermiteSpline` constructor:
 * - `tangents`, one per point, when every knot's incoming and outgoing tangents are equal (C1 everywhere);
 * - otherwise `inTangents` and `outTangents`, one each per point (the in-tangent of knot 0 and the out-tangent of
 *   the last knot of an open spline are unused, and kept).
 *
 * `closed` (default false) and `knots` (default 0, 1, 2, …) may be omitted when read; the writer always writes them.
 * ```json
 * { "format": "hermite-spline", "version": 1, "dimension": 2, "closed": false,
 *   "knots": [0, 1, 2.5],
 *   "points": [[0, 0], [1, 2], [3, 1]],
 *   "inTangents": [[1, 0], [1, 1], [0, -1]],
 *   "outTangents": [[1, 0], [2, 0], [0, -1]] }
 * ```
 */
export interface SplineJSON {
  /** Always `'hermite-spline'`. */
  readonly format: typeof SPLINE_FORMAT;
  /** Always 1. */
  readonly version: typeof JSON_VERSION;
  /** Coordinates per point, 1 to `JSON_LIMITS.maxDimension`. */
  readonly dimension: number;
  /** Whether a last segment joins the last point back to the first. */
  readonly closed: boolean;
  /** Strictly increasing knots: one per point, one more when closed. */
  readonly knots: readonly number[];
  /** The points, at least 2, at most `JSON_LIMITS.maxPoints`. */
  readonly points: readonly (readonly number[])[];
  /** One tangent per point when each knot is C1; absent otherwise. */
  readonly tangents?: readonly (readonly number[])[];
  /** Incoming tangents, one per point, when some knot has in ≠ out; absent otherwise. */
  readonly inTangents?: readonly (readonly number[])[];
  /** Outgoing tangents, one per point, when some knot has in ≠ out; absent otherwise. */
  readonly outTangents?: readonly (readonly number[])[];
}

/**
 * Validated options for the `HermiteSpline` constructor, read from a {@link SplineJSON} (the same shape as
 * `HermiteSplineOptions`; vectors are `Float64Array` rows). Either `tangents`, or `inTangents` and `outTangents`.
 */
export interface SplineJSONOptions {
  /** The points. */
  readonly points: readonly Float64Array[];
  /** The tangents of a C1 spline, or undefined. */
  readonly tangents?: readonly Float64Array[];
  /** The incoming tangents, or undefined. */
  readonly inTangents?: readonly Float64Array[];
  /** The outgoing tangents, or undefined. */
  readonly outTangents?: readonly Float64Array[];
  /** The knots, or undefined for 0, 1, 2, …. */
  readonly knots?: Float64Array;
  /** Whether the spline is closed. */
  readonly closed: boolean;
}

const SPLINE_KEYS = [
  'format',
  'version',
  'dimension',
  'closed',
  'knots',
  'points',
  'tangents',
  'inTangents',
  'outTangents',
] as const;

function rows(flat: Float64Array, count: number, d: number): number[][] {
  return Array.from({ length: count }, (_, i) => Array.from(flat.subarray(i * d, i * d + d)));
}

function sameBits(a: Float64Array, b: Float64Array): boolean {
  if (a === b) return true;
  for (let i = 0; i < a.length; i++) if (!Object.is(a[i], b[i])) return false;
  return true;
}

/**
 * Throws if a spline is beyond {@link JSON_LIMITS} or has a segment whose coefficients are not finite, so a writer
 * never writes what cannot be read back.
 * @internal
 */
export function checkWritable(data: SplineData, path: string, root: string): void {
  const where = path === '' ? root : path;
  if (data.dimension > JSON_LIMITS.maxDimension) {
    throw new HermiteJSONRangeError(
      path,
      `${where} has dimension ${data.dimension}, more than JSON_LIMITS.maxDimension = ${JSON_LIMITS.maxDimension}`,
    );
  }
  if (data.count > JSON_LIMITS.maxPoints) {
    throw new HermiteJSONRangeError(
      path,
      `${where} has ${data.count} points, more than JSON_LIMITS.maxPoints = ${JSON_LIMITS.maxPoints}`,
    );
  }
  const c = data.coefficients;
  for (let i = 0; i < c.length; i++) {
    if (!Number.isFinite(c[i]!))
      throw new HermiteJSONRangeError(path, `${where} ${overflowMessage(Math.floor(i / (4 * data.dimension)))}`);
  }
}

/**
 * Writes one spline as {@link SplineJSON} (plain arrays of numbers, ready for `JSON.stringify`). `tangents` is written
 * when every in-tangent equals its out-tangent bit for bit, else `inTangents` and `outTangents`.
 * @throws HermiteJSONRangeError if the spline is beyond `JSON_LIMITS` (dimension or point count), or if a segment's
 *   power coefficients are not finite (the reader would reject it).
 * @example
 * ```ts
 * const s = new HermiteSpline({ points: [[0, 0], [2, 1]], tangents: [[1, 0], [1, 0]] });
 * splineToJSON(dataOf(s));
 * // { format: 'hermite-spline', version: 1, dimension: 2, closed: false, knots: [0, 1],
 * //   points: [[0, 0], [2, 1]], tangents: [[1, 0], [1, 0]] }
 * ```
 */
export function splineToJSON(data: SplineData): SplineJSON {
  checkWritable(data, '', 'spline');
  const { count, dimension: d } = data;
  const head = {
    format: SPLINE_FORMAT,
    version: JSON_VERSION,
    dimension: d,
    closed: data.closed,
    knots: Array.from(data.knots),
    points: rows(data.points, count, d),
  } as const;
  if (sameBits(data.inTangents, data.outTangents)) return { ...head, tangents: rows(data.outTangents, count, d) };
  return { ...head, inTangents: rows(data.inTangents, count, d), outTangents: rows(data.outTangents, count, d) };
}

function readVectors(
  reader: JSONReader,
  value: unknown,
  path: string,
  count: number,
  d: number,
  what: string,
): Float64Array {
  const list = reader.array(value, path, JSON_LIMITS.maxPoints, what, 'JSON_LIMITS.maxPoints');
  if (list.length !== count) {
    throw reader.rangeError(path, `must hold ${count} ${what}, one per point, got ${list.length}`);
  }
  const flat = new Float64Array(count * d);
  for (let i = 0; i < count; i++) {
    const rowPath = indexPath(path, i);
    const row = reader.array(list[i], rowPath, JSON_LIMITS.maxDimension, 'coordinates', 'JSON_LIMITS.maxDimension');
    if (row.length !== d) throw reader.rangeError(rowPath, `has ${row.length} coordinates, expected dimension = ${d}`);
    for (let k = 0; k < d; k++) flat[i * d + k] = reader.number(row[k], indexPath(rowPath, k));
  }
  return flat;
}

function views(flat: Float64Array, count: number, d: number): Float64Array[] {
  return Array.from({ length: count }, (_, i) => flat.subarray(i * d, i * d + d));
}

/**
 * Checks that every segment's knot span h = u_{i+1} − u_i and power coefficients (R0 = h·out_i, R1 = h·in_{i+1},
 * 3(P1 − P0) − 2R0 − R1, 2(P0 − P1) + R0 + R1) are finite doubles, as the spline computes them. The constructor does
 * not check this; without it, finite input such as knots ±1e308, or 1e308 tangents over a long span, would make
 * every evaluation ±Infinity or NaN. Magnitudes beyond `MAX_COORDINATE` are rejected too (docs/design.md §5).
 */
function checkFinite(reader: JSONReader, path: string, s: Omit<SplineData, 'coefficients'>): void {
  const { count, dimension: d, knots, points, inTangents, outTangents } = s;
  const segments = s.closed ? count : count - 1;
  for (let i = 0; i < segments; i++) {
    const h = knots[i + 1]! - knots[i]!;
    if (!Number.isFinite(h)) {
      throw reader.rangeError(indexPath(keyPath(path, 'knots'), i + 1), `− knots[${i}] overflows to ${h}`);
    }
    const next = nextIndex(i, count);
    for (let k = 0; k < d; k++) {
      const p0 = points[i * d + k]!;
      const p1 = points[next * d + k]!;
      const r0 = h * outTangents[i * d + k]!;
      const r1 = h * inTangents[next * d + k]!;
      const c2 = 3 * (p1 - p0) - 2 * r0 - r1;
      const c3 = 2 * (p0 - p1) + r0 + r1;
      if (!(Number.isFinite(r0) && Number.isFinite(r1) && Number.isFinite(c2) && Number.isFinite(c3))) {
        throw reader.rangeError(path, overflowMessage(i));
      }
      const big = Math.max(Math.abs(p0), Math.abs(r0), Math.abs(r1), Math.abs(c2), Math.abs(c3));
      if (big > MAX_COORDINATE) {
        throw reader.rangeError(
          path,
          `segment ${i} (knots[${i}] to knots[${i + 1}]) has a Hermite coefficient ${big} beyond ±MAX_COORDINATE = ${MAX_COORDINATE}`,
        );
      }
    }
  }
}

function overflowMessage(segment: number): string {
  return `segment ${segment} (knots[${segment}] to knots[${segment + 1}]) overflows: the Hermite coefficients from its points, tangents and knot span are not finite doubles`;
}

/**
 * Reads a {@link SplineJSON} at `path` with `reader` (for documents; `splineOptionsFromJSON` is the public entry).
 * @internal
 */
export function readSplineJSON(reader: JSONReader, value: unknown, path: string): SplineJSONOptions {
  const obj: JSONObject = reader.object(value, path);
  reader.header(obj, path, SPLINE_FORMAT, JSON_VERSION, (f) =>
    f === 'hermite' ? ' (that is a document of several splines: read it with parseDocument)' : '',
  );
  reader.keys(obj, path, SPLINE_KEYS);
  const d = reader.integer(
    reader.required(obj, path, 'dimension', `an integer in [1, ${JSON_LIMITS.maxDimension}]`),
    keyPath(path, 'dimension'),
    1,
    JSON_LIMITS.maxDimension,
  );
  const closedValue = reader.get(obj, 'closed');
  const closed = closedValue === undefined ? false : reader.boolean(closedValue, keyPath(path, 'closed'));

  const pointsPath = keyPath(path, 'points');
  const pointList = reader.array(
    reader.required(obj, path, 'points', 'an array of points'),
    pointsPath,
    JSON_LIMITS.maxPoints,
    'points',
    'JSON_LIMITS.maxPoints',
  );
  const count = pointList.length;
  if (count < 2) throw reader.rangeError(pointsPath, `must hold at least 2 points, got ${count}`);

  const tangents = reader.get(obj, 'tangents');
  const inValue = reader.get(obj, 'inTangents');
  const outValue = reader.get(obj, 'outTangents');
  if (tangents !== undefined && (inValue !== undefined || outValue !== undefined)) {
    throw reader.rangeError(
      keyPath(path, inValue !== undefined ? 'inTangents' : 'outTangents'),
      'cannot be given with tangents: give either tangents, or inTangents and outTangents',
    );
  }
  if (tangents === undefined && (inValue === undefined || outValue === undefined)) {
    const missing = inValue === outValue ? 'tangents' : inValue === undefined ? 'inTangents' : 'outTangents';
    reader.required(obj, path, missing, 'an array of tangents; give tangents, or inTangents and outTangents');
  }
  const knotCount = closed ? count + 1 : count;
  reader.spend(count * d * (tangents === undefined ? 3 : 2) + knotCount, path);

  const points = readVectors(reader, pointList, pointsPath, count, d, 'points');
  let inTangents: Float64Array;
  let outTangents: Float64Array;
  if (tangents !== undefined) {
    inTangents = outTangents = readVectors(reader, tangents, keyPath(path, 'tangents'), count, d, 'tangents');
  } else {
    inTangents = readVectors(reader, inValue, keyPath(path, 'inTangents'), count, d, 'tangents');
    outTangents = readVectors(reader, outValue, keyPath(path, 'outTangents'), count, d, 'tangents');
  }

  const knotValue = reader.get(obj, 'knots');
  let knots: Float64Array | undefined;
  if (knotValue !== undefined) {
    const knotsPath = keyPath(path, 'knots');
    const list = reader.array(knotValue, knotsPath, JSON_LIMITS.maxPoints + 1, 'knots', 'JSON_LIMITS.maxPoints + 1');
    if (list.length !== knotCount) {
      const why = closed ? `one per point and one more for a closed spline` : 'one per point';
      throw reader.rangeError(knotsPath, `must hold ${knotCount} knots, ${why}, got ${list.length}`);
    }
    knots = new Float64Array(knotCount);
    for (let i = 0; i < knotCount; i++) {
      const at = indexPath(knotsPath, i);
      knots[i] = reader.number(list[i], at);
      if (i > 0 && !(knots[i]! > knots[i - 1]!)) {
        throw reader.rangeError(
          at,
          `= ${knots[i]} must be greater than knots[${i - 1}] = ${knots[i - 1]}: knots must be strictly increasing`,
        );
      }
    }
  }
  const allKnots = knots ?? Float64Array.from({ length: knotCount }, (_, i) => i);
  checkFinite(reader, path, { dimension: d, count, closed, knots: allKnots, points, inTangents, outTangents });

  const base = { points: views(points, count, d), closed, ...(knots === undefined ? {} : { knots }) };
  return tangents !== undefined
    ? { ...base, tangents: views(inTangents, count, d) }
    : { ...base, inTangents: views(inTangents, count, d), outTangents: views(outTangents, count, d) };
}

/**
 * Reads one spline's JSON form — a parsed object or JSON text — into validated options for the `HermiteSpline`
 * constructor: `new HermiteSpline(splineOptionsFromJSON(json))` is what `HermiteSpline.fromJSON(json)` does.
 * Strict: the {@link SplineJSON} keys only (`__proto__`, `constructor`, `prototype` and any other key are
 * rejected), `format` must be `'hermite-spline'` and `version` 1, every number finite, vectors of `dimension`
 * coordinates, at least 2 points, one tangent per point, knots strictly increasing (n, or n + 1 when closed), and
 * every segment's knot span and power coefficients finite doubles. Limits: {@link JSON_LIMITS}.
 * @throws HermiteJSONTypeError (a value of the wrong kind, a missing key) or HermiteJSONRangeError (a bad value, an
 *   unknown key or version, a limit), whose `path` is the JSON path of the first error and whose message starts with
 *   it, e.g. `points[5][1] must be a finite number, got "x"`; HermiteJSONSyntaxError for text that is not JSON.
 * @example
 * ```ts
 * const options = splineOptionsFromJSON('{"format":"hermite-spline","version":1,"dimension":1,' +
 *   '"points":[[0],[1]],"tangents":[[1],[1]]}');
 * new HermiteSpline(options).point(0.5); // Float64Array [0.5]
 * ```
 */
export function splineOptionsFromJSON(json: unknown): SplineJSONOptions {
  const value = typeof json === 'string' ? parseJSONText(json, 'spline') : json;
  return readSplineJSON(new JSONReader('spline'), value, '');
}

const SPLINE_PATH = /^(?:points|tangents|inTangents|outTangents|knots)(?:\[\d+\])*/;

/**
 * Reads one spline's JSON form at `path` and builds its data with the constructor's checks; their errors (none are
 * expected after the reader) get the path. For the readers of documents and paths.
 * @internal
 */
export function readSplineData(reader: JSONReader, value: unknown, path: string): SplineData {
  const options: SplineJSONOptions = readSplineJSON(reader, value, path);
  try {
    return splineDataFromOptions(options);
  } catch (error) {
    if (!(error instanceof TypeError || error instanceof RangeError)) throw error;
    const inner = SPLINE_PATH.exec(error.message)?.[0];
    const at = inner === undefined ? path : path === '' ? inner : `${path}.${inner}`;
    throw reader.rangeError(at, `is not a valid spline: ${error.message}`, { cause: error });
  }
}
