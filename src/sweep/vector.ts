/**
 * The rounding noise of a segment's derivatives and the one-sided unit direction of a spline segment, shared by
 * frames, sweeps and surfaces. Internal to `src/sweep/`; the vector arithmetic itself is in `math/vector.ts`.
 * @module
 */
import { type SplineData, segmentJet } from '../core/spline-data.ts';
import { norm } from '../math/vector.ts';

/**
 * Rounding noise of a derivative of a segment, relative to Σ|c_j| over its power coefficients (all coordinates):
 * the coefficients come from the points and tangents by a few additions (c2 = 3(P1 − P0) − 2R0 − R1), so each carries
 * an error of a few ε times the largest input, and a derivative adds a few more. A derivative whose norm is below
 * 64ε·Σ|c_j| cannot be told from zero; its direction is noise.
 */
export const DERIVATIVE_NOISE = 64 * Number.EPSILON;

/** Σ|c_j| over the power coefficients of segment `s`, all coordinates: the scale of its rounding noise. */
export function coefficientScale(data: SplineData, s: number): number {
  const { dimension: d, coefficients: c } = data;
  let sum = 0;
  for (let j = s * d * 4; j < (s + 1) * d * 4; j++) sum += Math.abs(c[j]!);
  return sum;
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
    const n = norm(jet, (k - 1) * d, d);
    if (!(n > noise)) continue;
    const sign = left && k === 2 ? -1 : 1;
    for (let c = 0; c < d; c++) out[o + c] = (sign * jet[(k - 1) * d + c]!) / n;
    return k;
  }
  return 0;
}
