/**
 * The one strict reader of JSON input, behind every importer: documents and splines (`json.ts`,
 * `json-document.ts`: `splineOptionsFromJSON`, `splineFromJSON`, `parseDocument`), keyframe tracks and clips
 * (`animation/track-json.ts`, `animation/clip.ts`: `KeyframeTrack.fromJSON`, `Clip.fromJSON`) and glTF
 * (`gltf-read.ts`, `animation/gltf-import.ts`, `sweep/glb-mesh.ts`: `importGLTF`, `parseGLB`): the one JSON text
 * parser (`parseJSONText`: length limit, syntax errors with the position), size limits, the error classes that
 * carry a JSON path, and small checks for each kind of JSON value.
 *
 * The reader walks the fixed schema, never the input's own shape, so its depth is bounded (document → entry →
 * spline → point → coordinate) whatever the input's nesting; free-form values (document extensions,
 * `json-value.ts`) are read to at most `JSON_LIMITS.maxExtensionDepth` levels. It reads only the keys the schema
 * knows, with own-property checks, and never copies an input key onto an object.
 * @module
 */
import { describe } from '../base/validate.ts';

/** The size limits of the JSON importers and writers; see {@link JSON_LIMITS}. */
export interface JSONLimits {
  /** Characters (UTF-16 code units) of a JSON string: 16 MiB = 16,777,216. */
  readonly maxLength: number;
  /** Entries in one document: 10,000. */
  readonly maxSplines: number;
  /** Points of one spline: 1,000,000. */
  readonly maxPoints: number;
  /** Coordinates per point: 64. */
  readonly maxDimension: number;
  /**
   * Numbers in one document or spline — coordinates of points and tangents, knots and interpolation values
   * together — 2²⁴ = 16,777,216 (a `maxLength` string cannot hold more than half of that), checked before they are read.
   */
  readonly maxNumbers: number;
  /** Characters of an entry's `name`: 1,000. */
  readonly maxNameLength: number;
  /** Keys of one `meta` object: 100. */
  readonly maxMetaKeys: number;
  /** Characters of one `meta` key: 100. */
  readonly maxMetaKeyLength: number;
  /** Characters of one `meta` string value: 10,000. */
  readonly maxMetaStringLength: number;
  /** Names in one `extensions` object (of the document or of an entry): 100. */
  readonly maxExtensions: number;
  /** Characters of an extension name (`namespace.name`): 100. */
  readonly maxExtensionNameLength: number;
  /** Levels of arrays and objects nested in one extension value: 32 (a number alone is 0, `[[1]]` is 2). */
  readonly maxExtensionDepth: number;
  /**
   * JSON values — each null, boolean, number, string, array and object — in all the extensions of one document:
   * 2²⁰ = 1,048,576, counted before they are read.
   */
  readonly maxExtensionValues: number;
  /** Characters of an object key inside an extension value: 1,000. */
  readonly maxExtensionKeyLength: number;
  /**
   * Keys of any one JSON object in the text: 100,000. Checked by a linear pre-scan of the text before `JSON.parse`
   * builds anything, so that an object with millions of keys (a `meta` of 10⁶ keys is 12 MB) is rejected at once
   * instead of after building it; the tighter per-kind limits (`maxMetaKeys`, `maxExtensions`) apply afterwards.
   */
  readonly maxObjectKeys: number;
  /** Characters of one string inside an extension value: 2²⁰ = 1,048,576. */
  readonly maxExtensionStringLength: number;
}

/**
 * The limits every JSON importer enforces (frozen). Writers enforce them too, so whatever is written can be read
 * back. Beyond a limit, an importer throws a {@link HermiteJSONRangeError} that names the limit, e.g.
 * `splines has 10001 splines, more than JSON_LIMITS.maxSplines = 10000`.
 * @example
 * ```ts
 * if (text.length > JSON_LIMITS.maxLength) console.warn('too large to open');
 * ```
 */
