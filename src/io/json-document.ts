/**
 * Documents of several named splines, `'hermite'` version 1, as the editor saves and loads them, and
 * {@link splineFromJSON} for one spline. A document entry holds a name, the spline's own JSON form
 * ({@link SplineJSON}), and optionally the tangent rule that made it (`interpolation`, so an editor can
 * re-interpolate when a point moves), a flat `meta` object of JSON primitives for the application's own notes, and
 * `extensions`, the application's structured state: JSON values under namespaced names (`json-value.ts`). The
 * document itself has `meta` and `extensions` too.
 *
 * ```json
 * { "format": "hermite", "version": 1,
 *   "meta": { "title": "Cursive e", "activeSpline": "stroke" },
 *   "extensions": { "myapp.guides": [{ "x": 120, "label": "baseline" }] },
 *   "splines": [
 *     { "name": "stroke",
 *       "spline": { "format": "hermite-spline", "version": 1, "dimension": 2, "closed": false,
 *                   "knots": [0, 1, 2], "points": [[0, 0], [1, 2], [3, 1]],
 *                   "tangents": [[1, 2], [0.75, 0.25], [2, -1]] },
 *       "interpolation": { "method": "cardinal", "tension": 0.5 },
 *       "meta": { "color": "#0a7", "locked": false } } ] }
 * ```
 * Every key is known: a document has `format`, `version`, `splines` and optional `meta` and `extensions`; an entry
 * has `name`, `spline` and optional `interpolation`, `meta` and `extensions`. Anything else — `__proto__`,
 * `constructor` and `prototype` included — is rejected with its JSON path, before any value is used. The reader's
 * depth is fixed by this schema (extension values: at most `JSON_LIMITS.maxExtensionDepth` levels), so no input
 * nesting makes it recurse further. Limits: `JSON_LIMITS`. `extensions` were added to version 1 without a new
 * version: a document without them is what it was, and one with them is refused by readers older than the slot.
 *
 * This reader returns data: each spline is built by a `wrap` function that the facade gives (`HermiteSpline`'s),
 * and a spline given to the writers is read back with {@link splineDataOf}. The public functions live beside the
 * facade, in `hermite-document.ts`.
 * @module
 */

import { describe } from '../base/validate.ts';
import type { SplineData } from '../core/spline-data.ts';
import { type SplineHandle, splineDataOf } from '../core/spline-handle.ts';
import { splineDataFromOptions } from '../core/spline-options.ts';
import {
  checkWritable,
  JSON_VERSION,
  readSplineJSON,
  SPLINE_FORMAT,
  type SplineJSON,
  type SplineJSONOptions,
  splineToJSON,
} from './json.ts';
import { type JSONMeta, readInterpolation, readMeta, type SplineInterpolation } from './json-entry.ts';
import { indexPath, JSON_LIMITS, type JSONObject, JSONReader, keyPath, parseJSONText } from './json-read.ts';
import { type JSONExtensions, readExtensions } from './json-value.ts';

export type { JSONMeta, JSONPrimitive, SplineInterpolation } from './json-entry.ts';
export type { JSONExtensions, JSONValue } from './json-value.ts';

/** The `format` of a document. */
export const DOCUMENT_FORMAT = 'hermite';

/** One named spline of a document, as given to `createDocument`; `S` is the facade's spline class. */
export interface DocumentEntryInit<S extends SplineHandle> {
  /** 1 to `JSON_LIMITS.maxNameLength` characters, unique in the document. */
  readonly name: string;
  /** The spline. */
  readonly spline: S;
  /** The tangent rule that made it, if any. */
  readonly interpolation?: SplineInterpolation;
  /** The application's notes. */
  readonly meta?: JSONMeta;
  /** The application's structured state for this entry, by extension name. */
  readonly extensions?: JSONExtensions;
}

/**
 * A validated, frozen document: what `parseDocument` and `createDocument` return and `documentToJSON` writes. It has
 * the shape of {@link HermiteDocumentJSON} with a spline (`S`, the facade's class) in place of each spline's JSON form.
 */
