/**
 * Input validation shared by every constructor and option parser.
 *
 * Every check throws a `TypeError` (wrong kind of value) or a `RangeError` (right kind, bad value) whose message
 * names the argument, the index and the offending value, e.g. `points[3][1] must be a finite number, got NaN`.
 * docs/design.md §5 lists the cases.
 * @module
 */
import { MAX_POINTS, MAX_SAMPLES } from './constants.ts';

/** Formats a value for an error message: strings quoted, numbers as written, objects by their type. */
export function describe(value: unknown): string {
  if (typeof value === 'string') return JSON.stringify(value.length > 40 ? `${value.slice(0, 40)}…` : value);
  if (typeof value === 'number') return Object.is(value, -0) ? '-0' : String(value);
  if (value === null) return 'null';
  if (value === undefined) return 'undefined';
  if (Array.isArray(value)) return `an array of length ${value.length}`;
  if (ArrayBuffer.isView(value)) return `a ${value.constructor.name}`;
  return typeof value === 'object' ? 'an object' : String(value);
}

/**
 * Checks that `value` is a finite number. `name` is the path used in the message, e.g. `points[2][0]`.
 * @throws TypeError if it is not a number; RangeError if it is NaN or ±Infinity.
 */
export function finiteNumber(value: unknown, name: string): number {
  if (typeof value !== 'number') throw new TypeError(`${name} must be a finite number, got ${describe(value)}`);
  if (!Number.isFinite(value)) throw new RangeError(`${name} must be a finite number, got ${describe(value)}`);
  return value;
}

/**
 * Checks that every entry of `list` is a finite number; the message names `name[j]` and the value of the first that is
 * not. The name is only formatted on failure, so a long list costs one type test per entry.
 * @throws TypeError (not a number) / RangeError (NaN or ±∞).
 */
export function finiteEntries(list: ArrayLike<unknown>, name: string): void {
  for (let j = 0; j < list.length; j++) {
    const x = list[j];
    if (typeof x !== 'number' || !Number.isFinite(x)) finiteNumber(x, `${name}[${j}]`);
  }
}

/** Checks `lo ≤ value ≤ hi` for a finite number. @throws TypeError or RangeError naming `name`. */
export function numberInRange(value: unknown, name: string, lo: number, hi: number): number {
  const x = finiteNumber(value, name);
  if (x < lo || x > hi) throw new RangeError(`${name} must be in [${lo}, ${hi}], got ${describe(x)}`);
  return x;
}

function isArrayLike(value: unknown): value is ArrayLike<unknown> {
  if (typeof value === 'string' || value === null || value === undefined) return false;
  if (Array.isArray(value) || ArrayBuffer.isView(value)) return true;
  return typeof value === 'object' && typeof (value as { length?: unknown }).length === 'number';
}

/** Checks that `value` is array-like (an Array, a typed array, or an object with a numeric `length`). */
export function arrayLike(value: unknown, name: string): ArrayLike<unknown> {
  if (!isArrayLike(value)) throw new TypeError(`${name} must be an array, got ${describe(value)}`);
  return value;
}

/**
 * Reads one vector into a new `Float64Array`.
 * @param dimension the required length, or `undefined` to accept any length ≥ 1.
 * @throws TypeError / RangeError naming `name[k]` for a bad coordinate, and `name` for a wrong length.
 */
export function readVector(value: unknown, name: string, dimension?: number): Float64Array {
  const v = arrayLike(value, name);
  if (dimension === undefined ? v.length < 1 : v.length !== dimension) {
    const want = dimension === undefined ? 'at least 1' : String(dimension);
    throw new RangeError(`${name} must have ${want} coordinates, got ${v.length}`);
  }
  const out = new Float64Array(v.length);
  for (let k = 0; k < v.length; k++) out[k] = finiteNumber(v[k], `${name}[${k}]`);
  return out;
}

