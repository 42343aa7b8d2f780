/**
 * The optional parts of a document entry: `interpolation`, the record of the tangent rule that made the spline, and
 * `meta`, flat free-form notes. Both are validated strictly and returned frozen; see `json-document.ts`.
 * @module
 */

import { describe } from '../base/validate.ts';
import type { SplineData } from '../core/spline-data.ts';
import { TANGENT_METHODS, TANGENT_RULES, type TangentMethod } from '../tangents/index.ts';
import { type InterpolateOptions, interpolateData } from '../tangents/interpolate.ts';
import { FORBIDDEN_KEYS, indexPath, JSON_LIMITS, type JSONObject, type JSONReader, keyPath } from './json-read.ts';

/** A value of a `meta` object: a string, a finite number, a boolean or null. */
export type JSONPrimitive = string | number | boolean | null;

/**
 * Free-form notes of an application: at most `JSON_LIMITS.maxMetaKeys` keys of 1 to `maxMetaKeyLength` characters
 * (not `__proto__`, `constructor` or `prototype`), each a {@link JSONPrimitive} (strings up to
 * `maxMetaStringLength`). Flat by design: no nested objects or arrays.
 */
export type JSONMeta = Readonly<Record<string, JSONPrimitive>>;

/**
 * The tangent rule that made an entry's spline, as `HermiteSpline.interpolate` options without `knots` and
 * `closed` (those come from the spline): `method`, `alpha`, the rule's own options (`tension` for cardinal;
 * `tension`, `continuity` and `bias` for kochanek-bartels: one number or one per point), and `ends` for an open
 * spline (`'natural'`, `'not-a-knot'` or `[startTangent, endTangent]`). It is a record for re-interpolation: the
 * spline's own tangents are what the document draws, and they may have been edited since.
 * To re-interpolate: `HermiteSpline.interpolate(points, { ...interpolation, closed: spline.closed,
 * knots: interpolation.alpha === undefined ? spline.knots : undefined })`.
 */
export interface SplineInterpolation {
  /** The rule. */
  readonly method: TangentMethod;
  /** Knots from chord lengths, α ∈ [0, 1]; absent when the spline's knots were given. */
  readonly alpha?: number;
  /** Cardinal or Kochanek–Bartels tension: one number or one per point. */
  readonly tension?: number | readonly number[];
  /** Kochanek–Bartels continuity in [−1, 1]: one number or one per point. */
  readonly continuity?: number | readonly number[];
  /** Kochanek–Bartels bias in [−1, 1]: one number or one per point. */
  readonly bias?: number | readonly number[];
  /** End conditions of an open spline; absent for a closed one. */
  readonly ends?: 'natural' | 'not-a-knot' | readonly [readonly number[], readonly number[]];
}

const PER_POINT = ['tension', 'continuity', 'bias'];
/** Ranges of the per-point options by rule (docs/design.md §5: TCB in [−1, 1]); other rules take any finite number. */
const PER_POINT_RANGE: Partial<Record<TangentMethod, readonly [number, number]>> = { 'kochanek-bartels': [-1, 1] };
function rows(data: SplineData): Float64Array[] {
  const d = data.dimension;
  return Array.from({ length: data.count }, (_, i) => data.points.subarray(i * d, i * d + d));
}

function readNumbers(reader: JSONReader, value: unknown, path: string, count: number, range?: readonly number[]) {
  const check = (x: unknown, at: string) => {
    const v = reader.number(x, at);
    if (range !== undefined && (v < range[0]! || v > range[1]!)) {
      throw reader.rangeError(at, `must be in [${range[0]}, ${range[1]}], got ${describe(v)}`);
    }
    return v;
  };
  if (typeof value === 'number') return check(value, path);
  if (!Array.isArray(value)) throw reader.typeError(path, `a number or an array of ${count} numbers`, value);
  if (value.length !== count) {
    throw reader.rangeError(path, `must be one number or ${count} numbers, one per point, got ${value.length}`);
  }
  const list: readonly unknown[] = value;
  reader.spend(count, path);
  return Object.freeze(list.map((x, i) => check(x, indexPath(path, i))));
}