export const JSON_LIMITS: JSONLimits = Object.freeze({
  maxLength: 16 * 1024 * 1024,
  maxSplines: 10_000,
  maxPoints: 1_000_000,
  maxDimension: 64,
  maxNumbers: 16 * 1024 * 1024,
  maxNameLength: 1000,
  maxMetaKeys: 100,
  maxMetaKeyLength: 100,
  maxMetaStringLength: 10_000,
  maxExtensions: 100,
  maxExtensionNameLength: 100,
  maxExtensionDepth: 32,
  maxExtensionValues: 1 << 20,
  maxExtensionKeyLength: 1000,
  maxExtensionStringLength: 1 << 20,
  maxObjectKeys: 100_000,
});

/**
 * A JSON value of the wrong kind: a string where a number belongs, a missing required key, `null` for an object.
 * `path` is the JSON path of the offending value, e.g. `splines[2].spline.points[5][1]` (`''` for the root), and the
 * message starts with it (or with the root's name, `document` or `spline`).
 * @example
 * ```ts
 * try { parseDocument(text); } catch (e) { if (e instanceof HermiteJSONTypeError) highlight(e.path); }
 * ```
 */
export class HermiteJSONTypeError extends TypeError {
  /** Always `'HermiteJSONTypeError'`. */
  override readonly name = 'HermiteJSONTypeError';
  /** The JSON path of the offending value, e.g. `splines[2].spline.points[5][1]`; `''` is the root. */
  readonly path: string;
  /** An error at `path` with the given message (which should start with the path). */
  constructor(path: string, message: string, options?: ErrorOptions) {
    super(message, options);
    this.path = path;
  }
}

/**
 * A JSON value of the right kind but a bad value: an unknown or forbidden key (`__proto__`, `constructor`,
 * `prototype`), an unknown `format` or `version`, a non-finite number, knots that do not increase, wrong counts or
 * dimensions, or a size limit of {@link JSON_LIMITS}. `path` as for {@link HermiteJSONTypeError}.
 * @example
 * ```ts
 * try { parseDocument('{"format":"hermite","version":9,"splines":[]}'); }
 * catch (e) { e instanceof HermiteJSONRangeError && e.path; } // 'version'
 * ```
 */
export class HermiteJSONRangeError extends RangeError {
  /** Always `'HermiteJSONRangeError'`. */
  override readonly name = 'HermiteJSONRangeError';
  /** The JSON path of the offending value; `''` is the root (the whole input, e.g. for the length limit). */
  readonly path: string;
  /** An error at `path` with the given message (which should start with the path). */
  constructor(path: string, message: string, options?: ErrorOptions) {
    super(message, options);
    this.path = path;
  }
}

/**
 * A string given to an importer that is not JSON text. `position` is the 0-based character offset of the error
 * when the engine reports one (V8 does), and the original `SyntaxError` is the `cause`; `path` is always `''`.
 * @example
 * ```ts
 * try { parseDocument('{"format": '); } catch (e) { e instanceof HermiteJSONSyntaxError && e.position; }
 * ```
 */
export class HermiteJSONSyntaxError extends SyntaxError {
  /** Always `'HermiteJSONSyntaxError'`. */
  override readonly name = 'HermiteJSONSyntaxError';
  /** Always `''`: the text as a whole. */
  readonly path: string = '';
  /** The character offset of the error, if the engine's message gives one. */
  readonly position: number | undefined;
  /** An error at character `position` (if known) with the given message. */
  constructor(message: string, position: number | undefined, options?: ErrorOptions) {
    super(message, options);
    this.position = position;
  }
}

/** Any error the JSON importers throw for bad input; each has a `path`. */
export type HermiteJSONError = HermiteJSONTypeError | HermiteJSONRangeError | HermiteJSONSyntaxError;

/** Keys that are rejected everywhere, even in free-form `meta` objects. */
export const FORBIDDEN_KEYS: readonly string[] = ['__proto__', 'constructor', 'prototype'];

