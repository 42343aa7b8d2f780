/**
 * An independent arc-length reference for the tests: composite Gauss–Legendre (GL-20 by default) on a mesh graded
 * geometrically towards every cut (by default the local minima of the speed, found by a dense scan and
 * golden-section search), with the speed from `evaluateSegment` (dP/du per coordinate) rather than the library's
 * centred quartic. The grading (46 halvings by default towards each end of each piece) resolves the kinks at cusps
 * and the δ-scale of near-cusps (a root of |P′|² at distance δ from the axis is resolved by cells of width ≈ δ).
 * The Gauss–Legendre rules are computed here ({@link legendreRule}), so the reference shares no code with src/math.
 */

import { evaluateSegment, type SplineData, segmentCountOf } from '../../src/core/spline-data.ts';

/** An n-point Gauss–Legendre rule on [−1, 1]: nodes in increasing order, symmetric exactly, and their weights. */
export interface LegendreRule {
  readonly nodes: Float64Array;
  readonly weights: Float64Array;
}

const legendreRules = new Map<number, LegendreRule>();

/** Fractional bits of the fixed-point arithmetic in {@link legendreRule}: 2⁻²⁵⁶, far below a double's 2⁻⁵³. */
const FRACTION = 256n;
const ONE = 1n << FRACTION;
const fixed = (x: number): bigint => BigInt(Math.round(x * 2 ** 52)) << (FRACTION - 52n);
const times = (a: bigint, b: bigint): bigint => (a * b) >> FRACTION;
const over = (a: bigint, b: bigint): bigint => (a << FRACTION) / b;
/** A fixed-point value rounded to the nearest double (`Number` of a BigInt rounds to nearest; 2²⁵⁶ is exact). */
const toDouble = (a: bigint): number => Number(a) / 2 ** 256;

/** Pₙ(x) and Pₙ₋₁(x) in fixed point, by Bonnet's recurrence (k + 1)·P_{k+1} = (2k + 1)·x·P_k − k·P_{k−1}. */
function legendrePair(n: number, x: bigint): [bigint, bigint] {
  let previous = ONE;
  let current = x;
  for (let k = 1n; k < BigInt(n); k++)
    [previous, current] = [current, ((2n * k + 1n) * times(x, current) - k * previous) / (k + 1n)];
  return [current, previous];
}

/**
 * The n-point Gauss–Legendre rule (1 ≤ n ≤ 64), memoized, computed in 256-bit fixed-point integer arithmetic (BigInt)
 * and rounded once to doubles. It shares no code with src/math/gauss-legendre.ts, and not its arithmetic either
 * (Newton in doubles, a double-double last step and a first-order weight correction there). The nodes are the roots
 * of Pₙ: Newton's method x ← x − Pₙ(x)/Pₙ′(x), Pₙ′(x) = n·(x·Pₙ(x) − Pₙ₋₁(x))/(x² − 1), from the usual guesses
 * xᵢ ≈ cos(π(i + ¾)/(n + ½)) (Numerical Recipes, 3rd ed., §4.6.1), until a step is below 2⁻²⁰⁰; the weights are
 * wᵢ = 2(1 − xᵢ²)/(n·Pₙ₋₁(xᵢ))² (A&S 25.4.29, wᵢ = 2/((1 − xᵢ²)·Pₙ′(xᵢ)²), with (1 − x²)·Pₙ′ = n·(Pₙ₋₁ − x·Pₙ))
 * at the fixed-point root. The recurrence loses a few of the 256 bits, so nodes and weights are the correctly rounded
 * doubles (test/support/reference-length.test.ts checks closed forms and the exactness on polynomials).
 */
