/**
 * The flat data of a keyframe track and the pure functions that evaluate it. `KeyframeTrack` is a facade over these.
 *
 * Segment k spans [t_k, t_{k+1}], h = t_{k+1} − t_k, τ = t − t_k. Cubic Hermite segments (docs/formulas.md F1, F4) are
 * stored as power coefficients in τ, per coordinate: c0 = x_k, c1 = m⁺_k, c2 = (3δ − 2m⁺_k − m⁻_{k+1})/h,
 * c3 = (m⁺_k + m⁻_{k+1} − 2δ)/h², δ = (x_{k+1} − x_k)/h; linear segments have c1 = δ, step segments c0 only. Weighted
 * segments (either key `'weighted'`) are evaluated by `weighted.ts`; `'linear'` rotation segments by slerp.
 * At an interior key t_k a segment starts (segment k is used); at the last key the last segment ends, and every key
 * reads back its own value exactly (step segments included, as in glTF).
 * @module
 */
import { normalizeCurve, quatExp, quatLog, quatMultiply, slerpInto } from './quaternion.ts';
import type { ParsedTrack, TrackKind, TrackWrap } from './track-options.ts';
import { weightedSegmentEval } from './weighted.ts';
import { type WrapLocation, wrapTime } from './wrap.ts';

/** Segment kinds (0 is a polynomial in τ). */
const WEIGHTED = 1;
const SLERP = 2;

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
  /** Per segment: 0 polynomial, 1 weighted Bézier, 2 slerp. */
  readonly segmentKind: Uint8Array;
  /** `[c0, c1, c2, c3]` in τ for segment s, coordinate j at `(s·d + j)·4`. */
  readonly coefficients: Float64Array;
  /** Vector: x_{n−1} − x₀ (the cycle offset). Rotation: log(q_{n−1}·q₀⁻¹), pure. */
  readonly cycleOffset: Float64Array;
  /** Value, one-sided velocity at t₀ (from the right) and at t₁ (from the left). */
  readonly startValue: Float64Array;
  readonly startVelocity: Float64Array;
  readonly endValue: Float64Array;
  readonly endVelocity: Float64Array;
}

/** The cursor of sequential playback: the last segment found. Any value is safe; it is only a hint. */
export interface TrackCursor {
  segment: number;
}

const WEIGHTED_MODE = 7;

/** Builds the track data from validated input and resolved tangents. */
export function createTrackData(p: ParsedTrack, inT: Float64Array, outT: Float64Array): TrackData {
  const { count: n, dimension: d, times, values, interpolation, modes } = p;
  const segments = Math.max(n - 1, 0);
  const segmentKind = new Uint8Array(segments);
  const coefficients = new Float64Array(segments * d * 4);
  for (let s = 0; s < segments; s++) {
    const h = times[s + 1]! - times[s]!;
    const interp = interpolation[s]!;
    if (interp === 0 && (modes[s] === WEIGHTED_MODE || modes[s + 1] === WEIGHTED_MODE)) segmentKind[s] = WEIGHTED;
    if (interp === 1 && p.kind === 'rotation') segmentKind[s] = SLERP;
    for (let j = 0; j < d; j++) {
      const x0 = values[s * d + j]!;
      const delta = (values[(s + 1) * d + j]! - x0) / h;
      const c = (s * d + j) * 4;
      coefficients[c] = x0;
      if (interp === 1) coefficients[c + 1] = delta;
      if (interp !== 0) continue;
      const m0 = outT[s * d + j]!;
      const m1 = inT[(s + 1) * d + j]!;
      coefficients[c + 1] = m0;
      coefficients[c + 2] = (3 * delta - 2 * m0 - m1) / h;
      coefficients[c + 3] = (m0 + m1 - 2 * delta) / (h * h);
    }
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
    coefficients,
    cycleOffset,
    startValue: new Float64Array(d),
    startVelocity: new Float64Array(d),
    endValue: new Float64Array(d),
    endVelocity: new Float64Array(d),
  };
  const cursor = { segment: 0 };
  evaluateInside(data, cursor, times[0]!, 0, data.startValue);
  evaluateInside(data, cursor, times[n - 1]!, 0, data.endValue);
  if (n > 1) {
    evaluateInside(data, cursor, times[0]!, 1, data.startVelocity);
    evaluateInside(data, cursor, times[n - 1]!, 1, data.endVelocity);
  }
  return data;
}

