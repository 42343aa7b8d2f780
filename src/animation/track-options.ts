/**
 * The options of a keyframe track, their names, and their validation.
 *
 * A track holds n ≥ 1 keys: strictly increasing `times` (seconds), one value per key (a vector of any dimension ≥ 1,
 * or a unit quaternion x, y, z, w for rotation tracks), per-key in/out tangents d(value)/d(time) in value units per
 * second, a per-key interpolation (the one that starts at the key: key k's interpolation shapes segment k from
 * key k to key k + 1, as in glTF and Blender), a per-key tangent mode, per-key Bézier weights for `'weighted'` keys,
 * and a wrap mode on each side. Everything is checked here; errors name the option, the key index and the value
 * (docs/design.md §5).
 * @module
 */
import {
  arrayLike,
  describe,
  finiteNumber,
  knownKeys,
  oneOf,
  readKnots,
  readPerPoint,
  readPoints,
} from '../base/validate.ts';

/** How a segment goes from its key to the next: `'hermite'` (cubic, the default), `'linear'` or `'step'`. */
export type Interpolation = 'hermite' | 'linear' | 'step';
/** Every {@link Interpolation}, in code order (index = internal code). */
export const INTERPOLATIONS: readonly Interpolation[] = ['hermite', 'linear', 'step'];

/**
 * How a key's tangents are chosen (see `tangent-modes.ts` for the formulas):
 * `'auto'` non-uniform Catmull–Rom in time; `'auto-clamped'` Catmull–Rom limited so no segment overshoots, flat at
 * local extrema; `'smooth'` the C2 natural spline in time; `'linear'` the chord slopes to the neighbours; `'flat'`
 * zero; `'free'` the given tangent (in = out); `'broken'` the given in and out tangents; `'weighted'` a Unity
 * weighted key (given or automatic slopes, with `inWeights`/`outWeights`).
 */
export type TangentMode = 'auto' | 'auto-clamped' | 'smooth' | 'linear' | 'flat' | 'free' | 'broken' | 'weighted';
/** Every {@link TangentMode}, in code order (index = internal code). */
export const TANGENT_MODES: readonly TangentMode[] = [
  'auto',
  'auto-clamped',
  'smooth',
  'linear',
  'flat',
  'free',
  'broken',
  'weighted',
];

/**
 * What a track does outside its keys, on one side: `'clamp'` hold the end value (glTF's behaviour, the default);
 * `'loop'` repeat; `'ping-pong'` repeat back and forth; `'linear'` extrapolate along the end velocity;
 * `'cycle-offset'` repeat, shifted each cycle by (last value − first value).
 */
export type WrapMode = 'clamp' | 'loop' | 'ping-pong' | 'linear' | 'cycle-offset';
/** Every {@link WrapMode}, in code order (index = internal code). */
export const WRAP_MODES: readonly WrapMode[] = ['clamp', 'loop', 'ping-pong', 'linear', 'cycle-offset'];

/** What the values are: `'vector'` (any dimension, the default) or `'rotation'` (unit quaternions x, y, z, w). */
export type TrackKind = 'vector' | 'rotation';
/** Every {@link TrackKind}. */
export const TRACK_KINDS: readonly TrackKind[] = ['vector', 'rotation'];

/** The wrap mode before the first key and after the last one. */
export interface TrackWrap {
  /** For times before the first key. */
  readonly before: WrapMode;
  /** For times after the last key. */
  readonly after: WrapMode;
}

/** Key vectors: one array per key, or plain numbers for a 1-D track. */
export type KeyVectors = ArrayLike<ArrayLike<number>> | ArrayLike<number>;

