/**
 * `HermiteSegment`: an immutable cubic Hermite segment, the class facade over the functions of `segment.ts`.
 * @module
 */

import { describe, finiteNumber, knownKeys, readVector } from './base/validate.ts';
import { checkDimension, checkFlat } from './core/basis.ts';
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

/**
 * An immutable cubic Hermite segment; a thin facade over the functions of this module (see {@link segmentPoint}).
 * P(t) = b1·P0 + b2·P1 + w·(b3·R0 + b4·R1), TechNote eq [4]. Geometry-returning methods bake w into the tangents;
 * `reverse` keeps it.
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
}