export function legendreRule(n: number): LegendreRule {
  if (!Number.isInteger(n) || n < 1 || n > 64) throw new RangeError(`n must be an integer in [1, 64], got ${n}`);
  const cached = legendreRules.get(n);
  if (cached) return cached;
  const nodes = new Float64Array(n);
  const weights = new Float64Array(n);
  const N = BigInt(n);
  const weight = (x: bigint) => {
    const q = N * legendrePair(n, x)[1];
    return toDouble(over(2n * (ONE - times(x, x)), times(q, q)));
  };
  const tiny = 1n << (FRACTION - 200n);
  for (let i = 0; i < n >> 1; i++) {
    let x = fixed(Math.cos((Math.PI * (i + 0.75)) / (n + 0.5)));
    for (let step = 0; step < 60; step++) {
      const [p, q] = legendrePair(n, x);
      const dx = over(p, over(N * (times(x, p) - q), times(x, x) - ONE));
      x -= dx;
      if ((dx < 0n ? -dx : dx) < tiny) break;
    }
    nodes[n - 1 - i] = toDouble(x);
    nodes[i] = -nodes[n - 1 - i]!;
    weights[i] = weights[n - 1 - i] = weight(x);
  }
  if (n % 2 === 1) weights[n >> 1] = weight(0n); // nodes[n >> 1] = 0
  const rule = { nodes, weights };
  legendreRules.set(n, rule);
  return rule;
}

/** |dP/du| of segment s at local t. */
export function speedU(data: SplineData, s: number, t: number, buf: Float64Array): number {
  evaluateSegment(data, s, t, 1, buf);
  let q = 0;
  for (let k = 0; k < data.dimension; k++) q += buf[k]! ** 2;
  return Math.sqrt(q);
}

/** The local minima of the speed of segment s on (0, 1): a 4,000-point scan, each refined by golden sections. */
export function speedMinima(data: SplineData, s: number, buf: Float64Array): number[] {
  const n = 4000;
  const q = Array.from({ length: n + 1 }, (_, i) => speedU(data, s, i / n, buf));
  const minima: number[] = [];
  for (let i = 1; i < n; i++) {
    if (!(q[i]! < q[i - 1]! && q[i]! <= q[i + 1]!)) continue;
    // Golden-section search on [t_{i−1}, t_{i+1}].
    let a = (i - 1) / n;
    let b = (i + 1) / n;
    const g = (Math.sqrt(5) - 1) / 2;
    for (let k = 0; k < 80 && b - a > 1e-15; k++) {
      const c = b - g * (b - a);
      const d = a + g * (b - a);
      if (speedU(data, s, c, buf) < speedU(data, s, d, buf)) b = d;
      else a = c;
    }
    minima.push(0.5 * (a + b));
  }
  return minima;
}

/**
 * ∫ |dP/du| du over local [t0, t1] of segment s (so in arc length: the result includes the knot interval h), graded
 * towards `cuts` (default: the speed minima) and both ends of every piece, with GL-`order` on `levels` halvings.
 */
export function refSegment(
  data: SplineData,
  s: number,
  t0 = 0,
  t1 = 1,
  order = 20,
  levels = 46,
  cuts?: readonly number[],
): number {
  if (t0 === t1) return 0;
  const buf = new Float64Array(data.dimension);
  const h = data.knots[s + 1]! - data.knots[s]!;
  const { nodes, weights } = legendreRule(order);
  const gl = (a: number, b: number) => {
    let sum = 0;
    for (let i = 0; i < order; i++)
      sum += weights[i]! * speedU(data, s, 0.5 * (a + b) + 0.5 * (b - a) * nodes[i]!, buf);
    return 0.5 * (b - a) * sum;
  };
  const graded = (a: number, b: number) => {
    // [a, b] graded towards a: [a + w·2^{−k−1}, a + w·2^{−k}], k = 0 … levels − 1, then [a, a + w·2^{−levels}].
    let sum = gl(a, a + (b - a) * 2 ** -levels);
    for (let k = levels - 1; k >= 0; k--) sum += gl(a + (b - a) * 2 ** (-k - 1), a + (b - a) * 2 ** -k);
    return sum;
  };
  const inner = (cuts ?? speedMinima(data, s, buf)).filter((t) => t > t0 && t < t1).sort((a, b) => a - b);
  const points = [t0, ...inner, t1];
  let total = 0;
  for (let i = 0; i + 1 < points.length; i++) {
    const a = points[i]!;
    const b = points[i + 1]!;
    const m = 0.5 * (a + b);
    total += graded(a, m) + graded(b, m) * -1;
  }
  return total * h;
}

/** The reference cumulative lengths at the knots: [0, L_0, L_0 + L_1, …]. */
export function refCumulative(data: SplineData): number[] {
  const out = [0];
  for (let s = 0; s < segmentCountOf(data); s++) out.push(out[s]! + refSegment(data, s));
  return out;
}
