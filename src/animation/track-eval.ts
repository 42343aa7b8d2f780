/**
 * The flat data of a keyframe track and the pure functions that evaluate it. `KeyframeTrack` is a facade over these.
 *
 * A track is evaluated by the spline engine behind `HermiteSpline` (`core/spline-data.ts`, docs/design.md §2):
 * its {@link TrackData.spline} is an open spline whose knots are the key times, whose points are the values and whose
 * in/out tangents are the keys' tangents d(value)/d(time). So segment k spans [t_k, t_{k+1}], h = t_{k+1} − t_k, and a
 * time is located by the engine's knot search (`locateNear`, hinted by the cursor). Cubic Hermite segments
 * (docs/formulas.md F1, F4) are the engine's power coefficients c0 + t(c1 + t(c2 + t·c3)), c1 = h·m⁺_k,
 * c2 = 3(x_{k+1} − x_k) − 2c1 − h·m⁻_{k+1}, c3 = 2(x_k − x_{k+1}) + c1 + h·m⁻_{k+1}. Vector tracks evaluate them in
 * the offset τ = time − t_k, as b0 + τ(b1 + τ(b2 + τ·b3)) with b_k = c_k/h^k (the engine's
 * `evaluateSegmentAtOffset`), so that playback costs no division per call: within a few ulps of the spline's value
 * in t, and every path of the track (cache, general, sampled, wrapped) gives the same doubles. Rotation tracks use
 * the engine's t form and its derivatives for the normalization. What is the track's own is layered over that
 * engine here:
 * - per-key interpolation: `'linear'` segments are x_k + τ·δ with τ = time − t_k and δ = (x_{k+1} − x_k)/h (slerp for
 *   rotations, `quaternion.ts`), `'step'` segments hold x_k; weighted segments (either key `'weighted'`) are Bézier
 *   segments with weighted time handles (`weighted.ts`, docs/formulas.md F16);
 * - rotations: the R⁴ Hermite curve of the quaternions, normalized with its derivatives (`normalizeCurve`);
 * - wrap modes outside the keys (`wrap.ts`), and the one-sided end values and velocities they extrapolate from;
 * - exact keys: at an interior key t_k a segment starts (segment k is used); at the last key the last segment ends,
 *   and every key reads back its own value exactly (step segments included, as in glTF); the velocity at the end of a
 *   Hermite segment is the key's in-tangent exactly.
 * @module
 */
import {
  createSplineData,
  evaluateSegmentAtOffset,
  type Location,
  locateNear,
  type SplineData,
  evaluateSegment as splineSegment,
} from '../core/spline-data.ts';
import { normalizeCurve, quatExp, quatLog, quatMultiply, slerpInto } from './quaternion.ts';
import type { ParsedTrack, TrackKind, TrackWrap } from './track-options.ts';
import { weightedSegmentEval } from './weighted.ts';
import { type WrapLocation, wrapTime } from './wrap.ts';

/** Segment kinds (0 is a polynomial: Hermite, linear or step, by the key's interpolation). */
const WEIGHTED = 1;
const SLERP = 2;

/** Interpolation codes (index into `INTERPOLATIONS` of `track-options.ts`). */
const LINEAR = 1;
const STEP = 2;

/** Everything a track evaluates from. All arrays are owned by the track and never handed out. */
export interface TrackData {
  readonly kind: TrackKind;
  readonly count: number;
  readonly dimension: number;
  readonly times: Float64Array;
  readonly values: Float64Array;
  readonly inTangents: Float64Array;
  readonly outTangents: Float64Array;
  readonly interpolation: Uint8Array;
  readonly modes: Uint8Array;
  readonly inWeights: Float64Array;
  readonly outWeights: Float64Array;
  readonly wrap: TrackWrap;
  /** Per segment: 0 polynomial (Hermite, linear or step, by `interpolation`), 1 weighted Bézier, 2 slerp. */
  readonly segmentKind: Uint8Array;
  /**
   * The spline the Hermite segments are evaluated from: knots `times`, points `values`, tangents `inTangents` and
   * `outTangents` (the same arrays), open; its power coefficients are in the local t = (time − t_k)/h (vector tracks
   * evaluate them rescaled to τ = time − t_k).
   */
  readonly spline: SplineData;
  /** Vector: x_{n−1} − x₀ (the cycle offset). Rotation: log(q_{n−1}·q₀⁻¹), pure. */
  readonly cycleOffset: Float64Array;
  /** Value, one-sided velocity at t₀ (from the right) and at t₁ (from the left). */
  readonly startValue: Float64Array;
  readonly startVelocity: Float64Array;
  readonly endValue: Float64Array;
  readonly endVelocity: Float64Array;
}

