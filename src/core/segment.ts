/**
 * One cubic Hermite segment in any dimension: evaluation (three equivalent ways), derivatives, split, subsegment,
 * reversal, exact conversion to and from cubic Bézier, and approximation by quadratic Béziers.
 *
 * Geometry is flat, g = [P0, P1, R0, R1] as 4·dim numbers (control i, coordinate k at `g[i·dim + k]`), dim ≥ 1;
 * R0 and R1 are dP/dt at t = 0 and t = 1, per unit of t (docs/design.md §3: on a spline R0 = h·out_i, R1 = h·in_{i+1}).
 * Every function takes the TechNote's tangent `weight` w (default 1): P(t) = b1·P0 + b2·P1 + w·(b3·R0 + b4·R1), which
 * is the same curve as the geometry [P0, P1, w·R0, w·R1]. Functions that return geometry bake w into the tangents.
 * Split, subsegment, reverse and the Bézier conversions accept `out` = `g` (each coordinate is read before it is
 * written). t may lie outside [0, 1] (extrapolation) except in {@link splitSegment}.
 * Bad input throws a TypeError / RangeError naming the argument, index and value. Coordinates of a plain array are
 * checked up front; a Float64Array (numbers only) is scanned only when a result is not finite, off the hot path.
 * @module
 */

import { arrayLike, describe, exactOutVector, finiteNumber, numberInRange } from '../base/validate.ts';
import { blend, checkCubicOrder, checkDimension, checkFlat, HERMITE } from './basis.ts';

/** √3/36: the max of |t(1−t)(1−2t)|/2 on [0, 1], the error factor of the mid-point quadratic (docs/formulas.md F18). */
const SQRT3_OVER_36 = Math.sqrt(3) / 36;

/**
 * The most quadratic pieces {@link segmentToQuadratics} will produce (2¹⁶, so n³ stays exact in a double). A smaller
 * tolerance throws a RangeError instead of allocating without bound; pieces scale as tolerance^(−1/3).
 */
export const MAX_QUADRATICS = 65536;

/** Flat segment geometry [P0, P1, R0, R1]: 4·dim numbers, control i, coordinate k at `g[i·dim + k]`. */
export type Geometry = ArrayLike<number>;

/** Validates dim, the length of g and weight, and (if `eager` or g is not a Float64Array) every coordinate. */
function setup(g: unknown, dim: unknown, weight: unknown, eager = false): number {
  const d = checkDimension(dim, 'dim');
  const a = arrayLike(g, 'g');
  if (a.length !== 4 * d)
    throw new RangeError(`g must hold 4·dim = ${4 * d} numbers [P0, P1, R0, R1], got ${a.length}`);
  // A plain array may hold strings or null, which arithmetic would coerce silently: check it up front. A
  // Float64Array holds numbers only; its NaN/±Infinity are caught by finish() on the result, off the hot path.
  if (eager || !(a instanceof Float64Array)) checkFlat(a, 4, d);
  finiteNumber(weight, 'weight');
  return d;
}

/** Throws on a non-finite result: names the bad coordinate of `g` if there is one, else reports overflow. */
function finish(o: Float64Array, g: Geometry, what: string, name = 'g'): Float64Array {
  for (let k = 0; k < o.length; k++) {
    if (!Number.isFinite(o[k])) {
      checkFlat(g, 4, g.length / 4, name);
      throw new RangeError(`${what} is ${o[k]} (overflow): the geometry is too large for double precision`);
    }
  }
  return o;
}

/** Calls `body(P0_k, P1_k, w·R0_k, w·R1_k, k)` for every coordinate k. */
function each(
  g: Geometry,
  dim: number,
  w: number,
  body: (p0: number, p1: number, r0: number, r1: number, k: number) => void,
) {
  for (let k = 0; k < dim; k++) body(g[k]!, g[dim + k]!, w * g[2 * dim + k]!, w * g[3 * dim + k]!, k);
}

/** Writes coordinate k of four controls. */
function put(o: Float64Array, dim: number, k: number, c0: number, c1: number, c2: number, c3: number): void {
  o[k] = c0;
  o[dim + k] = c1;
  o[2 * dim + k] = c2;
  o[3 * dim + k] = c3;
}

