/**
 * `HermiteSegment`: an immutable cubic Hermite segment, the class facade over the functions of `segment.ts`, and
 * over the spline measures of `measure/` for its length, nearest point, bounds and curvature.
 * @module
 */

import { DEFAULT_ACCURACY } from './base/constants.ts';
import { describe, finiteNumber, knownKeys, readVector } from './base/validate.ts';
import { checkDimension, checkFlat } from './core/basis.ts';
import { drawTo as drawSpline, type PathSink } from './core/path-sink.ts';
import {
  bezierToHermite,
  type Geometry,
  hermitePowerCoefficients,
  hermiteToBezier,
  type QuadraticApproximation,
  reverseSegment,
  segmentDerivative,
  segmentPoint,
  segmentToQuadratics,
  splitSegment,
  subsegment,
} from './core/segment.ts';
import { createSplineData, type SplineData } from './core/spline-data.ts';
import { type SVGPathOptions, toSVGPath } from './io/svg-write.ts';
import { lengthAt, parameterAtLength, pointAtLength, splineLength } from './measure/arc-length.ts';
import { parametersAtLengths } from './measure/arc-length-batch.ts';
import { type Bounds, bounds } from './measure/bounds.ts';
import { segmentCurvature } from './measure/curvature.ts';
import { nearest } from './measure/nearest.ts';

/** Constructor input of {@link HermiteSegment}: end points, end tangents (dP/dt) and the optional tangent weight. */
export interface HermiteSegmentInit {
  /** Start point P0, dimension ≥ 1. */
  readonly p0: ArrayLike<number>;
  /** End point P1. */
  readonly p1: ArrayLike<number>;
  /** Start tangent R0 = dP/dt at t = 0. */
  readonly r0: ArrayLike<number>;
  /** End tangent R1 = dP/dt at t = 1. */
  readonly r1: ArrayLike<number>;
  /** Tangent weight w (default 1): the curve uses w·R0 and w·R1. */
  readonly weight?: number;
}

/** The nearest point of a segment to a query: {@link HermiteSegment.nearest}. */
export interface SegmentNearestResult {
  /** Local parameter of the nearest point, t ∈ [0, 1]. */
  t: number;
  /** The nearest point P(t), `dimension` coordinates. */
  point: Float64Array;
  /** |P(t) − q|, in the units of the points. */
  distance: number;
}

/**
 * The segment as the data of a one-segment spline on knots [0, 1], so u = t and dP/du = dP/dt: points P0, P1 and
 * tangents w·R0, w·R1 (the weight baked in; knot interval 1, so the power coefficients are those of
 * `hermitePowerCoefficients`). What every measure of {@link HermiteSegment} runs on, the code of the spline's.
 * @throws RangeError when a weighted tangent or a power coefficient overflows (finite input can, e.g. w·R = 3·1e308).
 */
function segmentData(g: Float64Array, dim: number, weight: number): SplineData {
  const points = g.slice(0, 2 * dim);
  const tangents = new Float64Array(2 * dim);
  for (let j = 0; j < 2 * dim; j++) tangents[j] = weight * g[2 * dim + j]!;
  const data = createSplineData(dim, false, Float64Array.of(0, 1), points, tangents, tangents);
  for (const c of data.coefficients) {
    if (!Number.isFinite(c)) {
      throw new RangeError(
        `the segment overflows: P0, P1, w·R0 and w·R1 give a non-finite coefficient (${c}), too large for doubles`,
      );
    }
  }
  return data;
}