/**
 * The cursor of sequential playback: the last segment found (and its local t), the engine's `Location`. Any value is
 * safe; the segment is only a hint.
 */
export type TrackCursor = Location;

/** A fresh cursor at segment 0. */
export function createCursor(): TrackCursor {
  return { segment: 0, t: 0 };
}

const WEIGHTED_MODE = 7;

/** Builds the track data from validated input and resolved tangents. */
export function createTrackData(p: ParsedTrack, inT: Float64Array, outT: Float64Array): TrackData {
  const { count: n, dimension: d, times, values, interpolation, modes } = p;
  const segments = Math.max(n - 1, 0);
  const segmentKind = new Uint8Array(segments);
  for (let s = 0; s < segments; s++) {
    const interp = interpolation[s]!;
    if (interp === 0 && (modes[s] === WEIGHTED_MODE || modes[s + 1] === WEIGHTED_MODE)) segmentKind[s] = WEIGHTED;
    if (interp === LINEAR && p.kind === 'rotation') segmentKind[s] = SLERP;
  }
  const cycleOffset = new Float64Array(d);
  if (p.kind === 'rotation') {
    const q = new Float64Array(8);
    q.set(values.subarray(4 * (n - 1), 4 * n));
    q.set([-values[0]!, -values[1]!, -values[2]!, values[3]!], 4);
    const r0 = Math.hypot(values[0]!, values[1]!, values[2]!, values[3]!);
    const r1 = Math.hypot(q[0]!, q[1]!, q[2]!, q[3]!);
    quatMultiply(q, 0, q.slice(0, 4), 0, q.slice(4), 0);
    for (let k = 0; k < 4; k++) q[k]! /= r0 * r1;
    quatLog(cycleOffset, 0, q, 0);
  } else {
    for (let j = 0; j < d; j++) cycleOffset[j] = values[(n - 1) * d + j]! - values[j]!;
  }
  const data: TrackData = {
    kind: p.kind,
    count: n,
    dimension: d,
    times,
    values,
    inTangents: inT,
    outTangents: outT,
    interpolation,
    modes,
    inWeights: p.inWeights,
    outWeights: p.outWeights,
    wrap: p.wrap,
    segmentKind,
    spline: createSplineData(d, false, times, values, inT, outT),
    cycleOffset,
    startValue: new Float64Array(d),
    startVelocity: new Float64Array(d),
    endValue: new Float64Array(d),
    endVelocity: new Float64Array(d),
  };
  const cursor = createCursor();
  evaluateInside(data, cursor, times[0]!, 0, data.startValue);
  evaluateInside(data, cursor, times[n - 1]!, 0, data.endValue);
  if (n > 1) {
    evaluateInside(data, cursor, times[0]!, 1, data.startVelocity);
    evaluateInside(data, cursor, times[n - 1]!, 1, data.endVelocity);
  }
  return data;
}

/**
 * The segment holding `time` ∈ [t₀, t_{n−1}] (n ≥ 2): the last k with t_k ≤ time, at most n − 2. The engine's hinted
 * knot search (`locateNear`) from the cursor's segment: O(1) amortized for sequential playback, O(log n) otherwise.
 * Updates the cursor (segment and local t).
 */
export function locateSegment(data: TrackData, cursor: TrackCursor, time: number): number {
  return locateNear(data.spline, time, cursor.segment, cursor).segment;
}

const buffer = new Float64Array(12);