/**
 * The order-th t-derivative of one coordinate, by Horner's rule on the power form expanded about the nearer end:
 * t ≤ ½: P = P0 + t(R0 + t(b + ta)); t > ½, s = 1 − t: P = P1 − s(R1 − s(b′ − sa)), with d = P1 − P0,
 * a = R0 + R1 − 2d, b = 3d − 2R0 − R1, b′ = R0 + 2R1 − 3d. Both ends are exact: P(0) = P0, P(1) = P1, P′(1) = R1.
 */
function coordinate(p0: number, p1: number, r0: number, r1: number, t: number, order: number): number {
  const d = p1 - p0;
  const a = r0 + r1 - 2 * d;
  if (order === 3) return 6 * a;
  if (t <= 0.5) {
    const b = 3 * d - 2 * r0 - r1;
    if (order === 0) return p0 + t * (r0 + t * (b + t * a));
    return order === 1 ? r0 + t * (2 * b + 3 * a * t) : 2 * b + 6 * a * t;
  }
  const s = 1 - t;
  const b = r0 + 2 * r1 - 3 * d;
  if (order === 0) return p1 - s * (r1 - s * (b - s * a));
  return order === 1 ? r1 - s * (2 * b - 3 * a * s) : 2 * b - 6 * a * s;
}

/**
 * P(t) by the TechNote's blending functions, eq [4]: P = b1·P0 + b2·P1 + w·(b3·R0 + b4·R1) with b1 = 2t³−3t²+1,
 * b2 = −2t³+3t², b3 = t³−2t²+t, b4 = t³−t² (each evaluated as written). Exact at t = 0 and t = 1.
 * @param t segment parameter, finite (extrapolates outside [0, 1]). @param weight w, finite, dimensionless.
 * Accuracy: |error| ≲ 10ε·Σ|b_i||g_i| per coordinate. Agrees with {@link segmentPoint} to ~1e-15 relative.
 * @see Armstrong, TechNote "Hermite Curves", eq [4].
 * @example segmentPointBlend([0, 1, 0, 3], 1, 0.5); // [0.125], the cubic t³
 */
export function segmentPointBlend(g: Geometry, dim: number, t: number, out?: Float64Array, weight = 1): Float64Array {
  dim = setup(g, dim, weight);
  finiteNumber(t, 't');
  const o = exactOutVector(out, dim);
  const t2 = t * t;
  const t3 = t2 * t;
  const b1 = 2 * t3 - 3 * t2 + 1;
  const b2 = -2 * t3 + 3 * t2;
  const b3 = t3 - 2 * t2 + t;
  const b4 = t3 - t2;
  for (let k = 0; k < dim; k++)
    o[k] = b1 * g[k]! + b2 * g[dim + k]! + weight * (b3 * g[2 * dim + k]! + b4 * g[3 * dim + k]!);
  return finish(o, g, 'segmentPointBlend');
}

const rowScratch = new Float64Array(4);
// A private copy: a caller mutating the exported HERMITE cannot change this module's results.
const HERMITE_MATRIX = Float64Array.from(HERMITE);

/**
 * P(t) by the TechNote's matrix form, eq [5]: P = [t³ t² t 1]·M·g with M = {@link HERMITE} and g = [P0, P1, wR0, wR1],
 * associated as ([t³ t² t 1]·M)·g (the row is {@link blend}(HERMITE, t)).
 * @param t finite. @param weight w, finite.
 * Accuracy: as {@link segmentPointBlend}; agrees with it and {@link segmentPoint} to ~1e-15 relative.
 * @see Armstrong, TechNote "Hermite Curves", eq [5].
 * @example segmentPointMatrix([0, 1, 0, 3], 1, 0.5); // [0.125]
 */