/** Flat, validated point data: `data[i·dimension + k]` is coordinate k of point i. */
export interface FlatPoints {
  /** Number of points. */
  readonly count: number;
  /** Coordinates per point, ≥ 1. */
  readonly dimension: number;
  /** `count·dimension` coordinates, point-major. */
  readonly data: Float64Array;
}

/**
 * Reads a list of points, all of one dimension, into flat storage.
 * @param minCount the fewest points accepted; `why` says who needs them (e.g. `"method 'natural'"`).
 * @param dimension if given, every point must have it (e.g. tangents must match their points).
 * @throws TypeError / RangeError naming the point and coordinate index, e.g. `points[3][1]`.
 */
export function readPoints(
  value: unknown,
  name: string,
  minCount: number,
  why = 'a spline',
  dimension?: number,
): FlatPoints {
  const list = arrayLike(value, name);
  if (list.length < minCount) {
    throw new RangeError(`${name} must hold at least ${minCount} points for ${why}, got ${list.length}`);
  }
  if (list.length > MAX_POINTS) {
    throw new RangeError(`${name} must hold at most ${MAX_POINTS} points (MAX_POINTS), got ${list.length}`);
  }
  if (list.length === 0) return { count: 0, dimension: dimension ?? 0, data: new Float64Array(0) };
  const first = arrayLike(list[0], `${name}[0]`);
  const dim = dimension ?? first.length;
  if (dim < 1) throw new RangeError(`${name}[0] must have at least 1 coordinate, got 0`);
  const data = new Float64Array(list.length * dim);
  for (let i = 0; i < list.length; i++) {
    const p = arrayLike(list[i], `${name}[${i}]`);
    if (p.length !== dim) {
      const source = dimension === undefined ? `, the dimension of ${name}[0]` : '';
      throw new RangeError(`${name}[${i}] has ${p.length} coordinates, expected ${dim}${source}`);
    }
    for (let k = 0; k < dim; k++) data[i * dim + k] = finiteNumber(p[k], `${name}[${i}][${k}]`);
  }
  return { count: list.length, dimension: dim, data };
}

/**
 * Reads strictly increasing knots.
 * @param count the required number of knots.
 * @throws RangeError naming the first knot that does not increase, e.g. `knots[3] = 2 must be greater than knots[2] = 2`.
 */
export function readKnots(value: unknown, name: string, count: number): Float64Array {
  const list = arrayLike(value, name);
  if (list.length !== count) throw new RangeError(`${name} must hold ${count} values, got ${list.length}`);
  const out = new Float64Array(count);
  for (let i = 0; i < count; i++) {
    out[i] = finiteNumber(list[i], `${name}[${i}]`);
    if (i > 0 && !(out[i]! > out[i - 1]!)) {
      throw new RangeError(
        `${name}[${i}] = ${describe(out[i])} must be greater than ${name}[${i - 1}] = ${describe(out[i - 1])}: knots must be strictly increasing`,
      );
    }
  }
  return out;
}

/**
 * Reads a per-point parameter given as one number or as one number per point, each in [lo, hi].
 * @returns a `Float64Array` of length `count`.
 */
export function readPerPoint(value: unknown, name: string, count: number, lo: number, hi: number): Float64Array {
  const out = new Float64Array(count);
  if (typeof value === 'number' || !isArrayLike(value)) {
    out.fill(numberInRange(value, name, lo, hi));
    return out;
  }
  if (value.length !== count)
    throw new RangeError(`${name} must be one number or ${count} numbers, got ${value.length}`);
  for (let i = 0; i < count; i++) out[i] = numberInRange(value[i], `${name}[${i}]`, lo, hi);
  return out;
}

/** Checks that `value` is one of `allowed`. @throws RangeError (or TypeError for a non-string) listing the choices. */
export function oneOf<T extends string>(value: unknown, name: string, allowed: readonly T[]): T {
  if (typeof value !== 'string') {
    throw new TypeError(`${name} must be one of ${allowed.map((a) => `'${a}'`).join(', ')}, got ${describe(value)}`);
  }
  if (!(allowed as readonly string[]).includes(value)) {
    throw new RangeError(`${name} must be one of ${allowed.map((a) => `'${a}'`).join(', ')}, got ${describe(value)}`);
  }
  return value as T;
}