/** Evaluates derivative `order` (0, 1, 2) at a time inside [t₀, t_{n−1}] into `out[0 … d)`. */
export function evaluateInside(data: TrackData, cursor: TrackCursor, time: number, order: number, out: Float64Array) {
  const { count: n, dimension: d, values } = data;
  if (n === 1) {
    for (let j = 0; j < d; j++) out[j] = order === 0 ? values[j]! : 0;
    if (data.kind === 'rotation' && order === 0) normalize4(out);
    return;
  }
  evaluateSegment(data, locateSegment(data, cursor, time), time, order, out);
}

/**
 * Evaluates derivative `order` of segment `s` at `time` ∈ [t_s, t_{s+1}] into `out[0 … d)`, without locating: at
 * t_{s+1} this is the end of segment s (the left limit: the next key's value and in-tangent exactly), which
 * `evaluateInside` only gives at the last key. Vector Hermite segments use τ = time − t_s; the others the local
 * t = (time − t_s)/h of the engine's knot search.
 */
export function evaluateSegment(data: TrackData, s: number, time: number, order: number, out: Float64Array) {
  const { count: n, dimension: d, times, values } = data;
  const t0 = times[s]!;
  const h = times[s + 1]! - t0;
  const t = (time - t0) / h;
  const kind = data.segmentKind[s]!;
  if (kind === WEIGHTED) {
    weightedSegmentEval(
      out,
      order,
      d,
      values,
      data.inTangents,
      data.outTangents,
      s,
      h,
      data.outWeights[s]!,
      data.inWeights[s + 1]!,
      t,
    );
    return;
  }
  const interp = data.interpolation[s]!;
  if (data.kind === 'rotation') {
    if (kind === SLERP) {
      slerpInto(buffer, values, 4 * s, 4 * s + 4, t, h);
    } else {
      if (interp === STEP) {
        straightInto(buffer, values, s, 4, time - t0, h, STEP, 0, 4);
        if (time === times[n - 1]!) buffer.set(values.subarray(4 * (n - 1), 4 * n));
      } else {
        for (let k = 0; k <= order; k++) splineSegment(data.spline, s, t, k, buffer, 4 * k);
      }
      if (!normalizeCurve(buffer, order)) {
        // |h(t)| = 0: only with tangents that drive the curve through the origin of R⁴; hold the nearer key.
        const key = time - t0 < h / 2 ? s : s + 1;
        buffer.fill(0);
        buffer.set(values.subarray(4 * key, 4 * key + 4));
        normalize4(buffer);
      }
    }
    for (let j = 0; j < 4; j++) out[j] = buffer[4 * order + j]!;
    return;
  }
  if (interp !== 0) {
    if (order === 0 && time === times[s + 1]! && (s + 1 === n - 1 || interp !== STEP)) {
      for (let j = 0; j < d; j++) out[j] = values[(s + 1) * d + j]!;
    } else straightInto(out, values, s, d, time - t0, h, interp, order, 0);
    return;
  }
  if (order < 2 && time === times[s + 1]!) {
    // The segment's end is the next key and its in-tangent (the left derivative) exactly; the power form would round.
    const ends = order === 0 ? values : data.inTangents;
    for (let j = 0; j < d; j++) out[j] = ends[(s + 1) * d + j]!;
    return;
  }
  // The engine's segment in τ = time − t_s (no division by h per call, as the 1-D playback cache evaluates it).
  evaluateSegmentAtOffset(data.spline, s, time - t0, order, out);
}

/**
 * A linear (`interpolation` 1) or step (2) segment at τ = time − t_s ≥ 0: the value x_s + τ·δ with
 * δ = (x_{s+1} − x_s)/h (step: δ = 0), the velocity δ, the acceleration 0. With `stride` 0 only derivative `order` is
 * written at out[0 … d); with stride > 0 derivatives 0 … 2 at out[o·stride + j]. A −0 slope or step value reads as 0
 * (`+ 0`), as the power form x_s + τ(δ + τ(0 + τ·0)) gives it, which the 1-D playback cache evaluates.
 */
