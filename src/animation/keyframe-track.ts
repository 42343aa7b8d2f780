/**
 * `KeyframeTrack`: an animated value as a piecewise cubic Hermite function of time, with per-key tangent modes,
 * per-key interpolation and wrap modes. A facade over `track-eval.ts`, which evaluates it through the spline engine of
 * `HermiteSpline` (`core/spline-data.ts`); the tangent rules are in `tangent-modes.ts` (vectors) and `quaternion.ts`
 * (rotations), the options in `track-options.ts`.
 * @module
 */
import { describe, finiteNumber, sampleCount } from '../base/validate.ts';
import { offsetCoefficients } from '../core/spline-data.ts';
import { resolveRotationTangents } from './quaternion.ts';
import { resolveVectorTangents } from './tangent-modes.ts';
import {
  createCursor,
  createTrackData,
  evaluateSegment,
  evaluateTrack,
  locateSegment,
  type TrackCursor,
  type TrackData,
} from './track-eval.ts';
import { parseTrackJSON, type TrackJSON, trackToJSON } from './track-json.ts';
import {
  INTERPOLATIONS,
  type Interpolation,
  type KeyframeTrackOptions,
  parseTrackOptions,
  TANGENT_MODES,
  type TangentMode,
  type TrackKind,
  type TrackWrap,
} from './track-options.ts';

let readData: (track: KeyframeTrack) => TrackData;

/** Scratch for the playback cache's coefficients. */
const cacheCoefficients = new Float64Array(4);

/** @internal The flat data of a track, for the exporters of this folder (not part of the public API). */
export function trackData(track: KeyframeTrack): TrackData {
  return readData(track);
}

function outVector(out: Float64Array | undefined, length: number): Float64Array {
  if (out === undefined) return new Float64Array(length);
  if (!(out instanceof Float64Array) || out.length < length) {
    throw new TypeError(`out must be a Float64Array of length ≥ ${length}, got ${describe(out)}`);
  }
  return out;
}

function checkTime(time: unknown, name = 'time'): number {
  if (typeof time === 'number' && Number.isFinite(time)) return time;
  return finiteNumber(time, name);
}

/**
 * A keyframe track: keys (t_k, x_k) with tangents d(value)/d(time), evaluated at any time.
 *
 * - Values are vectors of any dimension (numbers for 1-D), or unit quaternions (x, y, z, w) when
 *   `kind: 'rotation'`. Times are seconds, strictly increasing.
 * - Segment k (from key k to key k + 1) uses key k's interpolation: `'hermite'` (docs/formulas.md F1; weighted Bézier F16
 *   if either key is `'weighted'`), `'linear'` (slerp for rotations) or `'step'`.
 * - Tangent modes per key (`tangent-modes.ts`): auto (Catmull–Rom F5), auto-clamped (no overshoot), smooth (C2,
 *   F11), linear, flat, free, broken, weighted. Default: `'auto-clamped'` (`'auto'` for rotations), or `'free'`/
 *   `'broken'` where tangents are given.
 * - Wrap modes before the first and after the last key (`wrap.ts`): clamp (default), loop, ping-pong, linear,
 *   cycle-offset.
 * - Immutable. Evaluation keeps a cursor (the last segment found), so sequential playback costs O(1) per call and
 *   random access O(log n); the cursor changes no result.
 *
 * @example
 * ```ts
 * const bounce = new KeyframeTrack({ times: [0, 0.5, 1], values: [0, 1, 0], wrap: 'loop' });
 * bounce.value(0.25);   // Float64Array [0.5] (auto-clamped: flat at the top, eased at the ends)
 * bounce.value(1.25);   // the same, one loop later
 * ```
 */
