/**
 * `HermiteSpline`: an immutable piecewise cubic Hermite curve in any dimension, the facade over
 * {@link SplineData}. Segment i spans [u_i, u_{i+1}] and is the TechNote's Hermite segment with
 * P0 = p_i, P1 = p_{i+1}, R0 = h_i·out_i, R1 = h_i·in_{i+1} (eq. [4]).
 * @module
 */

import { flatten } from './approximate/flatten.ts';
import { nextIndex } from './base/cyclic.ts';
import {
  arrayLike,
  checkOrder,
  describe,
  finiteEntries,
  finiteNumber,
  oneOf,
  outVector,
  readVector,
  sampleCount,
} from './base/validate.ts';
import { CONTINUITIES, type Continuity, checkJoinIndex, classifyJoin, enforceJoin } from './core/continuity.ts';
import { drawTo, type PathSink, type PolylineSink } from './core/path-sink.ts';
import {
  createSplineData,
  evaluate,
  type Location,
  locate,
  type SplineData,
  sampleAt,
  sampleUniform,
  segmentBezier,
  segmentCountOf,
} from './core/spline-data.ts';
import { extractPiece, insertKnotData, reverseData } from './core/spline-edit.ts';
import { readSplineData } from './core/spline-functions.ts';
import { attachSplineData, type SplineHandle } from './core/spline-handle.ts';
import { type JoinOptions, joinData, splitAtKnotData, toLineData } from './core/spline-join.ts';
import {
  checkFinite,
  checkSplineData,
  type HermiteSplineOptions,
  splineDataFromOptions,
} from './core/spline-options.ts';
import { HermiteSegment } from './hermite-segment.ts';
import { type SplineJSON, splineOptionsFromJSON, splineToJSON } from './io/json.ts';
import { parseSVGPathData, type SVGParseOptions } from './io/svg-parse.ts';
import { type SVGPathOptions, toSVGPath } from './io/svg-write.ts';
import {
  splineLength,
  lengthAt as splineLengthAt,
  parameterAtLength as splineParameterAtLength,
  pointAtLength as splinePointAtLength,
  sampleByLength as splineSampleByLength,
} from './measure/arc-length.ts';
import { parametersAtLengths as splineParametersAtLengths } from './measure/arc-length-batch.ts';
import { type Bounds, type Extrema, bounds as splineBounds, extrema as splineExtrema } from './measure/bounds.ts';
import {
  curvature as splineCurvature,
  curvatures as splineCurvatures,
  inflections as splineInflections,
} from './measure/curvature.ts';
import type { Intersection } from './measure/intersect-results.ts';
import { type SplitPieces, splitAtIntersectionsData } from './measure/intersect-split.ts';
import {
  type NearestResult,
  distance as splineDistance,
  nearest as splineNearest,
  nearestSegment as splineNearestSegment,
} from './measure/nearest.ts';
import { type IntersectionOptions, intersections as splineIntersections } from './measure/spline-intersections.ts';
import { type InterpolateOptions, interpolateData } from './tangents/interpolate.ts';

export type { HermiteSplineOptions } from './core/spline-options.ts';

/** Which tangent of a knot to change: the incoming one, the outgoing one, or both. */
export type TangentSide = 'in' | 'out' | 'both';

/** Module-private key for wrapping validated data without copying or re-checking. */
const DATA: unique symbol = Symbol('SplineData');

let readData: (spline: HermiteSpline) => SplineData;

/**
 * A piecewise cubic Hermite spline: points p_i at knots u_i with incoming and outgoing tangents dP/du.
 * Immutable: every `with…` method returns a new spline. Values come back as `Float64Array`s.
 *
 * @example
 * ```ts
 * const s = HermiteSpline.interpolate([[0, 0], [1, 2], [3, 1]], { method: 'catmull-rom', alpha: 0.5 });
 * s.point(s.domain[1] / 2); // Float64Array [x, y]
 * ```
 */
export class HermiteSpline {
  readonly #data: SplineData;

  static {
    readData = (spline) => spline.#data;
  }