/**
 * An immutable cubic Hermite segment; a thin facade over the functions of this module (see {@link segmentPoint}).
 * P(t) = b1·P0 + b2·P1 + w·(b3·R0 + b4·R1), TechNote eq [4]. Geometry-returning methods bake w into the tangents;
 * `reverse` keeps it. The measures (`length`, `lengthAt`, `parameterAtLength`, `pointAtLength`,
 * `parametersAtLengths`, `nearest`, `bounds`, `curvature`) and the drawing (`drawTo`, `toSVGPath`) are those of
 * `HermiteSpline` on the same curve as a one-segment spline over knots [0, 1] (u = t): the same code, accuracy
 * contracts, conventions and error messages, with the parameter named t.
 * @example
 * const s = new HermiteSegment({ p0: [0, 0], p1: [1, 1], r0: [1, 0], r1: [1, 2] });
 * s.point(0.5); // [0.5, 0.25]
 */
export class HermiteSegment {
  /** Coordinates per point, ≥ 1. */
  readonly dimension: number;
  /** Tangent weight w, finite (the TechNote editor uses 1 to 3). */
  readonly weight: number;
  readonly #g: Float64Array;
  /** The one-segment spline data of the measures, built on first use. */
  #data: SplineData | undefined;

  /** Validates and copies the input. @throws TypeError / RangeError naming e.g. `r1[2]`, `weight` or a key. */
  constructor(init: HermiteSegmentInit) {
    if (typeof init !== 'object' || init === null) {
      throw new TypeError(`init must be an object { p0, p1, r0, r1, weight? }, got ${describe(init)}`);
    }
    knownKeys(init, 'init', ['p0', 'p1', 'r0', 'r1', 'weight']);
    const p0 = readVector(init.p0, 'p0');
    const dim = p0.length;
    const rest = [readVector(init.p1, 'p1', dim), readVector(init.r0, 'r0', dim), readVector(init.r1, 'r1', dim)];
    this.dimension = dim;
    this.weight = init.weight === undefined ? 1 : finiteNumber(init.weight, 'weight');
    this.#g = new Float64Array(4 * dim);
    this.#g.set(p0);
    for (let i = 0; i < 3; i++) this.#g.set(rest[i]!, (i + 1) * dim);
  }

  /** From flat geometry [P0, P1, R0, R1] (4·dim numbers). @example HermiteSegment.fromGeometry([0, 1, 0, 3], 1) */
  static fromGeometry(g: Geometry, dim: number, weight = 1): HermiteSegment {
    dim = checkDimension(dim, 'dim');
    checkFlat(g, 4, dim);
    const part = (i: number) => Array.from({ length: dim }, (_, k) => g[i * dim + k]!);
    return new HermiteSegment({ p0: part(0), p1: part(1), r0: part(2), r1: part(3), weight });
  }

  /** From cubic Bézier points (docs/formulas.md F2, exact): R0 = 3(B1 − B0), R1 = 3(B3 − B2). @example HermiteSegment.fromBezier([0], [1], [0], [1]) */
  static fromBezier(
    b0: ArrayLike<number>,
    b1: ArrayLike<number>,
    b2: ArrayLike<number>,
    b3: ArrayLike<number>,
  ): HermiteSegment {
    const dim = readVector(b0, 'b0').length;
    const b = [b0, b1, b2, b3].map((v, i) => readVector(v, `b${i}`, dim));
    const flat = new Float64Array(4 * dim);
    for (let i = 0; i < 4; i++) flat.set(b[i]!, i * dim);
    return HermiteSegment.fromGeometry(bezierToHermite(flat, dim), dim);
  }

  /** A copy of the flat geometry [P0, P1, R0, R1] (tangents as given, without the weight). */
  get geometry(): Float64Array {
    return this.#g.slice();
  }