export function segmentPointMatrix(g: Geometry, dim: number, t: number, out?: Float64Array, weight = 1): Float64Array {
  dim = setup(g, dim, weight);
  const m = blend(HERMITE_MATRIX, t, rowScratch);
  const o = exactOutVector(out, dim);
  each(g, dim, weight, (p0, p1, r0, r1, k) => {
    o[k] = m[0]! * p0 + m[1]! * p1 + m[2]! * r0 + m[3]! * r1;
  });
  return finish(o, g, 'segmentPointMatrix');
}

/**
 * P(t) by Horner's rule (nested multiplication) on the power coefficients, formed per coordinate and expanded about
 * the nearer end point, so P(0) = P0 and P(1) = P1 exactly (adjacent spline segments meet bit-for-bit). Same curve
 * as eq [4] and [5]. Cost ≈ eq [4]'s per call; to evaluate one segment many times, precompute
 * {@link hermitePowerCoefficients} once and call basis.ts `powerPoint` (6 flops per coordinate).
 * @param t finite (extrapolates outside [0, 1]). @param weight w, finite. O(dim), no allocation with `out`.
 * Accuracy: |error| ≲ 6ε·max(|P0|, |P1|, |wR0|, |wR1|) per coordinate for t ∈ [0, 1] (the half-interval terms sum
 * to ≤ 4.5·max|g|).
 * @see Armstrong, TechNote "Hermite Curves", eq [5]; docs/formulas.md F1.
 * @example segmentPoint([0, 0, 1, 1, 1, 0, 1, 2], 2, 0.5); // [0.5, 0.25], the parabola (t, t²)
 */
export function segmentPoint(g: Geometry, dim: number, t: number, out?: Float64Array, weight = 1): Float64Array {
  dim = setup(g, dim, weight);
  finiteNumber(t, 't');
  const o = exactOutVector(out, dim);
  const s = 1 - t;
  for (let k = 0; k < dim; k++) {
    const p0 = g[k]!;
    const p1 = g[dim + k]!;
    const r0 = weight * g[2 * dim + k]!;
    const r1 = weight * g[3 * dim + k]!;
    const d = p1 - p0;
    const a = r0 + r1 - 2 * d;
    // coordinate(…, 0) inlined, operation for operation, so both give bit-identical points.
    o[k] =
      t <= 0.5 ? p0 + t * (r0 + t * (3 * d - 2 * r0 - r1 + t * a)) : p1 - s * (r1 - s * (r0 + 2 * r1 - 3 * d - s * a));
  }
  return finish(o, g, 'segmentPoint');
}

/**
 * The order-th derivative dⁿP/dtⁿ (order 0..3; 0 is the point), per unit of t, by Horner's rule as in
 * {@link segmentPoint}: P′ = wR0 + t(2b + 3at), P″ = 2b + 6at, P‴ = 6a with a = 2P0 − 2P1 + wR0 + wR1,
 * b = −3P0 + 3P1 − 2wR0 − wR1. Exact end values P′(0) = wR0, P′(1) = wR1.
 * For a spline segment of knot length h, divide by hⁿ to get dⁿP/duⁿ (docs/formulas.md F1).
 * @throws RangeError naming `order` outside 0..3, `t`, `weight`, `g` or `dim`.
 * @example segmentDerivative([0, 1, 0, 3], 1, 0.5, 2); // [3], x″ of t³ is 6t
 */
export function segmentDerivative(
  g: Geometry,
  dim: number,
  t: number,
  order: number,
  out?: Float64Array,
  weight = 1,
): Float64Array {
  dim = setup(g, dim, weight);
  finiteNumber(t, 't');
  const n = checkCubicOrder(order);
  const o = exactOutVector(out, dim);
  for (let k = 0; k < dim; k++) {
    o[k] = coordinate(g[k]!, g[dim + k]!, weight * g[2 * dim + k]!, weight * g[3 * dim + k]!, t, n);
  }
  return finish(o, g, n === 0 ? 'segmentPoint' : 'segmentDerivative');
}