  /**
   * Builds a spline from points and explicit tangents dP/du.
   * @throws TypeError / RangeError naming the argument, the index and the value (docs/design.md §5): a non-finite
   *   coordinate, mixed dimensions, fewer than 2 points, knots not strictly increasing, wrong counts.
   * @example
   * ```ts
   * const line = new HermiteSpline({ points: [[0, 0], [2, 0]], tangents: [[2, 0], [2, 0]] });
   * line.point(0.5); // Float64Array [1, 0]
   * ```
   */
  constructor(options: HermiteSplineOptions) {
    const wrapped = (options as { [DATA]?: SplineData } | null)?.[DATA];
    this.#data = wrapped ?? splineDataFromOptions(options);
    attachSplineData(this, this.#data);
  }

  /**
   * @internal Wraps spline data, checking its shape, its knots and its coefficients (`checkSplineData`; O(n)), so that
   * malformed data is a TypeError naming the field rather than an engine error later.
   */
  static fromData(data: SplineData): HermiteSpline {
    return new HermiteSpline({ [DATA]: checkSplineData(data) } as unknown as HermiteSplineOptions);
  }

  /**
   * The `HermiteSpline` of a spline value: the light value of the free function `interpolate` becomes the class on
   * the same data (not copied, not checked again); a `HermiteSpline` is returned as it is.
   * @throws TypeError naming `spline` when it is neither.
   * @example
   * ```ts
   * const s = HermiteSpline.from(interpolate([[0, 0], [1, 2], [3, 1]]));
   * s.toSVGPath(); // every method, as on HermiteSpline.interpolate's result
   * ```
   */
  static from(spline: SplineHandle): HermiteSpline {
    return spline instanceof HermiteSpline ? spline : HermiteSpline.fromData(readSplineData(spline));
  }

  static #wrap(data: SplineData): HermiteSpline {
    return new HermiteSpline({ [DATA]: checkFinite(data) } as unknown as HermiteSplineOptions);
  }

