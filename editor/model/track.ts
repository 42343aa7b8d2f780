/**
 * The animation of Graph mode, built: the default channels, keys, the library `KeyframeTrack` a key list builds (and
 * what it resolves: values, slopes, the keys' Bézier handles, the easing of the CSS export), key selections, and the
 * time range and shift of a whole animation. Pure functions of the model; the undoable edits of keys are in
 * `track-commands.ts`.
 * @module
 */
import { KeyframeTrack, type TrackWrap } from 'hermite';
import {
  type Animation,
  CHANNELS,
  type Channel,
  type KeyInterp,
  type KeyMode,
  type Selection,
  type TrackKey,
} from './types.ts';

/** The least time between two keys, seconds. */
export const KEY_GAP = 1e-3;

/** The default Bézier handle weight, ⅓ of the interval: a weighted key with it is plain Hermite. */
export const THIRD = 1 / 3;

/** A key with computed slopes (or the given ones for a manual mode) and ⅓ weights. */
export function makeKey(t: number, v: number, mode: KeyMode = 'auto-clamped', interp: KeyInterp = 'hermite'): TrackKey {
  return { t, v, mode, interp, inS: 0, outS: 0, inW: THIRD, outW: THIRD };
}

/** Hold the end values on both sides (glTF's behaviour). */
export const CLAMP: TrackWrap = Object.freeze({ before: 'clamp', after: 'clamp' });

/** Progress 0 → 1 over 2 s with a pause at 0.5–1 s; a 30° wobble; a pulse of the scale. */
export const DEFAULT_ANIMATION: Animation = {
  progress: [makeKey(0, 0), makeKey(0.5, 0.35), makeKey(1, 0.4), makeKey(1.5, 0.8), makeKey(2, 1)],
  rotation: [makeKey(0, 0), makeKey(1, 30), makeKey(2, 0)],
  scale: [makeKey(0, 1), makeKey(1, 1.5), makeKey(2, 1)],
  align: true,
  wrap: { progress: CLAMP, rotation: CLAMP, scale: CLAMP },
};

/** What each channel's value means, for labels. */
export const CHANNEL_UNITS: Readonly<Record<Channel, string>> = {
  progress: 'of the path length (0…1)',
  rotation: 'degrees',
  scale: '× size',
};

const cache = new WeakMap<readonly TrackKey[], Map<string, KeyframeTrack | null>>();

/**
 * The library track of the keys with the channel's wrap modes (which also shape the automatic tangents of the end
 * keys), cached per keys array and wrap; null with fewer than two keys.
 */
export function buildTrack(keys: readonly TrackKey[], wrap: TrackWrap = CLAMP): KeyframeTrack | null {
  let byWrap = cache.get(keys);
  if (!byWrap) {
    byWrap = new Map();
    cache.set(keys, byWrap);
  }
  const id = `${wrap.before}/${wrap.after}`;
  if (byWrap.has(id)) return byWrap.get(id)!;
  const track =
    keys.length < 2
      ? null
      : new KeyframeTrack({
          times: keys.map((k) => k.t),
          values: keys.map((k) => k.v),
          inTangents: keys.map((k) => (k.mode === 'free' ? k.outS : k.inS)), // free: one slope, the out one
          outTangents: keys.map((k) => k.outS),
          inWeights: keys.map((k) => k.inW),
          outWeights: keys.map((k) => k.outW),
          interpolation: keys.map((k) => k.interp),
          tangentMode: keys.map((k) => k.mode),
          wrap,
        });
  byWrap.set(id, track);
  return track;
}

/** The value of the keys at time t (a single key is constant; none is `empty`). */
export function trackValue(keys: readonly TrackKey[], t: number, empty = 0, wrap: TrackWrap = CLAMP): number {
  const track = buildTrack(keys, wrap);
  if (track) return track.valueScalar(t);
  return keys[0]?.v ?? empty;
}

/** The value every channel has without keys: no progress, no turn, unit scale. */
export const CHANNEL_REST: Readonly<Record<Channel, number>> = { progress: 0, rotation: 0, scale: 1 };

/** The slopes [in, out] the library resolved for key i (the stored ones when the track cannot be built). */
export function resolvedSlopes(keys: readonly TrackKey[], i: number, wrap: TrackWrap = CLAMP): [number, number] {
  const track = buildTrack(keys, wrap);
  const k = keys[i]!;
  if (!track) return [k.inS, k.outS];
  return [track.inTangent(i)[0]!, track.outTangent(i)[0]!];
}