export class KeyframeTrack {
  readonly #data: TrackData;
  readonly #cursor: TrackCursor = createCursor();
  // The playback cache of a 1-D vector track, filled by #cache with the cursor's segment s: a call with
  // #lo ≤ time < #hi = t_{s+1} is c0 + τ(c1 + τ(c2 + τ·c3)) with τ = time − #lo. A Hermite segment has the engine's
  // coefficients in τ (`offsetCoefficients`, the expressions of `evaluateSegmentAtOffset` that the general path
  // uses); a linear or step one has x_s + τ·δ. Plain double fields, always doubles (so the hidden class and field
  // representation never change): a call inside the segment reads no array and divides nothing. #lo = #hi = NaN
  // (every check fails) for other tracks, one-key tracks and weighted segments.
  #lo = Number.NaN;
  #hi = Number.NaN;
  #c0 = 0.5;
  #c1 = 0.5;
  #c2 = 0.5;
  #c3 = 0.5;

  static {
    readData = (track) => track.#data;
  }

  /**
   * Builds a track from keys.
   * @throws TypeError / RangeError naming the option, the key index and the value (docs/design.md §5): non-finite numbers,
   *   mixed dimensions, times not strictly increasing, wrong counts, unknown modes, a `'free'` key with unequal or
   *   missing tangents, a `'broken'` key without both, weights outside [0, 1], rotation keys that are not non-zero
   *   quaternions, tangent modes a rotation track does not have (`'auto-clamped'`, `'smooth'`, `'weighted'`).
   * @example
   * ```ts
   * new KeyframeTrack({ times: [0, 1], values: [[0, 0, 0], [1, 2, 0]], interpolation: 'linear' });
   * ```
   */
  constructor(options: KeyframeTrackOptions) {
    const p = parseTrackOptions(options);
    const t =
      p.kind === 'rotation'
        ? resolveRotationTangents(p.times, p.values, p.modes, p.givenIn, p.givenOut)
        : resolveVectorTangents(p);
    this.#data = createTrackData(p, t.inTangents, t.outTangents);
    this.#cache(0);
  }

  /**
   * Reads a track written by {@link KeyframeTrack.toJSON}. Strict: unknown keys, another `format`, a newer `version`,
   * more than `MAX_TRACK_KEYS` keys and every constructor error are rejected, with the JSON path in the message.
   * @param path the name of `json` in error messages (default `'track'`).
   * @example
   * ```ts
   * const copy = KeyframeTrack.fromJSON(JSON.parse(JSON.stringify(track.toJSON())));
   * ```
   */
  static fromJSON(json: unknown, path = 'track'): KeyframeTrack {
    const options = parseTrackJSON(json, path);
    try {
      return new KeyframeTrack(options);
    } catch (error) {
      if (error instanceof Error) error.message = `${path}.${error.message}`;
      throw error;
    }
  }

  /** `'vector'` or `'rotation'`. */
  get kind(): TrackKind {
    return this.#data.kind;
  }

  /** Coordinates per value (4 for rotations). */
  get dimension(): number {
    return this.#data.dimension;
  }

  /** Number of keys n ≥ 1. */
  get keyCount(): number {
    return this.#data.count;
  }

  /** A copy of the key times, seconds. */
  get times(): Float64Array {
    return this.#data.times.slice();
  }

  /** The key time range [t₀, t_{n−1}], seconds. */
  get domain(): readonly [number, number] {
    const t = this.#data.times;
    return [t[0]!, t[t.length - 1]!];
  }

