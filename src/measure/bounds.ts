/**
 * Exact axis-aligned bounds and coordinate extrema of a spline (docs/formulas.md F19).
 *
 * On segment s, coordinate k is the cubic x_k(t) = c0 + c1·t + c2·t² + c3·t³ (t ∈ [0, 1], u = u_s + t·h_s). Its
 * extremes over [t0, t1] are among x_k(t0), x_k(t1) and x_k at the roots of the quadratic derivative
 * x_k′(t) = c1 + 2c2·t + 3c3·t² inside (t0, t1) — at most two per coordinate and segment. The bounds are therefore
 * exact up to the rounding of evaluating a cubic, not sampled.
 * @see kurbo `ParamCurveExtrema` (roots of each coordinate of the hodograph).
 * @module
 */

import { nextIndex } from '../base/cyclic.ts';
import { type SplineData, segmentCountOf } from '../core/spline-data.ts';
import { solveQuadratic } from '../math/poly-roots.ts';

/** The most stationary points one coordinate of one cubic segment can have: the roots of a quadratic. */
export const MAX_SEGMENT_EXTREMA = 2;

const roots = new Float64Array(2);

/**
 * The parameters t ∈ (t0, t1) where coordinate `axis` of segment `segment` is stationary: the real roots of
 * c1 + 2c2·t + 3c3·t² = 0 strictly inside the interval, ascending, into `out` (length ≥ 2); returns the count (≤ 2).
 *
 * A double root (a stationary point where the coordinate does not turn, e.g. x = t³) is reported once; a
 * coordinate that is constant on the segment has every t stationary and reports none. The roots come from
 * `solveQuadratic`, accurate to a few ulps when well conditioned.
 * @param t0 start of the local range, default 0. @param t1 end, default 1.
 * @example
 * // Bézier (0,0), (1,1), (0,1), (1,0): y = 3t(1 − t), so y′ = 3 − 6t vanishes at t = ½.
 * const data = dataOf(new HermiteSpline({ points: [[0, 0], [1, 0]], tangents: [[3, 3], [3, -3]] }));
 * const out = new Float64Array(2);
 * segmentExtrema(data, 0, 1, out); // 1, and out[0] = 0.5
 */
export function segmentExtrema(
  data: SplineData,
  segment: number,
  axis: number,
  out: Float64Array,
  t0 = 0,
  t1 = 1,
): number {
  const c = data.coefficients;
  const j = (segment * data.dimension + axis) * 4;
  const c1 = c[j + 1]!;
  const c2 = c[j + 2]!;
  const c3 = c[j + 3]!;
  if (c1 === 0 && c2 === 0 && c3 === 0) return 0;
  const found = solveQuadratic(roots, c1, 2 * c2, 3 * c3);
  let count = 0;
  for (let i = 0; i < found; i++) {
    const t = roots[i]!;
    if (t > t0 && t < t1) out[count++] = t;
  }
  return count;
}

/**
 * Exact bounds of segment `segment` over local t ∈ [t0, t1]: writes min_k to `box[offset + k]` and max_k to
 * `box[offset + dimension + k]` for every coordinate k. The ends are evaluated exactly as `evaluateSegment` does
 * (t = 1 is the end point itself); interior candidates are the roots of x_k′ from `segmentExtrema`.
 *
 * Accuracy: each bound is a value of the curve, so it is never outside the true range by more than the rounding of
 * one cubic evaluation, about 6ε·(|c0| + |c1| + |c2| + |c3|) per coordinate. Cost: O(dimension), no allocation.
 * @example
 * const data = dataOf(new HermiteSpline({ points: [[0, 0], [1, 0]], tangents: [[3, 3], [3, -3]] }));
 * const box = new Float64Array(4);
 * segmentBounds(data, 0, 0, 1, box); // box = [minX, minY, maxX, maxY] = [0, 0, 1, 0.75]
 */
export function segmentBounds(
  data: SplineData,
  segment: number,
  t0: number,
  t1: number,
  box: Float64Array,
  offset = 0,
): void {
  const { dimension: d, coefficients: c } = data;
  const next = nextIndex(segment, data.count);
  for (let k = 0; k < d; k++) {
    const j = (segment * d + k) * 4;
    const c0 = c[j]!;
    const c1 = c[j + 1]!;
    const c2 = c[j + 2]!;
    const c3 = c[j + 3]!;
    const a = t0 === 1 ? data.points[next * d + k]! : c0 + t0 * (c1 + t0 * (c2 + t0 * c3));
    const b = t1 === 1 ? data.points[next * d + k]! : c0 + t1 * (c1 + t1 * (c2 + t1 * c3));
    let lo = Math.min(a, b);
    let hi = Math.max(a, b);
    const found = segmentExtrema(data, segment, k, roots, t0, t1);
    for (let i = 0; i < found; i++) {
      const t = roots[i]!;
      const x = c0 + t * (c1 + t * (c2 + t * c3));
      if (x < lo) lo = x;
      if (x > hi) hi = x;
    }
    box[offset + k] = lo;
    box[offset + d + k] = hi;
  }
}