/** The constructor options of a `KeyframeTrack`. Only `times` and `values` are required. */
export interface KeyframeTrackOptions {
  /** Key times in seconds, strictly increasing, finite; one per key. */
  readonly times: ArrayLike<number>;
  /** One value per key: arrays of one dimension, or numbers for 1-D; quaternions (x, y, z, w) for rotations. */
  readonly values: KeyVectors;
  /** Incoming tangents d(value)/d(time), per key (they end segment k − 1). Used by `'free'`/`'broken'`/`'weighted'` keys. */
  readonly inTangents?: KeyVectors;
  /** Outgoing tangents d(value)/d(time), per key (they start segment k). */
  readonly outTangents?: KeyVectors;
  /** One interpolation for all segments, or one per key (key k's shapes segment k). Default `'hermite'`. */
  readonly interpolation?: Interpolation | readonly Interpolation[];
  /** One tangent mode for all keys, or one per key. Default: `'free'`/`'broken'` where tangents are given, else `'auto-clamped'` (`'auto'` for rotations). */
  readonly tangentMode?: TangentMode | readonly TangentMode[];
  /** Bézier time weights of the incoming handles of `'weighted'` keys, in [0, 1]; default ⅓. One number or one per key. */
  readonly inWeights?: number | ArrayLike<number>;
  /** Bézier time weights of the outgoing handles of `'weighted'` keys, in [0, 1]; default ⅓. */
  readonly outWeights?: number | ArrayLike<number>;
  /** Wrap modes; a single mode applies to both sides. Default `{ before: 'clamp', after: 'clamp' }`. */
  readonly wrap?: WrapMode | Partial<TrackWrap>;
  /** `'vector'` (default) or `'rotation'` (4-D unit quaternions, interpolated on the sphere). */
  readonly kind?: TrackKind;
}

/**
 * The default Bézier weight of a key handle: ⅓ of the interval, which makes a weighted segment exactly the cubic
 * Hermite segment (docs/formulas.md F16; Unity's documented default).
 */
export const DEFAULT_WEIGHT = 1 / 3;

/**
 * The smallest spacing t_{k+1} − t_k of two keys, 10⁻⁵⁰ s (docs/design.md §5). Closer keys are a RangeError naming
 * them: the velocity divides by h and the acceleration by h², which underflows to 0 below about 1e-154 and made
 * results NaN. At this spacing h² = 1e-100, so values up to ~1e200 give finite accelerations.
 */
export const MIN_KEY_SPACING = 1e-50;

/**
 * Rotation keys whose norm differs from 1 by more than this are normalized at construction; closer ones (such as
 * float32 data read from glTF) are kept bit for bit, so round trips stay exact. Evaluation normalizes its result.
 */
export const QUATERNION_NORM_TOLERANCE = 1e-6;

/** The smallest norm a rotation key may have: below it the quaternion's direction is dominated by rounding. */
export const MIN_QUATERNION_NORM = 1e-6;

/** Validated, flat track input. Internal: the constructor resolves tangents from it. */
export interface ParsedTrack {
  readonly kind: TrackKind;
  readonly count: number;
  readonly dimension: number;
  readonly times: Float64Array;
  /** `count·dimension` values (rotations: as given, normalized when far from unit, see `readRotationKeys`). */
  readonly values: Float64Array;
  /** The given tangents, flat, or null. */
  readonly givenIn: Float64Array | null;
  readonly givenOut: Float64Array | null;
  /** Interpolation codes (index into {@link INTERPOLATIONS}), one per key. */
  readonly interpolation: Uint8Array;
  /** Tangent-mode codes (index into {@link TANGENT_MODES}), one per key. */
  readonly modes: Uint8Array;
  /** Bézier weights per key: the given weight at `'weighted'` keys, ⅓ elsewhere. */
  readonly inWeights: Float64Array;
  readonly outWeights: Float64Array;
  readonly wrap: TrackWrap;
}

const OPTION_KEYS = [
  'times',
  'values',
  'inTangents',
  'outTangents',
  'interpolation',
  'tangentMode',
  'inWeights',
  'outWeights',
  'wrap',
  'kind',
];

/**
 * Reads key vectors given as one array per key, or (1-D) as plain numbers.
 * @throws TypeError / RangeError naming `name[i]` or `name[i][k]`, a wrong count or a wrong dimension.
 */
