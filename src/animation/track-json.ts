/**
 * The JSON form of a keyframe track: a plain object that `JSON.stringify` writes exactly (doubles round-trip through
 * JSON's shortest decimal form), and its strict reader.
 * @module
 */
import { describe } from '../base/validate.ts';
import { type JSONObject, JSONReader, keyPath } from '../io/json-read.ts';
import type { TrackData } from './track-eval.ts';
import {
  INTERPOLATIONS,
  type Interpolation,
  type KeyframeTrackOptions,
  TANGENT_MODES,
  type TangentMode,
  type TrackKind,
  type TrackWrap,
} from './track-options.ts';

/** The `format` tag of a track's JSON form. */
export const TRACK_JSON_FORMAT = 'hermite-keyframe-track';

/** The version written by `toJSON`; `fromJSON` reads versions 1 … this one. */
export const TRACK_JSON_VERSION = 1;

/**
 * The most keys `KeyframeTrack.fromJSON` accepts (2²² ≈ 4.2 million, about 100 MB of numbers for a 3-D track):
 * a size limit on untrusted input (docs/design.md §5). The constructor itself has no limit.
 */
export const MAX_TRACK_KEYS = 1 << 22;

/** The JSON form of a `KeyframeTrack` (see `KeyframeTrack.toJSON`). Tangents are the resolved ones, per second. */
export interface TrackJSON {
  /** Always {@link TRACK_JSON_FORMAT}. */
  format: typeof TRACK_JSON_FORMAT;
  /** {@link TRACK_JSON_VERSION}. */
  version: number;
  /** `'vector'` or `'rotation'`. */
  kind: TrackKind;
  /** Key times, seconds. */
  times: number[];
  /** Key values: numbers for 1-D tracks, arrays otherwise. */
  values: number[] | number[][];
  /** Resolved incoming tangents d(value)/d(time). */
  inTangents: number[] | number[][];
  /** Resolved outgoing tangents d(value)/d(time). */
  outTangents: number[] | number[][];
  /** One interpolation for all keys, or one per key. */
  interpolation: Interpolation | Interpolation[];
  /** One tangent mode for all keys, or one per key. */
  tangentMode: TangentMode | TangentMode[];
  /** Bézier in-weights per key; written when some key is `'weighted'`. */
  inWeights?: number[];
  /** Bézier out-weights per key; written when some key is `'weighted'`. */
  outWeights?: number[];
  /** Wrap modes. */
  wrap: TrackWrap;
}

const JSON_KEYS = [
  'format',
  'version',
  'kind',
  'times',
  'values',
  'inTangents',
  'outTangents',
  'interpolation',
  'tangentMode',
  'inWeights',
  'outWeights',
  'wrap',
];

function vectors(flat: Float64Array, d: number): number[] | number[][] {
  if (d === 1) return Array.from(flat);
  const out: number[][] = [];
  for (let i = 0; i < flat.length; i += d) out.push(Array.from(flat.subarray(i, i + d)));
  return out;
}

function choices<T extends string>(codes: Uint8Array, names: readonly T[]): T | T[] {
  const all = Array.from(codes, (c) => names[c]!);
  return all.every((x) => x === all[0]) ? all[0]! : all;
}

/** Writes the JSON form of a track's data. */
export function trackToJSON(data: TrackData): TrackJSON {
  const d = data.dimension;
  const json: TrackJSON = {
    format: TRACK_JSON_FORMAT,
    version: TRACK_JSON_VERSION,
    kind: data.kind,
    times: Array.from(data.times),
    values: vectors(data.values, d),
    inTangents: vectors(data.inTangents, d),
    outTangents: vectors(data.outTangents, d),
    interpolation: choices(data.interpolation, INTERPOLATIONS),
    tangentMode: choices(data.modes, TANGENT_MODES),
    wrap: { ...data.wrap },
  };
  if (data.modes.includes(TANGENT_MODES.indexOf('weighted'))) {
    json.inWeights = Array.from(data.inWeights);
    json.outWeights = Array.from(data.outWeights);
  }
  return json;
}

/**
 * Checks the envelope of a versioned JSON form of the animation layer (a track's or a clip's) with the strict JSON
 * reader: an object, only the keys of `keys` (named options, as the constructors name them), `format` equal to
 * `format` and `version` an integer in [1, `version`]. Errors carry the JSON `path`, which starts with `path` (the
 * form's name, e.g. `track` or `clip.tracks[2].track`).
 * @throws HermiteJSONTypeError / HermiteJSONRangeError, e.g. `track.version must be an integer in [1, 1], got 2`.
 * @internal
 */
export function readFormEnvelope(
  reader: JSONReader,
  json: unknown,
  path: string,
  what: string,
  format: string,
  version: number,
  keys: readonly string[],
): JSONObject {
  const obj = reader.object(json, path, `a ${what} JSON object`);
  reader.keys(obj, path, keys, 'option');
  const f = reader.get(obj, 'format');
  if (f !== format) throw reader.rangeError(keyPath(path, 'format'), `must be "${format}", got ${describe(f)}`);
  reader.integer(reader.get(obj, 'version'), keyPath(path, 'version'), 1, version);
  return obj;
}

/**
 * Checks the envelope of a track's JSON form and returns the constructor options (the constructor checks the rest).
 * @throws HermiteJSONTypeError / HermiteJSONRangeError with the JSON path, e.g. `track.version must be …`.
 */
export function parseTrackJSON(json: unknown, path: string): KeyframeTrackOptions {
  const reader = new JSONReader('track');
  const obj = readFormEnvelope(reader, json, path, 'keyframe-track', TRACK_JSON_FORMAT, TRACK_JSON_VERSION, JSON_KEYS);
  reader.arrayLike(reader.get(obj, 'times'), keyPath(path, 'times'), MAX_TRACK_KEYS, 'keys', 'MAX_TRACK_KEYS');
  const options: Record<string, unknown> = {};
  for (const key of JSON_KEYS.slice(2)) {
    const value = reader.get(obj, key);
    if (value !== undefined) options[key] = value;
  }
  return options as unknown as KeyframeTrackOptions;
}