export interface DocumentOf<S extends SplineHandle> {
  /** Always `'hermite'`. */
  readonly format: typeof DOCUMENT_FORMAT;
  /** Always 1. */
  readonly version: typeof JSON_VERSION;
  /** The document's own notes. */
  readonly meta?: JSONMeta;
  /** The application's structured state, by extension name. */
  readonly extensions?: JSONExtensions;
  /** The splines, in order; names are unique. */
  readonly splines: readonly DocumentEntryInit<S>[];
}

/** One entry of a {@link HermiteDocumentJSON}. */
export interface HermiteDocumentEntryJSON {
  /** 1 to `JSON_LIMITS.maxNameLength` characters, unique in the document. */
  readonly name: string;
  /** The spline's JSON form. */
  readonly spline: SplineJSON;
  /** The tangent rule that made it, if any. */
  readonly interpolation?: SplineInterpolation;
  /** The application's notes. */
  readonly meta?: JSONMeta;
  /** The application's structured state for this entry, by extension name. */
  readonly extensions?: JSONExtensions;
}

/** The options of `createDocument`: the document's own `meta` and `extensions`. */
export interface DocumentOptions {
  /** The document's notes (flat JSON primitives). */
  readonly meta?: JSONMeta;
  /** The application's structured state, by extension name (`namespace.name`). */
  readonly extensions?: JSONExtensions;
}

/** A document as JSON, `'hermite'` version 1 (see the module comment for an example). */
export interface HermiteDocumentJSON {
  /** Always `'hermite'`. */
  readonly format: typeof DOCUMENT_FORMAT;
  /** Always 1. */
  readonly version: typeof JSON_VERSION;
  /** The document's own notes. */
  readonly meta?: JSONMeta;
  /** The application's structured state, by extension name. */
  readonly extensions?: JSONExtensions;
  /** The splines, at most `JSON_LIMITS.maxSplines`. */
  readonly splines: readonly HermiteDocumentEntryJSON[];
}

const DOCUMENT_KEYS = ['format', 'version', 'meta', 'extensions', 'splines'];
const ENTRY_KEYS = ['name', 'spline', 'interpolation', 'meta', 'extensions'];

/** The document's or an entry's optional `meta` and `extensions` at `path`, read (frozen), the absent ones omitted. */
function readNotes(
  reader: JSONReader,
  obj: JSONObject,
  path: string,
): { readonly meta?: JSONMeta; readonly extensions?: JSONExtensions } {
  const meta = reader.get(obj, 'meta');
  const extensions = reader.get(obj, 'extensions');
  return {
    ...(meta === undefined ? {} : { meta: readMeta(reader, meta, keyPath(path, 'meta')) }),
    ...(extensions === undefined
      ? {}
      : { extensions: readExtensions(reader, extensions, keyPath(path, 'extensions')) }),
  };
}
const SPLINE_PATH = /^(?:points|tangents|inTangents|outTangents|knots)(?:\[\d+\])*/;

function formatHint(format: string): string {
  return format === SPLINE_FORMAT ? ' (that is a single spline: read it with splineFromJSON)' : '';
}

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

/** The facade's side of a document: how to wrap read data (`wrap`), or `undefined` to accept given splines. */
type Wrap<S> = ((data: SplineData) => S) | undefined;

/** Reads the entries at `path`: JSON forms of splines (`wrap` given), or facade splines (`wrap` undefined). */
function readEntries<S extends SplineHandle>(
  reader: JSONReader,
  value: unknown,
  path: string,
  wrap: Wrap<S>,
): readonly DocumentEntryInit<S>[] {
  const json = wrap !== undefined;
  const list = reader.array(value, path, JSON_LIMITS.maxSplines, 'splines', 'JSON_LIMITS.maxSplines');
  const names = new Map<string, number>();
  const entries: DocumentEntryInit<S>[] = [];
  for (let i = 0; i < list.length; i++) {
    const at = indexPath(path, i);
    const obj = reader.object(list[i], at);
    reader.keys(obj, at, ENTRY_KEYS);
    const nPath = keyPath(at, 'name');
    const { maxNameLength } = JSON_LIMITS;
    const name = reader.string(
      reader.required(obj, at, 'name', 'a string'),
      nPath,
      1,
      maxNameLength,
      'JSON_LIMITS.maxNameLength',
    );
    const previous = names.get(name);
    if (previous !== undefined) {
      throw reader.rangeError(nPath, `= ${describe(name)} is already the name of ${indexPath(path, previous)}`);
    }
    names.set(name, i);
    const sPath = keyPath(at, 'spline');
    const s = reader.required(obj, at, 'spline', json ? `a '${SPLINE_FORMAT}' object` : 'a HermiteSpline');
    let spline: S;
    let data: SplineData;
    if (wrap !== undefined) {
      data = readSplineData(reader, s, sPath);
      spline = wrap(data);
    } else {
      const given = splineDataOf(s);
      if (given === undefined) throw reader.typeError(sPath, 'a HermiteSpline', s);
      data = given;
      checkWritable(data, sPath, reader.root);
      reader.spend(data.count * data.dimension * 3 + data.knots.length, sPath);
      spline = s as S;
    }
    const interpolation = reader.get(obj, 'interpolation');
    entries.push(
      Object.freeze({
        name,
        spline,
        ...(interpolation === undefined
          ? {}
          : { interpolation: readInterpolation(reader, interpolation, keyPath(at, 'interpolation'), data) }),
        ...readNotes(reader, obj, at),
      }),
    );
  }
  return Object.freeze(entries);
}