const IDENTIFIER = /^[A-Za-z_$][\w$]*$/;

/** The path of `key` inside the object at `path`: `a.b`, or `a["odd key"]` when the key is not an identifier. */
export function keyPath(path: string, key: string): string {
  if (IDENTIFIER.test(key)) return path === '' ? key : `${path}.${key}`;
  return `${path}[${JSON.stringify(key.length > 40 ? `${key.slice(0, 40)}…` : key)}]`;
}

/** The path of element `i` of the array at `path`. */
export function indexPath(path: string, i: number): string {
  return `${path}[${i}]`;
}

/** A JSON object as the reader sees it: only its own enumerable string keys matter. */
export type JSONObject = { readonly [key: string]: unknown };

/**
 * Checks one kind of JSON value at a time, naming the path in every error, and counts the numbers read against
 * `JSON_LIMITS.maxNumbers`. One reader serves one call (one document or one spline).
 */
export class JSONReader {
  /** The name of the root in messages, e.g. `document`. */
  readonly root: string;
  #numbers = 0;
  #values = 0;

  constructor(root: string) {
    this.root = root;
  }

  /** How the path reads in a message. */
  label(path: string): string {
    return path === '' ? this.root : path;
  }

  /** A TypeError: `<path> must be <expected>, got <value>`. */
  typeError(path: string, expected: string, value: unknown): HermiteJSONTypeError {
    return new HermiteJSONTypeError(path, `${this.label(path)} must be ${expected}, got ${describe(value)}`);
  }

  /** A RangeError: `<path> <message>`. */
  rangeError(path: string, message: string, options?: ErrorOptions): HermiteJSONRangeError {
    return new HermiteJSONRangeError(path, `${this.label(path)} ${message}`, options);
  }

  /** Counts `count` more numbers against the limit. */
  spend(count: number, path: string): void {
    this.#numbers += count;
    if (this.#numbers > JSON_LIMITS.maxNumbers) {
      throw this.rangeError(
        path,
        `takes the input past JSON_LIMITS.maxNumbers = ${JSON_LIMITS.maxNumbers} numbers (points, tangents, knots and interpolation values together)`,
      );
    }
  }

  /** Counts `count` more values of extensions against `JSON_LIMITS.maxExtensionValues`. */
  spendValues(count: number, path: string): void {
    this.#values += count;
    if (this.#values > JSON_LIMITS.maxExtensionValues) {
      throw this.rangeError(
        path,
        `takes the input past JSON_LIMITS.maxExtensionValues = ${JSON_LIMITS.maxExtensionValues} values in extensions`,
      );
    }
  }

  /** Checks for a JSON object (not null, not an array); `expected` names it in the message. */
  object(value: unknown, path: string, expected = 'an object'): JSONObject {
    if (value === null || typeof value !== 'object' || Array.isArray(value)) {
      throw this.typeError(path, expected, value);
    }
    return value as JSONObject;
  }

  /**
   * Rejects forbidden keys, then any key not in `allowed` (own enumerable keys, by `Object.keys`); `noun` names a key
   * in the message (`'option'` for forms whose keys are constructor options, as `KeyframeTrack`'s).
   */
  keys(obj: JSONObject, path: string, allowed: readonly string[], noun = 'key'): void {
    const keys = Object.keys(obj);
    for (const key of keys) {
      if (FORBIDDEN_KEYS.includes(key)) throw this.rangeError(keyPath(path, key), 'is not allowed');
    }
    for (const key of keys) {
      if (!allowed.includes(key)) {
        throw this.rangeError(keyPath(path, key), `is not a known ${noun}; expected one of ${allowed.join(', ')}`);
      }
    }
  }

  /** The own property `key`, or `undefined` when absent (inherited properties never count). */
  get(obj: JSONObject, key: string): unknown {
    return Object.hasOwn(obj, key) ? obj[key] : undefined;
  }