/**
 * Power coefficients of P(t) = c3·t³ + c2·t² + c1·t + c0, i.e. HERMITE·[P0, P1, wR0, wR1]: c3 = wR0 + wR1 − 2(P1 − P0),
 * c2 = 3(P1 − P0) − 2wR0 − wR1, c1 = wR0, c0 = P0. Layout `out[4k + j]` = coefficient of t^(3−j) of coordinate k,
 * as basis.ts `powerCoefficients`; evaluate with `powerPoint`.
 * @see Armstrong, TechNote "Hermite Curves", eq [5]. Accuracy: ≤ 3 roundings per coefficient.
 * @example hermitePowerCoefficients([0, 1, 0, 3], 1); // [1, 0, 0, 0]
 */
export function hermitePowerCoefficients(g: Geometry, dim: number, weight = 1, out?: Float64Array): Float64Array {
  dim = setup(g, dim, weight);
  const o = exactOutVector(out, 4 * dim);
  each(g, dim, weight, (p0, p1, r0, r1, k) => {
    const d = p1 - p0;
    o.set([r0 + r1 - 2 * d, 3 * d - 2 * r0 - r1, r0, p0], 4 * k);
  });
  return finish(o, g, 'hermitePowerCoefficients');
}

/**
 * Splits at t into the pieces over [0, t] and [t, 1], each reparameterised to [0, 1] (chain rule on the tangents):
 * left = [P0, P(t), t·wR0, t·P′(t)], right = [P(t), P1, (1−t)·P′(t), (1−t)·wR1]. Same as kurbo's subsegment (F3).
 * @param t in [0, 1]; t = 0 or 1 gives a degenerate point piece (zero tangents) on that side.
 * Accuracy: the pieces reproduce the original to ~1e-15·max|g| pointwise. Returns [left, right].
 * @see docs/formulas.md F3.
 * @example splitSegment([0, 1, 0, 3], 1, 0.5); // [[0, 0.125, 0, 0.375], [0.125, 1, 0.375, 1.5]]
 */
export function splitSegment(
  g: Geometry,
  dim: number,
  t: number,
  outLeft?: Float64Array,
  outRight?: Float64Array,
  weight = 1,
): [Float64Array, Float64Array] {
  dim = setup(g, dim, weight);
  numberInRange(t, 't', 0, 1);
  const left = exactOutVector(outLeft, 4 * dim, 'outLeft');
  const right = exactOutVector(outRight, 4 * dim, 'outRight');
  if (left === right) throw new RangeError('outLeft and outRight must be different arrays');
  each(g, dim, weight, (p0, p1, r0, r1, k) => {
    const pt = coordinate(p0, p1, r0, r1, t, 0);
    const dt = coordinate(p0, p1, r0, r1, t, 1);
    put(left, dim, k, p0, pt, t * r0, t * dt);
    put(right, dim, k, pt, p1, (1 - t) * dt, (1 - t) * r1);
  });
  return [finish(left, g, 'splitSegment'), finish(right, g, 'splitSegment')];
}

/**
 * The piece over [t0, t1] reparameterised to [0, 1]: [P(t0), P(t1), h·P′(t0), h·P′(t1)] with h = t1 − t0.
 * @param t0 @param t1 any finite values: t1 < t0 gives the reversed piece, t0 = t1 a point (zero tangents), values
 * outside [0, 1] an extrapolation. Accuracy: pointwise ~1e-15·max|g|.
 * @see docs/formulas.md F3 (kurbo `subsegment`).
 * @example subsegment([0, 1, 0, 3], 1, 0, 0.5); // [0, 0.125, 0, 0.375]
 */
export function subsegment(
  g: Geometry,
  dim: number,
  t0: number,
  t1: number,
  out?: Float64Array,
  weight = 1,
): Float64Array {
  dim = setup(g, dim, weight);
  finiteNumber(t0, 't0');
  finiteNumber(t1, 't1');
  const o = exactOutVector(out, 4 * dim);
  const h = t1 - t0;
  each(g, dim, weight, (p0, p1, r0, r1, k) => {
    const at = (t: number, n: number) => coordinate(p0, p1, r0, r1, t, n);
    put(o, dim, k, at(t0, 0), at(t1, 0), h * at(t0, 1), h * at(t1, 1));
  });
  return finish(o, g, 'subsegment');
}