function makeDocument<S extends SplineHandle>(
  notes: { readonly meta?: JSONMeta; readonly extensions?: JSONExtensions },
  splines: readonly DocumentEntryInit<S>[],
): DocumentOf<S> {
  return Object.freeze({ format: DOCUMENT_FORMAT, version: JSON_VERSION, ...notes, splines });
}

/** Reads a whole document (JSON form when `wrap` is given, else a document of facade splines) at the root. */
function readDocument<S extends SplineHandle>(reader: JSONReader, value: unknown, wrap: Wrap<S>): DocumentOf<S> {
  const obj = reader.object(value, '');
  reader.header(obj, '', DOCUMENT_FORMAT, JSON_VERSION, formatHint);
  reader.keys(obj, '', DOCUMENT_KEYS);
  const splines = readEntries(reader, reader.required(obj, '', 'splines', 'an array of entries'), 'splines', wrap);
  return makeDocument(readNotes(reader, obj, ''), splines);
}

/** `splineFromJSON` below the facade: the validated data of one spline's JSON form (an object or JSON text). */
export function splineDataFromJSON(json: unknown): SplineData {
  const value = typeof json === 'string' ? parseJSONText(json, 'spline') : json;
  return readSplineData(new JSONReader('spline'), value, '');
}

/** `parseDocument` below the facade: reads a document, each spline built by `wrap` from its validated data. */
export function readDocumentJSON<S extends SplineHandle>(input: unknown, wrap: (data: SplineData) => S): DocumentOf<S> {
  const value = typeof input === 'string' ? parseJSONText(input, 'document') : input;
  return readDocument(new JSONReader('document'), value, wrap);
}

/** `createDocument` below the facade: validates entries of facade splines into a frozen document. */
export function createDocumentOf<S extends SplineHandle>(
  entries: readonly DocumentEntryInit<S>[],
  options: DocumentOptions = {},
): DocumentOf<S> {
  const reader = new JSONReader('entries');
  const opts = reader.object(options, 'options');
  reader.keys(opts, 'options', ['meta', 'extensions']);
  const splines = readEntries<S>(reader, entries, 'entries', undefined);
  return makeDocument(readNotes(reader, opts, 'options'), splines);
}

/** `documentToJSON` below the facade: validates a document of facade splines and writes its JSON form. */
export function documentJSONOf<S extends SplineHandle>(doc: DocumentOf<S>): HermiteDocumentJSON {
  const valid = readDocument<S>(new JSONReader('document'), doc, undefined);
  return {
    format: DOCUMENT_FORMAT,
    version: JSON_VERSION,
    ...(valid.meta === undefined ? {} : { meta: valid.meta }),
    ...(valid.extensions === undefined ? {} : { extensions: valid.extensions }),
    splines: valid.splines.map((e) => ({
      name: e.name,
      spline: splineToJSON(splineDataOf(e.spline)!),
      ...(e.interpolation === undefined ? {} : { interpolation: e.interpolation }),
      ...(e.meta === undefined ? {} : { meta: e.meta }),
      ...(e.extensions === undefined ? {} : { extensions: e.extensions }),
    })),
  };
}