  /** P(t), {@link segmentPoint}. */
  point(t: number, out?: Float64Array): Float64Array {
    return segmentPoint(this.#g, this.dimension, t, out, this.weight);
  }

  /** dⁿP/dtⁿ, order 0..3 (default 1), {@link segmentDerivative}. */
  derivative(t: number, order = 1, out?: Float64Array): Float64Array {
    return segmentDerivative(this.#g, this.dimension, t, order, out, this.weight);
  }

  /** Power coefficients, {@link hermitePowerCoefficients}; evaluate repeatedly with basis.ts `powerPoint`. */
  powerCoefficients(out?: Float64Array): Float64Array {
    return hermitePowerCoefficients(this.#g, this.dimension, this.weight, out);
  }

  /** The pieces over [0, t] and [t, 1], weight baked in, {@link splitSegment}. */
  split(t: number): [HermiteSegment, HermiteSegment] {
    const [l, r] = splitSegment(this.#g, this.dimension, t, undefined, undefined, this.weight);
    return [HermiteSegment.fromGeometry(l, this.dimension), HermiteSegment.fromGeometry(r, this.dimension)];
  }

  /** The piece over [t0, t1], weight baked in, {@link subsegment}. */
  subsegment(t0: number, t1: number): HermiteSegment {
    return HermiteSegment.fromGeometry(
      subsegment(this.#g, this.dimension, t0, t1, undefined, this.weight),
      this.dimension,
    );
  }

  /** The reversed segment, same weight, {@link reverseSegment}. */
  reverse(): HermiteSegment {
    return HermiteSegment.fromGeometry(reverseSegment(this.#g, this.dimension), this.dimension, this.weight);
  }

  /** Flat Bézier points [B0, B1, B2, B3], {@link hermiteToBezier}. */
  toBezier(out?: Float64Array): Float64Array {
    return hermiteToBezier(this.#g, this.dimension, out, this.weight);
  }

  /** Quadratic Béziers within `tolerance`, {@link segmentToQuadratics}. */
  toQuadratics(tolerance: number, out?: Float64Array): QuadraticApproximation {
    return segmentToQuadratics(this.#g, this.dimension, tolerance, out, this.weight);
  }

  #measured(): SplineData {
    this.#data ??= segmentData(this.#g, this.dimension, this.weight);
    return this.#data;
  }

  /**
   * The arc length L = ∫₀¹ |P′(t)| dt, P′ = dP/dt of the weighted curve, within `accuracy` (absolute, length units;
   * default `DEFAULT_ACCURACY` = 1e-9, honoured down to the rounding floor ≈ 1e-14·L): `HermiteSpline.length` on
   * the same curve, adaptive Gauss–Legendre with an a-priori error bound (Trefethen, ATAP Thm 19.3), split at sharp
   * speed minima so cusps converge. Memoized per accuracy on this immutable segment.
   * Degenerate input: P0 = P1 with zero tangents (or w = 0 and P0 = P1) gives 0; never NaN.
   * @throws TypeError / RangeError naming `accuracy` unless it is a finite number > 0; RangeError if the weighted
   *   geometry overflows.
   * @example
   * new HermiteSegment({ p0: [0, 0], p1: [3, 4], r0: [3, 4], r1: [3, 4] }).length(); // 5, the chord
   * new HermiteSegment({ p0: [0, 0], p1: [1, 1], r0: [1, 0], r1: [1, 2] }).length(); // 1.4789…, (t, t²)
   */
  length(accuracy: number = DEFAULT_ACCURACY): number {
    return splineLength(this.#measured(), accuracy);
  }

  /**
   * The arc length from t = 0 to t: s(t) = ∫₀ᵗ |P′| dt, t clamped to [0, 1] (no extrapolation), within ¾·accuracy
   * (the memoized table ½, one partial integral ¼; `HermiteSpline.lengthAt`). Exactly 0 at t ≤ 0 and exactly
   * `length(accuracy)` at t ≥ 1; non-decreasing in t up to the accuracy. Length units.
   * @throws TypeError / RangeError naming `t` unless it is a finite number, or `accuracy`.
   * @example
   * new HermiteSegment({ p0: [0], p1: [2], r0: [2], r1: [2] }).lengthAt(0.25); // 0.5
   */
  lengthAt(t: number, accuracy: number = DEFAULT_ACCURACY): number {
    return lengthAt(this.#measured(), finiteNumber(t, 't'), accuracy);
  }

  /**
   * The local parameter t ∈ [0, 1] at arc length s from P0, the inverse of {@link lengthAt}: s is clamped to [0, L]
   * (0 below, 1 above, both exactly), then safeguarded Newton on s(t) − s with the exact derivative |P′(t)| and
   * bisection at cusps (`HermiteSpline.parameterAtLength`). Accuracy: |lengthAt(result) − s| ≤ accuracy (absolute,
   * length units), so the error in t is about accuracy/|P′|. On a zero-length stretch some t in it; never NaN.
   * @throws TypeError / RangeError naming `s` unless it is a finite number, or `accuracy`.
   * @example
   * new HermiteSegment({ p0: [0, 0], p1: [3, 4], r0: [3, 4], r1: [3, 4] }).parameterAtLength(2.5); // 0.5
   */
  parameterAtLength(s: number, accuracy: number = DEFAULT_ACCURACY): number {
    return parameterAtLength(this.#measured(), s, accuracy);
  }

  /**
   * The point at arc length s from P0: P(parameterAtLength(s)), s clamped to [0, L], within `accuracy` of the exact
   * point (|P(t′) − P(t)| ≤ |s(t′) − s(t)|); exactly P0 at s ≤ 0 and P1 at s ≥ L. `HermiteSpline.pointAtLength`.
   * @param out Float64Array of length ≥ dimension, written and returned; a new one when omitted.
   * @throws TypeError / RangeError naming `s`, `out` or `accuracy`.
   * @example
   * new HermiteSegment({ p0: [0, 0], p1: [3, 4], r0: [3, 4], r1: [3, 4] }).pointAtLength(2.5); // [1.5, 2]
   */
  pointAtLength(s: number, out?: Float64Array, accuracy: number = DEFAULT_ACCURACY): Float64Array {
    return pointAtLength(this.#measured(), s, out ?? new Float64Array(this.dimension), accuracy);
  }

  /**
   * The local parameters t_j at many arc lengths s_j = lengths[j] (finite, non-decreasing, each clamped to [0, L]),
   * |lengthAt(t_j) − s_j| ≤ accuracy for every j, in one monotone pass with warm-started Newton
   * (`HermiteSpline.parametersAtLengths`): typically one short integral per target. Agrees with
   * {@link parameterAtLength} within the accuracy (not bit for bit: the warm start takes other Newton steps).
   * @param out Float64Array of length ≥ lengths.length, written and returned; a new one when omitted.
   * @throws RangeError naming `lengths[i]` and its value if it is not finite or decreases; TypeError naming `out`.
   * @example
   * const seg = new HermiteSegment({ p0: [0, 0], p1: [3, 4], r0: [3, 4], r1: [3, 4] });
   * seg.parametersAtLengths([0, 1, 5]); // [0, 0.2, 1]
   */
  parametersAtLengths(lengths: ArrayLike<number>, out?: Float64Array, accuracy?: number): Float64Array {
    return parametersAtLengths(this.#measured(), lengths, out, accuracy);
  }

  /**
   * The exact nearest point of the segment (t ∈ [0, 1], no extrapolation) to `q`, of the segment's dimension: all
   * roots in [0, 1] of the quintic (P(t) − q)·P′(t), polished by Newton, compared with both ends
   * (`HermiteSpline.nearest`). When several points are exactly equally near, the smallest t wins.
   * Accuracy: the distance within a few ε of the segment's scale (max over coordinates of Σ|c_j|, its power
   * coefficients), ≤ 1e-12 on unit-scale data; `point` is P(t) and `distance` = |point − q| exactly as computed.
   * @param out a result to overwrite (its `point` a Float64Array of length ≥ dimension); allocated if omitted.
   * @throws TypeError / RangeError naming `q` (or `q[k]`) for a wrong length or a non-finite coordinate, or
   *   `out.point`.
   * @example
   * // The parabola (t, t²): the nearest point to (0, 1) is at t = 1/√2.
   * new HermiteSegment({ p0: [0, 0], p1: [1, 1], r0: [1, 0], r1: [1, 2] }).nearest([0, 1]);
   * // { t: 0.7071…, point: [0.7071…, 0.5], distance: 0.8660… }
   */
  nearest(q: ArrayLike<number>, out?: SegmentNearestResult): SegmentNearestResult {
    const found = nearest(this.#measured(), q, out && { u: 0, point: out.point, distance: 0, segment: 0, t: 0 });
    const result = out ?? { t: 0, point: found.point, distance: 0 };
    result.t = found.t;
    result.distance = found.distance;
    return result;
  }

  /**
   * The exact axis-aligned bounds `{ min, max }` over t ∈ [0, 1]: per coordinate, the extremes of P0, P1 and P at
   * the roots in (0, 1) of that coordinate's P′ (a quadratic; docs/formulas.md F19), `HermiteSpline.bounds`. Every
   * bound is attained by a computed point of the curve, within a few ulps of the true extreme. Units of the points.
   * Degenerate input: a constant segment gives min = max = P0.
   * @example
   * new HermiteSegment({ p0: [0, 0], p1: [1, 0], r0: [0, 3], r1: [0, -3] }).bounds();
   * // { min: [0, 0], max: [1, 0.75] }
   */
  bounds(): Bounds {
    return bounds(this.#measured());
  }

  /**
   * The curvature at t (outside [0, 1] the cubic is extrapolated), in 1/length units, with P′, P″ the t-derivatives
   * of the weighted curve (`HermiteSpline.curvature`): signed in 2D, κ = (x′y″ − y′x″)/(x′² + y′²)^{3/2}, positive
   * turning counter-clockwise in a y-up frame; the magnitude |P″ − (T·P″)T|/|P′|² in n ≥ 3 dimensions; 0 in 1D.
   * At zero speed (a cusp, zero tangents)
   * 0 where the curve is locally straight and +∞ otherwise, never NaN. Accuracy: a few ε relative to |P″|/|P′|².
   * @throws TypeError / RangeError naming `t` unless it is a finite number.
   * @example
   * // The parabola (t, t²): κ(t) = 2/(1 + 4t²)^{3/2}.
   * new HermiteSegment({ p0: [0, 0], p1: [1, 1], r0: [1, 0], r1: [1, 2] }).curvature(0); // 2
   */
  curvature(t: number): number {
    return segmentCurvature(this.#measured(), 0, finiteNumber(t, 't'));
  }

  /**
   * Draws the exact curve into a Canvas-2D-style sink (2D segments): `moveTo(P0)` and one
   * `bezierCurveTo(B1, B2, P1)` with B1 = P0 + w·R0/3, B2 = P1 − w·R1/3 (docs/formulas.md F2), the controls of
   * {@link toBezier}; `HermiteSpline.drawTo`. A `CanvasRenderingContext2D` is a sink.
   * @throws RangeError if the dimension is not 2; TypeError if `sink` lacks a method.
   * @example
   * segment.drawTo(ctx); ctx.stroke();
   */
  drawTo(sink: PathSink): void {
    drawSpline(this.#measured(), sink);
  }

  /**
   * Exact SVG path data `M x0 y0 C x1 y1 x2 y2 x3 y3` of a 2D segment, the controls of {@link drawTo}, as
   * `HermiteSpline.toSVGPath` writes them (`digits`: fractional digits, default the shortest round-trip decimal).
   * @throws RangeError if the dimension is not 2 or `digits` is not an integer in [0, MAX_SVG_DIGITS].
   * @example
   * new HermiteSegment({ p0: [0, 0], p1: [3, 0], r0: [3, 3], r1: [3, -3] }).toSVGPath(); // "M 0 0 C 1 1 2 1 3 0"
   */
  toSVGPath(options?: SVGPathOptions): string {
    return toSVGPath(this.#measured(), options);
  }
}
