/**
 * `Clip`: named keyframe tracks played together, with a duration.
 *
 * Track names are free-form strings. For glTF export they follow the convention `'<node>/<path>'`, where `<path>` is
 * `translation` (3-D vector), `rotation` (a rotation track), `scale` (3-D vector) or `weights` (n-D vector, one
 * coordinate per morph target), and `<node>` is the node's name (everything before the last `/`, non-empty). So
 * `'arm/rotation'` animates the rotation of the node named `arm`. `importGLTF` names tracks the same way.
 * @module
 */
import { describe, finiteNumber, knownKeys } from '../base/validate.ts';
import { indexPath, JSONReader, keyPath } from '../io/json-read.ts';
import { KeyframeTrack } from './keyframe-track.ts';
import { readFormEnvelope, type TrackJSON } from './track-json.ts';

/** The glTF animation target paths, in the order of the glTF 2.0 specification. */
export type TargetPath = 'translation' | 'rotation' | 'scale' | 'weights';
/** Every {@link TargetPath}. */
export const TARGET_PATHS: readonly TargetPath[] = ['translation', 'rotation', 'scale', 'weights'];

/** A track name split by the `'<node>/<path>'` convention. */
export interface TrackTarget {
  /** The node name: everything before the last `/`. */
  readonly node: string;
  /** The animated property. */
  readonly path: TargetPath;
}

/**
 * Splits a track name `'<node>/<path>'` (module header).
 * @returns null when the name does not follow the convention (no `/`, an empty node, an unknown path).
 * @example
 * parseTrackName('arm/rotation'); // { node: 'arm', path: 'rotation' }
 * parseTrackName('arm');          // null
 */
export function parseTrackName(name: string): TrackTarget | null {
  if (typeof name !== 'string') throw new TypeError(`name must be a string, got ${describe(name)}`);
  const cut = name.lastIndexOf('/');
  if (cut <= 0) return null;
  const path = name.slice(cut + 1);
  if (!(TARGET_PATHS as readonly string[]).includes(path)) return null;
  return { node: name.slice(0, cut), path: path as TargetPath };
}

/** The tracks of a clip: a Map, a plain object, or `[name, track]` pairs. */
export type ClipTracks =
  | ReadonlyMap<string, KeyframeTrack>
  | Readonly<Record<string, KeyframeTrack>>
  | Iterable<readonly [string, KeyframeTrack]>;

/** Options of the `Clip` constructor. */
export interface ClipOptions {
  /** The clip's name (glTF `animation.name`). Default `''`. */
  readonly name?: string;
  /** The named tracks. Names must be distinct non-empty strings. */
  readonly tracks: ClipTracks;
  /** Seconds, finite, ≥ 0. Default: the latest last-key time of the tracks (0 for none or negative times). */
  readonly duration?: number;
}

/** One named track in a {@link ClipJSON}. */
export interface ClipTrackJSON {
  /** The track's name in the clip. */
  name: string;
  /** The track's JSON form. */
  track: TrackJSON;
}

const CLIP_JSON_KEYS = ['format', 'version', 'name', 'duration', 'tracks'];

/** The JSON form of a clip. */
export interface ClipJSON {
  /** Always `'hermite-clip'`. */
  format: 'hermite-clip';
  /** 1. */
  version: number;
  /** The clip's name. */
  name: string;
  /** Seconds. */
  duration: number;
  /** The tracks in order, each with its name. */
  tracks: ClipTrackJSON[];
}

function entries(tracks: unknown): [unknown, unknown][] {
  if (tracks instanceof Map) return [...tracks.entries()];
  if (typeof tracks === 'object' && tracks !== null && Symbol.iterator in tracks) {
    return [...(tracks as Iterable<unknown>)].map((e, i) => {
      if (!Array.isArray(e) || e.length !== 2) throw new TypeError(`tracks[${i}] must be a [name, track] pair`);
      return [e[0], e[1]];
    });
  }
  if (typeof tracks === 'object' && tracks !== null) return Object.entries(tracks);
  throw new TypeError(`tracks must be a Map, an object or [name, track] pairs, got ${describe(tracks)}`);
}

/**
 * A clip: named {@link KeyframeTrack}s with a duration. Immutable; `tracks` keeps the given order.
 * @example
 * ```ts
 * const clip = new Clip({
 *   name: 'wave',
 *   tracks: { 'arm/rotation': rotationTrack, 'arm/translation': moveTrack },
 * });
 * clip.evaluate(0.5).get('arm/translation'); // Float64Array [x, y, z]
 * ```
 */