export function readKeyVectors(
  value: unknown,
  name: string,
  count?: number,
  dimension?: number,
): Float64Array[] | null {
  if (value === undefined) return null;
  const list = arrayLike(value, name);
  if (count !== undefined && list.length !== count) {
    throw new RangeError(`${name} must hold one entry per key (${count}), got ${list.length}`);
  }
  if (list.length === 0) throw new RangeError(`${name} must hold at least 1 key, got 0`);
  const flat = ArrayBuffer.isView(list) || typeof list[0] === 'number';
  if (flat) {
    if (dimension !== undefined && dimension !== 1) {
      throw new RangeError(`${name} must hold ${dimension}-D vectors like the values, got numbers`);
    }
    const out = new Float64Array(list.length);
    for (let i = 0; i < list.length; i++) out[i] = finiteNumber(list[i], `${name}[${i}]`);
    return [out, Float64Array.of(1)];
  }
  const points = readPoints(list, name, 1, 'a keyframe track', dimension);
  return [points.data, Float64Array.of(points.dimension)];
}

function readChoices(value: unknown, name: string, count: number, allowed: readonly string[], fallback: Uint8Array) {
  if (value === undefined) return fallback;
  const out = new Uint8Array(count);
  if (!Array.isArray(value)) {
    out.fill(allowed.indexOf(oneOf(value, name, allowed)));
    return out;
  }
  if (value.length !== count) throw new RangeError(`${name} must be one value or ${count} values, got ${value.length}`);
  for (let i = 0; i < count; i++) out[i] = allowed.indexOf(oneOf(value[i], `${name}[${i}]`, allowed));
  return out;
}

/** Reads `wrap`: a single mode for both sides, or `{ before?, after? }` (missing sides clamp). */
export function readWrap(value: unknown, name = 'wrap'): TrackWrap {
  if (value === undefined) return { before: 'clamp', after: 'clamp' };
  if (typeof value === 'string') {
    const mode = oneOf(value, name, WRAP_MODES);
    return { before: mode, after: mode };
  }
  if (typeof value !== 'object' || value === null || Array.isArray(value)) {
    throw new TypeError(`${name} must be a wrap mode or { before, after }, got ${describe(value)}`);
  }
  knownKeys(value, name, ['before', 'after']);
  const v = value as { before?: unknown; after?: unknown };
  return {
    before: v.before === undefined ? 'clamp' : oneOf(v.before, `${name}.before`, WRAP_MODES),
    after: v.after === undefined ? 'clamp' : oneOf(v.after, `${name}.after`, WRAP_MODES),
  };
}

/**
 * Checks rotation keys: keys far from unit length are normalized (see {@link QUATERNION_NORM_TOLERANCE}). Keys are
 * never hemisphere-flipped: glTF 2.0 Appendix C evaluates a CUBICSPLINE rotation on the stored triplets, and negating
 * a key (with its tangents) changes that curve; only slerp takes the shortest path (`quaternion.ts`).
 * @throws RangeError for a key of norm below {@link MIN_QUATERNION_NORM}.
 */
function readRotationKeys(values: Float64Array): void {
  const n = values.length / 4;
  for (let i = 0; i < n; i++) {
    const o = 4 * i;
    const norm = Math.hypot(values[o]!, values[o + 1]!, values[o + 2]!, values[o + 3]!);
    if (!(norm >= MIN_QUATERNION_NORM)) {
      throw new RangeError(`values[${i}] is a quaternion of norm ${describe(norm)}; rotation keys must be non-zero`);
    }
    if (Math.abs(norm - 1) > QUATERNION_NORM_TOLERANCE) for (let k = 0; k < 4; k++) values[o + k]! /= norm;
  }
}

const MODE_FREE = TANGENT_MODES.indexOf('free');
const MODE_BROKEN = TANGENT_MODES.indexOf('broken');
const ROTATION_MODES = new Set<TangentMode>(['auto', 'linear', 'flat', 'free', 'broken']);

/**
 * Validates the constructor options of a keyframe track.
 * @throws TypeError for a wrong kind of value, RangeError for a bad value; each names the option and the key index.
 */