/**
 * The same curve traversed backwards, Q(t) = P(1 − t): [P1, P0, −wR1, −wR0]. Exact (only sign changes when w = 1).
 * @example reverseSegment([0, 1, 0, 3], 1); // [1, 0, -3, -0]
 */
export function reverseSegment(g: Geometry, dim: number, out?: Float64Array, weight = 1): Float64Array {
  dim = setup(g, dim, weight);
  const o = exactOutVector(out, 4 * dim);
  each(g, dim, weight, (p0, p1, r0, r1, k) => put(o, dim, k, p1, p0, -r1, -r0));
  return finish(o, g, 'reverseSegment');
}

/**
 * Exact cubic Bézier control points of the segment: B0 = P0, B1 = P0 + wR0/3, B2 = P1 − wR1/3, B3 = P1.
 * Accuracy: 2 roundings per coordinate. Output is flat [B0, B1, B2, B3], 4·dim numbers.
 * @see docs/formulas.md F2.
 * @example hermiteToBezier([0, 1, 3, 3], 1); // [0, 1, 0, 1]
 */
export function hermiteToBezier(g: Geometry, dim: number, out?: Float64Array, weight = 1): Float64Array {
  dim = setup(g, dim, weight);
  const o = exactOutVector(out, 4 * dim);
  each(g, dim, weight, (p0, p1, r0, r1, k) => put(o, dim, k, p0, p0 + r0 / 3, p1 - r1 / 3, p1));
  return finish(o, g, 'hermiteToBezier');
}

/**
 * Hermite geometry of a cubic Bézier [B0, B1, B2, B3]: P0 = B0, P1 = B3, R0 = 3(B1 − B0), R1 = 3(B3 − B2).
 * Accuracy: 2 roundings; the round trip with {@link hermiteToBezier} is exact to ~4ε·max|g|.
 * @see docs/formulas.md F2.
 * @example bezierToHermite([0, 1, 0, 1], 1); // [0, 1, 3, 3]
 */
export function bezierToHermite(b: Geometry, dim: number, out?: Float64Array): Float64Array {
  dim = checkDimension(dim, 'dim');
  checkFlat(b, 4, dim, 'b');
  const o = exactOutVector(out, 4 * dim);
  each(b, dim, 1, (b0, b1, b2, b3, k) => put(o, dim, k, b0, b3, 3 * (b1 - b0), 3 * (b3 - b2)));
  return finish(o, b, 'bezierToHermite', 'b');
}

/** The result of {@link segmentToQuadratics}. */
export interface QuadraticApproximation {
  /** Number of quadratic pieces n ≥ 1; piece i covers t ∈ [i/n, (i+1)/n]. */
  readonly count: number;
  /** Flat [Q0, Q1, Q2] per piece: piece i, control j, coordinate k at `(3i + j)·dim + k`. */
  readonly quads: Float64Array;
  /** Exact max parametric distance max_s |C((i+s)/n) − Q_i(s)| over all pieces: √3/36·|d3|/n³ ≤ tolerance. */
  readonly bound: number;
}

/**
 * How many quadratic pieces {@link segmentToQuadratics} uses, and its error bound, without building them:
 * n = max(1, ⌈(|d3|²/(432·tolerance²))^(1/6)⌉), bound = √3/36·|d3|/n³, d3 = B3 − 3B2 + 3B1 − B0 = 2(P0 − P1) + w(R0 + R1).
 * @see docs/formulas.md F18 (kurbo `CubicBez::to_quads`).
 * @example segmentQuadraticCount([0, 1, 0, 3], 1, 0.01).count; // 2
 */
