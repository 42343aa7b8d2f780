/**
 * The speed of a spline segment, |dP/dt|, and where it has sharp minima; used by the arc-length quadrature and its
 * inverse. On segment s with local t ∈ [0, 1], dP/dt = c1 + 2c2·t + 3c3·t² per coordinate (the power coefficients
 * of {@link SplineData}), and the squared speed Q(t) = |dP/dt|² is a quartic in t for every dimension.
 * @module
 */
import { type SplineData, segmentCountOf } from '../core/spline-data.ts';

/**
 * A speed minimum inside a segment is split at when Q(t_min) ≤ SHARP_MINIMUM·max Q over the segment, i.e. the speed
 * drops below 10 % of its maximum. At a cusp (Q(t_min) = 0) √Q has a kink |t − t_min|, which no Gauss rule integrates
 * well and no analyticity bound covers; with the cusp at an interval end the quadrature bounds the factored integrand
 * instead. Near a near-cusp the zeros of Q lie close to t_min, and the grading towards them becomes one-sided.
 * Splitting at a mild minimum would only cost time.
 */
export const SHARP_MINIMUM = 0.01;

/** Steps for a root of Q′ on [0, 1]: Newton converges in a handful; bisection alone reaches 2⁻⁶⁰ < ulp in 60. */
const ROOT_STEPS = 60;

/**
 * Newton on Q′ stops when its step is below this (in t); converging quadratically, the minimum is then located to
 * rounding. (A cusp left at distance δ from a split point would cost the quadrature only a few subdivisions.)
 */
const ROOT_TOLERANCE = 1e-10;

const cache = new WeakMap<SplineData, Float64Array>();

/**
 * The sharp speed minima of every segment, memoized per spline: `splits[2s]`, `splits[2s + 1]` in (0, 1), increasing,
 * NaN where absent. Built once in O(segments·dimension).
 */
export function speedSplits(data: SplineData): Float64Array {
  let splits = cache.get(data);
  if (splits === undefined) {
    const segments = segmentCountOf(data);
    splits = new Float64Array(2 * segments).fill(Number.NaN);
    for (let s = 0; s < segments; s++) sharpMinima(data, s, splits);
    cache.set(data, splits);
  }
  return splits;
}

/** |dP/dt|² at t, per coordinate (no cancellation beyond that of P′ itself). */
function squaredSpeed(c: Float64Array, base: number, d: number, t: number): number {
  let sum = 0;
  for (let k = 0, j = base; k < d; k++, j += 4) {
    const v = c[j + 1]! + t * (2 * c[j + 2]! + 3 * t * c[j + 3]!);
    sum += v * v;
  }
  return sum;
}

/** Q′(t) = 2·P′(t)·P″(t). */
function slope(c: Float64Array, base: number, d: number, t: number): number {
  let sum = 0;
  for (let k = 0, j = base; k < d; k++, j += 4) {
    const v = c[j + 1]! + t * (2 * c[j + 2]! + 3 * t * c[j + 3]!);
    sum += v * (2 * c[j + 2]! + 6 * t * c[j + 3]!);
  }
  return 2 * sum;
}

/** Q″(t) = 2·(|P″(t)|² + P′(t)·P‴). */
function curvature(c: Float64Array, base: number, d: number, t: number): number {
  let sum = 0;
  for (let k = 0, j = base; k < d; k++, j += 4) {
    const v = c[j + 1]! + t * (2 * c[j + 2]! + 3 * t * c[j + 3]!);
    const w = 2 * c[j + 2]! + 6 * t * c[j + 3]!;
    sum += w * w + v * 6 * c[j + 3]!;
  }
  return 2 * sum;
}

/**
 * The speed v = |dP/dt| of `segment` at local t and its first two t-derivatives, written to `out[0..2]`:
 * v = √Q, v′ = Q′/(2v), v″ = (Q″/2 − v′²)/v with Q = |P′|², Q′ = 2P′·P″, Q″ = 2(|P″|² + P′·P‴). Where v = 0 (a cusp)
 * the derivatives are reported as 0. One pass over the coordinates; never NaN.
 */
export function speedJet(data: SplineData, segment: number, t: number, out: Float64Array): void {
  const { coefficients: c, dimension: d } = data;
  let q = 0;
  let q1 = 0;
  let q2 = 0;
  for (let k = 0, j = 4 * segment * d; k < d; k++, j += 4) {
    const c2 = c[j + 2]!;
    const c3 = c[j + 3]!;
    const p1 = c[j + 1]! + t * (2 * c2 + 3 * t * c3);
    const p2 = 2 * c2 + 6 * t * c3;
    q += p1 * p1;
    q1 += p1 * p2;
    q2 += p2 * p2 + 6 * p1 * c3;
  }
  const v = Math.sqrt(q);
  out[0] = v;
  if (v > 0) {
    const dv = q1 / v;
    out[1] = dv;
    out[2] = (q2 - dv * dv) / v;
  } else {
    out[1] = 0;
    out[2] = 0;
  }
}

/** Pieces of [0, 1] for the Bernstein test of {@link noSharpMinimum}. */
const BERNSTEIN_PIECES = 4;

/**
 * True when Q(t) = q0 + q1·t + … + q4·t⁴ provably has no sharp minimum on [0, 1], so {@link sharpMinima} can skip its
 * root search (about 60 % of the segments of a Catmull–Rom spline through random points). On each quarter of [0, 1]
 * the Bernstein coefficients of Q bound it from below and above (convex hull property), so min Q ≥ lo and
 * max Q ≤ hi over [0, 1]; if lo > SHARP_MINIMUM·hi, every minimum value exceeds SHARP_MINIMUM·max Q and none is
 * sharp. The comparison keeps a margin of 64ε·Σ|q_i| on each side for the rounding of the Taylor shifts and the
 * coefficients; when the test fails the search runs as before, so the splits, and every result, are unchanged.
 */
