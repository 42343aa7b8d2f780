/**
 * The flat data behind a piecewise cubic Hermite spline, and the pure functions that evaluate it.
 * `HermiteSpline` is a thin facade over these.
 *
 * Segment i spans [u_i, u_{i+1}] with h_i = u_{i+1} − u_i and local t = (u − u_i)/h_i. In local Hermite form it has
 * P0 = p_i, P1 = p_{i+1}, R0 = h_i·out_i, R1 = h_i·in_{i+1} (TechNote eq. [4]; docs/formulas.md F1), so the curve is
 * x(t) = c0 + c1·t + c2·t² + c3·t³ with c0 = P0, c1 = R0, c2 = 3(P1 − P0) − 2R0 − R1, c3 = 2(P0 − P1) + R0 + R1
 * (the rows of the Hermite matrix, eq. [5]). Those power coefficients are computed once per spline.
 * @module
 */
import { nextIndex } from '../base/cyclic.ts';
import { locateInterval } from '../math/search.ts';

/** Flat, validated spline data. Every array is owned by the spline and never handed out. */
export interface SplineData {
  /** Coordinates per point, ≥ 1. */
  readonly dimension: number;
  /** Number of points n ≥ 2. */
  readonly count: number;
  /** Whether segment n−1 runs from point n−1 back to point 0. */
  readonly closed: boolean;
  /** Strictly increasing knots: n values (open) or n + 1 (closed). */
  readonly knots: Float64Array;
  /** `n·dimension` point coordinates. */
  readonly points: Float64Array;
  /** `n·dimension` incoming tangents dP/du. */
  readonly inTangents: Float64Array;
  /** `n·dimension` outgoing tangents dP/du. */
  readonly outTangents: Float64Array;
  /** Power coefficients: for segment s and coordinate k, `[c0, c1, c2, c3]` at `(s·dimension + k)·4`. */
  readonly coefficients: Float64Array;
}

/** Number of segments: n − 1 when open, n when closed. */
export function segmentCountOf(data: SplineData): number {
  return data.closed ? data.count : data.count - 1;
}

/** Builds the data, computing the power coefficients. Arrays are taken as they are (the caller validated them). */
export function createSplineData(
  dimension: number,
  closed: boolean,
  knots: Float64Array,
  points: Float64Array,
  inTangents: Float64Array,
  outTangents: Float64Array,
): SplineData {
  const count = points.length / dimension;
  const segments = closed ? count : count - 1;
  const coefficients = new Float64Array(segments * dimension * 4);
  for (let s = 0; s < segments; s++) {
    const next = nextIndex(s, count);
    const h = knots[s + 1]! - knots[s]!;
    for (let k = 0; k < dimension; k++) {
      const p0 = points[s * dimension + k]!;
      const p1 = points[next * dimension + k]!;
      const r0 = h * outTangents[s * dimension + k]!;
      const r1 = h * inTangents[next * dimension + k]!;
      const c = (s * dimension + k) * 4;
      coefficients[c] = p0;
      coefficients[c + 1] = r0;
      coefficients[c + 2] = 3 * (p1 - p0) - 2 * r0 - r1;
      coefficients[c + 3] = 2 * (p0 - p1) + r0 + r1;
    }
  }
  return { dimension, count, closed, knots, points, inTangents, outTangents, coefficients };
}

/** Where a spline parameter falls: the segment index and the local parameter t (outside [0, 1] when extrapolating). */
export interface Location {
  /** Segment index, 0 … segmentCount − 1. */
  segment: number;
  /** Local parameter t = (u − u_segment)/h_segment. */
  t: number;
}

/**
 * Finds the interval of `u` in strictly increasing `knots` ({@link locateInterval}): at an interior knot the interval
 * that starts there; at the last knot the end of the last interval. Open (`closed` false): outside the knots, the end
 * intervals are extrapolated (t < 0 or t > 1); closed: u is wrapped into its period [u_0, u_N) first. `hint` (the
 * previous call's segment, optional) only makes the search cheaper: O(1) when u lies in that segment or one of the
 * next few, O(log n) at worst; the result is the same with or without it.
 */
export function locateInKnots(
  knots: Float64Array,
  closed: boolean,
  u: number,
  out: Location = { segment: 0, t: 0 },
  hint = -1,
): Location {
  const last = knots.length - 1;
  const u0 = knots[0]!;
  const uN = knots[last]!;
  if (closed && (u < u0 || u > uN)) {
    const period = uN - u0;
    u = u0 + ((((u - u0) % period) + period) % period);
    if (u >= uN) u = u0;
  }
  const lo = locateInterval(knots, u, hint);
  out.segment = lo;
  out.t = (u - knots[lo]!) / (knots[lo + 1]! - knots[lo]!);
  return out;
}

