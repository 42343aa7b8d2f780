/**
 * `hermite/io`: reading and writing: SVG path data, JSON splines and documents, their limits and errors. The same
 * bindings as the root `hermite` exports under these names, for applications that import by area; both entries tree-shake
 * alike.
 * @module
 */
export {
  createDocument,
  documentToJSON,
  type HermiteDocument,
  type HermiteDocumentEntry,
  type HermiteDocumentEntryInit,
  parseDocument,
  splineFromJSON,
} from '../hermite-document.ts';
export { MAX_GLB_BYTES, MAX_GLTF_BYTES } from '../io/glb.ts';
export { JSON_VERSION, SPLINE_FORMAT, type SplineJSON, type SplineJSONOptions } from '../io/json.ts';
export {
  DOCUMENT_FORMAT,
  type DocumentEntryInit,
  type DocumentOf,
  type DocumentOptions,
  type HermiteDocumentEntryJSON,
  type HermiteDocumentJSON,
  type JSONExtensions,
  type JSONMeta,
  type JSONPrimitive,
  type JSONValue,
  type SplineInterpolation,
} from '../io/json-document.ts';
export {
  type HermiteJSONError,
  HermiteJSONRangeError,
  HermiteJSONSyntaxError,
  HermiteJSONTypeError,
  JSON_LIMITS,
  type JSONLimits,
} from '../io/json-read.ts';
export { toSplineJSON, toSVGPath } from '../io/spline-functions.ts';
export {
  MAX_SVG_COORDINATE,
  MAX_SVG_PATH_LENGTH,
  MAX_SVG_SEGMENTS,
  type SVGParseOptions,
} from '../io/svg-parse.ts';
export { formatSVGNumber, MAX_SVG_DIGITS, SVGPathBuilder, type SVGPathOptions } from '../io/svg-write.ts';
export { fromSVGPath } from '../spline.ts';
