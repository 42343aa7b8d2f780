/**
 * Web Animations export: a track as keyframes `[{ offset, value, easing }]` for `element.animate` (W3C Web Animations
 * Level 1 §4.4 and §5.3: a keyframe's `easing` shapes the interval to the next keyframe, and the property is
 * interpolated linearly between the two values with that eased progress).
 *
 * Every segment is a Bézier in (time, value) (Hermite: time handles at ⅓ and ⅔, F2; weighted: F16), so its eased
 * progress is exactly `cubic-bezier(x1, p1, x2, p2)` with x1, x2 the normalized time handles and
 * p1 = (Y1 − Y0)/(Y3 − Y0), p2 = (Y2 − Y0)/(Y3 − Y0) from the value handles Y. Linear segments give `'linear'` and
 * step segments `'steps(1, jump-end)'`. A 1-D segment whose end values are equal but which moves in between (a bump)
 * is split at its extremum by de Casteljau (F3), with one extra keyframe; an n-D segment needs the same progress for
 * every coordinate (all values moving along a straight line with proportional handles, to a relative 1e-9) and is
 * otherwise rejected: export the coordinates as separate 1-D tracks. Offsets are (t − t₀)/(t_{n−1} − t₀).
 * Wrap modes are not keyframes; {@link webAnimationTiming} gives the matching timing options.
 * @module
 */

import { describe } from '../base/validate.ts';
import { solveQuadratic } from '../math/poly-roots.ts';
import { KeyframeTrack, trackData } from './keyframe-track.ts';

/** One Web Animations keyframe. `value` is a number for 1-D tracks and an array otherwise. */
export interface WebAnimationKeyframe {
  /** In [0, 1]. */
  offset: number;
  /** The key value. */
  value: number | number[];
  /** The easing of the interval to the next keyframe. */
  easing: string;
}

/** Relative agreement required between coordinates' eased progress in an n-D segment. */
const SHARED_EASING_TOLERANCE = 1e-9;

/** de Casteljau split of a cubic Bézier's controls `c[0 … 3]` at u: returns [left, right]. */
function split(c: number[], u: number): [number[], number[]] {
  const lerp = (a: number, b: number) => a + (b - a) * u;
  const a = lerp(c[0]!, c[1]!);
  const b = lerp(c[1]!, c[2]!);
  const d = lerp(c[2]!, c[3]!);
  const e = lerp(a, b);
  const f = lerp(b, d);
  const g = lerp(e, f);
  return [
    [c[0]!, a, e, g],
    [g, f, d, c[3]!],
  ];
}

const num = (x: number) => (Object.is(x, -0) ? '0' : String(x));

/**
 * The track's keyframes (module header).
 * @throws TypeError for a non-track; RangeError for a rotation track, or an n-D segment whose coordinates need
 *   different easings (the message names the segment).
 * @example
 * ```ts
 * const t = new KeyframeTrack({ times: [0, 2], values: [0, 100], tangentMode: 'flat' });
 * element.animate(
 *   toWebAnimationKeyframes(t).map((k) => ({ offset: k.offset, easing: k.easing, transform: `translateX(${k.value}px)` })),
 *   webAnimationTiming(t),
 * );
 * ```
 */