  /** A copy of this spline's data with new tangents (points, knots and closure kept). */
  #withTangents(inTangents: Float64Array, outTangents: Float64Array): HermiteSpline {
    const d = this.#data;
    return HermiteSpline.#wrap(createSplineData(d.dimension, d.closed, d.knots, d.points, inTangents, outTangents));
  }

  /**
   * Interpolates the points with tangents chosen by a rule (docs/design.md §4, docs/formulas.md F5–F14): `'catmull-rom'`
   * (default), `'cardinal'`, `'kochanek-bartels'`, `'natural'`, `'monotone'`, `'akima'`, `'makima'` or
   * `'finite-difference'`. The spline passes through every point. Rules other than natural are local: moving one
   * point changes at most the neighbouring segments.
   * @throws TypeError / RangeError for bad points or options, naming the option, the index and the value.
   * @example
   * ```ts
   * const c2 = HermiteSpline.interpolate([[0], [1], [0], [2]], { method: 'natural', knots: [0, 1, 3, 4] });
   * c2.continuityAt(1); // 'C2'
   * ```
   */
  static interpolate(points: ArrayLike<ArrayLike<number>>, options: InterpolateOptions = {}): HermiteSpline {
    const r = interpolateData(points, options);
    const { inTangents, outTangents } = r.tangents;
    return HermiteSpline.#wrap(
      checkFinite(createSplineData(r.dimension, r.closed, r.knots, r.points, inTangents, outTangents)),
    );
  }

  /** Coordinates per point (1 for a function graph, 2 for the plane, 3 for space, any n ≥ 1). */
  get dimension(): number {
    return this.#data.dimension;
  }

  /** Whether the last segment joins the last point back to the first. */
  get closed(): boolean {
    return this.#data.closed;
  }

  /** Number of points n (and of knots with a point; a closed spline has one knot more). */
  get pointCount(): number {
    return this.#data.count;
  }

  /** Number of cubic segments: n − 1 when open, n when closed. */
  get segmentCount(): number {
    return segmentCountOf(this.#data);
  }

  /** A copy of the knots u_0 < u_1 < … (n values open, n + 1 closed). */
  get knots(): Float64Array {
    return this.#data.knots.slice();
  }

  /** The parameter range [u_0, u_N]. */
  get domain(): readonly [number, number] {
    const k = this.#data.knots;
    return [k[0]!, k[k.length - 1]!];
  }

  #index(i: unknown, name = 'i'): number {
    const n = this.#data.count;
    if (typeof i !== 'number' || !Number.isInteger(i) || i < 0 || i >= n) {
      throw new RangeError(`${name} must be an integer point index in [0, ${n - 1}], got ${describe(i)}`);
    }
    return i;
  }

  #copy(source: Float64Array, i: number, out?: Float64Array): Float64Array {
    const d = this.#data.dimension;
    const o = outVector(out, d);
    for (let k = 0; k < d; k++) o[k] = source[i * d + k]!;
    return o;
  }

  /** The point p_i, i ∈ [0, n − 1]. */
  knotPoint(i: number, out?: Float64Array): Float64Array {
    return this.#copy(this.#data.points, this.#index(i), out);
  }

  /** The incoming tangent dP/du at knot i (the end of segment i − 1; unused at knot 0 of an open spline). */
  inTangent(i: number, out?: Float64Array): Float64Array {
    return this.#copy(this.#data.inTangents, this.#index(i), out);
  }

  /** The outgoing tangent dP/du at knot i (the start of segment i; unused at the last knot of an open spline). */
  outTangent(i: number, out?: Float64Array): Float64Array {
    return this.#copy(this.#data.outTangents, this.#index(i), out);
  }

  /**
   * The point at spline parameter u. At an interior knot the segment starting there is used; outside the domain an
   * open spline extrapolates its end segment and a closed one wraps. Cost O(log n) for the segment search plus
   * three multiply-adds per coordinate (nested multiplication). Exact up to rounding (a few ulps).
   */
  point(u: number, out?: Float64Array): Float64Array {
    return evaluate(this.#data, finiteNumber(u, 'u'), 0, outVector(out, this.#data.dimension));
  }

  /**
   * The `order`-th derivative d^k P/du^k at u (not normalized). Order 0 is the point; orders above 3 are zero.
   * Side conventions as {@link point}: at an interior knot, the right-hand (starting) segment.
   */
  derivative(u: number, order = 1, out?: Float64Array): Float64Array {
    return evaluate(this.#data, finiteNumber(u, 'u'), checkOrder(order), outVector(out, this.#data.dimension));
  }

  /**
   * `count` ∈ [2, `MAX_SAMPLES`] points evenly spaced in u over the domain, both ends included, as a flat `Float64Array`
   * `[x0, y0, …, x1, y1, …]`, at u_j = u_0 + j·Δ with Δ = (u_N − u_0)/(count − 1), and exactly u_N for the last, each
   * bit-identical to `point(u_j)`. Per-segment power coefficients are precomputed, so this allocates nothing per point
   * and costs O(count + segments).
   */
  sample(count: number, out?: Float64Array): Float64Array {
    return sampleUniform(this.#data, sampleCount(count), outVector(out, count * this.#data.dimension));
  }

  /** The points (or `order`-th derivatives) at each parameter of `us`, flat, O(log n) each. */
  sampleAt(us: ArrayLike<number>, out?: Float64Array, order = 0): Float64Array {
    const list = arrayLike(us, 'us') as ArrayLike<number>;
    finiteEntries(list, 'us');
    return sampleAt(this.#data, list, checkOrder(order), outVector(out, list.length * this.#data.dimension));
  }

  /** The segment of u and the local t ∈ [0, 1] (outside when an open spline extrapolates), by binary search. */
  locate(u: number): Location {
    return locate(this.#data, finiteNumber(u, 'u'));
  }

  /**
   * Segment i as exact cubic Bézier control points [B0, B1, B2, B3], flat `4·dimension`:
   * B1 = P0 + R0/3, B2 = P1 − R1/3 with R0 = h·out_i, R1 = h·in_{i+1} (docs/formulas.md F2).
   */
  segmentBezier(i: number, out?: Float64Array): Float64Array {
    const data = this.#data;
    const segments = segmentCountOf(data);
    if (typeof i !== 'number' || !Number.isInteger(i) || i < 0 || i >= segments) {
      throw new RangeError(`i must be an integer segment index in [0, ${segments - 1}], got ${describe(i)}`);
    }
    return segmentBezier(data, i, outVector(out, 4 * data.dimension));
  }

  /**
   * Segment i as a {@link HermiteSegment} in local t ∈ [0, 1]: P0 = p_i, P1 = p_{i+1}, R0 = h_i·out_i,
   * R1 = h_i·in_{i+1} (TechNote eq. [4]), so `segment(i).point(t)` equals `point(u_i + t·h_i)`.
   */
  segment(i: number): HermiteSegment {
    const data = this.#data;
    const segments = segmentCountOf(data);
    if (typeof i !== 'number' || !Number.isInteger(i) || i < 0 || i >= segments) {
      throw new RangeError(`i must be an integer segment index in [0, ${segments - 1}], got ${describe(i)}`);
    }
    const { dimension: d, points, inTangents, outTangents, knots } = data;
    const next = nextIndex(i, data.count);
    const h = knots[i + 1]! - knots[i]!;
    const scaled = (v: Float64Array, j: number) => Array.from(v.subarray(j * d, j * d + d), (x) => h * x);
    return new HermiteSegment({
      p0: points.subarray(i * d, i * d + d),
      p1: points.subarray(next * d, next * d + d),
      r0: scaled(outTangents, i),
      r1: scaled(inTangents, next),
    });
  }

  /**
   * The continuity class of the join at knot i: `'C2' | 'C1' | 'G1' | 'G0'` (strongest that holds). Joins are the
   * interior knots of an open spline and every knot of a closed one. `tolerance` is relative (default 1e-9).
   */
  continuityAt(i: number, tolerance?: number): Continuity {
    const tol = tolerance === undefined ? undefined : finiteNumber(tolerance, 'tolerance');
    if (tol !== undefined && tol < 0) throw new RangeError(`tolerance must be ≥ 0, got ${tol}`);
    return classifyJoin(this.#data, checkJoinIndex(this.#data, i), tol);
  }

  /**
   * A new spline with the join at knot i raised to `kind`: G1 aligns the in-tangent with the out-tangent keeping both
   * lengths (the TechNote's α); C1 sets in = out; C2 re-solves the knot's tangent from its neighbours so the second
   * derivatives match. G0 returns an equal spline.
   */
  withContinuity(i: number, kind: Continuity): HermiteSpline {
    const index = checkJoinIndex(this.#data, i);
    const { inTangents, outTangents } = enforceJoin(this.#data, index, oneOf(kind, 'kind', CONTINUITIES));
    return this.#withTangents(inTangents, outTangents);
  }

  #interior(u: unknown, name = 'u'): number {
    const x = finiteNumber(u, name);
    const [u0, uN] = this.domain;
    if (!(x > u0 && x < uN))
      throw new RangeError(`${name} must lie strictly inside the domain (${u0}, ${uN}), got ${x}`);
    return x;
  }

  /**
   * A new spline with a knot inserted at u ∈ (u_0, u_N): the point P(u) with both tangents P′(u). The shape is
   * unchanged (each half is the same cubic in u), to rounding: a few ulps of the coordinates. A u that is already a
   * knot returns an equal spline.
   */
  insertKnot(u: number): HermiteSpline {
    return HermiteSpline.#wrap(insertKnotData(this.#data, this.#interior(u)));
  }

  /**
   * The open piece over [u0, u1] ⊆ [u_0, u_N], u0 < u1, as a new spline on those same parameters (its knots are u0,
   * the original knots strictly between, and u1). On a closed spline the piece follows the curve from u0 to u1
   * without wrapping.
   */
  subspline(u0: number, u1: number): HermiteSpline {
    const a = finiteNumber(u0, 'u0');
    const b = finiteNumber(u1, 'u1');
    const [lo, hi] = this.domain;
    if (!(a >= lo && b <= hi && a < b)) {
      throw new RangeError(`subspline needs ${lo} ≤ u0 < u1 ≤ ${hi}, got u0 = ${a}, u1 = ${b}`);
    }
    return HermiteSpline.#wrap(extractPiece(this.#data, a, b));
  }

  /**
   * The two open pieces [u_0, u] and [u, u_N], u strictly inside the domain; together they trace this curve exactly.
   * A closed spline is cut at u and at its seam u_0 = u_N.
   */
  split(u: number): [HermiteSpline, HermiteSpline] {
    const x = this.#interior(u);
    const [u0, uN] = this.domain;
    return [HermiteSpline.#wrap(extractPiece(this.#data, u0, x)), HermiteSpline.#wrap(extractPiece(this.#data, x, uN))];
  }

  /**
   * The same curve traced backwards over the same domain: `reverse().point(u_0 + u_N − u)` equals `point(u)`.
   * Tangents swap sides and change sign, so every join keeps its continuity class.
   */
  reverse(): HermiteSpline {
    return HermiteSpline.#wrap(reverseData(this.#data));
  }

  /**
   * Splits at knot i, exactly (the pieces are copies of the segments, `splitAtKnotData` in core/spline-join.ts): an
   * open spline at an interior knot gives its two pieces; a closed spline gives one open spline from point i once
   * around back to point i.
   * @throws RangeError naming `i` for a non-index or an end knot of an open spline.
   * @example
   * ```ts
   * const [left, right] = HermiteSpline.interpolate([[0, 0], [1, 1], [2, 0]]).splitAtKnot(1);
   * ```
   */
  splitAtKnot(i: number): HermiteSpline[] {
    return splitAtKnotData(this.#data, i).map((d) => HermiteSpline.#wrap(d));
  }

  /**
   * This open spline's end joined to the start of open spline `next` (same dimension), or, with `next === this`,
   * to its own start (closing it): equal points merge into one knot, different ones are bridged by a straight
   * segment (`connection: 'line'`, default) or merged at their midpoint (`'merge'`); the join is then raised to
   * `options.continuity` (default `'G0'`). See `joinData` in core/spline-join.ts.
   * @throws RangeError for a closed spline, mixed dimensions or an unknown option; TypeError when `next` is not a
   *   HermiteSpline.
   * @example
   * ```ts
   * a.join(b, { continuity: 'G1' }); // one spline, smooth where a ended
   * a.join(a); // closed
   * ```
   */
  join(next: HermiteSpline, options?: JoinOptions): HermiteSpline {
    return HermiteSpline.#wrap(joinData(this.#data, readSpline(next, 'next'), options));
  }

  /**
   * Segment i made straight: tangents along the chord at both ends, R0 = R1 = P1 − P0 in its local form (the
   * Hermite form of the line at uniform speed). The end points and every other segment stay.
   * @throws RangeError naming `segment` for a non-index.
   * @example
   * ```ts
   * spline.toLine(0).segmentBezier(0); // P0, P0 + (P1 − P0)/3, P1 − (P1 − P0)/3, P1
   * ```
   */
  toLine(segment: number): HermiteSpline {
    return HermiteSpline.#wrap(toLineData(this.#data, segment));
  }

  /**
   * The arc length s of the whole curve, within `accuracy` (absolute, length units; default `DEFAULT_ACCURACY`,
   * honoured down to ~1e-12 relative). Per segment: adaptive Gauss–Legendre (orders 4–24) with an a-priori error bound
   * from the analyticity of |P′| (Trefethen, ATAP Thm 19.3), after splitting at sharp speed minima so cusps converge.
   * The cumulative table is memoized on this immutable spline.
   */
  length(accuracy?: number): number {
    return splineLength(this.#data, accuracy);
  }

  /** The arc length from u_0 to u (clamped to the domain; a closed spline does not wrap), within `accuracy`. */
  lengthAt(u: number, accuracy?: number): number {
    return splineLengthAt(this.#data, u, accuracy);
  }

  /**
   * The parameter u whose arc length from u_0 is s (clamped to [0, length]): safeguarded Newton on s(u) − s with
   * bisection inside the segment's bracket; |lengthAt(u) − s| ≤ accuracy.
   */
  parameterAtLength(s: number, accuracy?: number): number {
    return splineParameterAtLength(this.#data, s, accuracy);
  }

  /**
   * The parameters u_j at many arc lengths s_j = lengths[j] (non-decreasing, finite; each clamped to [0, length]),
   * with |lengthAt(u_j) − s_j| ≤ accuracy for every j, as {@link parameterAtLength} gives them, in one monotone pass
   * over the segments with warm-started Newton: O(count + segments), no allocation per target.
   * Degenerate input: s_j ≤ 0 gives u_0 and s_j ≥ length gives u_N exactly; on a zero-length stretch some u in it.
   * @param lengths arc lengths, length units, non-decreasing.
   * @param out Float64Array of length ≥ lengths.length, written and returned; a new one when omitted.
   * @param accuracy absolute bound in arc length per target (default `DEFAULT_ACCURACY`).
   * @throws RangeError naming `lengths[i]` and its value if it is not finite or decreases; TypeError naming `out`.
   * @example
   * ```ts
   * const L = spline.length();
   * spline.parametersAtLengths([0, L / 3, (2 * L) / 3, L]); // three equal arcs
   * ```
   */
  parametersAtLengths(lengths: ArrayLike<number>, out?: Float64Array, accuracy?: number): Float64Array {
    return splineParametersAtLengths(this.#data, lengths, out, accuracy);
  }

  /** The point at arc length s from the start: `point(parameterAtLength(s))`. */
  pointAtLength(s: number, out?: Float64Array, accuracy?: number): Float64Array {
    const d = this.#data.dimension;
    return splinePointAtLength(this.#data, s, outVector(out, d), accuracy);
  }

  /**
   * `count` ∈ [2, `MAX_SAMPLES`] points evenly spaced in arc length, both ends included, as a flat `Float64Array`; each spacing is
   * L/(count − 1) within 2·accuracy. Walks the segments in order with warm-started Newton: O(count + segments).
   */
  sampleByLength(count: number, out?: Float64Array, accuracy?: number): Float64Array {
    sampleCount(count);
    return splineSampleByLength(this.#data, count, outVector(out, count * this.#data.dimension), accuracy);
  }

  /**
   * The exact nearest point of the curve to `q` (same dimension): `{ u, point, distance, segment, t }`. On each
   * candidate segment all roots in [0, 1] of the quintic (P(t) − q)·P′(t) are found, polished by Newton, and compared
   * with the end points; segments are culled by a bounding-box tree built once per spline, so a query costs far less
   * than O(segments). Accuracy: within a few ulps of the segment scale (≤ 1e-12 on unit-scale data). No
   * extrapolation: u ∈ [u_0, u_N].
   */
  nearest(q: ArrayLike<number>, out?: NearestResult): NearestResult {
    return splineNearest(this.#data, q, out);
  }

  /**
   * Every intersection with `other`, or the self-intersections when it is omitted, each once, sorted by ua
   * (`intersections(this, other, options)`: crossings, touches and overlap ends, within `options.accuracy`).
   */
  intersections(other?: HermiteSpline, options?: IntersectionOptions): Intersection[] {
    return splineIntersections(this, other, options);
  }

  /** The index of the segment that holds the nearest point to `q` (see {@link nearest}). */
  nearestSegment(q: ArrayLike<number>): number {
    return splineNearestSegment(this.#data, q);
  }

  /** The distance from `q` to the curve, exact as {@link nearest}. */
  distance(q: ArrayLike<number>): number {
    return splineDistance(this.#data, q);
  }

  /**
   * The exact axis-aligned bounds `{ min, max }` of the curve over its domain: the end points plus, per segment and
   * coordinate, the values at the roots in (0, 1) of the derivative (a quadratic). Accurate to a few ulps.
   */
  bounds(): Bounds {
    return splineBounds(this.#data);
  }

  /** The parameters u where some coordinate's derivative vanishes inside a segment: `{ u, axis }`, sorted by u. */
  extrema(): Extrema {
    return splineExtrema(this.#data);
  }

  /**
   * Curvature at u: signed in 2D, κ = (x′y″ − y′x″)/|P′|³ (positive turning counter-clockwise with y up); the
   * magnitude |P″⊥|/|P′|² in higher dimensions; 0 in 1D. At zero speed: 0 where the curve is locally straight, +∞ at a
   * true cusp — never NaN.
   */
  curvature(u: number): number {
    return splineCurvature(this.#data, u);
  }

  /**
   * The curvature at each parameter of `us`: `out[j]` is {@link curvature}`(us[j])` bit for bit, with the same
   * conventions (signed in 2D, magnitude in nD, 0 in 1D; 0 or +∞ at zero speed, never NaN; at an interior knot the
   * segment that starts there). Each knot search starts from the previous parameter's segment, so sorted `us` cost
   * O(count + segments) with no binary search per point; unsorted ones fall back to binary search.
   * @param us spline parameters, finite numbers.
   * @param out Float64Array of length ≥ us.length, written and returned; a new one when omitted.
   * @throws TypeError / RangeError naming `us[j]` and its value; TypeError naming `out`.
   * @example
   * ```ts
   * const parabola = new HermiteSpline({ points: [[0, 0], [1, 1]], tangents: [[1, 0], [1, 2]] });
   * parabola.curvatures([0, 0.5, 1]); // [2, 0.7071…, 0.1788…]
   * ```
   */
  curvatures(us: ArrayLike<number>, out?: Float64Array): Float64Array {
    return splineCurvatures(this.#data, us, out);
  }

  /** The parameters where a 2D curve's curvature changes sign inside a segment. @throws RangeError if not 2D. */
  inflections(): Float64Array {
    return splineInflections(this.#data);
  }

  /**
   * Draws the exact curve into a Canvas-2D-style sink (2D splines): `moveTo`, one `bezierCurveTo` per segment with
   * B1 = P0 + h·out/3, B2 = P1 − h·in/3 (docs/formulas.md F2), and `closePath` when closed. A `CanvasRenderingContext2D`
   * is a sink. @throws RangeError if the dimension is not 2.
   */
  drawTo(sink: PathSink): void {
    drawTo(this.#data, sink);
  }

  /**
   * Emits a polyline (moveTo, lineTo…, closePath) whose Hausdorff distance to the curve is ≤ `tolerance`
   * (length units, > 0; `DEFAULT_TOLERANCE` = 0.25 suits pixels). Points scale as tolerance^(−1/2). 2D only.
   * @returns the number of vertices emitted.
   */
  flatten(tolerance: number, sink: PolylineSink): number {
    return flatten(this.#data, tolerance, sink);
  }

  /**
   * Exact SVG path data `M x y C … [Z]` for a 2D spline, one cubic per segment. `digits` limits the fractional
   * digits (default: the shortest decimal that reads back to the same double). `fromSVGPath` of it gives the points
   * exactly and the controls within a few ulps, not bit for bit (docs/formulas.md F23).
   */
  toSVGPath(options?: SVGPathOptions): string {
    return toSVGPath(this.#data, options);
  }

  /**
   * The versioned, lossless JSON form: `{ format: 'hermite-spline', version: 1, dimension, closed, knots, points,
   * tangents }` (or `inTangents` and `outTangents` when some join is broken). Every double round-trips exactly
   * (except −0, which JSON writes as 0).
   */
  toJSON(): SplineJSON {
    return splineToJSON(this.#data);
  }

  /**
   * Reads the JSON form of {@link toJSON}, as an object or a JSON string, with strict validation: unknown keys,
   * `__proto__`, unknown formats and versions are rejected, and errors name the JSON path of the first problem,
   * e.g. `points[5][1] must be a finite number, got "x"`.
   */
  static fromJSON(json: unknown): HermiteSpline {
    return new HermiteSpline(splineOptionsFromJSON(json));
  }

  /** A new spline with knot i's `'in'`, `'out'` or `'both'` tangent set to `vector` (dP/du). */
  withTangent(i: number, side: TangentSide, vector: ArrayLike<number>): HermiteSpline {
    const d = this.#data.dimension;
    const index = this.#index(i);
    const which = oneOf(side, 'side', ['in', 'out', 'both'] as const);
    const v = readVector(vector, 'vector', d);
    const inTangents = this.#data.inTangents.slice();
    const outTangents = this.#data.outTangents.slice();
    if (which !== 'out') inTangents.set(v, index * d);
    if (which !== 'in') outTangents.set(v, index * d);
    return this.#withTangents(inTangents, outTangents);
  }

  /** A new spline with point i moved to `p`; tangents and knots are kept as they are. */
  withPoint(i: number, p: ArrayLike<number>): HermiteSpline {
    const data = this.#data;
    const index = this.#index(i);
    const points = data.points.slice();
    points.set(readVector(p, 'p', data.dimension), index * data.dimension);
    return HermiteSpline.#wrap(
      createSplineData(data.dimension, data.closed, data.knots, points, data.inTangents, data.outTangents),
    );
  }
}

/**
 * The flat data behind a spline, for the library's own modules (measurement, I/O). Not part of the public API:
 * the arrays must not be modified.
 * @internal
 */
export function dataOf(spline: HermiteSpline): SplineData {
  return readData(spline);
}

/** The data of `value`, checked to be a HermiteSpline. @throws TypeError naming `name`. */
function readSpline(value: unknown, name: string): SplineData {
  if (!(value instanceof HermiteSpline)) throw new TypeError(`${name} must be a HermiteSpline, got ${describe(value)}`);
  return readData(value);
}

/**
 * Parses SVG path data into cubic Hermite splines, one per subpath that draws something.
 *
 * Conversion, with the current point P0 and knots 0, 1, 2, … (h = 1, so tangents dP/du are per unit of t):
 * - C/S (S reflects the previous C/S control, else uses P0): exact, R0 = 3(B1 − B0), R1 = 3(B3 − B2) (docs/formulas.md F2);
 * - Q/T (T reflects the previous Q/T control, else uses P0): exact degree elevation, R0 = 2(Q1 − Q0),
 *   R1 = 2(Q2 − Q1);
 * - L/H/V and a closing Z line: exact, a straight segment with R0 = R1 = P1 − P0 (uniform speed);
 * - A: §F.6.5 endpoint → center form, then n equal pieces of angle δ ≤ 90° with handles 4/3·tan(δ/4), n the fewest
 *   with max(rx, ry)·2sin⁶(δ/4)/(27cos²(δ/4)) ≤ tolerance (see svg-arc.ts); a zero radius is a line, equal end
 *   points omit the arc (§F.6.2), negative radii count by absolute value and too-small radii are scaled up (§F.6.6).
 * Each drawn command (each arc piece) is one segment; points carry separate in and out tangents, so corners stay
 * corners (G0 joins). `Z` closes the subpath: a closing line of nonzero length becomes a segment and the spline is
 * `closed: true`; a current point that equals the start (up to the rounding of relative commands, 1e-12 of the
 * subpath's largest coordinate) adds no closing segment, as SVG says; a single segment that returns to its start is
 * split at t = ½ (exactly), since a closed spline has ≥ 2 points. A command after `Z` starts a new subpath at the same start point, as SVG says.
 *
 * Degenerate input: empty or all-whitespace `d` gives `[]`; a subpath that draws nothing (only a moveto, or `M x y Z`)
 * gives no spline; zero-length drawn commands (`L` to the current point) stay, as zero-length segments.
 *
 * Accuracy: every command but A is exact up to the rounding of R = 3(B1 − B0) (two roundings per tangent
 * coordinate); arcs are within `tolerance` (plus rounding) of the true ellipse. Through `toSVGPath` and back, points
 * are exact and each Bézier control within 2⁻⁵³·(|B1| + 3.000001·|B1 − B0|) of the original, under about 7 ulps
 * of max(|B0|, |B1|) and usually 0 or 1 (docs/formulas.md F23): not bit for bit. Cost O(d.length + segments).
 * @throws SyntaxError for malformed path data, with the character offset (0-based, UTF-16) and what was expected:
 *   `fromSVGPath: expected a number at offset 12, found "x"`.
 * @throws RangeError when `d` is longer than {@link MAX_SVG_PATH_LENGTH}, more than {@link MAX_SVG_SEGMENTS} segments
 *   would be built, or a number or resolved coordinate is beyond ±{@link MAX_SVG_COORDINATE} (e.g. `1e999`), with
 *   its offset; TypeError when `d` is not a string; TypeError / RangeError for bad options.
 * @example
 * ```ts
 * const [s] = fromSVGPath('M0 0 C1 1 2 1 3 0 L3 -1 Z');
 * s.closed; // true: 3 points, 3 segments (the curve, the line, the closing line)
 * ```
 */
export function fromSVGPath(d: string, options?: SVGParseOptions): HermiteSpline[] {
  return parseSVGPathData(d, options).map((data) => HermiteSpline.fromData(data));
}

/**
 * Cuts `a` and `b` at every intersection of the two (`intersections(a, b, options)`, overlap ends included) and
 * returns the pieces of each in order along it, with the intersections used; with `b` omitted, `a` is cut at both
 * parameters of each self-intersection. The pieces are open splines on the original parameters (a closed curve's
 * piece across its seam runs on past u_N, shifted by the period) and meet end to start at the cuts; a curve without
 * intersections comes back whole. The first step of boolean operations (docs/formulas.md F22 lists what those still
 * need). @throws as {@link intersections}.
 * @example
 * ```ts
 * const line = HermiteSpline.interpolate([[-2, 0], [2, 0]]);
 * const circle = HermiteSpline.interpolate([[1, 0], [0, 1], [-1, 0], [0, -1]], { closed: true });
 * const { a, b } = splitAtIntersections(line, circle);
 * [a.length, b.length]; // [3, 2]: outside, inside, outside; the upper and the lower arc
 * ```
 */
export function splitAtIntersections(
  a: HermiteSpline,
  b?: HermiteSpline,
  options?: IntersectionOptions,
): SplitPieces<HermiteSpline> {
  const r = splitAtIntersectionsData(a, b, options);
  return { a: r.a.map(HermiteSpline.fromData), b: r.b.map(HermiteSpline.fromData), intersections: r.intersections };
}