/** The segment of spline parameter u and its local t: {@link locateInKnots} on the spline's knots. */
export function locate(data: SplineData, u: number, out: Location = { segment: 0, t: 0 }): Location {
  return locateInKnots(data.knots, data.closed, u, out);
}

/**
 * {@link locate} with a hint, `hint` the previous call's segment: the same segment and bit-identical t (the unique
 * interval with u_s ≤ u < u_{s+1}, the same end and wrapping conventions, the same t = (u − u_s)/h_s). The hinted
 * segment and the next few are checked first, then binary search ({@link locateInterval}), so for non-decreasing u
 * that moves by at most a few segments per call the cost is O(1) per call; never worse than O(log n) + 4 steps.
 */
export function locateNear(data: SplineData, u: number, hint: number, out: Location): Location {
  const { knots } = data;
  // Inside the domain no wrapping is needed: the search directly (one call less on the hot path of a batch).
  if (data.closed && !(u >= knots[0]! && u <= knots[knots.length - 1]!)) return locateInKnots(knots, true, u, out);
  const lo = locateInterval(knots, u, hint);
  out.segment = lo;
  out.t = (u - knots[lo]!) / (knots[lo + 1]! - knots[lo]!);
  return out;
}

/**
 * Writes the `order`-th derivative with respect to u of segment `segment` at local `t` into `out` at `offset`.
 * Order 0 is the point. d^k/du^k = h^−k·d^k/dt^k; orders above 3 are zero (cubic).
 */
export function evaluateSegment(
  data: SplineData,
  segment: number,
  t: number,
  order: number,
  out: Float64Array,
  offset = 0,
): void {
  const { dimension: d, coefficients: c } = data;
  const base = segment * d * 4;
  if (order === 0) {
    if (t === 1) {
      // The end of a segment is its end point exactly, not c0 + c1 + c2 + c3 rounded: a closed curve closes exactly.
      const next = nextIndex(segment, data.count);
      for (let k = 0; k < d; k++) out[offset + k] = data.points[next * d + k]!;
      return;
    }
    for (let k = 0, j = base; k < d; k++, j += 4) {
      out[offset + k] = c[j]! + t * (c[j + 1]! + t * (c[j + 2]! + t * c[j + 3]!));
    }
    return;
  }
  const h = data.knots[segment + 1]! - data.knots[segment]!;
  if (order === 1) {
    for (let k = 0, j = base; k < d; k++, j += 4) {
      out[offset + k] = (c[j + 1]! + t * (2 * c[j + 2]! + t * 3 * c[j + 3]!)) / h;
    }
  } else if (order === 2) {
    const h2 = h * h;
    for (let k = 0, j = base; k < d; k++, j += 4) out[offset + k] = (2 * c[j + 2]! + 6 * t * c[j + 3]!) / h2;
  } else if (order === 3) {
    const h3 = h * h * h;
    for (let k = 0, j = base; k < d; k++, j += 4) out[offset + k] = (6 * c[j + 3]!) / h3;
  } else {
    for (let k = 0; k < d; k++) out[offset + k] = 0;
  }
}

/**
 * The power coefficients of segment `segment`, coordinate `coordinate`, in the offset τ = u − u_i instead of the
 * local t = τ/h: x = b0 + τ(b1 + τ(b2 + τ·b3)) with b0 = c0, b1 = c1·g, b2 = c2·g·g, b3 = c3·g·g·g and g = 1/h
 * (the same cubic, t^k·c_k = τ^k·c_k/h^k), written to `out[offset … offset + 4)`. For evaluation without a division
 * per call, as sequential keyframe playback does; {@link evaluateSegmentAtOffset} uses exactly these expressions.
 * Accuracy: b_k is within (k + 1) roundings of c_k/h^k (relative 2^−53 each), b0 = c0 exactly; so a value at τ is
 * within about 10 ulps of Σ|c_k|·t^k of the t form's value.
 * @example
 * ```ts
 * offsetCoefficients(data, 0, 0, new Float64Array(4)); // [c0, c1/h, c2/h², c3/h³] of segment 0, coordinate 0
 * ```
 */
export function offsetCoefficients(
  data: SplineData,
  segment: number,
  coordinate: number,
  out: Float64Array,
  offset = 0,
): Float64Array {
  const c = data.coefficients;
  const j = (segment * data.dimension + coordinate) * 4;
  const g = 1 / (data.knots[segment + 1]! - data.knots[segment]!);
  out[offset] = c[j]!;
  out[offset + 1] = c[j + 1]! * g;
  out[offset + 2] = c[j + 2]! * g * g;
  out[offset + 3] = c[j + 3]! * g * g * g;
  return out;
}