export function parseTrackOptions(options: unknown): ParsedTrack {
  if (typeof options !== 'object' || options === null) {
    throw new TypeError(`KeyframeTrack options must be an object, got ${describe(options)}`);
  }
  knownKeys(options, 'KeyframeTrack options', OPTION_KEYS);
  const o = options as Record<string, unknown>;
  const kind = o.kind === undefined ? 'vector' : oneOf(o.kind, 'kind', TRACK_KINDS);
  const [values, dim] = readKeyVectors(o.values, 'values') ?? [];
  if (!values || !dim) throw new TypeError('values must be an array of key values, got undefined');
  const d = dim[0]!;
  const n = values.length / d;
  if (kind === 'rotation' && d !== 4) {
    throw new RangeError(`values of a rotation track must be quaternions (x, y, z, w), got ${d} coordinates`);
  }
  const times = readKnots(o.times, 'times', n);
  for (let i = 1; i < n; i++) {
    const h = times[i]! - times[i - 1]!;
    if (!(h >= MIN_KEY_SPACING)) {
      throw new RangeError(
        `times[${i}] − times[${i - 1}] = ${h} is below MIN_KEY_SPACING = ${MIN_KEY_SPACING} s; keys that close make velocities and accelerations overflow`,
      );
    }
  }
  const givenIn = readKeyVectors(o.inTangents, 'inTangents', n, d)?.[0] ?? null;
  const givenOut = readKeyVectors(o.outTangents, 'outTangents', n, d)?.[0] ?? null;
  if (kind === 'rotation') readRotationKeys(values);
  const interpolation = readChoices(o.interpolation, 'interpolation', n, INTERPOLATIONS, new Uint8Array(n));
  const modes = readChoices(
    o.tangentMode,
    'tangentMode',
    n,
    TANGENT_MODES,
    defaultModes(kind, n, d, givenIn, givenOut),
  );
  for (let i = 0; i < n; i++) checkMode(kind, i, modes[i]!, d, givenIn, givenOut);
  const inWeights = weights(o.inWeights, 'inWeights', n, modes);
  const outWeights = weights(o.outWeights, 'outWeights', n, modes);
  return {
    kind,
    count: n,
    dimension: d,
    times,
    values,
    givenIn,
    givenOut,
    interpolation,
    modes,
    inWeights,
    outWeights,
    wrap: readWrap(o.wrap),
  };
}

function sameTangent(a: Float64Array, b: Float64Array, i: number, d: number): boolean {
  for (let k = 0; k < d; k++) if (a[i * d + k] !== b[i * d + k]) return false;
  return true;
}

function defaultModes(kind: TrackKind, n: number, d: number, gi: Float64Array | null, go: Float64Array | null) {
  const modes = new Uint8Array(n);
  const auto = TANGENT_MODES.indexOf(kind === 'rotation' ? 'auto' : 'auto-clamped');
  for (let i = 0; i < n; i++) {
    if (gi && go) modes[i] = sameTangent(gi, go, i, d) ? MODE_FREE : MODE_BROKEN;
    else modes[i] = gi || go ? MODE_FREE : auto;
  }
  return modes;
}

function checkMode(
  kind: TrackKind,
  i: number,
  code: number,
  d: number,
  gi: Float64Array | null,
  go: Float64Array | null,
) {
  const mode = TANGENT_MODES[code]!;
  if (kind === 'rotation' && !ROTATION_MODES.has(mode)) {
    throw new RangeError(
      `tangentMode[${i}] = '${mode}' is not available on a rotation track; use one of ${[...ROTATION_MODES].map((m) => `'${m}'`).join(', ')}`,
    );
  }
  if (code === MODE_FREE) {
    if (!gi && !go) throw new RangeError(`tangentMode[${i}] = 'free' needs inTangents or outTangents`);
    if (gi && go && !sameTangent(gi, go, i, d)) {
      throw new RangeError(
        `tangentMode[${i}] = 'free' needs inTangents[${i}] = outTangents[${i}]; use 'broken' for unequal tangents`,
      );
    }
  }
  if (code === MODE_BROKEN && !(gi && go)) {
    throw new RangeError(`tangentMode[${i}] = 'broken' needs both inTangents and outTangents`);
  }
}

function weights(value: unknown, name: string, n: number, modes: Uint8Array): Float64Array {
  const out = value === undefined ? new Float64Array(n).fill(DEFAULT_WEIGHT) : readPerPoint(value, name, n, 0, 1);
  const weighted = TANGENT_MODES.indexOf('weighted');
  for (let i = 0; i < n; i++) if (modes[i] !== weighted) out[i] = DEFAULT_WEIGHT;
  return out;
}