export class Clip {
  /** The clip's name. */
  readonly name: string;
  /** The duration in seconds. */
  readonly duration: number;
  /** The tracks by name, in the given order. */
  readonly tracks: ReadonlyMap<string, KeyframeTrack>;

  /**
   * Collects the tracks; the duration defaults to the latest last-key time.
   * @throws TypeError for a track that is not a `KeyframeTrack` or a name that is not a string; RangeError for an
   *   empty or repeated name or a negative or non-finite duration. Messages name the track.
   */
  constructor(options: ClipOptions) {
    if (typeof options !== 'object' || options === null) {
      throw new TypeError(`Clip options must be an object, got ${describe(options)}`);
    }
    knownKeys(options, 'Clip options', ['name', 'tracks', 'duration']);
    if (options.name !== undefined && typeof options.name !== 'string') {
      throw new TypeError(`name must be a string, got ${describe(options.name)}`);
    }
    const map = new Map<string, KeyframeTrack>();
    for (const [name, track] of entries(options.tracks)) {
      if (typeof name !== 'string') throw new TypeError(`a track name must be a string, got ${describe(name)}`);
      if (name === '') throw new RangeError('a track name must not be empty');
      if (map.has(name)) throw new RangeError(`tracks["${name}"] is given twice`);
      if (!(track instanceof KeyframeTrack)) {
        throw new TypeError(`tracks["${name}"] must be a KeyframeTrack, got ${describe(track)}`);
      }
      map.set(name, track);
    }
    let duration = 0;
    for (const t of map.values()) duration = Math.max(duration, t.domain[1]);
    if (options.duration !== undefined) {
      duration = finiteNumber(options.duration, 'duration');
      if (duration < 0) throw new RangeError(`duration must be ≥ 0, got ${describe(duration)}`);
    }
    this.name = options.name ?? '';
    this.duration = duration;
    this.tracks = map;
  }

  /** The track named `name`, or undefined. */
  track(name: string): KeyframeTrack | undefined {
    return this.tracks.get(name);
  }

  /**
   * Every track's value at `time` (seconds; each track applies its own wrap modes), by track name. Reuses the
   * vectors of `out` when given, so a frame loop allocates nothing after the first frame.
   */
  evaluate(time: number, out: Map<string, Float64Array> = new Map()): Map<string, Float64Array> {
    for (const [name, track] of this.tracks) {
      const v = out.get(name);
      out.set(name, track.value(time, v && v.length >= track.dimension ? v : undefined));
    }
    return out;
  }

  /** The JSON form: `{ format: 'hermite-clip', version: 1, name, duration, tracks: [{ name, track }] }`. */
  toJSON(): ClipJSON {
    const tracks = [...this.tracks].map(([name, track]) => ({ name, track: track.toJSON() }));
    return { format: 'hermite-clip', version: 1, name: this.name, duration: this.duration, tracks };
  }

  /**
   * Reads {@link Clip.toJSON}'s form, strictly (unknown keys, other formats and versions rejected; errors carry the
   * JSON path, e.g. `clip.tracks[2].track.times[3] …`).
   */
  static fromJSON(json: unknown, path = 'clip'): Clip {
    const reader = new JSONReader('clip');
    const o = readFormEnvelope(reader, json, path, 'clip', 'hermite-clip', 1, CLIP_JSON_KEYS);
    const list = reader.array(reader.get(o, 'tracks'), keyPath(path, 'tracks'));
    const tracks = list.map((entry, i): [string, KeyframeTrack] => {
      const at = indexPath(keyPath(path, 'tracks'), i);
      const e = reader.object(entry, at, '{ name, track }');
      reader.keys(e, at, ['name', 'track'], 'option');
      const name = reader.get(e, 'name');
      if (typeof name !== 'string') throw reader.typeError(keyPath(at, 'name'), 'a string', name);
      return [name, KeyframeTrack.fromJSON(reader.get(e, 'track'), keyPath(at, 'track'))];
    });
    try {
      return new Clip({ name: reader.get(o, 'name') as string, duration: reader.get(o, 'duration') as number, tracks });
    } catch (error) {
      if (error instanceof Error) error.message = `${path}: ${error.message}`;
      throw error;
    }
  }
}
