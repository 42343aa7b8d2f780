/**
 * Unity-style weighted segments (docs/formulas.md F16): a cubic Bézier in (time, value) whose time handles are weighted.
 *
 * For segment k with h = t_{k+1} − t_k, outgoing slope s⁺ and weight w⁺ at key k, incoming slope s⁻ and weight w⁻
 * at key k + 1, the normalized time is X(u) = Bézier(0, w⁺, 1 − w⁻, 1) and each value coordinate is
 * Y(u) = Bézier(x_k, x_k + h·s⁺·w⁺, x_{k+1} − h·s⁻·w⁻, x_{k+1}), u ∈ [0, 1]. At time t the segment is Y(u) with u the
 * root of X(u) = (t − t_k)/h. With w = ⅓ at both ends X(u) = u exactly and the segment is the cubic Hermite (F1/F2).
 *
 * Weights are in [0, 1] (Unity's range). Then X is non-decreasing: its derivative has Bernstein coefficients
 * (w⁺, 1 − w⁻ − w⁺, w⁻) and, when the middle one is negative, (w⁺ + w⁻ − 1)² ≤ w⁺·w⁻ on [0, 1]², so X′ ≥ 0 and the
 * root is unique. X′ vanishes only at u = 0 when w⁺ = 0, at u = 1 when w⁻ = 0, and at u = ½ when w⁺ = w⁻ = 1. There
 * the velocity is the exact limit (L'Hôpital on the series of X′ and Y′; a zero weight gives the slope of the chord to
 * the opposite handle), or ±Infinity where the curve is vertical in time; the acceleration is its limit: 0 when the
 * velocity is constant near the point (e.g. both weights 0, a straight line), otherwise ±Infinity. Never NaN.
 *
 * The root is found by Newton's method safeguarded by bisection on [0, 1] (Press et al., *Numerical Recipes*, 3rd
 * ed., §9.4 `rtsafe`), to within 2⁻⁵² in u: exact up to rounding, typically 2–5 steps.
 * @module
 */
import { describe, finiteNumber } from '../base/validate.ts';

/** Newton/bisection steps at most; each rejected Newton step halves the bracket, so 64 steps reach 2⁻⁶⁴. */
const MAX_SOLVE_STEPS = 64;

/** The u spacing below which the time root is considered found (one ulp of 1). */
const U_RESOLUTION = 2 ** -52;

/**
 * Solves X(u) = x for the weighted time cubic X = Bézier(0, w⁺, 1 − w⁻, 1), weights in [0, 1].
 * @param x normalized time, a finite number (clamped to [0, 1]).
 * @param wOut the out-weight of the segment's first key, a number in [0, 1].
 * @param wIn the in-weight of its second key, a number in [0, 1].
 * @returns u ∈ [0, 1]; exact (X(u) = x) when both weights are ⅓.
 * @throws TypeError / RangeError naming the argument and its value (NaN is no longer read as 0).
 * @example
 * solveWeightedTime(0.25, 1 / 3, 1 / 3); // 0.25
 */
export function solveWeightedTime(x: number, wOut: number, wIn: number): number {
  finiteNumber(x, 'x');
  for (const [name, w] of [
    ['wOut', wOut],
    ['wIn', wIn],
  ] as const) {
    if (!(typeof w === 'number' && w >= 0 && w <= 1)) {
      const kind = typeof w === 'number' ? RangeError : TypeError;
      throw new kind(`${name} must be a number in [0, 1], got ${describe(w)}`);
    }
  }
  return solveTime(x, wOut, wIn);
}

/** {@link solveWeightedTime} on validated input (the evaluation path). */
function solveTime(x: number, wOut: number, wIn: number): number {
  if (!(x > 0)) return 0;
  if (x >= 1) return 1;
  const c1 = 3 * wOut;
  const c2 = 3 * (1 - wIn) - 6 * wOut;
  const c3 = 3 * wOut + 3 * wIn - 2;
  if (c2 === 0 && c3 === 0 && c1 === 1) return x;
  let lo = 0;
  let hi = 1;
  let u = x;
  for (let step = 0; step < MAX_SOLVE_STEPS; step++) {
    const f = ((c3 * u + c2) * u + c1) * u - x;
    if (f === 0) return u;
    if (f < 0) lo = u;
    else hi = u;
    const df = (3 * c3 * u + 2 * c2) * u + c1;
    let next = u - f / df;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (Math.abs(next - u) <= U_RESOLUTION || hi - lo <= U_RESOLUTION) return next;
    u = next;
  }
  return u;
}