/** Axis-aligned bounds: the smallest and largest value of each coordinate over the whole curve. */
export interface Bounds {
  /** Per-coordinate minimum, `dimension` values. */
  min: Float64Array;
  /** Per-coordinate maximum, `dimension` values. */
  max: Float64Array;
}

/**
 * The exact axis-aligned bounding box of the spline over its domain [u_0, u_N]: for each coordinate k,
 * min/max of x_k over every segment's ends and the roots of x_k′ inside it (docs/formulas.md F19).
 *
 * Units: those of the points. Degenerate input needs no care: a zero-length or constant segment contributes its one
 * point; a closed spline includes its closing segment. Accuracy: as `segmentBounds` — every bound is attained by
 * a computed point of the curve, within a few ulps of the true extreme. Cost O(segments·dimension), no allocation
 * beyond the result (pass `out` to reuse one; its arrays must have length ≥ dimension).
 * @example
 * // (t, t²) for t ∈ [0, 1]:
 * bounds(dataOf(new HermiteSpline({ points: [[0, 0], [1, 1]], tangents: [[1, 0], [1, 2]] })));
 * // { min: [0, 0], max: [1, 1] }
 */
export function bounds(data: SplineData, out?: Bounds): Bounds {
  const d = data.dimension;
  const result = out ?? { min: new Float64Array(d), max: new Float64Array(d) };
  const { min, max } = result;
  const box = scratchBox(d);
  min.fill(Number.POSITIVE_INFINITY, 0, d);
  max.fill(Number.NEGATIVE_INFINITY, 0, d);
  const segments = segmentCountOf(data);
  for (let s = 0; s < segments; s++) {
    segmentBounds(data, s, 0, 1, box);
    for (let k = 0; k < d; k++) {
      if (box[k]! < min[k]!) min[k] = box[k]!;
      if (box[d + k]! > max[k]!) max[k] = box[d + k]!;
    }
  }
  return result;
}

let boxScratch = new Float64Array(6);
function scratchBox(d: number): Float64Array {
  if (boxScratch.length < 2 * d) boxScratch = new Float64Array(2 * d);
  return boxScratch;
}

/** The stationary points of every coordinate, in spline parameter u. */
export interface Extrema {
  /** Parameters u where some coordinate's derivative dx_k/du vanishes inside a segment, ascending. */
  u: Float64Array;
  /** `axis[i]` is the coordinate k that is stationary at `u[i]` (same length as `u`). */
  axis: Int32Array;
}

/**
 * All stationary points of the coordinates: every u = u_s + t·h_s with t ∈ (0, 1) a root of x_k′(t) on segment s, for
 * every coordinate k, as two parallel arrays sorted by u (ties by axis). One entry per (u, axis): a point that is
 * stationary in two coordinates at once appears twice.
 *
 * These with the knots are the candidates for `bounds`. Knots are not listed, even when a coordinate turns at a
 * corner (a non-C1 join) or its derivative vanishes exactly there. A double root (no turn, e.g. x = t³) is listed
 * once; a coordinate constant on a segment lists nothing for it. Accuracy: as `segmentExtrema`, mapped to u.
 * @example
 * // Bézier (0,0), (1,1), (0,1), (1,0): x′ = 3(1 − 2t)² touches 0 and y = 3t(1 − t) peaks, both at t = ½.
 * extrema(dataOf(new HermiteSpline({ points: [[0, 0], [1, 0]], tangents: [[3, 3], [3, -3]] })));
 * // { u: Float64Array [0.5, 0.5], axis: Int32Array [0, 1] }
 */
export function extrema(data: SplineData): Extrema {
  const d = data.dimension;
  const segments = segmentCountOf(data);
  const us: number[] = [];
  const axes: number[] = [];
  const t = new Float64Array(MAX_SEGMENT_EXTREMA);
  const knots = data.knots;
  for (let s = 0; s < segments; s++) {
    const u0 = knots[s]!;
    const h = knots[s + 1]! - u0;
    for (let k = 0; k < d; k++) {
      const found = segmentExtrema(data, s, k, t);
      for (let i = 0; i < found; i++) {
        us.push(u0 + t[i]! * h);
        axes.push(k);
      }
    }
  }
  const order = us.map((_, i) => i).sort((i, j) => us[i]! - us[j]! || axes[i]! - axes[j]!);
  return { u: Float64Array.from(order, (i) => us[i]!), axis: Int32Array.from(order, (i) => axes[i]!) };
}
