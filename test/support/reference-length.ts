/**
 * An independent arc-length reference for the tests: composite Gauss–Legendre (GL-20 by default) on a mesh graded
 * geometrically towards every cut (by default the local minima of the speed, found by a dense scan and
 * golden-section search), with the speed from `evaluateSegment` (dP/du per coordinate) rather than the library's
 * centred quartic. The grading (46 halvings by default towards each end of each piece) resolves the kinks at cusps
 * and the δ-scale of near-cusps (a root of |P′|² at distance δ from the axis is resolved by cells of width ≈ δ).
 */

import { evaluateSegment, type SplineData, segmentCountOf } from '../../src/core/spline-data.ts';
import { gaussLegendre } from '../../src/math/gauss-legendre.ts';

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
  const { nodes, weights } = gaussLegendre(order);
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