/** Reads an entry's `interpolation` for the spline `data`, and checks that the rule can be applied to it. */
export function readInterpolation(
  reader: JSONReader,
  value: unknown,
  path: string,
  data: SplineData,
): SplineInterpolation {
  const obj = reader.object(value, path);
  const choices = TANGENT_METHODS.map((m) => `'${m}'`).join(', ');
  const mPath = keyPath(path, 'method');
  const m = reader.required(obj, path, 'method', `one of ${choices}`);
  if (typeof m !== 'string') throw reader.typeError(mPath, `one of ${choices}`, m);
  if (!(TANGENT_METHODS as readonly string[]).includes(m)) {
    throw reader.rangeError(mPath, `must be one of ${choices}, got ${describe(m)}`);
  }
  const method = m as TangentMethod;
  const rule = TANGENT_RULES[method];
  reader.keys(obj, path, ['method', 'alpha', 'ends', ...rule.options]);
  const out: Record<string, unknown> = { method };
  const alpha = reader.get(obj, 'alpha');
  if (alpha !== undefined) {
    const at = keyPath(path, 'alpha');
    const a = reader.number(alpha, at);
    if (a < 0 || a > 1) throw reader.rangeError(at, `must be in [0, 1], got ${describe(a)}`);
    out.alpha = a;
  }
  for (const key of rule.options) {
    const v = reader.get(obj, key);
    if (v === undefined) continue;
    if (PER_POINT.includes(key))
      out[key] = readNumbers(reader, v, keyPath(path, key), data.count, PER_POINT_RANGE[method]);
    else if (v === null || typeof v === 'boolean' || typeof v === 'string' || typeof v === 'number') out[key] = v;
    else throw reader.typeError(keyPath(path, key), 'a string, a number, a boolean or null', v);
  }
  const ends = reader.get(obj, 'ends');
  if (ends !== undefined) {
    const at = keyPath(path, 'ends');
    if (data.closed) throw reader.rangeError(at, 'must be omitted for a closed spline (closure comes from the spline)');
    let kind: string;
    if (ends === 'natural' || ends === 'not-a-knot') {
      kind = ends;
      out.ends = ends;
    } else if (Array.isArray(ends)) {
      if (ends.length !== 2) throw reader.rangeError(at, `must be [startTangent, endTangent], got ${describe(ends)}`);
      reader.spend(2 * data.dimension, at);
      const vector = (i: number) => {
        const vPath = indexPath(at, i);
        const v = reader.array(ends[i], vPath, data.dimension, 'coordinates', 'the dimension');
        if (v.length !== data.dimension) {
          throw reader.rangeError(vPath, `has ${v.length} coordinates, expected dimension = ${data.dimension}`);
        }
        return Object.freeze(v.map((x, k) => reader.number(x, indexPath(vPath, k))));
      };
      kind = 'clamped';
      out.ends = Object.freeze([vector(0), vector(1)]);
    } else {
      const expected = "'natural', 'not-a-knot' or [startTangent, endTangent]";
      if (typeof ends === 'string') throw reader.rangeError(at, `must be ${expected}, got ${describe(ends)}`);
      throw reader.typeError(at, expected, ends);
    }
    if (!(rule.ends as readonly string[]).includes(kind)) {
      throw reader.rangeError(at, `= ${describe(ends)} is not supported by method '${method}'`);
    }
  }
  // Replay the rule on the spline's points, so a record that cannot be applied (too few points for the rule,
  // coincident points with alpha > 0, …) is rejected here rather than when the editor re-interpolates.
  try {
    const knots = out.alpha === undefined ? data.knots : undefined;
    interpolateData(rows(data), { ...out, knots, closed: data.closed } as InterpolateOptions);
  } catch (error) {
    if (!(error instanceof TypeError || error instanceof RangeError)) throw error;
    throw reader.rangeError(path, `cannot be applied to this spline: ${error.message}`, { cause: error });
  }
  return Object.freeze(out) as unknown as SplineInterpolation;
}

/** Reads a `meta` object: flat, at most `JSON_LIMITS.maxMetaKeys` keys, primitive values. */
export function readMeta(reader: JSONReader, value: unknown, path: string): JSONMeta {
  const obj: JSONObject = reader.object(value, path);
  const keys = Object.keys(obj);
  const { maxMetaKeys, maxMetaKeyLength, maxMetaStringLength } = JSON_LIMITS;
  if (keys.length > maxMetaKeys) {
    throw reader.rangeError(path, `has ${keys.length} keys, more than JSON_LIMITS.maxMetaKeys = ${maxMetaKeys}`);
  }
  const entries: [string, JSONPrimitive][] = [];
  for (const key of keys) {
    const at = keyPath(path, key);
    if (FORBIDDEN_KEYS.includes(key)) throw reader.rangeError(at, 'is not allowed');
    if (key.length < 1 || key.length > maxMetaKeyLength) {
      throw reader.rangeError(at, `is not a valid key: meta keys have 1 to ${maxMetaKeyLength} characters`);
    }
    const v = obj[key];
    if (v === null || typeof v === 'boolean') entries.push([key, v]);
    else if (typeof v === 'number') entries.push([key, reader.number(v, at)]);
    else if (typeof v === 'string') {
      entries.push([key, reader.string(v, at, 0, maxMetaStringLength, 'JSON_LIMITS.maxMetaStringLength')]);
    } else throw reader.typeError(at, 'a string, a finite number, a boolean or null', v);
  }
  return Object.freeze(Object.fromEntries(entries));
}