  /** The own property `key`; a TypeError naming its path and `expected` when absent. */
  required(obj: JSONObject, path: string, key: string, expected: string): unknown {
    if (!Object.hasOwn(obj, key) || obj[key] === undefined) {
      throw new HermiteJSONTypeError(keyPath(path, key), `${keyPath(path, key)} is required: ${expected}`);
    }
    return obj[key];
  }

  /**
   * Checks for an array of at most `max` elements (`what` names them and `limit` the maximum in the message, e.g.
   * `splines has 10001 splines, more than JSON_LIMITS.maxSplines = 10000`); no maximum by default.
   */
  array(value: unknown, path: string, max = Number.POSITIVE_INFINITY, what = '', limit = ''): readonly unknown[] {
    if (!Array.isArray(value)) throw this.typeError(path, 'an array', value);
    return this.#limit(value, path, max, what, limit);
  }

  /**
   * As {@link JSONReader.array}, but also accepts what the constructors accept as an array: a typed array or an
   * object with a numeric `length` (for forms whose values go on to a constructor, as `KeyframeTrack.fromJSON`'s).
   */
  arrayLike(value: unknown, path: string, max: number, what: string, limit: string): ArrayLike<unknown> {
    const like =
      typeof value === 'object' && value !== null && typeof (value as ArrayLike<unknown>).length === 'number';
    if (!like) throw this.typeError(path, 'an array', value);
    return this.#limit(value as ArrayLike<unknown>, path, max, what, limit);
  }

  #limit<T extends ArrayLike<unknown>>(list: T, path: string, max: number, what: string, limit: string): T {
    if (list.length > max) throw this.rangeError(path, `has ${list.length} ${what}, more than ${limit} = ${max}`);
    return list;
  }

  /** Checks for a finite number (TypeError for another kind, RangeError for ±Infinity or NaN). */
  number(value: unknown, path: string): number {
    if (typeof value !== 'number') throw this.typeError(path, 'a finite number', value);
    if (!Number.isFinite(value)) throw this.rangeError(path, `must be a finite number, got ${describe(value)}`);
    return value;
  }

  /** Checks for an integer in [lo, hi]. */
  integer(value: unknown, path: string, lo: number, hi: number): number {
    if (typeof value !== 'number') throw this.typeError(path, `an integer in [${lo}, ${hi}]`, value);
    if (!Number.isInteger(value) || value < lo || value > hi) {
      throw this.rangeError(path, `must be an integer in [${lo}, ${hi}], got ${describe(value)}`);
    }
    return value;
  }

  /** Checks for an index into the array `listName` of `length` elements (glTF's references between arrays). */
  index(value: unknown, path: string, length: number, listName: string): number {
    if (typeof value !== 'number') throw this.typeError(path, `an index into ${listName}`, value);
    if (!Number.isInteger(value) || value < 0 || value >= length) {
      throw this.rangeError(path, `= ${describe(value)} is not an index into ${listName} (length ${length})`);
    }
    return value;
  }

  /** Checks for a boolean. */
  boolean(value: unknown, path: string): boolean {
    if (typeof value !== 'boolean') throw this.typeError(path, 'a boolean', value);
    return value;
  }

  /** Checks for a string of `min` to `max` characters (`limit` names the maximum in the message). */
  string(value: unknown, path: string, min: number, max: number, limit: string): string {
    if (typeof value !== 'string') throw this.typeError(path, 'a string', value);
    if (value.length < min) throw this.rangeError(path, `must have at least ${min} character, got ""`);
    if (value.length > max) throw this.rangeError(path, `has ${value.length} characters, more than ${limit} = ${max}`);
    return value;
  }

  /**
   * Checks `format` and `version`, before any other key, so that a newer file is reported as a newer version and
   * not as unknown keys.
   */
  header(obj: JSONObject, path: string, format: string, version: number, hint: (format: string) => string): void {
    const f = this.required(obj, path, 'format', `'${format}'`);
    const fPath = keyPath(path, 'format');
    if (typeof f !== 'string') throw this.typeError(fPath, `'${format}'`, f);
    if (f !== format) throw this.rangeError(fPath, `must be '${format}', got ${describe(f)}${hint(f)}`);
    const v = this.required(obj, path, 'version', `${version}`);
    const vPath = keyPath(path, 'version');
    if (typeof v !== 'number') throw this.typeError(vPath, `the number ${version}`, v);
    if (v !== version) {
      throw this.rangeError(
        vPath,
        `${describe(v)} is not supported: this library reads '${format}' version ${version}`,
      );
    }
  }
}