/**
 * Derivative `order` (0 to 3, with respect to u) of segment `segment` at the offset τ = u − u_i ∈ [0, h], from the
 * coefficients of {@link offsetCoefficients}: b0 + τ(b1 + τ(b2 + τ·b3)), b1 + τ(2b2 + τ·3b3), 2b2 + 6τ·b3, 6b3.
 * Unlike {@link evaluateSegment} it does not return the end point itself at τ = h (callers that need exact ends test
 * for them). Accuracy as {@link offsetCoefficients}: a few ulps of the t form's Σ|c_k|·t^k/h^order.
 */
export function evaluateSegmentAtOffset(
  data: SplineData,
  segment: number,
  tau: number,
  order: number,
  out: Float64Array,
  offset = 0,
): void {
  const { dimension: d, coefficients: c } = data;
  const g = 1 / (data.knots[segment + 1]! - data.knots[segment]!);
  for (let k = 0, j = segment * d * 4; k < d; k++, j += 4) {
    const b1 = c[j + 1]! * g;
    const b2 = c[j + 2]! * g * g;
    const b3 = c[j + 3]! * g * g * g;
    out[offset + k] =
      order === 0
        ? c[j]! + tau * (b1 + tau * (b2 + tau * b3))
        : order === 1
          ? b1 + tau * (2 * b2 + tau * 3 * b3)
          : order === 2
            ? 2 * b2 + 6 * tau * b3
            : order === 3
              ? 6 * b3
              : 0;
  }
}

/**
 * The jet of segment `segment` at local t: its first, second and third derivatives with respect to t (not u; divide
 * by h, h², h³ for d/du), written to `jet` at `offset`, `offset + d` and `offset + 2d`. From the power coefficients by
 * Horner: P′ = c1 + t·(2c2 + t·3c3), P″ = 2c2 + 6c3·t, P‴ = 6c3. For curvature, frames and directions, which need
 * all three at once.
 * @example
 * ```ts
 * const jet = new Float64Array(3 * data.dimension);
 * segmentJet(data, 0, 0.5, jet); // [P′(½), P″(½), P‴] of segment 0
 * ```
 */
export function segmentJet(data: SplineData, segment: number, t: number, jet: Float64Array, offset = 0): void {
  const { dimension: d, coefficients: c } = data;
  for (let k = 0, j = segment * d * 4; k < d; k++, j += 4) {
    const c1 = c[j + 1]!;
    const c2 = c[j + 2]!;
    const c3 = c[j + 3]!;
    jet[offset + k] = c1 + t * (2 * c2 + t * 3 * c3);
    jet[offset + d + k] = 2 * c2 + 6 * c3 * t;
    jet[offset + 2 * d + k] = 6 * c3;
  }
}

/**
 * Segment `segment` as its exact cubic Bézier control points [B0, B1, B2, B3], each `dimension` coordinates, written
 * flat to `out` at `offset` (4·dimension numbers): B0 = p_i, B1 = p_i + h·out_i/3, B2 = p_{i+1} − h·in_{i+1}/3,
 * B3 = p_{i+1}, with h = u_{i+1} − u_i (docs/formulas.md F2; R0 = h·out_i, R1 = h·in_{i+1} as in TechNote eq. [4]), so
 * B1 = P0 + R0/3 and B2 = P1 − R1/3. The closing segment of a closed spline ends at p_0.
 * Exact up to two roundings per control coordinate (the product and the quotient); the ends are the points
 * themselves. This is the one Hermite → Bézier conversion of spline data: `HermiteSpline.segmentBezier`, `drawTo`
 * and through it `toSVGPath` all give these doubles.
 * @example
 * ```ts
 * segmentBezier(dataOf(new HermiteSpline({ points: [[0, 0], [3, 0]], tangents: [[3, 3], [3, -3]] })), 0,
 *   new Float64Array(8)); // [0, 0, 1, 1, 2, 1, 3, 0]
 * ```
 */
export function segmentBezier(data: SplineData, segment: number, out: Float64Array, offset = 0): Float64Array {
  const { dimension: d, points, inTangents, outTangents, knots } = data;
  const next = nextIndex(segment, data.count);
  const h = knots[segment + 1]! - knots[segment]!;
  for (let k = 0; k < d; k++) {
    const p0 = points[segment * d + k]!;
    const p1 = points[next * d + k]!;
    out[offset + k] = p0;
    out[offset + d + k] = p0 + (h * outTangents[segment * d + k]!) / 3;
    out[offset + 2 * d + k] = p1 - (h * inTangents[next * d + k]!) / 3;
    out[offset + 3 * d + k] = p1;
  }
  return out;
}

