/**
 * Small 3-vector helpers over flat `Float64Array`s (with offsets), and the one-sided unit direction of a spline
 * segment, shared by frames, sweeps and surfaces. Internal to `src/sweep/`.
 * @module
 */
import type { SplineData } from '../core/spline-data.ts';

/**
 * Rounding noise of a derivative of a segment, relative to Σ|c_j| over its power coefficients (all coordinates):
 * the coefficients come from the points and tangents by a few additions (c2 = 3(P1 − P0) − 2R0 − R1), so each carries
 * an error of a few ε times the largest input, and a derivative adds a few more. A derivative whose norm is below
 * 64ε·Σ|c_j| cannot be told from zero; its direction is noise.
 */
export const DERIVATIVE_NOISE = 64 * Number.EPSILON;

/** Dot product of the 3-vectors at a[i] and b[j]. */
export function dot3(a: ArrayLike<number>, i: number, b: ArrayLike<number>, j: number): number {
  return a[i]! * b[j]! + a[i + 1]! * b[j + 1]! + a[i + 2]! * b[j + 2]!;
}

/** Euclidean norm of the 3-vector at a[i], scaled so that it neither overflows nor underflows. */
export function norm3(a: ArrayLike<number>, i = 0): number {
  return Math.hypot(a[i]!, a[i + 1]!, a[i + 2]!);
}

/** out[o..o+3) = a[i..] × b[j..]; `out` may alias neither input. */
export function cross3(
  out: Float64Array,
  o: number,
  a: ArrayLike<number>,
  i: number,
  b: ArrayLike<number>,
  j: number,
): Float64Array {
  const ax = a[i]!;
  const ay = a[i + 1]!;
  const az = a[i + 2]!;
  const bx = b[j]!;
  const by = b[j + 1]!;
  const bz = b[j + 2]!;
  out[o] = ay * bz - az * by;
  out[o + 1] = az * bx - ax * bz;
  out[o + 2] = ax * by - ay * bx;
  return out;
}

/** Scales the 3-vector at v[i] to unit length in place and returns its former norm (0 leaves it unchanged). */
export function normalize3(v: Float64Array, i = 0): number {
  const n = norm3(v, i);
  if (n > 0 && Number.isFinite(n)) {
    v[i] = v[i]! / n;
    v[i + 1] = v[i + 1]! / n;
    v[i + 2] = v[i + 2]! / n;
  }
  return n;
}

/**
 * The unit vector orthogonal to the unit `t` (at t[i]) from the coordinate axis least aligned with it (smallest |t_k|,
 * the lowest k on ties), Gram–Schmidt orthogonalized: e_k − (e_k·t)t, normalized. Since |t_k| ≤ 1/√3 for that axis,
 * the projection has length ≥ √(2/3): the rule is always well conditioned. Written to out[o..o+3).
 */
export function leastAlignedNormal(out: Float64Array, o: number, t: ArrayLike<number>, i: number): Float64Array {
  let k = 0;
  if (Math.abs(t[i + 1]!) < Math.abs(t[i + k]!)) k = 1;
  if (Math.abs(t[i + 2]!) < Math.abs(t[i + k]!)) k = 2;
  const along = t[i + k]!;
  for (let c = 0; c < 3; c++) out[o + c] = (c === k ? 1 : 0) - along * t[i + c]!;
  normalize3(out, o);
  return out;
}

/** Σ|c_j| over the power coefficients of segment `s`, all coordinates: the scale of its rounding noise. */
export function coefficientScale(data: SplineData, s: number): number {
  const { dimension: d, coefficients: c } = data;
  let sum = 0;
  for (let j = s * d * 4; j < (s + 1) * d * 4; j++) sum += Math.abs(c[j]!);
  return sum;
}

/**
 * Writes the derivatives with respect to t (not u: only directions are used) of order 1, 2, 3 of segment `s` at
 * local t into `jet` at 0, d and 2d.
 */
export function segmentJet(data: SplineData, s: number, t: number, jet: Float64Array): void {
  const { dimension: d, coefficients: c } = data;
  for (let k = 0, j = s * d * 4; k < d; k++, j += 4) {
    const c1 = c[j + 1]!;
    const c2 = c[j + 2]!;
    const c3 = c[j + 3]!;
    jet[k] = c1 + t * (2 * c2 + t * 3 * c3);
    jet[d + k] = 2 * c2 + 6 * c3 * t;
    jet[2 * d + k] = 6 * c3;
  }
}

function normOf(v: Float64Array, offset: number, d: number): number {
  let m = 0;
  for (let k = 0; k < d; k++) m = Math.max(m, Math.abs(v[offset + k]!));
  if (m === 0) return 0;
  let sum = 0;
  for (let k = 0; k < d; k++) sum += (v[offset + k]! / m) ** 2;
  return m * Math.sqrt(sum);
}

const jetScratch = new Float64Array(12);

/**
 * The one-sided unit direction of motion of segment `s` at local t, written to out[o..o+d), `dimension` ≤ 4.
 *
 * Rule: the first derivative D_k (k = 1, 2, 3, with respect to t) whose norm is above the rounding noise
 * ({@link DERIVATIVE_NOISE}·Σ|c_j|), with the sign of the one-sided limit of P′: near t₀ with D_1 = … = D_{k−1} = 0,
 * P′(t₀ + δ) ≈ δ^{k−1}/(k−1)!·D_k, so the right-hand direction (`left` false) is +D_k and the left-hand one is
 * (−1)^{k−1}·D_k. At a cusp (P′ = 0, P″ ≠ 0) the two sides are therefore opposite: the curve stops and turns back.
 * @returns the order k used (1, 2 or 3), or 0 for a constant segment (every derivative is noise); `out` is then unset.
 */
export function segmentDirection(
  data: SplineData,
  s: number,
  t: number,
  left: boolean,
  out: Float64Array,
  o = 0,
): number {
  const d = data.dimension;
  const jet = jetScratch;
  segmentJet(data, s, t, jet);
  const noise = DERIVATIVE_NOISE * coefficientScale(data, s);
  for (let k = 1; k <= 3; k++) {
    const n = normOf(jet, (k - 1) * d, d);
    if (!(n > noise)) continue;
    const sign = left && k === 2 ? -1 : 1;
    for (let c = 0; c < d; c++) out[o + c] = (sign * jet[(k - 1) * d + c]!) / n;
    return k;
  }
  return 0;
}
