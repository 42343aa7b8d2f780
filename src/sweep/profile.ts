/**
 * Sampling of a 2-D profile for sweeps, extrusions and lathes: stations along the curve with their one-sided unit
 * tangents (so corners keep both sides) and arc-length texture coordinates; and the profile's orientation.
 * @module
 */

import { evaluateSegment, type SplineData, segmentCountOf } from '../core/spline-data.ts';
import { reverseData } from '../core/spline-edit.ts';
import { lengthAt, parameterAtLength, splineLength } from '../measure/arc-length.ts';
import { segmentDirection } from './vector.ts';

/** Default number of pieces per profile segment when neither a count nor a tolerance is given. */
export const DEFAULT_PROFILE_PIECES = 16;

/** The most stations a profile (or rings a path) may be sampled into; a finer request throws a RangeError. */
export const MAX_SWEEP_SAMPLES = 1_000_000;

/**
 * Tangent directions at a join that differ by more than this (the sine of their angle, or any reversal) make a
 * corner: a separate vertex for each side, so the normals stay sharp there. Equal to `continuityAt`'s default G1
 * tolerance.
 */
export const CORNER_SINE = 1e-9;

/** Sampled stations of a profile. */
export interface ProfileStations {
  /** Number of distinct stations (a closed profile's seam counted once). */
  readonly count: number;
  /** Whether the last station joins back to the first. */
  readonly closed: boolean;
  /** 2 coordinates per station. */
  readonly points: Float64Array;
  /** The unit tangent arriving at each station (2 per station). */
  readonly tangentsIn: Float64Array;
  /** The unit tangent leaving each station (2 per station). */
  readonly tangentsOut: Float64Array;
  /** 1 where the two tangents differ (a corner or a cusp). */
  readonly corners: Uint8Array;
  /** Arc-length fraction of each station in [0, 1]; a closed profile has one more, 1, for its seam. */
  readonly lengths: Float64Array;
  /** The largest distance of a station from the profile's origin. */
  readonly radius: number;
}

/** How finely to sample: a number of stations, or a tolerance, or neither (the default pieces per segment). */
export interface ProfileSampling {
  /** Stations: closed, the distinct ones; open, both ends included. */
  readonly count?: number;
  /** Maximum distance between the curve and its polygon, length units. */
  readonly tolerance?: number;
}

/** Twice the exact signed area enclosed by a closed 2-D spline: ∮ (x dy − y dx), by Green's theorem. */
export function signedArea2(data: SplineData): number {
  const c = data.coefficients;
  let sum = 0;
  for (let s = 0; s < segmentCountOf(data); s++) {
    const x = c.subarray(8 * s, 8 * s + 4);
    const y = c.subarray(8 * s + 4, 8 * s + 8);
    // ∫₀¹ (x y′ − y x′) dt for x = Σ x_j t^j, y = Σ y_k t^k: Σ_{j,k} (k − j)·x_j·y_k/(j + k), exact.
    for (let j = 0; j < 4; j++) for (let k = 0; k < 4; k++) if (j + k > 0) sum += ((k - j) * x[j]! * y[k]!) / (j + k);
  }
  return sum;
}

/**
 * The profile in the orientation the meshes assume: a closed profile counter-clockwise (positive signed area, so
 * its right-hand side, where normals point, is the outside); a clockwise one is reversed. Open and zero-area
 * profiles are kept.
 */
export function orientProfile(data: SplineData): SplineData {
  return data.closed && signedArea2(data) < 0 ? reverseData(data) : data;
}

const secondScratch = new Float64Array(3);

/**
 * How many pieces of equal t segment `s` of a 2-D profile or a 3-D path is cut into so that every chord stays within
 * `tolerance` of the curve: the least m ≥ 1 with (1/m)²/8·max|P″| ≤ tolerance, P″ = h²·d²P/du² taken with respect to
 * t. |P″| is the norm of an affine function of t, so its maximum over the segment is at an end.
 */