export function segmentQuadraticCount(
  g: Geometry,
  dim: number,
  tolerance: number,
  weight = 1,
): Pick<QuadraticApproximation, 'count' | 'bound'> {
  dim = setup(g, dim, weight, true);
  const tol = finiteNumber(tolerance, 'tolerance');
  if (!(tol > 0)) throw new RangeError(`tolerance must be > 0, got ${describe(tol)}`);
  const d3 = new Float64Array(dim);
  each(g, dim, weight, (p0, p1, r0, r1, k) => {
    d3[k] = 2 * (p0 - p1) + (r0 + r1);
  });
  const m = d3.reduce((acc, v) => Math.max(acc, Math.abs(v)), 0);
  const e1 = m === 0 ? 0 : SQRT3_OVER_36 * m * Math.sqrt(d3.reduce((acc, v) => acc + (v / m) ** 2, 0)); // one quad
  // n³ ≥ e1/tol ⇔ n ≥ (|d3|²/(432·tol²))^(1/6), kurbo `to_quads`; the loops absorb cbrt rounding (n is minimal).
  let count = Math.max(1, Math.ceil(Math.cbrt(e1 / tol)));
  if (!(count <= MAX_QUADRATICS)) {
    throw new RangeError(`tolerance = ${describe(tol)} needs more than MAX_QUADRATICS = ${MAX_QUADRATICS} pieces`);
  }
  while (e1 / (count * count * count) > tol) count++;
  while (count > 1 && e1 / (count - 1) ** 3 <= tol) count--;
  return { count, bound: e1 / (count * count * count) };
}

/**
 * Approximates the segment by n quadratic Béziers, uniformly split in t (docs/formulas.md F18, kurbo `to_quads`). Piece i
 * over [t_i, t_{i+1}], h = 1/n: Q0 = P(t_i), Q2 = P(t_{i+1}), Q1 = (Q0 + Q2)/2 + h·(P′(t_i) − P′(t_{i+1}))/4, which is
 * the cubic piece's (3(C1 + C2) − (C0 + C3))/4. The pieces join in position (G0) but not in tangent.
 * The difference cubic − quadratic is d3_piece·s(1−s)(1−2s)/2 with d3_piece = d3/n³, so `bound` = √3/36·|d3|/n³
 * is attained at s = ½ ± √3/6 of every piece: exact in exact arithmetic, plus rounding ≲ 8ε·max|g|.
 * @param tolerance max parametric distance, in the units of the coordinates, > 0.
 * @param out optional buffer of length ≥ 3·count·dim; `quads` is then a view of its start.
 * Degenerate input: a cubic that is really a quadratic (d3 = 0) gives count 1, bound 0 and the exact quadratic.
 * @throws RangeError for tolerance ≤ 0 or non-finite, a too-small `out` (TypeError if not a Float64Array), or more
 * than {@link MAX_QUADRATICS} pieces.
 * @example segmentToQuadratics([0, 0, 1, 1, 1, 0, 1, 2], 2, 0.1); // { count: 1, quads: [0,0, 0.5,0, 1,1], bound: 0 }
 */
export function segmentToQuadratics(
  g: Geometry,
  dim: number,
  tolerance: number,
  out?: Float64Array,
  weight = 1,
): QuadraticApproximation {
  const { count, bound } = segmentQuadraticCount(g, dim, tolerance, weight);
  const need = 3 * count * dim;
  if (out !== undefined && !(out instanceof Float64Array)) {
    throw new TypeError(`out must be a Float64Array, got ${describe(out)}`);
  }
  if (out !== undefined && out.length < need) {
    throw new RangeError(
      `out must be a Float64Array of length ≥ 3·count·dim = ${need}, got one of length ${out.length}`,
    );
  }
  const quads = out === undefined ? new Float64Array(need) : out.subarray(0, need);
  const h = 1 / count;
  each(g, dim, weight, (p0, p1, r0, r1, k) => {
    let pa = p0;
    let da = r0;
    for (let i = 0; i < count; i++) {
      const t = (i + 1) / count;
      const pb = coordinate(p0, p1, r0, r1, t, 0);
      const db = coordinate(p0, p1, r0, r1, t, 1);
      quads[3 * i * dim + k] = pa;
      quads[(3 * i + 1) * dim + k] = 0.5 * (pa + pb) + 0.25 * h * (da - db);
      quads[(3 * i + 2) * dim + k] = pb;
      pa = pb;
      da = db;
    }
  });
  return { count, quads: finish(quads, g, 'segmentToQuadratics'), bound };
}