function noSharpMinimum(q0: number, q1: number, q2: number, q3: number, q4: number): boolean {
  const w = 1 / BERNSTEIN_PIECES;
  let lo = Number.POSITIVE_INFINITY;
  let hi = Number.NEGATIVE_INFINITY;
  for (let i = 0; i < BERNSTEIN_PIECES; i++) {
    const t = i * w;
    // Q about t, in x = (t' − t)/w ∈ [0, 1]: a0 + a1·x + … + a4·x⁴.
    const a0 = q0 + t * (q1 + t * (q2 + t * (q3 + t * q4)));
    const a1 = w * (q1 + t * (2 * q2 + t * (3 * q3 + t * 4 * q4)));
    const a2 = w * w * (q2 + t * (3 * q3 + 6 * t * q4));
    const a3 = w * w * w * (q3 + 4 * t * q4);
    const a4 = w * w * w * w * q4;
    const b1 = a0 + 0.25 * a1;
    const b2 = a0 + 0.5 * a1 + a2 / 6;
    const b3 = a0 + 0.75 * a1 + 0.5 * a2 + 0.25 * a3;
    const b4 = a0 + a1 + a2 + a3 + a4;
    lo = Math.min(lo, a0, b1, b2, b3, b4);
    hi = Math.max(hi, a0, b1, b2, b3, b4);
  }
  const slack = 64 * Number.EPSILON * (Math.abs(q0) + Math.abs(q1) + Math.abs(q2) + Math.abs(q3) + Math.abs(q4));
  return lo - slack > SHARP_MINIMUM * (hi + slack);
}

/**
 * Finds the interior local minima of Q = |dP/dt|² on (0, 1) that are sharp (see {@link SHARP_MINIMUM}) and writes
 * them, increasing, to `out[2s]`, `out[2s + 1]`. Q′ is a cubic; the real roots of Q″ = 2q2 + 6q3·t + 12q4·t² cut
 * [0, 1] into pieces on which Q′ is monotone, and each piece where Q′ goes from − to + holds one minimum, found by
 * Newton's method on Q′ (evaluated per coordinate) safeguarded by bisection. Rounding can only make it miss a
 * minimum, which costs subdivisions (down to the depth limit around a missed cusp), never accuracy.
 */
function sharpMinima(data: SplineData, s: number, out: Float64Array): void {
  const { coefficients: c, dimension: d } = data;
  const base = 4 * s * d;
  let q0 = 0;
  let q1 = 0;
  let q2 = 0;
  let q3 = 0;
  let q4 = 0;
  for (let k = 0, j = base; k < d; k++, j += 4) {
    const a = c[j + 1]!;
    const b = 2 * c[j + 2]!;
    const cc = 3 * c[j + 3]!;
    q0 += a * a;
    q1 += 2 * a * b;
    q2 += b * b + 2 * a * cc;
    q3 += 2 * b * cc;
    q4 += cc * cc;
  }
  const p = 2 * s;
  if (noSharpMinimum(q0, q1, q2, q3, q4)) {
    out[p] = Number.NaN;
    out[p + 1] = Number.NaN;
    return;
  }
  const A = 12 * q4;
  const B = 6 * q3;
  const C = 2 * q2;
  let r1 = Number.NaN;
  let r2 = Number.NaN;
  if (A !== 0) {
    const disc = B * B - 4 * A * C;
    if (disc >= 0) {
      const h = -0.5 * (B + (B >= 0 ? Math.sqrt(disc) : -Math.sqrt(disc)));
      r1 = h / A;
      r2 = h === 0 ? 0 : C / h;
    }
  } else if (B !== 0) r1 = -C / B;
  if (r1 > r2) {
    const swap = r1;
    r1 = r2;
    r2 = swap;
  }
  let qmax = Math.max(squaredSpeed(c, base, d, 0), squaredSpeed(c, base, d, 1));
  let found = 0;
  let lo = 0;
  for (let piece = 0; piece < 3; piece++) {
    const r = piece === 0 ? r1 : piece === 1 ? r2 : 1;
    if (!(r > lo && r <= 1)) continue;
    let a = lo;
    let b = r;
    lo = r;
    const sa = slope(c, base, d, a);
    const sb = slope(c, base, d, b);
    if (!((sa < 0 && sb > 0) || (sa > 0 && sb < 0))) continue;
    const rising = sa < 0;
    // Newton on Q′ (monotone on the piece), bisection whenever a step leaves the bracket.
    let t = 0.5 * (a + b);
    for (let i = 0; i < ROOT_STEPS; i++) {
      const g = slope(c, base, d, t);
      if (g === 0) break;
      if (g < 0 === rising) a = t;
      else b = t;
      let next = t - g / curvature(c, base, d, t);
      if (!(next > a && next < b)) next = 0.5 * (a + b);
      if (Math.abs(next - t) <= ROOT_TOLERANCE || b - a <= ROOT_TOLERANCE) {
        t = next;
        break;
      }
      t = next;
    }
    if (rising) {
      if (t > 0 && t < 1) out[p + found++] = t;
    } else qmax = Math.max(qmax, squaredSpeed(c, base, d, t));
  }
  let kept = 0;
  for (let i = 0; i < found; i++) {
    const t = out[p + i]!;
    if (squaredSpeed(c, base, d, t) <= SHARP_MINIMUM * qmax) out[p + kept++] = t;
  }
  for (let i = kept; i < 2; i++) out[p + i] = Number.NaN;
}