function straightInto(
  out: Float64Array,
  values: Float64Array,
  s: number,
  d: number,
  tau: number,
  h: number,
  interp: number,
  order: number,
  stride: number,
) {
  for (let j = 0; j < d; j++) {
    const x0 = values[s * d + j]!;
    const delta = interp === LINEAR ? (values[(s + 1) * d + j]! - x0) / h + 0 : 0;
    const value = x0 + tau * delta;
    if (stride === 0) {
      out[j] = order === 0 ? value : order === 1 ? delta : 0;
      continue;
    }
    out[j] = value;
    out[stride + j] = delta;
    out[2 * stride + j] = 0;
  }
}

function normalize4(q: Float64Array): void {
  const r = Math.hypot(q[0]!, q[1]!, q[2]!, q[3]!);
  for (let k = 0; k < 4; k++) q[k]! /= r;
}

const location: WrapLocation = { how: 0, time: 0, sign: 1, cycles: 0, delta: 0 };
const rot = new Float64Array(12);

/**
 * Evaluates derivative `order` (0 value, 1 velocity, 2 acceleration) at any finite time, with the wrap modes
 * (`wrap.ts`), into `out[0 … d)`. Rotation tracks return unit quaternions and the derivatives of the normalized
 * curve; their `'cycle-offset'` multiplies by (q_{n−1}·q₀⁻¹)^k and `'linear'` continues with the end angular
 * velocity, q(t) = exp(ω·(t − end))·q_end with ω = q̇_end·q_end⁻¹.
 */
export function evaluateTrack(data: TrackData, cursor: TrackCursor, time: number, order: number, out: Float64Array) {
  const d = data.dimension;
  const times = data.times;
  const loc = wrapTime(location, times[0]!, times[data.count - 1]!, data.wrap.before, data.wrap.after, time);
  if (loc.how === 1) {
    const v = loc.time === times[0] ? data.startValue : data.endValue;
    for (let j = 0; j < d; j++) out[j] = order === 0 ? v[j]! : 0;
    return out;
  }
  if (loc.how === 2) {
    const atStart = loc.time === times[0];
    const v = atStart ? data.startValue : data.endValue;
    const w = atStart ? data.startVelocity : data.endVelocity;
    if (data.kind === 'rotation') return rotationExtrapolate(v, w, loc.delta, order, out);
    for (let j = 0; j < d; j++) out[j] = order === 0 ? v[j]! + loc.delta * w[j]! : order === 1 ? w[j]! : 0;
    return out;
  }
  evaluateInside(data, cursor, loc.time, order, out);
  if (loc.sign < 0 && order === 1) for (let j = 0; j < d; j++) out[j] = -out[j]!;
  if (loc.cycles !== 0) {
    if (data.kind === 'rotation') {
      for (let k = 0; k < 3; k++) rot[k] = loc.cycles * data.cycleOffset[k]!;
      quatExp(rot, 4, rot, 0);
      rot.set(out.subarray(0, 4), 8);
      quatMultiply(out, 0, rot, 4, rot, 8);
    } else if (order === 0) {
      for (let j = 0; j < d; j++) out[j] = out[j]! + loc.cycles * data.cycleOffset[j]!;
    }
  }
  return out;
}

function rotationExtrapolate(q: Float64Array, qdot: Float64Array, delta: number, order: number, out: Float64Array) {
  // ω = q̇·q⁻¹ (pure for a unit q and q̇ ⊥ q); q(t) = exp(ω·δ)·q; q̇ = ω·q(t); q̈ = ω²·q(t) = −|ω|²·q(t).
  rot.set([-q[0]!, -q[1]!, -q[2]!, q[3]!], 8);
  quatMultiply(rot, 0, qdot, 0, rot, 8);
  rot[3] = 0;
  const omega = rot.slice(0, 4);
  for (let k = 0; k < 3; k++) rot[4 + k] = omega[k]! * delta;
  quatExp(rot, 8, rot, 4);
  quatMultiply(rot, 4, rot, 8, q, 0);
  if (order === 0) {
    for (let k = 0; k < 4; k++) out[k] = rot[4 + k]!;
  } else if (order === 1) {
    quatMultiply(out, 0, omega, 0, rot, 4);
  } else {
    const w2 = omega[0]! ** 2 + omega[1]! ** 2 + omega[2]! ** 2;
    for (let k = 0; k < 4; k++) out[k] = -w2 * rot[4 + k]!;
  }
  return out;
}