/**
 * Evaluates one weighted segment, all coordinates, into `out[0 … d)`: the value (order 0), the velocity
 * d(value)/d(time) (1) or the acceleration (2), at normalized time x ∈ [0, 1].
 * Velocity = Y′/(h·X′); acceleration = (Y″·X′ − Y′·X″)/(h²·X′³), with the limits of the module header where X′ = 0.
 * @param values, inT, outT the track's flat arrays; `k` the segment; `d` the dimension.
 */
export function weightedSegmentEval(
  out: Float64Array,
  order: number,
  d: number,
  values: Float64Array,
  inT: Float64Array,
  outT: Float64Array,
  k: number,
  h: number,
  wOut: number,
  wIn: number,
  x: number,
): void {
  const u = solveTime(x, wOut, wIn);
  const c1 = 3 * wOut;
  const c2 = 3 * (1 - wIn) - 6 * wOut;
  const c3 = 3 * wOut + 3 * wIn - 2;
  const dx = Math.max(0, (3 * c3 * u + 2 * c2) * u + c1);
  // At a zero-weight end X′ is 0 in exact arithmetic; its rounded value must not be used.
  const stationary = (u === 0 && wOut === 0) || (u === 1 && wIn === 0) || !(dx > 0);
  const ddx = 2 * c2 + 6 * c3 * u;
  for (let j = 0; j < d; j++) {
    const y0 = values[k * d + j]!;
    const y3 = values[(k + 1) * d + j]!;
    const y1 = y0 + h * outT[k * d + j]! * wOut;
    const y2 = y3 - h * inT[(k + 1) * d + j]! * wIn;
    const e1 = 3 * (y1 - y0);
    const e2 = 3 * (y2 - 2 * y1 + y0);
    const e3 = y3 - 3 * y2 + 3 * y1 - y0;
    if (order === 0) {
      out[j] = u === 1 ? y3 : ((e3 * u + e2) * u + e1) * u + y0;
      continue;
    }
    const dy = (3 * e3 * u + 2 * e2) * u + e1;
    const ddy = 2 * e2 + 6 * e3 * u;
    if (!stationary) {
      out[j] = order === 1 ? dy / (h * dx) : (ddy * dx - dy * ddx) / (h * h * dx * dx * dx);
    } else {
      out[j] = stationaryLimit(order, u, c2, c3, e2, e3, dy, ddy, h);
    }
  }
}

/**
 * The velocity or acceleration where X′(u) = 0 (module header). Near the point, X′ = ε·(A + B·ε) and
 * Y′ = ε·(C + E·ε) at u = 0 (ε > 0) or u = 1 (ε < 0), so the velocity g/h with g = (C + Eε)/(A + Bε) → C/A, and
 * dg/dε = (EA − CB)/(A + Bε)² is constant in sign: the acceleration (dg/dε)/(h²·X′), with X′ > 0 on the inside, is
 * 0 if EA = CB (g is then constant), else ±∞ with the sign of EA − CB.
 */
function stationaryLimit(
  order: number,
  u: number,
  c2: number,
  c3: number,
  e2: number,
  e3: number,
  dy: number,
  ddy: number,
  h: number,
): number {
  const atEnd = u === 0 || u === 1;
  if (!atEnd) {
    // u = ½ with both weights 1: X′ = 3(1 − 2u)², a double root; vertical unless Y′ and Y″ vanish there too.
    if (dy !== 0) return Math.sign(dy) * Infinity;
    if (ddy !== 0) return Math.sign(ddy) * Infinity;
    return order === 1 ? e3 / 4 / h : 0;
  }
  const side = u === 0 ? 1 : -1;
  const a = 2 * c2 + (u === 0 ? 0 : 6 * c3);
  const b = 3 * c3;
  const c = 2 * e2 + (u === 0 ? 0 : 6 * e3);
  const e = 3 * e3;
  if (a === 0) {
    // X′ = B·ε²: the velocity is infinite unless C = 0, where it is E/B and constant.
    if (c !== 0) return Math.sign(c) * side * Infinity;
    return order === 1 ? e / b / h : 0;
  }
  if (order === 1) return c / a / h;
  const num = e * a - c * b;
  return num === 0 ? 0 : Math.sign(num) * Infinity;
}