/**
 * The linear pre-scan of {@link parseJSONText}: counts the members of every object (one `:` outside strings per
 * member, at that object's level) and throws as soon as one exceeds `JSON_LIMITS.maxObjectKeys`, with the offset of
 * the object's `{`. Strings are skipped with their escapes; malformed text is left to `JSON.parse`. O(length), one
 * small stack.
 */
function checkObjectSizes(text: string, root: string, shift: number): void {
  const max = JSON_LIMITS.maxObjectKeys;
  const counts: number[] = []; // per open bracket: members so far (objects), −1 for arrays
  const starts: number[] = [];
  const n = text.length;
  for (let i = 0; i < n; i++) {
    const c = text.charCodeAt(i);
    if (c === 34) {
      // a string: skip to its closing quote
      for (i++; i < n; i++) {
        const d = text.charCodeAt(i);
        if (d === 92) i++;
        else if (d === 34) break;
      }
    } else if (c === 123 || c === 91) {
      counts.push(c === 123 ? 0 : -1);
      starts.push(i);
    } else if (c === 125 || c === 93) {
      counts.pop();
      starts.pop();
    } else if (c === 58 && counts.length > 0 && counts[counts.length - 1]! >= 0) {
      const k = ++counts[counts.length - 1]!;
      if (k > max) {
        throw new HermiteJSONRangeError(
          '',
          `${root}: the object at offset ${starts[starts.length - 1]! + shift} has more than JSON_LIMITS.maxObjectKeys = ${max} keys`,
        );
      }
    }
  }
}

/**
 * Parses JSON text for an importer — documents, splines, tracks and glTF alike: the length limit, a leading
 * byte-order mark skipped, and `JSON.parse`'s SyntaxError rethrown as a {@link HermiteJSONSyntaxError} with the
 * character position.
 * @param root the input's name at the start of messages, e.g. `document` or `glTF text`.
 * @param maxLength the most characters accepted, named `limit` in the message (default `JSON_LIMITS.maxLength`).
 * @throws HermiteJSONRangeError beyond `maxLength`; HermiteJSONSyntaxError for malformed text.
 * @example
 * ```ts
 * parseJSONText('{"a": [1, 2]}', 'document'); // { a: [1, 2] }
 * parseJSONText('{"a": 1, ]', 'document');   // throws HermiteJSONSyntaxError, position 9
 * ```
 */
export function parseJSONText(
  text: string,
  root: string,
  maxLength = JSON_LIMITS.maxLength,
  limit = 'JSON_LIMITS.maxLength',
): unknown {
  if (text.length > maxLength) {
    throw new HermiteJSONRangeError(
      '',
      `${root}: the JSON text has ${text.length} characters, more than ${limit} = ${maxLength}`,
    );
  }
  const body = text.charCodeAt(0) === 0xfeff ? text.slice(1) : text;
  checkObjectSizes(body, root, body === text ? 0 : 1);
  try {
    return JSON.parse(body);
  } catch (error) {
    const message = error instanceof Error ? error.message : String(error);
    if (error instanceof SyntaxError) {
      const match = /at position (\d+)/.exec(message);
      const position = match ? Number(match[1]) + (body === text ? 0 : 1) : undefined;
      throw new HermiteJSONSyntaxError(`${root}: the input is not valid JSON: ${message}`, position, { cause: error });
    }
    throw new HermiteJSONRangeError('', `${root}: the JSON text could not be parsed: ${message}`, { cause: error });
  }
}