/**
 * The segment holding `time` ∈ [t₀, t_{n−1}]: the last k with t_k ≤ time, at most n − 2. Checks the cursor's segment
 * and the next one first (O(1) for sequential playback), then binary search (O(log n)); updates the cursor.
 */
export function locateSegment(data: TrackData, cursor: TrackCursor, time: number): number {
  const times = data.times;
  const last = data.count - 2;
  let i = cursor.segment;
  if (!(i >= 0 && i <= last)) i = 0;
  if (time >= times[i]!) {
    if (i === last || time < times[i + 1]!) return i;
    const j = i + 1;
    if (j === last || time < times[j + 1]!) {
      cursor.segment = j;
      return j;
    }
  }
  let lo = 0;
  let hi = last;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (times[mid]! <= time) lo = mid;
    else hi = mid - 1;
  }
  cursor.segment = lo;
  return lo;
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
 * t_{s+1} this is the end of segment s (the left limit), which `evaluateInside` only gives at the last key.
 */
export function evaluateSegment(data: TrackData, s: number, time: number, order: number, out: Float64Array) {
  const { count: n, dimension: d, times, values } = data;
  const t0 = times[s]!;
  const h = times[s + 1]! - t0;
  const kind = data.segmentKind[s]!;
  if (kind === WEIGHTED) {
    const x = time === times[s + 1]! ? 1 : (time - t0) / h;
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
      x,
    );
    return;
  }
  if (data.kind === 'rotation') {
    if (kind === SLERP) {
      slerpInto(buffer, values, 4 * s, 4 * s + 4, time === times[s + 1]! ? 1 : (time - t0) / h, h);
    } else {
      polynomialInto(buffer, data.coefficients, s, 4, time - t0, Math.max(order, 1), 4);
      if (time === times[n - 1]!) buffer.set(values.subarray(4 * (n - 1), 4 * n));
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
  if (order === 0 && time === times[s + 1]! && (s + 1 === n - 1 || data.interpolation[s] !== 2)) {
    for (let j = 0; j < d; j++) out[j] = values[(s + 1) * d + j]!;
    return;
  }
  if (order === 1 && time === times[s + 1]! && data.interpolation[s] === 0) {
    // The left derivative at the segment's end is the in-tangent; the power form would round it.
    for (let j = 0; j < d; j++) out[j] = data.inTangents[(s + 1) * d + j]!;
    return;
  }
  polynomialInto(out, data.coefficients, s, d, time - t0, order, 0);
}

/**
 * Writes derivatives of segment `s`'s polynomials at τ. With `stride` 0 only derivative `order` is written at
 * out[0 … d); with stride > 0 derivatives 0 … order are written at out[o·stride + j].
 */
function polynomialInto(
  out: Float64Array,
  coef: Float64Array,
  s: number,
  d: number,
  tau: number,
  order: number,
  stride: number,
) {
  for (let j = 0; j < d; j++) {
    const c = (s * d + j) * 4;
    const c0 = coef[c]!;
    const c1 = coef[c + 1]!;
    const c2 = coef[c + 2]!;
    const c3 = coef[c + 3]!;
    if (stride === 0) {
      out[j] =
        order === 0
          ? c0 + tau * (c1 + tau * (c2 + tau * c3))
          : order === 1
            ? c1 + tau * (2 * c2 + 3 * c3 * tau)
            : 2 * c2 + 6 * c3 * tau;
      continue;
    }
    out[j] = c0 + tau * (c1 + tau * (c2 + tau * c3));
    out[stride + j] = c1 + tau * (2 * c2 + 3 * c3 * tau);
    out[2 * stride + j] = 2 * c2 + 6 * c3 * tau;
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
