/**
 * Documents of several named splines, `'hermite'` version 1, with `HermiteSpline`s in them: the facade over the
 * reader and writer of `io/json-document.ts`, which work on validated data. The format, its limits and its
 * strictness are described there and in docs/formats.md.
 * @module
 */
import type { SplineData } from './core/spline-data.ts';
import { HermitePath } from './hermite-path.ts';
import {
  createDocumentOf,
  type DocumentEntryInit,
  type DocumentOf,
  type DocumentOptions,
  documentJSONOf,
  type HermiteDocumentJSON,
  readDocumentJSON,
  splineDataFromJSON,
} from './io/json-document.ts';
import type { PathData } from './path/path-data.ts';
import { HermiteSpline } from './spline.ts';

/** One named spline of a document, as given to {@link createDocument}. */
export type HermiteDocumentEntryInit = DocumentEntryInit<HermiteSpline>;

/** One named spline of a {@link HermiteDocument} (frozen). */
export type HermiteDocumentEntry = HermiteDocumentEntryInit;

/**
 * A validated, frozen document: what {@link parseDocument} and {@link createDocument} return and
 * {@link documentToJSON} writes. It has the shape of {@link HermiteDocumentJSON} with a `HermiteSpline` in place of
 * each spline's JSON form.
 */
export type HermiteDocument = DocumentOf<HermiteSpline, HermitePath>;

const wrap = (data: SplineData): HermiteSpline => HermiteSpline.fromData(data);
const wrapPath = (data: PathData): HermitePath => HermitePath.fromData(data);

/**
 * Reads one spline's JSON form ({@link SplineJSON}) — a parsed object or JSON text of at most
 * `JSON_LIMITS.maxLength` characters — and builds it with the `HermiteSpline` constructor; the same as
 * `HermiteSpline.fromJSON`. Validation is strict and complete (see `splineOptionsFromJSON`).
 * @throws HermiteJSONTypeError or HermiteJSONRangeError with the JSON `path` of the first error, the message
 *   starting with it (e.g. `knots[3] = 2 must be greater than knots[2] = 2: …`); HermiteJSONSyntaxError for text
 *   that is not JSON.
 * @example
 * ```ts
 * const s = new HermiteSpline({ points: [[0, 0], [1, 1]], tangents: [[1, 0], [0, 1]] });
 * const copy = splineFromJSON(JSON.stringify(s)); // equal to s, bit for bit (JSON.stringify calls s.toJSON())
 * ```
 */
export function splineFromJSON(json: unknown): HermiteSpline {
  return wrap(splineDataFromJSON(json));
}

/**
 * Reads a document — a parsed object, or JSON text of at most `JSON_LIMITS.maxLength` characters — strictly: every
 * key known, `format` `'hermite'` and `version` 1, names unique, each spline valid (as `splineFromJSON`), each
 * `interpolation` well-formed and applicable to its spline, each `meta` flat, each `extensions` object of plain JSON
 * values under `namespace.name` names, and the limits of `JSON_LIMITS`. An optional `paths` list holds named
 * compound paths (`{ name, path, meta?, extensions? }`, each `path` in the `'hermite-path'` form, read as
 * `HermitePath.fromJSON` reads it); documents without it read as before.
 * @returns a frozen {@link HermiteDocument}.
 * @throws HermiteJSONTypeError (a wrong kind of value, a missing key) or HermiteJSONRangeError (a bad value, an
 *   unknown or forbidden key, an unknown format or version, a limit) whose `path` is the JSON path of the first
 *   error, e.g. `splines[2].spline.points[5][1]`, and whose message starts with it
 *   (`splines[2].spline.points[5][1] must be a finite number, got "x"`); HermiteJSONSyntaxError (with `position`)
 *   for text that is not JSON.
 * @example
 * ```ts
 * const doc = parseDocument(localStorage.getItem('hermite') ?? '{"format":"hermite","version":1,"splines":[]}');
 * for (const { name, spline } of doc.splines) console.log(name, spline.pointCount);
 * ```
 */
export function parseDocument(input: unknown): HermiteDocument {
  return readDocumentJSON(input, wrap, wrapPath);
}

/**
 * Makes a document from named splines, validated as {@link parseDocument} validates a file (paths name
 * `entries[i]`, `options.meta` and `options.extensions`), so that every document made can be written and read back.
 * Entries may carry `meta` and `extensions` too; extension values are copied and frozen.
 * @param entries at most `JSON_LIMITS.maxSplines`, with unique names.
 * @param options `meta`: the document's own notes (flat JSON primitives); `extensions`: its structured state, JSON
 *   values by name (`namespace.name`, e.g. `{ 'myapp.guides': [{ x: 120 }] }`); `paths`: named `HermitePath`s
 *   (`{ name, path, meta?, extensions? }`, unique names), written as the document's `paths` list.
 * @throws HermiteJSONTypeError / HermiteJSONRangeError as {@link parseDocument}, e.g. for a duplicate name, a
 *   `spline` that is not a `HermiteSpline`, or a spline beyond the limits.
 * @example
 * ```ts
 * const stroke = HermiteSpline.interpolate([[0, 0], [1, 2], [3, 1]], { method: 'catmull-rom', alpha: 0.5 });
 * const doc = createDocument([{ name: 'stroke', spline: stroke, interpolation: { method: 'catmull-rom', alpha: 0.5 } }]);
 * const text = JSON.stringify(documentToJSON(doc));
 * ```
 */
export function createDocument(
  entries: readonly HermiteDocumentEntryInit[],
  options: DocumentOptions<HermitePath> = {},
): HermiteDocument {
  return createDocumentOf(entries, options);
}

/**
 * Writes a document as {@link HermiteDocumentJSON}, plain data ready for `JSON.stringify`; each spline as
 * `splineToJSON` writes it. The document is validated first, as {@link createDocument} does.
 * @throws HermiteJSONTypeError / HermiteJSONRangeError for a document that is not valid, with the path.
 * @example
 * ```ts
 * const text = JSON.stringify(documentToJSON(doc));
 * parseDocument(text); // an equal document
 * ```
 */
export function documentToJSON(doc: HermiteDocument): HermiteDocumentJSON {
  return documentJSONOf(doc);
}