const scratch: Location = { segment: 0, t: 0 };

/** The `order`-th derivative at spline parameter u into `out` (order 0 is the point). */
export function evaluate(data: SplineData, u: number, order: number, out: Float64Array): Float64Array {
  const where = locate(data, u, scratch);
  evaluateSegment(data, where.segment, where.t, order, out);
  return out;
}

/**
 * Writes `count` points evenly spaced in u over [u_0, u_N], both ends included, into the flat `out`
 * (`count·dimension`). The segment is tracked incrementally, so the cost is O(count + segments), with no allocation.
 */
export function sampleUniform(data: SplineData, count: number, out: Float64Array): Float64Array {
  const { knots, coefficients: c, dimension: d } = data;
  const last = knots.length - 1;
  const u0 = knots[0]!;
  const step = (knots[last]! - u0) / (count - 1);
  let j = 0;
  // One pass per segment with its coefficients in locals; 2D (the common case) is unrolled. Same arithmetic as
  // evaluateSegment, so every sample is bit-identical to point(u_j).
  for (let s = 0; s < last && j < count - 1; s++) {
    const start = knots[s]!;
    const end = s === last - 1 ? Number.POSITIVE_INFINITY : knots[s + 1]!;
    const h = knots[s + 1]! - start;
    const base = s * d * 4;
    if (d === 2) {
      const a0 = c[base]!;
      const a1 = c[base + 1]!;
      const a2 = c[base + 2]!;
      const a3 = c[base + 3]!;
      const b0 = c[base + 4]!;
      const b1 = c[base + 5]!;
      const b2 = c[base + 6]!;
      const b3 = c[base + 7]!;
      for (; j < count - 1; j++) {
        const u = u0 + j * step;
        if (u >= end) break;
        // Divide rather than multiply by 1/h, so that sample() agrees with point() to the last bit.
        const t = (u - start) / h;
        out[2 * j] = a0 + t * (a1 + t * (a2 + t * a3));
        out[2 * j + 1] = b0 + t * (b1 + t * (b2 + t * b3));
      }
    } else {
      for (; j < count - 1; j++) {
        const u = u0 + j * step;
        if (u >= end) break;
        const t = (u - start) / h;
        for (let k = 0, i = base, o = j * d; k < d; k++, i += 4) {
          out[o + k] = c[i]! + t * (c[i + 1]! + t * (c[i + 2]! + t * c[i + 3]!));
        }
      }
    }
  }
  // The last sample is u_N: the end point itself, exactly as point(u_N) gives it.
  evaluateSegment(data, last - 1, 1, 0, out, (count - 1) * d);
  return out;
}

/**
 * Writes the points at each parameter of `us` into the flat `out` (`us.length·dimension`), each as `evaluate` gives
 * it. The search is hinted by the previous point's segment ({@link locateNear}): O(1) amortized per point for
 * sorted `us`, O(log n) otherwise.
 */
export function sampleAt(data: SplineData, us: ArrayLike<number>, order: number, out: Float64Array): Float64Array {
  const where: Location = { segment: 0, t: 0 };
  const { dimension: d, coefficients: c, knots, points } = data;
  const n = us.length;
  if (order === 0 || order === 1) {
    // `evaluateSegment`'s expressions for orders 0 and 1, inlined (the same doubles).
    for (let j = 0, o = 0; j < n; j++, o += d) {
      locateNear(data, us[j]!, where.segment, where);
      const segment = where.segment;
      const t = where.t;
      const base = segment * d * 4;
      if (order === 1) {
        const h = knots[segment + 1]! - knots[segment]!;
        for (let k = 0, i = base; k < d; k++, i += 4)
          out[o + k] = (c[i + 1]! + t * (2 * c[i + 2]! + t * 3 * c[i + 3]!)) / h;
      } else if (t === 1) {
        const next = nextIndex(segment, data.count);
        for (let k = 0; k < d; k++) out[o + k] = points[next * d + k]!;
      } else {
        for (let k = 0, i = base; k < d; k++, i += 4)
          out[o + k] = c[i]! + t * (c[i + 1]! + t * (c[i + 2]! + t * c[i + 3]!));
      }
    }
    return out;
  }
  for (let j = 0; j < n; j++) {
    locateNear(data, us[j]!, where.segment, where);
    evaluateSegment(data, where.segment, where.t, order, out, j * d);
  }
  return out;
}