/** The selected key indices of a channel (an empty list when the selection is elsewhere). */
export function selectedKeys(selection: Selection, channel: Channel): readonly number[] {
  return selection?.kind === 'keys' && selection.channel === channel ? selection.indices : [];
}

/** A key selection, indices sorted and unique; null for none. */
export function keySelection(channel: Channel, indices: Iterable<number>): Selection {
  const list = [...new Set(indices)].sort((a, b) => a - b);
  return list.length ? { kind: 'keys', channel, indices: list } : null;
}

/** A point in the graph: (time s, value). */
export type GraphPoint = readonly [number, number];

/**
 * The Bézier handles of key i in (time, value), as the library evaluates the segments: the out handle at
 * (tᵢ + w·Δ, vᵢ + w·Δ·outSlope) with Δ = tᵢ₊₁ − tᵢ and w the key's out weight (⅓ unless the key is weighted), the
 * in handle mirrored over the previous interval. A side without a cubic segment (an end key, or a linear or step
 * segment) has no handle.
 */
export function keyHandles(
  keys: readonly TrackKey[],
  i: number,
  wrap: TrackWrap = CLAMP,
): { in: GraphPoint | null; out: GraphPoint | null } {
  const track = buildTrack(keys, wrap);
  const k = keys[i];
  if (!track || !k) return { in: null, out: null };
  const [inS, outS] = resolvedSlopes(keys, i, wrap);
  const [inW, outW] = track.weights(i);
  const prev = keys[i - 1];
  const next = keys[i + 1];
  const out = next && k.interp === 'hermite' ? outW * (next.t - k.t) : null;
  const back = prev && prev.interp === 'hermite' ? inW * (k.t - prev.t) : null;
  return {
    in: back === null ? null : [k.t - back, k.v - back * inS],
    out: out === null ? null : [k.t + out, k.v + out * outS],
  };
}

/**
 * The keys as an easing on [0, 1]: time mapped by x = (t − t_first) / T with T the keys' span, and the resolved
 * slopes multiplied by T (dv/dx = T · dv/dt), so x ↦ value is the same curve as t ↦ value. Null with fewer than two
 * keys. This is what the CSS easing export reads.
 */
export function easingTrack(keys: readonly TrackKey[], wrap: TrackWrap = CLAMP): KeyframeTrack | null {
  const track = buildTrack(keys, wrap);
  if (!track) return null;
  const t0 = keys[0]!.t;
  const span = keys.at(-1)!.t - t0;
  return new KeyframeTrack({
    times: keys.map((k, i) => (i === keys.length - 1 ? 1 : (k.t - t0) / span)),
    values: keys.map((k) => k.v),
    inTangents: keys.map((_, i) => track.inTangent(i)[0]! * span),
    outTangents: keys.map((_, i) => track.outTangent(i)[0]! * span),
    inWeights: keys.map((_, i) => track.weights(i)[0]),
    outWeights: keys.map((_, i) => track.weights(i)[1]),
    interpolation: keys.map((k) => k.interp),
    tangentMode: keys.map((k) => (k.mode === 'weighted' ? 'weighted' : 'broken')),
  });
}

/** The time range [first key, last key] over every channel with keys; [0, 0] for none. */
export function animationRange(a: Animation): [number, number] {
  let t0 = Number.POSITIVE_INFINITY;
  let t1 = Number.NEGATIVE_INFINITY;
  for (const c of CHANNELS) {
    const keys = a[c];
    if (!keys.length) continue;
    t0 = Math.min(t0, keys[0]!.t);
    t1 = Math.max(t1, keys.at(-1)!.t);
  }
  return t0 <= t1 ? [t0, t1] : [0, 0];
}

/** Every key of every channel moved by dt seconds (the curves move with them, unchanged in shape). */
export function shiftAnimation(a: Animation, dt: number): Animation {
  if (dt === 0) return a;
  const shift = (keys: readonly TrackKey[]) => keys.map((k) => ({ ...k, t: k.t + dt }));
  return { ...a, progress: shift(a.progress), rotation: shift(a.rotation), scale: shift(a.scale) };
}