  /** The wrap modes. */
  get wrap(): TrackWrap {
    return { ...this.#data.wrap };
  }

  /** The interpolation of each key (key k's shapes segment k; the last key's is unused). */
  get interpolation(): Interpolation[] {
    return Array.from(this.#data.interpolation, (c) => INTERPOLATIONS[c]!);
  }

  /** The tangent mode of each key. */
  get tangentModes(): TangentMode[] {
    return Array.from(this.#data.modes, (c) => TANGENT_MODES[c]!);
  }

  #key(source: Float64Array, i: unknown, out?: Float64Array): Float64Array {
    const n = this.#data.count;
    if (typeof i !== 'number' || !Number.isInteger(i) || i < 0 || i >= n) {
      throw new RangeError(`i must be an integer key index in [0, ${n - 1}], got ${describe(i)}`);
    }
    const d = this.#data.dimension;
    const o = outVector(out, d);
    for (let k = 0; k < d; k++) o[k] = source[i * d + k]!;
    return o;
  }

  /** The value of key i (rotations: as given, never hemisphere-flipped). */
  keyValue(i: number, out?: Float64Array): Float64Array {
    return this.#key(this.#data.values, i, out);
  }

  /** The resolved incoming tangent d(value)/d(time) of key i (it ends segment i − 1). */
  inTangent(i: number, out?: Float64Array): Float64Array {
    return this.#key(this.#data.inTangents, i, out);
  }

  /** The resolved outgoing tangent d(value)/d(time) of key i (it starts segment i). */
  outTangent(i: number, out?: Float64Array): Float64Array {
    return this.#key(this.#data.outTangents, i, out);
  }

  /** The Bézier time weights [in, out] of key i: the given ones at `'weighted'` keys, ⅓ elsewhere. */
  weights(i: number): readonly [number, number] {
    this.#key(this.#data.values, i);
    return [this.#data.inWeights[i]!, this.#data.outWeights[i]!];
  }

  /**
   * The segment k that holds `time` clamped to the keys: t_k ≤ time < t_{k+1}, the last segment n − 2 at and after
   * t_{n−1}, 0 before t₀ (wrap modes are not applied). O(1) when called in time order, O(log n) otherwise.
   */
  locate(time: number): number {
    const t = checkTime(time);
    const d = this.#data;
    if (d.count < 2) return 0;
    const clamped = Math.min(Math.max(t, d.times[0]!), d.times[d.count - 1]!);
    return locateSegment(d, this.#cursor, clamped);
  }

  /**
   * The value at `time` (seconds, any finite number; outside the keys the wrap modes apply). Rotations are unit
   * quaternions. Exact up to rounding: a few ulps of the values' scale for Hermite segments, and every key time gives
   * its key's value exactly. On a 1-D track, a call in the Hermite, linear or step segment of the previous call costs
   * a range check, τ = time − t_k and one Horner form c0 + τ(c1 + τ(c2 + τ·c3)) (no division); the result does not
   * depend on the call order.
   */
  value(time: number, out?: Float64Array): Float64Array {
    // Playback fast path of a 1-D track (the arithmetic of evaluateTrack, so bit-identical): while `time` stays in the
    // segment of the last call, one range check, the local t and one Horner form.
    if (
      typeof time === 'number' &&
      time >= this.#lo &&
      time < this.#hi &&
      out instanceof Float64Array &&
      out.length > 0
    ) {
      const tau = time - this.#lo;
      out[0] = this.#c0 + tau * (this.#c1 + tau * (this.#c2 + tau * this.#c3));
      return out;
    }
    return this.#value(time, out);
  }

  #value(time: number, out: Float64Array | undefined): Float64Array {
    const d = this.#data;
    const o = outVector(out, d.dimension);
    const times = d.times;
    // Fast path (what evaluateTrack does there, so bit-identical): a vector track inside its keys skips the wrap modes.
    if (d.kind === 'vector' && typeof time === 'number' && time >= times[0]! && time < times[d.count - 1]!) {
      const s = locateSegment(d, this.#cursor, time);
      this.#cache(s);
      evaluateSegment(d, s, time, 0, o);
      return o;
    }
    return evaluateTrack(d, this.#cursor, checkTime(time), 0, o);
  }

  /**
   * The velocity d(value)/d(time) at `time`, per second. At an interior key the segment that starts there is used;
   * at the last key, the one that ends there. Clamped ends give 0; ping-pong flips its sign on reversed cycles.
   */
  velocity(time: number, out?: Float64Array): Float64Array {
    // The playback fast path of `value`, differentiated (the engine's order-1 form, so bit-identical).
    if (
      typeof time === 'number' &&
      time >= this.#lo &&
      time < this.#hi &&
      out instanceof Float64Array &&
      out.length > 0
    ) {
      const tau = time - this.#lo;
      out[0] = this.#c1 + tau * (2 * this.#c2 + tau * 3 * this.#c3);
      return out;
    }
    return this.#evaluate(time, 1, out);
  }

  /** The acceleration d²(value)/d(time)², per second², with the side conventions of {@link KeyframeTrack.velocity}. */
  acceleration(time: number, out?: Float64Array): Float64Array {
    return this.#evaluate(time, 2, out);
  }

  #evaluate(time: number, order: number, out: Float64Array | undefined): Float64Array {
    const o = evaluateTrack(this.#data, this.#cursor, checkTime(time), order, outVector(out, this.#data.dimension));
    this.#cache(this.#cursor.segment);
    return o;
  }

  /**
   * Loads segment s of a 1-D vector track into the playback cache (a no-op for other tracks). The forms are those of
   * `evaluateSegment` inside the segment: the engine's coefficients in τ for Hermite (`offsetCoefficients`), and for
   * linear and step x_s + τ(δ + τ(0 + τ·0)) = x_s + τ·δ (τ ≥ 0, δ without −0, `straightInto`).
   */
  #cache(s: number): void {
    const d = this.#data;
    if (d.kind !== 'vector' || d.dimension !== 1 || d.count < 2) return;
    const lo = d.times[s]!;
    const interp = d.interpolation[s]!;
    const polynomial = d.segmentKind[s] === 0;
    if (interp === 0) {
      const c = offsetCoefficients(d.spline, s, 0, cacheCoefficients);
      this.#c0 = c[0]!;
      this.#c1 = c[1]!;
      this.#c2 = c[2]!;
      this.#c3 = c[3]!;
    } else {
      const x0 = d.values[s]!;
      this.#c0 = x0;
      this.#c1 = interp === 1 ? (d.values[s + 1]! - x0) / (d.times[s + 1]! - lo) + 0 : 0;
      this.#c2 = 0;
      this.#c3 = 0;
    }
    this.#lo = polynomial ? lo : Number.NaN;
    this.#hi = polynomial ? d.times[s + 1]! : Number.NaN;
  }

  /**
   * The 1-D fast path: the value of a 1-D vector track as a number, without allocation. Equal to `value(time)[0]`
   * bit for bit.
   * @throws RangeError when the track is not 1-D.
   */
  valueScalar(time: number): number {
    if (typeof time === 'number' && time >= this.#lo && time < this.#hi) {
      const tau = time - this.#lo;
      return this.#c0 + tau * (this.#c1 + tau * (this.#c2 + tau * this.#c3));
    }
    return this.#valueScalar(time);
  }

  #valueScalar(time: number): number {
    const d = this.#data;
    if (d.dimension !== 1) throw new RangeError(`valueScalar needs a 1-D track, this one is ${d.dimension}-D`);
    return this.#value(time, scalarOut)[0]!;
  }

  /**
   * `count` (1 … `MAX_SAMPLES`) values at evenly spaced times from t0 to t1 (both included; t1 exactly for the last; one value at t0 when
   * count = 1), as a flat `Float64Array` of count·dimension numbers, each bit-identical to `value(t)`. Sequential, so
   * O(count + log n).
   */
  sample(t0: number, t1: number, count: number, out?: Float64Array): Float64Array {
    const a = checkTime(t0, 't0');
    const b = checkTime(t1, 't1');
    sampleCount(count, 'count', 1);
    const d = this.#data.dimension;
    const o = outVector(out, count * d);
    const one = new Float64Array(d);
    for (let j = 0; j < count; j++) {
      const t = j === count - 1 && count > 1 ? b : a + (j * (b - a)) / Math.max(count - 1, 1);
      evaluateTrack(this.#data, this.#cursor, t, 0, one);
      o.set(one, j * d);
    }
    return o;
  }

  /**
   * A JSON-ready description of the track: `{ format: 'hermite-keyframe-track', version: 1, kind, times, values,
   * inTangents, outTangents, interpolation, tangentMode, inWeights?, outWeights?, wrap }` with the resolved tangents.
   * `KeyframeTrack.fromJSON(JSON.parse(JSON.stringify(t.toJSON())))` rebuilds a track that evaluates bit for bit like
   * `t` (JSON numbers round-trip doubles exactly).
   */
  toJSON(): TrackJSON {
    return trackToJSON(this.#data);
  }
}

const scalarOut = new Float64Array(1);