/**
 * Rejects keys of an options object that are not in `known`, so a misspelt option never passes silently.
 * @throws RangeError naming the unknown key.
 */
export function knownKeys(options: object, name: string, known: readonly string[]): void {
  for (const key of Object.keys(options)) {
    if (!known.includes(key)) {
      throw new RangeError(`${name}.${key} is not a known option; expected one of ${known.join(', ')}`);
    }
  }
}

/**
 * Checks a caller's output array: a `Float64Array` of at least `length` entries (longer is fine; only the first
 * `length` are written). Use {@link outVector} where `out` is optional.
 * @throws TypeError naming `name`, the length needed and the value, e.g.
 *   `out must be a Float64Array of length ≥ 6, got a Float32Array`.
 * @example
 * ```ts
 * checkOutVector(new Float64Array(4), 3); // the same array
 * ```
 */
export function checkOutVector(out: unknown, length: number, name = 'out'): Float64Array {
  if (!(out instanceof Float64Array) || out.length < length) {
    throw new TypeError(`${name} must be a Float64Array of length ≥ ${length}, got ${describe(out)}`);
  }
  return out;
}

/**
 * An optional output array: `out` checked by {@link checkOutVector}, or a new zeroed `Float64Array(length)` when it is
 * `undefined`.
 * @throws TypeError naming `name` as {@link checkOutVector}.
 * @example
 * ```ts
 * outVector(undefined, 2); // Float64Array [0, 0]
 * ```
 */
export function outVector(out: Float64Array | undefined, length: number, name = 'out'): Float64Array {
  return out === undefined ? new Float64Array(length) : checkOutVector(out, length, name);
}

/**
 * Checks a derivative order: an integer ≥ 0 (0 is the value itself; orders above a polynomial's degree give 0).
 * @throws RangeError naming `name` and the value, for any other value (non-numbers too), e.g.
 *   `order must be an integer ≥ 0, got 1.5`.
 * @example
 * ```ts
 * checkOrder(2); // 2
 * ```
 */
export function checkOrder(order: unknown, name = 'order'): number {
  if (typeof order !== 'number' || !Number.isInteger(order) || order < 0) {
    throw new RangeError(`${name} must be an integer ≥ 0, got ${describe(order)}`);
  }
  return order;
}

/**
 * An optional output array of an exact size (a matrix, one segment's geometry): `out` itself when it is a
 * `Float64Array` of exactly `length` entries, a new zeroed one when it is `undefined`.
 * @throws TypeError if `out` is not a `Float64Array`, RangeError if its length differs, both naming `name`, e.g.
 *   `out must be a Float64Array of length 4, got one of length 3`.
 * @example
 * ```ts
 * exactOutVector(undefined, 16); // a new Float64Array(16)
 * ```
 */
export function exactOutVector(out: Float64Array | undefined, length: number, name = 'out'): Float64Array {
  if (out === undefined) return new Float64Array(length);
  if (!(out instanceof Float64Array)) {
    throw new TypeError(`${name} must be a Float64Array of length ${length}, got ${describe(out)}`);
  }
  if (out.length !== length) {
    throw new RangeError(`${name} must be a Float64Array of length ${length}, got one of length ${out.length}`);
  }
  return out;
}

/**
 * Reads a sample count: an integer in [min, MAX_SAMPLES] (`MAX_SAMPLES` = 10⁷, base/constants.ts).
 * @throws RangeError naming `name`, the range and the value.
 */
export function sampleCount(value: unknown, name = 'count', min = 2): number {
  if (typeof value !== 'number' || !Number.isInteger(value) || value < min) {
    throw new RangeError(`${name} must be an integer ≥ ${min}, got ${describe(value)}`);
  }
  if (value > MAX_SAMPLES) {
    throw new RangeError(`${name} must be at most MAX_SAMPLES = ${MAX_SAMPLES}, got ${describe(value)}`);
  }
  return value;
}