export function tolerancePieces(data: SplineData, s: number, tolerance: number): number {
  const second = secondScratch;
  const h = data.knots[s + 1]! - data.knots[s]!;
  let peak = 0;
  for (const t of [0, 1]) {
    evaluateSegment(data, s, t, 2, second);
    const size =
      data.dimension === 2 ? Math.hypot(second[0]!, second[1]!) : Math.hypot(second[0]!, second[1]!, second[2]!);
    peak = Math.max(peak, h * h * size);
  }
  return Math.max(1, Math.ceil(Math.sqrt(peak / (8 * tolerance))));
}

function pieceCounts(data: SplineData, sampling: ProfileSampling, cumulative: Float64Array): Int32Array {
  const segments = segmentCountOf(data);
  const counts = new Int32Array(segments);
  if (sampling.tolerance !== undefined) {
    let total = 0;
    for (let s = 0; s < segments; s++) {
      counts[s] = tolerancePieces(data, s, sampling.tolerance);
      total += counts[s]!;
      if (!(total <= MAX_SWEEP_SAMPLES)) {
        throw new RangeError(`tolerance ${sampling.tolerance} needs more than ${MAX_SWEEP_SAMPLES} profile samples`);
      }
    }
    return counts;
  }
  const pieces =
    sampling.count === undefined
      ? DEFAULT_PROFILE_PIECES * segments
      : data.closed
        ? sampling.count
        : sampling.count - 1;
  if (pieces < segments) {
    const least = data.closed ? segments : segments + 1;
    throw new RangeError(
      `options.profileSamples must be ≥ ${least} (every knot of the profile is a station), got ${sampling.count}`,
    );
  }
  // One piece per segment, the rest apportioned by arc length (largest remainders).
  const total = cumulative[segments]!;
  const extra = pieces - segments;
  const shares = Array.from({ length: segments }, (_, s) =>
    total > 0 ? (extra * (cumulative[s + 1]! - cumulative[s]!)) / total : extra / segments,
  );
  let given = 0;
  for (let s = 0; s < segments; s++) {
    counts[s] = 1 + Math.floor(shares[s]!);
    given += Math.floor(shares[s]!);
  }
  const order = shares.map((x, s) => [x - Math.floor(x), s] as const).sort((a, b) => b[0] - a[0] || a[1] - b[1]);
  for (let k = 0; given < extra; k++, given++) counts[order[k]![1]]!++;
  return counts;
}

/**
 * Samples the profile into stations: every knot, and between knots equal pieces of arc length (a count: one piece
 * per segment at least, the rest shared in proportion to the segments' lengths) or of t (a tolerance: the parametric
 * bound Δt²/8·max|P″| ≤ tolerance per piece). Each station has its incoming and outgoing unit tangents, from
 * `segmentDirection` (zero-speed points use the next derivative); a station on a constant stretch takes its
 * neighbour's, and a profile that is a single point uses (1, 0).
 */