export function toWebAnimationKeyframes(track: KeyframeTrack): WebAnimationKeyframe[] {
  if (!(track instanceof KeyframeTrack)) throw new TypeError(`track must be a KeyframeTrack, got ${describe(track)}`);
  const data = trackData(track);
  if (data.kind === 'rotation')
    throw new RangeError('Web Animations cannot interpolate quaternions; export a vector track');
  const { count: n, dimension: d, times, values } = data;
  const span = times[n - 1]! - times[0]!;
  const offset = (t: number) => (n === 1 ? 0 : Math.min(1, Math.max(0, (t - times[0]!) / span)));
  const keyValue = (v: number[]) => (d === 1 ? v[0]! : v);
  const out: WebAnimationKeyframe[] = [];
  for (let s = 0; s < n - 1; s++) {
    const start = Array.from(values.subarray(s * d, (s + 1) * d));
    const interp = data.interpolation[s];
    if (interp !== 0) {
      out.push({
        offset: offset(times[s]!),
        value: keyValue(start),
        easing: interp === 1 ? 'linear' : 'steps(1, jump-end)',
      });
      continue;
    }
    const h = times[s + 1]! - times[s]!;
    const weighted = data.segmentKind[s] === 1;
    const wo = weighted ? data.outWeights[s]! : 1 / 3;
    const wi = weighted ? data.inWeights[s + 1]! : 1 / 3;
    const x = [0, wo, 1 - wi, 1];
    const ys: number[][] = [];
    for (let k = 0; k < d; k++) {
      const y0 = values[s * d + k]!;
      const y3 = values[(s + 1) * d + k]!;
      ys.push([y0, y0 + h * data.outTangents[s * d + k]! * wo, y3 - h * data.inTangents[(s + 1) * d + k]! * wi, y3]);
    }
    let pieces: [number[], number[][]][] = [[x, ys]];
    const y = ys[0]!;
    if (d === 1 && y[3] === y[0] && (y[1] !== y[0] || y[2] !== y[0])) {
      // A bump: split where |Y − Y0| is largest, a root of Y′(u) (a quadratic).
      const r = new Float64Array(2);
      const e1 = 3 * (y[1]! - y[0]!);
      const e2 = 3 * (y[2]! - 2 * y[1]! + y[0]!);
      const e3 = y[3]! - 3 * y[2]! + 3 * y[1]! - y[0]!;
      let u = 0.5;
      let best = -1;
      for (let j = 0, c = solveQuadratic(r, e1, 2 * e2, 3 * e3); j < c; j++) {
        const v = r[j]!;
        const dev = Math.abs(((e3 * v + e2) * v + e1) * v);
        if (v > 0 && v < 1 && dev > best) [u, best] = [v, dev];
      }
      const [xl, xr] = split(x, u);
      const [yl, yr] = split(y, u);
      pieces = [
        [xl, [yl]],
        [xr, [yr]],
      ];
    }
    for (const [px, py] of pieces) {
      const t0 = times[s]! + h * px[0]!;
      const w = px[3]! - px[0]!;
      out.push({ offset: offset(t0), value: keyValue(py.map((c) => c[0]!)), easing: sharedEasing(px, py, w, s) });
    }
  }
  out.push({
    offset: n === 1 ? 0 : 1,
    value: keyValue(Array.from(values.subarray((n - 1) * d, n * d))),
    easing: 'linear',
  });
  return out;
}

function sharedEasing(x: number[], ys: number[][], w: number, segment: number): string {
  let p1: number | null = null;
  let p2 = 0;
  for (const y of ys) {
    const range = y[3]! - y[0]!;
    if (range === 0) {
      if (y[1] !== y[0] || y[2] !== y[0]) {
        throw new RangeError(
          `segment ${segment}: a coordinate returns to its start value; Web Animations needs one easing`,
        );
      }
      continue;
    }
    const q1 = (y[1]! - y[0]!) / range;
    const q2 = (y[2]! - y[0]!) / range;
    if (p1 === null) {
      p1 = q1;
      p2 = q2;
    } else if (
      Math.abs(q1 - p1) > SHARED_EASING_TOLERANCE * (1 + Math.abs(p1)) ||
      Math.abs(q2 - p2) > SHARED_EASING_TOLERANCE * (1 + Math.abs(p2))
    ) {
      throw new RangeError(
        `segment ${segment}: its coordinates need different easings; Web Animations has one per keyframe (export 1-D tracks)`,
      );
    }
  }
  if (p1 === null) return 'linear';
  const x1 = (x[1]! - x[0]!) / w;
  const x2 = (x[2]! - x[0]!) / w;
  return `cubic-bezier(${num(x1)}, ${num(p1)}, ${num(x2)}, ${num(p2)})`;
}

/** Web Animations timing options matching a track: duration in ms, iterations and direction from its wrap. */
export interface WebAnimationTiming {
  /** (t_{n−1} − t₀)·1000, milliseconds. */
  duration: number;
  /** Infinity when the track loops after its end, else 1. */
  iterations: number;
  /** `'alternate'` for ping-pong, else `'normal'`. */
  direction: 'normal' | 'alternate';
  /** `'both'`: hold the end values, like clamp. */
  fill: 'both';
}

/**
 * Timing for {@link toWebAnimationKeyframes}: `loop` after the end → `iterations: Infinity`; `ping-pong` →
 * `direction: 'alternate'` too; otherwise one iteration with `fill: 'both'` (clamp). `'linear'` and `'cycle-offset'`
 * have no Web Animations equivalent (use `iterationComposite: 'accumulate'` where supported for cycle-offset) and
 * play once.
 * @example
 * ```ts
 * webAnimationTiming(new KeyframeTrack({ times: [0, 2], values: [0, 1], wrap: 'loop' }));
 * // { duration: 2000, iterations: Infinity, direction: 'normal', fill: 'both' }
 * ```
 */
export function webAnimationTiming(track: KeyframeTrack): WebAnimationTiming {
  if (!(track instanceof KeyframeTrack)) throw new TypeError(`track must be a KeyframeTrack, got ${describe(track)}`);
  const [t0, t1] = track.domain;
  const after = track.wrap.after;
  const repeats = after === 'loop' || after === 'ping-pong';
  return {
    duration: (t1 - t0) * 1000,
    iterations: repeats ? Number.POSITIVE_INFINITY : 1,
    direction: after === 'ping-pong' ? 'alternate' : 'normal',
    fill: 'both',
  };
}
