/**
 * The JSON form of a compound path, `'hermite-path'` version 1: its fill rule and its subpaths, each in the spline's
 * own JSON form (`'hermite-spline'` version 1, {@link SplineJSON}), so every double comes back bit for bit:
 *
 * ```json
 * { "format": "hermite-path", "version": 1, "fillRule": "evenodd",
 *   "subpaths": [ { "format": "hermite-spline", "version": 1, "dimension": 2, "closed": true,
 *                   "knots": [0, 1, 2, 3], "points": [[0, 0], [1, 0], [0, 1]],
 *                   "tangents": [[1, 0], [-1, 1], [0, -1]] } ] }
 * ```
 * Strict as the other readers: every key known, `format` and `version` checked first, `fillRule` `'nonzero'` or
 * `'evenodd'` (optional when read, default `'nonzero'`; always written), every subpath a valid 2-D spline, at most
 * `JSON_LIMITS.maxSplines` subpaths, and errors that name the JSON path (`subpaths[2].points[5][1] …`).
 * @module
 */
import { describe } from '../base/validate.ts';
import type { SplineData } from '../core/spline-data.ts';
import { createPathData, FILL_RULES, type FillRule, type PathData } from '../path/path-data.ts';
import { JSON_VERSION, type SplineJSON, splineToJSON } from './json.ts';
import { readSplineData } from './json-document.ts';
import { indexPath, JSON_LIMITS, JSONReader, keyPath, parseJSONText } from './json-read.ts';

/** The `format` of a path's JSON form. */
export const PATH_FORMAT = 'hermite-path';

/** A compound path as JSON, `'hermite-path'` version 1 (see the module comment). */
export interface PathJSON {
  /** Always `'hermite-path'`. */
  readonly format: typeof PATH_FORMAT;
  /** Always 1. */
  readonly version: typeof JSON_VERSION;
  /** `'nonzero'` or `'evenodd'`. */
  readonly fillRule: FillRule;
  /** The subpaths in drawing order, each a 2-D spline's JSON form; at most `JSON_LIMITS.maxSplines`. */
  readonly subpaths: readonly SplineJSON[];
}

const PATH_KEYS = ['format', 'version', 'fillRule', 'subpaths'];

/**
 * The JSON form of path data: the fill rule and each subpath's `splineToJSON`. Lossless (but −0, as JSON).
 * @throws HermiteJSONRangeError naming `subpaths[i]…` for a subpath the reader would refuse (beyond the limits).
 * @example
 * ```ts
 * pathToJSON(data); // { format: 'hermite-path', version: 1, fillRule: 'nonzero', subpaths: [...] }
 * ```
 */
export function pathToJSON(data: PathData): PathJSON {
  if (data.subpaths.length > JSON_LIMITS.maxSplines) {
    throw new JSONReader('path').rangeError(
      'subpaths',
      `holds ${data.subpaths.length} subpaths, more than JSON_LIMITS.maxSplines = ${JSON_LIMITS.maxSplines}`,
    );
  }
  return {
    format: PATH_FORMAT,
    version: JSON_VERSION,
    fillRule: data.fillRule,
    subpaths: data.subpaths.map((s) => splineToJSON(s)),
  };
}

/**
 * Reads a {@link PathJSON} at `path` with `reader` (for documents; {@link pathDataFromJSON} is the entry point).
 * @internal
 */
export function readPathJSON(reader: JSONReader, value: unknown, path: string): PathData {
  const obj = reader.object(value, path);
  reader.header(obj, path, PATH_FORMAT, JSON_VERSION, (f) =>
    f === 'hermite-spline' ? ' (that is a single spline: read it with HermiteSpline.fromJSON)' : '',
  );
  reader.keys(obj, path, PATH_KEYS);
  const rule = reader.get(obj, 'fillRule');
  const rulePath = keyPath(path, 'fillRule');
  let fillRule: FillRule = 'nonzero';
  if (rule !== undefined) {
    if (typeof rule !== 'string') throw reader.typeError(rulePath, "'nonzero' or 'evenodd'", rule);
    if (!(FILL_RULES as readonly string[]).includes(rule)) {
      throw reader.rangeError(rulePath, `must be 'nonzero' or 'evenodd', got ${describe(rule)}`);
    }
    fillRule = rule as FillRule;
  }
  const listPath = keyPath(path, 'subpaths');
  const list = reader.array(
    reader.required(obj, path, 'subpaths', 'an array of splines'),
    listPath,
    JSON_LIMITS.maxSplines,
    'subpaths',
    'JSON_LIMITS.maxSplines',
  );
  const subpaths: SplineData[] = [];
  for (let i = 0; i < list.length; i++) {
    const at = indexPath(listPath, i);
    const data = readSplineData(reader, list[i], at);
    if (data.dimension !== 2) {
      throw reader.rangeError(keyPath(at, 'dimension'), `must be 2 for a subpath of a path, got ${data.dimension}`);
    }
    subpaths.push(data);
  }
  return createPathData(subpaths, fillRule);
}

/**
 * Reads a path's JSON form — a parsed object or JSON text of at most `JSON_LIMITS.maxLength` characters — into
 * validated path data (`HermitePath.fromJSON` wraps it).
 * @throws HermiteJSONTypeError / HermiteJSONRangeError whose `path` is the JSON path of the first error (e.g.
 *   `subpaths[1].points[0][1] must be a finite number, got "x"`); HermiteJSONSyntaxError for text that is not JSON.
 * @example
 * ```ts
 * pathDataFromJSON('{"format":"hermite-path","version":1,"subpaths":[]}').subpaths.length; // 0
 * ```
 */
export function pathDataFromJSON(json: unknown): PathData {
  const value = typeof json === 'string' ? parseJSONText(json, 'path') : json;
  return readPathJSON(new JSONReader('path'), value, '');
}