export function sampleProfile(data: SplineData, sampling: ProfileSampling): ProfileStations {
  const segments = segmentCountOf(data);
  const coarse = splineLength(data);
  const accuracy = coarse > 0 ? 1e-9 * coarse : 1e-300;
  const cumulative = new Float64Array(segments + 1);
  for (let s = 1; s <= segments; s++) cumulative[s] = lengthAt(data, data.knots[s]!, accuracy);
  const counts = pieceCounts(data, sampling, cumulative);
  let count = data.closed ? 0 : 1;
  for (let s = 0; s < segments; s++) count += counts[s]!;
  if (count > MAX_SWEEP_SAMPLES)
    throw new RangeError(`options.profileSamples must be ≤ ${MAX_SWEEP_SAMPLES}, got ${count}`);
  const points = new Float64Array(2 * count);
  const tangentsIn = new Float64Array(2 * count);
  const tangentsOut = new Float64Array(2 * count);
  const defined = new Uint8Array(count);
  const parameters = new Float64Array(count);
  let j = 0;
  const station = (s: number, t: number, u: number, knot: boolean) => {
    const o = 2 * j;
    parameters[j] = u;
    evaluateSegment(data, s, t, 0, points, o);
    // Out side: the segment leaving the station (at the open end, the arrival direction of the last segment).
    const okOut = segmentDirection(data, s, Math.min(t, 1), t >= 1, tangentsOut, o) !== 0;
    let okIn: boolean;
    if (knot && (s > 0 || data.closed)) {
      okIn = segmentDirection(data, (s + segments - 1) % segments, 1, true, tangentsIn, o) !== 0;
    } else if (t > 0 && t < 1) okIn = segmentDirection(data, s, t, true, tangentsIn, o) !== 0;
    else {
      tangentsIn.set(tangentsOut.subarray(o, o + 2), o);
      okIn = okOut;
    }
    if (!okOut && okIn) tangentsOut.set(tangentsIn.subarray(o, o + 2), o);
    if (okOut && !okIn) tangentsIn.set(tangentsOut.subarray(o, o + 2), o);
    defined[j] = okOut || okIn ? 1 : 0;
    j++;
  };
  for (let s = 0; s < segments; s++) {
    const a = data.knots[s]!;
    const h = data.knots[s + 1]! - a;
    const length = cumulative[s + 1]! - cumulative[s]!;
    for (let k = 0; k < counts[s]!; k++) {
      let t = k / counts[s]!;
      if (k > 0 && sampling.tolerance === undefined && length > 0) {
        const u = parameterAtLength(data, cumulative[s]! + (k * length) / counts[s]!, accuracy);
        t = Math.min(1, Math.max(0, (u - a) / h));
      }
      station(s, t, a + t * h, k === 0);
    }
  }
  if (!data.closed) station(segments - 1, 1, data.knots[segments]!, false);
  fillUndefined(defined, tangentsIn, tangentsOut);
  const corners = new Uint8Array(count);
  let radius = 0;
  for (let i = 0; i < count; i++) {
    const ix = tangentsIn[2 * i]!;
    const iy = tangentsIn[2 * i + 1]!;
    const ox = tangentsOut[2 * i]!;
    const oy = tangentsOut[2 * i + 1]!;
    corners[i] = Math.abs(ix * oy - iy * ox) > CORNER_SINE || ix * ox + iy * oy < 0 ? 1 : 0;
    radius = Math.max(radius, Math.hypot(points[2 * i]!, points[2 * i + 1]!));
  }
  const total = cumulative[segments]!;
  const lengths = new Float64Array(data.closed ? count + 1 : count);
  for (let i = 0; i < count; i++) {
    const fallback = i / (data.closed ? count : Math.max(1, count - 1));
    lengths[i] = total > 0 ? Math.min(1, lengthAt(data, parameters[i]!, accuracy) / total) : fallback;
  }
  lengths[lengths.length - 1] = data.closed || count > 1 ? 1 : 0;
  return { count, closed: data.closed, points, tangentsIn, tangentsOut, corners, lengths, radius };
}

/** Stations without a direction (a constant stretch) take the nearest defined one before, else after; else (1, 0). */
function fillUndefined(defined: Uint8Array, tangentsIn: Float64Array, tangentsOut: Float64Array): void {
  const count = defined.length;
  const source = defined.indexOf(1);
  for (let i = 0; i < count; i++) {
    if (defined[i]) continue;
    let from = -1;
    for (let k = i - 1; k >= 0 && from < 0; k--) if (defined[k]) from = k;
    if (from < 0) from = source;
    const x = from < 0 ? 1 : tangentsOut[2 * from]!;
    const y = from < 0 ? 0 : tangentsOut[2 * from + 1]!;
    tangentsIn[2 * i] = tangentsOut[2 * i] = x;
    tangentsIn[2 * i + 1] = tangentsOut[2 * i + 1] = y;
  }
}
