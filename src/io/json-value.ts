/**
 * Document extensions: the structured slot of a `'hermite'` document and of each entry, where applications keep
 * their own state as plain JSON values (nested objects and arrays) under a namespaced name, e.g.
 * `extensions: { "editor.animation": { "progress": [[0, 0, "auto"]] } }`. Beside the flat `meta`, which holds JSON
 * primitives only, this is for state that has structure. Read strictly and returned as a frozen copy:
 * - names are `namespace.name` (two or more parts of letters, digits, `_` and `-`, each starting with a letter),
 *   at most `JSON_LIMITS.maxExtensionNameLength` characters, at most `JSON_LIMITS.maxExtensions` per object;
 * - values are JSON values — null, booleans, finite numbers, strings (at most `maxExtensionStringLength`
 *   characters), arrays and plain objects (keys of at most `maxExtensionKeyLength` characters) — nested at most
 *   `maxExtensionDepth` levels, with at most `maxExtensionValues` values in all the extensions of one input;
 * - `__proto__`, `constructor` and `prototype` are rejected as names and as keys at any depth; so are `undefined`,
 *   functions, `NaN` and ±Infinity, holes in arrays, and objects that are not plain (a `Map`, a `Date`, a typed
 *   array, a class instance).
 * Errors are the strict reader's (`json-read.ts`), with the JSON path of the value, e.g.
 * `extensions["editor.animation"].progress[2][0] must be a finite number, got "x"`.
 * @module
 */
import { FORBIDDEN_KEYS, indexPath, JSON_LIMITS, type JSONReader, keyPath } from './json-read.ts';

/**
 * A JSON value as an extension holds it: null, a boolean, a finite number, a string, an array or a plain object
 * of JSON values.
 */
export type JSONValue = null | boolean | number | string | readonly JSONValue[] | { readonly [key: string]: JSONValue };

/**
 * The extensions of a document or an entry: JSON values by name, `namespace.name` (e.g. `editor.animation`);
 * limits in `JSON_LIMITS` (`maxExtensions`, `maxExtensionNameLength`, `maxExtensionDepth`, `maxExtensionValues`,
 * `maxExtensionKeyLength`, `maxExtensionStringLength`).
 * @example
 * ```ts
 * const extensions: JSONExtensions = { 'myapp.layers': [{ name: 'ink', visible: true }] };
 * createDocument(entries, { extensions });
 * ```
 */
export type JSONExtensions = { readonly [name: string]: JSONValue };

const EXTENSION_NAME = /^[A-Za-z][\w-]*(?:\.[A-Za-z][\w-]*)+$/;
const EXPECTED = 'a JSON value (null, a boolean, a finite number, a string, an array or a plain object)';

function isPlainObject(value: object): boolean {
  const proto = Object.getPrototypeOf(value);
  return proto === Object.prototype || proto === null;
}

/**
 * Reads one JSON value at `path`, `depth` levels below its extension, into a frozen copy. The caller has counted the
 * value; a container counts its elements before it walks them, so a huge (or sparse) array is refused unwalked.
 */
function readValue(reader: JSONReader, value: unknown, path: string, depth: number): JSONValue {
  if (value === null || typeof value === 'boolean') return value;
  if (typeof value === 'number') return reader.number(value, path);
  const { maxExtensionDepth, maxExtensionKeyLength, maxExtensionStringLength } = JSON_LIMITS;
  if (typeof value === 'string') {
    return reader.string(value, path, 0, maxExtensionStringLength, 'JSON_LIMITS.maxExtensionStringLength');
  }
  if (typeof value !== 'object' || !(Array.isArray(value) || isPlainObject(value))) {
    throw reader.typeError(path, EXPECTED, value);
  }
  if (depth >= maxExtensionDepth) {
    throw reader.rangeError(path, `nests deeper than JSON_LIMITS.maxExtensionDepth = ${maxExtensionDepth} levels`);
  }
  if (Array.isArray(value)) {
    reader.spendValues(value.length, path);
    const out: JSONValue[] = [];
    for (let i = 0; i < value.length; i++) out.push(readValue(reader, value[i], indexPath(path, i), depth + 1));
    return Object.freeze(out);
  }
  const keys = Object.keys(value);
  reader.spendValues(keys.length, path);
  const out: Record<string, JSONValue> = {};
  for (const key of keys) {
    const at = keyPath(path, key);
    if (FORBIDDEN_KEYS.includes(key)) throw reader.rangeError(at, 'is not allowed');
    if (key.length > maxExtensionKeyLength) {
      throw reader.rangeError(
        at,
        `is a key of ${key.length} characters, more than JSON_LIMITS.maxExtensionKeyLength = ${maxExtensionKeyLength}`,
      );
    }
    out[key] = readValue(reader, (value as Record<string, unknown>)[key], at, depth + 1);
  }
  return Object.freeze(out);
}

/**
 * Reads an `extensions` object at `path` (module header), counting its values against the reader's
 * `JSON_LIMITS.maxExtensionValues`.
 * @returns a frozen deep copy.
 * @internal
 */
export function readExtensions(reader: JSONReader, value: unknown, path: string): JSONExtensions {
  const obj = reader.object(value, path);
  const names = Object.keys(obj);
  const { maxExtensions, maxExtensionNameLength } = JSON_LIMITS;
  if (names.length > maxExtensions) {
    throw reader.rangeError(
      path,
      `has ${names.length} extensions, more than JSON_LIMITS.maxExtensions = ${maxExtensions}`,
    );
  }
  reader.spendValues(names.length, path);
  const out: Record<string, JSONValue> = {};
  for (const name of names) {
    const at = keyPath(path, name);
    if (FORBIDDEN_KEYS.includes(name)) throw reader.rangeError(at, 'is not allowed');
    if (name.length > maxExtensionNameLength || !EXTENSION_NAME.test(name)) {
      throw reader.rangeError(
        at,
        `is not a valid extension name: use 'namespace.name' (letters, digits, _ and -, each part starting with a letter; at most JSON_LIMITS.maxExtensionNameLength = ${maxExtensionNameLength} characters), e.g. 'editor.animation'`,
      );
    }
    out[name] = readValue(reader, obj[name], at, 0);
  }
  return Object.freeze(out);
}
