/**
 * Lottie (Bodymovin) keyframes ⇄ keyframe-track options: the exact mapping between a Lottie temporal easing and a
 * weighted Bézier segment (docs/lottie.md).
 *
 * A Lottie key k holds the value s_k and, unless it is a hold key (`h: 1`), the easing of the segment to key k + 1:
 * an out handle `o = {x, y}` and an in handle `i = {x, y}`, fractions of the interval h in time (x) and of the value
 * change Δv = s_{k+1} − s_k (y). The value is s_k + Δv·Y(u) at the time fraction X(u) = (time − t_k)/h, with
 * X = Bézier(0, o.x, i.x, 1) and Y = Bézier(0, o.y, i.y, 1). That is a weighted segment (docs/formulas.md F16) with
 * weights w⁺ = o.x, w⁻ = 1 − i.x and slopes s⁺ = o.y·Δv/(o.x·h), s⁻ = (1 − i.y)·Δv/((1 − i.x)·h): the handles
 * y0 + h·s⁺·w⁺ = y0 + o.y·Δv and y3 − h·s⁻·w⁻ = y0 + i.y·Δv are Lottie's. So the mapping is exact in both directions,
 * up to rounding, for every value dimension with its own y handles; dimensions that share one time curve share
 * weights. Equal keys (Δv = 0) give slopes 0: the constant that Lottie plays, whatever the handles.
 * @module
 */
import type { Interpolation, TangentMode } from './track-options.ts';

/** One Lottie keyframe after reading: times in frames, values and handles per dimension. */
export interface LottieKey {
  /** Frame of the key. */
  readonly t: number;
  /** The value at the key. */
  readonly s: readonly number[];
  /** A hold key: the value stays s until the next key. */
  readonly hold: boolean;
  /** Easing of the segment that starts here, per dimension (absent at the last key and at hold keys). */
  readonly o?: { readonly x: readonly number[]; readonly y: readonly number[] };
  readonly i?: { readonly x: readonly number[]; readonly y: readonly number[] };
}

/**
 * A weight of 0 (a handle with no reach in time) with a non-zero value reach needs an infinite slope; it is replaced
 * by this weight, which moves the handle by 2⁻³⁰ of the interval in time (far below a frame's float32 resolution).
 */
export const MIN_LOTTIE_WEIGHT = 2 ** -30;

/** Track options of keys read from Lottie, for `new KeyframeTrack(…)`, times in seconds. */
export interface LottieTrackOptions {
  readonly times: number[];
  readonly values: number[][];
  readonly inTangents: number[][];
  readonly outTangents: number[][];
  readonly inWeights: number[];
  readonly outWeights: number[];
  readonly tangentMode: TangentMode[];
  readonly interpolation: Interpolation[];
}

/**
 * Keys of dimensions `dims` (indices into each key's value) → weighted-track options (module header). Hold keys give
 * `'step'` segments. Times are (frame + 0)/frameRate seconds.
 * @example
 * ```ts
 * lottieKeysToTrack([{ t: 0, s: [0], hold: false, o: { x: [0.5], y: [0] }, i: { x: [0.5], y: [1] } },
 *   { t: 30, s: [100], hold: false }], [0], 30); // an ease-in-out from 0 to 100 over one second
 * ```
 */
export function lottieKeysToTrack(keys: readonly LottieKey[], dims: readonly number[], frameRate: number) {
  const n = keys.length;
  const d = dims.length;
  const zero = () => new Array<number>(d).fill(0);
  const o: LottieTrackOptions = {
    times: keys.map((k) => k.t / frameRate),
    values: keys.map((k) => dims.map((j) => k.s[j]!)),
    inTangents: keys.map(zero),
    outTangents: keys.map(zero),
    inWeights: new Array<number>(n).fill(1 / 3),
    outWeights: new Array<number>(n).fill(1 / 3),
    tangentMode: new Array<TangentMode>(n).fill('weighted'),
    interpolation: new Array<Interpolation>(n).fill('hermite'),
  };
  for (let k = 0; k + 1 < n; k++) {
    const key = keys[k]!;
    if (key.hold || !key.o || !key.i) {
      o.interpolation[k] = 'step';
      continue;
    }
    const h = o.times[k + 1]! - o.times[k]!;
    const wOut = Math.max(key.o.x[dims[0]!] ?? key.o.x[0]!, 0);
    const wIn = Math.max(1 - (key.i.x[dims[0]!] ?? key.i.x[0]!), 0);
    const wo = wOut > 0 ? wOut : MIN_LOTTIE_WEIGHT;
    const wi = wIn > 0 ? wIn : MIN_LOTTIE_WEIGHT;
    o.outWeights[k] = wo;
    o.inWeights[k + 1] = wi;
    for (let j = 0; j < d; j++) {
      const dv = o.values[k + 1]![j]! - o.values[k]![j]!;
      const oy = key.o.y[dims[j]!] ?? key.o.y[0]!;
      const iy = key.i.y[dims[j]!] ?? key.i.y[0]!;
      o.outTangents[k]![j] = dv === 0 ? 0 : (oy * dv) / (wo * h);
      o.inTangents[k + 1]![j] = dv === 0 ? 0 : ((1 - iy) * dv) / (wi * h);
    }
  }
  return o;
}

/** The time handle x of dimension j, or of dimension 0 when the key gives one for all. */
export function handleX(handle: { readonly x: readonly number[] }, j: number): number {
  return handle.x[j] ?? handle.x[0]!;
}
